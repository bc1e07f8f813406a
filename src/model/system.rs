//! The lumped-mass tether system and its equations of motion.
//!
//! ## State layout
//!
//! Unknowns are 3-vectors (`q` positions in m, `p` velocities in m/s):
//!
//! - `q[0]`: offset of the reference point from a Kepler reference orbit `k(t)`
//!   (the system's centre of mass when A is free; unused and zero when A is
//!   prescribed);
//! - `q[1]`: end body A, `q[2..=N]`: interior nodes, `q[N+1]`: end body B,
//!   all relative to `k(t) + q[0]`;
//! - then the extra blocks ([`ExtraBlocks`]): the payout of a
//!   tension-controlled reel, coupled to both nodes of segment 0, and the
//!   attitude of each rigid end body, coupled to its attachment node. In the
//!   Jacobian they are the dense border of the solver's `BorderedMatrix`,
//!   after the block-tridiagonal chain `0..=N+1`.
//!
//! All vectors are components in the rotating orbital frame of the reference
//! orbit (radial, along-track, normal), and velocities are rates in that
//! frame. Keeping node positions relative to the reference point, and the
//! reference point relative to an analytic Kepler orbit (Encke's method),
//! keeps the centimetre stretches of kilometre segments at full precision,
//! although absolute positions are ~7e6 m (docs/physics.md section 3, "Digits").
//! The rotating frame makes the gravity-gradient equilibrium a fixed point:
//! in an inertial frame the centripetal acceleration of a tether turning
//! with its orbit lies along the stiff axial direction, and the low stage
//! order of any diagonally implicit method then costs accuracy in exactly
//! the stiff components (order reduction), which limited the step to ~3 s.
//!
//! ## Masses and the reel
//!
//! Segment `s` joins `q[s+1]` and `q[s+2]`. Each node carries half of each
//! neighbouring segment; A and B also carry their own body mass. The reel
//! sits at A and changes the unstretched length of segment 0 at the rate
//! `reel_rate` (m/s): tether leaves (or joins) A's body. Paid-out tether
//! leaves the reel at `v_A + s' u_0` (u_0: direction of segment 0). Its
//! reaction on A is `-rho s'^2 u_0` (the thrust term of seed 001 eq. 7);
//! half of the paid-out mass stays lumped at A, giving back `+rho s'^2/2 u_0`,
//! and half goes to node 1 with momentum flux `rho s'/2 (v_A + s' u_0 - v_1)`.
//! Total mass and momentum are conserved exactly, for pay-out and retrieval.

use super::environment::Environment;
pub use super::frame::{FrameState, Reference, Trajectory};
use super::gravity::Gravity;
use super::reel::DriveLimits;
use super::rigid_body::{self, Kinematics, Loads, RigidBody};
use super::tether::{Material, SegmentForce, TautBranch};
use crate::solver::{BorderedMatrix, Jump, Mat3, Span, Vec3};

/// Everything that defines the system besides `(t, q, p)`: the physics, the
/// run's discrete state (segment lengths, reference orbit, break, reel and
/// attitude references) and the inputs in force. Its fields are the model's
/// own; outside the model the system is read through its methods.
#[derive(Clone, Debug, PartialEq)]
pub struct TetherSystem {
    pub(super) gravity: Gravity,
    pub(super) material: Material,
    /// Linear density (kg/m).
    pub(super) density: f64,
    /// The end bodies.
    pub(super) ends: Ends<EndBody>,
    /// Unstretched segment lengths at `t_ref` (m); segment 0 is at the reel.
    pub(super) seg_len: Vec<f64>,
    /// The reference trajectory (with the cache of its frames).
    pub(super) trajectory: Trajectory,
    /// A follows the reference exactly (`endA.fixed`).
    pub(super) a_prescribed: bool,
    /// Time at which `seg_len[0]` and A's mass hold (s).
    pub(super) t_ref: f64,
    /// Reel rate during the current step (m/s), positive paying out.
    pub(super) reel_rate: f64,
    /// Atmosphere, magnetic field and tether current.
    pub(super) environment: Environment,
    /// The segment where the tether has severed (it carries no force).
    pub(super) broken_segment: Option<usize>,
    /// The tension-controlled reel (`reel.mode = tension`), whose payout is
    /// a state; `None`: the reel follows `reel_rate`.
    pub(super) tension_reel: Option<TensionReel>,
}

/// What an evaluation of the accelerations found on the way.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation {
    /// Segments on another branch than their own ([`Branches::Held`]).
    pub switched: usize,
    /// The largest segment tension (N) of the evaluation, and its segment.
    pub largest: (f64, usize),
}

/// Which branch of its tension law each segment is on in an evaluation
/// (the slack kink: module `tether`).
#[derive(Clone, Copy, Debug)]
pub enum Branches<'a> {
    /// Each segment's own, at the state evaluated.
    Own,
    /// Held, segment by segment (true: taut), whatever the state
    /// ([`Material::segment_on`]).
    Held(&'a [bool]),
}

/// The blocks a segment moves with at one time ([`TetherSystem::segment_ends`]):
/// position (m) and velocity (m/s) of its first and second node and, for
/// segment 0 with a tension-mode reel, of the reel's payout block.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SegmentEnds {
    pub first: (Vec3, Vec3),
    pub second: (Vec3, Vec3),
    pub reel: Option<(Vec3, Vec3)>,
}

/// The cubic Hermite interpolant at the fraction `theta` of a step of `h`
/// (s) between the positions (m) and velocities (m/s) `(x0, v0)` and
/// `(x1, v1)`: position and velocity.
fn hermite(theta: f64, h: f64, (x0, v0): (&Vec3, &Vec3), (x1, v1): (&Vec3, &Vec3)) -> (Vec3, Vec3) {
    let (s, s2) = (theta, theta * theta);
    let s3 = s2 * s;
    let x = x0 * (2.0 * s3 - 3.0 * s2 + 1.0)
        + v0 * (h * (s3 - 2.0 * s2 + s))
        + x1 * (-2.0 * s3 + 3.0 * s2)
        + v1 * (h * (s3 - s2));
    let v = (x0 - x1) * ((6.0 * s2 - 6.0 * s) / h)
        + v0 * (3.0 * s2 - 4.0 * s + 1.0)
        + v1 * (3.0 * s2 - 2.0 * s);
    (x, v)
}

/// One end body: its mass, the thrust on it, its drag and, when rigid, its
/// attitude dynamics.
#[derive(Clone, Debug, PartialEq)]
pub struct EndBody {
    /// Mass (kg); A's includes the tether on its reel, at `t_ref`.
    pub(super) mass: f64,
    /// Thrust (N), components in the CM's orbital frame: radial,
    /// along-track, normal. Ignored on A when A is prescribed.
    pub(super) thrust: Vec3,
    /// Drag coefficient times reference area (m^2).
    pub(super) drag_area: f64,
    /// The rigid body (`endA.rigid`, `endB.rigid`); `None`: a point mass.
    pub(super) rigid: Option<RigidBody>,
}

impl EndBody {
    /// A point mass of `mass` (kg), without thrust or drag.
    pub fn point(mass: f64) -> Self {
        EndBody {
            mass,
            thrust: Vec3::zeros(),
            drag_area: 0.0,
            rigid: None,
        }
    }
}

/// A reel driven by a braking (or, reeling in, pulling) tension: its payout
/// `s` obeys `m_r s'' = T_0 - T_cmd` (docs/physics.md section 8), with `T_0` the
/// tension of the tether leaving it (segment 0) and `m_r` the reel's
/// equivalent inertia referred to the tether exit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TensionReel {
    /// Commanded tension `T_cmd` (N), the `reel.tensionCommand` input.
    pub command: f64,
    /// Equivalent inertia `m_r = I_reel / r_reel^2` (kg).
    pub inertia: f64,
    /// Held at `reel.minLength`: the payout neither moves nor accelerates
    /// until the tether pulls harder than the command.
    pub locked: bool,
    /// The drive's speed and acceleration limits.
    pub limits: DriveLimits,
}

/// Where the extra state blocks sit, after the chain `0..=N+1`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ExtraBlocks {
    /// Reel payout: position `(s - s_ref, 0, 0)` (m), velocity
    /// `(s', 0, 0)` (m/s), with `s_ref` the deployed length at `t_ref`.
    pub reel: Option<usize>,
    /// Attitude rotation vectors `phi` (rad) and their rates (rad/s), of
    /// each rigid end body.
    pub attitude: Ends<Option<usize>>,
    /// Number of extra blocks.
    pub count: usize,
}

pub use super::end::{End, Ends};

impl TetherSystem {
    /// The reference frame at `t` (s), from the cache when it holds `t`.
    pub fn frame(&self, t: f64) -> FrameState {
        self.trajectory.frame(t)
    }

    /// A follows its prescribed path (`endA.fixed`): its node is not free.
    pub fn a_prescribed(&self) -> bool {
        self.a_prescribed
    }

    /// The tension-mode reel, if the reel is driven by a braking tension.
    pub fn tension_reel(&self) -> Option<&TensionReel> {
        self.tension_reel.as_ref()
    }

    /// The segment where the tether has severed, if it has.
    pub fn broken_segment(&self) -> Option<usize> {
        self.broken_segment
    }

    /// The extra blocks of this system's state.
    pub fn extras(&self) -> ExtraBlocks {
        let mut next = self.segments() + 2;
        let mut take = |on: bool| {
            on.then(|| {
                next += 1;
                next - 1
            })
        };
        let reel = take(self.tension_reel.is_some());
        let attitude_a = take(self.ends[End::A].rigid.is_some());
        let attitude_b = take(self.ends[End::B].rigid.is_some());
        ExtraBlocks {
            reel,
            attitude: Ends::new(attitude_a, attitude_b),
            count: next - self.segments() - 2,
        }
    }

    /// Chain index of end `end`'s node.
    pub fn node_of(&self, end: End) -> usize {
        match end {
            End::A => 1,
            End::B => self.segments() + 1,
        }
    }

    /// The rigid body at `end`, with the index of its attitude block.
    pub fn rigid(&self, end: End) -> Option<(&RigidBody, usize)> {
        self.ends[end]
            .rigid
            .as_ref()
            .zip(self.extras().attitude[end])
    }

    /// Kinematics of the rigid body at `end` in frame `f`.
    pub fn body_kinematics(
        &self,
        end: End,
        f: &FrameState,
        q: &[Vec3],
        p: &[Vec3],
    ) -> Option<(&RigidBody, usize, Kinematics)> {
        let (body, k) = self.rigid(end)?;
        let kin = Kinematics::new(&body.reference, &q[k], &p[k], &f.omega_vec());
        Some((body, k, kin))
    }

    /// Offset of the centre of mass of the body at `end` from its node (m)
    /// and its rate (m/s), frame components: zero for a point mass.
    pub fn body_offset(&self, end: End, f: &FrameState, q: &[Vec3], p: &[Vec3]) -> (Vec3, Vec3) {
        match self.body_kinematics(end, f, q, p) {
            Some((body, _, kin)) => {
                let d = body.attachment;
                (-(kin.rot * d), -(kin.rot * kin.omega_rel.cross(&d)))
            }
            None => (Vec3::zeros(), Vec3::zeros()),
        }
    }

    /// Payout since `t_ref` (m) and payout rate (m/s) at `(t, q, p)`.
    pub fn payout(&self, t: f64, q: &[Vec3], p: &[Vec3]) -> (f64, f64) {
        match (self.tension_reel, self.extras().reel) {
            (Some(reel), Some(r)) if !reel.locked => {
                (q.get(r).map_or(0.0, |x| x.x), p.get(r).map_or(0.0, |v| v.x))
            }
            (Some(_), _) => (0.0, 0.0),
            (None, _) => (self.reel_rate * (t - self.t_ref), self.reel_rate),
        }
    }

    /// Number of segments.
    pub fn segments(&self) -> usize {
        self.seg_len.len()
    }

    /// Unstretched length of segment `s` at `(t, q, p)` (m). Segment 0,
    /// at the reel, never shrinks below a millionth of its length at
    /// `t_ref`, so a step that overshoots a retrieval cannot divide by zero.
    pub fn segment_length(&self, s: usize, t: f64, q: &[Vec3], p: &[Vec3]) -> f64 {
        if s == 0 {
            let l0 = self.seg_len[0];
            (l0 + self.payout(t, q, p).0).max(1e-6 * l0)
        } else {
            self.seg_len[s]
        }
    }

    /// The shortest unstretched segment at `(t, q, p)` (m).
    pub fn shortest_segment(&self, t: f64, q: &[Vec3], p: &[Vec3]) -> f64 {
        (0..self.segments())
            .map(|s| self.segment_length(s, t, q, p))
            .fold(f64::INFINITY, f64::min)
    }

    /// The force state of segment `s` at `t`: its tension law, or no force at
    /// all once the tether has broken there.
    pub fn segment_state(&self, s: usize, t: f64, q: &[Vec3], p: &[Vec3]) -> SegmentForce {
        self.segment_state_on(s, t, q, p, Branches::Own)
    }

    /// [`Self::segment_state`] with the law on `branches`.
    fn segment_state_on(
        &self,
        s: usize,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        branches: Branches,
    ) -> SegmentForce {
        let l_dot = if s == 0 { self.payout(t, q, p).1 } else { 0.0 };
        let l = self.segment_length(s, t, q, p);
        self.segment_with(s, l, l_dot, q, p, branches).0
    }

    /// The largest segment tension at `(t, q, p)` (N), and its segment.
    pub fn largest_tension(&self, t: f64, q: &[Vec3], p: &[Vec3]) -> (f64, usize) {
        let lengths = self.lengths(t, q, p);
        let mut best = (f64::NEG_INFINITY, 0);
        for s in 0..self.segments() {
            let (l, l_dot) = lengths(s);
            let tension = self
                .segment_with(s, l, l_dot, q, p, Branches::Own)
                .0
                .tension;
            if tension > best.0 {
                best = (tension, s);
            }
        }
        best
    }

    /// The blocks segment `s` moves with at `(q, p)`, for
    /// [`Self::tension_within`]: its two nodes and, for segment 0, a
    /// tension-mode reel's payout.
    pub fn segment_ends(&self, s: usize, q: &[Vec3], p: &[Vec3]) -> SegmentEnds {
        let at = |k: usize| (q[k], p[k]);
        let reel = self.extras().reel.filter(|_| s == 0).map(at);
        SegmentEnds {
            first: at(s + 1),
            second: at(s + 2),
            reel,
        }
    }

    /// The tension (N) of segment `s` at the fraction `theta` of a step of
    /// `h` (s) from `t0` (s), between its blocks `start` and `end`
    /// ([`Self::segment_ends`]), within which the system did not change:
    /// the blocks interpolated by cubic Hermite polynomials from their
    /// positions and velocities at both ends, which is as accurate as the
    /// integration for the smooth motion of a step.
    pub fn tension_within(
        &self,
        s: usize,
        (t0, h): (f64, f64),
        start: &SegmentEnds,
        end: &SegmentEnds,
        theta: f64,
    ) -> f64 {
        if self.broken_segment == Some(s) {
            return 0.0;
        }
        let between =
            |a: &(Vec3, Vec3), b: &(Vec3, Vec3)| hermite(theta, h, (&a.0, &a.1), (&b.0, &b.1));
        let ((xi, vi), (xj, vj)) = (
            between(&start.first, &end.first),
            between(&start.second, &end.second),
        );
        let (l, l_dot) = if s == 0 {
            let payout = match (self.tension_reel, start.reel.zip(end.reel)) {
                (Some(reel), Some((a, b))) if !reel.locked => {
                    let (x, v) = between(&a, &b);
                    (x.x, v.x)
                }
                (Some(_), _) => (0.0, 0.0),
                (None, _) => {
                    let t = t0 + theta * h;
                    (self.reel_rate * (t - self.t_ref), self.reel_rate)
                }
            };
            let l0 = self.seg_len[0];
            ((l0 + payout.0).max(1e-6 * l0), payout.1)
        } else {
            (self.seg_len[s], 0.0)
        };
        self.material
            .segment(&(xj - xi), &(vj - vi), l, l_dot)
            .tension
    }

    /// The branch to hold each segment on from `(t, q, p)`, into `taut`:
    /// its own, except that a segment whose taut branch is within
    /// round-off of zero tension ([`Self::roundoff_tension`]) is held taut,
    /// for the branches are then the same force. An unstretched line in
    /// free fall is all such segments: held taut, it carries the front of a
    /// release on smooth equations instead of switching one segment after
    /// another.
    pub fn taut_segments(&self, t: f64, q: &[Vec3], p: &[Vec3], taut: &mut Vec<bool>) {
        taut.clear();
        let branches = self.taut_branches(t, q, p);
        taut.extend(branches.map(|(s, b, l)| {
            // Round-off decides only where the law's own branch is slack.
            let within = || b.tension.abs() <= self.roundoff_tension(s, l, q, p);
            b.own || (self.broken_segment != Some(s) && within())
        }));
    }

    /// Each segment's taut branch at `(t, q, p)`, with its unstretched
    /// length (m); a broken segment's is that of a collapsed one (slack).
    fn taut_branches<'a>(
        &'a self,
        t: f64,
        q: &'a [Vec3],
        p: &'a [Vec3],
    ) -> impl Iterator<Item = (usize, TautBranch, f64)> + 'a {
        let lengths = self.lengths(t, q, p);
        (0..self.segments()).map(move |s| {
            let (l, l_dot) = lengths(s);
            (s, self.taut_branch(s, (l, l_dot), q, p), l)
        })
    }

    /// Segment `s`'s taut branch at `(q, p)` for its unstretched length and
    /// rate `(l, l_dot)` (m, m/s); a broken segment's is that of a
    /// collapsed one (slack).
    fn taut_branch(&self, s: usize, (l, l_dot): (f64, f64), q: &[Vec3], p: &[Vec3]) -> TautBranch {
        if self.broken_segment == Some(s) {
            return TautBranch::COLLAPSED;
        }
        let (i, j) = (s + 1, s + 2);
        let (d, d_dot) = (q[j] - q[i], p[j] - p[i]);
        self.material.segment_on(&d, &d_dot, l, l_dot, true).1
    }

    /// The unstretched length (m) and its rate (m/s) of each segment at
    /// `(t, q, p)`, by index: segment 0 changes with the reel.
    fn lengths(&self, t: f64, q: &[Vec3], p: &[Vec3]) -> impl Fn(usize) -> (f64, f64) + '_ {
        let (l0, rate) = (self.segment_length(0, t, q, p), self.payout(t, q, p).1);
        move |s| {
            if s == 0 {
                (l0, rate)
            } else {
                (self.seg_len[s], 0.0)
            }
        }
    }

    /// When the first segment left its branch in `taut` over `span`: the
    /// fraction of it, in [0, 1], at which its switching function
    /// ([`TautBranch::switching`]) crossed zero, interpolated linearly; 0
    /// for a segment already off its branch at the start. `None` when every
    /// segment is on its held branch at the end, to round-off.
    pub fn first_switch(&self, span: &Span, taut: &[bool]) -> Option<f64> {
        let Span {
            t0,
            q0,
            p0,
            t1,
            q1,
            p1,
        } = *span;
        if taut.len() != self.segments() {
            return None;
        }
        let start_lengths = self.lengths(t0, q0, p0);
        self.taut_branches(t1, q1, p1)
            .filter(|&(s, b, l)| {
                b.own != taut[s] && b.tension.abs() > self.roundoff_tension(s, l, q1, p1)
            })
            .map(|(s, b, _)| {
                let g0 = self.taut_branch(s, start_lengths(s), q0, p0).switching;
                let g1 = b.switching;
                let on_held_side = (g0 > 0.0) == taut[s];
                if on_held_side && g0 != g1 {
                    (g0 / (g0 - g1)).clamp(0.0, 1.0)
                } else {
                    0.0
                }
            })
            .reduce(f64::min)
    }

    /// The first slack segment predicted to go taut with a jump of its
    /// tension within `horizon` (s) from `(t, q, p)`, from the Taylor
    /// expansion of its strain with the accelerations `a`
    /// ([`Material::predicted_jump`]), and the jump of its nodes'
    /// accelerations there (the tension `c e_dot` then, over each node's
    /// mass).
    pub fn predicted_jump(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        a: &[Vec3],
        horizon: f64,
    ) -> Option<Jump> {
        let lengths = self.lengths(t, q, p);
        let (after, s, direction, tension) = (0..self.segments())
            .filter(|&s| self.broken_segment != Some(s))
            .filter_map(|s| {
                let (l, l_dot) = lengths(s);
                let (i, j) = (s + 1, s + 2);
                let d = q[j] - q[i];
                // A taut segment cannot jump: the cheap test first.
                if !self.material.may_jump(d.norm() / l - 1.0) {
                    return None;
                }
                let strain = strain_series(d, p[j] - p[i], a[j] - a[i], l, l_dot)?;
                let roundoff = self.roundoff_tension(s, l, q, p);
                let (after, tension) = self.material.predicted_jump(strain, roundoff, horizon)?;
                Some((after, s, d.normalize(), tension))
            })
            .min_by(|x, y| x.0.total_cmp(&y.0))?;
        let m = self.masses(t, q, p);
        let (i, j) = (s + 1, s + 2);
        let pull = direction * tension;
        Some(Jump {
            after,
            change: [(i, pull / m.at(i)), (j, -pull / m.at(j))],
        })
    }

    /// The tension (N) that is round-off in segment `s` of unstretched
    /// length `l` (m) at `(q, p)`: that of 64 rounding units of its nodes'
    /// positions and velocities in its strain and strain rate. Below it,
    /// the taut and slack branches are the same force.
    fn roundoff_tension(&self, s: usize, l: f64, q: &[Vec3], p: &[Vec3]) -> f64 {
        let (i, j) = (s + 1, s + 2);
        let units = 64.0 * f64::EPSILON / l;
        let strain = units * (q[i].amax() + q[j].amax());
        let rate = units * (p[i].amax() + p[j].amax());
        self.material.ea * strain + self.material.damping * rate
    }

    /// [`Self::segment_state_on`] for a known unstretched length `l` (m)
    /// and its rate `l_dot` (m/s), and whether the branch used differs from
    /// the segment's own.
    #[inline(always)]
    fn segment_with(
        &self,
        s: usize,
        l: f64,
        l_dot: f64,
        q: &[Vec3],
        p: &[Vec3],
        branches: Branches,
    ) -> (SegmentForce, bool) {
        let (i, j) = (s + 1, s + 2);
        let (d, d_dot) = (q[j] - q[i], p[j] - p[i]);
        let (mut seg, switched) = match branches {
            Branches::Own => (self.material.segment(&d, &d_dot, l, l_dot), false),
            Branches::Held(taut) => {
                let (seg, branch) = self.material.segment_on(&d, &d_dot, l, l_dot, taut[s]);
                let other = branch.own != taut[s]
                    && branch.tension.abs() > self.roundoff_tension(s, l, q, p);
                (seg, other)
            }
        };
        if self.broken_segment == Some(s) {
            seg.tension = 0.0;
            seg.stiffness = 0.0;
            seg.taut = false;
            return (seg, false);
        }
        (seg, switched)
    }

    /// The lumped node masses at `(t, q, p)`, computed on demand.
    pub fn masses(&self, t: f64, q: &[Vec3], p: &[Vec3]) -> NodeMasses<'_> {
        let paid = self.payout(t, q, p).0;
        NodeMasses {
            seg_len: &self.seg_len,
            half_density: 0.5 * self.density,
            l0: self.segment_length(0, t, q, p),
            body: Ends::new(
                self.ends[End::A].mass - self.density * paid,
                self.ends[End::B].mass,
            ),
        }
    }

    /// Lumped node masses at `(t, q)` (kg), into `m` (length N + 2; `m[0]`
    /// unused).
    pub fn node_masses(&self, t: f64, q: &[Vec3], p: &[Vec3], m: &mut [f64]) {
        let masses = self.masses(t, q, p);
        m[0] = 0.0;
        for (i, mi) in m.iter_mut().enumerate().skip(1) {
            *mi = masses.at(i);
        }
    }

    /// Gravity difference at node position `x` (frame components).
    fn gravity_difference(&self, f: &FrameState, q0: &Vec3, x: &Vec3) -> Vec3 {
        self.gravity.difference(&f.k, &(q0 + x), &f.axis)
    }
}

/// The lumped masses of the nodes at one instant (kg), indexed like the
/// state (`at(1)` is A, `at(N + 1)` is B): each node carries half of each
/// neighbouring segment, A and B also their bodies. Computed on demand so
/// the right-hand side allocates nothing.
pub struct NodeMasses<'a> {
    seg_len: &'a [f64],
    half_density: f64,
    /// Length of segment 0 now (m).
    l0: f64,
    /// The bodies (kg); A with the tether on its reel now.
    body: Ends<f64>,
}

impl NodeMasses<'_> {
    fn length(&self, s: usize) -> f64 {
        if s == 0 {
            self.l0
        } else {
            self.seg_len[s]
        }
    }

    /// Mass of node `i` (kg), `1 <= i <= N + 1`.
    pub fn at(&self, i: usize) -> f64 {
        let n = self.seg_len.len();
        if i == 1 {
            self.body[End::A] + self.half_density * self.l0
        } else if i == n + 1 {
            self.body[End::B] + self.half_density * self.length(n - 1)
        } else {
            self.half_density * (self.length(i - 2) + self.length(i - 1))
        }
    }

    /// Mass of the body at `end` without any tether node share (kg).
    pub fn body(&self, end: End) -> f64 {
        self.body[end]
    }

    /// Total mass (kg).
    pub fn total(&self) -> f64 {
        (1..=self.seg_len.len() + 1).map(|i| self.at(i)).sum()
    }
}

impl TetherSystem {
    /// Accelerations `a(t, q, p)` (m/s^2) into `a`.
    #[inline]
    pub fn acceleration(&self, t: f64, q: &[Vec3], p: &[Vec3], a: &mut [Vec3]) -> Evaluation {
        self.acceleration_with(t, q, p, a, &self.masses(t, q, p), Branches::Own)
    }

    /// Accelerations with each segment held on its branch in `taut`
    /// ([`Branches::Held`]), into `a`.
    #[inline]
    pub fn acceleration_held(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        taut: &[bool],
        a: &mut [Vec3],
    ) -> Evaluation {
        let m = self.masses(t, q, p);
        self.acceleration_with(t, q, p, a, &m, self.held(taut))
    }

    /// `taut` as the branches of an evaluation: held where it has one flag
    /// per segment, each segment's own otherwise (a flag vector of another
    /// mesh, which a restored state from a host could hold).
    fn held<'a>(&self, taut: &'a [bool]) -> Branches<'a> {
        if taut.len() == self.segments() {
            Branches::Held(taut)
        } else {
            Branches::Own
        }
    }

    /// `da/dq` (1/s^2) and `da/dp` (1/s) at `(t, q, p)`, bordered block
    /// tridiagonal.
    #[inline]
    pub fn jacobian(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
    ) {
        self.jacobian_with(
            t,
            q,
            p,
            da_dq,
            da_dp,
            &self.masses(t, q, p),
            false,
            Branches::Own,
        )
    }

    /// [`Self::jacobian`] with each segment held on its branch in `taut`.
    #[inline]
    pub fn jacobian_held(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        taut: &[bool],
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
    ) {
        let m = self.masses(t, q, p);
        self.jacobian_with(t, q, p, da_dq, da_dp, &m, false, self.held(taut))
    }
}

/// Environment forces summed over the system (N, frame components).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnvironmentForces {
    pub drag_tether: Vec3,
    /// The drag on each end body.
    pub drag: Ends<Vec3>,
    pub electrodynamic: Vec3,
}

impl EnvironmentForces {
    /// The sum of all of them (N).
    pub fn total(&self) -> Vec3 {
        self.drag_tether + self.drag[End::A] + self.drag[End::B] + self.electrodynamic
    }
}

/// The frame quantities the environment forces need at one instant.
pub(super) struct AirFrame<'a> {
    frame: &'a FrameState,
    /// The reference point's offset (m) and rate (m/s), `q[0]`, `p[0]`.
    q0: Vec3,
    p0: Vec3,
    /// The reference velocity (m/s), the frame's angular velocity (rad/s)
    /// and the inertial x and y axes, frame components.
    v_ref: Vec3,
    w: Vec3,
    ex: Vec3,
    ey: Vec3,
}

impl<'a> AirFrame<'a> {
    pub(super) fn new(f: &'a FrameState, q0: &Vec3, p0: &Vec3) -> Self {
        AirFrame {
            frame: f,
            q0: *q0,
            p0: *p0,
            v_ref: f.rot.transpose() * f.vel,
            w: f.omega_vec(),
            ex: f.rot.transpose() * Vec3::x(),
            ey: f.rot.transpose() * Vec3::y(),
        }
    }

    /// Absolute position (m) and velocity relative to the atmosphere (m/s),
    /// frame components, of a frame point `(x, v)`.
    #[inline]
    pub(super) fn of(&self, env: &Environment, x: &Vec3, v: &Vec3) -> (Vec3, Vec3) {
        let r = self.frame.k + self.q0 + x;
        let vel = self.v_ref + self.p0 + v + self.w.cross(&(self.q0 + x));
        (r, vel - env.wind(&self.frame.axis, &r))
    }
}

impl TetherSystem {
    /// Add the drag and electrodynamic forces on every node to `forces` (N,
    /// frame components; a segment's force is shared equally by its end
    /// nodes) and return their sums. A prescribed A takes no force.
    pub fn environment_forces(
        &self,
        t: f64,
        f: &FrameState,
        q: &[Vec3],
        p: &[Vec3],
        forces: &mut [Vec3],
    ) -> EnvironmentForces {
        let n = self.segments();
        let mut sums = EnvironmentForces::default();
        let air = AirFrame::new(f, &q[0], &p[0]);
        for s in 0..n {
            let (i, j) = (s + 1, s + 2);
            let (drag, lorentz) = self.segment_environment(t, &air, &q[i], &q[j], &p[i], &p[j]);
            let share = (drag + lorentz) * 0.5;
            if !(self.a_prescribed && i == 1) {
                forces[i] += share;
                sums.drag_tether += drag * 0.5;
                sums.electrodynamic += lorentz * 0.5;
            }
            forces[j] += share;
            sums.drag_tether += drag * 0.5;
            sums.electrodynamic += lorentz * 0.5;
        }
        if !self.a_prescribed {
            sums.drag[End::A] = self.body_environment(End::A, &air, &q[1], &p[1]);
            forces[1] += sums.drag[End::A];
        }
        sums.drag[End::B] = self.body_environment(End::B, &air, &q[n + 1], &p[n + 1]);
        forces[n + 1] += sums.drag[End::B];
        sums
    }

    /// The drag and the electrodynamic force (N, frame components) on the
    /// segment from the node at `(xi, vi)` to the node at `(xj, vj)`.
    #[inline]
    pub(super) fn segment_environment(
        &self,
        t: f64,
        air: &AirFrame,
        xi: &Vec3,
        xj: &Vec3,
        vi: &Vec3,
        vj: &Vec3,
    ) -> (Vec3, Vec3) {
        let env = &self.environment;
        let d = xj - xi;
        let (r_mid, v_rel) = air.of(env, &((xi + xj) * 0.5), &((vi + vj) * 0.5));
        let drag = env.segment_drag(&d, &r_mid, &v_rel);
        let lorentz = if env.current != 0.0 {
            let b = if air.frame.ground {
                Vec3::zeros()
            } else {
                env.magnetic_field(t, &r_mid, &air.frame.axis, &air.ex, &air.ey)
            };
            env.segment_lorentz(&d, &b)
        } else {
            Vec3::zeros()
        };
        (drag, lorentz)
    }

    /// The drag (N, frame components) on the body at `end`, whose node is
    /// at `(x, v)`.
    #[inline]
    pub(super) fn body_environment(&self, end: End, air: &AirFrame, x: &Vec3, v: &Vec3) -> Vec3 {
        let env = &self.environment;
        let (r, v_rel) = air.of(env, x, v);
        env.body_drag(self.ends[end].drag_area, &r, &v_rel)
    }

    /// The accelerations with the segments on `branches`, into `a`, and
    /// what the evaluation found on the way.
    fn acceleration_with(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        a: &mut [Vec3],
        m: &NodeMasses,
        branches: Branches,
    ) -> Evaluation {
        let n = self.segments();
        for ai in a.iter_mut() {
            *ai = Vec3::zeros();
        }
        // Forces on the nodes (N), then accelerations.
        let (t0, found) = self.tether_forces(t, q, p, a, branches);
        let f = self.frame(t);
        let (external, at_centre) = self.external_forces(t, &f, q, p, a);
        // Accelerations in the non-rotating frame of the reference point,
        // and the mass-weighted mean gravity difference. `a` holds forces
        // (N) until here; rigid ends turn theirs into accelerations first.
        let mut mean = external;
        let mut rigid_node = [None; 2];
        for (slot, (end, centre_force)) in [(End::A, at_centre[0]), (End::B, at_centre[1])]
            .into_iter()
            .enumerate()
        {
            if let Some(gravity) = self.rigid_response(end, &f, q, p, a, m, &centre_force) {
                mean += gravity;
                rigid_node[slot] = Some(self.node_of(end));
            }
        }
        for i in 1..=n + 1 {
            if rigid_node.contains(&Some(i)) {
                continue;
            }
            let g = self.gravity_difference(&f, &q[0], &q[i]);
            let mass = m.at(i);
            mean += g * mass;
            a[i] = a[i] * (1.0 / mass) + g;
        }
        let x = self.extras();
        if let (Some(reel), Some(r)) = (self.tension_reel, x.reel) {
            a[r] = if reel.locked {
                Vec3::zeros()
            } else {
                let commanded = (t0 - reel.command) / reel.inertia;
                Vec3::new(reel.limits.govern(commanded, p[r].x).acceleration, 0.0, 0.0)
            };
        }
        if self.a_prescribed {
            a[0] = Vec3::zeros();
            a[1] = Vec3::zeros();
            for i in 2..=n + 1 {
                a[i] += f.fictitious(&q[i], &p[i]);
            }
        } else {
            // The reference point moves with the centre of mass: its
            // acceleration is the mass-weighted mean gravity difference plus
            // the external forces over the total mass.
            mean /= m.total();
            for i in 1..=n + 1 {
                a[i] += f.fictitious(&q[i], &p[i]) - mean;
            }
            a[0] = mean + f.fictitious(&q[0], &p[0]);
        }
        found
    }

    /// Add the segments' tensions on `branches` and the payout's thrust and
    /// momentum flux to the node forces `a` (N). Returns the tension of
    /// segment 0 at the reel (N) and what the evaluation found.
    #[inline]
    fn tether_forces(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        a: &mut [Vec3],
        branches: Branches,
    ) -> (f64, Evaluation) {
        let n = self.segments();
        let (_, rate) = self.payout(t, q, p);
        let l0 = self.segment_length(0, t, q, p);
        let rho = self.density;
        let mut u0 = Vec3::zeros();
        let mut t0 = 0.0;
        let mut found = Evaluation {
            switched: 0,
            largest: (f64::NEG_INFINITY, 0),
        };
        for s in 0..n {
            let (i, j) = (s + 1, s + 2);
            let (seg, other) = if s == 0 {
                self.segment_with(0, l0, rate, q, p, branches)
            } else {
                self.segment_with(s, self.seg_len[s], 0.0, q, p, branches)
            };
            found.switched += usize::from(other);
            if seg.tension > found.largest.0 {
                found.largest = (seg.tension, s);
            }
            let f = seg.direction * seg.tension;
            a[i] += f;
            a[j] -= f;
            if s == 0 {
                u0 = seg.direction;
                t0 = seg.tension;
            }
        }
        if rate != 0.0 {
            a[1] -= u0 * (0.5 * rho * rate * rate);
            a[2] += (p[1] + u0 * rate - p[2]) * (0.5 * rho * rate);
        }
        (t0, found)
    }

    /// Add the thrusts, drag and electrodynamic forces to the node forces
    /// `a` (N) in frame `f`. Returns their sum (N) and the parts that act at
    /// the bodies' centres of mass, A and B (N).
    #[inline]
    fn external_forces(
        &self,
        t: f64,
        f: &FrameState,
        q: &[Vec3],
        p: &[Vec3],
        a: &mut [Vec3],
    ) -> (Vec3, [Vec3; 2]) {
        let n = self.segments();
        // External forces on the bodies, from the CM's orbital frame (the
        // reference point follows the CM) to this frame's components. They
        // act at the bodies' centres of mass.
        let mut external = Vec3::zeros();
        let mut at_centre = [Vec3::zeros(); 2];
        let thrust = |end: End| self.ends[end].thrust;
        if thrust(End::A) != Vec3::zeros() || thrust(End::B) != Vec3::zeros() {
            let basis = f.orbital_basis(&q[0], &p[0]);
            let (fa, fb) = (basis * thrust(End::A), basis * thrust(End::B));
            a[n + 1] += fb;
            at_centre[1] += fb;
            external += fb;
            if !self.a_prescribed {
                a[1] += fa;
                at_centre[0] += fa;
                external += fa;
            }
        }
        if self.environment.active() {
            let sums = self.environment_forces(t, f, q, p, a);
            at_centre[0] += sums.drag[End::A];
            at_centre[1] += sums.drag[End::B];
            external += sums.total();
        }
        (external, at_centre)
    }

    /// Replace the force on the rigid body's node at `end` (in `a`, N) by
    /// the rigid-body response (its acceleration), and set its attitude
    /// acceleration. `centre_force` (N) is the part of the node's force that
    /// acts at the centre of mass. Returns the gravity forces on body and
    /// node for the reference point's mean (the body's mass sits at its
    /// centre, and its inertia adds the gravity-gradient force); `None` for a
    /// point mass.
    #[allow(clippy::too_many_arguments)]
    fn rigid_response(
        &self,
        end: End,
        f: &FrameState,
        q: &[Vec3],
        p: &[Vec3],
        a: &mut [Vec3],
        m: &NodeMasses,
        centre_force: &Vec3,
    ) -> Option<Vec3> {
        let (body, k, kin) = self.body_kinematics(end, f, q, p)?;
        let i = self.node_of(end);
        let body_mass = m.body(end);
        let node_mass = m.at(i) - body_mass;
        let g_node = self.gravity_difference(f, &q[0], &q[i]);
        let centre = q[i] - kin.rot * body.attachment;
        let g_centre = self.gravity_difference(f, &q[0], &centre);
        let force = a[i];
        let mut torque = body.torque;
        let mut inertia_force = Vec3::zeros();
        if let Gravity::Central { mu, .. } = self.gravity {
            let r = f.k + q[0] + centre;
            let radial = kin.rot.transpose() * r.normalize();
            torque += rigid_body::gravity_gradient_torque(body, mu, r.norm(), &radial);
            inertia_force = rigid_body::gravity_gradient_force(body, &kin.rot, mu, &r);
        }
        let loads = Loads {
            at_attachment: force - centre_force + g_node * node_mass,
            at_centre: centre_force + g_centre * body_mass + inertia_force,
            torque,
            body_mass,
            node_mass,
        };
        let Some(resp) = rigid_body::respond(body, &kin, &loads) else {
            a[i] = Vec3::repeat(f64::NAN);
            a[k] = Vec3::repeat(f64::NAN);
            return Some(Vec3::zeros());
        };
        let gravity = g_node * node_mass + g_centre * body_mass + inertia_force;
        a[i] = resp.attachment;
        a[k] = rigid_body::phi_acceleration(
            &kin,
            &q[k],
            &p[k],
            &resp.omega_dot,
            &f.omega_vec(),
            &Vec3::new(0.0, 0.0, f.omega_dot),
        );
        Some(gravity)
    }

    /// The Jacobian; `complete` adds what the Newton iteration may leave
    /// out (module `exact_jacobian`): the environment forces' part and the
    /// J2 part of the gravity gradient.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn jacobian_with(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
        m: &NodeMasses,
        complete: bool,
        branches: Branches,
    ) {
        let n = self.segments();
        let nb = n + 2;
        let x = self.extras();
        da_dq.resize_zeroed(nb, x.count);
        da_dp.resize_zeroed(nb, x.count);
        // Force Jacobians (N/m, N s/m) of the node rows first.
        let (_, rate) = self.payout(t, q, p);
        for s in 0..n {
            let (i, j) = (s + 1, s + 2);
            let seg = self.segment_state_on(s, t, q, p, branches);
            let (k, c) = self
                .material
                .segment_jacobian(&seg, self.segment_length(s, t, q, p));
            for (jac, blk) in [(&mut *da_dq, k), (&mut *da_dp, c)] {
                *jac.block_mut(i, j) += blk;
                *jac.block_mut(i, i) -= blk;
                *jac.block_mut(j, i) += blk;
                *jac.block_mut(j, j) -= blk;
            }
        }
        if rate != 0.0 {
            let f = Mat3::identity() * (0.5 * self.density * rate);
            *da_dp.block_mut(2, 2) -= f;
            *da_dp.block_mut(2, 1) += f;
        }
        if complete && self.environment.active() {
            self.environment_jacobian(t, q, p, da_dq, da_dp);
        }
        let reel_row = self.reel_jacobian(t, q, p, da_dq, da_dp, branches);
        // Accelerations: divide by the node masses (the reel's by its
        // inertia), or map through the rigid bodies' mobility.
        let f = self.frame(t);
        let rows = (1..=n + 1).map(|i| (i, m.at(i))).chain(reel_row);
        for (i, mass) in rows {
            let scale = Mat3::identity() / mass;
            da_dq.left_multiply_row(i, &scale);
            da_dp.left_multiply_row(i, &scale);
        }
        for end in [End::A, End::B] {
            self.rigid_jacobian(end, t, &f, q, p, m, da_dq, da_dp);
        }
        let w = f.omega;
        let wd = f.omega_dot;
        // Fictitious terms: d/dq of -wd x x - w x (w x x), d/dp of -2 w x v.
        let centrifugal = Mat3::new(w * w, wd, 0.0, -wd, w * w, 0.0, 0.0, 0.0, 0.0);
        let coriolis = Mat3::new(0.0, 2.0 * w, 0.0, -2.0 * w, 0.0, 0.0, 0.0, 0.0, 0.0);
        for i in 0..=n + 1 {
            let rho = if i == 0 { q[0] } else { q[0] + q[i] };
            let gradient = if complete {
                self.gravity.full_gradient(&(f.k + rho), &f.axis)
            } else {
                self.gravity.gradient(&(f.k + rho))
            };
            *da_dq.block_mut(i, i) += gradient + centrifugal;
            *da_dp.block_mut(i, i) += coriolis;
        }
        if self.a_prescribed {
            for jac in [da_dq, da_dp] {
                for r in 0..2 {
                    let zero = Mat3::identity() * 0.0;
                    jac.left_multiply_row(r, &zero);
                }
            }
        }
    }

    /// The tension-mode reel's part of the Jacobian, as forces (N/m, N s/m):
    /// its column in the rows of nodes 1 and 2, and its own row, that of
    /// `m_r s'' = T_0 - T_cmd` (or of the drive's bound on `s''` where that
    /// holds: [`DriveLimits::govern`]). Returns the reel's row and inertia, by which
    /// that row is to be divided like the nodes' by their masses.
    fn reel_jacobian(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
        branches: Branches,
    ) -> Option<(usize, f64)> {
        let reel = self.tension_reel?;
        let r = self.extras().reel?;
        if reel.locked {
            return None;
        }
        let seg = self.segment_state_on(0, t, q, p, branches);
        let l0 = self.segment_length(0, t, q, p);
        let u = seg.direction;
        // The reel's payout s only enters through l0 = l_ref + s: dT/ds =
        // -(dT/de) |d| / l0^2, and the damping term through l0' = s'.
        let (dt_ds, dt_du) = if seg.taut {
            let de_ds = -seg.length / (l0 * l0);
            (seg.stiffness * de_ds, self.material.damping * de_ds)
        } else {
            (0.0, 0.0)
        };
        let e1 = Vec3::x();
        // Column: the force T u on node 1 and -T u on node 2; the payout
        // thrust on node 1 and momentum flux into node 2 change with s'.
        let rho = self.density;
        let rate = p[r].x;
        let thrust_1 = -u * (rho * rate);
        let flux_2 = (p[1] + u * (2.0 * rate) - p[2]) * (0.5 * rho);
        *da_dq.block_mut(1, r) += u * e1.transpose() * dt_ds;
        *da_dq.block_mut(2, r) -= u * e1.transpose() * dt_ds;
        *da_dp.block_mut(1, r) += (u * dt_du + thrust_1) * e1.transpose();
        *da_dp.block_mut(2, r) += (-u * dt_du + flux_2) * e1.transpose();
        let corner = e1 * e1.transpose();
        let governed = reel
            .limits
            .govern((seg.tension - reel.command) / reel.inertia, rate);
        if !governed.follows_command {
            // Row: the drive's bound, a function of the speed alone.
            *da_dp.block_mut(r, r) += corner * (reel.inertia * governed.d_speed);
            return Some((r, reel.inertia));
        }
        // Row: the tension T_0 at the reel; dT/dx_2 = u^T K (the axial part
        // of the segment's Jacobian).
        let (k, c) = self.material.segment_jacobian(&seg, l0);
        let dk = e1 * (u.transpose() * k);
        let dc = e1 * (u.transpose() * c);
        *da_dq.block_mut(r, 1) -= dk;
        *da_dq.block_mut(r, 2) += dk;
        *da_dq.block_mut(r, r) += corner * dt_ds;
        *da_dp.block_mut(r, 1) -= dc;
        *da_dp.block_mut(r, 2) += dc;
        *da_dp.block_mut(r, r) += corner * dt_du;
        Some((r, reel.inertia))
    }

    /// The rigid body's part of the Jacobian: its node row (which holds the
    /// force Jacobian divided by the node's mass on entry) is mapped
    /// through the body's mobility, and its attitude row and column are
    /// filled (module `rigid_body`; the small terms of the attitude
    /// kinematics are left out, as a simplified Newton iteration allows).
    #[allow(clippy::too_many_arguments)]
    fn rigid_jacobian(
        &self,
        end: End,
        t: f64,
        f: &FrameState,
        q: &[Vec3],
        p: &[Vec3],
        m: &NodeMasses,
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
    ) {
        let Some((body, k, kin)) = self.body_kinematics(end, f, q, p) else {
            return;
        };
        let i = self.node_of(end);
        let total = m.at(i);
        let mb = m.body(end);
        let mt = total - mb;
        let d = body.attachment;
        let dx = d.cross_matrix();
        let rt = kin.rot.transpose();
        let Some(ie_inv) = rigid_body::combined_inertia_inverse(body, mb, mt) else {
            return;
        };
        // Force on the node -> w' and a_k (the rows hold F / M now).
        let to_omega = ie_inv * dx * rt * mb; // per unit of F / M
        let mobility = Mat3::identity() - kin.rot * dx * to_omega * (mb / total);
        let to_phi = kin.jr_inv * to_omega;
        for jac in [&mut *da_dq, &mut *da_dp] {
            let row = jac.row_entries(i);
            for (c, blk) in row {
                *jac.block_mut(i, c) = mobility * blk;
                *jac.block_mut(k, c) += to_phi * blk;
            }
        }
        // Attitude: the tether's force turning with the body, the
        // gravity gradient and the gyroscopic terms.
        let seg_index = if end == End::A {
            0
        } else {
            self.segments() - 1
        };
        let seg = self.segment_state(seg_index, t, q, p);
        let sign = if end == End::A { 1.0 } else { -1.0 };
        let f_t = rt * seg.direction * (seg.tension * sign);
        let mut stiff = dx * f_t.cross_matrix() * (mb / total);
        if let Gravity::Central { mu, .. } = self.gravity {
            let r = f.k + q[0] + q[i] - kin.rot * d;
            let radial = rt * r.normalize();
            stiff += rigid_body::gravity_gradient_stiffness(body, mu, r.norm(), &radial);
        }
        let w = kin.omega;
        let gyro = (body.inertia * w).cross_matrix() - w.cross_matrix() * body.inertia;
        let d_omega_d_theta = ie_inv * stiff;
        let d_omega_d_w = ie_inv * gyro - (rt * f.omega_vec()).cross_matrix();
        *da_dq.block_mut(k, k) += kin.jr_inv * d_omega_d_theta * kin.jr;
        *da_dp.block_mut(k, k) += kin.jr_inv * d_omega_d_w * kin.jr;
        let lever = -(kin.rot * dx) * (mb / total);
        *da_dq.block_mut(i, k) += lever * d_omega_d_theta * kin.jr;
        *da_dp.block_mut(i, k) += lever * ie_inv * gyro * kin.jr;
    }

    /// Centre of mass of the system (m) and its velocity (m/s) relative to
    /// the reference point `q[0]`, frame components; rigid bodies count at
    /// their centres of mass.
    pub fn centre_of_mass(&self, t: f64, q: &[Vec3], p: &[Vec3]) -> (Vec3, Vec3) {
        let n = self.segments();
        let m = self.masses(t, q, p);
        let f = self.frame(t);
        let mut cq = Vec3::zeros();
        let mut cp = Vec3::zeros();
        for i in 1..=n + 1 {
            cq += q[i] * m.at(i);
            cp += p[i] * m.at(i);
        }
        for end in [End::A, End::B] {
            let (dx, dv) = self.body_offset(end, &f, q, p);
            cq += dx * m.body(end);
            cp += dv * m.body(end);
        }
        let total = m.total();
        (cq / total, cp / total)
    }

    /// Move the reference point onto the centre of mass (positions and
    /// velocities), without changing any absolute position. A free system only.
    pub fn recentre(&self, t: f64, q: &mut [Vec3], p: &mut [Vec3]) {
        if self.a_prescribed {
            return;
        }
        let (cq, cp) = self.centre_of_mass(t, q, p);
        q[0] += cq;
        p[0] += cp;
        for i in 1..=self.segments() + 1 {
            q[i] -= cq;
            p[i] -= cp;
        }
    }
}

/// The strain of a segment with end-to-end vector `d` (m) and its first two
/// rates `d_dot`, `d_ddot` (m/s, m/s^2), unstretched length `l` (m) changing
/// at the constant rate `l_dot` (m/s), with its first two rates: `[e,
/// e_dot, e_ddot]` (1, 1/s, 1/s^2); `None` for a segment collapsed to a
/// point.
fn strain_series(d: Vec3, d_dot: Vec3, d_ddot: Vec3, l: f64, l_dot: f64) -> Option<[f64; 3]> {
    let r = d.norm();
    if r <= 1e-12 * l {
        return None;
    }
    let u = d / r;
    let r_dot = u.dot(&d_dot);
    let r_ddot = u.dot(&d_ddot) + (d_dot.norm_squared() - r_dot * r_dot) / r;
    let rate = l_dot / l;
    Some([
        r / l - 1.0,
        (r_dot - r * rate) / l,
        (r_ddot - 2.0 * r_dot * rate + 2.0 * r * rate * rate) / l,
    ])
}
