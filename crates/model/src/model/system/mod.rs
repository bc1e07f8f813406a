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

// The system's methods, by concern.
mod forces; // the accelerations
mod jacobian; // their Jacobian, into the bordered matrix
mod layout; // where each unknown sits in the state
mod masses; // node masses, the centre of mass
mod segments; // segment lengths and tensions
mod slack; // which segments are taut, and when that changes
#[cfg(test)]
mod tests;

pub(in crate::model) use forces::AirFrame;
pub use forces::EnvironmentForces;
pub use masses::NodeMasses;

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
}
