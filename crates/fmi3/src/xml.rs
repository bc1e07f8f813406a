//! The FMI 3.0 `modelDescription.xml` of a [`ModelInfo`], deterministically.
//!
//! The same interface as the FMI 2.0 face's: the same names, units, types
//! and value references. What FMI 3.0 spells differently:
//! - the variables are elements named after their type (`<Float64>`,
//!   `<Int32>`, `<Boolean>`, `<String>` with a `<Start>` child,
//!   `<Enumeration>`), not `<ScalarVariable>` wrappers;
//! - enumeration types are `<EnumerationType>`;
//! - the model structure lists value references, not indices;
//! - every model declares its independent variable: `time`, value
//!   reference [`TIME_VR`], which the FMI 2.0 table does not hold (FMI 2.0
//!   has no such variable) and which no FMI 2.0 variable uses;
//! - the `instantiationToken` is the content hash the FMI 2.0 face calls
//!   its GUID, computed over this document.

use std::io;

use fmu_xml::{
    bool_str, close, hashed_document, model_attributes, write_log_categories_and_experiment,
    write_units, Doc, Elem,
};
use quick_xml::events::{BytesDecl, Event};

use crate::ModelInfo;
use fmu_core::variables::{Causality, Initial, ScalarVariable, VariableType};

pub use fmu_core::variables::TIME_VR;

/// The instantiation token: a hash of this model description, so that any
/// change to the interface changes it.
pub fn instantiation_token(info: &ModelInfo) -> String {
    let info = &info.fmi3_view();
    hashed_document(|w, token| write_document(w, info, token)).0
}

/// The complete FMI 3.0 `modelDescription.xml` (UTF-8, deterministic).
pub fn model_description(info: &ModelInfo) -> String {
    let info = &info.fmi3_view();
    hashed_document(|w, token| write_document(w, info, token)).1
}

fn write_document(w: &mut Doc, info: &ModelInfo, token: &str) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let root = Elem::new("fmiModelDescription")
        .attr("fmiVersion", "3.0")
        .attr("modelName", &info.model_name)
        .attr("instantiationToken", token);
    model_attributes(root, info).open(w)?;
    Elem::new("CoSimulation")
        .attr("modelIdentifier", &info.model_identifier)
        .attr("needsExecutionTool", "false")
        .attr("canBeInstantiatedOnlyOncePerProcess", "false")
        .attr("canGetAndSetFMUState", "true")
        .attr("canSerializeFMUState", "true")
        .attr("providesDirectionalDerivatives", "false")
        .attr("providesAdjointDerivatives", "false")
        .attr("providesPerElementDependencies", "false")
        .attr("canHandleVariableCommunicationStepSize", "true")
        .attr("maxOutputDerivativeOrder", "0")
        .attr("providesIntermediateUpdate", "false")
        .attr(
            "mightReturnEarlyFromDoStep",
            bool_str(info.might_return_early),
        )
        .attr("canReturnEarlyAfterIntermediateUpdate", "false")
        .attr("hasEventMode", "false")
        .attr("providesEvaluateDiscreteStates", "false")
        .empty(w)?;
    write_units(w, info)?;
    write_types(w, info)?;
    write_log_categories_and_experiment(w, info)?;
    write_variables(w, info)?;
    write_structure(w, info)?;
    close(w, "fmiModelDescription")
}

/// `<TypeDefinitions>`: the enumeration types.
fn write_types(w: &mut Doc, info: &ModelInfo) -> io::Result<()> {
    if info.type_definitions.is_empty() {
        return Ok(());
    }
    Elem::new("TypeDefinitions").open(w)?;
    for t in &info.type_definitions {
        Elem::new("EnumerationType")
            .attr("name", &t.name)
            .opt("description", t.description.as_deref())
            .open(w)?;
        for i in &t.items {
            Elem::new("Item")
                .attr("name", &i.name)
                .attr("value", &i.value.to_string())
                .opt("description", i.description.as_deref())
                .empty(w)?;
        }
        close(w, "EnumerationType")?;
    }
    close(w, "TypeDefinitions")
}

/// `<ModelVariables>`: `time` first, then the table's variables in order.
fn write_variables(w: &mut Doc, info: &ModelInfo) -> io::Result<()> {
    Elem::new("ModelVariables").open(w)?;
    Elem::new("Float64")
        .attr("name", "time")
        .attr("valueReference", &TIME_VR.to_string())
        .attr("description", "Simulation time")
        .attr("causality", "independent")
        .attr("variability", "continuous")
        .attr("unit", "s")
        .empty(w)?;
    for v in &info.variables {
        write_variable(w, v)?;
    }
    close(w, "ModelVariables")
}

/// One variable, as the element of its type.
fn write_variable(w: &mut Doc, v: &ScalarVariable) -> io::Result<()> {
    let name = elem_name(&v.kind, v.causality);
    let elem = Elem::new(name)
        .attr("name", &v.name)
        .attr("valueReference", &v.value_reference.to_string())
        .opt("description", v.description.as_deref())
        .attr("causality", v.causality.as_str())
        .attr("variability", v.variability.as_str())
        .opt("initial", v.initial.map(Initial::as_str));
    let mut string_start = None;
    let elem = match &v.kind {
        VariableType::Real {
            unit,
            display_unit,
            min,
            max,
            start,
        } => elem
            .opt("unit", unit.as_deref())
            .opt("displayUnit", display_unit.as_deref())
            .opt_f64("min", *min)
            .opt_f64("max", *max)
            .opt_f64("start", *start),
        VariableType::Integer { min, max, start } => elem
            .opt_i32("min", *min)
            .opt_i32("max", *max)
            .opt_i32("start", *start),
        VariableType::Boolean { start } => elem.opt("start", start.map(bool_str)),
        VariableType::Enumeration {
            declared_type,
            min,
            max,
            start,
        } => elem
            .attr("declaredType", declared_type)
            .opt_i32("min", *min)
            .opt_i32("max", *max)
            .opt_i32("start", *start),
        VariableType::String { start } => {
            string_start = start.as_deref();
            elem
        }
    };
    if v.dimensions.is_empty() && string_start.is_none() {
        return elem.empty(w);
    }
    elem.open(w)?;
    // Children in the schema's order: the start of a String, then the
    // dimensions.
    if let Some(s) = string_start {
        Elem::new("Start").attr("value", s).empty(w)?;
    }
    for vr in &v.dimensions {
        Elem::new("Dimension")
            .attr("valueReference", &vr.to_string())
            .empty(w)?;
    }
    close(w, name)
}

/// The element of a variable: its type's. A structural parameter sizes
/// arrays, which FMI 3.0 allows of UInt64 only; the table holds it as an
/// Integer.
fn elem_name(kind: &VariableType, causality: Causality) -> &'static str {
    match kind {
        VariableType::Real { .. } => "Float64",
        VariableType::Integer { .. } if causality == Causality::StructuralParameter => "UInt64",
        VariableType::Integer { .. } => "Int32",
        VariableType::Boolean { .. } => "Boolean",
        VariableType::Enumeration { .. } => "Enumeration",
        VariableType::String { .. } => "String",
    }
}

/// `<ModelStructure>`: every output (no dependencies declared) and the
/// initial unknowns, by value reference.
fn write_structure(w: &mut Doc, info: &ModelInfo) -> io::Result<()> {
    Elem::new("ModelStructure").open(w)?;
    for v in info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
    {
        Elem::new("Output")
            .attr("valueReference", &v.value_reference.to_string())
            .attr("dependencies", "")
            .empty(w)?;
    }
    for i in fmu_xml::initial_unknown_positions(info) {
        Elem::new("InitialUnknown")
            .attr(
                "valueReference",
                &info.variables[i].value_reference.to_string(),
            )
            .attr("dependencies", "")
            .empty(w)?;
    }
    close(w, "ModelStructure")
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_core::variables::Variability;

    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "M".into(),
            model_identifier: "M".into(),
            variables: vec![
                ScalarVariable {
                    name: "x".into(),
                    value_reference: 1,
                    description: None,
                    causality: Causality::Output,
                    variability: Variability::Continuous,
                    initial: None,
                    kind: VariableType::Real {
                        unit: None,
                        display_unit: None,
                        min: None,
                        max: None,
                        start: None,
                    },
                    dimensions: Vec::new(),
                    versions: Default::default(),
                },
                ScalarVariable {
                    name: "label".into(),
                    value_reference: 2,
                    description: None,
                    causality: Causality::Parameter,
                    variability: Variability::Fixed,
                    initial: None,
                    kind: VariableType::String {
                        start: Some("a & b".into()),
                    },
                    dimensions: Vec::new(),
                    versions: Default::default(),
                },
            ],
            ..Default::default()
        }
    }

    /// The token is a content hash that changes with the interface, is
    /// written into the document, and differs from the FMI 2.0 GUID's
    /// document (another schema, another hash).
    #[test]
    fn token_is_a_hash_of_the_document() {
        let mut m = info();
        let token = instantiation_token(&m);
        assert_eq!(token.len(), 38);
        let xml = model_description(&m);
        assert!(xml.contains(&format!("instantiationToken=\"{token}\"")));
        assert_eq!(xml, model_description(&m), "deterministic");
        m.description = "changed".into();
        assert_ne!(token, instantiation_token(&m));
    }

    /// Variables are typed elements, time is declared independent, a
    /// String's start is a child element (escaped), and the structure
    /// names value references.
    #[test]
    fn fmi3_spelling() {
        let xml = model_description(&info());
        assert!(xml.contains("fmiVersion=\"3.0\""));
        assert!(xml.contains(
            "<Float64 name=\"time\" valueReference=\"0\" description=\"Simulation time\" causality=\"independent\""
        ));
        assert!(xml.contains("<Float64 name=\"x\" valueReference=\"1\" causality=\"output\""));
        assert!(xml.contains("<Start value=\"a &amp; b\"/>"));
        assert!(xml.contains("<Output valueReference=\"1\" dependencies=\"\"/>"));
        assert!(xml.contains("<InitialUnknown valueReference=\"1\" dependencies=\"\"/>"));
        assert!(!xml.contains("ScalarVariable"));
    }
}
