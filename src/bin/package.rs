//! The packer of `Tether.fmu`: the generic [`fmi2::package::packer_main`]
//! with the tether's interface and documentation.
//!
//! ```text
//! package --so target/release/libtether_fmu.so --out target/fmu/Tether.fmu
//! package --write-model-description     # refresh modelDescription/modelDescription.xml
//! package --markdown-table              # print the README variable table
//! package --markdown-validation         # print the README validation table
//! ```

use std::path::Path;
use std::process::ExitCode;
use tether_fmu::documentation;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let docs = fmi2::package::PackerDocs {
        checked_in_model_description: Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/modelDescription/modelDescription.xml"
        )),
        markdown_table: &documentation::markdown_variable_table,
        extra_files: &|| {
            vec![
                (
                    "documentation/index.html".to_string(),
                    documentation::index_html().into_bytes(),
                ),
                (
                    "documentation/default_experiment.svg".to_string(),
                    documentation::default_experiment_svg().into_bytes(),
                ),
                // FMI 2.0's icon at the FMU's root (drawn by assets/make_icon.py).
                (
                    "model.png".to_string(),
                    include_bytes!("../../assets/model.png").to_vec(),
                ),
            ]
        },
        other: &|flag| {
            (flag == "--markdown-validation").then(documentation::markdown_validation_table)
        },
    };
    match fmi2::package::packer_main(&args, &tether_fmu::slave::model_info(), &docs) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package: {e}");
            ExitCode::FAILURE
        }
    }
}
