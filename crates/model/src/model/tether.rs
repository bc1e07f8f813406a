//! Tether segments: the tension law and the force of one segment on its end
//! nodes, with its Jacobian.
//!
//! Static law (docs/physics.md sections 2.2 and 2.3):
//! - bilinear (`kappa = 0`): `T = EA e` for strain `e = |d| / l - 1 > 0`,
//!   zero when slack;
//! - low-tension nonlinear (`kappa > 0`, seed 001 eq. 1): the strain at
//!   tension `T` is `e = -(kappa / T)^2 + T / EA`, which describes wrinkles
//!   straightening at small tension. It is smooth and increasing, so every
//!   strain has one tension `T > 0`, found by a safeguarded Newton iteration
//!   on `ln T` inside a bracket known in closed form, at every strain however
//!   negative. Its stiffness is `dT/de = 1 / (2 kappa^2 / T^3 + 1 / EA)`.
//!
//! Kelvin-Voigt damping adds `c de/dt`; it may lower the tension but never
//! below zero: `T = max(0, T_static(e) + c de/dt)`.
//!
//! The slack kink: the bilinear law is only piecewise smooth at `e = 0`, and
//! the damped tension jumps there by `c de/dt` (it is switched on with the
//! strain). Each segment is therefore on one of two branches, taut or slack
//! ([`Material::taut_branch`]). The implicit integrator holds every segment
//! on the branch it had at the start of a step, so that the equations it
//! solves within the step are smooth: the taut branch is the law extended
//! past zero (`T = T_static(e) + c de/dt`, negative when compressed), the
//! slack branch is zero. Where a segment's own branch differs at a stage,
//! the integrator measures what holding it cost and shortens the step until
//! that is within tolerance (the switching time is then resolved); see
//! `solver::sdirk4`, "Switching".

use crate::solver::{Mat3, Vec3};

/// Material constants of the tether.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Axial stiffness EA (N).
    pub ea: f64,
    /// Kelvin-Voigt coefficient (N s).
    pub damping: f64,
    /// Low-tension coefficient kappa of seed 001 eq. 1 (N); 0 for the
    /// bilinear law.
    pub kappa: f64,
}

/// The parameters of one line: its length and mesh at t = 0, its tension
/// law, and what its weight, drag and breaking depend on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineParams {
    /// Deployed unstretched length at t = 0 (m).
    pub length: f64,
    /// Segments at t = 0.
    pub segments: i32,
    /// The tension law.
    pub material: Material,
    /// Mass per unstretched length (kg/m).
    pub linear_density: f64,
    /// Drag coefficient (1), on the velocity component normal to the line.
    pub drag_coefficient: f64,
    /// Diameter, for drag (m).
    pub diameter: f64,
    /// Tension at which a segment severs (N); 0: unbreakable.
    pub breaking_tension: f64,
}

/// The state of one segment and its force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentForce {
    /// Tension (N), >= 0, damping included.
    pub tension: f64,
    /// Axial stiffness dT/de at the current strain (N); 0 when slack.
    pub stiffness: f64,
    /// Strain (1), may be negative (slack).
    pub strain: f64,
    /// Unit vector from the first node to the second.
    pub direction: Vec3,
    /// Stretched length |d| (m).
    pub length: f64,
    /// The branch of the law the force was computed on: taut (the law's
    /// smooth taut branch) or slack (no force).
    pub taut: bool,
}

impl Material {
    /// `(kappa^2 EA)^(1/3)` (N): the tension at zero strain of the
    /// low-tension law.
    fn zero_strain_tension(&self) -> f64 {
        libm::cbrt(self.kappa * self.kappa * self.ea)
    }

    /// Whether the low-tension law applies: `kappa > 0` and large enough
    /// that its zero-strain tension is a positive number. A kappa whose
    /// square underflows (below about 1e-154 N) is the bilinear law to
    /// every digit, and the low-tension formulas would divide 0 by 0.
    #[inline]
    fn low_tension(&self) -> bool {
        // cbrt(x) > 0 exactly when x > 0: no cube root needed to tell.
        self.kappa > 0.0 && self.kappa * self.kappa * self.ea > 0.0
    }

    /// Strain of the static law at tension `t` > 0 (1): seed 001 eq. 1.
    pub fn strain_at(&self, t: f64) -> f64 {
        t / self.ea - (self.kappa / t).powi(2)
    }

    /// The tension of the low-tension law at strain `e` (N): the positive
    /// root of `T^3 - a T^2 - b = 0` (seed 001 eq. 1 times `EA T^2`), with
    /// `a = EA e` and `b = EA kappa^2`, which is unique since the cubic is
    /// negative at zero and increasing beyond its positive extremum.
    ///
    /// In closed form (Cardano) where the cubic has one real root, `D =
    /// b (a^3/27 + b/4) >= 0`, which is every stretched strain and every
    /// slack one down to `a^3 = -27 b / 4`: with `u = cbrt(a^3/27 + b/2 +
    /// sqrt(D))`, `T = u + a/3 + a^2 / (9u)`, a sum whose numerator `(3u +
    /// a/2)^2 + 3a^2/4` cancels nothing. Further down (three real roots),
    /// from the slack asymptote `sqrt(b / -a)`, above the root, whence
    /// Newton's iteration on the convex cubic falls monotonically to it.
    /// Either way Newton's iteration on the cubic polishes the root to
    /// rounding: one step from the closed form, a few from the asymptote
    /// (or where `D` underflows, for a kappa below 1e-77 N).
    /// No `exp`, no bracket: about a cube root and a square root.
    fn low_tension_root(&self, e: f64) -> f64 {
        let a = self.ea * e;
        let b = self.ea * self.kappa * self.kappa;
        let c = a * a * a / 27.0;
        let d = b * (c + 0.25 * b);
        let mut t = if d >= 0.0 {
            let u = libm::cbrt(c + 0.5 * b + d.sqrt());
            u + a / 3.0 + a * a / (9.0 * u)
        } else {
            (b / -a).sqrt()
        };
        for _ in 0..8 {
            let f = t * t * (t - a) - b;
            let slope = t * (3.0 * t - 2.0 * a);
            let next = t - f / slope;
            if next.is_nan() || next <= 0.0 || next.is_infinite() {
                break;
            }
            let change = (next - t).abs();
            t = next;
            if change <= 1e-15 * t {
                break;
            }
        }
        t
    }

    /// Static tension (N) at strain `e`, and its stiffness dT/de (N).
    #[inline]
    pub fn static_tension(&self, e: f64) -> (f64, f64) {
        if !self.low_tension() {
            return if e > 0.0 {
                (self.ea * e, self.ea)
            } else {
                (0.0, 0.0)
            };
        }
        let t = self.low_tension_root(e);
        (
            t,
            1.0 / (1.0 / self.ea + 2.0 * self.kappa * self.kappa / (t * t * t)),
        )
    }

    /// Tension (N) at strain `e` and strain rate `e_dot` (1/s), with its
    /// stiffness dT/de (N).
    #[inline]
    pub fn tension(&self, e: f64, e_dot: f64) -> (f64, f64) {
        let (t, k) = self.static_tension(e);
        if t <= 0.0 {
            return (0.0, 0.0);
        }
        let damped = t + self.damping * e_dot;
        if damped > 0.0 {
            (damped, k)
        } else {
            (0.0, 0.0)
        }
    }

    /// The law on its taut branch at strain `e` and strain rate `e_dot`
    /// (1/s), extended smoothly past the kink: the static tension of the
    /// bilinear law is `EA e` at every strain, and damping may make the
    /// tension negative. Where the segment is taut by its own law
    /// ([`Self::tension`]), this is that law to the bit.
    #[inline]
    pub fn taut_branch(&self, e: f64, e_dot: f64) -> TautBranch {
        let (t, k) = if self.low_tension() {
            self.static_tension(e)
        } else {
            (self.ea * e, self.ea)
        };
        let damped = t + self.damping * e_dot;
        let switching = t.min(damped);
        TautBranch {
            tension: damped,
            stiffness: k,
            switching,
            own: switching > 0.0,
        }
    }

    /// Whether a segment at strain `e` (1) can go taut with a jump of its
    /// tension ([`Self::predicted_jump`]): compressed, on the bilinear law.
    #[inline]
    pub fn may_jump(&self, e: f64) -> bool {
        e < 0.0 && !self.low_tension()
    }

    /// When (s from now) a slack segment whose strain has the Taylor
    /// coefficients `[e, e_dot, e_ddot]` (1, 1/s, 1/s^2) is predicted to go
    /// taut with a jump of its tension, if that is within `horizon` (s):
    /// where its static tension, expanded to second order, reaches zero
    /// while the damped one pulls. Returns that time and the jump, `c
    /// e_dot` then (N).
    ///
    /// Those are the switches that cost a refused step when a step crosses
    /// them unlocated (the acceleration jumps). The others are kinks, whose
    /// cost grows as the cube of the overshoot; and the damped tension's
    /// zeros cannot be predicted from two rates (it relaxes towards zero
    /// exponentially, which a Taylor polynomial sees as a crossing). A
    /// change of no more than `roundoff` (N) over the horizon predicts
    /// nothing; nor does the low-tension law, whose static tension never
    /// reaches zero.
    pub fn predicted_jump(
        &self,
        [e, e_dot, e_ddot]: [f64; 3],
        roundoff: f64,
        horizon: f64,
    ) -> Option<(f64, f64)> {
        if !self.may_jump(e) {
            return None;
        }
        let k = self.ea;
        let tau = first_sign_change([k * e, k * e_dot, 0.5 * k * e_ddot], roundoff, horizon)?;
        let jump = self.damping * (e_dot + e_ddot * tau);
        (jump > 0.0).then_some((tau, jump))
    }

    /// Elastic strain energy of a segment of unstretched length `l` (J),
    /// zero at zero strain: `EA e^2 l / 2` for the bilinear law (e > 0),
    /// `l [T^2/(2 EA) - 2 kappa^2/T]` from `T(0)` to `T(e)` for the
    /// low-tension law.
    pub fn strain_energy(&self, e: f64, l: f64) -> f64 {
        if !self.low_tension() {
            return if e > 0.0 {
                0.5 * self.ea * e * e * l
            } else {
                0.0
            };
        }
        let w = |t: f64| t * t / (2.0 * self.ea) - 2.0 * self.kappa * self.kappa / t;
        let (t, _) = self.static_tension(e);
        l * (w(t) - w(self.zero_strain_tension()))
    }

    /// Force state of a segment with end-to-end vector `d` (m), its rate
    /// `d_dot` (m/s), unstretched length `l` (m) changing at `l_dot` (m/s).
    #[inline(always)]
    pub fn segment(&self, d: &Vec3, d_dot: &Vec3, l: f64, l_dot: f64) -> SegmentForce {
        match Kinematics::of(d, d_dot, l, l_dot) {
            None => SegmentForce::collapsed(d.norm()),
            Some(k) => {
                let (tension, stiffness) = self.tension(k.strain, k.strain_rate);
                k.force(tension, stiffness, tension > 0.0)
            }
        }
    }

    /// [`Self::segment`] with the law held on a branch: taut (the taut
    /// branch extended past the kink, [`Self::taut_branch`]) or slack (no
    /// force). Also returns the taut branch itself, which says whether the
    /// segment is taut by its own law. A segment of no length has no force
    /// on either branch (its direction is undefined) and counts as slack.
    #[inline]
    pub fn segment_on(
        &self,
        d: &Vec3,
        d_dot: &Vec3,
        l: f64,
        l_dot: f64,
        taut: bool,
    ) -> (SegmentForce, TautBranch) {
        match Kinematics::of(d, d_dot, l, l_dot) {
            None => (SegmentForce::collapsed(d.norm()), TautBranch::COLLAPSED),
            Some(k) => {
                let branch = self.taut_branch(k.strain, k.strain_rate);
                let force = if taut {
                    k.force(branch.tension, branch.stiffness, true)
                } else {
                    k.force(0.0, 0.0, false)
                };
                (force, branch)
            }
        }
    }

    /// Jacobian blocks of the force `T u` on the first node with respect to
    /// `d` (N/m) and `d_dot` (N s/m), at the state `s` of a segment of
    /// unstretched length `l`: the derivative of the branch the force was
    /// computed on, zero on the slack branch.
    pub fn segment_jacobian(&self, s: &SegmentForce, l: f64) -> (Mat3, Mat3) {
        if !s.taut {
            return (Mat3::zeros(), Mat3::zeros());
        }
        let uu = s.direction * s.direction.transpose();
        let axial = s.stiffness / l;
        let geometric = s.tension / s.length;
        let k = uu * (axial - geometric) + Mat3::identity() * geometric;
        let c = uu * (self.damping / l);
        (k, c)
    }
}

/// The first time `x` in `(0, horizon]` (s) at which `a0 + a1 x + a2 x^2`
/// (N) changes sign; `None` when it does not, or when over the horizon it
/// changes by no more than `roundoff` (N).
fn first_sign_change([a0, a1, a2]: [f64; 3], roundoff: f64, horizon: f64) -> Option<f64> {
    if a0 == 0.0 || a1.abs() * horizon + a2.abs() * horizon * horizon <= roundoff {
        return None;
    }
    let disc = a1 * a1 - 4.0 * a2 * a0;
    if disc < 0.0 {
        return None;
    }
    // The two roots without cancellation (Numerical Recipes 5.6).
    let q = -0.5 * (a1 + a1.signum() * disc.sqrt());
    let roots = [q / a2, a0 / q];
    roots
        .into_iter()
        .filter(|x| x.is_finite() && *x > 0.0 && *x <= horizon)
        .reduce(f64::min)
}

/// The tension law's taut branch at a segment's strain and strain rate
/// ([`Material::taut_branch`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TautBranch {
    /// Tension on the branch (N), negative where the extended law
    /// compresses.
    pub tension: f64,
    /// Its stiffness dT/de (N).
    pub stiffness: f64,
    /// The switching function (N): positive where the segment is taut by
    /// its own law, negative where slack, its zeros the switching times:
    /// the smaller of the static and the damped tension of the branch
    /// (both must be positive for the law to pull).
    pub switching: f64,
    /// Whether the segment is taut by its own law.
    pub own: bool,
}

impl TautBranch {
    /// A segment collapsed to a point: slack, no force on either branch.
    pub const COLLAPSED: TautBranch = TautBranch {
        tension: 0.0,
        stiffness: 0.0,
        switching: 0.0,
        own: false,
    };
}

/// The geometry of a segment of nonzero length: what its force is made
/// from.
#[derive(Clone, Copy, Debug)]
struct Kinematics {
    /// Stretched length (m).
    length: f64,
    /// Unit vector from the first node to the second.
    direction: Vec3,
    /// Strain (1) and its rate (1/s).
    strain: f64,
    strain_rate: f64,
}

impl Kinematics {
    /// The geometry of end-to-end vector `d` (m) with rate `d_dot` (m/s),
    /// unstretched length `l` (m) changing at `l_dot` (m/s); `None` for a
    /// segment collapsed to a point (below 1e-12 of `l`).
    #[inline(always)]
    fn of(d: &Vec3, d_dot: &Vec3, l: f64, l_dot: f64) -> Option<Self> {
        let length = d.norm();
        if length <= 1e-12 * l {
            return None;
        }
        // Two divisions rather than six: they dominate the cost of the
        // right-hand side's inner loop.
        let inv_length = 1.0 / length;
        let inv_l = 1.0 / l;
        let direction = d * inv_length;
        Some(Self {
            length,
            direction,
            strain: length * inv_l - 1.0,
            strain_rate: (direction.dot(d_dot) - length * l_dot * inv_l) * inv_l,
        })
    }

    #[inline]
    fn force(&self, tension: f64, stiffness: f64, taut: bool) -> SegmentForce {
        SegmentForce {
            tension,
            stiffness,
            strain: self.strain,
            direction: self.direction,
            length: self.length,
            taut,
        }
    }
}

impl SegmentForce {
    /// A segment collapsed to a point: no force, no direction.
    fn collapsed(length: f64) -> Self {
        Self {
            tension: 0.0,
            stiffness: 0.0,
            strain: -1.0,
            direction: Vec3::zeros(),
            length,
            taut: false,
        }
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
            kappa: 0.0,
        };
        assert_eq!(m.tension(-1e-3, 0.0).0, 0.0);
        assert_eq!(m.tension(1e-3, 0.0).0, 100.0);
        assert_eq!(m.tension(1e-3, -1.0).0, 0.0, "damping cannot push");
        assert!((m.tension(1e-3, 0.01).0 - 110.0).abs() < 1e-12);
    }

    /// The low-tension law inverts seed 001 eq. 1 at every strain, from
    /// strongly compressed to stretched, and its stiffness is dT/de.
    #[test]
    fn low_tension_law_inverts_equation_1_everywhere() {
        let m = Material {
            ea: 1e5,
            damping: 0.0,
            kappa: 2.0,
        };
        for e in [-0.9, -1e-1, -1e-3, -1e-6, 0.0, 1e-6, 1e-4, 1e-3, 1e-1, 3.0] {
            let (t, k) = m.static_tension(e);
            assert!(t > 0.0 && t.is_finite(), "e = {e}: T = {t}");
            let back = t / m.ea - (m.kappa / t).powi(2);
            assert!(
                (back - e).abs() <= 1e-12 * e.abs().max(1e-3),
                "e = {e}: eq. 1 gives {back}"
            );
            let h = 1e-7 * t;
            let dedt = (m.strain_at(t + h) - m.strain_at(t - h)) / (2.0 * h);
            assert!(
                (k * dedt - 1.0).abs() < 1e-6,
                "e = {e}: stiffness {k} vs {}",
                1.0 / dedt
            );
        }
        // The bilinear limit.
        assert_eq!(Material { kappa: 0.0, ..m }.static_tension(1e-3).0, 100.0);
        // A kappa whose square underflows is the bilinear law, not 0/0.
        let bilinear = Material { kappa: 0.0, ..m };
        for kappa in [5e-324, 1e-300, 1e-170] {
            let tiny = Material { kappa, ..m };
            assert_eq!(tiny.static_tension(1e-3).0, 100.0);
            assert_eq!(tiny.static_tension(-1e-3), (0.0, 0.0));
            assert_eq!(
                tiny.strain_energy(1e-3, 2.0),
                bilinear.strain_energy(1e-3, 2.0)
            );
        }
        // Just above the underflow: finite, and the bilinear law to rounding.
        for kappa in [1e-150, 1e-100] {
            let tiny = Material { kappa, ..m };
            for e in [-1e-3, 0.0, 1e-3] {
                let (t, k) = tiny.static_tension(e);
                let w = tiny.strain_energy(e, 2.0);
                assert!(
                    t.is_finite() && k.is_finite() && w.is_finite(),
                    "kappa {kappa}, e {e}"
                );
                assert!(
                    (t - bilinear.static_tension(e).0).abs() <= 1e-9,
                    "kappa {kappa}, e {e}: {t}"
                );
            }
        }
    }

    #[test]
    fn strain_energy_derivative_is_the_tension() {
        let m = Material {
            ea: 1e5,
            damping: 0.0,
            kappa: 2.0,
        };
        for e in [-1e-2, -1e-4, 0.0, 1e-4, 1e-2] {
            let h = 1e-8;
            let de = (m.strain_energy(e + h, 1.0) - m.strain_energy(e - h, 1.0)) / (2.0 * h);
            let t = m.static_tension(e).0;
            assert!((de - t).abs() < 1e-5 * t, "e = {e}: dU/de {de} vs T {t}");
        }
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let m = Material {
            ea: 1e5,
            damping: 0.0,
            kappa: 0.0,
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
            kappa: 0.0,
        };
        let l = 100.0;
        let e = 1e-3;
        let d = Vec3::new(0.0, 0.0, l * (1.0 + e));
        let d_dot = Vec3::new(0.0, 0.0, 2.0 * (1.0 + e));
        let s = m.segment(&d, &d_dot, l, 2.0);
        assert!((s.tension - m.ea * e).abs() < 1e-9);
    }

    /// A compressed segment whose strain follows a known quadratic goes
    /// taut at the quadratic's root, with the damping tension of its strain
    /// rate there; one that stretches too slowly for the horizon, that
    /// turns back before taut, that is already taut, or that follows the
    /// low-tension law is predicted nothing.
    #[test]
    fn a_jump_is_predicted_at_the_root_of_the_strain() {
        let m = Material {
            ea: 1e5,
            damping: 1e3,
            kappa: 0.0,
        };
        // e(t) = -1e-6 + 1e-3 t + 0.5 t^2 / 2: taut at the positive root.
        let (e, e_dot, e_ddot): (f64, f64, f64) = (-1e-6, 1e-3, 0.5);
        let root = (-e_dot + (e_dot * e_dot - 2.0 * e_ddot * e).sqrt()) / e_ddot;
        let (after, jump) = m.predicted_jump([e, e_dot, e_ddot], 0.0, 1.0).unwrap();
        assert!(
            (after - root).abs() <= 1e-15 * root.max(1.0),
            "{after} vs {root}"
        );
        assert!((jump - m.damping * (e_dot + e_ddot * root)).abs() <= 1e-12 * jump);
        assert_eq!(m.predicted_jump([e, e_dot, e_ddot], 0.0, 0.5 * root), None);
        assert_eq!(
            m.predicted_jump([e, 1e-3, -1e3], 0.0, 1.0),
            None,
            "turns back"
        );
        assert_eq!(m.predicted_jump([1e-6, 1e-3, 0.0], 0.0, 1.0), None, "taut");
        assert_eq!(
            m.predicted_jump([e, e_dot, e_ddot], 1e5, 1.0),
            None,
            "round-off"
        );
        let low = Material { kappa: 0.1, ..m };
        assert_eq!(low.predicted_jump([e, e_dot, e_ddot], 0.0, 1.0), None);
    }

    /// The first sign change of a quadratic: the smaller positive root,
    /// free of cancellation when the roots are far apart, and none where
    /// the polynomial does not change sign over the horizon.
    #[test]
    fn first_sign_change_of_a_quadratic() {
        // (x - 1e-8)(x - 1e8) = x^2 - (1e8 + 1e-8) x + 1.
        let x = first_sign_change([1.0, -(1e8 + 1e-8), 1.0], 0.0, 1.0).unwrap();
        assert!((x - 1e-8).abs() <= 1e-22, "{x:e}");
        assert_eq!(
            first_sign_change([1.0, 0.0, 1.0], 0.0, 10.0),
            None,
            "no real root"
        );
        assert_eq!(
            first_sign_change([-1.0, 2.0, 0.0], 0.0, 0.4),
            None,
            "beyond the horizon"
        );
        assert_eq!(
            first_sign_change([-1.0, 2.0, 0.0], 0.0, 0.6),
            Some(0.5),
            "linear"
        );
        assert_eq!(
            first_sign_change([0.0, 2.0, 0.0], 0.0, 1.0),
            None,
            "on zero already"
        );
    }
}
