//! Linear analysis of the tether about its current state: the state
//! matrix of the simulated equations ([`linear`]) and its modes
//! ([`modes`]), the subject of seed 001 (PHYSICS.md section 9).

pub mod linear;
pub mod modes;

use crate::model::outputs::{ModesOutputs, MODES};
use crate::model::Simulation;
use linear::StateMatrix;

/// The largest state (twice the coordinates) decomposed densely: 2400
/// states, 400 segments, about a second of CPU.
pub const DENSE_LIMIT: usize = 2400;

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

/// The modes of `sim` at its current state, as the FMU reports them, or
/// why there are none.
pub fn modes_outputs(sim: &Simulation) -> Result<ModesOutputs, String> {
    let t = sim.t;
    let fail = |why: String| format!("t = {t} s: no linear analysis: {why}");
    if let Some(why) = unavailable(sim) {
        return Err(fail(why));
    }
    let lin = StateMatrix::new(&sim.system, t, &sim.q, &sim.p);
    if lin.a.nrows() > DENSE_LIMIT {
        return Err(fail(format!(
            "its state has {} coordinates, beyond the {DENSE_LIMIT} of the dense eigen-decomposition",
            lin.a.nrows()
        )));
    }
    let spectrum = modes::spectrum(&sim.system, &sim.q, &lin).map_err(fail)?;
    let mut out = ModesOutputs {
        time: t,
        fastest_period: spectrum.fastest_period(),
        explicit_step: if spectrum.explicit_step.is_finite() {
            spectrum.explicit_step
        } else {
            0.0
        },
        ..ModesOutputs::default()
    };
    for (k, m) in spectrum.modes.iter().take(MODES).enumerate() {
        out.period[k] = m.period;
        out.damping[k] = m.damping;
        out.kind[k] = m.kind as i32;
        out.order[k] = m.order as i32;
    }
    Ok(out)
}
