//! The break of one line: a weight held by a bridle of two lines, one of
//! which breaks, then swings on the other as a pendulum of finite
//! amplitude (its period by the complete elliptic integral, its tension
//! by the energy), and a break located by regula falsi within 0.1 % of the
//! breaking tension.

use super::*;
use tether_model::solver::Method;

const G: f64 = 9.80665;
const MASS: f64 = 10.0;
const LENGTH: f64 = 10.0;
const EA: f64 = 1e8;
/// Half the angle between the bridle's lines (rad): 60 degrees from the
/// vertical each.
const HALF_ANGLE: f64 = std::f64::consts::FRAC_PI_3;

/// A 10 kg weight under two fixed points, on two massless lines of 10 m
/// (EA 1e8 N, damping 1e3 N s: c / EA = 1e-5 s, 0.5 % of critical on
/// their 1000 rad/s axial vibration), each 60 degrees from the vertical, stretched by `stretch`
/// (m); the left line breaks at `breaking` N.
fn bridle(stretch: f64, breaking: f64) -> Topology {
    let l = LENGTH + stretch;
    let (s, c) = (libm::sin(HALF_ANGLE), libm::cos(HALF_ANGLE));
    let text = format!(
        "version = 1\n[environment]\ngravity = \"uniform\"\ng = {G:e}\n\
         [[material]]\nname = \"line\"\nea = {EA:e}\ndamping = 1e3\nlinear_density = 0.0\n\
         [[point]]\nname = \"left\"\nkind = \"fixed\"\nposition = [{:e}, 0.0, 0.0]\n\
         [[point]]\nname = \"right\"\nkind = \"fixed\"\nposition = [{:e}, 0.0, 0.0]\n\
         [[point]]\nname = \"weight\"\nmass = {MASS:e}\nposition = [0.0, 0.0, {:e}]\n\
         [[line]]\nname = \"left_line\"\nmaterial = \"line\"\na = \"left\"\nb = \"weight\"\n\
         length = {LENGTH:e}\nsegments = 1\nbreaking_tension = {breaking:e}\n\
         [[line]]\nname = \"right_line\"\nmaterial = \"line\"\na = \"right\"\nb = \"weight\"\n\
         length = {LENGTH:e}\nsegments = 1\n",
        -l * s,
        l * s,
        -l * c
    );
    topology::parse(&text, "bridle.toml").expect("a valid network")
}

/// The complete elliptic integral of the first kind K(k) of modulus `k`,
/// by the arithmetic-geometric mean: K = pi / (2 agm(1, sqrt(1 - k^2))).
fn elliptic_k(k: f64) -> f64 {
    let (mut a, mut b) = (1.0, (1.0 - k * k).sqrt());
    while (a - b).abs() > 1e-15 * a {
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    std::f64::consts::PI / (2.0 * a)
}

#[test]
fn a_bridle_line_breaks_and_the_weight_swings_as_a_pendulum() {
    // Each line of the bridle at rest holds T = m g / (2 cos 60) = m g,
    // stretched by T L / EA. The left line's breaking tension is 0.1 %
    // below that: it breaks after the first step, and the weight, at rest
    // 60 degrees out, swings on the right line. As a pendulum of length l
    // and amplitude a = 60 degrees, its period is 4 sqrt(l/g) K(sin(a/2))
    // and its line's tension m g (3 cos(theta) - 2 cos(a)).
    let weight = MASS * G;
    let stretch = weight * LENGTH / EA;
    let t = bridle(stretch, 0.999 * weight);
    let net = Network::new(&t).expect("a bridle under uniform gravity");
    let (q, p) = net.initial_state(&t);
    let pivot = Vec3::new((LENGTH + stretch) * libm::sin(HALF_ANGLE), 0.0, 0.0);
    let b = net.layout().point(t.point_id("weight").unwrap()).unwrap();
    let mut run = Run::new(net, q, p, Method::Implicit, 1e-9);
    let (dt, end) = (0.01, 25.0);
    let mut samples = Vec::new();
    let mut worst_tension: f64 = 0.0;
    let mut time = 0.0;
    while time < end {
        time += dt;
        run.advance(time).expect("the run goes on");
        let d = run.q[b] - pivot;
        samples.push((time, d.x));
        // The axial vibration the break starts decays at 0.5 % of critical
        // on 1000 rad/s, as e^(-5 t): e^-20 by 4 s.
        if time > 4.0 {
            let theta = libm::atan2(d.x, -d.z);
            let expected = weight * (3.0 * libm::cos(theta) - 2.0 * libm::cos(HALF_ANGLE));
            let s = &run.network.segments()[1];
            let tension = run.network.segment_force(s, &run.q, &run.p).tension;
            worst_tension = worst_tension.max((tension - expected).abs() / weight);
        }
    }
    assert_eq!(run.breaks.len(), 1, "{:?}", run.breaks);
    let broke = run.breaks[0];
    assert_eq!(
        (broke.line, broke.segment),
        (t.line_id("left_line").unwrap(), 0)
    );
    assert!(broke.tension >= broke.breaking_tension);
    let crossings: Vec<f64> = samples
        .windows(2)
        .filter(|w| w[0].1 < 0.0 && w[1].1 >= 0.0)
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1))
        .collect();
    let periods = (crossings.len() - 1) as f64;
    let measured = (crossings[crossings.len() - 1] - crossings[0]) / periods;
    let l = LENGTH + stretch;
    let expected = 4.0 * (l / G).sqrt() * elliptic_k(libm::sin(0.5 * HALF_ANGLE));
    let error = (measured - expected).abs() / expected;
    eprintln!(
        "bridle after the break at t = {:.3e} s: period {measured:.7} s against \
         {expected:.7} s ({error:.2e}, {periods} periods); tension against the \
         pendulum's to {worst_tension:.2e} of m g",
        broke.t
    );
    // Bound 1e-5 on the period: the line's stretch varies over the swing
    // by 1.5 m g L / EA (1.5e-5 m of 10 m), moving the period by 1e-6; the
    // crossings are interpolated over 0.01 s where the curvature
    // vanishes, and the integrator's phase error at 1e-9 over 3 periods is
    // far below.
    assert!(error < 1e-5, "{error:.2e}");
    // Bound 1e-4 of m g on the tension: the damping's lag behind the
    // tension's change, (c/EA) dT/dt <= 1e-5 s x 3 m g x 0.92 rad/s
    // (2.8e-5 m g), and the axial inertia, (pendulum rate / axial
    // rate)^2 = 1e-6.
    assert!(worst_tension < 1e-4, "{worst_tension:.2e}");
}

#[test]
fn a_break_is_found_within_a_tenth_of_a_percent_of_the_breaking_tension() {
    // The bridle released unstretched: the weight falls into its lines,
    // whose tensions rise through m g (to about twice that, undamped
    // enough); the left line breaks at 0.8 m g. The step that would carry
    // it past by more than 0.1 % is retried shorter.
    let weight = MASS * G;
    let t = bridle(0.0, 0.8 * weight);
    let net = Network::new(&t).expect("a bridle under uniform gravity");
    let (q, p) = net.initial_state(&t);
    let mut run = Run::new(net, q, p, Method::Implicit, 1e-6);
    run.advance(1.0).expect("the run goes on");
    assert_eq!(run.breaks.len(), 1, "{:?}", run.breaks);
    let broke = run.breaks[0];
    let load = broke.tension / broke.breaking_tension;
    eprintln!(
        "break at t = {:.6} s, {:.6} N of {:.6} N ({} rejected steps)",
        broke.t,
        broke.tension,
        broke.breaking_tension,
        run.stats().rejected
    );
    assert!((1.0..=1.0 + breaks::OVERSHOOT).contains(&load), "{load}");
    // From then on the broken line pulls no more, and the peaks record
    // what the right line carried.
    let s = &run.network.segments()[0];
    assert!(s.broken);
    assert_eq!(run.network.segment_force(s, &run.q, &run.p).tension, 0.0);
    run.advance(2.0).expect("the run goes on");
    assert_eq!(run.breaks.len(), 1);
    let peaks = run.peaks();
    assert_eq!(peaks[0], 0.0);
    assert!(peaks[1] > weight, "{peaks:?}");
}
