//! Node insertion and removal at the reel.
//!
//! Only segment 0, at the reel, changes length. When it grows to twice the
//! nominal length a node is inserted so that the new interior segment has the
//! nominal length; when it shrinks below half the nominal length (retrieval)
//! it is merged with its neighbour. Mass is conserved exactly in both, and
//! so is momentum.
//!
//! Insertion. The new node is placed along segment 0 at the fraction of its
//! unstretched length where it belongs, and it moves with the tether
//! material there: between the material velocity at the reel exit,
//! `v_A + s' (1 + e) u_0`, and node 1's velocity. Part of its mass was
//! lumped at A (half of segment 0 is carried by A's node); in reality that
//! material was already moving out at the payout speed. Giving it its true
//! velocity adds momentum `dm (v_new - v_A)`, which is exactly the half of
//! the payout thrust impulse that the half-segment lumping at A held back
//! (see `system`), so A recoils by the same momentum and the total is
//! conserved. Interpolating the velocity linearly instead would insert a
//! node at half the payout speed and jerk the tether slack at every
//! insertion.
//!
//! Removal. The removed node's mass and momentum go to its neighbours in
//! the shares its mass came from; momentum is conserved exactly, and the
//! small shift of the centre of mass is absorbed by moving the reference
//! point.

use super::end::End;
use super::params::Params;
use super::system::TetherSystem;
use crate::solver::Vec3;

/// Insert at `INSERT_AT` times the nominal length.
pub const INSERT_AT: f64 = 2.0;
/// Merge below `MERGE_BELOW` times the nominal length.
pub const MERGE_BELOW: f64 = 0.5;
/// During one step segment 0 may grow to at most this multiple of the
/// nominal length, or shrink to at least `MIN_DURING_STEP` of it.
pub const MAX_DURING_STEP: f64 = 2.5;
pub const MIN_DURING_STEP: f64 = 0.25;

/// Adjust the mesh at the reel after an accepted step at time `t` (which must
/// equal `sys.t_ref`). Returns true when nodes were inserted or removed.
///
/// After a break the stub between the reel and the break is remeshed like
/// a whole tether, and the broken segment's index follows the insertions
/// and removals; segment 0 is not merged into the broken segment.
pub fn remesh(sys: &mut TetherSystem, q: &mut Vec<Vec3>, p: &mut Vec<Vec3>, nominal: f64) -> bool {
    let mut changed = false;
    while sys.seg_len[0] >= INSERT_AT * nominal && sys.broken_segment != Some(0) {
        insert_node(sys, q, p, nominal);
        sys.broken_segment = sys.broken_segment.map(|s| s + 1);
        changed = true;
    }
    while can_merge(sys) && sys.seg_len[0] < MERGE_BELOW * nominal {
        remove_node(sys, q, p);
        sys.broken_segment = sys.broken_segment.map(|s| s - 1);
        changed = true;
    }
    changed
}

/// Segment 0 can be merged with segment 1: both exist and are intact.
fn can_merge(sys: &TetherSystem) -> bool {
    sys.seg_len.len() >= 2 && !matches!(sys.broken_segment, Some(0 | 1))
}

fn insert_node(sys: &mut TetherSystem, q: &mut Vec<Vec3>, p: &mut Vec<Vec3>, nominal: f64) {
    let rho = sys.density;
    let l0 = sys.seg_len[0];
    let l_reel = l0 - nominal;
    let f = l_reel / l0;
    let n = sys.segments();
    let mut m = vec![0.0; n + 2];
    sys.node_masses(sys.t_ref, q, p, &mut m);
    let d = q[2] - q[1];
    let length = d.norm();
    let (u, stretch) = if length > 0.0 {
        (d / length, (length / l0).max(1.0))
    } else {
        (Vec3::zeros(), 1.0)
    };
    let rate = sys.payout(sys.t_ref, q, p).1.max(0.0);
    let v_exit = p[1] + u * (rate * stretch);
    let x_new = q[1] + d * f;
    let v_new = v_exit + (p[2] - v_exit) * f;
    // Shares of the new node's mass: from A's lumped half of segment 0 and
    // from node 1's.
    let from_a = 0.5 * rho * nominal;
    let from_1 = 0.5 * rho * l_reel;
    if !sys.a_prescribed {
        let momentum = p[1] * m[1] + p[2] * from_1 - v_new * (from_a + from_1);
        p[1] = momentum / (m[1] - from_a);
    }
    q.insert(2, x_new);
    p.insert(2, v_new);
    sys.seg_len[0] = l_reel;
    sys.seg_len.insert(1, nominal);
}

fn remove_node(sys: &mut TetherSystem, q: &mut Vec<Vec3>, p: &mut Vec<Vec3>) {
    let rho = sys.density;
    let (l0, l1) = (sys.seg_len[0], sys.seg_len[1]);
    let n = sys.segments();
    let mut m = vec![0.0; n + 2];
    sys.node_masses(sys.t_ref, q, p, &mut m);
    let v1 = p[2];
    let to_a = 0.5 * rho * l1;
    let to_next = 0.5 * rho * l0;
    if !sys.a_prescribed {
        p[1] = (p[1] * m[1] + v1 * to_a) / (m[1] + to_a);
    }
    p[3] = (p[3] * m[3] + v1 * to_next) / (m[3] + to_next);
    q.remove(2);
    p.remove(2);
    sys.seg_len[0] = l0 + l1;
    sys.seg_len.remove(1);
}

/// The unstretched length the reel can retrieve at `t_ref` (m): the
/// deployed length, or after a break the stub from the reel to the broken
/// segment (which is not counted: its half at the reel is lumped with A,
/// its other half flies on with B). A break in the reel's own segment
/// leaves no stub.
pub fn reel_length(sys: &TetherSystem) -> f64 {
    let intact = sys.broken_segment.unwrap_or(sys.seg_len.len());
    sys.seg_len[..intact].iter().sum()
}

/// The reel has reached `reel.minLength`: [`reel_length`] is at most the
/// floor, within `1e-9` of the larger of the floor and the nominal
/// segment length (m).
fn at_floor(sys: &TetherSystem, params: &Params) -> bool {
    let floor = params.reel.min_length;
    let nominal = params.nominal_segment_length(sys.seg_len.iter().sum());
    reel_length(sys) <= floor + 1e-9 * floor.max(nominal)
}

/// The reel rate that applies now (m/s): the commanded rate `commanded`
/// (m/s), except that retrieval stops at `reel.minLength`, and that a
/// reel whose own segment is severed holds still (paying out into the
/// gap would feed the far piece).
pub fn effective_rate(sys: &TetherSystem, params: &Params, commanded: f64) -> f64 {
    let length = reel_length(sys);
    let floor = params.reel.min_length;
    let severed = sys.broken_segment == Some(0);
    if severed || (commanded < 0.0 && length <= floor * (1.0 + 1e-12)) {
        0.0
    } else {
        commanded
    }
}

/// Longest step (s) the reel allows at payout rate `rate` (m/s): segment 0
/// stays within its band (between [`MIN_DURING_STEP`] and
/// [`MAX_DURING_STEP`] nominal lengths, the lower bound only where it
/// can be merged) and retrieval lands on `reel.minLength` (exactly at a
/// constant rate; a tension-mode reel's landing is refined by
/// [`below_floor`]). Never negative: a reel at or below its floor does
/// not retrieve ([`effective_rate`], [`hold_at_floor`]), so the floor does
/// not limit it.
pub fn step_limit(sys: &TetherSystem, params: &Params, rate: f64) -> f64 {
    let nominal = params.nominal_segment_length(sys.seg_len.iter().sum());
    let l0 = sys.seg_len[0];
    if rate > 0.0 {
        ((MAX_DURING_STEP * nominal - l0) / rate).max(0.0)
    } else if rate < 0.0 {
        let to_floor = (reel_length(sys) - params.reel.min_length) / -rate;
        let to_floor = if to_floor > 0.0 {
            to_floor
        } else {
            f64::INFINITY
        };
        let to_band = (l0 - MIN_DURING_STEP * nominal) / -rate;
        if can_merge(sys) && to_band > 0.0 {
            to_floor.min(to_band)
        } else {
            to_floor
        }
    } else {
        f64::INFINITY
    }
}

/// Fraction of [`DriveLimits::max_speed`] over which the drive's
/// acceleration bound fades to zero as the speed nears its limit: the
/// speed then settles on the limit with the time constant
/// `SPEED_BAND max_speed / max_acceleration` instead of jumping onto it.
pub const SPEED_BAND: f64 = 0.01;

/// The reel's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReelParams {
    /// Retrieval stops at this deployed length (m).
    pub min_length: f64,
    /// Unstretched length of the segments inserted or removed at the reel
    /// (m); 0: the deployed length over the initial segment count
    /// ([`Params::nominal_segment_length`]).
    pub segment_length: f64,
    /// The reel is braked by a commanded tension, its payout speed a
    /// state, instead of following a commanded rate.
    pub tension_mode: bool,
    /// Equivalent inertia of the reel referred to the tether exit (kg),
    /// in tension mode.
    pub inertia: f64,
    /// The drive's limits, in tension mode.
    pub limits: DriveLimits,
}

/// The drive of a tension-mode reel: its largest speed and acceleration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriveLimits {
    /// Largest payout or retrieval speed (m/s).
    pub max_speed: f64,
    /// Largest payout acceleration either way (m/s^2).
    pub max_acceleration: f64,
}

/// The payout acceleration the drive delivers, from [`DriveLimits::govern`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Governed {
    /// The payout acceleration (m/s^2).
    pub acceleration: f64,
    /// It is the commanded one (the limits do not act).
    pub follows_command: bool,
    /// Its derivative with respect to the payout speed (1/s) where it is
    /// the drive's bound; 0 where it follows the command.
    pub d_speed: f64,
}

impl DriveLimits {
    /// The acceleration (m/s^2) of a payout at `speed` (m/s) that the
    /// tether and the brake ask to accelerate at `commanded` (m/s^2). It
    /// is `commanded` within `[lo, hi]`, and the nearer bound outside:
    /// `hi = a_max r(v)`, `lo = -a_max r(-v)`, with
    /// `r(v) = clamp((v_max - v) / (SPEED_BAND v_max), -1, 1)`, which is 1
    /// below the speed band, falls to 0 at `v_max` and to -1 above it (so
    /// a speed beyond the limit is braked back at `a_max`). Continuous in
    /// both arguments, so the integrators see a kink, not a jump.
    pub fn govern(&self, commanded: f64, speed: f64) -> Governed {
        let a_max = self.max_acceleration;
        let band = SPEED_BAND * self.max_speed;
        // The room left towards the limit ahead (1) and its derivative
        // with respect to the speed in that direction (1/(m/s)).
        let room = |v: f64| {
            let r = (self.max_speed - v) / band;
            if r.abs() < 1.0 {
                (r, -1.0 / band)
            } else {
                (r.clamp(-1.0, 1.0), 0.0)
            }
        };
        let (up, d_up) = room(speed);
        let (down, d_down) = room(-speed);
        let (hi, lo) = (a_max * up, -a_max * down);
        if commanded > hi {
            Governed {
                acceleration: hi,
                follows_command: false,
                d_speed: a_max * d_up,
            }
        } else if commanded < lo {
            // d lo / dv = -a_max d r(-v) / dv = a_max d_down.
            Governed {
                acceleration: lo,
                follows_command: false,
                d_speed: a_max * d_down,
            }
        } else {
            Governed {
                acceleration: commanded,
                follows_command: true,
                d_speed: 0.0,
            }
        }
    }
}

/// A tension-mode reel held at `reel.minLength` lets go when the tether
/// pulls harder than the command, at `(t, q, p)`. Returns true when it let
/// go.
pub fn unlock(sys: &mut TetherSystem, t: f64, q: &[Vec3], p: &[Vec3]) -> bool {
    let Some(reel) = sys.tension_reel else {
        return false;
    };
    if reel.locked && sys.segment_state(0, t, q, p).tension > reel.command {
        if let Some(reel) = sys.tension_reel.as_mut() {
            reel.locked = false;
        }
        true
    } else {
        false
    }
}

/// After a step in tension mode, from `t` (s) to the state `(q, p)`: true
/// when segment 0 shrank below a tenth of its length at the start of the
/// step (the payout speed changed so much within the step that the reel
/// segment nearly vanished).
pub fn overran(sys: &TetherSystem, t: f64, q: &[Vec3], p: &[Vec3]) -> bool {
    let l0 = sys.seg_len[0];
    sys.segment_length(0, t, q, p) < 0.1 * l0
}

/// After an accepted step of `h` (s) at reel rate `rate` (m/s), ending at
/// `t` (s): fold the payout of the step into segment 0 and A's mass, and
/// restart the payout from `t` (a tension-mode reel's payout block back to
/// zero). Returns the payout of the step (m), negative when retrieving.
pub fn settle(sys: &mut TetherSystem, t: f64, h: f64, rate: f64, q: &mut [Vec3]) -> f64 {
    let paid = match sys.extras().reel {
        Some(r) => {
            let paid = q[r].x;
            q[r].x = 0.0;
            paid
        }
        None => rate * h,
    };
    if paid != 0.0 {
        sys.seg_len[0] += paid;
        sys.ends[End::A].mass -= sys.density * paid;
    }
    sys.t_ref = t;
    paid
}

/// What the reel does once a retrieval has reached `reel.minLength`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AtFloor {
    /// A tension-mode reel locked: its payout stopped.
    Locked,
    /// The rate-mode reel ignores further retrieval commands.
    Ignoring,
}

impl AtFloor {
    /// For the warning.
    pub fn describe(self) -> &'static str {
        match self {
            AtFloor::Locked => "the reel holds while reel.tensionCommand exceeds tension.A",
            AtFloor::Ignoring => {
                "reel.rate < 0 is ignored while the deployed length is at the minimum"
            }
        }
    }
}

/// After a retrieval step: when [`reel_length`] is down to
/// `reel.minLength`, a tension-mode reel locks (its payout rate in `p` is
/// zeroed). `None` while the length is above the floor.
pub fn stop_at_floor(sys: &mut TetherSystem, params: &Params, p: &mut [Vec3]) -> Option<AtFloor> {
    if !at_floor(sys, params) {
        return None;
    }
    let reel_block = sys.extras().reel;
    if let (Some(reel), Some(r)) = (sys.tension_reel.as_mut(), reel_block) {
        reel.locked = true;
        p[r].x = 0.0;
        Some(AtFloor::Locked)
    } else {
        Some(AtFloor::Ignoring)
    }
}

/// Before a step from `(t, q, p)`: an unlocked tension-mode reel at its
/// floor that does not pay out (it moves inwards, or rests with the
/// tether pulling less than the command) locks, its speed in `p` zeroed:
/// a reel at `reel.minLength` cannot retrieve. So does a reel whose own
/// segment is severed: nothing holds against its brake. Returns true when
/// it locked.
pub fn hold_at_floor(
    sys: &mut TetherSystem,
    params: &Params,
    t: f64,
    q: &[Vec3],
    p: &mut [Vec3],
) -> bool {
    let (Some(reel), Some(r)) = (sys.tension_reel, sys.extras().reel) else {
        return false;
    };
    if reel.locked || !at_floor(sys, params) {
        return false;
    }
    let speed = p[r].x;
    let severed = sys.broken_segment == Some(0);
    let inwards =
        speed < 0.0 || (speed == 0.0 && sys.segment_state(0, t, q, p).tension <= reel.command);
    if !(severed || inwards) {
        return false;
    }
    if let Some(reel) = sys.tension_reel.as_mut() {
        reel.locked = true;
    }
    p[r].x = 0.0;
    true
}

/// After an attempted step that a tension-mode reel ended at the payout
/// `q[r].x` (m) since the step's start: how far (m) the retrieval went
/// below `reel.minLength`, beyond the landing tolerance of
/// [`stop_at_floor`]. `None` when it did not.
pub fn below_floor(sys: &TetherSystem, params: &Params, q: &[Vec3]) -> Option<f64> {
    let r = sys.extras().reel?;
    let reel = sys.tension_reel?;
    if reel.locked || sys.broken_segment == Some(0) {
        return None;
    }
    let floor = params.reel.min_length;
    let nominal = params.nominal_segment_length(sys.seg_len.iter().sum());
    let short = floor - (reel_length(sys) + q[r].x);
    (short > 1e-9 * floor.max(nominal)).then_some(short)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::gravity::Gravity;
    use crate::model::system::{EndBody, Reference, Trajectory};
    use crate::model::tether::Material;

    fn system(n: usize, l: f64) -> TetherSystem {
        TetherSystem {
            gravity: Gravity::Uniform { g: 0.0 },
            material: Material {
                ea: 1e5,
                damping: 0.0,
                kappa: 0.0,
            },
            density: 0.01,
            ends: crate::model::Ends::new(EndBody::point(100.0), EndBody::point(5.0)),
            seg_len: vec![l; n],
            trajectory: Trajectory::new(Reference::Fixed),
            a_prescribed: false,
            t_ref: 0.0,
            reel_rate: 0.0,
            environment: crate::model::init::environment(
                &crate::model::Params::default().physics,
                0.0,
            ),
            broken_segment: None,
            tension_reel: None,
        }
    }

    fn totals(sys: &TetherSystem, q: &[Vec3], p: &[Vec3]) -> (f64, Vec3, Vec3) {
        let mut m = vec![0.0; sys.segments() + 2];
        sys.node_masses(0.0, q, p, &mut m);
        let mass: f64 = m[1..].iter().sum();
        let mom = (1..q.len()).map(|i| p[i] * m[i]).sum::<Vec3>();
        let first = (1..q.len()).map(|i| q[i] * m[i]).sum::<Vec3>();
        (mass, mom, first)
    }

    #[test]
    fn insertion_conserves_mass_and_momentum() {
        let mut sys = system(3, 10.0);
        sys.seg_len[0] = 21.0;
        let mut q: Vec<Vec3> = vec![
            Vec3::zeros(),
            Vec3::zeros(),
            Vec3::new(21.1, 0.0, 0.0),
            Vec3::new(31.2, 1.0, 0.0),
            Vec3::new(41.3, 2.0, 0.0),
        ];
        let mut p: Vec<Vec3> = (0..5)
            .map(|i| Vec3::new(0.1 * i as f64, -0.2, 0.3 * i as f64))
            .collect();
        sys.reel_rate = 1.5;
        let before = totals(&sys, &q, &p);
        assert!(remesh(&mut sys, &mut q, &mut p, 10.0));
        let after = totals(&sys, &q, &p);
        assert_eq!(sys.segments(), 4);
        assert!((sys.seg_len[0] - 11.0).abs() < 1e-12 && sys.seg_len[1] == 10.0);
        assert!((before.0 - after.0).abs() < 1e-12);
        assert!((before.1 - after.1).norm() < 1e-12);
        // The centre of mass moves by less than the new node's share of mass
        // times the segment length over the total mass.
        assert!((before.2 - after.2).norm() < 0.01 * 21.1 * 0.2);
    }

    #[test]
    fn removal_conserves_mass_and_momentum() {
        let mut sys = system(3, 10.0);
        sys.seg_len[0] = 4.0;
        let mut q: Vec<Vec3> = vec![
            Vec3::zeros(),
            Vec3::zeros(),
            Vec3::new(4.0, 0.0, 0.0),
            Vec3::new(14.0, 1.0, 0.0),
            Vec3::new(24.0, 2.0, 0.0),
        ];
        let mut p: Vec<Vec3> = (0..5)
            .map(|i| Vec3::new(0.1 * i as f64, -0.2, 0.3 * i as f64))
            .collect();
        let before = totals(&sys, &q, &p);
        assert!(remesh(&mut sys, &mut q, &mut p, 10.0));
        let after = totals(&sys, &q, &p);
        assert_eq!(sys.segments(), 2);
        assert_eq!(sys.seg_len, vec![14.0, 10.0]);
        assert!((before.0 - after.0).abs() < 1e-12);
        assert!((before.1 - after.1).norm() < 1e-12);
    }

    const DRIVE: DriveLimits = DriveLimits {
        max_speed: 20.0,
        max_acceleration: 2.0,
    };

    #[test]
    fn the_drive_follows_the_command_within_its_limits_to_the_bit() {
        for (a, v) in [(1.5, 0.0), (-1.99, 19.7), (0.3, -19.7), (-0.0, 3.0)] {
            let g = DRIVE.govern(a, v);
            assert!(g.follows_command && g.d_speed == 0.0, "{a} {v}");
            assert_eq!(g.acceleration.to_bits(), a.to_bits());
        }
    }

    #[test]
    fn the_drive_bounds_the_acceleration_and_holds_the_speed_limit() {
        // Below the speed band, at most max_acceleration either way.
        assert_eq!(DRIVE.govern(50.0, 0.0).acceleration, 2.0);
        assert_eq!(DRIVE.govern(-50.0, 0.0).acceleration, -2.0);
        // At the limit, no further acceleration outwards; inwards as
        // commanded or at the bound.
        assert_eq!(DRIVE.govern(50.0, 20.0).acceleration, 0.0);
        assert_eq!(DRIVE.govern(-50.0, 20.0).acceleration, -2.0);
        assert_eq!(DRIVE.govern(-50.0, -20.0).acceleration, 0.0);
        // Beyond the limit the drive brakes back at max_acceleration.
        assert_eq!(DRIVE.govern(0.0, 25.0).acceleration, -2.0);
        assert_eq!(DRIVE.govern(0.0, -25.0).acceleration, 2.0);
        // Halfway through the band, half the bound.
        let band = SPEED_BAND * DRIVE.max_speed;
        let g = DRIVE.govern(50.0, 20.0 - 0.5 * band);
        assert!((g.acceleration - 1.0).abs() < 1e-12, "{g:?}");
    }

    #[test]
    fn the_drive_bound_is_continuous_and_its_speed_derivative_exact() {
        let band = SPEED_BAND * DRIVE.max_speed;
        for (a, v) in [(9.0, 19.9), (-9.0, -19.95), (9.0, 20.1), (-9.0, -20.05)] {
            let g = DRIVE.govern(a, v);
            assert!(!g.follows_command);
            let h = 1e-6 * band;
            let fd = (DRIVE.govern(a, v + h).acceleration - DRIVE.govern(a, v - h).acceleration)
                / (2.0 * h);
            assert!(
                (fd - g.d_speed).abs() < 1e-6 * g.d_speed.abs().max(1.0),
                "{a} {v}: {fd} {g:?}"
            );
        }
        // No jump where the command meets the bound, at any speed.
        for v in [-25.0, -20.0, -19.9, 0.0, 19.95, 20.0, 23.0] {
            let hi = DRIVE.govern(1e9, v).acceleration;
            let lo = DRIVE.govern(-1e9, v).acceleration;
            assert!(lo <= hi, "{v}");
            for a in [hi, lo] {
                let eps = 1e-12;
                let (up, down) = (DRIVE.govern(a + eps, v), DRIVE.govern(a - eps, v));
                assert!(
                    (up.acceleration - down.acceleration).abs() <= 2.0 * eps,
                    "{v} {a}"
                );
            }
        }
    }
}
