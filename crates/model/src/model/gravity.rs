//! Gravity: central (point mass plus J2) or uniform.
//!
//! Positions are carried relative to a reference point `k` that follows an
//! unperturbed Kepler orbit (or stays fixed, under uniform gravity), so the
//! model needs gravity *differences* `g(k + rho) - g_kepler(k)`. For the
//! point-mass part they are computed with Battin's form of Encke's method,
//! which keeps full relative precision when `|rho| << |k|`.

use crate::solver::{Mat3, Vec3};

/// The central body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanetParams {
    /// Gravitational parameter (m^3/s^2).
    pub mu: f64,
    /// Equatorial radius (m).
    pub radius: f64,
    /// Oblateness coefficient J2 (1); 0 switches the zonal term off.
    pub j2: f64,
    /// Rotation rate about the spin axis (rad/s), which the atmosphere and
    /// the magnetic field turn with.
    pub rotation_rate: f64,
}

/// Gravity field model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GravityModel {
    /// Point-mass planet `mu / r^2`, plus J2 when the planet's J2 is not
    /// zero.
    Central = 1,
    /// Constant `g` along -z of a ground frame.
    Uniform = 2,
}

/// The gravity field's parameters (the planet's are [`PlanetParams`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GravityParams {
    /// Which field.
    pub model: GravityModel,
    /// The uniform field's acceleration (m/s^2).
    pub g: f64,
}

/// The gravity field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Gravity {
    /// `-mu r / |r|^3` plus the J2 zonal term.
    Central {
        /// Gravitational parameter (m^3/s^2).
        mu: f64,
        /// Equatorial radius for J2 (m).
        radius: f64,
        /// Oblateness coefficient (1).
        j2: f64,
    },
    /// `-g z`.
    Uniform {
        /// Gravitational acceleration (m/s^2).
        g: f64,
    },
}

/// `(1 + q)^(3/2) - 1` without cancellation for small `q` (Battin's f(q)).
#[inline]
fn encke_f(q: f64) -> f64 {
    let s = (1.0 + q) * (1.0 + q).sqrt();
    q * (3.0 + 3.0 * q + q * q) / (1.0 + s)
}

impl Gravity {
    /// Full acceleration at absolute position `r` (m/s^2).
    pub fn acceleration(&self, r: &Vec3) -> Vec3 {
        match *self {
            Gravity::Central { mu, radius, j2 } => {
                let r2 = r.norm_squared();
                let rn = r2.sqrt();
                -r * (mu / (r2 * rn)) + j2_acceleration(mu, radius, j2, r, &Vec3::z())
            }
            Gravity::Uniform { g } => Vec3::new(0.0, 0.0, -g),
        }
    }

    /// `g(k + rho) - g_ref(k)` (m/s^2), where `g_ref` is the acceleration of
    /// the reference trajectory through `k`: point-mass gravity for a Kepler
    /// reference, zero for the fixed reference of uniform gravity. Vectors may
    /// be in any frame whose axes are rotated from the planet's: `axis` is
    /// the planet's spin axis in that frame (for J2; z for uniform gravity's
    /// "up").
    #[inline]
    pub fn difference(&self, k: &Vec3, rho: &Vec3, axis: &Vec3) -> Vec3 {
        match *self {
            Gravity::Central { mu, radius, j2 } => {
                let k2 = k.norm_squared();
                let q = (2.0 * k.dot(rho) + rho.norm_squared()) / k2;
                let r = k + rho;
                let r2 = r.norm_squared();
                let r3 = r2 * r2.sqrt();
                (k * encke_f(q) - rho) * (mu / r3) + j2_acceleration(mu, radius, j2, &r, axis)
            }
            Gravity::Uniform { g } => -axis * g,
        }
    }

    /// Gravity gradient `dg/dr` at `r` (1/s^2) including the J2 part, the
    /// planet's spin axis along `axis` in the frame of `r`: the exact
    /// gradient, for the linear analysis.
    pub fn full_gradient(&self, r: &Vec3, axis: &Vec3) -> Mat3 {
        match *self {
            Gravity::Central { mu, radius, j2 } => {
                self.gradient(r) + j2_gradient(mu, radius, j2, r, axis)
            }
            Gravity::Uniform { .. } => Mat3::zeros(),
        }
    }

    /// Gravity gradient `dg/dr` at `r` (1/s^2), point-mass part only (the J2
    /// part is three orders smaller and only feeds the Newton matrix).
    pub fn gradient(&self, r: &Vec3) -> Mat3 {
        match *self {
            Gravity::Central { mu, .. } => {
                let rn = r.norm();
                let u = r / rn;
                (u * u.transpose() * 3.0 - Mat3::identity()) * (mu / (rn * rn * rn))
            }
            Gravity::Uniform { .. } => Mat3::zeros(),
        }
    }

    /// Potential energy per unit mass at `r` (J/kg): `-mu/r` plus the J2
    /// term, or `g z`.
    pub fn potential(&self, r: &Vec3) -> f64 {
        match *self {
            Gravity::Central { mu, radius, j2 } => {
                let rn = r.norm();
                let sin_lat2 = (r.z / rn).powi(2);
                -mu / rn + mu * j2 * radius * radius / (2.0 * rn.powi(3)) * (3.0 * sin_lat2 - 1.0)
            }
            Gravity::Uniform { g } => g * r.z,
        }
    }
}

/// Gradient of the J2 zonal acceleration at `r` (1/s^2), spin axis
/// `axis` (unit): the derivative of [`j2_acceleration`], `a = f g` with
/// `f = -3/2 J2 mu R^2 / r^5` and `g = (1 - 5 z^2 / r^2) r + 2 z e`,
/// `z = r.e`.
fn j2_gradient(mu: f64, radius: f64, j2: f64, r: &Vec3, axis: &Vec3) -> Mat3 {
    if j2 == 0.0 {
        return Mat3::zeros();
    }
    let r2 = r.norm_squared();
    let rn = r2.sqrt();
    let z = r.dot(axis);
    let k = 1.5 * j2 * mu * radius * radius;
    let f = -k / (r2 * r2 * rn);
    let g = r * (1.0 - 5.0 * z * z / r2) + axis * (2.0 * z);
    // d(z^2 / r^2)/dr = 2 z e / r^2 - 2 z^2 r / r^4.
    let ratio_grad = axis * (2.0 * z / r2) - r * (2.0 * z * z / (r2 * r2));
    let dg = Mat3::identity() * (1.0 - 5.0 * z * z / r2) - r * ratio_grad.transpose() * 5.0
        + axis * axis.transpose() * 2.0;
    // df/dr = 5 k r / r^7.
    let df = r * (5.0 * k / (r2 * r2 * r2 * rn));
    g * df.transpose() + dg * f
}

/// J2 zonal acceleration at `r` (m/s^2), the planet's spin axis along the
/// unit vector `axis`: `-3/2 J2 mu R^2 / r^5 [(1 - 5 (r.e)^2 / r^2) r + 2 (r.e) e]`.
fn j2_acceleration(mu: f64, radius: f64, j2: f64, r: &Vec3, axis: &Vec3) -> Vec3 {
    if j2 == 0.0 {
        return Vec3::zeros();
    }
    let r2 = r.norm_squared();
    let rn = r2.sqrt();
    let z = r.dot(axis);
    let f = -1.5 * j2 * mu * radius * radius / (r2 * r2 * rn);
    (r * (1.0 - 5.0 * z * z / r2) + axis * (2.0 * z)) * f
}

#[cfg(test)]
mod tests {
    use super::*;

    const EARTH: Gravity = Gravity::Central {
        mu: 3.986004418e14,
        radius: 6378137.0,
        j2: 1.08262668e-3,
    };

    #[test]
    fn encke_difference_matches_direct_difference() {
        let k = Vec3::new(6.9e6, 1.2e5, -3.0e5);
        let rho = Vec3::new(1.5e4, -2.0e3, 7.0e2);
        let pm = Gravity::Central {
            mu: 3.986004418e14,
            radius: 6378137.0,
            j2: 0.0,
        };
        let direct = pm.acceleration(&(k + rho)) - pm.acceleration(&k);
        let encke = pm.difference(&k, &rho, &Vec3::z());
        assert!((direct - encke).norm() < 1e-12 * direct.norm().max(1e-3) + 1e-13);
    }

    #[test]
    fn acceleration_is_minus_gradient_of_potential() {
        let r = Vec3::new(5.1e6, -3.3e6, 2.9e6);
        let h = 1.0;
        let a = EARTH.acceleration(&r);
        for i in 0..3 {
            let mut e = Vec3::zeros();
            e[i] = h;
            let d = (EARTH.potential(&(r + e)) - EARTH.potential(&(r - e))) / (2.0 * h);
            assert!(
                (a[i] + d).abs() < 1e-7 * a.norm(),
                "component {i}: {} vs {}",
                a[i],
                -d
            );
        }
    }

    #[test]
    fn j2_in_a_rotated_frame_equals_the_rotated_j2() {
        let rot = nalgebra::Rotation3::from_euler_angles(0.3, -0.7, 1.1);
        let k = Vec3::new(6.9e6, 1.2e5, -3.0e5);
        let rho = Vec3::new(1.5e4, -2.0e3, 7.0e2);
        let inertial = EARTH.difference(&k, &rho, &Vec3::z());
        let framed = EARTH.difference(
            &(rot.inverse() * k),
            &(rot.inverse() * rho),
            &(rot.inverse() * Vec3::z()),
        );
        assert!((rot * framed - inertial).norm() < 1e-12 * inertial.norm());
    }

    #[test]
    fn gradient_matches_finite_difference() {
        let r = Vec3::new(6.7e6, 1.0e5, 2.0e5);
        let pm = Gravity::Central {
            mu: 3.986004418e14,
            radius: 6378137.0,
            j2: 0.0,
        };
        let g = pm.gradient(&r);
        for j in 0..3 {
            let mut e = Vec3::zeros();
            e[j] = 10.0;
            let col = (pm.acceleration(&(r + e)) - pm.acceleration(&(r - e))) / 20.0;
            for i in 0..3 {
                assert!((g[(i, j)] - col[i]).abs() < 1e-6 * g.norm());
            }
        }
    }

    #[test]
    fn full_gradient_matches_finite_difference_with_j2() {
        let r = Vec3::new(6.7e6, 1.0e5, 2.0e5);
        let axis = Vec3::new(0.1, 0.3, 0.9).normalize();
        let g = EARTH.full_gradient(&r, &axis);
        let accel = |x: &Vec3| {
            let Gravity::Central { mu, radius, j2 } = EARTH else {
                unreachable!()
            };
            -x * (mu / x.norm().powi(3)) + j2_acceleration(mu, radius, j2, x, &axis)
        };
        // Central differences over 10 m of 6.7e6 m: truncation ~ (10 / r)^2,
        // 1e-12 of the gradient; the J2 part is 1e-3 of it, so 1e-8 checks
        // the J2 part to 1e-5.
        for j in 0..3 {
            let mut e = Vec3::zeros();
            e[j] = 10.0;
            let col = (accel(&(r + e)) - accel(&(r - e))) / 20.0;
            for i in 0..3 {
                assert!((g[(i, j)] - col[i]).abs() < 1e-8 * g.norm(), "{i} {j}");
            }
        }
        let j2_part = g - EARTH.gradient(&r);
        assert!(j2_part.norm() > 1e-4 * g.norm());
    }
}
