//! Where a network's positions are measured from and the gravity it
//! feels: the fixed ground frame of uniform gravity, or the rotating
//! orbital frame of a Kepler reference orbit under central gravity, as
//! the Tether's (crates/model/src/model/frame.rs and gravity.rs).
//!
//! In orbit, each block's position is measured from the reference point
//! plus the reference block's offset `q[0]` (m), in the orbital frame of
//! the reference point (x radial, y along-track, z normal); velocities are
//! relative to that rotating frame. Gravity enters as the difference from
//! the reference orbit's own (Encke's method), plus the frame's Coriolis,
//! Euler and centrifugal accelerations. A network with no fixed point has
//! its reference block follow the centre of mass, as the Tether's free
//! system: the block accelerates by the mass-weighted mean gravity
//! difference, and every other block by its own less that mean, so that
//! the offsets stay the size of the network. A fixed point stays where
//! the file puts it in the orbital frame, and the reference block stays
//! at the reference point.

use super::Network;
use crate::matrix::NetworkMatrix;
use tether_model::model::frame::{FrameState, Reference, Trajectory};
use tether_model::model::gravity::Gravity;
use tether_model::model::orbit::{Elements, KeplerOrbit};
use tether_model::solver::{Mat3, Vec3};
use topology::{PointKind, Topology};

/// The reference block is re-based on the osculating orbit of the centre
/// of mass when it drifts this far from its Kepler reference (m), as the
/// Tether's.
const RECTIFY_DISTANCE: f64 = 1000.0;

/// The frame of a network's positions and its gravity.
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    pub gravity: Gravity,
    /// The reference trajectory (Kepler, or the fixed ground origin) and
    /// the cache of its frames.
    pub trajectory: Trajectory,
    /// Whether the reference block follows the centre of mass (central
    /// gravity with no fixed point).
    pub follows_cm: bool,
    /// Characteristic rate of motion in the field (rad/s): the mean motion
    /// of the reference orbit, zero under uniform gravity.
    pub orbit_rate: f64,
}

impl Field {
    /// The field of `t`'s environment and orbit.
    pub fn of(t: &Topology) -> Field {
        let env = &t.environment;
        match env.gravity {
            topology::Gravity::Uniform => Field {
                gravity: Gravity::Uniform { g: env.g },
                trajectory: Trajectory::new(Reference::Fixed),
                follows_cm: false,
                orbit_rate: 0.0,
            },
            topology::Gravity::Central => {
                let o = &t.orbit;
                let elements = Elements {
                    perigee_radius: env.planet_radius + o.altitude,
                    eccentricity: o.eccentricity,
                    inclination: o.inclination,
                    raan: o.raan,
                    arg_perigee: o.arg_perigee,
                    true_anomaly: o.true_anomaly,
                };
                let orbit = KeplerOrbit::from_elements(env.mu, &elements, 0.0);
                // A fixed or coupled point is prescribed in the frame.
                let fixed = t.points.iter().any(|p| p.kind != PointKind::Free);
                Field {
                    gravity: Gravity::Central {
                        mu: env.mu,
                        radius: env.planet_radius,
                        j2: env.j2,
                    },
                    trajectory: Trajectory::new(Reference::Kepler(orbit)),
                    follows_cm: !fixed,
                    orbit_rate: (env.mu / orbit.semi_major_axis().powi(3)).sqrt(),
                }
            }
        }
    }

    /// Whether the frame rotates with an orbit.
    pub fn in_orbit(&self) -> bool {
        matches!(self.gravity, Gravity::Central { .. })
    }

    /// The frame at `t` (s).
    pub fn frame(&self, t: f64) -> FrameState {
        self.trajectory.frame(t)
    }
}

impl Network {
    /// The frame of the positions and the gravity.
    pub fn field(&self) -> &Field {
        &self.field
    }

    /// Whether block `b` carries a state that moves: every block but the
    /// reference, and the reference when it follows the centre of mass.
    pub fn moves(&self, b: usize) -> bool {
        b > 0 || self.field.follows_cm
    }

    /// The reference block's offset (m): `q[0]` when it follows the
    /// centre of mass, zero otherwise.
    pub(super) fn offset(&self, q: &[Vec3]) -> Vec3 {
        if self.field.follows_cm {
            q[0]
        } else {
            Vec3::zeros()
        }
    }

    /// The positions of the blocks in the frame (m): from the reference
    /// point, the reference block's offset added (the reference block's
    /// own entry is its offset).
    pub fn frame_positions(&self, q: &[Vec3]) -> Vec<Vec3> {
        let q0 = self.offset(q);
        q.iter()
            .enumerate()
            .map(|(b, x)| if b == 0 { q0 } else { q0 + x })
            .collect()
    }

    /// The state of positions `x` and velocities `v` in the frame (m,
    /// m/s, one per block, the reference block's ignored): the reference
    /// block at their centre of mass when it follows it.
    pub(super) fn state_from_frame(
        &self,
        mut x: Vec<Vec3>,
        mut v: Vec<Vec3>,
    ) -> (Vec<Vec3>, Vec<Vec3>) {
        x[0] = Vec3::zeros();
        v[0] = Vec3::zeros();
        if !self.field.follows_cm {
            return (x, v);
        }
        let total: f64 = self.masses.iter().skip(1).sum();
        let centre = |y: &[Vec3]| {
            y.iter()
                .zip(&self.masses)
                .skip(1)
                .map(|(y, m)| y * *m)
                .sum::<Vec3>()
                / total
        };
        let (xc, vc) = (centre(&x), centre(&v));
        for (y, c) in [(&mut x, xc), (&mut v, vc)] {
            for (b, y) in y.iter_mut().enumerate().skip(1) {
                if self.masses[b] > 0.0 {
                    *y -= c;
                }
            }
            y[0] = c;
        }
        (x, v)
    }

    /// Turn the forces in `a` (N) into accelerations (m/s^2) in the
    /// orbital frame at `t`: gravity's difference from the reference
    /// orbit's, the frame's fictitious accelerations, and the reference
    /// block's following of the centre of mass (module docs).
    pub(super) fn orbit_accelerations(&self, t: f64, q: &[Vec3], p: &[Vec3], a: &mut [Vec3]) {
        let f = self.field.frame(t);
        let q0 = self.offset(q);
        // The rigid bodies' inertia in the field and the applied forces:
        // external forces on the whole.
        let mut mean = self.inertia_gravity(&f, q, a) + self.external.iter().sum::<Vec3>();
        let mut total = 0.0;
        for b in 1..a.len() {
            let m = self.masses[b];
            if m == 0.0 {
                continue; // an attitude
            }
            let g = self.field.gravity.difference(&f.k, &(q0 + q[b]), &f.axis);
            mean += g * m;
            total += m;
            a[b] = a[b] / m + g;
        }
        if !self.field.follows_cm {
            for b in (1..a.len()).filter(|&b| self.masses[b] > 0.0) {
                a[b] += f.fictitious(&q[b], &p[b]);
            }
            a[0] = Vec3::zeros();
            return;
        }
        mean /= total;
        for b in (1..a.len()).filter(|&b| self.masses[b] > 0.0) {
            a[b] += f.fictitious(&q[b], &p[b]) - mean;
        }
        a[0] = mean + f.fictitious(&q[0], &p[0]);
    }

    /// Add the orbit's part of the Jacobian, accelerations over positions
    /// and velocities of the same block: the point-mass gravity gradient
    /// and the centrifugal and Euler terms, and the Coriolis term. As the
    /// Tether's, it leaves out the gradient's coupling through the
    /// reference block and the centre of mass (of the order of the
    /// gradient, 1e-6 1/s^2, against stiffnesses over masses).
    pub(super) fn orbit_jacobian(
        &self,
        t: f64,
        q: &[Vec3],
        dq: &mut NetworkMatrix,
        dp: &mut NetworkMatrix,
    ) {
        let f = self.field.frame(t);
        let (w, wd) = (f.omega, f.omega_dot);
        let centrifugal = Mat3::new(w * w, wd, 0.0, -wd, w * w, 0.0, 0.0, 0.0, 0.0);
        let coriolis = Mat3::new(0.0, 2.0 * w, 0.0, -2.0 * w, 0.0, 0.0, 0.0, 0.0, 0.0);
        let q0 = self.offset(q);
        let translates = |b: usize| self.moves(b) && !self.is_attitude(b);
        for (b, x) in q.iter().enumerate().filter(|(b, _)| translates(*b)) {
            let rho = if b == 0 { q0 } else { q0 + x };
            *dq.block_mut(b, b) += self.field.gravity.gradient(&(f.k + rho)) + centrifugal;
            *dp.block_mut(b, b) += coriolis;
        }
    }

    /// At time `t` (s): when the reference block has drifted more than
    /// [`RECTIFY_DISTANCE`] from its Kepler reference, put the reference
    /// on the osculating orbit of the reference block and re-express the
    /// state in its frame (no absolute position or velocity changes).
    /// Returns true when it did.
    pub fn rectify(&mut self, t: f64, q: &mut [Vec3], p: &mut [Vec3]) -> bool {
        if !self.field.follows_cm || q[0].norm() <= RECTIFY_DISTANCE {
            return false;
        }
        let Reference::Kepler(k) = self.field.trajectory.reference() else {
            return false;
        };
        let old = self.field.frame(t);
        let (r, v) = old.to_inertial(&q[0], &p[0]);
        let Ok(orbit) = KeplerOrbit::from_state(k.mu, r, v, t) else {
            return false;
        };
        let new = Reference::Kepler(orbit);
        let frame = new.frame_at(t);
        let w_old = old.omega_vec();
        for b in (1..q.len()).filter(|&b| !self.is_attitude(b)) {
            let dx = old.rot * q[b];
            let dv = old.rot * (p[b] + w_old.cross(&q[b]));
            (q[b], p[b]) = frame.from_inertial(&dx, &dv);
        }
        self.reframe_attitudes(q, p, &old, &frame);
        self.field.trajectory = Trajectory::new(new);
        q[0] = Vec3::zeros();
        p[0] = Vec3::zeros();
        true
    }
}
