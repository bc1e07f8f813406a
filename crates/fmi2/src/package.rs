//! Deterministic FMU packaging: a zip with `modelDescription.xml` first,
//! then every other entry sorted by path, deflate-compressed, timestamp
//! 1980-01-01 00:00:00 and Unix permissions 0644. The same inputs give
//! byte-identical archives.

use std::collections::BTreeMap;
use std::io::{self, Cursor, Write};
use std::path::Path;

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// Name of the model description inside the FMU.
pub const MODEL_DESCRIPTION: &str = "modelDescription.xml";

/// `binaries/linux64/<model_identifier>.so`.
pub fn linux64_binary_path(model_identifier: &str) -> String {
    format!("binaries/linux64/{model_identifier}.so")
}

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
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644)
        .large_file(false);
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    let all = std::iter::once((MODEL_DESCRIPTION, model_description_xml.as_bytes())).chain(entries);
    for (path, bytes) in all {
        zip.start_file(path, options).map_err(io::Error::other)?;
        zip.write_all(bytes)?;
    }
    Ok(zip.finish().map_err(io::Error::other)?.into_inner())
}

/// Write the FMU to `out_path` (parent directories are created; the file is
/// written to a temporary name and renamed).
///
/// `binary_path_in_fmu` is normally [`linux64_binary_path`]; `extra_files`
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

/// What an FMU's packer binary was asked to do (see [`packer_main`]).
#[derive(Clone, Debug, PartialEq)]
pub enum PackerCommand {
    /// `--so <lib.so> --out <Model.fmu>`: package the FMU.
    Package {
        /// The cdylib built by cargo.
        so: std::path::PathBuf,
        /// The FMU to write.
        out: std::path::PathBuf,
    },
    /// `--write-model-description`: refresh the checked-in
    /// `modelDescription.xml`.
    WriteModelDescription,
    /// `--markdown-table`: print the README variable table.
    MarkdownTable,
    /// Any other single flag, for the model's own documentation commands.
    Other(String),
}

/// Parse the packer's command line (without the program name).
pub fn parse_packer_args(args: &[String]) -> Result<PackerCommand, String> {
    let (mut so, mut out) = (None, None);
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--so" if i + 1 < args.len() => {
                so = Some(std::path::PathBuf::from(&args[i + 1]));
                i += 2;
            }
            "--out" if i + 1 < args.len() => {
                out = Some(std::path::PathBuf::from(&args[i + 1]));
                i += 2;
            }
            "--write-model-description" if args.len() == 1 => {
                return Ok(PackerCommand::WriteModelDescription)
            }
            "--markdown-table" if args.len() == 1 => return Ok(PackerCommand::MarkdownTable),
            other if args.len() == 1 && other.starts_with("--") => {
                return Ok(PackerCommand::Other(other.to_string()))
            }
            other => return Err(format!("unexpected argument {other:?}")),
        }
    }
    match (so, out) {
        (Some(so), Some(out)) => Ok(PackerCommand::Package { so, out }),
        _ => Err("usage: package --so <lib.so> --out <Model.fmu> | --write-model-description | --markdown-table".into()),
    }
}

/// The documentation an FMU's packer adds to the interface.
pub struct PackerDocs<'a> {
    /// Path of the checked-in `modelDescription.xml` to refresh.
    pub checked_in_model_description: &'a Path,
    /// The README variable table (Markdown).
    pub markdown_table: &'a dyn Fn() -> String,
    /// Extra files of the FMU, `(path in the zip, bytes)`, e.g.
    /// `documentation/index.html`.
    pub extra_files: &'a dyn Fn() -> Vec<(String, Vec<u8>)>,
    /// The model's own flags (`Other`): the text to print, or `None` for an
    /// unknown flag.
    pub other: &'a dyn Fn(&str) -> Option<String>,
}

/// The whole packer of one FMU: parse `args` (without the program name) and
/// do it. Both `Tether.fmu` and `ReelController.fmu` are packaged by this
/// function: the model passes its [`ModelInfo`](crate::ModelInfo) and docs.
/// Returns a message for the user on failure.
pub fn packer_main(
    args: &[String],
    info: &crate::ModelInfo,
    docs: &PackerDocs<'_>,
) -> Result<(), String> {
    match parse_packer_args(args)? {
        PackerCommand::WriteModelDescription => {
            let path = docs.checked_in_model_description;
            std::fs::write(path, crate::xml::model_description(info))
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            println!("{}", path.display());
        }
        PackerCommand::MarkdownTable => print!("{}", (docs.markdown_table)()),
        PackerCommand::Other(flag) => match (docs.other)(&flag) {
            Some(text) => print!("{text}"),
            None => return Err(format!("unexpected argument {flag:?}")),
        },
        PackerCommand::Package { so, out } => {
            let binary =
                std::fs::read(&so).map_err(|e| format!("cannot read {}: {e}", so.display()))?;
            let extra = (docs.extra_files)();
            let files: Vec<(&str, &[u8])> = extra
                .iter()
                .map(|(p, b)| (p.as_str(), b.as_slice()))
                .collect();
            write_fmu(
                &out,
                &crate::xml::model_description(info),
                &linux64_binary_path(&info.model_identifier),
                &binary,
                &files,
            )
            .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
        }
    }
    Ok(())
}

/// Header of a variable table: the columns of the README and
/// `documentation/index.html` tables every model's packer writes.
pub const VARIABLE_TABLE_COLUMNS: [&str; 7] = [
    "name",
    "causality",
    "type",
    "unit",
    "default",
    "supported range",
    "meaning",
];

/// A variable table as Markdown, one row per variable (the name in code
/// font; a `|` inside the meaning would end its cell, so it becomes `/`).
pub fn markdown_variable_table(rows: &[[String; 7]]) -> String {
    let mut s = format!(
        "| {} |\n|{}\n",
        VARIABLE_TABLE_COLUMNS.join(" | "),
        "---|".repeat(VARIABLE_TABLE_COLUMNS.len())
    );
    for r in rows {
        s.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} | {} |\n",
            r[0],
            r[1],
            r[2],
            r[3],
            r[4],
            r[5],
            r[6].replace('|', "/")
        ));
    }
    s
}

/// Text made safe inside HTML elements.
pub fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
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
    }

    #[test]
    fn packer_arguments() {
        let a =
            |v: &[&str]| parse_packer_args(&v.iter().map(|s| s.to_string()).collect::<Vec<_>>());
        assert_eq!(
            a(&["--so", "x.so", "--out", "X.fmu"]),
            Ok(PackerCommand::Package {
                so: "x.so".into(),
                out: "X.fmu".into()
            })
        );
        assert_eq!(
            a(&["--write-model-description"]),
            Ok(PackerCommand::WriteModelDescription)
        );
        assert_eq!(
            a(&["--markdown-validation"]),
            Ok(PackerCommand::Other("--markdown-validation".into()))
        );
        assert!(a(&["--so", "x.so"]).is_err());
        assert!(a(&["stray"]).is_err());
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
