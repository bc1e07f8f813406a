//! One run of a network: its time, state and the driver of tether-model
//! that advances them to communication points.

use super::Network;
use crate::matrix::NetworkMatrix;
use tether_model::solver::{
    automatic_max_steps, Driver, Failure, Method, Settings, SolverStats, State, StepHooks, Vec3,
    Verdict,
};

/// A network's run: time (s), positions (m) and velocities (m/s) of its
/// blocks, and the integrators' state.
#[derive(Clone, Debug)]
pub struct Run {
    pub network: Network,
    pub t: f64,
    pub q: Vec<Vec3>,
    pub p: Vec<Vec3>,
    driver: Driver<NetworkMatrix>,
    settings: Settings,
}

/// The network between steps: every step is kept (no breaks, no reels, no
/// inputs yet); in orbit, the reference follows the centre of mass's
/// osculating orbit ([`Network::rectify`]).
struct Quiet<'a>(&'a mut Network);

impl StepHooks for Quiet<'_> {
    type System = Network;
    fn system(&self) -> &Network {
        self.0
    }
    fn begin_step(&mut self, _t: f64, _q: &[Vec3], _p: &mut [Vec3]) -> bool {
        false
    }
    fn step_limit(&self, _t: f64, _q: &[Vec3], _p: &[Vec3]) -> f64 {
        f64::INFINITY
    }
    fn watch_attempt(&mut self, _t: f64, _q: &[Vec3], _p: &[Vec3]) -> bool {
        false
    }
    fn check_accepted(&mut self, _t: f64, _h: f64, _q: &[Vec3], _p: &[Vec3]) -> Verdict {
        Verdict::Keep
    }
    fn after_accepted(&mut self, t: f64, _h: f64, q: &mut Vec<Vec3>, p: &mut Vec<Vec3>) -> bool {
        self.0.rectify(t, q, p)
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
        Run {
            network,
            t: 0.0,
            q,
            p,
            driver: Driver::default(),
            settings,
        }
    }

    /// Advance to `t_end` (s).
    pub fn advance(&mut self, t_end: f64) -> Result<(), Failure> {
        let state = State {
            t: &mut self.t,
            q: &mut self.q,
            p: &mut self.p,
        };
        self.driver
            .advance(&mut Quiet(&mut self.network), state, t_end, &self.settings)
    }

    /// The integrators' counters since the start.
    pub fn stats(&self) -> SolverStats {
        self.driver.stats
    }
}
