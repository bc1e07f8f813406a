//! The packer of `ReelController.fmu`: the generic
//! [`fmi2::package::packer_main`] with the controller's interface and
//! documentation.
//!
//! ```text
//! package --so target/release/libreel_controller.so --out target/fmu/ReelController.fmu
//! package --write-model-description   # refresh crates/reel-controller/modelDescription/modelDescription.xml
//! package --markdown-table            # print the variable table of crates/reel-controller/README.md
//! ```

use reel_controller::documentation;
use std::path::Path;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let docs = fmi2::package::PackerDocs {
        checked_in_model_description: Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/modelDescription/modelDescription.xml"
        )),
        markdown_table: &documentation::markdown_variable_table,
        extra_files: &|| {
            vec![(
                "documentation/index.html".to_string(),
                documentation::index_html().into_bytes(),
            )]
        },
        other: &|_| None,
    };
    match fmi2::package::packer_main(&args, &reel_controller::slave::model_info(), &docs) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package: {e}");
            ExitCode::FAILURE
        }
    }
}
