//! One run of a network: its time, state and the driver of tether-model
//! that advances them to communication points.

use super::{Break, Network};
use crate::matrix::NetworkMatrix;
use tether_model::solver::{
    automatic_max_steps, Driver, Failure, Method, Settings, SolverStats, State, StepHooks, Vec3,
    Verdict,
};

/// A network's run: time (s), positions (m) and velocities (m/s) of its
/// blocks, the integrators' state, and what happened on the way.
#[derive(Clone, Debug)]
pub struct Run {
    pub network: Network,
    pub t: f64,
    pub q: Vec<Vec3>,
    pub p: Vec<Vec3>,
    /// The lines' breaks since the start, in order.
    pub breaks: Vec<Break>,
    /// Per line, its largest segment tension (N) at the start of the last
    /// advance and at the ends of its steps.
    pub(super) peaks: Vec<f64>,
    pub(super) driver: Driver<NetworkMatrix>,
    settings: Settings,
}

/// At most this many retries per advance to locate breaks (then the step
/// is kept, and the line breaks past its breaking tension), as the
/// Tether's.
const BREAK_TRIES: u32 = 40;

/// The network between steps: every step is kept, except one that takes a
/// segment past its breaking tension (module `breaks`); lines break after
/// the step that loads them to it; in orbit, the reference follows the
/// centre of mass's osculating orbit ([`Network::rectify`]).
struct Events<'a> {
    network: &'a mut Network,
    /// Whether the attempt in progress is watched for breaks, and the
    /// segments' loads at its start and end.
    watching: bool,
    before: Vec<f64>,
    after: Vec<f64>,
    tries: u32,
    breaks: &'a mut Vec<Break>,
    peaks: &'a mut [f64],
}

impl StepHooks for Events<'_> {
    type System = Network;
    fn system(&self) -> &Network {
        self.network
    }
    fn begin_step(&mut self, _t: f64, _q: &[Vec3], _p: &mut [Vec3]) -> bool {
        false
    }
    fn step_limit(&self, _t: f64, _q: &[Vec3], _p: &[Vec3]) -> f64 {
        f64::INFINITY
    }
    fn watch_attempt(&mut self, t: f64, q: &[Vec3], p: &[Vec3]) -> bool {
        self.watching = self.tries < BREAK_TRIES && self.network.breakable();
        if self.watching {
            self.network.loads(t, q, p, &mut self.before);
        }
        self.watching
    }
    fn check_accepted(&mut self, t: f64, h: f64, q: &[Vec3], p: &[Vec3]) -> Verdict {
        if !self.watching {
            return Verdict::Keep;
        }
        self.network.loads(t + h, q, p, &mut self.after);
        match Network::break_retry(&self.before, &self.after) {
            Some(fraction) => {
                self.tries += 1;
                Verdict::Retry { h: h * fraction }
            }
            None => Verdict::Keep,
        }
    }
    fn after_accepted(&mut self, t: f64, _h: f64, q: &mut Vec<Vec3>, p: &mut Vec<Vec3>) -> bool {
        self.network.record_peaks(t, q, p, self.peaks);
        let mut changed = false;
        if self.network.breakable() {
            // The loads at this state, from `check_accepted` when it watched.
            if !self.watching {
                self.network.loads(t, q, p, &mut self.after);
            }
            let breaks = self.network.break_lines(t, &self.after);
            if !breaks.is_empty() {
                self.tries = 0;
                self.breaks.extend(breaks);
                changed = true;
            }
        }
        changed |= self.network.rebase_attitudes(q, p, false);
        changed | self.network.rectify(t, q, p)
    }
}

impl Run {
    /// A run of `network` from the state `(q, p)` at t = 0, by `method`
    /// at relative tolerance `rtol`.
    pub fn new(network: Network, q: Vec<Vec3>, p: Vec<Vec3>, method: Method, rtol: f64) -> Run {
        let settings = Settings {
            method,
            rtol,
            max_attempts: automatic_max_steps(q.len()),
            max_first_step: 0.1 / network.scales.omega_ref,
        };
        let lines = network.broken_lines().len();
        Run {
            network,
            t: 0.0,
            q,
            p,
            breaks: Vec::new(),
            peaks: vec![0.0; lines],
            driver: Driver::default(),
            settings,
        }
    }

    /// Advance to `t_end` (s).
    pub fn advance(&mut self, t_end: f64) -> Result<(), Failure> {
        self.peaks.iter_mut().for_each(|x| *x = 0.0);
        self.network
            .record_peaks(self.t, &self.q, &self.p, &mut self.peaks);
        let mut events = Events {
            network: &mut self.network,
            watching: false,
            before: Vec::new(),
            after: Vec::new(),
            tries: 0,
            breaks: &mut self.breaks,
            peaks: &mut self.peaks,
        };
        let state = State {
            t: &mut self.t,
            q: &mut self.q,
            p: &mut self.p,
        };
        let result = self
            .driver
            .advance(&mut events, state, t_end, &self.settings);
        self.network.advance_coupled(self.t);
        result
    }

    /// Per line, its largest segment tension (N) seen in the last advance:
    /// at its start and at the ends of its steps.
    pub fn peaks(&self) -> &[f64] {
        &self.peaks
    }

    /// The integrators' counters since the start.
    pub fn stats(&self) -> SolverStats {
        self.driver.stats
    }
}
