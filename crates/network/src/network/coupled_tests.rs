//! Coupled points against closed forms: a massless line from a fixed
//! point to a coupled point the host drags at constant speed, and a mass
//! hanging from a coupled point that the host oscillates.

use super::*;
use tether_model::solver::Method;

/// A line (EA 1e5 N, damping `c` N s, unstretched 10 m, `segments` of
/// `density` kg/m) from a fixed point at the origin to a coupled point
/// at (10.5, 0, 0), with a free `tip` kg point hanging from the coupled
/// one on a second such line when `tip > 0`. Free space, or `g` down.
fn dragged(segments: usize, density: f64, c: f64, g: f64, tip: f64) -> Topology {
    let mut text = format!(
        "version = 1\n[environment]\ngravity = \"uniform\"\ng = {g:e}\n\
         [[material]]\nname = \"line\"\nea = 1e5\ndamping = {c:e}\nlinear_density = {density:e}\n\
         [[point]]\nname = \"anchor\"\nkind = \"fixed\"\nposition = [0.0, 0.0, 0.0]\n\
         [[point]]\nname = \"fairlead\"\nkind = \"coupled\"\nposition = [10.5, 0.0, 0.0]\n\
         [[line]]\nname = \"line\"\nmaterial = \"line\"\na = \"anchor\"\nb = \"fairlead\"\n\
         length = 10.0\nsegments = {segments}\n"
    );
    if tip > 0.0 {
        text += &format!(
            "[[point]]\nname = \"tip\"\nmass = {tip:e}\nposition = [10.5, 0.0, -10.0]\n\
             [[line]]\nname = \"hanger\"\nmaterial = \"line\"\na = \"fairlead\"\nb = \"tip\"\n\
             length = 10.0\nsegments = 1\n"
        );
    }
    topology::parse(&text, "dragged.toml").expect("a valid network")
}

#[test]
fn a_line_dragged_at_constant_speed_pulls_with_its_closed_form_tension() {
    // Massless, one segment: the coupled end at x(t) = 10.5 + v t, so the
    // tension is EA (x/L - 1) + c v / L at every instant, and its force on
    // the coupled point is that, toward the anchor.
    let (v, c) = (0.3, 2e3);
    let t = dragged(1, 0.0, c, 0.0, 0.0);
    let net = Network::new(&t).expect("a coupled point");
    let (q, p) = net.initial_state(&t);
    let mut run = Run::new(net, q, p, Method::Implicit, 1e-8);
    run.set_coupled(0, Vec3::new(10.5, 0.0, 0.0), Vec3::new(v, 0.0, 0.0));
    let mut worst: f64 = 0.0;
    for k in 1..=10 {
        let time = 0.5 * k as f64;
        run.advance(time).expect("the run goes on");
        let x = 10.5 + v * time;
        let expected = 1e5 * (x / 10.0 - 1.0) + c * v / 10.0;
        let force = run.network.coupled_force(0, &run.q, &run.p);
        worst = worst.max((force + Vec3::new(expected, 0.0, 0.0)).norm() / expected);
    }
    eprintln!("dragged line: coupled force against EA (x/L - 1) + c v/L to {worst:.2e}");
    // Bound 1e-12: nothing is integrated (a massless line between a fixed
    // and a coupled point has no state); only the rounding of the formula.
    assert!(worst < 1e-12, "{worst:.2e}");
}

#[test]
fn a_mass_hanging_from_an_oscillated_coupled_point_follows_the_forced_response() {
    // A 10 kg tip on a massless 10 m hanger (k = EA/L = 1e4 N/m, undamped)
    // below a coupled point that the host moves vertically as
    // z_c = a sin(w t), given at every communication point with its
    // velocity (piecewise-linear between them, as a host's extrapolation).
    // With w well below sqrt(k/m) = 31.6 rad/s the tip follows the forced
    // response of m z'' = -k (z - z_c - z_0) - m g from rest at its static
    // position: z - z_static = a k / (k - m w^2) (sin(w t) - (w/w_n)
    // sin(w_n t)), in closed form.
    let (a, w, m) = (0.05, 2.0, 10.0);
    let k = 1e5 / 10.0;
    let g = 9.80665;
    let t = dragged(1, 0.0, 0.0, g, m);
    let mut net = Network::new(&t).expect("a coupled point");
    let (mut q, p) = net.initial_state(&t);
    let tip = net.layout().point(t.point_id("tip").unwrap()).unwrap();
    // At rest where the hanger holds the weight: stretched by m g / k.
    let z_static = -10.0 - m * g / k;
    q[tip].z = z_static;
    net.set_force(tip, Vec3::zeros());
    let mut run = Run::new(net, q, p, Method::Implicit, 1e-10);
    let wn = (k / m).sqrt();
    let dt = 1e-3;
    let mut worst: f64 = 0.0;
    for i in 1..=5000 {
        let t0 = dt * (i - 1) as f64;
        run.set_coupled(
            0,
            Vec3::new(10.5, 0.0, a * libm::sin(w * t0)),
            Vec3::new(0.0, 0.0, a * w * libm::cos(w * t0)),
        );
        run.advance(dt * i as f64).expect("the run goes on");
        let time = dt * i as f64;
        let expected = z_static
            + a * k / (k - m * w * w) * (libm::sin(w * time) - w / wn * libm::sin(wn * time));
        worst = worst.max((run.q[tip].z - expected).abs() / a);
    }
    eprintln!(
        "oscillated coupled point: tip against the forced response to {worst:.2e} of the amplitude"
    );
    // Bound 1e-4 of the amplitude: the host's piecewise-linear motion
    // differs from the sine by at most a w^2 dt^2 / 8 = 2.5e-8 m (5e-7 of
    // a) within each 1 ms, and the tip responds to it with a gain near
    // 1; the integrator's error at 1e-10 over 5000 steps is far below.
    assert!(worst < 1e-4, "{worst:.2e}");
}
