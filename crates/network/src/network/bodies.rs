//! Rigid bodies of a network: a centre-of-mass block and an attitude
//! block each, with lines attached at offsets in body axes.
//!
//! The attitude is the Tether's (crates/model/src/model/rigid_body.rs):
//! `R = R_ref exp([phi]x)`, body axes to the frame, with the rotation
//! vector `phi` (rad) the state and `phi'` its velocity; the body's rate
//! relative to the frame is `w_rel = J_r(phi) phi'` (body axes), its
//! absolute rate `w = w_rel + R^T W_f`. `phi` is folded into `R_ref`
//! between steps when it grows past [`REBASE_ANGLE`].
//!
//! An attachment at offset `d` is at `x + R d` and moves at
//! `v + R (w_rel x d)`. Each line end there pulls the centre of mass with
//! its force `F` and turns the body with the torque `d x R^T F`; with the
//! gravity-gradient torque in orbit, Euler's equation
//! `I w' = tau - w x I w` gives the absolute angular acceleration, and
//! the kinematics of the rotation vector `phi''`.
//!
//! The lumped half segments at a body's attachments ride at its centre of
//! mass (they add to its mass, not to its inertia): exact for the body
//! alone, and within their mass times the offset squared of the body's
//! inertia otherwise (a 1 kg half segment 2 m out on a body of 500 kg m^2:
//! 0.8 %; none where the lines end in single massless segments).

use super::{End, Network};
use crate::matrix::NetworkMatrix;
use nalgebra::UnitQuaternion;
use tether_model::model::frame::FrameState;
use tether_model::model::gravity::Gravity;
use tether_model::model::rigid_body::{self, Kinematics, RigidBody, REBASE_ANGLE};
use tether_model::solver::{Mat3, Vec3};
use topology::{BodyId, BodyKind, Layout, Topology};

/// One rigid body in the state.
#[derive(Clone, Debug, PartialEq)]
pub struct Rigid {
    pub id: BodyId,
    /// Block of its centre of mass.
    pub block: usize,
    /// Block of its attitude.
    pub attitude: usize,
    /// Inertia about the centre of mass (body axes, kg m^2), the
    /// reference attitude, and the torque input (N m, body axes).
    pub body: RigidBody,
    /// The inverse of the inertia (1/(kg m^2)).
    pub inertia_inv: Mat3,
}

/// The rigid bodies of `t` in `layout`, with their inertias; `Err` names
/// a body whose inertia cannot be inverted (the topology's checks refuse
/// those already).
pub(super) fn rigid_bodies(t: &Topology, layout: &Layout) -> Result<Vec<Rigid>, String> {
    let mut out = Vec::new();
    for (i, body) in t.bodies.iter().enumerate() {
        let BodyKind::Rigid(r) = body.kind else {
            continue;
        };
        let id = BodyId::new(i);
        let (Some(block), Some(attitude)) = (layout.body(id), layout.attitude(id)) else {
            return Err(format!("body {}: not in the layout", body.name));
        };
        let [xx, yy, zz, xy, xz, yz] = r.inertia;
        let inertia = Mat3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
        let inertia_inv = inertia
            .try_inverse()
            .ok_or_else(|| format!("body {}: its inertia is singular", body.name))?;
        let [w, x, y, z] = r.attitude;
        let reference = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z));
        out.push(Rigid {
            id,
            block,
            attitude,
            body: RigidBody {
                inertia,
                attachment: Vec3::zeros(),
                reference,
                torque: Vec3::zeros(),
            },
            inertia_inv,
        });
    }
    Ok(out)
}

impl Rigid {
    /// Body axes to frame at the state's `phi` (in `q`).
    pub fn rotation(&self, q: &[Vec3]) -> Mat3 {
        rigid_body::attitude(&self.body.reference, &q[self.attitude])
            .to_rotation_matrix()
            .into_inner()
    }

    /// Its kinematics at `(q, p)` in a frame turning at `frame_rate`
    /// (rad/s, frame components).
    pub fn kinematics(&self, q: &[Vec3], p: &[Vec3], frame_rate: &Vec3) -> Kinematics {
        Kinematics::new(
            &self.body.reference,
            &q[self.attitude],
            &p[self.attitude],
            frame_rate,
        )
    }

    /// Position (m) and velocity (m/s, relative to the frame) of the
    /// point at offset `d` (body axes).
    pub fn point(&self, q: &[Vec3], p: &[Vec3], d: &Vec3) -> (Vec3, Vec3) {
        let rot = self.rotation(q);
        let w_rel = rigid_body::right_jacobian(&q[self.attitude]) * p[self.attitude];
        (
            q[self.block] + rot * d,
            p[self.block] + rot * w_rel.cross(d),
        )
    }
}

impl Network {
    /// The rigid bodies.
    pub fn rigid(&self) -> &[Rigid] {
        &self.rigid
    }

    /// Whether block `b` is a rigid body's attitude.
    pub(super) fn is_attitude(&self, b: usize) -> bool {
        self.masses[b] == 0.0 && b > 0
    }

    /// Turn the torques accumulated in the rigid bodies' attitude blocks
    /// of `a` (N m, body axes) into `phi''` (rad/s^2), adding the gravity
    /// gradient's in orbit: Euler's equation, then the kinematics of the
    /// rotation vector.
    pub(super) fn attitude_accelerations(
        &self,
        f: &FrameState,
        q: &[Vec3],
        p: &[Vec3],
        a: &mut [Vec3],
    ) {
        let frame_rate = f.omega_vec();
        let frame_accel = Vec3::new(0.0, 0.0, f.omega_dot);
        for r in &self.rigid {
            let kin = r.kinematics(q, p, &frame_rate);
            let mut torque = a[r.attitude] + r.body.torque;
            if let Gravity::Central { mu, .. } = self.field.gravity {
                let x = f.k + self.offset(q) + q[r.block];
                let radial = kin.rot.transpose() * x.normalize();
                torque += rigid_body::gravity_gradient_torque(&r.body, mu, x.norm(), &radial);
            }
            let w = kin.omega;
            let omega_dot = r.inertia_inv * (torque - w.cross(&(r.body.inertia * w)));
            a[r.attitude] = rigid_body::phi_acceleration(
                &kin,
                &q[r.attitude],
                &p[r.attitude],
                &omega_dot,
                &frame_rate,
                &frame_accel,
            );
        }
    }

    /// The force (N) of a central field on the rigid bodies' inertia
    /// beyond the point-mass term, added to their centre blocks in `a`;
    /// returns its sum (N). Tiny, but it keeps the energy of a body in
    /// orbit with its gravity-gradient potential exactly conserved.
    pub(super) fn inertia_gravity(&self, f: &FrameState, q: &[Vec3], a: &mut [Vec3]) -> Vec3 {
        let Gravity::Central { mu, .. } = self.field.gravity else {
            return Vec3::zeros();
        };
        let mut sum = Vec3::zeros();
        for r in &self.rigid {
            let x = f.k + self.offset(q) + q[r.block];
            let force = rigid_body::gravity_gradient_force(&r.body, &r.rotation(q), mu, &x);
            a[r.block] += force;
            sum += force;
        }
        sum
    }

    /// Add the rigid bodies' own parts of the Jacobian: the torque of each
    /// attached force turning with the body, the gyroscopic terms and, in
    /// orbit, the gravity gradient's stiffness (as the Tether's; the small
    /// terms of the attitude kinematics are left out, as a simplified
    /// Newton iteration allows).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn attitude_jacobian(
        &self,
        t: f64,
        f: &FrameState,
        q: &[Vec3],
        p: &[Vec3],
        held: Option<&[bool]>,
        dq: &mut NetworkMatrix,
        dp: &mut NetworkMatrix,
    ) {
        let frame_rate = f.omega_vec();
        for (n, s) in self.segments.iter().enumerate() {
            for (side, sign) in [(0, 1.0), (1, -1.0)] {
                let End::Attached { rigid, offset } = s.ends[side] else {
                    continue;
                };
                let r = &self.rigid[rigid];
                let (force, _) = self.segment_held(s, t, q, p, held.map(|h| h[n]));
                let kin = r.kinematics(q, p, &frame_rate);
                let f_body = kin.rot.transpose() * force.direction * (force.tension * sign);
                let stiff = offset.cross_matrix() * f_body.cross_matrix();
                *dq.block_mut(r.attitude, r.attitude) +=
                    kin.jr_inv * r.inertia_inv * stiff * kin.jr;
            }
        }
        for r in &self.rigid {
            let kin = r.kinematics(q, p, &frame_rate);
            let w = kin.omega;
            let i = &r.body.inertia;
            let gyro = (i * w).cross_matrix() - w.cross_matrix() * i;
            let d_omega_d_w =
                r.inertia_inv * gyro - (kin.rot.transpose() * frame_rate).cross_matrix();
            *dp.block_mut(r.attitude, r.attitude) += kin.jr_inv * d_omega_d_w * kin.jr;
            if let Gravity::Central { mu, .. } = self.field.gravity {
                let x = f.k + self.offset(q) + q[r.block];
                let radial = kin.rot.transpose() * x.normalize();
                let gg = rigid_body::gravity_gradient_stiffness(&r.body, mu, x.norm(), &radial);
                *dq.block_mut(r.attitude, r.attitude) += kin.jr_inv * r.inertia_inv * gg * kin.jr;
            }
        }
    }

    /// How a segment end's position (and velocity) moves with the state:
    /// its centre block with the identity, and, at a rigid body, its
    /// attitude block with `-R [d]x J_r` (m/rad; also its velocity's
    /// change with `phi'`, leaving out terms of the body's rate).
    pub(super) fn end_columns(&self, end: End, q: &[Vec3]) -> [Option<(usize, Mat3)>; 2] {
        match end {
            End::Node(b) => [Some((b, Mat3::identity())), None],
            End::Fixed(_) | End::Coupled(_) => [None, None],
            End::Attached { rigid, offset } => {
                let r = &self.rigid[rigid];
                let turn = -r.rotation(q)
                    * offset.cross_matrix()
                    * rigid_body::right_jacobian(&q[r.attitude]);
                [Some((r.block, Mat3::identity())), Some((r.attitude, turn))]
            }
        }
    }

    /// How a force on a segment end enters the accelerations: the centre
    /// block's row by `1 / M`, and, at a rigid body, the attitude's row by
    /// `J_r^-1 I^-1 [d]x R^T` (1/(kg m)).
    pub(super) fn end_rows(&self, end: End, q: &[Vec3]) -> [Option<(usize, Mat3)>; 2] {
        match end {
            End::Node(b) => [Some((b, Mat3::identity() / self.masses[b])), None],
            End::Fixed(_) | End::Coupled(_) => [None, None],
            End::Attached { rigid, offset } => {
                let r = &self.rigid[rigid];
                let b = r.block;
                let turn = rigid_body::right_jacobian_inverse(&q[r.attitude])
                    * r.inertia_inv
                    * offset.cross_matrix()
                    * r.rotation(q).transpose();
                [
                    Some((b, Mat3::identity() / self.masses[b])),
                    Some((r.attitude, turn)),
                ]
            }
        }
    }

    /// Fold each rigid body's rotation vector into its reference attitude
    /// when it exceeds [`REBASE_ANGLE`] (always when `force`), keeping the
    /// attitude and the rate. Returns true when something changed.
    pub fn rebase_attitudes(&mut self, q: &mut [Vec3], p: &mut [Vec3], force: bool) -> bool {
        let mut changed = false;
        for r in &mut self.rigid {
            let phi = q[r.attitude];
            if !force && phi.norm() <= REBASE_ANGLE {
                continue;
            }
            let w_rel = rigid_body::right_jacobian(&phi) * p[r.attitude];
            r.body.reference = rigid_body::attitude(&r.body.reference, &phi);
            r.body.reference.renormalize();
            q[r.attitude] = Vec3::zeros();
            p[r.attitude] = w_rel;
            changed = true;
        }
        changed
    }

    /// Re-express the attitudes in the frame `new` after the reference
    /// orbit moved from `old`: the same absolute attitudes and rates.
    pub(super) fn reframe_attitudes(
        &mut self,
        q: &mut [Vec3],
        p: &mut [Vec3],
        old: &FrameState,
        new: &FrameState,
    ) {
        self.rebase_attitudes(q, p, true);
        let turn = rigid_body::rotation_from_matrix(&(new.rot.transpose() * old.rot))
            .unwrap_or_else(UnitQuaternion::identity);
        for r in &mut self.rigid {
            let rot = r.body.reference.to_rotation_matrix().into_inner();
            let omega = p[r.attitude] + rot.transpose() * old.omega_vec();
            r.body.reference = turn * r.body.reference;
            let rot_new = r.body.reference.to_rotation_matrix().into_inner();
            p[r.attitude] = omega - rot_new.transpose() * new.omega_vec();
        }
    }
}
