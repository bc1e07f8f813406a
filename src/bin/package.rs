//! The FMU packer: writes `modelDescription.xml` from the variable table and
//! zips it with the binary and the documentation into `Tether.fmu`.
//!
//! ```text
//! package --so target/release/libtether_fmu.so --out target/fmu/Tether.fmu
//! package --write-model-description     # refresh modelDescription/modelDescription.xml
//! package --markdown-table              # print the README variable table
//! package --markdown-validation         # print the README validation table
//! ```

use std::path::PathBuf;
use std::process::ExitCode;
use tether_fmu::documentation;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut so: Option<PathBuf> = None;
    let mut out: Option<PathBuf> = None;
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--so" if i + 1 < args.len() => {
                so = Some(PathBuf::from(&args[i + 1]));
                i += 2;
            }
            "--out" if i + 1 < args.len() => {
                out = Some(PathBuf::from(&args[i + 1]));
                i += 2;
            }
            "--write-model-description" => {
                let path = concat!(
                    env!("CARGO_MANIFEST_DIR"),
                    "/modelDescription/modelDescription.xml"
                );
                let xml = fmi2::xml::model_description(&tether_fmu::slave::model_info());
                if let Err(e) = std::fs::write(path, xml) {
                    eprintln!("package: cannot write {path}: {e}");
                    return ExitCode::FAILURE;
                }
                println!("{path}");
                return ExitCode::SUCCESS;
            }
            "--markdown-table" => {
                print!("{}", documentation::markdown_variable_table());
                return ExitCode::SUCCESS;
            }
            "--markdown-validation" => {
                print!("{}", documentation::markdown_validation_table());
                return ExitCode::SUCCESS;
            }
            other => {
                eprintln!("package: unexpected argument {other:?}");
                return ExitCode::FAILURE;
            }
        }
    }
    let (Some(so), Some(out)) = (so, out) else {
        eprintln!("usage: package --so <libtether_fmu.so> --out <Tether.fmu> | --write-model-description | --markdown-table");
        return ExitCode::FAILURE;
    };
    let binary = match std::fs::read(&so) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("package: cannot read {}: {e}", so.display());
            return ExitCode::FAILURE;
        }
    };
    let info = tether_fmu::slave::model_info();
    let xml = fmi2::xml::model_description(&info);
    let html = documentation::index_html();
    let files: Vec<(&str, &[u8])> = vec![("documentation/index.html", html.as_bytes())];
    if let Err(e) = fmi2::package::write_fmu(
        &out,
        &xml,
        &fmi2::package::linux64_binary_path(&info.model_identifier),
        &binary,
        &files,
    ) {
        eprintln!("package: cannot write {}: {e}", out.display());
        return ExitCode::FAILURE;
    }
    ExitCode::SUCCESS
}
