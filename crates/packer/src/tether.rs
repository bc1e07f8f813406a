//! Tether.fmu's own documentation: its HTML page, its validation table and
//! the default experiment's plot.

use crate::docs::{self, html_escape as escape};
use fmu_core::Model;
use tether_fmu::interface::{table, Tether};

/// Validation cases: (case, reference, tolerance, measured), as measured by
/// tests/python/test_physics.py and test_deployment.py (their printed
/// summary); refreshed by hand when the numbers change. docs/validation.md's
/// table is generated from this one.
pub const VALIDATION: &[(&str, &str, &str, &str)] = &[
    ("1: TSS-1 tension, near-massless tether", "exact radial balance at the simulated radii (37.678 N)", "0.5%", "8e-7 (B), 2e-5 (A)"),
    ("3: heavy tether on the vertical, 100 km Kevlar", "exact radial equilibrium of a continuous extensible string", "1%", "7.5e-8"),
    ("4: Kevlar exercise of seed 000 slide 32", "sigma_max A = 212.1 N at the CM, 3 m Omega^2 l = 203.2 N at the 500 kg end (linear theory)", "2.5%", "+2.2% (expected: +1.5% nonlinear field, +0.6% stretch)"),
    ("elongation", "sum of T_i l_i / EA", "1%", "9e-12"),
    ("5: pitch libration", "2 pi / (sqrt(3) Omega) = 3135.7 s", "1%", "0.38%"),
    ("6: roll libration", "pi / Omega = 2715.6 s", "1%", "0.26%"),
    ("7: bounce, 100 kg tether and 500 kg tip", "beta tan beta = m_t/m_tip: 64.92 s", "3%", "3e-5"),
    ("7: bounce, near-massless tether", "2 pi sqrt(L m_B / EA) = 62.83 s", "3%", "6e-5"),
    ("11: hanging cable, 1 km, 50 kg tip", "rho g (L - s) + m g; elongation 1.2258 m", "1%", "1e-11"),
    ("12: exponential deployment, k = 0.1 Omega", "sin 2 theta = -4k/(3 Omega): -3.83 deg", "0.5 deg", "0.09 deg"),
    ("13: energy over 2 orbits, no damping", "constant", "10 relTol x m_red (Omega L)^2 = 2.7 J", "0.010 J, not secular"),
    ("14: uniform lateral load (electrodynamic, 0.75 A) on a light tether", "mid-point sag L^2 / (8 R), R = T / f (22.94 m)", "5%", "0.4%"),
    ("implicit vs explicit, relTol 1e-8", "each other", "1e-4 of the scale", "2e-6 (tension), 3e-7 (elongation)"),
    ("independent ECI model, DOP853 at rtol 1e-13", "the same equations, integrated separately", "1e-6 of the tension scale", "5e-9 (relTol 1e-10); 2e-5 at the default 1e-6"),
    ("deployment 1 km to 10 km at 1 m/s", "integral of reel.rate; case-12 pitch ODE", "1e-6; 1 deg", "3e-15; 0.16 deg"),
    ("low-tension law, hanging line at 3 tip masses", "seed 001 eq. 1", "1e-5", "7e-12"),
    ("low-tension law, bounce of a 5 kg tip", "2 pi sqrt(m L / (dT/de)) = 11.58 s", "0.5%", "0.12%"),
    ("side force on a hanging body", "turning angle 2 atan(F/(m g))", "1e-4", "2.5e-6"),
    ("along-track thrust, one orbit", "Hill: radial rise 4 pi f / n^2", "2e-3", "2e-4"),
    ("drag on a single body, one orbit", "da/dt = -rho sqrt(mu a) Cd A / m", "2%", "0.16%"),
    ("tether drag at 300 km", "seed 001: 1e-6 to 1e-5 N/m", "range", "3.0e-6 N/m"),
    ("electrodynamic force", "seed 001: ~2e-5 N/m per A; upward current de-orbits", "1e-5 to 5e-5", "2.3-2.7e-5 N/m/A; +10 A: -441 m per orbit"),
    ("break by a thrust pulse, then free flight of B", "two-body orbit of B's state", "0.05 m", "7e-6 m over 1050 s"),
    ("10: subsatellite attitude pendulum, I = 125 kg m^2, d = 0.75 m", "2 pi sqrt(I / (T d)) = 12.81 s", "2%", "0.77% (20 segments), 0.02% (200); 4e-4 against the bead model's lumped node mass"),
    ("rigid-body gravity-gradient pitch libration", "Omega sqrt(3 (Iy - Ix) / Iz): 4957.96 s", "2e-4", "3.8e-5"),
    ("13 with rigid bodies at both ends (full tensors, offsets, rates)", "energy constant (rotational and gravity-gradient terms included)", "1e-5 of the exchanged 8e3 J", "0.009 J (round-off of the 3e12 J total)"),
    ("tension-mode reel, first 10 ms", "reel.speed = (T_A - T_cmd) dt / m_r", "2e-3", "2.7e-4"),
    ("tension-mode reel, brake at 0.7 and 1.3 T_gg", "pays out / reels in", "sign", "+4.7 km / -2.3 km in 600 s"),
    ("Rupp-type deployment 100 m to 20 km, 2 orbits", "within 4 deg of the vertical, below 0.1 m/s (SEDS-2: 4 deg, 0.02 m/s)", "4 deg, 0.1 m/s", "-2.06 deg, 0.017 m/s, L = 20008.0 m"),
    ("tension-mode reel retrieving 1 km to reel.minLength = 500 m at 20 N", "holds at the floor, the run goes on", "1e-9 of the floor", "held at 170 s, 3.1e-7 m below; before: failed at 190 s"),
    ("tension-mode reel whose own segment is cut (5 segments, 43 N)", "holds; two pieces in free flight keep their energy", "1e-9 relative", "3.2e-12; before: failed at 127.8 s at 63 m/s"),
    ("cut stub of 1 km reeled in under uniform gravity at 60 N", "speed <= reel.maxSpeed, acceleration <= reel.maxAcceleration, energy gain <= T_cmd x retrieved + m_r v^2/2", "1e-9 (limits)", "25.0 m/s, held at the floor at 50 s; gain 23.1 kJ <= 56.3 kJ"),
];

/// The validation table as Markdown (docs/validation.md).
pub fn markdown_validation_table() -> String {
    let mut s = String::from("| case | reference | tolerance | measured |\n|---|---|---|---|\n");
    for (case, reference, tol, measured) in VALIDATION {
        s.push_str(&format!("| {case} | {reference} | {tol} | {measured} |\n"));
    }
    s
}

/// The documented variable rows.
pub fn rows() -> Vec<docs::DocRow> {
    docs::rows(&table(), &Tether::identity().type_definitions)
}

const INTRODUCTION: &str = "<h1>Tether: an extensible space tether between two bodies in orbit</h1>
<p>A co-simulation unit of a perfectly flexible, extensible, massive tether between two end bodies, for GNC and systems engineers designing tethered missions (deployers, electrodynamic tethers, de-orbit). The tether is a lumped-mass chain of <code>tether.segments</code> segments; each segment's tension is <code>T = max(0, EA e + c de/dt)</code> for strain <code>e &gt; 0</code> and zero when slack (or the low-tension law of <code>tether.kappa</code>), and it severs at <code>tether.breakingTension</code>. The end bodies are point masses or rigid bodies with attitude (<code>endA.rigid</code>, <code>endB.rigid</code>: inertia, attachment offset, gravity-gradient torque, torque inputs), pushed by thrust inputs. Gravity is central (point mass plus J2) or uniform; drag of an exponential atmosphere and the electrodynamic force of a tether current act on the segments. Body A may be prescribed on its Kepler orbit (<code>endA.fixed</code>). A reel at A pays out or retrieves tether at the input rate <code>reel.rate</code>, or under a braking tension <code>reel.tensionCommand</code> (<code>reel.mode</code>), conserving mass and momentum (payout thrust included) and inserting or removing nodes at the reel.</p>
<h2>Equations</h2><pre>m_i x_i'' = T_i u_i - T_(i-1) u_(i-1) + m_i g(r_i) + f_i      (lumped masses, half a segment each side)
T_i = max(0, EA (|x_(i+1) - x_i| / l_i - 1) + c de_i/dt)  when stretched, else 0
reel: dl_0/dt = reel.rate (or m_r s'' = T_0 - T_cmd); thrust -rho s'^2 u_0 on A
</pre>
<p>States are carried relative to the centre of mass, which is carried relative to an analytic Kepler orbit (Encke), all in that orbit's rotating frame, so stretches of centimetres keep their digits 7000 km from the Earth's centre. The default integrator is SDIRK4 (Hairer-Wanner, L-stable, order 4, embedded order 3) with a simplified Newton iteration whose block-tridiagonal matrix is solved in O(N) by block Thomas; Dormand-Prince 5(4) is the explicit alternative. Both sub-step inside each communication step to <code>solver.relTol</code> or to the tolerance of the experiment.</p>
";

/// `documentation/index.html` of the FMU.
pub fn index_html() -> String {
    let mut h = docs::html_head("Tether FMU");
    h.push_str(INTRODUCTION);
    h.push_str("<h2>Variables</h2>\n");
    h.push_str(&docs::html_table(&rows()));
    h.push_str("<h2>Default experiment</h2>\n<p>One orbit of the default scenario, computed by this build when it was packaged (<code>default_experiment.svg</code>).</p>\n<img src=\"default_experiment.svg\" alt=\"tension at both ends, elongation, pitch and roll over one orbit of the default experiment\" width=\"760\">\n<h2>Validation</h2>\n<table><tr><th>case</th><th>reference</th><th>tolerance</th><th>measured</th></tr>\n");
    for (case, reference, tol, measured) in VALIDATION {
        h.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(case),
            escape(reference),
            escape(tol),
            escape(measured)
        ));
    }
    h.push_str("</table>\n</body></html>\n");
    h
}
