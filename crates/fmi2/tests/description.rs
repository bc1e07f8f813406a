//! modelDescription.xml of the mock: well-formed, consistent, deterministic;
//! and the FMU packer is deterministic.

mod common;

use common::Mock;
use fmi2::CoSimulation;
use quick_xml::events::Event;
use quick_xml::Reader;

fn attr(e: &quick_xml::events::BytesStart, key: &str) -> Option<String> {
    e.try_get_attribute(key)
        .unwrap()
        .map(|a| a.unescape_value().unwrap().into_owned())
}

#[test]
fn mock_table_is_valid() {
    Mock::model_info().validate().unwrap();
}

#[test]
fn model_description_is_well_formed_and_consistent() {
    let info = Mock::model_info();
    let xml = fmi2::xml::model_description(&info);
    assert_eq!(xml, fmi2::xml::model_description(&info), "deterministic");
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
    assert!(!xml.contains("generationDateAndTime"));

    let mut r = Reader::from_str(&xml);
    let mut depth = 0i32;
    let mut vars = Vec::new();
    let mut outputs = Vec::new();
    let mut initial = Vec::new();
    let mut section = String::new();
    let mut guid = None;
    let mut cosim = None;
    let mut categories = Vec::new();
    loop {
        let ev = r.read_event().unwrap();
        let (e, opens) = match &ev {
            Event::Start(e) => (Some(e.clone()), true),
            Event::Empty(e) => (Some(e.clone()), false),
            Event::End(e) => {
                depth -= 1;
                if matches!(e.name().as_ref(), b"Outputs" | b"InitialUnknowns") {
                    section.clear();
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let e = e.unwrap();
        let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
        match name.as_str() {
            "fmiModelDescription" => {
                assert_eq!(attr(&e, "fmiVersion").unwrap(), "2.0");
                assert_eq!(attr(&e, "variableNamingConvention").unwrap(), "structured");
                assert_eq!(attr(&e, "numberOfEventIndicators").unwrap(), "0");
                assert_eq!(
                    attr(&e, "description").unwrap(),
                    "1-DOF mass-spring test model; 100% synthetic #1"
                );
                guid = attr(&e, "guid");
            }
            "CoSimulation" => cosim = Some(e.clone()),
            "Category" => categories.push(attr(&e, "name").unwrap()),
            "ScalarVariable" => vars.push(attr(&e, "name").unwrap()),
            "Outputs" | "InitialUnknowns" => section = name.clone(),
            "Unknown" => {
                let i: usize = attr(&e, "index").unwrap().parse().unwrap();
                if section == "Outputs" {
                    assert_eq!(attr(&e, "dependencies").as_deref(), Some(""));
                    outputs.push(i);
                } else {
                    assert_eq!(attr(&e, "dependencies"), None);
                    initial.push(i);
                }
            }
            "Real" if vars.last().map(String::as_str) == Some("x0") => {
                assert_eq!(attr(&e, "start").unwrap(), "0.1");
                assert_eq!(attr(&e, "displayUnit").unwrap(), "mm");
            }
            "DisplayUnit" => assert_eq!(attr(&e, "factor").unwrap(), "0.001"),
            _ => {}
        }
        if opens {
            depth += 1;
        }
    }
    assert_eq!(depth, 0);
    assert_eq!(guid.unwrap(), fmi2::xml::guid(&info));
    let cs = cosim.unwrap();
    for (k, v) in [
        ("modelIdentifier", "Mock"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("needsExecutionTool", "false"),
    ] {
        assert_eq!(attr(&cs, k).as_deref(), Some(v), "{k}");
    }
    assert_eq!(
        categories[..4],
        [
            "logStatusError",
            "logStatusWarning",
            "logEvents",
            "logSolver"
        ]
    );
    assert!(categories.contains(&"logMock".to_owned()));
    let names: Vec<&str> = info.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(vars, names);
    let idx = |n: &str| names.iter().position(|x| *x == n).unwrap() + 1;
    assert_eq!(
        outputs,
        vec![idx("x"), idx("v"), idx("steps"), idx("moving"), idx("c0")]
    );
    assert_eq!(
        initial,
        vec![
            idx("x"),
            idx("v"),
            idx("steps"),
            idx("moving"),
            idx("omega")
        ]
    );
}

#[test]
fn fmu_writer_is_deterministic() {
    let dir = std::env::temp_dir().join(format!("fmi2-pkg-test-{}", std::process::id()));
    let xml = fmi2::xml::model_description(&Mock::model_info());
    let so: Vec<u8> = (0..50_000u32).map(|i| (i * 7 % 251) as u8).collect();
    let extra: &[(&str, &[u8])] = &[("resources/data.txt", b"1 2 3\n")];
    let a = dir.join("a/Mock.fmu");
    let b = dir.join("b/Mock.fmu");
    let bin = fmi2::linux64_binary_path("Mock");
    fmu_package::write_fmu(&a, &xml, &bin, &so, extra).unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1100));
    fmu_package::write_fmu(&b, &xml, &bin, &so, extra).unwrap();
    let (ba, bb) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    assert_eq!(ba, bb);
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(ba)).unwrap();
    assert_eq!(zip.by_index(0).unwrap().name(), "modelDescription.xml");
    let mut so_back = Vec::new();
    std::io::Read::read_to_end(
        &mut zip.by_name("binaries/linux64/Mock.so").unwrap(),
        &mut so_back,
    )
    .unwrap();
    assert_eq!(so_back, so);
    std::fs::remove_dir_all(&dir).unwrap();
}
