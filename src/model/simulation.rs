//! One simulation run: the parameters, the system, the state and the
//! driver that integrates it between communication points. The step loop
//! belongs to the driver ([`crate::solver::driver`]); what the tether does
//! between steps is in [`events`](super::events).
//!
//! ## The integrators on the tether
//!
//! - `solver.method = implicit` (SDIRK4) is the default: the tether's axial
//!   modes are stiff, and the explicit method's step is bounded by the
//!   fastest of them (PHYSICS.md eq. 8), however little it moves; the
//!   explicit method suits soft tethers with few segments.
//! - SDIRK4 re-evaluates a Jacobian it keeps after 10 attempts. Measured on
//!   case 13 with rigid bodies at both ends (relTol 1e-9): Jacobians kept for
//!   hundreds of steps let the energy drift by 0.059 J, every 10 steps by
//!   0.009 J, as with a fresh one each step; on the seed-002 case the
//!   refresh costs 1221 Jacobians instead of 22.
//! - The slack kink: when a stage's Newton iteration stops converging
//!   (typically a slack segment became taut, or the reverse), SDIRK4 takes
//!   the Jacobian once at the current iterate before the step is cut.
//! - SDIRK4's Newton unknown is the stage's position increment, not the
//!   position: node offsets of ~1e4 m would otherwise put their round-off
//!   into the stage velocities at small steps and tight tolerances.

use super::events::StepEvents;
use super::init::initial_state;
use super::orbit::KeplerOrbit;
use super::outputs::{self, Outputs};
use super::params::{automatic_max_steps, Params, SolverMethod, Value, PARAMETERS};
use super::snapshot::{Reader, Writer};
use super::system::{End, Reference, TetherSystem};
use crate::solver::step_control::StepControl;
use crate::solver::{Driver, Failure, Method, Settings, SolverStats, State, Vec3};
use nalgebra::{Quaternion, UnitQuaternion};

/// Tag and layout version of the saved simulation state; bump the number
/// whenever `save` writes something different.
const STATE_TAG: &[u8; 8] = b"TSIM0006";

/// What happened during one `advance`.
#[derive(Clone, Debug, Default)]
pub struct AdvanceReport {
    /// Solver counters for this advance only.
    pub stats: SolverStats,
    /// Nodes inserted and removed at the reel.
    pub inserted: u32,
    pub removed: u32,
    /// Discrete events to log (time-stamped).
    pub events: Vec<String>,
    /// Warnings to log.
    pub warnings: Vec<String>,
    /// The tether broke during this advance.
    pub broke: bool,
}

/// A simulation that could not reach the requested time.
#[derive(Clone, Debug, PartialEq)]
pub struct SolverFailure {
    /// Time reached (s); the state is valid there.
    pub t: f64,
    pub message: String,
}

/// The tether simulation.
#[derive(Clone, Debug)]
pub struct Simulation {
    pub params: Params,
    pub system: TetherSystem,
    /// Time (s).
    pub t: f64,
    pub q: Vec<Vec3>,
    pub p: Vec<Vec3>,
    /// Commanded reel rate (m/s), the `reel.rate` input.
    pub reel_rate_input: f64,
    /// Relative tolerance in use.
    pub rel_tol: f64,
    /// The integrators, the step control and the solver counters.
    pub driver: Driver,
    /// The retrieval stop at `reel.minLength` has been reported.
    pub min_length_warned: bool,
    outputs: Outputs,
    /// An input changed since `outputs` was computed.
    outputs_stale: bool,
}

impl Simulation {
    /// Validate `params` and build the initial state at `t0` (s).
    pub fn new(params: &Params, t0: f64, reel_rate: f64, rel_tol: f64) -> Result<Self, String> {
        params.validate()?;
        let init = initial_state(params, t0, reel_rate)?;
        let mut sim = Simulation {
            params: params.clone(),
            system: init.system,
            t: t0,
            q: init.q,
            p: init.p,
            reel_rate_input: reel_rate,
            rel_tol,
            driver: Driver::default(),
            min_length_warned: false,
            outputs: Outputs::default(),
            outputs_stale: true,
        };
        sim.refresh_outputs();
        Ok(sim)
    }

    /// Outputs at the current time.
    pub fn outputs(&mut self) -> &Outputs {
        if self.outputs_stale {
            self.refresh_outputs();
        }
        &self.outputs
    }

    /// Solver counters since the start of the run.
    pub fn stats(&self) -> SolverStats {
        self.driver.stats
    }

    fn refresh_outputs(&mut self) {
        self.outputs_stale = false;
        self.outputs = outputs::compute(
            &self.system,
            self.params.planet_radius,
            self.t,
            &self.q,
            &self.p,
        );
        let stats = &self.driver.stats;
        self.outputs.solver_steps = i32::try_from(stats.steps).unwrap_or(i32::MAX);
        self.outputs.solver_rejected = i32::try_from(stats.rejected).unwrap_or(i32::MAX);
    }

    /// Integrate to `t_end` (s).
    pub fn advance(&mut self, t_end: f64) -> Result<AdvanceReport, SolverFailure> {
        let mut report = AdvanceReport::default();
        let start_stats = self.driver.stats;
        let settings = self.settings();
        let mut events = StepEvents::new(
            &self.params,
            &mut self.system,
            self.reel_rate_input,
            &mut self.min_length_warned,
            &mut report,
        );
        let state = State {
            t: &mut self.t,
            q: &mut self.q,
            p: &mut self.p,
        };
        let result = self.driver.advance(&mut events, state, t_end, &settings);
        self.system.t_ref = self.t;
        self.refresh_outputs();
        report.stats = self.driver.stats.since(&start_stats);
        match result {
            Ok(()) => Ok(report),
            Err(failure) => Err(SolverFailure {
                t: self.t,
                message: self.failure_message(failure, t_end),
            }),
        }
    }

    /// The driver's settings for the next advance. The implicit method is
    /// the default: the tether's axial modes are stiff (PHYSICS.md eq. 8
    /// bounds the explicit method's step by the fastest of them), which the
    /// explicit method suits only for soft tethers with few segments.
    fn settings(&self) -> Settings {
        Settings {
            method: match self.params.solver_method {
                SolverMethod::Implicit => Method::Implicit,
                SolverMethod::Explicit => Method::Explicit,
            },
            rtol: self.rel_tol,
            max_attempts: self.max_steps(),
            max_first_step: self.system.error_scales.max_first_step(),
        }
    }

    /// Internal step attempts allowed in one communication step
    /// (`solver.maxSteps`).
    pub fn max_steps(&self) -> u64 {
        match self.params.solver_max_steps {
            n if n > 0 => n as u64,
            _ => automatic_max_steps(self.q.len()),
        }
    }

    /// The message of a failed advance to `t_end` (s).
    fn failure_message(&self, failure: Failure, t_end: f64) -> String {
        match failure {
            Failure::TooManyAttempts { t, limit } => self.too_many_steps(limit, t, t_end),
            Failure::StepTooSmall { .. } => failure.to_string(),
        }
    }

    /// Why a communication step to `t_end` (s) ran out of steps at `t` (s),
    /// and what to do about it.
    fn too_many_steps(&self, max_steps: u64, t: f64, t_end: f64) -> String {
        let limit = if self.params.solver_max_steps > 0 {
            format!("solver.maxSteps = {max_steps}")
        } else {
            format!(
                "solver.maxSteps = 0: automatic, {max_steps} for {} nodes",
                self.q.len()
            )
        };
        let advice = match self.params.solver_method {
            SolverMethod::Explicit => {
                "; the explicit integrator's step is bounded by the tether's fastest axial mode: \
                 solver.method = implicit (1) is not"
            }
            SolverMethod::Implicit => "",
        };
        format!(
            "{max_steps} internal step attempts ({limit}) reached t = {t} s of the step to {t_end} s; \
             raise solver.maxSteps or take shorter communication steps{advice}"
        )
    }

    /// Set the braking tension commanded to a tension-mode reel (N).
    pub fn set_reel_tension(&mut self, command: f64) {
        if let Some(reel) = self.system.tension_reel.as_mut() {
            reel.command = command;
        }
    }

    /// Set the torque on a rigid end body (N m, body axes).
    pub fn set_torque(&mut self, end: End, torque: Vec3) {
        let body = match end {
            End::A => self.system.rigid_a.as_mut(),
            End::B => self.system.rigid_b.as_mut(),
        };
        if let Some(body) = body {
            body.torque = torque;
        }
    }

    /// Set the thrust on A and on B (N), components radial, along-track and
    /// normal in the CM's orbital frame.
    pub fn set_thrust(&mut self, on_b: bool, thrust: Vec3) {
        if on_b {
            self.system.thrust_b = thrust;
        } else {
            self.system.thrust_a = thrust;
        }
        self.outputs_stale = true;
    }

    /// Set the tether current (A), positive from A towards B.
    pub fn set_current(&mut self, current: f64) {
        self.system.environment.current = current;
        self.outputs_stale = true;
    }

    /// Set the commanded reel rate (m/s).
    pub fn set_reel_rate(&mut self, rate: f64) {
        self.reel_rate_input = rate;
    }

    /// Serialize the complete state.
    pub fn save(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(STATE_TAG);
        let mut w = Writer { out };
        for spec in PARAMETERS {
            match (spec.get)(&self.params) {
                Value::Real(x) => w.f64(x),
                Value::Integer(i) | Value::Enumeration(i) => w.u64(i as i64 as u64),
                Value::Boolean(b) => w.bool(b),
            }
        }
        w.f64(self.t);
        w.f64(self.reel_rate_input);
        w.vec3(&self.system.thrust_a);
        w.vec3(&self.system.thrust_b);
        w.f64(self.system.environment.current);
        w.u64(self.system.broken_segment.map_or(0, |s| s as u64 + 1));
        w.f64(self.rel_tol);
        w.bool(self.min_length_warned);
        w.f64(self.driver.control.next.unwrap_or(-1.0));
        w.f64(self.driver.control.last_error);
        let s = &self.driver.stats;
        for c in [
            s.steps,
            s.rejected,
            s.rhs_evaluations,
            s.jacobians,
            s.newton_iterations,
            s.newton_failures,
        ] {
            w.u64(c);
        }
        let sys = &self.system;
        w.f64(sys.mass_a_body);
        w.f64(sys.t_ref);
        w.f64(sys.reel_rate);
        w.f64s(&sys.seg_len);
        match sys.reference {
            Reference::Kepler(k) => {
                w.bool(true);
                w.vec3(&k.r0);
                w.vec3(&k.v0);
                w.f64(k.epoch);
            }
            Reference::Fixed => w.bool(false),
        }
        if let Some(reel) = sys.tension_reel {
            w.f64(reel.command);
            w.bool(reel.locked);
        }
        for body in [&sys.rigid_a, &sys.rigid_b].into_iter().flatten() {
            w.vec3(&body.torque);
            let c = body.reference.quaternion().coords;
            w.f64s(&[c.w, c.x, c.y, c.z]);
        }
        w.vec3s(&self.q);
        w.vec3s(&self.p);
        w.f64s(&self.driver.carried());
    }

    /// Restore a state written by [`Simulation::save`].
    pub fn load(bytes: &[u8]) -> Result<Self, String> {
        let Some(bytes) = bytes.strip_prefix(STATE_TAG) else {
            return Err(format!(
                "saved simulation state does not start with {:?}: it comes from another version of the model",
                String::from_utf8_lossy(STATE_TAG)
            ));
        };
        let mut r = Reader::new(bytes);
        let params = read_params(&mut r)?;
        let saved = SavedRun::read(&mut r, &params)?;
        r.finish()?;
        saved.check()?;
        let mut sim = Simulation::new(&params, 0.0, 0.0, saved.rel_tol)
            .map_err(|e| format!("saved state cannot be rebuilt: {e}"))?;
        saved.restore_system(&mut sim.system);
        sim.driver.restore_carried(&saved.carried, saved.q.len())?;
        sim.t = saved.t;
        sim.q = saved.q;
        sim.p = saved.p;
        sim.reel_rate_input = saved.reel_rate_input;
        sim.min_length_warned = saved.min_length_warned;
        sim.driver.control = StepControl {
            next: if saved.next > 0.0 {
                Some(saved.next)
            } else {
                None
            },
            last_error: saved.last_error,
        };
        let [steps, rejected, rhs, jac, newton, nfail] = saved.counters;
        sim.driver.stats = SolverStats {
            steps,
            rejected,
            rhs_evaluations: rhs,
            jacobians: jac,
            newton_iterations: newton,
            newton_failures: nfail,
        };
        sim.refresh_outputs();
        Ok(sim)
    }
}

/// The parameters at the head of a saved state, validated.
fn read_params(r: &mut Reader) -> Result<Params, String> {
    let mut params = Params::default();
    for spec in PARAMETERS {
        let v = match spec.default {
            Value::Real(_) => Value::Real(r.f64()?),
            Value::Integer(_) => Value::Integer(r.u64()? as i64 as i32),
            Value::Enumeration(_) => Value::Enumeration(r.u64()? as i64 as i32),
            Value::Boolean(_) => Value::Boolean(r.bool()?),
        };
        (spec.set)(&mut params, v);
    }
    params
        .validate()
        .map_err(|e| format!("saved state holds invalid parameters: {e}"))?;
    Ok(params)
}

/// Everything a saved state holds after the parameters, in the order
/// [`Simulation::save`] writes it: what does not follow from the
/// parameters.
struct SavedRun {
    t: f64,
    reel_rate_input: f64,
    thrust_a: Vec3,
    thrust_b: Vec3,
    current: f64,
    /// The broken segment plus one; 0 when whole.
    broken: u64,
    rel_tol: f64,
    min_length_warned: bool,
    /// The controller's next step (s); not positive: none yet.
    next: f64,
    last_error: f64,
    /// Steps, rejected, RHS evaluations, Jacobians, Newton iterations and
    /// Newton failures.
    counters: [u64; 6],
    mass_a_body: f64,
    t_ref: f64,
    reel_rate: f64,
    seg_len: Vec<f64>,
    reference: Reference,
    /// The tension-mode reel's command (N) and lock.
    reel: Option<(f64, bool)>,
    /// Torque (N m) and reference attitude of each rigid body, A first.
    bodies: Vec<(Vec3, UnitQuaternion<f64>)>,
    q: Vec<Vec3>,
    p: Vec<Vec3>,
    /// What the integrators carry ([`Driver::carried`]).
    carried: Vec<f64>,
}

impl SavedRun {
    /// Read the run of a saved state whose parameters are `params`.
    fn read(r: &mut Reader, params: &Params) -> Result<Self, String> {
        let t = r.f64()?;
        let reel_rate_input = r.f64()?;
        let (thrust_a, thrust_b) = (r.vec3()?, r.vec3()?);
        let current = r.f64()?;
        let broken = r.u64()?;
        let rel_tol = r.f64()?;
        let min_length_warned = r.bool()?;
        let next = r.f64()?;
        let last_error = r.f64()?;
        let mut counters = [0u64; 6];
        for c in counters.iter_mut() {
            *c = r.u64()?;
        }
        let mass_a_body = r.f64()?;
        let t_ref = r.f64()?;
        let reel_rate = r.f64()?;
        let seg_len = r.f64s()?;
        let reference = if r.bool()? {
            let (r0, v0, epoch) = (r.vec3()?, r.vec3()?, r.f64()?);
            Reference::Kepler(KeplerOrbit {
                mu: params.planet_mu,
                r0,
                v0,
                epoch,
            })
        } else {
            Reference::Fixed
        };
        let reel = if params.reel_tension_mode {
            Some((r.f64()?, r.bool()?))
        } else {
            None
        };
        let bodies = read_bodies(r, params)?;
        Ok(SavedRun {
            t,
            reel_rate_input,
            thrust_a,
            thrust_b,
            current,
            broken,
            rel_tol,
            min_length_warned,
            next,
            last_error,
            counters,
            mass_a_body,
            t_ref,
            reel_rate,
            seg_len,
            reference,
            reel,
            bodies,
            q: r.vec3s()?,
            p: r.vec3s()?,
            carried: r.f64s()?,
        })
    }

    /// The numbers must fit together and be finite (the bytes come from the
    /// host).
    fn check(&self) -> Result<(), String> {
        let n = self.seg_len.len();
        let blocks = n + 2 + self.reel.iter().count() + self.bodies.len();
        if n == 0 || self.q.len() != blocks || self.p.len() != blocks {
            return Err(format!(
                "saved state is inconsistent: {n} segments but {} positions and {} velocities",
                self.q.len(),
                self.p.len()
            ));
        }
        let (ta, tb) = (&self.thrust_a, &self.thrust_b);
        let finite = [
            self.t,
            self.reel_rate_input,
            ta.x,
            ta.y,
            ta.z,
            tb.x,
            tb.y,
            tb.z,
            self.current,
            self.rel_tol,
            self.last_error,
            self.mass_a_body,
            self.t_ref,
            self.reel_rate,
            self.reel.map_or(0.0, |r| r.0),
        ]
        .iter()
        .chain(self.seg_len.iter())
        .chain(self.q.iter().chain(self.p.iter()).flat_map(|v| v.iter()))
        .all(|x| x.is_finite());
        if !finite
            || self.seg_len.iter().any(|&l| l.is_nan() || l <= 0.0)
            || self.rel_tol.is_nan()
            || self.rel_tol <= 0.0
        {
            return Err("saved state holds non-finite or non-positive values".to_string());
        }
        Ok(())
    }

    /// Put what does not follow from the parameters into `sys`, built from
    /// them.
    fn restore_system(&self, sys: &mut TetherSystem) {
        sys.mass_a_body = self.mass_a_body;
        sys.seg_len.clone_from(&self.seg_len);
        sys.reference = self.reference;
        sys.t_ref = self.t_ref;
        sys.reel_rate = self.reel_rate;
        sys.environment.current = self.current;
        sys.broken_segment = if self.broken == 0 {
            None
        } else {
            Some((self.broken - 1) as usize)
        };
        sys.thrust_a = self.thrust_a;
        sys.thrust_b = self.thrust_b;
        if let (Some(state), Some((command, locked))) = (sys.tension_reel.as_mut(), self.reel) {
            state.command = command;
            state.locked = locked;
        }
        let mut saved = self.bodies.iter();
        for body in [sys.rigid_a.as_mut(), sys.rigid_b.as_mut()]
            .into_iter()
            .flatten()
        {
            if let Some(&(torque, reference)) = saved.next() {
                body.torque = torque;
                body.reference = reference;
            }
        }
    }
}

/// The torque (N m) and reference attitude of each rigid end body of
/// `params`, A first.
fn read_bodies(
    r: &mut Reader,
    params: &Params,
) -> Result<Vec<(Vec3, UnitQuaternion<f64>)>, String> {
    let mut bodies = Vec::new();
    for body in [&params.end_a_body, &params.end_b_body] {
        if body.rigid {
            let torque = r.vec3()?;
            let c = r.f64s()?;
            let [w, x, y, z] = c[..] else {
                return Err("saved state holds a malformed attitude".to_string());
            };
            let quat = Quaternion::new(w, x, y, z);
            if !(quat.norm() > 0.5 && quat.norm() < 2.0 && torque.iter().all(|v| v.is_finite())) {
                return Err("saved state holds a non-finite attitude or torque".to_string());
            }
            bodies.push((torque, UnitQuaternion::from_quaternion(quat)));
        }
    }
    Ok(bodies)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every part of the saved state, the optional ones included (a
    /// tension-mode reel, two rigid bodies, a break), survives a round
    /// trip: the restored run saves the same bytes and continues with the
    /// same steps.
    #[test]
    fn a_restored_run_saves_the_same_bytes_and_continues_identically() {
        let mut params = Params {
            reel_tension_mode: true,
            tether_breaking_tension: 43.0,
            ..Params::default()
        };
        params.end_a_body.rigid = true;
        params.end_b_body.rigid = true;
        let mut sim = Simulation::new(&params, 0.0, 0.5, params.solver_rel_tol).unwrap();
        sim.set_reel_tension(5.0);
        sim.set_thrust(true, Vec3::new(0.0, 0.1, 0.0));
        let report = sim.advance(200.0).unwrap();
        assert!(report.broke);
        let mut saved = Vec::new();
        sim.save(&mut saved);
        let mut restored = Simulation::load(&saved).unwrap();
        let mut again = Vec::new();
        restored.save(&mut again);
        assert_eq!(saved, again);
        sim.advance(300.0).unwrap();
        restored.advance(300.0).unwrap();
        assert_eq!(sim.outputs(), restored.outputs());
        assert_eq!(sim.stats(), restored.stats());
    }
}
