//! Rigid end bodies (docs/physics.md section 2.5, seed 002 eq. 6-7).
//!
//! A rigid end body has mass `m_b`, an inertia tensor `I` about its centre
//! of mass (body axes) and the tether attached at `d` (body axes, from the
//! centre of mass). The state holds the **attachment point** `x_k` as the
//! chain node, so the tether stays a block-tridiagonal chain, and the
//! attitude as an extra block:
//!
//! - attitude `R = R_ref exp([phi]x)` (body to frame): a unit quaternion
//!   `R_ref`, fixed between re-basings, times the rotation vector `phi`
//!   (rad) of the state, which is folded into `R_ref` whenever it grows
//!   past [`REBASE_ANGLE`]; no Euler angles anywhere;
//! - the state velocity is `phi'` (rad/s); the body rate relative to the
//!   frame is `w_rel = J_r(phi) phi'` (body axes, `J_r` the right Jacobian
//!   of the rotation group) and the absolute rate `w = w_rel + R^T W_f` with
//!   `W_f` the frame's rate.
//!
//! The lumped tether mass `m_t` at the attachment node moves rigidly with
//! the body. With `F_t` the forces on the node (tether, its gravity) and
//! `F_c` those at the centre of mass (thrust, drag, the body's gravity), the
//! node's acceleration `a_k = a_c + w' x d + w x (w x d)` (seed 002 eq. 7) and
//! Euler's equation (seed 002 eq. 6, with the gravity-gradient torque about
//! the **local radial** direction `u_r`)
//!
//! ```text
//! I w' = -w x I w + d x L + 3 mu / r^3 (u_r x I u_r) + M
//! ```
//!
//! with `L = F_t - m_t a_k` the force the node passes to the body, give a
//! 6x6 linear system in `(a_k, w')`. Eliminating `a_k`:
//!
//! ```text
//! (I + mu_r (|d|^2 1 - d d^T)) w' = -w x I w + M + tau_gg
//!         + d x ((m_b/M) F_t - (m_t/M) (F_c + m_b w x (w x d)))
//! M a_k = F_t + F_c + m_b (w' x d + w x (w x d))
//! ```
//!
//! with `M = m_b + m_t` and `mu_r = m_b m_t / M`: the inertia about the
//! combined centre of mass, as it should be.

use crate::solver::{Mat3, Vec3};
use nalgebra::UnitQuaternion;

/// `phi` is folded into the reference attitude when `|phi|` exceeds this
/// (rad), far from the singularity of `J_r` at `2 pi`.
pub const REBASE_ANGLE: f64 = 0.5;

/// The rigid-body parameters of one end body.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BodyParams {
    /// The body is rigid (with attitude) rather than a point mass.
    pub rigid: bool,
    /// Inertia tensor about the centre of mass, body axes (kg m^2):
    /// `xx, yy, zz, xy, xz, yz` (the products of inertia are the matrix's
    /// off-diagonal entries, so `I_xy = -sum m x y`).
    pub inertia: [f64; 6],
    /// Tether attachment point from the centre of mass, body axes (m).
    pub attachment: [f64; 3],
    /// Initial body rates relative to the orbital frame, body axes (rad/s).
    pub initial_rate: [f64; 3],
}

/// Why an inertia tensor is not that of a real mass distribution, with
/// its principal moments (kg m^2, ascending).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum UnphysicalInertia {
    /// It is not positive definite.
    NotPositiveDefinite([f64; 3]),
    /// The largest principal moment exceeds the sum of the other two.
    LargestExceedsSum([f64; 3]),
}

impl BodyParams {
    /// The inertia tensor as a matrix (kg m^2).
    pub fn inertia_matrix(&self) -> Mat3 {
        let [xx, yy, zz, xy, xz, yz] = self.inertia;
        Mat3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
    }

    /// What keeps the inertia tensor from being physical: it must be
    /// positive definite, and each principal moment at most the sum of the
    /// other two (to 1e-9). `None` when it is physical, or when an entry is
    /// not finite (an eigen-decomposition of those would not converge).
    pub fn unphysical_inertia(&self) -> Option<UnphysicalInertia> {
        if !self.inertia.iter().all(|x| x.is_finite()) {
            return None;
        }
        let m = self.inertia_matrix();
        let mut eig: Vec<f64> = m.symmetric_eigenvalues().iter().copied().collect();
        eig.sort_by(f64::total_cmp);
        let moments = [eig[0], eig[1], eig[2]];
        let [a, b, c] = moments;
        if a.is_nan() || a <= 0.0 {
            Some(UnphysicalInertia::NotPositiveDefinite(moments))
        } else if c > (a + b) * (1.0 + 1e-9) {
            Some(UnphysicalInertia::LargestExceedsSum(moments))
        } else {
            None
        }
    }
}

/// The constant description of a rigid end body and its attitude reference.
#[derive(Clone, Debug, PartialEq)]
pub struct RigidBody {
    /// Inertia tensor about the centre of mass, body axes (kg m^2).
    pub inertia: Mat3,
    /// Attachment point of the tether from the centre of mass, body axes (m).
    pub attachment: Vec3,
    /// Attitude at `phi = 0` (body to frame).
    pub reference: UnitQuaternion<f64>,
    /// Applied torque, body axes (N m): the `torque` inputs.
    pub torque: Vec3,
}

/// Coefficients `a = (1 - cos t) / t^2`, `b = (t - sin t) / t^3` of the
/// right Jacobian and `a'(t) / t`, `b'(t) / t`, for `t = |phi|`; series
/// below 1e-2 rad, where the closed forms lose digits.
fn coefficients(theta: f64) -> [f64; 4] {
    let t2 = theta * theta;
    if theta < 1e-2 {
        return [
            0.5 - t2 / 24.0 + t2 * t2 / 720.0,
            1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0,
            -1.0 / 12.0 + t2 / 180.0 - t2 * t2 / 6720.0,
            -1.0 / 60.0 + t2 / 1260.0 - t2 * t2 / 60480.0,
        ];
    }
    let s = libm::sin(theta);
    let one_minus_cos = 2.0 * libm::sin(0.5 * theta).powi(2);
    let a = one_minus_cos / t2;
    let b = (theta - s) / (t2 * theta);
    let da = (theta * s - 2.0 * one_minus_cos) / (t2 * t2);
    let db = (theta * one_minus_cos - 3.0 * (theta - s)) / (t2 * t2 * theta);
    [a, b, da, db]
}

/// The right Jacobian `J_r(phi)`: `w_rel = J_r(phi) phi'` for
/// `R = R_ref exp([phi]x)`.
pub fn right_jacobian(phi: &Vec3) -> Mat3 {
    let [a, b, _, _] = coefficients(phi.norm());
    let k = phi.cross_matrix();
    Mat3::identity() - k * a + k * k * b
}

/// The inverse of [`right_jacobian`] (finite for `|phi| < 2 pi`).
pub fn right_jacobian_inverse(phi: &Vec3) -> Mat3 {
    let theta = phi.norm();
    let c = if theta < 1e-2 {
        let t2 = theta * theta;
        1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0
    } else {
        1.0 / (theta * theta) - 1.0 / (2.0 * theta * libm::tan(0.5 * theta))
    };
    let k = phi.cross_matrix();
    Mat3::identity() + k * 0.5 + k * k * c
}

/// `(d/dt J_r(phi)) phi'` (rad/s^2), the term that with `J_r phi''` makes up
/// the body's angular acceleration relative to the frame.
pub fn right_jacobian_rate(phi: &Vec3, phi_dot: &Vec3) -> Vec3 {
    let [_, b, da, db] = coefficients(phi.norm());
    let s = phi.dot(phi_dot);
    let pxv = phi.cross(phi_dot);
    -pxv * (da * s) + phi.cross(&pxv) * (db * s) + phi_dot.cross(&pxv) * b
}

/// The rotation nearest to `m`, which must be a rotation matrix up to
/// round-off: nalgebra's iterative extraction (`UnitQuaternion::from_matrix`,
/// same tolerance and starting guess, so the same result) with at most 100
/// iterations instead of no bound. `None` for a matrix that is not finite or
/// not orthonormal to 1e-6: on those the unbounded iteration never ends
/// (found by fuzzing: `planet.mu` = 2.2e-308 gives a NaN orbital frame, and
/// fmi2ExitInitializationMode hung).
pub fn nearest_rotation(m: &Mat3) -> Option<UnitQuaternion<f64>> {
    let orthonormal = (m.transpose() * m - Mat3::identity()).amax() < 1e-6;
    if !(m.iter().all(|x| x.is_finite()) && orthonormal) {
        return None;
    }
    Some(UnitQuaternion::from_matrix_eps(
        m,
        f64::EPSILON,
        100,
        UnitQuaternion::identity(),
    ))
}

/// The attitude (body to frame) at rotation vector `phi` from `reference`.
pub fn attitude(reference: &UnitQuaternion<f64>, phi: &Vec3) -> UnitQuaternion<f64> {
    reference * UnitQuaternion::from_scaled_axis(*phi)
}

/// Iterations allowed to [`rotation_from_matrix`]; an orthonormal matrix
/// needs a handful.
const ROTATION_ITERATIONS: usize = 1000;

/// The rotation nearest to `m` (Mueller et al.'s iteration, as
/// `UnitQuaternion::from_matrix`, which gives the same result whenever it
/// converges), or `None` when `m` is not finite. nalgebra's `from_matrix`
/// iterates without bound: on a matrix with a NaN it never returns.
pub fn rotation_from_matrix(m: &Mat3) -> Option<UnitQuaternion<f64>> {
    if !m.iter().all(|x| x.is_finite()) {
        return None;
    }
    let r = nalgebra::Rotation3::from_matrix_eps(
        m,
        f64::EPSILON,
        ROTATION_ITERATIONS,
        nalgebra::Rotation3::identity(),
    );
    Some(UnitQuaternion::from_rotation_matrix(&r))
}

/// Forces and masses acting on one rigid end body at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Loads {
    /// Forces on the attachment node (N, frame components): the tether and
    /// the gravity of the lumped tether mass.
    pub at_attachment: Vec3,
    /// Forces at the centre of mass (N, frame components).
    pub at_centre: Vec3,
    /// Torque about the centre of mass besides the tether's (N m, body axes):
    /// the input and the gravity gradient.
    pub torque: Vec3,
    /// Body mass `m_b` and lumped tether mass `m_t` at the node (kg).
    pub body_mass: f64,
    pub node_mass: f64,
}

/// The body's kinematic state at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Kinematics {
    /// Body to frame.
    pub rot: Mat3,
    /// Absolute angular velocity, body axes (rad/s).
    pub omega: Vec3,
    /// Angular velocity relative to the frame, body axes (rad/s).
    pub omega_rel: Vec3,
    /// `J_r(phi)` and its inverse.
    pub jr: Mat3,
    pub jr_inv: Mat3,
}

impl Kinematics {
    /// From the reference attitude, `phi`, `phi'` and the frame's angular
    /// velocity `frame_rate` (rad/s, frame components).
    pub fn new(
        reference: &UnitQuaternion<f64>,
        phi: &Vec3,
        phi_dot: &Vec3,
        frame_rate: &Vec3,
    ) -> Self {
        let rot = attitude(reference, phi).to_rotation_matrix().into_inner();
        let jr = right_jacobian(phi);
        let omega_rel = jr * phi_dot;
        Kinematics {
            rot,
            omega: omega_rel + rot.transpose() * frame_rate,
            omega_rel,
            jr,
            jr_inv: right_jacobian_inverse(phi),
        }
    }
}

/// The response of a rigid body to its loads.
#[derive(Clone, Copy, Debug)]
pub struct Response {
    /// Acceleration of the attachment node in a non-rotating frame
    /// translating with the reference point (m/s^2, frame components).
    pub attachment: Vec3,
    /// Absolute angular acceleration, body axes (rad/s^2).
    pub omega_dot: Vec3,
}

/// The inverse of the inertia of the body and its node's lumped mass about
/// their common centre, `I + m_b m_t / (m_b + m_t) (|d|^2 1 - d d^T)`
/// (1/(kg m^2)); `None` if singular.
pub fn combined_inertia_inverse(body: &RigidBody, body_mass: f64, node_mass: f64) -> Option<Mat3> {
    let d = body.attachment;
    let mu = body_mass * node_mass / (body_mass + node_mass);
    (body.inertia + (Mat3::identity() * d.norm_squared() - d * d.transpose()) * mu).try_inverse()
}

/// Solve the coupled translation and rotation of the body (module docs).
pub fn respond(body: &RigidBody, k: &Kinematics, loads: &Loads) -> Option<Response> {
    let d = body.attachment;
    let (mb, mt) = (loads.body_mass, loads.node_mass);
    let total = mb + mt;
    let w = k.omega;
    let rt = k.rot.transpose();
    let f_t = rt * loads.at_attachment;
    let f_c = rt * loads.at_centre;
    let centripetal = w.cross(&w.cross(&d));
    let inertia_eff_inv = combined_inertia_inverse(body, mb, mt)?;
    let lever = f_t * (mb / total) - (f_c + centripetal * mb) * (mt / total);
    let rhs = -w.cross(&(body.inertia * w)) + d.cross(&lever) + loads.torque;
    let omega_dot = inertia_eff_inv * rhs;
    let a_body = (f_t + f_c + (centripetal + omega_dot.cross(&d)) * mb) / total;
    Some(Response {
        attachment: k.rot * a_body,
        omega_dot,
    })
}

/// The state acceleration `phi''` (rad/s^2) for an absolute angular
/// acceleration `omega_dot` (body axes) in a frame turning at `frame_rate`
/// with rate `frame_accel` (frame components).
pub fn phi_acceleration(
    k: &Kinematics,
    phi: &Vec3,
    phi_dot: &Vec3,
    omega_dot: &Vec3,
    frame_rate: &Vec3,
    frame_accel: &Vec3,
) -> Vec3 {
    let rt = k.rot.transpose();
    let rel = omega_dot - rt * frame_accel + k.omega_rel.cross(&(rt * frame_rate));
    k.jr_inv * (rel - right_jacobian_rate(phi, phi_dot))
}

/// Gravity-gradient torque `3 mu / r^3 (u_r x I u_r)` (N m, body axes) for
/// the radial unit vector `radial` in body axes at distance `r` (m).
pub fn gravity_gradient_torque(body: &RigidBody, mu: f64, r: f64, radial: &Vec3) -> Vec3 {
    radial.cross(&(body.inertia * radial)) * (3.0 * mu / r.powi(3))
}

/// `d tau_gg / d theta` (N m/rad) for a small body rotation `theta`.
pub fn gravity_gradient_stiffness(body: &RigidBody, mu: f64, r: f64, radial: &Vec3) -> Mat3 {
    let u = radial.cross_matrix();
    (u * body.inertia - (body.inertia * radial).cross_matrix()) * u * (3.0 * mu / r.powi(3))
}

/// The force (N, frame components) of a central field on the body's
/// inertia beyond the point-mass term: minus the gradient with respect to
/// the position `r` (frame components, m) of [`gravity_gradient_energy`],
/// `-(3 mu / r^4) [(tr I / 2 - 5/2 u.J u) u + J u]` with `u = r / |r|` and
/// `J = R I R^T` the inertia in frame components. It is tiny (1e-7 N for
/// 1e6 kg m^2 in low orbit) but it is what makes the energy with the
/// gravity-gradient potential exactly conserved.
pub fn gravity_gradient_force(body: &RigidBody, rot: &Mat3, mu: f64, r: &Vec3) -> Vec3 {
    let rn = r.norm();
    let u = r / rn;
    let j = rot * body.inertia * rot.transpose();
    let ju = j * u;
    -(u * (0.5 * body.inertia.trace() - 2.5 * u.dot(&ju)) + ju) * (3.0 * mu / rn.powi(4))
}

/// Rotational kinetic energy `w . I w / 2` (J).
pub fn rotational_energy(body: &RigidBody, omega: &Vec3) -> f64 {
    0.5 * omega.dot(&(body.inertia * omega))
}

/// Gravity-gradient potential of the body's inertia about its centre of
/// mass in a central field, `mu / (2 r^3) (3 u_r . I u_r - tr I)` (J):
/// the second-order term of MacCullagh's formula, whose gradient is the
/// torque above.
pub fn gravity_gradient_energy(body: &RigidBody, mu: f64, r: f64, radial: &Vec3) -> f64 {
    mu / (2.0 * r.powi(3)) * (3.0 * radial.dot(&(body.inertia * radial)) - body.inertia.trace())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exp(phi: &Vec3) -> Mat3 {
        UnitQuaternion::from_scaled_axis(*phi)
            .to_rotation_matrix()
            .into_inner()
    }

    /// `R^T dR/dt = [J_r phi']x` by central differences of the exponential
    /// map, at small and large angles (each side of the series switch).
    #[test]
    fn rotation_from_a_non_finite_matrix_returns() {
        assert!(rotation_from_matrix(&Mat3::from_element(f64::NAN)).is_none());
        let mut m = Mat3::identity();
        m[(1, 2)] = f64::INFINITY;
        assert!(rotation_from_matrix(&m).is_none());
        let r = nalgebra::Rotation3::from_euler_angles(0.3, -1.2, 2.9);
        let q = rotation_from_matrix(r.matrix()).unwrap();
        assert_eq!(q, UnitQuaternion::from_matrix(r.matrix()));
    }

    #[test]
    fn right_jacobian_maps_phi_rate_to_body_rate() {
        for phi in [
            Vec3::new(1e-3, -2e-3, 5e-4),
            Vec3::new(0.3, -0.2, 0.9),
            Vec3::new(-2.0, 1.0, 1.5),
        ] {
            let v = Vec3::new(0.2, -0.7, 0.4);
            let h = 1e-6;
            let dr = (exp(&(phi + v * h)) - exp(&(phi - v * h))) / (2.0 * h);
            let w = exp(&phi).transpose() * dr;
            let expected = Vec3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
            let got = right_jacobian(&phi) * v;
            assert!((got - expected).norm() < 1e-8, "{got} vs {expected}");
            let back = right_jacobian_inverse(&phi) * got;
            assert!((back - v).norm() < 1e-12);
        }
    }

    /// `(d/dt J_r) phi'` against a central difference of `J_r` along the
    /// path `phi + t phi'`.
    #[test]
    fn right_jacobian_rate_matches_a_difference() {
        for phi in [Vec3::new(2e-3, 1e-3, -3e-3), Vec3::new(0.4, -0.8, 0.3)] {
            let v = Vec3::new(-0.3, 0.5, 0.8);
            let h = 1e-5;
            let dj = (right_jacobian(&(phi + v * h)) - right_jacobian(&(phi - v * h))) / (2.0 * h);
            let expected = dj * v;
            let got = right_jacobian_rate(&phi, &v);
            assert!((got - expected).norm() < 1e-9, "{got} vs {expected}");
        }
    }

    /// A free body with no tether mass: the node acceleration is the centre's
    /// plus the rigid-body terms, and a force through the centre of mass
    /// gives no angular acceleration.
    #[test]
    fn force_along_the_lever_arm_does_not_turn_the_body() {
        let body = RigidBody {
            inertia: Mat3::from_diagonal(&Vec3::new(100.0, 125.0, 150.0)),
            attachment: Vec3::new(0.75, 0.0, 0.0),
            reference: UnitQuaternion::identity(),
            torque: Vec3::zeros(),
        };
        let k = Kinematics::new(
            &body.reference,
            &Vec3::zeros(),
            &Vec3::zeros(),
            &Vec3::zeros(),
        );
        let loads = Loads {
            at_attachment: Vec3::new(40.0, 0.0, 0.0),
            at_centre: Vec3::zeros(),
            torque: Vec3::zeros(),
            body_mass: 500.0,
            node_mass: 0.0,
        };
        let r = respond(&body, &k, &loads).expect("invertible");
        assert!(r.omega_dot.norm() < 1e-15);
        assert!((r.attachment - Vec3::new(0.08, 0.0, 0.0)).norm() < 1e-15);
        // A lateral force: w' = d x F / I and a_k = F/m + w' x d.
        let loads = Loads {
            at_attachment: Vec3::new(0.0, 10.0, 0.0),
            ..loads
        };
        let r = respond(&body, &k, &loads).expect("invertible");
        let wd = 0.75 * 10.0 / 150.0;
        assert!((r.omega_dot - Vec3::new(0.0, 0.0, wd)).norm() < 1e-15);
        let a = 10.0 / 500.0 + wd * 0.75;
        assert!((r.attachment - Vec3::new(0.0, a, 0.0)).norm() < 1e-15);
    }

    /// The force is minus the positional gradient of the same energy.
    #[test]
    fn gravity_gradient_force_is_the_positional_gradient_of_its_energy() {
        let body = RigidBody {
            inertia: Mat3::new(120.0, 5.0, -3.0, 5.0, 90.0, 2.0, -3.0, 2.0, 60.0),
            attachment: Vec3::zeros(),
            reference: UnitQuaternion::identity(),
            torque: Vec3::zeros(),
        };
        let rot = exp(&Vec3::new(0.3, -0.2, 0.5));
        let mu = 3.986e14;
        let r = Vec3::new(6.0e6, 2.0e6, 1.0e6);
        let energy = |r: &Vec3| {
            let radial = rot.transpose() * r.normalize();
            gravity_gradient_energy(&body, mu, r.norm(), &radial)
        };
        let f = gravity_gradient_force(&body, &rot, mu, &r);
        let h = 10.0;
        for axis in 0..3 {
            let mut dr = Vec3::zeros();
            dr[axis] = h;
            let grad = (energy(&(r + dr)) - energy(&(r - dr))) / (2.0 * h);
            assert!(
                (grad + f[axis]).abs() < 1e-6 * f.norm(),
                "{axis}: {grad} vs {}",
                f[axis]
            );
        }
    }

    /// The torque is minus the gradient of the gravity-gradient energy:
    /// for a small rotation `theta` of the body, `dE = -tau . theta`; and
    /// the stiffness is the derivative of the torque.
    #[test]
    fn gravity_gradient_torque_is_the_gradient_of_its_energy() {
        let body = RigidBody {
            inertia: Mat3::new(120.0, 5.0, -3.0, 5.0, 90.0, 2.0, -3.0, 2.0, 60.0),
            attachment: Vec3::zeros(),
            reference: UnitQuaternion::identity(),
            torque: Vec3::zeros(),
        };
        let (mu, r) = (3.986e14, 6.7e6);
        let u = Vec3::new(0.6, 0.48, 0.64);
        let tau = gravity_gradient_torque(&body, mu, r, &u);
        let stiff = gravity_gradient_stiffness(&body, mu, r, &u);
        let h = 1e-6;
        for axis in 0..3 {
            let mut th = Vec3::zeros();
            th[axis] = h;
            // A body rotation by theta turns the body-axis radial by -theta.
            let rotated = |th: &Vec3| exp(th).transpose() * u;
            let de = (gravity_gradient_energy(&body, mu, r, &rotated(&th))
                - gravity_gradient_energy(&body, mu, r, &rotated(&-th)))
                / (2.0 * h);
            assert!((de + tau[axis]).abs() < 1e-6 * tau.norm().max(1e-12));
            let dtau = (gravity_gradient_torque(&body, mu, r, &rotated(&th))
                - gravity_gradient_torque(&body, mu, r, &rotated(&-th)))
                / (2.0 * h);
            let col = stiff.column(axis).into_owned();
            assert!((dtau - col).norm() < 1e-6 * stiff.norm());
        }
    }
}
