//! The relative equilibrium (trim) of the tether under its present inputs:
//! the state at rest in the CM's orbital frame where every acceleration of
//! the simulated equations vanishes. It includes the curved shape under a
//! lateral load (the electrodynamic force of a constant current, drag),
//! the end bodies' attitudes, and the deployed length at which a
//! tension-mode reel's tether pulls exactly its braking tension.
//!
//! Newton's method on the reduced coordinates of [`super::linear`]: each
//! step solves `A y = -f` with the shift-invert operator at `sigma = 0`
//! (one O(N) bordered solve; module [`super::shift_invert`]), with the
//! rates held at zero, so that the CM stays where it is. A step is limited
//! to a tenth of the shortest segment, which keeps the iteration on taut
//! segments from a straight start. It stops when a step moves no node by
//! more than 1e-10 of the tether's length.
//!
//! In an eccentric orbit there is no relative equilibrium: the trim is the
//! quasi-static shape at that instant. A reel paying out at a given rate
//! has none either, and is refused.

use super::linear::{Jacobian, Reduction};
use super::shift_invert::ShiftInvert;
use crate::model::system::TetherSystem;
use crate::solver::Vec3;

/// Newton iterations allowed.
pub const MAX_ITERATIONS: usize = 40;

/// What a converged trim took.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trim {
    /// Newton iterations.
    pub iterations: usize,
    /// The largest node displacement of the last step (m).
    pub last_step: f64,
}

/// The largest relative acceleration of the projected, reduced residual
/// `S P f` and that residual (m/s^2; displacements' rates are zero).
fn residual(sys: &TetherSystem, basis: &Reduction, t: f64, q: &[Vec3], p: &[Vec3]) -> Vec<f64> {
    let mut acc = vec![Vec3::zeros(); q.len()];
    sys.acceleration(t, q, p, &mut acc);
    let nf = basis.full.len();
    let mut x = vec![0.0; 2 * nf];
    for (k, c) in basis.full.iter().enumerate() {
        x[nf + k] = acc[c.block][c.axis];
    }
    basis.project(&mut x);
    basis.select(&x)
}

/// The Newton matrix of the static problem: the shift-invert operator at
/// sigma = 0, whose position block is the stiffness K = da/dq. Where that
/// is singular (a slack line has no lateral stiffness: a start with zero
/// tension, such as a free line under uniform gravity, whose straight start
/// carries none), the operator at sigma = sqrt(|f|_inf / (0.1 ds)), whose
/// position block is K + sigma D - sigma^2: a pseudo-transient step (a
/// backward-Euler step of 1 / sigma) that moves an unstiffened node along
/// its acceleration by about a tenth of the shortest segment `shortest`,
/// until the line is taut and the plain Newton step takes over.
fn newton_matrix<'a>(
    basis: &'a Reduction,
    jac: &'a Jacobian,
    residual: &[f64],
    shortest: f64,
) -> Result<ShiftInvert<'a>, String> {
    ShiftInvert::new(basis, jac, 0.0).or_else(|_| {
        let worst = residual.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let sigma = (worst / (0.1 * shortest)).sqrt();
        if !(sigma.is_finite() && sigma > 0.0) {
            return Err(format!(
                "the acceleration {worst:e} m/s2 gives no pseudo-time step"
            ));
        }
        ShiftInvert::new(basis, jac, sigma)
    })
}

/// Move `(q, p)` onto the relative equilibrium of `sys` at time `t` (s).
/// On failure `(q, p)` are left as they were and the message says why.
pub fn trim(sys: &TetherSystem, t: f64, q: &mut [Vec3], p: &mut [Vec3]) -> Result<Trim, String> {
    if sys.tension_reel().is_none() && sys.input(crate::model::inputs::Input::ReelRate) != 0.0 {
        return Err("a reel paying out at a given reel.rate has no relative equilibrium".into());
    }
    let (q0, p0) = (q.to_vec(), p.to_vec());
    let undo = |q: &mut [Vec3], p: &mut [Vec3], why: String| {
        q.copy_from_slice(&q0);
        p.copy_from_slice(&p0);
        Err(why)
    };
    for v in p.iter_mut().skip(1) {
        *v = Vec3::zeros();
    }
    let length: f64 = (0..sys.segments())
        .map(|s| sys.segment_length(s, t, q, p))
        .sum();
    for iteration in 1..=MAX_ITERATIONS {
        let shortest = sys.shortest_segment(t, q, p);
        let basis = Reduction::new(sys, t, q, p);
        let jac = Jacobian::new(sys, t, q, p);
        let f = residual(sys, &basis, t, q, p);
        let op = match newton_matrix(&basis, &jac, &f, shortest) {
            Ok(op) => op,
            Err(e) => return undo(q, p, format!("the trim's Newton matrix is singular ({e})")),
        };
        let minus_f: Vec<f64> = f.iter().map(|v| -v).collect();
        let step = basis.expand(&op.solve(&minus_f));
        let nf = basis.full.len();
        let largest = step[..nf].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        if !largest.is_finite() {
            return undo(q, p, "the trim's Newton step is not finite".into());
        }
        let scale = if largest > 0.1 * shortest {
            0.1 * shortest / largest
        } else {
            1.0
        };
        for (k, c) in basis.full.iter().enumerate() {
            q[c.block][c.axis] += scale * step[k];
        }
        if scale == 1.0 && largest <= 1e-10 * length {
            return Ok(Trim {
                iterations: iteration,
                last_step: largest,
            });
        }
    }
    undo(
        q,
        p,
        format!("the trim did not converge in {MAX_ITERATIONS} Newton iterations"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Params, Simulation};

    /// From the straight stretched start, the trim of the default system
    /// with a 2 A current (J2 off) converges quadratically: a second trim
    /// from the trimmed state stops after its first Newton step, which
    /// moves no node by more than 1e-10 of the length (2 um); and its
    /// residual accelerations are at round-off (node offsets of 1e4 m
    /// carry 1e-12 m, a stiffness EA / (l m) = 20 1/s^2 turns that into
    /// 2e-11 m/s^2; measured below 1e-10).
    #[test]
    fn the_default_system_trims_to_rest() {
        let params = Params::default().with(|p| p.physics.planet.j2 = 0.0);
        let mut sim = Simulation::new(&params, 0.0, 0.0, 1e-6).expect("valid");
        sim.set_current(2.0);
        let (mut q, mut p) = (sim.q.clone(), sim.p.clone());
        let report = trim(&sim.system, 0.0, &mut q, &mut p).expect("converges");
        assert!(report.iterations <= 10, "{report:?}");
        let again = trim(&sim.system, 0.0, &mut q, &mut p).expect("converges");
        assert_eq!(again.iterations, 1, "{again:?}");
        let basis = Reduction::new(&sim.system, 0.0, &q, &p);
        let f = residual(&sim.system, &basis, 0.0, &q, &p);
        let worst = f.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        assert!(worst < 1e-9, "{worst:e} after {report:?}");
        // The current bows the line: its midpoint leaves the straight line.
        let n = sim.system.segments();
        let (a, b, mid) = (q[1], q[n + 1], q[n / 2 + 1]);
        let line = (b - a).normalize();
        let off = (mid - a) - line * (mid - a).dot(&line);
        assert!(off.norm() > 1.0, "{off:?}");
    }

    /// A free line held out horizontally under uniform gravity by its end
    /// thrusts starts unstretched, in free fall: no tension, a singular
    /// stiffness. The pseudo-transient steps take it taut, then Newton's
    /// to the parabola of its weight, mid sag w L^2 / (8 T) (the nodes of a
    /// chain under equal loads at equal spacing lie on it; the slope's
    /// square, 6e-4 here, bounds the difference).
    #[test]
    fn a_slack_start_trims_to_the_sagged_line() {
        use crate::model::inputs::Input;
        use crate::model::params::GravityModel;
        use crate::model::End;
        let (g, rho, l, pull) = (9.80665, 0.005, 100.0, 49.0);
        let params = Params::default().with(|p| {
            let phys = &mut p.physics;
            phys.gravity.model = GravityModel::Uniform;
            phys.tether.length = l;
            phys.tether.linear_density = rho;
            phys.tether.material.ea = 1e5;
            phys.tether.material.damping = 0.0;
            phys.tether.segments = 10;
            phys.initial.pitch = 0.5 * std::f64::consts::PI;
            phys.initial.deploy_up = false;
            phys.ends[End::A].mass = 1e3;
            phys.ends[End::B].mass = 2.5;
        });
        let mut sim = Simulation::new(&params, 0.0, 0.0, 1e-6).expect("valid");
        let half_line = 0.5 * rho * l * g;
        for (end, along, mass) in [(End::A, pull, 1e3), (End::B, -pull, 2.5)] {
            sim.system.set_input(Input::Thrust(end, 1), along);
            sim.system
                .set_input(Input::Thrust(end, 0), mass * g + half_line);
        }
        let (mut q, mut p) = (sim.q.clone(), sim.p.clone());
        let start = Reduction::new(&sim.system, 0.0, &q, &p);
        let jac = Jacobian::new(&sim.system, 0.0, &q, &p);
        assert!(
            ShiftInvert::new(&start, &jac, 0.0).is_err(),
            "the start is not slack"
        );
        let report = trim(&sim.system, 0.0, &mut q, &mut p).expect("converges");
        let n = sim.system.segments();
        let (a, b, mid) = (q[1], q[n + 1], q[n / 2 + 1]);
        let sag = (a + b) * 0.5 - mid;
        let expected = rho * g * l * l / (8.0 * pull);
        assert!(
            (sag.z / expected - 1.0).abs() < 2e-3 && sag.x.abs() < 1e-3 * expected,
            "sag {sag:?} against {expected} m after {report:?}"
        );
    }
}
