//! `modelDescription.xml` generated from a [`ModelInfo`], deterministically.
//!
//! The GUID is derived from the content: the XML is generated with a
//! placeholder GUID, hashed with SHA-256, and the first 16 bytes of the hash,
//! formatted as `{8-4-4-4-12}` hex, become the GUID of the final XML. Any
//! change to the interface therefore changes the GUID.

use std::io;

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;
use sha2::{Digest, Sha256};

use crate::variables::{Causality, Initial, ModelInfo, VariableType};

const GUID_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

/// Format a double so that it parses back to the same bits and is a valid
/// `xs:double`: the shortest round-trip representation (`1e-6`,
/// `100000.0`), `INF`, `-INF` or `NaN`.
pub fn format_f64(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_owned()
    } else if x == f64::INFINITY {
        "INF".to_owned()
    } else if x == f64::NEG_INFINITY {
        "-INF".to_owned()
    } else {
        format!("{x:?}")
    }
}

/// The GUID of the model: a hash of its `modelDescription.xml`.
pub fn guid(info: &ModelInfo) -> String {
    let draft = render(info, GUID_PLACEHOLDER);
    let hash = Sha256::digest(draft.as_bytes());
    let h: String = hash[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

/// The complete `modelDescription.xml` (UTF-8, deterministic).
pub fn model_description(info: &ModelInfo) -> String {
    render(info, &guid(info))
}

fn render(info: &ModelInfo, guid: &str) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    // Writing into a Vec cannot fail.
    write_document(&mut w, info, guid).expect("writing XML to memory cannot fail");
    let mut bytes = w.into_inner();
    bytes.push(b'\n');
    // Everything written came from &str, so the bytes are UTF-8.
    String::from_utf8(bytes).expect("XML written from &str is UTF-8")
}

struct Elem {
    start: BytesStart<'static>,
}

impl Elem {
    fn new(name: &'static str) -> Self {
        Elem {
            start: BytesStart::new(name),
        }
    }
    fn attr(mut self, key: &str, value: &str) -> Self {
        self.start.push_attribute((key, value));
        self
    }
    fn opt(self, key: &str, value: Option<&str>) -> Self {
        match value {
            Some(v) => self.attr(key, v),
            None => self,
        }
    }
    fn opt_f64(self, key: &str, value: Option<f64>) -> Self {
        match value {
            Some(v) => self.attr(key, &format_f64(v)),
            None => self,
        }
    }
    fn opt_i32(self, key: &str, value: Option<i32>) -> Self {
        match value {
            Some(v) => self.attr(key, &v.to_string()),
            None => self,
        }
    }
    fn empty(self, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
        w.write_event(Event::Empty(self.start))
    }
    fn open(self, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
        w.write_event(Event::Start(self.start))
    }
}

fn close(w: &mut Writer<Vec<u8>>, name: &str) -> io::Result<()> {
    w.write_event(Event::End(BytesEnd::new(name)))
}

fn non_empty(s: &str) -> Option<&str> {
    (!s.is_empty()).then_some(s)
}

fn bool_str(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

fn write_document(w: &mut Writer<Vec<u8>>, info: &ModelInfo, guid: &str) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    Elem::new("fmiModelDescription")
        .attr("fmiVersion", "2.0")
        .attr("modelName", &info.model_name)
        .attr("guid", guid)
        .opt("description", non_empty(&info.description))
        .opt("author", non_empty(&info.author))
        .opt("version", non_empty(&info.version))
        .opt("generationTool", non_empty(&info.generation_tool))
        .attr("variableNamingConvention", "structured")
        .attr("numberOfEventIndicators", "0")
        .open(w)?;

    Elem::new("CoSimulation")
        .attr("modelIdentifier", &info.model_identifier)
        .attr("needsExecutionTool", "false")
        .attr("canHandleVariableCommunicationStepSize", "true")
        .attr("canInterpolateInputs", "false")
        .attr("maxOutputDerivativeOrder", "0")
        .attr("canBeInstantiatedOnlyOncePerProcess", "false")
        .attr("canNotUseMemoryManagementFunctions", "true")
        .attr("canGetAndSetFMUstate", "true")
        .attr("canSerializeFMUstate", "true")
        .attr("providesDirectionalDerivative", "false")
        .empty(w)?;

    write_units(w, info)?;
    write_types(w, info)?;
    write_log_categories_and_experiment(w, info)?;
    write_variables(w, info)?;
    write_structure(w, info)?;
    close(w, "fmiModelDescription")
}

/// `<UnitDefinitions>`.
fn write_units(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    if !info.unit_definitions.is_empty() {
        Elem::new("UnitDefinitions").open(w)?;
        for u in &info.unit_definitions {
            Elem::new("Unit").attr("name", &u.name).open(w)?;
            let b = &u.base_unit;
            let mut e = Elem::new("BaseUnit");
            for (k, v) in [
                ("kg", b.kg),
                ("m", b.m),
                ("s", b.s),
                ("A", b.a),
                ("K", b.k),
                ("mol", b.mol),
                ("cd", b.cd),
                ("rad", b.rad),
            ] {
                if v != 0 {
                    e = e.attr(k, &v.to_string());
                }
            }
            e.opt_f64("factor", (b.factor != 1.0).then_some(b.factor))
                .opt_f64("offset", (b.offset != 0.0).then_some(b.offset))
                .empty(w)?;
            for d in &u.display_units {
                Elem::new("DisplayUnit")
                    .attr("name", &d.name)
                    .opt_f64("factor", (d.factor != 1.0).then_some(d.factor))
                    .opt_f64("offset", (d.offset != 0.0).then_some(d.offset))
                    .empty(w)?;
            }
            close(w, "Unit")?;
        }
        close(w, "UnitDefinitions")?;
    }

    Ok(())
}

/// `<TypeDefinitions>`.
fn write_types(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    if !info.type_definitions.is_empty() {
        Elem::new("TypeDefinitions").open(w)?;
        for t in &info.type_definitions {
            Elem::new("SimpleType")
                .attr("name", &t.name)
                .opt("description", t.description.as_deref())
                .open(w)?;
            Elem::new("Enumeration").open(w)?;
            for i in &t.items {
                Elem::new("Item")
                    .attr("name", &i.name)
                    .attr("value", &i.value.to_string())
                    .opt("description", i.description.as_deref())
                    .empty(w)?;
            }
            close(w, "Enumeration")?;
            close(w, "SimpleType")?;
        }
        close(w, "TypeDefinitions")?;
    }

    Ok(())
}

/// `<LogCategories>` and `<DefaultExperiment>`.
fn write_log_categories_and_experiment(
    w: &mut Writer<Vec<u8>>,
    info: &ModelInfo,
) -> io::Result<()> {
    Elem::new("LogCategories").open(w)?;
    for c in info.all_log_categories() {
        Elem::new("Category")
            .attr("name", &c.name)
            .opt(
                "description",
                (!c.description.is_empty()).then_some(&c.description),
            )
            .empty(w)?;
    }
    close(w, "LogCategories")?;

    if let Some(de) = &info.default_experiment {
        Elem::new("DefaultExperiment")
            .attr("startTime", &format_f64(de.start_time))
            .attr("stopTime", &format_f64(de.stop_time))
            .opt_f64("tolerance", de.tolerance)
            .attr("stepSize", &format_f64(de.step_size))
            .empty(w)?;
    }

    Ok(())
}

/// The type element of a `<ScalarVariable>`.
fn type_element(kind: &VariableType) -> Elem {
    match kind {
        VariableType::Real {
            unit,
            display_unit,
            min,
            max,
            start,
        } => Elem::new("Real")
            .opt("unit", unit.as_deref())
            .opt("displayUnit", display_unit.as_deref())
            .opt_f64("min", *min)
            .opt_f64("max", *max)
            .opt_f64("start", *start),
        VariableType::Integer { min, max, start } => Elem::new("Integer")
            .opt_i32("min", *min)
            .opt_i32("max", *max)
            .opt_i32("start", *start),
        VariableType::Boolean { start } => Elem::new("Boolean").opt("start", start.map(bool_str)),
        VariableType::Enumeration {
            declared_type,
            min,
            max,
            start,
        } => Elem::new("Enumeration")
            .attr("declaredType", declared_type)
            .opt_i32("min", *min)
            .opt_i32("max", *max)
            .opt_i32("start", *start),
        VariableType::String { start } => Elem::new("String").opt("start", start.as_deref()),
    }
}

/// `<ModelVariables>`, each with its 1-based index in a comment.
fn write_variables(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    Elem::new("ModelVariables").open(w)?;
    for (i, v) in info.variables.iter().enumerate() {
        w.write_event(Event::Comment(BytesText::new(&format!(
            " index {} ",
            i + 1
        ))))?;
        Elem::new("ScalarVariable")
            .attr("name", &v.name)
            .attr("valueReference", &v.value_reference.to_string())
            .opt("description", v.description.as_deref())
            .attr("causality", v.causality.as_str())
            .attr("variability", v.variability.as_str())
            .opt("initial", v.initial.map(Initial::as_str))
            .open(w)?;
        type_element(&v.kind).empty(w)?;
        close(w, "ScalarVariable")?;
    }
    close(w, "ModelVariables")?;

    Ok(())
}

/// `<ModelStructure>`: the outputs (no dependencies declared) and the
/// initial unknowns.
fn write_structure(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    Elem::new("ModelStructure").open(w)?;
    let outputs: Vec<usize> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect();
    if !outputs.is_empty() {
        Elem::new("Outputs").open(w)?;
        for i in &outputs {
            Elem::new("Unknown")
                .attr("index", &i.to_string())
                .attr("dependencies", "")
                .empty(w)?;
        }
        close(w, "Outputs")?;
    }
    let initial_unknowns = initial_unknown_indices(info);
    if !initial_unknowns.is_empty() {
        Elem::new("InitialUnknowns").open(w)?;
        for i in &initial_unknowns {
            Elem::new("Unknown")
                .attr("index", &i.to_string())
                .empty(w)?;
        }
        close(w, "InitialUnknowns")?;
    }
    close(w, "ModelStructure")?;
    Ok(())
}

/// 1-based indices of the initial unknowns of a co-simulation slave: the
/// outputs with initial approx or calculated, and the calculated parameters,
/// in ascending order.
pub fn initial_unknown_indices(info: &ModelInfo) -> Vec<usize> {
    info.variables
        .iter()
        .enumerate()
        .filter(|(_, v)| match v.causality {
            Causality::Output => matches!(
                v.effective_initial(),
                Some(Initial::Approx | Initial::Calculated)
            ),
            Causality::CalculatedParameter => true,
            _ => false,
        })
        .map(|(i, _)| i + 1)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doubles_round_trip() {
        for x in [
            1e-6,
            100000.0,
            3.986004418e14,
            0.1,
            -0.0,
            1.0 / 3.0,
            f64::MIN_POSITIVE,
            f64::MAX,
            5e-324,
        ] {
            let s = format_f64(x);
            let back: f64 = s.parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{s}");
        }
        assert_eq!(format_f64(1e-6), "1e-6");
        assert_eq!(format_f64(100000.0), "100000.0");
        assert_eq!(format_f64(f64::INFINITY), "INF");
        assert_eq!(format_f64(f64::NEG_INFINITY), "-INF");
        assert_eq!(format_f64(f64::NAN), "NaN");
    }

    #[test]
    fn guid_shape_and_sensitivity() {
        let mut info = ModelInfo {
            model_name: "M".into(),
            model_identifier: "M".into(),
            ..Default::default()
        };
        let g = guid(&info);
        assert_eq!(g.len(), 38);
        let parts: Vec<&str> = g
            .trim_matches(|c| c == '{' || c == '}')
            .split('-')
            .collect();
        assert_eq!(
            parts.iter().map(|p| p.len()).collect::<Vec<_>>(),
            vec![8, 4, 4, 4, 12]
        );
        assert_eq!(g, guid(&info));
        info.description = "changed".into();
        assert_ne!(g, guid(&info));
        assert!(model_description(&info).contains(&format!("guid=\"{}\"", guid(&info))));
    }
}
