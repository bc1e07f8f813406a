//! One simulation run: the state, the integrator and the loop of internal
//! steps between communication points.

use super::init::initial_state;
use super::orbit::KeplerOrbit;
use super::outputs::{self, Outputs};
use super::params::{automatic_max_steps, Params, SolverMethod, Value, PARAMETERS};
use super::reel;
use super::rigid_body::{self, REBASE_ANGLE};
use super::snapshot::{Reader, Writer};
use super::system::{End, FrameState, Reference, TetherSystem};
use crate::solver::dopri5::Dopri5;
use crate::solver::sdirk4::Sdirk4;
use crate::solver::step_control::{starting_step, StepControl};
use crate::solver::{Attempt, OneStepMethod, SolverStats, Step, Vec3};
use nalgebra::{Quaternion, UnitQuaternion};

/// Tag and layout version of the saved simulation state; bump the number
/// whenever `save` writes something different.
const STATE_TAG: &[u8; 8] = b"TSIM0006";

/// The step to take when `remaining` (s) to the communication point is a
/// few steps `h` (s) away: the same number of steps, of equal size, rather
/// than full steps and a short last one. Equal steps keep the Newton
/// matrix factored for the rest of the way (it depends on the step size),
/// and a short last step is no cheaper than a full one.
fn spread_to_communication_point(h: f64, remaining: f64) -> f64 {
    const LOOKAHEAD: f64 = 4.0;
    let steps = (remaining / h).ceil();
    if steps <= LOOKAHEAD {
        remaining / steps
    } else {
        h
    }
}

/// The reference point is re-based on the osculating orbit of the centre of
/// mass when it drifts this far from its Kepler reference (m).
const RECTIFY_DISTANCE: f64 = 1000.0;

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
    pub control: StepControl,
    pub stats: SolverStats,
    /// The retrieval stop at `reel.minLength` has been reported.
    pub min_length_warned: bool,
    outputs: Outputs,
    /// State before the current step, kept while a break is possible.
    saved_q: Vec<Vec3>,
    saved_p: Vec<Vec3>,
    /// Largest tension after the last step tried (N).
    break_probe: f64,
    /// An input changed since `outputs` was computed.
    outputs_stale: bool,
    sdirk: Sdirk4,
    dopri: Dopri5,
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
            control: StepControl::default(),
            stats: SolverStats::default(),
            min_length_warned: false,
            outputs: Outputs::default(),
            saved_q: Vec::new(),
            saved_p: Vec::new(),
            break_probe: 0.0,
            outputs_stale: true,
            sdirk: Sdirk4::default(),
            dopri: Dopri5::default(),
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

    fn refresh_outputs(&mut self) {
        self.outputs_stale = false;
        self.outputs = outputs::compute(
            &self.system,
            self.params.planet_radius,
            self.t,
            &self.q,
            &self.p,
        );
        self.outputs.solver_steps = i32::try_from(self.stats.steps).unwrap_or(i32::MAX);
        self.outputs.solver_rejected = i32::try_from(self.stats.rejected).unwrap_or(i32::MAX);
    }

    /// Nominal segment length at the reel now (m).
    fn nominal_length(&self) -> f64 {
        self.params
            .nominal_segment_length(self.system.seg_len.iter().sum())
    }

    /// The reel rate that applies now: retrieval stops at `reel.minLength`.
    fn effective_reel_rate(&self) -> f64 {
        let length: f64 = self.system.seg_len.iter().sum();
        let floor = self.params.reel_min_length;
        if self.reel_rate_input < 0.0 && length <= floor * (1.0 + 1e-12) {
            0.0
        } else {
            self.reel_rate_input
        }
    }

    /// Longest step the reel allows (s): segment 0 stays within its band and
    /// retrieval lands exactly on `reel.minLength`.
    fn reel_step_limit(&self, rate: f64) -> f64 {
        let nominal = self.nominal_length();
        let l0 = self.system.seg_len[0];
        if self.system.broken_segment.is_some() {
            // No remeshing after a break (segment indices stay put): only
            // the retrieval floor limits the step.
            let length: f64 = self.system.seg_len.iter().sum();
            if rate < 0.0 {
                (length - self.params.reel_min_length) / -rate
            } else {
                f64::INFINITY
            }
        } else if rate > 0.0 {
            ((reel::MAX_DURING_STEP * nominal - l0) / rate).max(0.0)
        } else if rate < 0.0 {
            let length: f64 = self.system.seg_len.iter().sum();
            let to_floor = (length - self.params.reel_min_length) / -rate;
            if self.system.segments() >= 2 {
                to_floor.min((l0 - reel::MIN_DURING_STEP * nominal) / -rate)
            } else {
                to_floor
            }
        } else {
            f64::INFINITY
        }
    }

    /// Integrate to `t_end` (s).
    pub fn advance(&mut self, t_end: f64) -> Result<AdvanceReport, SolverFailure> {
        let mut report = AdvanceReport::default();
        let start_stats = self.stats;
        // The explicit method's FSAL value is not part of the saved state;
        // the implicit method's carry is (Sdirk4::carried).
        self.dopri.reset_history();
        let mut attempts_here = 0u64;
        let max_steps = self.max_steps();
        let mut break_tries = 0u32;
        while self.t < t_end {
            let rate = self.effective_reel_rate();
            self.system.reel_rate = rate;
            self.system.t_ref = self.t;
            self.unlock_reel();
            let payout_rate = self.system.payout(self.t, &self.q, &self.p).1;
            let remaining = t_end - self.t;
            if remaining <= 64.0 * f64::EPSILON * self.t.abs().max(1.0) {
                // A step clipped to an event (the reel floor) landed within
                // rounding of the communication point.
                self.t = t_end;
                break;
            }
            let h_wanted = match self.control.next {
                Some(h) => h,
                None => self.starting_step(),
            };
            let mut h = h_wanted.min(self.reel_step_limit(payout_rate));
            let mut last = false;
            if h >= remaining * (1.0 - 1e-12) {
                h = remaining;
                last = true;
            } else {
                h = spread_to_communication_point(h, remaining);
            }
            let h_min = 64.0 * f64::EPSILON * self.t.abs().max(1.0);
            if h.is_nan() || h <= h_min {
                return Err(self.failure(
                    format!(
                        "step size {h:e} s below the minimum {h_min:e} s at t = {} s",
                        self.t
                    ),
                    start_stats,
                    &mut report,
                ));
            }
            // Every attempt counts, rejected ones too: a step size stuck
            // between acceptance and failure is the costly way to hang.
            if attempts_here >= max_steps {
                let message = self.too_many_steps(max_steps, t_end);
                return Err(self.failure(message, start_stats, &mut report));
            }
            attempts_here += 1;
            let step = Step {
                t: self.t,
                h,
                rtol: self.rel_tol,
            };
            let watch_break =
                self.params.tether_breaking_tension > 0.0 && self.system.broken_segment.is_none();
            let tension_reel = self.system.tension_reel.is_some();
            if watch_break || tension_reel {
                self.saved_q.clone_from(&self.q);
                self.saved_p.clone_from(&self.p);
            }
            let tension_before = if watch_break {
                self.max_tension(self.t).0
            } else {
                0.0
            };
            let attempt = match self.params.solver_method {
                SolverMethod::Implicit => self.sdirk.attempt(
                    &self.system,
                    step,
                    &mut self.q,
                    &mut self.p,
                    &mut self.stats,
                ),
                SolverMethod::Explicit => self.dopri.attempt(
                    &self.system,
                    step,
                    &mut self.q,
                    &mut self.p,
                    &mut self.stats,
                ),
            };
            let order = match self.params.solver_method {
                SolverMethod::Implicit => self.sdirk.order(),
                SolverMethod::Explicit => self.dopri.order(),
            };
            match attempt {
                Attempt::Accepted { .. } if tension_reel && self.reel_overran() => {
                    // The payout speed changed so much within the step that
                    // the reel segment nearly vanished: retry shorter.
                    self.q.clone_from(&self.saved_q);
                    self.p.clone_from(&self.saved_p);
                    self.control.next = Some(0.25 * h);
                    self.stats.rejected += 1;
                }
                Attempt::Accepted { .. }
                    if watch_break
                        && self.overshoots_break(self.t + h, tension_before, &mut break_tries) =>
                {
                    // The breaking tension was crossed inside the step: go
                    // back and land closer to the crossing (the regula falsi
                    // step on the tension), so the break happens within
                    // 0.1% of the breaking tension.
                    self.q.clone_from(&self.saved_q);
                    self.p.clone_from(&self.saved_p);
                    let tension_after = self.break_probe;
                    let frac = ((self.params.tether_breaking_tension - tension_before)
                        / (tension_after - tension_before))
                        .clamp(0.05, 0.9);
                    self.control.next = Some(h * frac);
                    self.stats.rejected += 1;
                }
                Attempt::Accepted { error } => {
                    self.stats.steps += 1;
                    let next = self.control.accepted(h, error, order);
                    if h < h_wanted {
                        self.control.next = Some(next.max(h_wanted));
                    }
                    self.t = if last { t_end } else { self.t + h };
                    self.after_step(h, rate, &mut report);
                    if watch_break {
                        let (tension, segment) = self.max_tension(self.t);
                        if tension >= self.params.tether_breaking_tension {
                            self.system.broken_segment = Some(segment);
                            self.reset_integrators();
                            break_tries = 0;
                            report.events.push(format!(
                                "tether broke at segment {} of {} (1 = at A) at t = {} s: tension {tension:.6} N >= tether.breakingTension = {} N",
                                segment + 1,
                                self.system.segments(),
                                self.t,
                                self.params.tether_breaking_tension
                            ));
                            report.broke = true;
                        }
                    }
                }
                Attempt::Rejected { error } => {
                    self.stats.rejected += 1;
                    self.control.rejected(h, error, order);
                }
                Attempt::NewtonFailed => {
                    self.stats.rejected += 1;
                    self.control.newton_failed(h);
                }
            }
        }
        self.system.t_ref = self.t;
        self.refresh_outputs();
        report.stats = self.stats.since(&start_stats);
        Ok(report)
    }

    fn failure(
        &mut self,
        message: String,
        start: SolverStats,
        report: &mut AdvanceReport,
    ) -> SolverFailure {
        self.system.t_ref = self.t;
        self.refresh_outputs();
        report.stats = self.stats.since(&start);
        SolverFailure { t: self.t, message }
    }

    /// Internal step attempts allowed in one communication step
    /// (`solver.maxSteps`).
    pub fn max_steps(&self) -> u64 {
        match self.params.solver_max_steps {
            n if n > 0 => n as u64,
            _ => automatic_max_steps(self.q.len()),
        }
    }

    /// Why a communication step ran out of steps, and what to do about it.
    fn too_many_steps(&self, max_steps: u64, t_end: f64) -> String {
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
            "{max_steps} internal step attempts ({limit}) reached t = {} s of the step to {t_end} s; \
             raise solver.maxSteps or take shorter communication steps{advice}",
            self.t
        )
    }

    fn starting_step(&self) -> f64 {
        let order = match self.params.solver_method {
            SolverMethod::Implicit => 4,
            SolverMethod::Explicit => 5,
        };
        let h_max = self.system.error_scales.max_first_step();
        let mut work: [Vec<Vec3>; 6] = Default::default();
        starting_step(
            &self.system,
            self.t,
            &self.q,
            &self.p,
            order,
            self.rel_tol,
            h_max,
            &mut work,
        )
    }

    /// Book-keeping after an accepted step of `h` (s) at reel rate `rate`.
    fn after_step(&mut self, h: f64, rate: f64, report: &mut AdvanceReport) {
        let paid = match self.system.extras().reel {
            Some(r) => {
                let paid = self.q[r].x;
                self.q[r].x = 0.0;
                paid
            }
            None => rate * h,
        };
        let sys = &mut self.system;
        if paid != 0.0 {
            sys.seg_len[0] += paid;
            sys.mass_a_body -= sys.density * paid;
        }
        sys.t_ref = self.t;
        let mut changed = false;
        let retrieving = paid < 0.0;
        if paid != 0.0 && sys.broken_segment.is_none() {
            let before = sys.segments();
            let nominal = self.params.nominal_segment_length(sys.seg_len.iter().sum());
            if reel::remesh(sys, &mut self.q, &mut self.p, nominal) {
                changed = true;
                let after = sys.segments();
                if after > before {
                    report.inserted += (after - before) as u32;
                } else {
                    report.removed += (before - after) as u32;
                }
            }
        }
        let length: f64 = self.system.seg_len.iter().sum();
        let floor = self.params.reel_min_length;
        if retrieving && length <= floor + 1e-9 * floor.max(self.nominal_length()) {
            let reel_block = self.system.extras().reel;
            let mode =
                if let (Some(reel), Some(r)) = (self.system.tension_reel.as_mut(), reel_block) {
                    reel.locked = true;
                    self.p[r].x = 0.0;
                    changed = true;
                    "the reel holds while reel.tensionCommand exceeds tension.A"
                } else {
                    "reel.rate < 0 is ignored while the deployed length is at the minimum"
                };
            if !self.min_length_warned {
                self.min_length_warned = true;
                report.warnings.push(format!(
                    "retrieval stopped at reel.minLength = {floor} m at t = {} s; {mode}",
                    self.t
                ));
            }
        }
        changed |= self.rebase_attitudes(false);
        if changed {
            self.system.recentre(self.t, &mut self.q, &mut self.p);
        }
        if !self.system.a_prescribed && self.q[0].norm() > RECTIFY_DISTANCE {
            if let Reference::Kepler(k) = self.system.reference {
                let old = self.system.reference.frame_at(self.t);
                let (r, v) = old.to_inertial(&self.q[0], &self.p[0]);
                if let Ok(orbit) = KeplerOrbit::from_state(k.mu, r, v, self.t) {
                    // Re-express every node in the new frame: same inertial
                    // offsets from the (unchanged) reference point.
                    let new = Reference::Kepler(orbit);
                    let frame = new.frame_at(self.t);
                    let w_old = old.omega_vec();
                    for i in 1..=self.system.segments() + 1 {
                        let dx = old.rot * self.q[i];
                        let dv = old.rot * (self.p[i] + w_old.cross(&self.q[i]));
                        (self.q[i], self.p[i]) = frame.from_inertial(&dx, &dv);
                    }
                    self.reframe_attitudes(&old, &frame);
                    self.system.reference = new;
                    self.q[0] = Vec3::zeros();
                    self.p[0] = Vec3::zeros();
                    changed = true;
                }
            }
        }
        if changed {
            self.reset_integrators();
        }
    }

    /// Forget what the integrators carry from step to step (FSAL values,
    /// the implicit method's Jacobian) when the system changes under them.
    fn reset_integrators(&mut self) {
        self.dopri.reset_history();
        self.sdirk.reset_history();
    }

    /// A reel held at `reel.minLength` lets go when the tether pulls harder
    /// than the command.
    fn unlock_reel(&mut self) {
        let Some(reel) = self.system.tension_reel else {
            return;
        };
        if reel.locked
            && self
                .system
                .segment_state(0, self.t, &self.q, &self.p)
                .tension
                > reel.command
        {
            if let Some(reel) = self.system.tension_reel.as_mut() {
                reel.locked = false;
            }
            self.reset_integrators();
        }
    }

    /// After a step in tension mode: true when segment 0 shrank below a
    /// tenth of its length at the start of the step.
    fn reel_overran(&self) -> bool {
        let l0 = self.system.seg_len[0];
        self.system.segment_length(0, self.t, &self.q, &self.p) < 0.1 * l0
    }

    /// Fold each rigid body's rotation vector into its reference attitude
    /// when it exceeds [`REBASE_ANGLE`] (always when `force`), keeping the
    /// absolute attitude and rate. Returns true when something changed.
    fn rebase_attitudes(&mut self, force: bool) -> bool {
        let mut changed = false;
        for end in [End::A, End::B] {
            let Some((_, k)) = self.system.rigid(end) else {
                continue;
            };
            let phi = self.q[k];
            if !force && phi.norm() <= REBASE_ANGLE {
                continue;
            }
            let omega_rel = rigid_body::right_jacobian(&phi) * self.p[k];
            let body = match end {
                End::A => self.system.rigid_a.as_mut(),
                End::B => self.system.rigid_b.as_mut(),
            };
            if let Some(body) = body {
                body.reference = rigid_body::attitude(&body.reference, &phi);
                body.reference.renormalize();
            }
            self.q[k] = Vec3::zeros();
            self.p[k] = omega_rel;
            changed = true;
        }
        changed
    }

    /// Re-express the attitudes in a new frame (the reference orbit was
    /// re-based): same absolute attitude and absolute body rate.
    fn reframe_attitudes(&mut self, old: &FrameState, new: &FrameState) {
        self.rebase_attitudes(true);
        // A non-finite frame leaves the attitudes as they are; the step then
        // fails on the non-finite state that made it.
        let turn = rigid_body::rotation_from_matrix(&(new.rot.transpose() * old.rot))
            .unwrap_or_else(UnitQuaternion::identity);
        for end in [End::A, End::B] {
            let Some((body, k)) = self.system.rigid(end) else {
                continue;
            };
            let rot = body.reference.to_rotation_matrix().into_inner();
            let omega = self.p[k] + rot.transpose() * old.omega_vec();
            let reference = turn * body.reference;
            let rot_new = reference.to_rotation_matrix().into_inner();
            self.p[k] = omega - rot_new.transpose() * new.omega_vec();
            let body = match end {
                End::A => self.system.rigid_a.as_mut(),
                End::B => self.system.rigid_b.as_mut(),
            };
            if let Some(body) = body {
                body.reference = reference;
            }
        }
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

    /// Largest segment tension (N) at time `t` of the current state, and its
    /// segment.
    fn max_tension(&self, t: f64) -> (f64, usize) {
        (0..self.system.segments())
            .map(|s| (self.system.segment_state(s, t, &self.q, &self.p).tension, s))
            .fold(
                (f64::NEG_INFINITY, 0),
                |best, x| if x.0 > best.0 { x } else { best },
            )
    }

    /// After an accepted step to `t`: true when the largest tension crossed
    /// the breaking tension by more than 0.1% and the crossing should be
    /// approached more closely (at most 40 times).
    fn overshoots_break(&mut self, t: f64, before: f64, tries: &mut u32) -> bool {
        let limit = self.params.tether_breaking_tension;
        let after = self.max_tension(t).0;
        self.break_probe = after;
        if after > limit * (1.0 + 1e-3) && before < limit && *tries < 40 {
            *tries += 1;
            true
        } else {
            false
        }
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
        w.f64(self.control.next.unwrap_or(-1.0));
        w.f64(self.control.last_error);
        let s = &self.stats;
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
        w.f64s(&self.sdirk.carried());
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
        sim.sdirk.restore_carried(&carried, q.len())?;
        sim.t = t;
        sim.q = q;
        sim.p = p;
        sim.reel_rate_input = reel_rate_input;
        sim.min_length_warned = min_length_warned;
        sim.control = StepControl {
            next: if next > 0.0 { Some(next) } else { None },
            last_error,
        };
        let [steps, rejected, rhs, jac, newton, nfail] = counters;
        sim.stats = SolverStats {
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
