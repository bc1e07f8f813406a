//! ReelController.fmu's own documentation: its HTML page.

use crate::docs;
use ::reel_controller::interface::ReelController;
use fmu_core::Model;

/// The documented variable rows.
pub fn rows() -> Vec<docs::DocRow> {
    docs::rows(
        &ReelController::table(),
        &ReelController::identity().type_definitions,
    )
}

/// `documentation/index.html` of the FMU.
pub fn index_html() -> String {
    let mut h = docs::html_head("ReelController FMU");
    h.push_str("<h1>ReelController: a Rupp-type tether deployment controller</h1>\n");
    h.push_str("<p>Commands the reel of Tether.fmu along a nominal length program L_p(t). The program is the in-plane two-body model of a massless tether (pendulum of varying length in the orbital frame, A &gt;&gt; B) deployed by the nominal term of the law, integrated inside the FMU by fixed-step RK4 (<code>program.step</code>) over every communication step.</p>\n");
    h.push_str("<pre>T_cmd = max(0, m Omega^2 [a (L_p - L_k) + b L_p'/Omega + c L_k] + K_L (L - L_p) + K_V (L' - L_p')),  m = m_red + rho L_p / 2\nrate  = L_p' - rate.gain (L - L_p)\nprogram: L'' = L ((theta' + Omega)^2 - Omega^2 + 3 Omega^2 cos^2 theta) - T_nom / m_red,\n         theta'' = -2 L'/L (theta' + Omega) - 3 Omega^2 sin theta cos theta,  T_nom = max(0, m_red Omega^2 [...])</pre>\n");
    h.push_str("<h2>Variables</h2>\n");
    h.push_str(&docs::html_table(&rows()));
    h.push_str("</body></html>\n");
    h
}
