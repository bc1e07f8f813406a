//! The reference frame of the state: the trajectory the state is measured
//! from ([`Reference`]), its frame at one instant ([`FrameState`]), and the
//! cache that spares the repeated Kepler solves of one instant
//! ([`FrameCache`]).

use super::orbit::KeplerOrbit;
use crate::solver::{Mat3, Vec3};
use std::cell::Cell;

/// The trajectory the state is measured from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Reference {
    /// An analytic Kepler orbit (central gravity); the state is expressed
    /// in its rotating orbital frame.
    Kepler(KeplerOrbit),
    /// The fixed origin of the ground frame (uniform gravity).
    Fixed,
}

/// The reference point and its frame at one instant. State vectors are
/// components in this frame: `absolute = pos + rot * x`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameState {
    /// Reference position (m) and velocity (m/s), inertial.
    pub pos: Vec3,
    pub vel: Vec3,
    /// Columns: radial, along-track and normal unit vectors (inertial).
    pub rot: Mat3,
    /// The reference position in frame components: `(r, 0, 0)` (m).
    pub k: Vec3,
    /// Angular rate of the frame about its normal (rad/s) and its rate
    /// (rad/s^2).
    pub omega: f64,
    pub omega_dot: f64,
    /// The planet's spin axis (uniform gravity: "up") in frame components.
    pub axis: Vec3,
    /// The fixed ground frame of uniform gravity.
    pub ground: bool,
}

impl FrameState {
    /// Angular velocity vector in frame components (rad/s).
    pub fn omega_vec(&self) -> Vec3 {
        Vec3::new(0.0, 0.0, self.omega)
    }

    /// Fictitious acceleration of a point at `x` moving at `v` in the frame:
    /// Coriolis, Euler and centrifugal terms (m/s^2).
    pub fn fictitious(&self, x: &Vec3, v: &Vec3) -> Vec3 {
        let w = self.omega;
        let wd = self.omega_dot;
        // -2 w x v - wd x x - w x (w x x), with w along z.
        Vec3::new(
            2.0 * w * v.y + wd * x.y + w * w * x.x,
            -2.0 * w * v.x - wd * x.x + w * w * x.y,
            0.0,
        )
    }

    /// The orbital frame (radial, along-track, normal: the columns) of a
    /// point at `x` moving at `v` in this frame, in this frame's components.
    /// The ground frame's is up (z), x, y.
    pub fn orbital_basis(&self, x: &Vec3, v: &Vec3) -> Mat3 {
        if self.ground {
            return Mat3::from_columns(&[Vec3::z(), Vec3::x(), Vec3::y()]);
        }
        let r = self.k + x;
        let vel = self.rot.transpose() * self.vel + v + self.omega_vec().cross(x);
        let radial = r.normalize();
        let normal = r.cross(&vel).normalize();
        Mat3::from_columns(&[radial, normal.cross(&radial), normal])
    }

    /// Absolute position (m) and velocity (m/s) of a frame point `(x, v)`.
    pub fn to_inertial(&self, x: &Vec3, v: &Vec3) -> (Vec3, Vec3) {
        (
            self.pos + self.rot * x,
            self.vel + self.rot * (v + self.omega_vec().cross(x)),
        )
    }

    /// Frame components of an inertial offset `dx` from the reference
    /// position and its rate `dv` relative to the reference velocity.
    pub fn from_inertial(&self, dx: &Vec3, dv: &Vec3) -> (Vec3, Vec3) {
        let x = self.rot.transpose() * dx;
        let v = self.rot.transpose() * dv - self.omega_vec().cross(&x);
        (x, v)
    }
}

impl Reference {
    /// The reference frame at `t` (s).
    pub fn frame_at(&self, t: f64) -> FrameState {
        match self {
            Reference::Kepler(orbit) => {
                let (r, v) = orbit.state_at(t);
                let rn = r.norm();
                let h = r.cross(&v);
                let radial = r / rn;
                let normal = h / h.norm();
                let along = normal.cross(&radial);
                let rot = Mat3::from_columns(&[radial, along, normal]);
                let omega = h.norm() / (rn * rn);
                let r_dot = r.dot(&v) / rn;
                FrameState {
                    pos: r,
                    vel: v,
                    rot,
                    k: Vec3::new(rn, 0.0, 0.0),
                    omega,
                    omega_dot: -2.0 * omega * r_dot / rn,
                    axis: rot.transpose() * Vec3::z(),
                    ground: false,
                }
            }
            Reference::Fixed => FrameState {
                pos: Vec3::zeros(),
                vel: Vec3::zeros(),
                rot: Mat3::identity(),
                k: Vec3::zeros(),
                omega: 0.0,
                omega_dot: 0.0,
                axis: Vec3::z(),
                ground: true,
            },
        }
    }
}

/// The reference trajectory and the cache of its frames: what the system's
/// states are measured from.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    reference: Reference,
    frames: FrameCache,
}

impl Trajectory {
    /// The trajectory `reference`, nothing cached yet.
    pub fn new(reference: Reference) -> Self {
        Trajectory {
            reference,
            frames: FrameCache::default(),
        }
    }

    /// The reference it follows.
    pub fn reference(&self) -> Reference {
        self.reference
    }

    /// The frame at `t` (s), from the cache when it holds that instant.
    pub fn frame(&self, t: f64) -> FrameState {
        self.frames.frame(&self.reference, t)
    }
}

/// The last frame computed, with its time and reference: the Newton
/// iterations of a stage, and the Jacobian and outputs, ask for the same
/// instant several times, and each frame costs a Kepler solve. A cache, not
/// part of the value: two caches always compare equal.
#[derive(Clone, Debug, Default)]
pub struct FrameCache(Cell<Option<(f64, Reference, FrameState)>>);

impl FrameCache {
    /// The frame of `reference` at `t` (s), from the cache when it holds
    /// that instant.
    pub fn frame(&self, reference: &Reference, t: f64) -> FrameState {
        if let Some((tc, cached, f)) = self.0.get() {
            if tc == t && cached == *reference {
                return f;
            }
        }
        let f = reference.frame_at(t);
        self.0.set(Some((t, *reference, f)));
        f
    }
}

impl PartialEq for FrameCache {
    fn eq(&self, _other: &Self) -> bool {
        true
    }
}
