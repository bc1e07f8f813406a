//! A writer of MATLAB Level 5 MAT-files (the format MATLAB writes with
//! `save -v6`, and that `scipy.io.loadmat` reads): double matrices, real
//! or complex, and cell columns of strings. That is all the exported
//! linear model needs.
//!
//! Why not a crate: the one crate on crates.io that writes MAT-files,
//! matrw 0.1.4, discards the results of its writes (`save_matfile_v7`
//! ignores the `write_options` and `flush` errors, so a full disk gives a
//! truncated file and `Ok`), and its dependencies (chrono, binrw, serde,
//! flate2, indexmap) would all go into the FMU's shared library. The
//! format is small and fixed (MathWorks, "MAT-File Format", 1999 on): a
//! 128-byte header, then one `miMATRIX` element per variable, every
//! element padded to 8 bytes. Tests read the files back with scipy.
//!
//! The whole file is built in memory and written once: see
//! [`write_atomically`] for how a failure leaves nothing behind.

use std::io::Write;
use std::path::Path;

const MI_INT8: u32 = 1;
const MI_UINT16: u32 = 4;
const MI_INT32: u32 = 5;
const MI_UINT32: u32 = 6;
const MI_DOUBLE: u32 = 9;
const MI_MATRIX: u32 = 14;
const MX_CELL_CLASS: u32 = 1;
const MX_CHAR_CLASS: u32 = 4;
const MX_DOUBLE_CLASS: u32 = 6;
const COMPLEX_FLAG: u32 = 0x0800;

/// A MAT-file being built.
pub struct MatFile {
    bytes: Vec<u8>,
}

/// One element: tag (type, byte count), data, padding to 8 bytes.
fn element(out: &mut Vec<u8>, kind: u32, data: &[u8]) {
    out.extend_from_slice(&kind.to_le_bytes());
    out.extend_from_slice(&(data.len() as u32).to_le_bytes());
    out.extend_from_slice(data);
    out.resize(out.len() + (8 - data.len() % 8) % 8, 0);
}

/// A `miMATRIX` element named `name` of class `class` and dimensions
/// `dims`, whose remaining subelements are `body`.
fn matrix(out: &mut Vec<u8>, name: &str, class: u32, complex: bool, dims: &[usize], body: &[u8]) {
    let mut sub = Vec::new();
    let flags = class | if complex { COMPLEX_FLAG } else { 0 };
    element(
        &mut sub,
        MI_UINT32,
        &[flags.to_le_bytes(), 0u32.to_le_bytes()].concat(),
    );
    let d: Vec<u8> = dims
        .iter()
        .flat_map(|&n| (n as i32).to_le_bytes())
        .collect();
    element(&mut sub, MI_INT32, &d);
    element(&mut sub, MI_INT8, name.as_bytes());
    sub.extend_from_slice(body);
    out.extend_from_slice(&MI_MATRIX.to_le_bytes());
    out.extend_from_slice(&(sub.len() as u32).to_le_bytes());
    out.extend_from_slice(&sub);
}

fn doubles(values: impl Iterator<Item = f64>) -> Vec<u8> {
    values.flat_map(f64::to_le_bytes).collect()
}

/// A char row vector's `miMATRIX` (UTF-16 code units).
fn string(out: &mut Vec<u8>, name: &str, s: &str) {
    let units: Vec<u16> = s.encode_utf16().collect();
    let mut body = Vec::new();
    let data: Vec<u8> = units.iter().flat_map(|u| u.to_le_bytes()).collect();
    element(&mut body, MI_UINT16, &data);
    matrix(out, name, MX_CHAR_CLASS, false, &[1, units.len()], &body);
}

impl MatFile {
    /// An empty file whose header says `description`.
    pub fn new(description: &str) -> Self {
        let mut text = format!("MATLAB 5.0 MAT-file, {description}").into_bytes();
        text.resize(116, b' ');
        let mut bytes = text;
        bytes.extend_from_slice(&[0u8; 8]);
        bytes.extend_from_slice(&0x0100u16.to_le_bytes());
        bytes.extend_from_slice(b"IM");
        MatFile { bytes }
    }

    /// A real `rows` x `cols` matrix from its entries by (row, column).
    pub fn matrix(
        &mut self,
        name: &str,
        rows: usize,
        cols: usize,
        at: impl Fn(usize, usize) -> f64,
    ) {
        let mut body = Vec::new();
        let values = (0..cols).flat_map(|c| (0..rows).map(move |r| (r, c)));
        element(
            &mut body,
            MI_DOUBLE,
            &doubles(values.map(|(r, c)| at(r, c))),
        );
        matrix(
            &mut self.bytes,
            name,
            MX_DOUBLE_CLASS,
            false,
            &[rows, cols],
            &body,
        );
    }

    /// A real column vector.
    pub fn column(&mut self, name: &str, values: &[f64]) {
        self.matrix(name, values.len(), 1, |r, _| values[r]);
    }

    /// A complex column vector of `(re, im)` pairs.
    pub fn complex_column(&mut self, name: &str, values: &[(f64, f64)]) {
        let mut body = Vec::new();
        element(&mut body, MI_DOUBLE, &doubles(values.iter().map(|v| v.0)));
        element(&mut body, MI_DOUBLE, &doubles(values.iter().map(|v| v.1)));
        matrix(
            &mut self.bytes,
            name,
            MX_DOUBLE_CLASS,
            true,
            &[values.len(), 1],
            &body,
        );
    }

    /// A char row vector.
    pub fn string(&mut self, name: &str, s: &str) {
        string(&mut self.bytes, name, s);
    }

    /// A cell column of strings (MATLAB's usual list of names).
    pub fn strings(&mut self, name: &str, items: &[String]) {
        let mut body = Vec::new();
        for s in items {
            string(&mut body, "", s);
        }
        matrix(
            &mut self.bytes,
            name,
            MX_CELL_CLASS,
            false,
            &[items.len(), 1],
            &body,
        );
    }

    /// The file's bytes.
    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }
}

/// Write `bytes` to `path` so that a failure leaves nothing half-written:
/// into a temporary file beside it, synced, then renamed over the target
/// (atomic on one file system); on any error the temporary file is
/// removed and the message names the path.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    if name.is_empty() {
        return Err(format!(
            "cannot write the linear model to \"{}\": not a file name",
            path.display()
        ));
    }
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let attempt = || -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    };
    attempt().map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        format!(
            "cannot write the linear model to \"{}\": {e}",
            path.display()
        )
    })
}
