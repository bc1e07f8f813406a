//! `modelDescription.xml` generated from a [`ModelInfo`], deterministically.
//!
//! The GUID is derived from the content: the XML is generated with a
//! placeholder GUID, hashed with SHA-256, and the first 16 bytes of the hash,
//! formatted as `{8-4-4-4-12}` hex, become the GUID of the final XML. Any
//! change to the interface therefore changes the GUID.

use std::io;

use fmu_xml::{
    bool_str, close, hashed_document, model_attributes, write_log_categories_and_experiment,
    write_units, Doc, Elem,
};
use quick_xml::events::{BytesDecl, BytesText, Event};

use crate::variables::{Causality, Initial, ModelInfo, VariableType};

pub use fmu_xml::format_f64;

/// The GUID of the model: a hash of its `modelDescription.xml`.
pub fn guid(info: &ModelInfo) -> String {
    let info = &info.fmi2_view();
    hashed_document(|w, guid| write_document(w, info, guid)).0
}

/// The complete `modelDescription.xml` (UTF-8, deterministic).
pub fn model_description(info: &ModelInfo) -> String {
    let info = &info.fmi2_view();
    hashed_document(|w, guid| write_document(w, info, guid)).1
}

fn write_document(w: &mut Doc, info: &ModelInfo, guid: &str) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let root = Elem::new("fmiModelDescription")
        .attr("fmiVersion", "2.0")
        .attr("modelName", &info.model_name)
        .attr("guid", guid);
    model_attributes(root, info)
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

/// `<TypeDefinitions>`.
fn write_types(w: &mut Doc, info: &ModelInfo) -> io::Result<()> {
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
fn write_variables(w: &mut Doc, info: &ModelInfo) -> io::Result<()> {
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
fn write_structure(w: &mut Doc, info: &ModelInfo) -> io::Result<()> {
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
    fmu_xml::initial_unknown_positions(info)
        .into_iter()
        .map(|i| i + 1)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The GUID is the content hash (its shape: `fmu_xml`) of this
    /// document: it changes with the interface and is written into it.
    #[test]
    fn guid_is_a_hash_of_the_document() {
        let mut info = ModelInfo {
            model_name: "M".into(),
            model_identifier: "M".into(),
            ..Default::default()
        };
        let g = guid(&info);
        assert_eq!(g, guid(&info));
        info.description = "changed".into();
        assert_ne!(g, guid(&info));
        assert!(model_description(&info).contains(&format!("guid=\"{}\"", guid(&info))));
    }
}
