//! Linear analysis of the tether about its current state: the state
//! matrix of the simulated equations ([`linear`]) and its modes
//! ([`modes`]), the subject of seed 001 (docs/physics.md section 9).

pub mod deflation;
pub mod linear;
pub mod matfile;
pub mod modes;
pub mod shift_invert;
pub mod state_space;
pub mod trim;

use crate::model::outputs::ModesOutputs;
use crate::model::Simulation;
use linear::{Jacobian, Reduction, StateMatrix};
use modes::Spectrum;
use state_space::StateSpace;

pub use crate::model::params::AnalysisParams;

/// The largest state (twice the coordinates) whose modes outputs come
/// from a dense eigen-decomposition: 60 states, 5 segments. Larger states
/// go to the Krylov-Schur iteration on O(N) operators (module
/// [`shift_invert`]), which finds the lowest modes; it is the faster from
/// about 10 segments on (measured at 20 segments, `cargo bench --bench
/// solver -- modes`: 3.5 ms against 7.0 ms for faer's dense decomposition
/// of the 120 x 120 matrix, 5.4 ms of it for the eigenvalues alone). The
/// exported model is always decomposed densely (every mode).
pub const DENSE_STATES: usize = 60;

/// The most modes the Krylov path gives where the dense decomposition is
/// affordable ([`DENSE_MANY_STATES`]): up to 12 it agrees with the dense
/// decomposition to 1e-7 on every test system at every mesh; beyond, the
/// deflated runs (module [`deflation`]) agree to 1e-7 on the default orbit
/// and the rigid ends at 20, 100 and 400 segments, but one mode of an
/// exactly degenerate swing pair of the 100-segment hanging cable (the
/// 20th in-plane, at 452 rad/s) came 1.9e-6 off.
pub const KRYLOV_EXACT_MODES: usize = 12;

/// The largest state whose modes come from the dense decomposition when
/// more than [`KRYLOV_EXACT_MODES`] are asked for: 600 states, 100
/// segments, where the decomposition with eigenvectors takes 0.3 to 0.6 s,
/// about what 48 modes by deflated Krylov-Schur runs take (at 400 segments
/// it takes 10 to 17 s against 1 s: docs/linear-analysis.md).
pub const DENSE_MANY_STATES: usize = 600;

/// The largest state analysed at all: 240 000 states (20 000 segments),
/// about 200 MB of Krylov vectors.
pub const MAX_STATES: usize = 240_000;

/// Why the modes of the current state cannot be given.
fn unavailable(sim: &Simulation) -> Option<String> {
    let sys = &sim.system;
    if let Some(s) = sys.broken_segment() {
        return Some(format!("the tether is broken (segment {})", s + 1));
    }
    let slack: Vec<usize> = (0..sys.segments())
        .filter(|&s| sys.segment_state(s, sim.t, &sim.q, &sim.p).tension <= 0.0)
        .collect();
    if let Some(&first) = slack.first() {
        return Some(format!(
            "{} of {} segments are slack (the first: segment {}); a slack tether has no linear model",
            slack.len(),
            sys.segments(),
            first + 1
        ));
    }
    None
}

/// The largest state exported (dense matrices): 2400 states, 400
/// segments, 46 MB for `A`.
pub const EXPORT_STATES: usize = 2400;

/// The linear model of `sim` at its current state and its spectrum (every
/// eigenvalue: the model is dense), or why there is none.
pub fn linear_model(sim: &Simulation) -> Result<(StateSpace, Spectrum), String> {
    let t = sim.t;
    let fail = |why: String| format!("t = {t} s: no linear model: {why}");
    if let Some(why) = unavailable(sim) {
        return Err(fail(why));
    }
    let (sys, q, p) = (&sim.system, &sim.q, &sim.p);
    let states = 2 * Reduction::new(sys, t, q, p).n();
    if states > EXPORT_STATES {
        return Err(fail(format!(
            "its state has {states} coordinates, beyond the {EXPORT_STATES} of a dense export"
        )));
    }
    let lin = StateMatrix::new(sys, t, q, p);
    let spectrum = modes::spectrum(sys, q, &lin).map_err(fail)?;
    Ok((StateSpace::new(sim, lin), spectrum))
}

/// Write the linear model of `sim` at its current state to the MAT-file
/// `path` (module [`state_space`]); nothing is left behind on failure.
pub fn export(sim: &Simulation, path: &std::path::Path) -> Result<(), String> {
    let (model, spectrum) = linear_model(sim)?;
    model.export(&spectrum, path)
}

/// The modes of `sim` at its current state, as the FMU reports them, or
/// why there are none.
pub fn modes_outputs(sim: &Simulation) -> Result<ModesOutputs, String> {
    let (t, count) = (sim.t, sim.params.analysis.modes_count());
    let fail = |why: String| format!("t = {t} s: no linear analysis: {why}");
    if let Some(why) = unavailable(sim) {
        return Err(fail(why));
    }
    let (sys, q, p) = (&sim.system, &sim.q, &sim.p);
    let basis = Reduction::new(sys, t, q, p);
    let states = 2 * basis.n();
    let dense =
        states <= DENSE_STATES || (count > KRYLOV_EXACT_MODES && states <= DENSE_MANY_STATES);
    let spectrum = if dense {
        let lin = StateMatrix::new(sys, t, q, p);
        modes::spectrum(sys, q, &lin)
    } else if states <= MAX_STATES {
        let jac = Jacobian::new(sys, t, q, p);
        modes::lowest_spectrum(sys, q, &basis, &jac, count)
    } else {
        Err(format!(
            "its state has {states} coordinates, beyond the {MAX_STATES} analysed"
        ))
    }
    .map_err(fail)?;
    let mut out = ModesOutputs {
        fastest_period: spectrum.fastest_period(),
        explicit_step: if spectrum.explicit_step.is_finite() {
            spectrum.explicit_step
        } else {
            0.0
        },
        ..ModesOutputs::none(t, count)
    };
    for (k, m) in spectrum.modes.iter().take(count).enumerate() {
        out.period[k] = m.period;
        out.damping[k] = m.damping;
        out.kind[k] = m.kind as i32;
        out.order[k] = m.order as i32;
    }
    Ok(out)
}
