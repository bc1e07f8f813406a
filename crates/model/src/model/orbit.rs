//! Kepler orbits: from classical elements, from a state vector, and
//! propagated analytically with Lagrange's f and g functions in the
//! eccentric-anomaly difference (elliptic orbits only).

use crate::solver::Vec3;
use std::f64::consts::TAU;

/// An elliptic Kepler orbit, defined by its state at an epoch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeplerOrbit {
    /// Gravitational parameter (m^3/s^2).
    pub mu: f64,
    /// Position at the epoch (m).
    pub r0: Vec3,
    /// Velocity at the epoch (m/s).
    pub v0: Vec3,
    /// Epoch (s).
    pub epoch: f64,
}

/// Classical orbital elements, angles in rad, perigee radius in m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Elements {
    pub perigee_radius: f64,
    pub eccentricity: f64,
    pub inclination: f64,
    pub raan: f64,
    pub arg_perigee: f64,
    pub true_anomaly: f64,
}

/// The orbit of the reference point at t = 0 (the centre of mass, or A
/// when A is fixed): the classical elements, the perigee given by its
/// altitude above a sphere of the planet's equatorial radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitParams {
    /// Perigee altitude (m).
    pub altitude: f64,
    /// Eccentricity (1).
    pub eccentricity: f64,
    /// Inclination (rad).
    pub inclination: f64,
    /// Right ascension of the ascending node (rad).
    pub raan: f64,
    /// Argument of perigee (rad).
    pub arg_perigee: f64,
    /// True anomaly at t = 0 (rad).
    pub true_anomaly: f64,
}

impl OrbitParams {
    /// The elements about a planet of equatorial radius `radius` (m).
    pub fn elements(&self, radius: f64) -> Elements {
        Elements {
            perigee_radius: radius + self.altitude,
            eccentricity: self.eccentricity,
            inclination: self.inclination,
            raan: self.raan,
            arg_perigee: self.arg_perigee,
            true_anomaly: self.true_anomaly,
        }
    }
}

impl KeplerOrbit {
    /// The orbit with the given elements, the body at `true_anomaly` at `epoch`.
    pub fn from_elements(mu: f64, el: &Elements, epoch: f64) -> Self {
        let e = el.eccentricity;
        let p = el.perigee_radius * (1.0 + e);
        let (sn, cn) = libm::sincos(el.true_anomaly);
        let r = p / (1.0 + e * cn);
        let r_pf = Vec3::new(r * cn, r * sn, 0.0);
        let v_pf = Vec3::new(-sn, e + cn, 0.0) * (mu / p).sqrt();
        let rot = nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), el.raan)
            * nalgebra::Rotation3::from_axis_angle(&Vec3::x_axis(), el.inclination)
            * nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), el.arg_perigee);
        Self {
            mu,
            r0: rot * r_pf,
            v0: rot * v_pf,
            epoch,
        }
    }

    /// The osculating orbit through `(r, v)` at `epoch`; `Err` unless elliptic.
    pub fn from_state(mu: f64, r: Vec3, v: Vec3, epoch: f64) -> Result<Self, String> {
        let energy = v.norm_squared() / 2.0 - mu / r.norm();
        if energy.is_nan() || energy >= 0.0 || !r.iter().chain(v.iter()).all(|x| x.is_finite()) {
            return Err(format!(
                "the centre of mass is no longer on an elliptic orbit (specific energy {energy:e} J/kg at radius {:e} m)",
                r.norm()
            ));
        }
        Ok(Self {
            mu,
            r0: r,
            v0: v,
            epoch,
        })
    }

    /// Semi-major axis (m).
    pub fn semi_major_axis(&self) -> f64 {
        1.0 / (2.0 / self.r0.norm() - self.v0.norm_squared() / self.mu)
    }

    /// Orbital period (s).
    pub fn period(&self) -> f64 {
        TAU * (self.semi_major_axis().powi(3) / self.mu).sqrt()
    }

    /// Position (m) and velocity (m/s) at time `t` (s).
    pub fn state_at(&self, t: f64) -> (Vec3, Vec3) {
        let mu = self.mu;
        let r0 = self.r0.norm();
        let a = self.semi_major_axis();
        let n = (mu / (a * a * a)).sqrt();
        let period = TAU / n;
        // Whole revolutions drop out of f and g.
        let dt_full = t - self.epoch;
        let dt = dt_full - (dt_full / period).floor() * period;
        let sigma0 = self.r0.dot(&self.v0) / mu.sqrt();
        let sa = a.sqrt();
        let ecos = 1.0 - r0 / a;
        let esin = sigma0 / sa;
        let m = n * dt;
        let de = solve_kepler(m, ecos, esin);
        let (s, c) = libm::sincos(de);
        let one_minus_c = 2.0 * libm::sin(de / 2.0).powi(2);
        let r = a + (r0 - a) * c + sigma0 * sa * s;
        let f = 1.0 - a / r0 * one_minus_c;
        let g = dt - (de - s) / n;
        let fdot = -(mu * a).sqrt() / (r * r0) * s;
        let gdot = 1.0 - a / r * one_minus_c;
        (self.r0 * f + self.v0 * g, self.r0 * fdot + self.v0 * gdot)
    }
}

/// Solve `m = E - ecos sin E + esin (1 - cos E)` for the eccentric-anomaly
/// difference `E` in `[0, 2 pi)`, with `m` in `[0, 2 pi)`. Safeguarded Newton:
/// the left side is increasing (its derivative is r/a > 0), so a bracket is
/// kept and bisection takes over when a Newton step leaves it.
fn solve_kepler(m: f64, ecos: f64, esin: f64) -> f64 {
    let f = |e: f64| e - ecos * libm::sin(e) + esin * (1.0 - libm::cos(e)) - m;
    let (mut lo, mut hi) = (0.0_f64, TAU);
    let mut x = m;
    for _ in 0..100 {
        let fx = f(x);
        if fx == 0.0 {
            return x;
        }
        if fx < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let d = 1.0 - ecos * libm::cos(x) + esin * libm::sin(x);
        let mut next = x - fx / d;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        if (next - x).abs() <= 1e-15 * (1.0 + x.abs()) {
            return next;
        }
        x = next;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    const MU: f64 = 3.986004418e14;

    #[test]
    fn circular_orbit_returns_after_one_period_and_keeps_energy() {
        let el = Elements {
            perigee_radius: 6678137.0,
            eccentricity: 0.0,
            inclination: 0.497419,
            raan: 0.3,
            arg_perigee: 0.0,
            true_anomaly: 0.0,
        };
        let k = KeplerOrbit::from_elements(MU, &el, 0.0);
        assert!((k.r0.norm() - 6678137.0).abs() < 1e-6);
        let (r, v) = k.state_at(k.period());
        assert!((r - k.r0).norm() < 1e-5, "{}", (r - k.r0).norm());
        assert!((v - k.v0).norm() < 1e-8);
    }

    #[test]
    fn eccentric_orbit_matches_the_vis_viva_and_angular_momentum() {
        let el = Elements {
            perigee_radius: 7.0e6,
            eccentricity: 0.6,
            inclination: 1.0,
            raan: 0.2,
            arg_perigee: 0.4,
            true_anomaly: 0.5,
        };
        let k = KeplerOrbit::from_elements(MU, &el, 100.0);
        let h0 = k.r0.cross(&k.v0);
        let e0 = k.v0.norm_squared() / 2.0 - MU / k.r0.norm();
        for t in [100.0, 1234.5, 9876.0, 1e6] {
            let (r, v) = k.state_at(t);
            let e = v.norm_squared() / 2.0 - MU / r.norm();
            assert!(((e - e0) / e0).abs() < 1e-12, "energy at {t}");
            assert!(
                (r.cross(&v) - h0).norm() < 1e-11 * h0.norm(),
                "momentum at {t}"
            );
        }
        // Small steps agree with a finite-difference of the position.
        let (r1, _) = k.state_at(500.0);
        let (r2, _) = k.state_at(500.001);
        let (_, v) = k.state_at(500.0005);
        assert!(((r2 - r1) / 0.001 - v).norm() < 1e-5 * v.norm());
    }
}
