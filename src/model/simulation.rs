//! One simulation run: the parameters, the system, the state and the
//! driver that integrates it between communication points. The step loop
//! belongs to the driver ([`crate::solver::driver`]); what the tether does
//! between steps is in [`events`](super::events).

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
        let mut bodies = Vec::new();
        for body in [&params.end_a_body, &params.end_b_body] {
            if body.rigid {
                let torque = r.vec3()?;
                let c = r.f64s()?;
                let [w, x, y, z] = c[..] else {
                    return Err("saved state holds a malformed attitude".to_string());
                };
                let quat = Quaternion::new(w, x, y, z);
                if !(quat.norm() > 0.5 && quat.norm() < 2.0 && torque.iter().all(|v| v.is_finite()))
                {
                    return Err("saved state holds a non-finite attitude or torque".to_string());
                }
                bodies.push((torque, UnitQuaternion::from_quaternion(quat)));
            }
        }
        let q = r.vec3s()?;
        let p = r.vec3s()?;
        let carried = r.f64s()?;
        r.finish()?;
        let n = seg_len.len();
        let blocks = n + 2 + reel.iter().count() + bodies.len();
        if n == 0 || q.len() != blocks || p.len() != blocks {
            return Err(format!(
                "saved state is inconsistent: {n} segments but {} positions and {} velocities",
                q.len(),
                p.len()
            ));
        }
        let finite = [
            t,
            reel_rate_input,
            thrust_a.x,
            thrust_a.y,
            thrust_a.z,
            thrust_b.x,
            thrust_b.y,
            thrust_b.z,
            current,
            rel_tol,
            last_error,
            mass_a_body,
            t_ref,
            reel_rate,
            reel.map_or(0.0, |r| r.0),
        ]
        .iter()
        .chain(seg_len.iter())
        .chain(q.iter().chain(p.iter()).flat_map(|v| v.iter()))
        .all(|x| x.is_finite());
        if !finite
            || seg_len.iter().any(|&l| l.is_nan() || l <= 0.0)
            || rel_tol.is_nan()
            || rel_tol <= 0.0
        {
            return Err("saved state holds non-finite or non-positive values".to_string());
        }
        let mut sim = Simulation::new(&params, 0.0, 0.0, rel_tol)
            .map_err(|e| format!("saved state cannot be rebuilt: {e}"))?;
        // Everything that does not follow from the parameters.
        let sys = &mut sim.system;
        sys.mass_a_body = mass_a_body;
        sys.seg_len = seg_len;
        sys.reference = reference;
        sys.t_ref = t_ref;
        sys.reel_rate = reel_rate;
        sys.environment.current = current;
        sys.broken_segment = if broken == 0 {
            None
        } else {
            Some((broken - 1) as usize)
        };
        sys.thrust_a = thrust_a;
        sys.thrust_b = thrust_b;
        if let (Some(state), Some((command, locked))) = (sys.tension_reel.as_mut(), reel) {
            state.command = command;
            state.locked = locked;
        }
        let mut saved = bodies.into_iter();
        for body in [sys.rigid_a.as_mut(), sys.rigid_b.as_mut()]
            .into_iter()
            .flatten()
        {
            if let Some((torque, reference)) = saved.next() {
                body.torque = torque;
                body.reference = reference;
            }
        }
        sim.driver.restore_carried(&carried, q.len())?;
        sim.t = t;
        sim.q = q;
        sim.p = p;
        sim.reel_rate_input = reel_rate_input;
        sim.min_length_warned = min_length_warned;
        sim.driver.control = StepControl {
            next: if next > 0.0 { Some(next) } else { None },
            last_error,
        };
        let [steps, rejected, rhs, jac, newton, nfail] = counters;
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
