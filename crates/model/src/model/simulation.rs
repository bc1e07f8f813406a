//! One simulation run: the parameters, the system, the state and the
//! driver that integrates it between communication points. The step loop
//! belongs to the driver ([`crate::solver::driver`]); what the tether does
//! between steps is in [`events`](super::events); the run's FMU-state
//! encoding is in [`state`].
//!
//! ## The integrators on the tether
//!
//! - `solver.method = implicit` (SDIRK4) is the default: the tether's axial
//!   modes are stiff, and the explicit method's step is bounded by the
//!   fastest of them (seed 002 eq. 8, docs/physics.md section 3), however
//!   little it moves; the explicit method suits soft tethers with few
//!   segments.
//! - SDIRK4 re-evaluates a Jacobian it keeps after 10 attempts. Measured on
//!   case 13 with rigid bodies at both ends (relTol 1e-9): Jacobians kept for
//!   hundreds of steps let the energy drift by 0.059 J, every 10 steps by
//!   0.009 J, as with a fresh one each step; on the seed-002 case the
//!   refresh costs 1221 Jacobians instead of 22.
//! - The slack kink: SDIRK4 holds each segment on the branch of its
//!   tension law (taut or slack) that it had where the Jacobian was taken,
//!   so that Newton solves smooth equations with their own Jacobian; a
//!   segment within round-off of zero tension is held taut (an unstretched
//!   line in free fall). A segment found on the other branch at a stage
//!   costs a switching error, and a step whose switch costs more than the
//!   tolerance is retried to end just past the interpolated switching time
//!   (`solver::sdirk4`, "Switching"). The 1000-segment unstretched release
//!   of the MoorDyn bench went from 5000 step attempts per 0.1 s, half of
//!   them Newton failures, to 300 steps for 10 s without one.
//! - SDIRK4's Newton unknown is the stage's position increment, not the
//!   position: node offsets of ~1e4 m would otherwise put their round-off
//!   into the stage velocities at small steps and tight tolerances.

mod state;

use super::error_norm::ErrorScales;
use super::events::{Peak, StepEvents};
use super::init::initial_state;
use super::outputs::{self, ModesOutputs, Outputs};
use super::params::Params;
use super::problem::Problem;
use super::system::{End, TetherSystem};
use crate::solver::{Driver, Failure, Method, Settings, SolverStats, State, Vec3};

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
    /// The retrieval reached `reel.minLength` for the first time during
    /// this advance.
    pub reached_min_length: bool,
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
    /// The scales of the integrator's error norm.
    pub scales: ErrorScales,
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
    /// The last linear analysis (`tether_fmu::analysis`), if one was made.
    modes: Option<ModesOutputs>,
    outputs: Outputs,
    /// An input changed since `outputs` was computed.
    outputs_stale: bool,
    /// The largest tension over the last advance (at initialization: the
    /// initial state's).
    pub(crate) peak: Peak,
    /// The largest tension of the current state (N) and its segment, when
    /// the last advance ended with it known.
    pub(crate) largest_now: Option<(f64, usize)>,
}

impl Simulation {
    /// Build the initial state of `params` at `t0` (s). The caller has
    /// checked the parameters: each within its supported range, and the
    /// relations between them (for the FMU: `tether_fmu::interface::validate`).
    pub fn new(params: &Params, t0: f64, reel_rate: f64, rel_tol: f64) -> Result<Self, String> {
        let init = initial_state(params, t0, reel_rate)?;
        let mut sim = Simulation {
            params: params.clone(),
            system: init.system,
            scales: init.scales,
            t: t0,
            q: init.q,
            p: init.p,
            reel_rate_input: reel_rate,
            rel_tol,
            driver: Driver::default(),
            min_length_warned: false,
            modes: None,
            outputs: Outputs::default(),
            outputs_stale: true,
            peak: Peak::start(t0, 0.0),
            largest_now: None,
        };
        sim.peak = sim.peak_at_start().0;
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
            self.params.physics.planet.radius,
            self.params.outputs.profile_points(),
            self.t,
            &self.q,
            &self.p,
        );
        self.outputs.modes = self
            .modes
            .clone()
            .unwrap_or_else(|| ModesOutputs::none(0.0, self.params.analysis.modes_count()));
        let stats = &self.driver.stats;
        self.outputs.solver_steps = i32::try_from(stats.steps).unwrap_or(i32::MAX);
        self.outputs.solver_rejected = i32::try_from(stats.rejected).unwrap_or(i32::MAX);
        self.outputs.solver_newton_failures =
            i32::try_from(stats.newton_failures).unwrap_or(i32::MAX);
        self.outputs.tension_peak = self.peak.tension;
        self.outputs.tension_peak_time = self.peak.time;
    }

    /// The peak of an advance from the current state: its largest tension,
    /// and that segment.
    fn peak_at_start(&mut self) -> (Peak, usize) {
        let (tension, segment) = match self.largest_now.take() {
            Some(known) => known,
            None => self.system.largest_tension(self.t, &self.q, &self.p),
        };
        (Peak::start(self.t, tension.max(0.0)), segment)
    }

    /// Move the state to `(q, p)` at the same time (the linear analysis'
    /// trim); blocks as before.
    pub fn replace_state(&mut self, q: &[Vec3], p: &[Vec3]) {
        self.q.copy_from_slice(q);
        self.p.copy_from_slice(p);
        self.outputs_stale = true;
        self.largest_now = None;
    }

    /// The last linear analysis, if one was made.
    pub fn modes(&self) -> Option<&ModesOutputs> {
        self.modes.as_ref()
    }

    /// Record a linear analysis (its outputs).
    pub fn set_modes(&mut self, modes: ModesOutputs) {
        self.outputs.modes = modes.clone();
        self.modes = Some(modes);
    }

    /// Integrate to `t_end` (s).
    pub fn advance(&mut self, t_end: f64) -> Result<AdvanceReport, SolverFailure> {
        self.advance_with(t_end, false)
    }

    /// [`Self::advance`], ending at the step where the tether breaks or
    /// the retrieval first reaches `reel.minLength` when `stop_at_events`
    /// (the time reached is then `self.t`, before `t_end`).
    pub fn advance_with(
        &mut self,
        t_end: f64,
        stop_at_events: bool,
    ) -> Result<AdvanceReport, SolverFailure> {
        let mut report = AdvanceReport::default();
        let start_stats = self.driver.stats;
        let settings = self.settings();
        let (peak, segment) = self.peak_at_start();
        self.peak = peak;
        let mut events = StepEvents::new(
            &self.params,
            Problem::new(&mut self.system, &self.scales),
            self.reel_rate_input,
            &mut self.min_length_warned,
            &mut report,
            &mut self.peak,
            segment,
        );
        if stop_at_events {
            events = events.stopping_at_events();
        }
        let state = State {
            t: &mut self.t,
            q: &mut self.q,
            p: &mut self.p,
        };
        let result = self.driver.advance(&mut events, state, t_end, &settings);
        self.largest_now = events.largest_at_end();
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
    /// the default: the tether's axial modes are stiff (seed 002 eq. 8,
    /// docs/physics.md section 3, bounds the explicit method's step by the
    /// fastest of them), which the explicit method suits only for soft
    /// tethers with few segments.
    fn settings(&self) -> Settings {
        Settings {
            method: self.params.solver.method,
            rtol: self.rel_tol,
            max_attempts: self.max_steps(),
            max_first_step: self.scales.max_first_step(),
        }
    }

    /// Internal step attempts allowed in one communication step
    /// (`solver.maxSteps`).
    pub fn max_steps(&self) -> u64 {
        self.params.solver.max_attempts(self.q.len())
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
        let limit = if self.params.solver.max_steps > 0 {
            format!("solver.maxSteps = {max_steps}")
        } else {
            format!(
                "solver.maxSteps = 0: automatic, {max_steps} for {} nodes",
                self.q.len()
            )
        };
        let advice = match self.params.solver.method {
            Method::Explicit => {
                "; the explicit integrator's step is bounded by the tether's fastest axial mode: \
                 solver.method = implicit (1) is not"
            }
            Method::Implicit => "",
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
        if let Some(body) = self.system.ends[end].rigid.as_mut() {
            body.torque = torque;
        }
    }

    /// Set the thrust on an end (N), components radial, along-track and
    /// normal in the CM's orbital frame.
    pub fn set_thrust(&mut self, end: End, thrust: Vec3) {
        self.system.ends[end].thrust = thrust;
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
}
