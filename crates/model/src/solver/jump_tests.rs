//! Predicted jumps ([`SecondOrderSystem::predicted_jump`],
//! [`Attempt::Shortened`]) on the simplest system with one: a ball of unit
//! mass dropped from rest at height H onto a Kelvin-Voigt contact of
//! stiffness K and damping C per unit mass, which pushes with
//! `-K x - C v` while that is positive and the ball is below the ground
//! (the tether's slack law, mirrored). The ball lands at speed
//! `v1 = sqrt(2 g H)`, so the contact force jumps from 0 to `C v1`; it
//! leaves where the force has fallen back to zero (a kink), before it is
//! back at the ground. Between the two the motion is a damped oscillation
//! about `-g/K`, in closed form; after, a free flight to the apex.

use super::*;
use crate::solver::test_support::NoEvents;
use crate::solver::{Driver, Mat3, Method, Settings, State};

const G: f64 = 9.81;
/// Contact stiffness per unit mass (1/s^2): w = 100 rad/s.
const K: f64 = 1e4;
/// Contact damping per unit mass (1/s): 0.1 of critical.
const C: f64 = 20.0;
/// Drop height (m).
const H: f64 = 1.0;

/// The ball; `predict` says whether it predicts its landing.
struct Ball {
    predict: bool,
}

/// The contact's static and damped forces per unit mass (m/s^2) at `(x, v)`.
fn forces(x: f64, v: f64) -> (f64, f64) {
    (-K * x, -K * x - C * v)
}

/// In contact by the law: both forces push.
fn in_contact(x: f64, v: f64) -> bool {
    let (s, d) = forces(x, v);
    s.min(d) > 0.0
}

fn accel(x: f64, v: f64, contact: bool) -> Vec3 {
    Vec3::new(if contact { -G + forces(x, v).1 } else { -G }, 0.0, 0.0)
}

impl SecondOrderSystem for Ball {
    type Matrix = BorderedMatrix;

    fn acceleration(&self, _t: f64, q: &[Vec3], p: &[Vec3], a: &mut [Vec3]) {
        a[0] = accel(q[0].x, p[0].x, in_contact(q[0].x, p[0].x));
    }
    fn jacobian(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        dq: &mut BorderedMatrix,
        dp: &mut BorderedMatrix,
    ) {
        self.jacobian_held(t, q, p, &[in_contact(q[0].x, p[0].x)], dq, dp)
    }
    fn branches(&self, _t: f64, q: &[Vec3], p: &[Vec3], b: &mut Vec<bool>) {
        b.clear();
        b.push(in_contact(q[0].x, p[0].x));
    }
    fn acceleration_held(
        &self,
        _t: f64,
        q: &[Vec3],
        p: &[Vec3],
        b: &[bool],
        a: &mut [Vec3],
    ) -> usize {
        a[0] = accel(q[0].x, p[0].x, b[0]);
        usize::from(b[0] != in_contact(q[0].x, p[0].x) && q[0].x != 0.0)
    }
    fn jacobian_held(
        &self,
        _t: f64,
        _q: &[Vec3],
        _p: &[Vec3],
        b: &[bool],
        dq: &mut BorderedMatrix,
        dp: &mut BorderedMatrix,
    ) {
        dq.resize_zeroed(1, 0);
        dp.resize_zeroed(1, 0);
        let (k, c) = if b[0] { (-K, -C) } else { (0.0, 0.0) };
        *dq.block_mut(0, 0) = Mat3::new(k, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        *dp.block_mut(0, 0) = Mat3::new(c, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    }
    fn first_switch(&self, span: &Span, b: &[bool]) -> Option<f64> {
        let g = |x: f64, v: f64| {
            let (s, d) = forces(x, v);
            s.min(d)
        };
        let (g0, g1) = (g(span.q0[0].x, span.p0[0].x), g(span.q1[0].x, span.p1[0].x));
        if (g1 > 0.0) == b[0] {
            return None;
        }
        let from_held = (g0 > 0.0) == b[0] && g0 != g1;
        Some(if from_held {
            (g0 / (g0 - g1)).clamp(0.0, 1.0)
        } else {
            0.0
        })
    }
    fn predicted_jump(
        &self,
        _t: f64,
        q: &[Vec3],
        p: &[Vec3],
        a: &[Vec3],
        horizon: f64,
    ) -> Option<Jump> {
        // In free flight above the ground, the landing time is the root of
        // x + v t + a t^2 / 2 (exact: the acceleration is constant).
        let (x, v, acc) = (q[0].x, p[0].x, a[0].x);
        if !self.predict || x <= 0.0 {
            return None;
        }
        let disc = v * v - 2.0 * acc * x;
        let after = (-v - disc.max(0.0).sqrt()) / acc;
        let landing_speed = v + acc * after;
        (after > 0.0 && after <= horizon && landing_speed < 0.0).then(|| Jump {
            after,
            change: [
                (0, Vec3::new(-C * landing_speed, 0.0, 0.0)),
                (0, Vec3::zeros()),
            ],
        })
    }
    fn error_weights(&self, _q: &[Vec3], _p: &[Vec3], _rtol: f64, _w: &mut Vec<f64>) {}
    fn weighted_norm(&self, _w: &[f64], eq: &[Vec3], ep: &[Vec3]) -> f64 {
        // Against the drop height and the landing speed.
        let (x, v) = (eq[0].x / H, ep[0].x / (2.0 * G * H).sqrt());
        ((x * x + v * v) / 2.0).sqrt()
    }
}

/// The closed form: the apex time (s) and height (m) after one bounce.
/// The contact phase is `y = x + g/K` with `y'' + C y' + K y = 0` from
/// `y = g/K`, `y' = -v1`; it ends at the first zero of the contact force
/// `g - K y - C y'` after the landing, found by bisection on the formula.
fn exact_apex() -> (f64, f64) {
    let t1 = (2.0 * H / G).sqrt();
    let v1 = (2.0 * G * H).sqrt();
    let wd = (K - C * C / 4.0).sqrt();
    let (a, b) = (G / K, (-v1 + C * G / K / 2.0) / wd);
    let y = |t: f64| libm::exp(-C * t / 2.0) * (a * libm::cos(wd * t) + b * libm::sin(wd * t));
    let dy = |t: f64| {
        let e = libm::exp(-C * t / 2.0);
        let (c, s) = (libm::cos(wd * t), libm::sin(wd * t));
        e * (-C / 2.0 * (a * c + b * s) + wd * (-a * s + b * c))
    };
    let force = |t: f64| G - K * y(t) - C * dy(t);
    // The force is positive from just after the landing until separation,
    // within the first half period.
    let (mut lo, mut hi) = (1e-9, std::f64::consts::PI / wd);
    assert!(force(lo) > 0.0 && force(hi) < 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if force(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let ts = 0.5 * (lo + hi);
    let (xs, vs) = (y(ts) - G / K, dy(ts));
    (t1 + ts + vs / G, xs + vs * vs / (2.0 * G))
}

/// Integrate to the exact apex time; the height, the speed and the solver
/// counters there.
fn bounce(predict: bool, rtol: f64) -> (f64, f64, SolverStats) {
    let (t_apex, _) = exact_apex();
    let settings = Settings {
        method: Method::Implicit,
        rtol,
        max_attempts: 100_000,
        max_first_step: 0.01,
    };
    let mut driver = Driver::default();
    let mut hooks = NoEvents(Ball { predict });
    let (mut t, mut q, mut p) = (0.0, vec![Vec3::new(H, 0.0, 0.0)], vec![Vec3::zeros()]);
    let state = State {
        t: &mut t,
        q: &mut q,
        p: &mut p,
    };
    driver
        .advance(&mut hooks, state, t_apex, &settings)
        .unwrap();
    (q[0].x, p[0].x, driver.stats)
}

/// With its landing predicted, the ball's step ends just past the jump of
/// the contact force instead of being refused for it, and the bounce is as
/// exact as the located one: the apex height and speed match the closed
/// form to the number of steps times relTol (the bound of the one-sided
/// spring's test: each step errs by at most relTol, and the motion does not
/// amplify errors). Measured: 16 refused attempts unpredicted (the landing
/// found by a Zeno-like sequence of retries, the linear interpolation of a
/// quadratic switching function), 2 predicted (one just after the landing,
/// which the step cannot end past by less than the state's own error in
/// time, and the separation, a kink).
#[test]
fn a_predicted_landing_on_a_kelvin_voigt_contact_needs_fewer_refused_steps() {
    let (_, apex) = exact_apex();
    let v1 = (2.0 * G * H).sqrt();
    let rtol = 1e-8;
    let mut refused = Vec::new();
    for predict in [false, true] {
        let (x, v, s) = bounce(predict, rtol);
        let bound = s.steps as f64 * rtol;
        let (dx, dv) = ((x - apex).abs() / H, v.abs() / v1);
        assert!(
            dx <= bound && dv <= bound,
            "predict {predict}: height {dx:e}, speed {dv:e}, bound {bound:e}: {s:?}"
        );
        assert_eq!(s.newton_failures, 0, "{s:?}");
        refused.push(s.switch_rejections);
    }
    assert!(
        refused[1] <= 2 && 4 * refused[1] <= refused[0],
        "refused: {refused:?}"
    );
}
