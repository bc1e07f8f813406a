//! Package the mock FMU: `pack_mock <libmock_fmu.so> <out.fmu>`.

#[path = "../tests/common/mod.rs"]
mod common;

use fmi2::CoSimulation;

fn main() -> std::io::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let [_, so, out] = args.as_slice() else {
        eprintln!("usage: pack_mock <libmock_fmu.so> <out.fmu>");
        std::process::exit(2);
    };
    let info = common::Mock::model_info();
    let xml = fmi2::xml::model_description(&info);
    let binary = std::fs::read(so)?;
    let path = fmi2::linux64_binary_path(&info.model_identifier);
    fmu_package::write_fmu(std::path::Path::new(out), &xml, &path, &binary, &[])?;
    println!("{out}");
    Ok(())
}
