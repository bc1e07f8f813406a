//! Human documentation generated from the variable table: the README's
//! variable table and the FMU's `documentation/index.html`.

use crate::params::{Kind, PARAMETERS};
use crate::slave::{input_range, model_info, INPUTS};
use fmi2::package::html_escape as escape;

/// Rows `(name, causality, type, unit, default, range, description)`.
fn rows() -> Vec<[String; 7]> {
    let info = model_info();
    info.variables
        .iter()
        .map(|v| {
            let spec = PARAMETERS.iter().find(|s| s.name == v.name);
            let input = INPUTS.iter().position(|i| i.0 == v.name);
            let (causality, unit, default, range) = match (spec, input) {
                (Some(s), _) => (
                    if s.tunable {
                        "parameter (tunable)"
                    } else {
                        "parameter"
                    }
                    .to_string(),
                    s.unit.to_string(),
                    match s.kind {
                        Kind::Boolean => {
                            if s.default != 0.0 { "true" } else { "false" }.to_string()
                        }
                        Kind::Mode => format!("{} (tension)", s.default),
                        Kind::Real => crate::params::fmt(s.default),
                    },
                    s.range(),
                ),
                (None, Some(k)) => (
                    "input".into(),
                    INPUTS[k].1.into(),
                    "0".into(),
                    input_range(k),
                ),
                (None, None) => (
                    "output".into(),
                    crate::slave::OUTPUTS
                        .iter()
                        .find(|o| o.0 == v.name)
                        .map(|o| o.1)
                        .unwrap_or("")
                        .into(),
                    String::new(),
                    String::new(),
                ),
            };
            [
                v.name.clone(),
                causality,
                v.kind.element_name().to_string(),
                unit,
                default,
                range,
                v.description.clone().unwrap_or_default(),
            ]
        })
        .collect()
}

/// The variable table as Markdown (README), one row per variable.
pub fn markdown_variable_table() -> String {
    fmi2::package::markdown_variable_table(&rows())
}

/// `documentation/index.html` of the FMU.
pub fn index_html() -> String {
    let mut h = String::from("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>ReelController FMU</title>\n<style>body{font-family:sans-serif;max-width:70em;margin:2em auto}table{border-collapse:collapse}td,th{border:1px solid #aaa;padding:2px 6px;font-size:90%}</style></head><body>\n");
    h.push_str("<h1>ReelController: a Rupp-type tether deployment controller</h1>\n");
    h.push_str("<p>Commands the reel of Tether.fmu along a nominal length program L_p(t). The program is the in-plane two-body model of a massless tether (pendulum of varying length in the orbital frame, A &gt;&gt; B) deployed by the nominal term of the law, integrated inside the FMU by fixed-step RK4 (<code>program.step</code>) over every communication step.</p>\n");
    h.push_str("<pre>T_cmd = max(0, m Omega^2 [a (L_p - L_k) + b L_p'/Omega + c L_k] + K_L (L - L_p) + K_V (L' - L_p')),  m = m_red + rho L_p / 2\nrate  = L_p' - rate.gain (L - L_p)\nprogram: L'' = L ((theta' + Omega)^2 - Omega^2 + 3 Omega^2 cos^2 theta) - T_nom / m_red,\n         theta'' = -2 L'/L (theta' + Omega) - 3 Omega^2 sin theta cos theta,  T_nom = max(0, m_red Omega^2 [...])</pre>\n");
    h.push_str("<h2>Variables</h2>\n<table><tr><th>name</th><th>causality</th><th>type</th><th>unit</th><th>default</th><th>supported range</th><th>meaning</th></tr>\n");
    for r in rows() {
        h.push_str("<tr>");
        for c in &r {
            h.push_str(&format!("<td>{}</td>", escape(c)));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n</body></html>\n");
    h
}
