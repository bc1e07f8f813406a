//! The network model against closed forms and conservation laws: its
//! Jacobian against central differences, a spinning three-spoke formation's
//! steady tension and breathing frequency, and the invariants of a free
//! network of massive lines.

use super::*;
use tether_model::solver::sdirk4::Sdirk4;
use tether_model::solver::{Attempt, OneStepMethod, SolverStats, Step};

/// Three spokes of `segments` segments each from a hub point (50 kg) to
/// tip points of 100 kg at radius `r` (m) in the xy plane, turning at
/// `spin` (rad/s) about z, each tip also moving outward at `radial` (m/s);
/// spokes of EA 1e5 N, unstretched 100 m, `density` kg/m, no damping;
/// free space (uniform gravity of 0).
fn spokes(segments: usize, r: f64, spin: f64, radial: f64, density: f64) -> Topology {
    let mut text = format!(
        "version = 1\n[environment]\ngravity = \"uniform\"\ng = 0.0\n\
         [[material]]\nname = \"spoke\"\nea = 1e5\ndamping = 0.0\nlinear_density = {density:e}\n\
         [[point]]\nname = \"hub\"\nmass = 50.0\nposition = [0.0, 0.0, 0.0]\n"
    );
    for i in 0..3 {
        let th = 2.0 * std::f64::consts::PI * i as f64 / 3.0;
        let (s, c) = (libm::sin(th), libm::cos(th));
        text += &format!(
            "[[point]]\nname = \"tip{i}\"\nmass = 100.0\nposition = [{:e}, {:e}, 0.0]\n\
             velocity = [{:e}, {:e}, 0.0]\n",
            r * c,
            r * s,
            radial * c - spin * r * s,
            radial * s + spin * r * c
        );
        text += &format!(
            "[[line]]\nname = \"s{i}\"\nmaterial = \"spoke\"\na = \"hub\"\nb = \"tip{i}\"\n\
             length = 100.0\nsegments = {segments}\n"
        );
    }
    topology::parse(&text, "spokes.toml").expect("a valid network")
}

/// Integrate with SDIRK4 from 0 to `t_end` (s) at relative tolerance
/// `rtol`, with a plain step-size controller; `each` sees every accepted
/// state `(t, q, p)`.
fn integrate(
    net: &Network,
    q: &mut [Vec3],
    p: &mut [Vec3],
    t_end: f64,
    rtol: f64,
    mut each: impl FnMut(f64, &[Vec3], &[Vec3]),
) {
    let mut sdirk = Sdirk4::<NetworkMatrix>::default();
    let mut stats = SolverStats::default();
    let (mut t, mut h): (f64, f64) = (0.0, 1e-3);
    while t < t_end {
        h = h.min(t_end - t);
        let step = Step { t, h, rtol };
        match sdirk.attempt(net, step, q, p, &mut stats) {
            Attempt::Accepted { error } => {
                t += h;
                each(t, q, p);
                h *= (0.9 * libm::pow(error.max(1e-10), -0.25)).clamp(0.2, 4.0);
            }
            Attempt::Rejected { error } => h *= (0.9 * libm::pow(error, -0.25)).clamp(0.2, 0.9),
            Attempt::NewtonFailed => h *= 0.5,
            Attempt::Switched { h: next } | Attempt::Shortened { h: next } => h = next,
        }
        assert!(h > 1e-12, "the step size collapsed at t = {t}");
    }
}

#[test]
fn the_jacobian_matches_central_differences() {
    // Massive spokes of 5 segments, taut, the nodes moved off the straight
    // lines and moving, so that every term (axial, geometric, damping)
    // shows.
    let t = spokes(5, 110.0, 0.3, 0.2, 0.5);
    let net = Network::new(&t).unwrap();
    let (mut q, mut p) = net.initial_state(&t);
    for (b, (x, v)) in q.iter_mut().zip(p.iter_mut()).enumerate().skip(1) {
        let f = b as f64;
        *x += Vec3::new(libm::sin(f), libm::cos(3.0 * f), libm::sin(2.0 * f)) * 0.5;
        *v += Vec3::new(libm::cos(f), libm::sin(5.0 * f), 0.3) * 0.1;
    }
    // da/dq undamped: with damping, the model's Jacobian leaves out the
    // damping tension's change with the direction (as Tether's does: an
    // approximation the simplified Newton iteration allows). da/dp damped:
    // exact.
    let mut net_damped = net.clone();
    for s in &mut net_damped.segments {
        s.material.damping = 3e3;
    }
    let n = q.len();
    let (mut jq, mut jp, mut unused) = Default::default();
    net.jacobian(0.0, &q, &p, &mut jq, &mut unused);
    net_damped.jacobian(0.0, &q, &p, &mut unused, &mut jp);
    let _: (&NetworkMatrix, &NetworkMatrix) = (&jq, &jp);
    let (mut ap, mut am) = (vec![Vec3::zeros(); n], vec![Vec3::zeros(); n]);
    let mut unit = vec![Vec3::zeros(); n];
    let mut column = vec![Vec3::zeros(); n];
    let mut worst: f64 = 0.0;
    let mut largest: f64 = 0.0;
    for (wrt_q, h) in [(true, 1e-5), (false, 1e-6)] {
        for col in 0..3 * n {
            let (b, c) = (col / 3, col % 3);
            let (mut qq, mut pp) = (q.clone(), p.clone());
            let x = if wrt_q { &mut qq } else { &mut pp };
            x[b][c] += h;
            let model = if wrt_q { &net } else { &net_damped };
            model.acceleration(0.0, &qq, &pp, &mut ap);
            let x = if wrt_q { &mut qq } else { &mut pp };
            x[b][c] -= 2.0 * h;
            model.acceleration(0.0, &qq, &pp, &mut am);
            unit.iter_mut().for_each(|u| *u = Vec3::zeros());
            unit[b][c] = 1.0;
            (if wrt_q { &jq } else { &jp }).mul_vec(&unit, &mut column);
            for i in 0..n {
                let fd = (ap[i] - am[i]) / (2.0 * h);
                worst = worst.max((fd - column[i]).amax());
                largest = largest.max(column[i].amax());
            }
        }
    }
    // Bound 1e-6 of the largest entry: central differences err by about
    // h^2 |a'''| / 6, here below 1e-8 relative, plus the round-off of
    // accelerations near 1e2 m/s^2 divided by 2h (1e-9 relative).
    eprintln!("Jacobian against central differences: {worst:.2e} of {largest:.2e}");
    assert!(worst < 1e-6 * largest, "worst {worst:.2e} of {largest:.2e}");
}

/// The equilibrium radius (m) of a tip of mass m on a massless spoke of
/// stiffness k = EA / L and unstretched length L, turning at w about a hub
/// at rest: k (r - L) = m w^2 r.
fn steady_radius(w: f64) -> f64 {
    let (k, l, m) = (1e5 / 100.0, 100.0, 100.0);
    k * l / (k - m * w * w)
}

#[test]
fn a_spinning_formation_holds_its_steady_tension() {
    let w = 1.0;
    let r = steady_radius(w);
    let t = spokes(1, r, w, 0.0, 0.0);
    let net = Network::new(&t).unwrap();
    let (mut q, mut p) = net.initial_state(&t);
    let expected = 100.0 * w * w * r;
    let mut worst: f64 = 0.0;
    let mut steps = 0;
    integrate(&net, &mut q, &mut p, 20.0, 1e-10, |_, q, p| {
        steps += 1;
        for s in net.segments() {
            let tension = net.segment_force(s, q, p).tension;
            worst = worst.max((tension - expected).abs() / expected);
        }
    });
    eprintln!(
        "steady tension {expected:.3} N: worst relative error {worst:.2e} over {steps} steps"
    );
    // Bound 1e-6: the tension is EA times a strain of 0.11, so a relative
    // position error of 1e-9 (the tolerance's order over 3 turns) gives
    // 1e-8 relative in tension.
    assert!(worst < 1e-6, "{worst:.2e}");
}

#[test]
fn a_spinning_formation_breathes_at_its_closed_form_frequency() {
    // With its angular momentum h = r^2 w kept, a tip obeys
    // r'' = h^2 / r^3 - (k / m) (r - L); about the steady radius the
    // linearised frequency is w_b^2 = k / m + 3 w^2 (here 13 s^-2). A
    // small outward kick leaves h, hence the equilibrium, as it was; by
    // symmetry the hub stays at rest.
    let w = 1.0;
    let r = steady_radius(w);
    let t = spokes(1, r, w, 0.01, 0.0);
    let net = Network::new(&t).unwrap();
    let (mut q, mut p) = net.initial_state(&t);
    let tip = net.layout().point(t.point_id("tip0").unwrap()).unwrap();
    let hub = net.layout().point(t.point_id("hub").unwrap()).unwrap();
    let mut crossings = Vec::new();
    let mut last = (0.0, 0.0);
    integrate(&net, &mut q, &mut p, 20.0, 1e-10, |t, q, _| {
        let dr = (q[tip] - q[hub]).norm() - r;
        // Downward crossings of the steady radius (the kick starts the
        // motion upward through it), by linear interpolation.
        if last.1 > 0.0 && dr <= 0.0 {
            crossings.push(last.0 + (t - last.0) * last.1 / (last.1 - dr));
        }
        last = (t, dr);
    });
    let periods = (crossings.len() - 1) as f64;
    let measured =
        2.0 * std::f64::consts::PI * periods / (crossings[crossings.len() - 1] - crossings[0]);
    let expected = (1e5 / 100.0 / 100.0 + 3.0 * w * w).sqrt();
    let error = (measured - expected).abs() / expected;
    eprintln!(
        "breathing: {measured:.8} rad/s against {expected:.8} ({error:.2e}, {periods} periods)"
    );
    // Bound 1e-5: the amplitude (2.8 mm of 111 m) shifts the frequency by
    // its square, 1e-9 relative; the crossings, interpolated linearly
    // where the curvature vanishes, and the integrator's phase error at
    // 1e-10 are each below 1e-6 over the 11 periods.
    assert!(error < 1e-5, "{error:.2e}");
}

#[test]
fn a_free_network_conserves_momentum_angular_momentum_and_energy() {
    // Massive spokes (0.5 kg/m, 5 segments each) turning and breathing:
    // no external force and no damping.
    let t = spokes(5, 105.0, 0.8, 0.5, 0.5);
    let net = Network::new(&t).unwrap();
    let (mut q, mut p) = net.initial_state(&t);
    let m = net.masses().to_vec();
    let momentum = |p: &[Vec3]| -> Vec3 { m.iter().zip(p).map(|(m, v)| v * *m).sum() };
    let angular = |q: &[Vec3], p: &[Vec3]| -> Vec3 {
        m.iter()
            .zip(q)
            .zip(p)
            .map(|((m, x), v)| x.cross(&(v * *m)))
            .sum()
    };
    let energy = |q: &[Vec3], p: &[Vec3]| net.kinetic_energy(p) + net.potential_energy(q, p);
    let (p0, l0, e0) = (momentum(&p), angular(&q, &p), energy(&q, &p));
    let rtol = 1e-9;
    let mut steps = 0;
    integrate(&net, &mut q, &mut p, 10.0, rtol, |_, _, _| steps += 1);
    let dp = (momentum(&p) - p0).norm();
    let dl = (angular(&q, &p) - l0).norm() / l0.norm();
    let de = (energy(&q, &p) - e0).abs() / e0;
    eprintln!("over {steps} steps: momentum {dp:.2e} kg m/s, angular momentum {dl:.2e}, energy {de:.2e} (relative)");
    // Momentum is a linear invariant of every Runge-Kutta method: round-
    // off only. Each step adds five stages' accelerations (weights of
    // absolute sum 17), each rounded to epsilon of the momentum scale of
    // the tips (300 kg at 84 m/s, 2.5e4 kg m/s): at most 5000 x 17 x
    // 2.2e-16 x 2.5e4 = 5e-7 kg m/s without cancellation.
    assert!(dp < 1e-6, "{dp:.2e}");
    // Angular momentum and energy are quadratic: SDIRK4 keeps them to its
    // local error, below the tolerance per step relative to the state's
    // scales; summed over the steps without cancellation that is at most
    // steps x rtol.
    let bound = steps as f64 * rtol;
    assert!(dl < bound && de < bound, "bound {bound:.2e}");
}

/// A file from examples/networks/.
fn example(name: &str) -> Topology {
    let path = format!(
        "{}/../../examples/networks/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).expect("the example exists");
    topology::parse(&text, name).expect("a valid example")
}

#[test]
fn what_is_not_modelled_yet_is_refused_by_name() {
    let e = Network::new(&example("hub_spoke.toml")).unwrap_err();
    assert!(e.0.contains("environment.gravity"), "{e}");
    let mut t = example("star3_uniform.toml");
    let built = Network::new(&t).expect("fixed points, a free ring, uniform gravity");
    // Three lines of their file's segments, the ring the border.
    assert_eq!(built.pattern().n_border(), 1);
    t.points[0].kind = PointKind::Coupled;
    let e = Network::new(&t).unwrap_err();
    assert!(e.0.contains(&format!("point {}", t.points[0].name)), "{e}");
}
