//! Tether segments: the tension law and the force of one segment on its end
//! nodes, with its Jacobian.
//!
//! Bilinear law with Kelvin-Voigt damping (PHYSICS.md section 2):
//! `T = EA e + c de/dt` when the strain `e = |d| / l - 1` is positive, and
//! `T = 0` when slack. The damping term may lower the tension but never
//! below zero: `T = max(0, EA e + c de/dt)`.
//!
//! The slack kink: the law is only piecewise smooth at `e = 0` (and where
//! the damped tension touches zero). The Newton iteration of the implicit
//! integrator uses the derivative of the branch the iterate is on; when the
//! iterate crosses a kink and convergence stalls, the Jacobian is re-taken at
//! the current iterate (once per stage) and, failing that, the step is
//! shortened. The embedded error estimate sees the kink as a large local
//! error, so steps that straddle a slack transition are rejected and
//! shortened until the transition is resolved to tolerance.

use crate::solver::{Mat3, Vec3};

/// Material constants of the tether.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Axial stiffness EA (N).
    pub ea: f64,
    /// Kelvin-Voigt coefficient (N s).
    pub damping: f64,
}

/// The state of one segment and its force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentForce {
    /// Tension (N), >= 0.
    pub tension: f64,
    /// Strain (1), may be negative (slack).
    pub strain: f64,
    /// Unit vector from the first node to the second.
    pub direction: Vec3,
    /// Stretched length |d| (m).
    pub length: f64,
}

impl Material {
    /// Tension (N) at strain `e` and strain rate `e_dot` (1/s).
    pub fn tension(&self, e: f64, e_dot: f64) -> f64 {
        if e <= 0.0 {
            0.0
        } else {
            (self.ea * e + self.damping * e_dot).max(0.0)
        }
    }

    /// Elastic strain energy of a segment of unstretched length `l` (J).
    pub fn strain_energy(&self, e: f64, l: f64) -> f64 {
        if e > 0.0 {
            0.5 * self.ea * e * e * l
        } else {
            0.0
        }
    }

    /// Force state of a segment with end-to-end vector `d` (m), its rate
    /// `d_dot` (m/s), unstretched length `l` (m) changing at `l_dot` (m/s).
    pub fn segment(&self, d: &Vec3, d_dot: &Vec3, l: f64, l_dot: f64) -> SegmentForce {
        let length = d.norm();
        if length <= 1e-12 * l {
            return SegmentForce {
                tension: 0.0,
                strain: -1.0,
                direction: Vec3::zeros(),
                length,
            };
        }
        let u = d / length;
        let strain = length / l - 1.0;
        let strain_rate = u.dot(d_dot) / l - length * l_dot / (l * l);
        SegmentForce {
            tension: self.tension(strain, strain_rate),
            strain,
            direction: u,
            length,
        }
    }

    /// Jacobian blocks of the force `T u` on the first node with respect to
    /// `d` (N/m) and `d_dot` (N s/m), at the state `s` of a segment of
    /// unstretched length `l`. Zero when slack.
    pub fn segment_jacobian(&self, s: &SegmentForce, l: f64) -> (Mat3, Mat3) {
        if s.tension <= 0.0 {
            return (Mat3::zeros(), Mat3::zeros());
        }
        let uu = s.direction * s.direction.transpose();
        let axial = self.ea / l;
        let geometric = s.tension / s.length;
        let k = uu * (axial - geometric) + Mat3::identity() * geometric;
        let c = uu * (self.damping / l);
        (k, c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tension_is_bilinear_and_never_negative() {
        let m = Material {
            ea: 1e5,
            damping: 1e3,
        };
        assert_eq!(m.tension(-1e-3, 0.0), 0.0);
        assert_eq!(m.tension(1e-3, 0.0), 100.0);
        assert_eq!(m.tension(1e-3, -1.0), 0.0, "damping cannot push");
        assert!((m.tension(1e-3, 0.01) - 110.0).abs() < 1e-12);
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let m = Material {
            ea: 1e5,
            damping: 0.0,
        };
        let d = Vec3::new(3.0, 4.0, 12.2);
        let l = 13.0;
        let s = m.segment(&d, &Vec3::zeros(), l, 0.0);
        let (k, _) = m.segment_jacobian(&s, l);
        for j in 0..3 {
            let mut e = Vec3::zeros();
            e[j] = 1e-6;
            let fp = {
                let s = m.segment(&(d + e), &Vec3::zeros(), l, 0.0);
                s.direction * s.tension
            };
            let fm = {
                let s = m.segment(&(d - e), &Vec3::zeros(), l, 0.0);
                s.direction * s.tension
            };
            let col = (fp - fm) / 2e-6;
            for i in 0..3 {
                assert!((k[(i, j)] - col[i]).abs() < 1e-5 * k.norm(), "({i},{j})");
            }
        }
    }

    #[test]
    fn steady_payout_has_no_damping_tension() {
        // A segment growing at l_dot with its end moving at l_dot (1 + e) keeps its strain.
        let m = Material {
            ea: 1e5,
            damping: 1e4,
        };
        let l = 100.0;
        let e = 1e-3;
        let d = Vec3::new(0.0, 0.0, l * (1.0 + e));
        let d_dot = Vec3::new(0.0, 0.0, 2.0 * (1.0 + e));
        let s = m.segment(&d, &d_dot, l, 2.0);
        assert!((s.tension - m.ea * e).abs() < 1e-9);
    }
}
