//! Documentation generated from a variable table: the rows of the
//! variable tables in `docs/variables.md` and in each FMU's
//! `documentation/index.html`, and the helpers both formats need.

use fmu_core::table::{Row, Table, Type, Value};
use fmu_core::variables::{Causality, EnumerationType, Variability, Versions};

/// The columns of every variable table.
pub const COLUMNS: [&str; 8] = [
    "name",
    "causality",
    "type",
    "unit",
    "default",
    "supported range",
    "meaning",
    "vr",
];

/// One documented variable, by [`COLUMNS`].
pub type DocRow = [String; 8];

/// The start value as documented: Reals by `format_real`, Enumerations
/// with their item name (`1 (central)`), "" for outputs.
fn default_of<S, O>(row: &Row<S, O>, types: &[EnumerationType]) -> String {
    match (row.start, row.ty) {
        (None, Type::String) => row
            .start_text
            .as_deref()
            .map_or(String::new(), |t| format!("\"{t}\"")),
        (None, _) => String::new(),
        (Some(Value::Integer(i)), Type::Enumeration(t)) => {
            let item = types
                .iter()
                .find(|e| e.name == t)
                .and_then(|e| e.items.iter().find(|it| it.value == i));
            match item {
                Some(it) => format!("{i} ({})", it.name),
                None => i.to_string(),
            }
        }
        (Some(v), _) => v.to_string(),
    }
}

/// The name of the structural parameter `vr` sizing an array.
fn size_name<S, O>(table: &Table<S, O>, vr: u32) -> String {
    table
        .row(vr)
        .map_or_else(|| vr.to_string(), |r| r.name.clone())
}

/// The documented rows of a table, in table order.
pub fn rows<S, O>(table: &Table<S, O>, types: &[EnumerationType]) -> Vec<DocRow> {
    table
        .rows()
        .iter()
        .map(|r| {
            let causality = match (r.causality, r.variability) {
                (Causality::Parameter, Variability::Tunable) => "parameter (tunable)".to_string(),
                (Causality::StructuralParameter, _) => "structural parameter".to_string(),
                (c, _) => c.as_str().to_string(),
            };
            // Which versions hold the row, when not both.
            let causality = match r.versions {
                Versions::Both => causality,
                Versions::Fmi2 => format!("{causality} (FMI 2.0)"),
                Versions::Fmi3 => format!("{causality} (FMI 3.0)"),
            };
            let ty = match (&r.array, r.causality) {
                (Some(shape), _) => format!("{}[{}]", r.ty.name(), size_name(table, shape.size_vr)),
                (None, Causality::StructuralParameter) => "UInt64".to_string(),
                (None, _) => r.ty.name().to_string(),
            };
            [
                r.name.clone(),
                causality,
                ty,
                r.unit().to_string(),
                default_of(r, types),
                r.allowed(),
                r.description.clone(),
                r.vr.to_string(),
            ]
        })
        .collect()
}

/// A variable table as Markdown (the name in code font; a `|` inside the
/// meaning would end its cell, so it becomes `/`).
pub fn markdown_table(rows: &[DocRow]) -> String {
    let mut s = format!(
        "| {} |\n|{}\n",
        COLUMNS.join(" | "),
        "---|".repeat(COLUMNS.len())
    );
    for r in rows {
        s.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} | {} | {} |\n",
            r[0],
            r[1],
            r[2],
            r[3],
            r[4],
            r[5],
            r[6].replace('|', "/"),
            r[7]
        ));
    }
    s
}

/// A variable table as an HTML `<table>` (the name in code font).
pub fn html_table(rows: &[DocRow]) -> String {
    let mut h = String::from("<table><tr>");
    for c in COLUMNS {
        h.push_str(&format!("<th>{c}</th>"));
    }
    h.push_str("</tr>\n");
    for r in rows {
        h.push_str("<tr>");
        for (k, c) in r.iter().enumerate() {
            if k == 0 {
                h.push_str(&format!("<td><code>{}</code></td>", html_escape(c)));
            } else {
                h.push_str(&format!("<td>{}</td>", html_escape(c)));
            }
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n");
    h
}

/// Text made safe inside HTML elements.
pub fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The head of an HTML page titled `title`.
pub fn html_head(title: &str) -> String {
    format!("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title>\n<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #aaa;padding:2px 6px;font-size:90%}}code{{font-size:95%}}</style></head><body>\n", html_escape(title))
}

/// Replace the text between the lines `begin` and `end` of `doc` with
/// `body`; `None` when the markers are missing or out of order.
pub fn splice(doc: &str, begin: &str, end: &str, body: &str) -> Option<String> {
    let (head, rest) = doc.split_once(&format!("{begin}\n"))?;
    let (_, tail) = rest.split_once(end)?;
    Some(format!("{head}{begin}\n{body}{end}{tail}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splicing_replaces_only_between_the_markers() {
        let doc = "a\n<!-- B -->\nold\n<!-- E -->\nz\n";
        assert_eq!(
            splice(doc, "<!-- B -->", "<!-- E -->", "new\n").as_deref(),
            Some("a\n<!-- B -->\nnew\n<!-- E -->\nz\n")
        );
        assert_eq!(splice("no markers", "<!-- B -->", "<!-- E -->", ""), None);
        assert_eq!(html_escape("a<b & c>"), "a&lt;b &amp; c&gt;");
    }
}
