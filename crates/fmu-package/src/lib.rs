//! Deterministic FMU packaging: a zip with `modelDescription.xml` first,
//! then every other entry sorted by path, timestamp 1980-01-01 00:00:00
//! and Unix permissions 0644. The same inputs give byte-identical archives.
//!
//! The shared libraries (every entry under `binaries/`) are stored,
//! everything else deflated: importers such as fmpy's `simulate_fmu` unpack
//! the whole FMU on every run, the binaries of other platforms included, and
//! inflating the 4.5 MB library took 20 ms of the 25 ms of unpacking
//! (measured with Python's zipfile), more than the default scenario's
//! simulation loses to any change of the model; the archive is 3.4 MB larger
//! for it. The win64 DLL, deflated, added 50 ms to every `simulate_fmu`.

use std::collections::BTreeMap;
use std::io::{self, Cursor, Write};
use std::path::Path;

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// Name of the model description inside the FMU.
pub const MODEL_DESCRIPTION: &str = "modelDescription.xml";

fn invalid(msg: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, msg)
}

fn check_entry_path(p: &str) -> io::Result<()> {
    let bad = p.is_empty()
        || p.starts_with('/')
        || p.ends_with('/')
        || p.contains('\\')
        || p.contains('\0')
        || p.split('/').any(|c| c.is_empty() || c == "." || c == "..");
    if bad {
        Err(invalid(format!("invalid path in FMU: {p:?}")))
    } else {
        Ok(())
    }
}

/// The FMU archive as bytes; see [`write_fmu`].
pub fn fmu_bytes(
    model_description_xml: &str,
    binary_path_in_fmu: &str,
    binary: &[u8],
    extra_files: &[(&str, &[u8])],
) -> io::Result<Vec<u8>> {
    let mut entries: BTreeMap<&str, &[u8]> = BTreeMap::new();
    for (path, bytes) in
        std::iter::once((binary_path_in_fmu, binary)).chain(extra_files.iter().copied())
    {
        check_entry_path(path)?;
        if path == MODEL_DESCRIPTION {
            return Err(invalid(format!("{MODEL_DESCRIPTION} is given separately")));
        }
        if entries.insert(path, bytes).is_some() {
            return Err(invalid(format!("duplicate path in FMU: {path:?}")));
        }
    }
    let options = |method| {
        SimpleFileOptions::default()
            .compression_method(method)
            .last_modified_time(DateTime::default())
            .unix_permissions(0o644)
            .large_file(false)
    };
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    let all = std::iter::once((MODEL_DESCRIPTION, model_description_xml.as_bytes())).chain(entries);
    for (path, bytes) in all {
        let method = if path == binary_path_in_fmu || path.starts_with("binaries/") {
            CompressionMethod::Stored
        } else {
            CompressionMethod::Deflated
        };
        zip.start_file(path, options(method))
            .map_err(io::Error::other)?;
        zip.write_all(bytes)?;
    }
    Ok(zip.finish().map_err(io::Error::other)?.into_inner())
}

/// Write the FMU to `out_path` (parent directories are created; the file is
/// written to a temporary name and renamed).
///
/// `binary_path_in_fmu` is the platform's binary folder of the FMI version
/// (FMI 2.0: `binaries/linux64/<id>.so`); `extra_files`
/// are `(path in the zip, bytes)`, e.g. `("resources/x.csv", ...)` or
/// `("documentation/index.html", ...)`. Paths must be relative, `/`-separated,
/// without `.` or `..` components and unique.
pub fn write_fmu(
    out_path: &Path,
    model_description_xml: &str,
    binary_path_in_fmu: &str,
    binary: &[u8],
    extra_files: &[(&str, &[u8])],
) -> io::Result<()> {
    let bytes = fmu_bytes(
        model_description_xml,
        binary_path_in_fmu,
        binary,
        extra_files,
    )?;
    if let Some(dir) = out_path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    let mut tmp = out_path.as_os_str().to_owned();
    tmp.push(".tmp");
    std::fs::write(&tmp, &bytes)?;
    std::fs::rename(&tmp, out_path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deterministic_and_ordered() {
        let a = fmu_bytes(
            "<x/>",
            "binaries/linux64/M.so",
            b"\x7fELF...",
            &[("resources/b.txt", b"b"), ("documentation/a.txt", b"a")],
        )
        .unwrap();
        let b = fmu_bytes(
            "<x/>",
            "binaries/linux64/M.so",
            b"\x7fELF...",
            &[("documentation/a.txt", b"a"), ("resources/b.txt", b"b")],
        )
        .unwrap();
        assert_eq!(a, b);
        let mut zip = zip::ZipArchive::new(Cursor::new(a)).unwrap();
        let names: Vec<String> = (0..zip.len())
            .map(|i| zip.by_index(i).unwrap().name().to_owned())
            .collect();
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                "binaries/linux64/M.so",
                "documentation/a.txt",
                "resources/b.txt"
            ]
        );
        let mut s = String::new();
        io::Read::read_to_string(&mut zip.by_name("modelDescription.xml").unwrap(), &mut s)
            .unwrap();
        assert_eq!(s, "<x/>");
        let f = zip.by_name("resources/b.txt").unwrap();
        assert_eq!(f.compression(), CompressionMethod::Deflated);
        assert_eq!(f.unix_mode(), Some(0o100644));
        drop(f);
        let so = zip.by_name("binaries/linux64/M.so").unwrap();
        assert_eq!(so.compression(), CompressionMethod::Stored);
        assert_eq!(so.unix_mode(), Some(0o100644));
    }

    #[test]
    fn every_binary_stored() {
        let fmu = fmu_bytes(
            "<x/>",
            "binaries/linux64/M.so",
            b"\x7fELF...",
            &[
                ("binaries/win64/M.dll", b"MZ..."),
                ("documentation/a.txt", b"a"),
            ],
        )
        .unwrap();
        let mut zip = zip::ZipArchive::new(Cursor::new(fmu)).unwrap();
        for (name, method) in [
            ("binaries/linux64/M.so", CompressionMethod::Stored),
            ("binaries/win64/M.dll", CompressionMethod::Stored),
            ("documentation/a.txt", CompressionMethod::Deflated),
        ] {
            assert_eq!(zip.by_name(name).unwrap().compression(), method, "{name}");
        }
    }

    #[test]
    fn bad_paths_rejected() {
        for p in ["/abs", "a/../b", "a\\b", "", "a//b", "modelDescription.xml"] {
            assert!(
                fmu_bytes("<x/>", "binaries/linux64/M.so", b"", &[(p, b"")]).is_err(),
                "{p}"
            );
        }
        assert!(fmu_bytes(
            "<x/>",
            "binaries/linux64/M.so",
            b"",
            &[("binaries/linux64/M.so", b"")]
        )
        .is_err());
    }
}
