//! The tether's side of the step loop ([`StepHooks`]): what happens between
//! the driver's steps.
//!
//! - Before a step: the reel rate in force (retrieval stops at
//!   `reel.minLength`), a locked tension-mode reel letting go, and the
//!   longest step the reel allows ([`reel::step_limit`]).
//! - A step the error test accepted is refused when a tension-mode reel
//!   overran (segment 0 nearly vanished within it: retried at a quarter of
//!   the step) or when the largest tension crossed `tether.breakingTension`
//!   by more than 0.1% inside it (retried at the regula-falsi estimate of
//!   the crossing, at most 40 times per communication step), so that the
//!   break happens within 0.1% of the breaking tension.
//! - After a step: the payout folded into segment 0, nodes inserted or
//!   removed at the reel, the stop at `reel.minLength`, the attitudes and
//!   the reference orbit re-based ([`rebase`]), and the break itself.
//!
//! Each of these, when it changes the system or the state, resets the
//! integrators' history.

use super::params::Params;
use super::problem::Problem;
use super::rebase;
use super::reel;
use super::simulation::AdvanceReport;
use super::system::SegmentEnds;
use crate::solver::{StepHooks, Vec3, Verdict};

/// The hooks of one advance: the simulation's system and what the advance
/// reports, borrowed from the [`Simulation`](super::Simulation).
pub struct StepEvents<'a> {
    params: &'a Params,
    /// The system and its error scales.
    problem: Problem<'a>,
    /// Commanded reel rate (m/s), the `reel.rate` input.
    reel_command: f64,
    /// The retrieval stop at `reel.minLength` has been reported.
    min_length_warned: &'a mut bool,
    report: &'a mut AdvanceReport,
    /// Reel rate in force during the current step (m/s).
    rate: f64,
    breaking: BreakWatch,
    /// The largest tension over the advance's steps so far.
    peak: &'a mut Peak,
    /// The start of the step in progress, for the tensions within it.
    start: StepStart,
    /// The advance ends at the step where the tether breaks or the
    /// retrieval first reaches `reel.minLength` (FMI 3.0's early return).
    stop_at_events: bool,
    /// Such an event happened in the last step.
    stop: bool,
    /// Retries of this advance that refined a tension-mode reel's landing
    /// on `reel.minLength`.
    floor_tries: u32,
}

/// Retries per advance that refine a tension-mode reel's landing on
/// `reel.minLength` ([`StepEvents::floor_retry`]).
const FLOOR_TRIES: u32 = 40;

/// The watch on `tether.breakingTension` during one advance.
#[derive(Clone, Copy, Debug, Default)]
struct BreakWatch {
    /// The attempt in progress is watched (a breaking tension is set and
    /// the tether is whole).
    on: bool,
    /// Largest tension at the start of the attempt (N).
    before: f64,
    /// Regula-falsi retries towards the crossing (at most 40).
    tries: u32,
}

/// The start of the step in progress: its time, its most loaded segment
/// when known (not after a remesh) and that segment's blocks.
#[derive(Clone, Copy, Debug, Default)]
struct StepStart {
    t: f64,
    largest: Option<(f64, usize)>,
    ends: SegmentEnds,
}

/// The largest segment tension over the internal steps of one advance (its
/// start included), and when: what happened between two communication
/// points, which an importer sampling the outputs there would miss (a
/// snap lasts milliseconds).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    /// Tension (N).
    pub tension: f64,
    /// Time (s).
    pub time: f64,
}

impl Peak {
    /// The peak of an advance starting at `t` (s) with the largest
    /// tension `tension` (N).
    pub fn start(t: f64, tension: f64) -> Self {
        Self { tension, time: t }
    }

    /// Take a tension `tension` (N) at `t` (s).
    fn record(&mut self, t: f64, tension: f64) {
        if tension > self.tension {
            *self = Self { tension, time: t };
        }
    }
}

/// The vertex of the parabola through three points with increasing
/// abscissae, when it is a maximum lying between the outer two: its
/// argument and value.
fn parabola_vertex(
    (x0, y0): (f64, f64),
    (x1, y1): (f64, f64),
    (x2, y2): (f64, f64),
) -> Option<(f64, f64)> {
    let (d0, d2) = ((x1 - x0) * (y1 - y2), (x1 - x2) * (y1 - y0));
    let denominator = d0 - d2;
    // Concave (a maximum) exactly when the middle point lies above the
    // chord: then the denominator is positive.
    if denominator.is_nan() || denominator <= 0.0 {
        return None;
    }
    let x = x1 - 0.5 * ((x1 - x0) * d0 - (x1 - x2) * d2) / denominator;
    if !(x > x0 && x < x2) {
        return None;
    }
    // The parabola's value at x from its Lagrange form.
    let l0 = (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2));
    let l1 = (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2));
    let l2 = (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1));
    Some((x, y0 * l0 + y1 * l1 + y2 * l2))
}

/// The largest value of the parabola through three points: at its vertex
/// ([`parabola_vertex`]), else at the best point.
fn parabola_peak(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    let best = a.1.max(b.1).max(c.1);
    parabola_vertex(a, b, c).map_or(best, |(_, y)| y.max(best))
}

/// Samples of a step in [`interior_maximum`], its ends included.
const SAMPLES: usize = 8;

/// The largest value of `f` on [0, 1] given `f(0) = f0` and `f(1) = f1`:
/// the best of `SAMPLES + 1` equally spaced samples, refined at the vertex
/// of the parabola through it and its neighbours (the step resolves the
/// motion, so near a maximum the function is smooth on this scale).
/// Returns the argument and the value.
fn interior_maximum(f0: f64, f1: f64, f: impl Fn(f64) -> f64) -> (f64, f64) {
    let dx = 1.0 / SAMPLES as f64;
    let mut y = [0.0; SAMPLES + 1];
    for (k, yk) in y.iter_mut().enumerate() {
        *yk = match k {
            0 => f0,
            SAMPLES => f1,
            _ => f(k as f64 * dx),
        };
    }
    let best = (0..=SAMPLES).fold(0, |b, k| if y[k] > y[b] { k } else { b });
    let mid = best.clamp(1, SAMPLES - 1);
    let point = |k: usize| (k as f64 * dx, y[k]);
    if let Some((x, _)) = parabola_vertex(point(mid - 1), point(mid), point(mid + 1)) {
        let v = f(x);
        if v > y[best] {
            return (x, v);
        }
    }
    point(best)
}

impl<'a> StepEvents<'a> {
    /// The hooks for one advance of `system` with the reel commanded at
    /// `reel_command` (m/s), recording the largest tension in `peak`,
    /// which holds the start's, in segment `largest`.
    pub fn new(
        params: &'a Params,
        problem: Problem<'a>,
        reel_command: f64,
        min_length_warned: &'a mut bool,
        report: &'a mut AdvanceReport,
        peak: &'a mut Peak,
        largest: usize,
    ) -> Self {
        let start = StepStart {
            largest: Some((peak.tension, largest)),
            ..StepStart::default()
        };
        Self {
            params,
            problem,
            reel_command,
            min_length_warned,
            report,
            rate: 0.0,
            breaking: BreakWatch::default(),
            peak,
            start,
            stop_at_events: false,
            stop: false,
            floor_tries: 0,
        }
    }

    /// End the advance at the step where the tether breaks or the
    /// retrieval first reaches `reel.minLength`, instead of going on to the
    /// communication point.
    pub fn stopping_at_events(self) -> Self {
        Self {
            stop_at_events: true,
            ..self
        }
    }

    /// The largest tension (N) of the state the advance reached, and its
    /// segment, when known (not after a remesh or a break).
    pub fn largest_at_end(&self) -> Option<(f64, usize)> {
        self.start.largest
    }

    /// Record the largest tension of a step from `self.start` to `(t, q,
    /// p)`, before the book-keeping after it: at its end (from the
    /// integrator's last evaluation, [`Problem::last_largest`]) and, where
    /// the step may hold a maximum of the most loaded segment, within it.
    /// Returns the end's, and its segment.
    fn record_peak(&mut self, t: f64, q: &[Vec3], p: &[Vec3]) -> (f64, usize) {
        let end = self.problem.last_largest.get();
        self.peak.record(t, end.0);
        let sys = &*self.problem.system;
        let start = &self.start;
        let Some((before, s_before)) = start.largest.filter(|&(_, s)| s == end.1) else {
            return end;
        };
        // Only a step near the running peak can hold a new one, and only
        // if a parabola through its ends and a sample near its end (where
        // the tension falls after a late maximum) or in its middle puts a
        // maximum above the running peak (a maximum that both miss lies
        // within an eighth of a step of the start, which the previous
        // step's end saw rising towards).
        if before.max(end.0) < 0.5 * self.peak.tension {
            return end;
        }
        let end_blocks = sys.segment_ends(s_before, q, p);
        let step = (start.t, t - start.t);
        let at = |theta| sys.tension_within(s_before, step, &start.ends, &end_blocks, theta);
        let late = 1.0 - 1.0 / SAMPLES as f64;
        let above = |theta: f64, y: f64| {
            parabola_peak((0.0, before), (theta, y), (1.0, end.0)) > self.peak.tension
        };
        let y_late = at(late);
        if above(late, y_late) || above(0.5, at(0.5)) {
            let (theta, tension) = interior_maximum(before, end.0, at);
            self.peak
                .record(start.t + theta * (t - start.t), tension.max(y_late));
        }
        end
    }

    /// Book-keeping after a step of `h` (s) to `t` (s): the reel's payout,
    /// remeshing, the stop at `reel.minLength` and re-basing. Returns true
    /// when the system or the state changed.
    fn after_step(&mut self, t: f64, h: f64, q: &mut Vec<Vec3>, p: &mut Vec<Vec3>) -> bool {
        let paid = reel::settle(self.problem.system, t, h, self.rate, q);
        let mut changed = self.remesh(paid, q, p);
        if paid < 0.0 {
            changed |= self.stop_at_min_length(t, p);
        }
        changed |= rebase::rebase_attitudes(self.problem.system, q, p, false);
        if changed {
            self.problem.system.recentre(t, q, p);
        }
        changed |= rebase::rectify_reference(self.problem.system, t, q, p);
        changed
    }

    /// Insert or remove nodes at the reel after a payout of `paid` (m); the
    /// counts go to the report. Returns true when the mesh changed.
    fn remesh(&mut self, paid: f64, q: &mut Vec<Vec3>, p: &mut Vec<Vec3>) -> bool {
        let sys = &mut *self.problem.system;
        if paid == 0.0 {
            return false;
        }
        let before = sys.segments();
        let nominal = self.params.nominal_segment_length(sys.seg_len.iter().sum());
        if !reel::remesh(sys, q, p, nominal) {
            return false;
        }
        let after = sys.segments();
        if after > before {
            self.report.inserted += (after - before) as u32;
        } else {
            self.report.removed += (before - after) as u32;
        }
        true
    }

    /// After a retrieval step to `t` (s): the stop at `reel.minLength`,
    /// warned once. Returns true when the reel locked.
    fn stop_at_min_length(&mut self, t: f64, p: &mut [Vec3]) -> bool {
        let Some(stop) = reel::stop_at_floor(self.problem.system, self.params, p) else {
            return false;
        };
        if !*self.min_length_warned {
            *self.min_length_warned = true;
            self.report.reached_min_length = true;
            self.stop |= self.stop_at_events;
            self.report.warnings.push(format!(
                "retrieval stopped at reel.minLength = {} m at t = {t} s; {}",
                self.params.reel.min_length,
                stop.describe()
            ));
        }
        stop == reel::AtFloor::Locked
    }

    /// After a step to `t` (s): the tether breaks at its most loaded
    /// segment when that carries the breaking tension. Returns true when it
    /// broke.
    fn detect_break(&mut self, t: f64, q: &[Vec3], p: &[Vec3]) -> bool {
        let limit = self.params.physics.tether.breaking_tension;
        let (tension, segment) = self.problem.system.largest_tension(t, q, p);
        let reached = tension >= limit;
        if !reached {
            return false;
        }
        self.problem.system.broken_segment = Some(segment);
        self.breaking.tries = 0;
        self.report.events.push(format!(
            "tether broke at segment {} of {} (1 = at A) at t = {t} s: tension {tension:.6} N >= tether.breakingTension = {limit} N",
            segment + 1,
            self.problem.system.segments(),
        ));
        self.report.broke = true;
        true
    }

    /// The retry for an attempt of `h` (s) to `q` in which a tension-mode
    /// reel retrieved below `reel.minLength` (by more than the landing
    /// tolerance): the regula-falsi step on the retrievable length, at most
    /// [`FLOOR_TRIES`] times per advance (then the step is kept, and the
    /// reel locks a little below its floor). `None`: keep it.
    fn floor_retry(&mut self, h: f64, q: &[Vec3]) -> Option<f64> {
        let short = reel::below_floor(self.problem.system, self.params, q)?;
        if self.floor_tries >= FLOOR_TRIES {
            return None;
        }
        self.floor_tries += 1;
        let above = reel::reel_length(self.problem.system) - self.params.reel.min_length;
        let frac = (above.max(0.0) / (above.max(0.0) + short)).clamp(0.05, 0.9);
        Some(h * frac)
    }

    /// The retry for an attempt from `t` over `h` (s) to `(q, p)` that
    /// crossed the breaking tension by more than 0.1%: the regula-falsi
    /// step on the largest tension, at most 40 times. `None`: keep it.
    fn break_retry(&mut self, t: f64, h: f64, q: &[Vec3], p: &[Vec3]) -> Option<f64> {
        let limit = self.params.physics.tether.breaking_tension;
        let before = self.breaking.before;
        let after = self.problem.system.largest_tension(t + h, q, p).0;
        if after > limit * (1.0 + 1e-3) && before < limit && self.breaking.tries < 40 {
            self.breaking.tries += 1;
            let frac = ((limit - before) / (after - before)).clamp(0.05, 0.9);
            Some(h * frac)
        } else {
            None
        }
    }
}

impl<'a> StepHooks for StepEvents<'a> {
    type System = Problem<'a>;

    fn system(&self) -> &Problem<'a> {
        &self.problem
    }

    fn begin_step(&mut self, t: f64, q: &[Vec3], p: &mut [Vec3]) -> bool {
        self.start.t = t;
        if let Some((_, s)) = self.start.largest {
            self.start.ends = self.problem.system.segment_ends(s, q, p);
        }
        self.rate = reel::effective_rate(self.problem.system, self.params, self.reel_command);
        self.problem.system.reel_rate = self.rate;
        self.problem.system.t_ref = t;
        let unlocked = reel::unlock(self.problem.system, t, q, p);
        unlocked | reel::hold_at_floor(self.problem.system, self.params, t, q, p)
    }

    fn step_limit(&self, t: f64, q: &[Vec3], p: &[Vec3]) -> f64 {
        let payout_rate = self.problem.system.payout(t, q, p).1;
        reel::step_limit(self.problem.system, self.params, payout_rate)
    }

    fn watch_attempt(&mut self, t: f64, q: &[Vec3], p: &[Vec3]) -> bool {
        let on = self.params.physics.tether.breaking_tension > 0.0
            && self.problem.system.broken_segment.is_none();
        self.breaking.on = on;
        self.breaking.before = if on {
            self.problem.system.largest_tension(t, q, p).0
        } else {
            0.0
        };
        on || self.problem.system.tension_reel.is_some()
    }

    fn check_accepted(&mut self, t: f64, h: f64, q: &[Vec3], p: &[Vec3]) -> Verdict {
        if self.problem.system.tension_reel.is_some() && reel::overran(self.problem.system, t, q, p)
        {
            return Verdict::Retry { h: 0.25 * h };
        }
        if let Some(h) = self.floor_retry(h, q) {
            return Verdict::Retry { h };
        }
        if self.breaking.on {
            if let Some(h) = self.break_retry(t, h, q, p) {
                return Verdict::Retry { h };
            }
        }
        Verdict::Keep
    }

    fn after_accepted(&mut self, t: f64, h: f64, q: &mut Vec<Vec3>, p: &mut Vec<Vec3>) -> bool {
        let largest = self.record_peak(t, q, p);
        let changed = self.after_step(t, h, q, p);
        let broke = self.breaking.on && self.detect_break(t, q, p);
        self.stop |= broke && self.stop_at_events;
        self.start.largest = (!changed && !broke).then_some(largest);
        changed || broke
    }

    fn stop_here(&self) -> bool {
        self.stop
    }
}
