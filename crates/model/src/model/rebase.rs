//! Re-basing the state's references between steps, so that the state stays
//! small where precision matters: the reference orbit moves onto the
//! osculating orbit of the centre of mass when the state has drifted far
//! from it (Encke's method, `system` module docs), and a rigid body's
//! rotation vector is folded into its reference attitude when it grows past
//! [`REBASE_ANGLE`] (`rigid_body` module docs). Neither changes an absolute
//! position, velocity, attitude or rate.

use super::frame::{FrameState, Reference, Trajectory};
use super::orbit::KeplerOrbit;
use super::rigid_body::{self, REBASE_ANGLE};
use super::system::{End, TetherSystem};
use crate::solver::Vec3;
use nalgebra::UnitQuaternion;

/// The reference point is re-based on the osculating orbit of the centre of
/// mass when it drifts this far from its Kepler reference (m).
const RECTIFY_DISTANCE: f64 = 1000.0;

/// At time `t` (s): when the reference point of a free system has drifted
/// more than `RECTIFY_DISTANCE` from its Kepler reference, put the
/// reference on the osculating orbit of the reference point and re-express
/// the whole state in its frame. Returns true when it did.
pub fn rectify_reference(sys: &mut TetherSystem, t: f64, q: &mut [Vec3], p: &mut [Vec3]) -> bool {
    let drifted = q[0].norm() > RECTIFY_DISTANCE;
    if sys.a_prescribed || !drifted {
        return false;
    }
    let Reference::Kepler(k) = sys.trajectory.reference() else {
        return false;
    };
    let old = sys.trajectory.reference().frame_at(t);
    let (r, v) = old.to_inertial(&q[0], &p[0]);
    let Ok(orbit) = KeplerOrbit::from_state(k.mu, r, v, t) else {
        return false;
    };
    // Re-express every node in the new frame: same inertial offsets from the
    // (unchanged) reference point.
    let new = Reference::Kepler(orbit);
    let frame = new.frame_at(t);
    let w_old = old.omega_vec();
    for i in 1..=sys.segments() + 1 {
        let dx = old.rot * q[i];
        let dv = old.rot * (p[i] + w_old.cross(&q[i]));
        (q[i], p[i]) = frame.from_inertial(&dx, &dv);
    }
    reframe_attitudes(sys, q, p, &old, &frame);
    sys.trajectory = Trajectory::new(new);
    q[0] = Vec3::zeros();
    p[0] = Vec3::zeros();
    true
}

/// Fold each rigid body's rotation vector into its reference attitude
/// when it exceeds [`REBASE_ANGLE`] (always when `force`), keeping the
/// absolute attitude and rate. Returns true when something changed.
pub fn rebase_attitudes(
    sys: &mut TetherSystem,
    q: &mut [Vec3],
    p: &mut [Vec3],
    force: bool,
) -> bool {
    let mut changed = false;
    for end in [End::A, End::B] {
        let Some((_, k)) = sys.rigid(end) else {
            continue;
        };
        let phi = q[k];
        if !force && phi.norm() <= REBASE_ANGLE {
            continue;
        }
        let omega_rel = rigid_body::right_jacobian(&phi) * p[k];
        if let Some(body) = sys.ends[end].rigid.as_mut() {
            body.reference = rigid_body::attitude(&body.reference, &phi);
            body.reference.renormalize();
        }
        q[k] = Vec3::zeros();
        p[k] = omega_rel;
        changed = true;
    }
    changed
}

/// Re-express the attitudes in a new frame (the reference orbit was
/// re-based from `old` to `new`): same absolute attitude and absolute body
/// rate.
fn reframe_attitudes(
    sys: &mut TetherSystem,
    q: &mut [Vec3],
    p: &mut [Vec3],
    old: &FrameState,
    new: &FrameState,
) {
    rebase_attitudes(sys, q, p, true);
    // A non-finite frame leaves the attitudes as they are; the step then
    // fails on the non-finite state that made it.
    let turn = rigid_body::rotation_from_matrix(&(new.rot.transpose() * old.rot))
        .unwrap_or_else(UnitQuaternion::identity);
    for end in [End::A, End::B] {
        let Some((body, k)) = sys.rigid(end) else {
            continue;
        };
        let rot = body.reference.to_rotation_matrix().into_inner();
        let omega = p[k] + rot.transpose() * old.omega_vec();
        let reference = turn * body.reference;
        let rot_new = reference.to_rotation_matrix().into_inner();
        p[k] = omega - rot_new.transpose() * new.omega_vec();
        if let Some(body) = sys.ends[end].rigid.as_mut() {
            body.reference = reference;
        }
    }
}
