//! The driver: advances a [`SecondOrderSystem`] to a communication point.
//!
//! The driver owns the integrators, the step-size controller and the
//! counters; the caller owns the time and state `(t, q, p)` and the system,
//! and lends them for one [`Driver::advance`]. Each internal step goes:
//!
//! 1. [`StepHooks::begin_step`]: the caller brings the system up to date for
//!    a step from `t` (the inputs in force during it);
//! 2. the step size: the controller's next step (Hairer's starting step the
//!    first time), bounded by [`StepHooks::step_limit`], then taken to the
//!    communication point when it is within reach, or spread evenly over the
//!    last few steps before it;
//! 3. the minimum step and the attempt budget ([`Settings::max_attempts`]);
//!    either ends the advance with a [`Failure`];
//! 4. the attempt by the [`Method`] of the settings;
//! 5. an attempt that passed the error test goes to
//!    [`StepHooks::check_accepted`], which may send it back with a shorter
//!    step (the driver then restores the state), and then to
//!    [`StepHooks::after_accepted`].
//!
//! Whenever a hook reports that it changed the system, the integrators
//! forget what they carry from step to step (the Jacobian, the
//! first-same-as-last acceleration).

use super::dopri5::Dopri5;
use super::sdirk4::Sdirk4;
use super::step_control::{starting_step, StepControl};
use super::{
    Attempt, BorderedMatrix, NewtonMatrix, OneStepMethod, SecondOrderSystem, SolverStats, Step,
    Vec3,
};
use std::fmt;

/// The one-step method that advances the state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// SDIRK4 ([`Sdirk4`]): L-stable, for stiff systems.
    Implicit,
    /// Dormand-Prince 5(4) ([`Dopri5`]): explicit, its step bounded by the
    /// system's fastest mode.
    Explicit,
}

/// The integrator's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverParams {
    /// The one-step method.
    pub method: Method,
    /// Step attempts (accepted or not) allowed in one advance; 0:
    /// automatic ([`automatic_max_steps`]). It may change during a run.
    pub max_steps: i32,
    /// Relative tolerance (1). It may change during a run.
    pub rel_tol: f64,
}

impl SolverParams {
    /// The step attempts allowed in one advance of a state of `blocks`
    /// 3-vector blocks.
    pub fn max_attempts(&self, blocks: usize) -> u64 {
        match self.max_steps {
            n if n > 0 => n as u64,
            _ => automatic_max_steps(blocks),
        }
    }
}

/// The automatic step budget: internal step attempts (accepted or not)
/// per advance for a state of `blocks` 3-vector blocks: 2e6
/// block-attempts, never fewer than 500 attempts (90 909 for 22 blocks,
/// a tether of 20 segments; 1996 for 1002). An advance of hundreds of
/// seconds needs a few hundred at the default tolerance. Measured on the
/// tether (2 shared cores) until a hopeless advance gives up: about 1 s
/// for the explicit integrator on a tether too stiff for it (200
/// segments, EA 1e13 N), 3 s for the implicit one stuck at microsecond
/// steps (1000 segments, EA 1e13 N), up to 17 s with the low-tension law,
/// whose every tension is a Newton solve.
pub fn automatic_max_steps(blocks: usize) -> u64 {
    (2_000_000 / blocks.max(1) as u64).max(500)
}

/// What one advance may do.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    pub method: Method,
    /// Relative tolerance of the error norm (1).
    pub rtol: f64,
    /// Step attempts allowed in one advance, rejected ones included.
    pub max_attempts: u64,
    /// Upper bound of the starting step (s).
    pub max_first_step: f64,
}

/// What the caller decides about an attempt that passed the error test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    /// Take the step.
    Keep,
    /// Refuse it (an event inside the step needs a closer look): the driver
    /// restores the state and tries again from the same time with step `h`
    /// (s). Counted as a rejected step.
    Retry { h: f64 },
}

/// The caller's part of the step loop: what the system does between steps.
/// Times in s, `q` and `p` the state's blocks (the units the system gives
/// them). A caller with no events returns `false`, `f64::INFINITY`,
/// `false`, [`Verdict::Keep`] and `false`.
pub trait StepHooks {
    /// The equations the integrators solve.
    type System: SecondOrderSystem;

    /// The system, as it stands for the next attempt.
    fn system(&self) -> &Self::System;

    /// Called at the start of every step from `(t, q, p)`, before its size
    /// is chosen: bring the system up to date for a step from `t` (which
    /// may set velocities in `p`, as a brake that holds). Returns true when
    /// the system or the state changed under the integrators (their history
    /// is then reset).
    fn begin_step(&mut self, t: f64, q: &[Vec3], p: &mut [Vec3]) -> bool;

    /// The longest step (s) the system allows from `(t, q, p)`: the driver
    /// steps no further in one go.
    fn step_limit(&self, t: f64, q: &[Vec3], p: &[Vec3]) -> f64;

    /// Called just before an attempt from `(t, q, p)`: record what
    /// [`Self::check_accepted`] needs. Returns true when it may refuse the
    /// attempt; only then does the driver keep a copy of the state and ask.
    fn watch_attempt(&mut self, t: f64, q: &[Vec3], p: &[Vec3]) -> bool;

    /// Judge an attempt from `t` over `h` (s) that passed the error test;
    /// `(q, p)` is the state at `t + h`.
    fn check_accepted(&mut self, t: f64, h: f64, q: &[Vec3], p: &[Vec3]) -> Verdict;

    /// After a step of `h` (s) was taken, at the new time `t`: book-keeping,
    /// which may change the state and its number of blocks. Returns true
    /// when the system or the state changed other than by integration (the
    /// integrators' history is then reset).
    fn after_accepted(&mut self, t: f64, h: f64, q: &mut Vec<Vec3>, p: &mut Vec<Vec3>) -> bool;

    /// After a step was taken: whether the advance ends here, before the
    /// communication point (an event the caller wants to see at its time:
    /// FMI 3.0's early return). The default never stops.
    fn stop_here(&self) -> bool {
        false
    }
}

/// Why an advance stopped before the communication point. The state is
/// valid at `t` (s), the time reached.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Failure {
    /// The step size `h` (s) fell to `h_min` (s), round-off of `t`, or is
    /// not a number.
    StepTooSmall { t: f64, h: f64, h_min: f64 },
    /// [`Settings::max_attempts`] attempts, `limit`, were not enough.
    TooManyAttempts { t: f64, limit: u64 },
}

impl Failure {
    /// Time reached (s).
    pub fn t(&self) -> f64 {
        match *self {
            Failure::StepTooSmall { t, .. } | Failure::TooManyAttempts { t, .. } => t,
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Failure::StepTooSmall { t, h, h_min } => {
                write!(
                    f,
                    "step size {h:e} s below the minimum {h_min:e} s at t = {t} s"
                )
            }
            Failure::TooManyAttempts { t, limit } => {
                write!(f, "{limit} internal step attempts reached t = {t} s")
            }
        }
    }
}

/// The caller's time and state, lent to the driver for one advance.
pub struct State<'a> {
    /// Time (s).
    pub t: &'a mut f64,
    pub q: &'a mut Vec<Vec3>,
    pub p: &'a mut Vec<Vec3>,
}

/// A step to take.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Planned {
    /// Its size (s).
    h: f64,
    /// The size the controller asked for (s), before the system's limit and
    /// the communication point.
    wanted: f64,
    /// The time it reaches (s): the communication point itself for the
    /// last step.
    end: f64,
}

/// The integrators, the step-size controller and the counters of one run,
/// for systems whose Jacobians are `M`s.
#[derive(Clone, Debug, Default)]
pub struct Driver<M: NewtonMatrix = BorderedMatrix> {
    /// Step-size controller memory (saved in FMU states).
    pub control: StepControl,
    /// Counters since the start of the run.
    pub stats: SolverStats,
    sdirk: Sdirk4<M>,
    dopri: Dopri5,
    /// The state before the attempt in progress, kept while the hooks may
    /// refuse it.
    backup_q: Vec<Vec3>,
    backup_p: Vec<Vec3>,
}

impl<M: NewtonMatrix> Driver<M> {
    /// Integrate `state` to `t_end` (s), with `hooks` between the steps;
    /// `Ok` also when the hooks stopped the advance earlier
    /// ([`StepHooks::stop_here`]: the time reached is in `state`).
    pub fn advance<H: StepHooks<System = S>, S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        hooks: &mut H,
        mut state: State<'_>,
        t_end: f64,
        settings: &Settings,
    ) -> Result<(), Failure> {
        // The explicit method's FSAL value is not part of a saved state (the
        // implicit method's carry is: `carried`), so no advance relies on it.
        OneStepMethod::<M>::reset_history(&mut self.dopri);
        let mut attempts = 0u64;
        while *state.t < t_end {
            let t = *state.t;
            if hooks.begin_step(t, state.q, state.p) {
                self.reset_history();
            }
            let remaining = t_end - t;
            if remaining <= 64.0 * f64::EPSILON * t.abs().max(1.0) {
                // A step clipped to an event landed within rounding of the
                // communication point.
                *state.t = t_end;
                break;
            }
            let step = self.plan(hooks, t, state.q, state.p, t_end, settings);
            let h_min = 64.0 * f64::EPSILON * t.abs().max(1.0);
            if step.h.is_nan() || step.h <= h_min {
                let h = step.h;
                return Err(Failure::StepTooSmall { t, h, h_min });
            }
            // Every attempt counts, rejected ones too: a step size stuck
            // between acceptance and failure is the costly way to hang.
            if attempts >= settings.max_attempts {
                let limit = settings.max_attempts;
                return Err(Failure::TooManyAttempts { t, limit });
            }
            attempts += 1;
            self.take(hooks, step, &mut state, settings);
            if hooks.stop_here() {
                break;
            }
        }
        Ok(())
    }

    /// The next step from `(t, q, p)` towards `t_end` (s).
    fn plan<H: StepHooks<System = S>, S: SecondOrderSystem<Matrix = M>>(
        &self,
        hooks: &H,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        t_end: f64,
        settings: &Settings,
    ) -> Planned {
        let wanted = match self.control.next {
            Some(h) => h,
            None => {
                let order = self.order(settings.method);
                let mut work: [Vec<Vec3>; 6] = Default::default();
                let (rtol, h_max) = (settings.rtol, settings.max_first_step);
                starting_step(hooks.system(), t, q, p, order, rtol, h_max, &mut work)
            }
        };
        let remaining = t_end - t;
        let h = wanted.min(hooks.step_limit(t, q, p));
        if h >= remaining * (1.0 - 1e-12) {
            Planned {
                h: remaining,
                wanted,
                end: t_end,
            }
        } else {
            let h = spread_to_communication_point(h, remaining);
            Planned {
                h,
                wanted,
                end: t + h,
            }
        }
    }

    /// Attempt `step` from `state` and act on the outcome: the state and
    /// time move on, or the controller picks the size of the next try.
    fn take<H: StepHooks<System = S>, S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        hooks: &mut H,
        mut step: Planned,
        state: &mut State<'_>,
        settings: &Settings,
    ) {
        let t = *state.t;
        let watched = hooks.watch_attempt(t, state.q, state.p);
        if watched {
            self.backup_q.clone_from(state.q);
            self.backup_p.clone_from(state.p);
        }
        let (rtol, method) = (settings.rtol, settings.method);
        let attempt = self.attempt_to_jump(hooks.system(), method, &mut step, t, rtol, state);
        let h = step.h;
        let order = self.order(method);
        match attempt {
            Attempt::Accepted { error } => {
                let verdict = if watched {
                    hooks.check_accepted(t, h, state.q, state.p)
                } else {
                    Verdict::Keep
                };
                if let Verdict::Retry { h: retry } = verdict {
                    state.q.clone_from(&self.backup_q);
                    state.p.clone_from(&self.backup_p);
                    self.control.next = Some(retry);
                    self.stats.rejected += 1;
                    return;
                }
                self.stats.steps += 1;
                let next = self.control.accepted(h, error, order);
                if h < step.wanted {
                    // The controller scales the step it was given: after a
                    // step cut short (by the system's limit or the
                    // communication point) resume from at least the size it
                    // wanted.
                    self.control.next = Some(next.max(step.wanted));
                }
                *state.t = step.end;
                if hooks.after_accepted(step.end, h, state.q, state.p) {
                    self.reset_history();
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
            // (A retried attempt is not shortened again: it ends just past
            // the jump. Were it, it would count as a refused one.)
            Attempt::Switched { h: retry } | Attempt::Shortened { h: retry } => {
                self.stats.rejected += 1;
                self.control.next = Some(retry);
            }
        }
    }

    /// One attempt of `step` from `t` (s) by `method`; where it is
    /// shortened to end just past a predicted jump ([`Attempt::Shortened`]),
    /// `step` becomes the short one and is attempted at once (nothing was
    /// computed but the Newton matrix). The controller then goes on from
    /// the short step: resuming the size planned before the jump costs more
    /// (the snap case of tests/python/test_slack.py over 5 s: 444 000
    /// right-hand sides and 27 500 Jacobians against 418 000 and 17 300),
    /// for the steps after a jump resolve its transient.
    fn attempt_to_jump<S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        sys: &S,
        method: Method,
        step: &mut Planned,
        t: f64,
        rtol: f64,
        state: &mut State<'_>,
    ) -> Attempt {
        let attempt = self.attempt(sys, method, Step { t, h: step.h, rtol }, state);
        let Attempt::Shortened { h } = attempt else {
            return attempt;
        };
        *step = Planned {
            h,
            wanted: h,
            end: t + h,
        };
        self.attempt(sys, method, Step { t, h, rtol }, state)
    }

    /// One attempt of `step` by `method`.
    fn attempt<S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        sys: &S,
        method: Method,
        step: Step,
        state: &mut State<'_>,
    ) -> Attempt {
        let (q, p) = (&mut state.q[..], &mut state.p[..]);
        match method {
            Method::Implicit => self.sdirk.attempt(sys, step, q, p, &mut self.stats),
            Method::Explicit => {
                OneStepMethod::<M>::attempt(&mut self.dopri, sys, step, q, p, &mut self.stats)
            }
        }
    }

    /// Order of `method`'s propagated solution.
    fn order(&self, method: Method) -> u32 {
        match method {
            Method::Implicit => self.sdirk.order(),
            Method::Explicit => OneStepMethod::<M>::order(&self.dopri),
        }
    }

    /// Forget what the integrators carry from step to step (FSAL values,
    /// the implicit method's Jacobian), for when the system changes under
    /// them.
    pub fn reset_history(&mut self) {
        OneStepMethod::<M>::reset_history(&mut self.dopri);
        self.sdirk.reset_history();
    }

    /// What the integrators carry to the next step, as numbers for a saved
    /// state ([`Sdirk4::carried`]).
    pub fn carried(&self) -> Vec<f64> {
        self.sdirk.carried()
    }

    /// Restore what [`Self::carried`] wrote, for a state of `blocks` blocks.
    pub fn restore_carried(&mut self, data: &[f64], blocks: usize) -> Result<(), String> {
        self.sdirk.restore_carried(data, blocks)
    }

    /// [`Self::restore_carried`] into Jacobians of `template`'s structure
    /// (a matrix whose structure a saved state does not carry, as the
    /// network's: its pattern comes from the network file).
    pub fn restore_carried_like(
        &mut self,
        data: &[f64],
        blocks: usize,
        template: &M,
    ) -> Result<(), String> {
        self.sdirk.shape_jacobians(template);
        self.sdirk.restore_carried(data, blocks)
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_last_steps_are_spread_evenly() {
        assert_eq!(spread_to_communication_point(1.0, 3.5), 3.5 / 4.0);
        assert_eq!(spread_to_communication_point(1.0, 4.5), 1.0);
        assert_eq!(spread_to_communication_point(2.0, 2.0), 2.0);
    }
}
