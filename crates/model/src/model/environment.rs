//! The environment of the tether: a co-rotating atmosphere with aerodynamic
//! drag, and the geomagnetic field with the electrodynamic force of a
//! current-carrying tether.
//!
//! - Density: the piecewise-exponential model of Vallado, "Fundamentals of
//!   Astrodynamics and Applications", table 8-4 (built on CIRA-72),
//!   `rho = rho0 exp(-(h - h0) / H)` in 28 layers from 0 to 1000 km and above.
//!   Valid as a mean (no solar or diurnal variation) from 100 to 1000 km.
//! - Drag: on a segment, the cross-flow component of the velocity relative to
//!   the atmosphere, `f = -1/2 rho Cd d |v_n| v_n` per metre of stretched
//!   length (a cylinder of diameter d); on a body, `-1/2 rho Cd A |v| v`.
//!   The atmosphere turns with the planet.
//! - Magnetic field: a dipole of equatorial surface strength `B0`, pointing
//!   north at the magnetic equator, its axis tilted from the spin axis and
//!   turning with the planet: `B = B0 (R/r)^3 [3 (m.r^) r^ - m]`, `m` the
//!   unit dipole direction (towards the magnetic south pole in the north).
//! - Electrodynamic force on a segment carrying current `I` from A towards B:
//!   `I d x B` (d the segment vector).

use crate::solver::Vec3;

/// Layers of the exponential atmosphere: base altitude (km), density at the
/// base (kg/m^3), scale height (km). Vallado table 8-4.
const LAYERS: [(f64, f64, f64); 28] = [
    (0.0, 1.225, 7.249),
    (25.0, 3.899e-2, 6.349),
    (30.0, 1.774e-2, 6.682),
    (40.0, 3.972e-3, 7.554),
    (50.0, 1.057e-3, 8.382),
    (60.0, 3.206e-4, 7.714),
    (70.0, 8.770e-5, 6.549),
    (80.0, 1.905e-5, 5.799),
    (90.0, 3.396e-6, 5.382),
    (100.0, 5.297e-7, 5.877),
    (110.0, 9.661e-8, 7.263),
    (120.0, 2.438e-8, 9.473),
    (130.0, 8.484e-9, 12.636),
    (140.0, 3.845e-9, 16.149),
    (150.0, 2.070e-9, 22.523),
    (180.0, 5.464e-10, 29.740),
    (200.0, 2.789e-10, 37.105),
    (250.0, 7.248e-11, 45.546),
    (300.0, 2.418e-11, 53.628),
    (350.0, 9.518e-12, 53.298),
    (400.0, 3.725e-12, 58.515),
    (450.0, 1.585e-12, 60.828),
    (500.0, 6.967e-13, 63.822),
    (600.0, 1.454e-13, 71.835),
    (700.0, 3.614e-14, 88.667),
    (800.0, 1.170e-14, 124.64),
    (900.0, 5.245e-15, 181.05),
    (1000.0, 3.019e-15, 268.00),
];

/// Atmospheric density (kg/m^3) at geometric altitude `h` (m). Below 0 the
/// sea-level value; above 1000 km the last layer continues.
pub fn density(h: f64) -> f64 {
    let km = (h / 1000.0).max(0.0);
    let i = LAYERS
        .partition_point(|&(h0, _, _)| h0 <= km)
        .saturating_sub(1);
    let (h0, rho0, scale) = LAYERS[i];
    rho0 * libm::exp(-(km - h0) / scale)
}

/// The environment's parameters (the planet's are
/// [`PlanetParams`](super::gravity::PlanetParams), the line's drag
/// coefficient and diameter [`LineParams`](super::tether::LineParams)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvironmentParams {
    /// Drag in the exponential atmosphere is on (under central gravity).
    pub exponential_atmosphere: bool,
    /// The planet's magnetic dipole.
    pub magnetic: MagneticParams,
}

/// The planet's magnetic dipole.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MagneticParams {
    /// Field strength at the magnetic equator on the planet's surface (T).
    pub b0: f64,
    /// Tilt of the dipole from the spin axis (rad).
    pub tilt: f64,
    /// Inertial longitude of the dipole's northern end at t = 0 (rad); it
    /// turns with the planet.
    pub tilt_longitude: f64,
}

/// Environment parameters and inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Environment {
    /// Drag is on.
    pub atmosphere: bool,
    /// Planet radius for altitudes and the dipole (m).
    pub radius: f64,
    /// Planet rotation rate (rad/s), about its spin axis.
    pub rotation_rate: f64,
    /// Tether drag coefficient (1) and diameter (m).
    pub tether_cd: f64,
    pub tether_diameter: f64,
    /// Dipole strength at the magnetic equator on the surface (T).
    pub b0: f64,
    /// Dipole tilt from the spin axis (rad) and the inertial longitude of its
    /// northern end at t = 0 (rad).
    pub tilt: f64,
    pub tilt_longitude: f64,
    /// Tether current (A), positive from A towards B.
    pub current: f64,
}

impl Environment {
    /// True when any environment force can be non-zero.
    pub fn active(&self) -> bool {
        self.atmosphere || self.current != 0.0
    }

    /// Velocity of the atmosphere at `r` (m/s): `w x r`, `w` along `axis`.
    pub fn wind(&self, axis: &Vec3, r: &Vec3) -> Vec3 {
        axis.cross(r) * self.rotation_rate
    }

    /// Drag force on a segment (N): stretched vector `d` (m), midpoint at
    /// `r_mid` (m, from the planet's centre) moving at `v_rel` (m/s) relative
    /// to the atmosphere.
    pub fn segment_drag(&self, d: &Vec3, r_mid: &Vec3, v_rel: &Vec3) -> Vec3 {
        if !self.atmosphere {
            return Vec3::zeros();
        }
        let length = d.norm();
        if length == 0.0 {
            return Vec3::zeros();
        }
        let u = d / length;
        let v_n = v_rel - u * u.dot(v_rel);
        let rho = density(r_mid.norm() - self.radius);
        -v_n * (0.5 * rho * self.tether_cd * self.tether_diameter * length * v_n.norm())
    }

    /// Drag force on a body (N) with drag coefficient times area `cd_area`
    /// (m^2) at `r` (m) moving at `v_rel` (m/s) relative to the atmosphere.
    pub fn body_drag(&self, cd_area: f64, r: &Vec3, v_rel: &Vec3) -> Vec3 {
        if !self.atmosphere || cd_area == 0.0 {
            return Vec3::zeros();
        }
        let rho = density(r.norm() - self.radius);
        -v_rel * (0.5 * rho * cd_area * v_rel.norm())
    }

    /// Unit dipole direction at time `t` (s) in the components of a frame in
    /// which the planet's spin axis is `axis` and the inertial x and y axes
    /// are `ex`, `ey`.
    fn dipole(&self, t: f64, axis: &Vec3, ex: &Vec3, ey: &Vec3) -> Vec3 {
        let lon = self.tilt_longitude + self.rotation_rate * t;
        let (st, ct) = libm::sincos(self.tilt);
        // The dipole moment points south: its northern end is at (tilt, lon).
        -(ex * (st * libm::cos(lon)) + ey * (st * libm::sin(lon)) + axis * ct)
    }

    /// Magnetic field (T) at `r` (m from the planet's centre) at time `t`.
    pub fn magnetic_field(&self, t: f64, r: &Vec3, axis: &Vec3, ex: &Vec3, ey: &Vec3) -> Vec3 {
        let rn = r.norm();
        let ur = r / rn;
        let m = self.dipole(t, axis, ex, ey);
        (ur * (3.0 * m.dot(&ur)) - m) * (self.b0 * (self.radius / rn).powi(3))
    }

    /// Electrodynamic force on a segment (N): `I d x B`.
    pub fn segment_lorentz(&self, d: &Vec3, b: &Vec3) -> Vec3 {
        d.cross(b) * self.current
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The transcription of the table is self-consistent: each layer's
    /// exponential meets the next layer's base density (Vallado built the
    /// scale heights that way) to 0.5%.
    #[test]
    fn layers_are_continuous() {
        for w in LAYERS.windows(2) {
            let (h0, rho0, scale) = w[0];
            let (h1, rho1, _) = w[1];
            let at_top = rho0 * libm::exp(-(h1 - h0) / scale);
            assert!(
                (at_top / rho1 - 1.0).abs() < 5e-3,
                "layer {h0} km: {at_top:e} vs {rho1:e}"
            );
        }
        assert!((density(400e3) / 3.725e-12 - 1.0).abs() < 1e-12);
        assert!(density(300e3) > 2e-11 && density(300e3) < 3e-11);
    }

    #[test]
    fn dipole_points_north_at_the_equator_and_doubles_at_the_poles() {
        let env = Environment {
            atmosphere: false,
            radius: 6.378e6,
            rotation_rate: 0.0,
            tether_cd: 0.0,
            tether_diameter: 0.0,
            b0: 3.12e-5,
            tilt: 0.0,
            tilt_longitude: 0.0,
            current: 0.0,
        };
        let (z, x, y) = (Vec3::z(), Vec3::x(), Vec3::y());
        let eq = env.magnetic_field(0.0, &(x * 6.378e6), &z, &x, &y);
        assert!((eq - z * 3.12e-5).norm() < 1e-15);
        let pole = env.magnetic_field(0.0, &(z * 6.378e6), &z, &x, &y);
        assert!((pole + z * 6.24e-5).norm() < 1e-15, "{pole}");
    }
}
