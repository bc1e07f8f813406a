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
    let energy = |q: &[Vec3], p: &[Vec3]| net.kinetic_energy(q, p) + net.potential_energy(q, p);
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
    let e = Network::new(&example("tapered.toml")).unwrap_err();
    assert!(e.0.contains("reels are not modelled yet"), "{e}");
    Network::new(&example("hub_spoke.toml")).expect("a rigid hub in orbit");
    let mut t = example("star3_uniform.toml");
    let built = Network::new(&t).expect("fixed points, a free ring, uniform gravity");
    // Three lines of their file's segments, the ring the border.
    assert_eq!(built.pattern().n_border(), 1);
    t.environment.atmosphere = true;
    let e = Network::new(&t).unwrap_err();
    assert!(e.0.contains("environment.atmosphere"), "{e}");
}

/// Three massless lines (EA 1e5 N, unstretched 100 m, one segment each)
/// from fixed anchors 110 m out at 0, 120 and 240 degrees in the xy plane
/// to a free 10 kg ring at the origin, moving at `v` (m/s): a star with
/// pretension T0 = EA (110 - 100) / 100 = 1e4 N, in free space.
fn pretensioned_star(v: [f64; 3]) -> Topology {
    let mut text = String::from(
        "version = 1\n[environment]\ngravity = \"uniform\"\ng = 0.0\n\
         [[material]]\nname = \"line\"\nea = 1e5\ndamping = 0.0\nlinear_density = 0.0\n",
    );
    text += &format!(
        "[[point]]\nname = \"ring\"\nmass = 10.0\nposition = [0.0, 0.0, 0.0]\n\
         velocity = [{:e}, {:e}, {:e}]\n",
        v[0], v[1], v[2]
    );
    for i in 0..3 {
        let th = 2.0 * std::f64::consts::PI * i as f64 / 3.0;
        text += &format!(
            "[[point]]\nname = \"anchor{i}\"\nkind = \"fixed\"\nposition = [{:e}, {:e}, 0.0]\n\
             [[line]]\nname = \"l{i}\"\nmaterial = \"line\"\na = \"anchor{i}\"\nb = \"ring\"\n\
             length = 100.0\nsegments = 1\n",
            110.0 * libm::cos(th),
            110.0 * libm::sin(th)
        );
    }
    topology::parse(&text, "star.toml").expect("a valid network")
}

/// The angular frequency (rad/s) of the ring's motion along `axis`, from
/// the downward zero crossings of that coordinate over `t_end` (s).
fn ring_frequency(v: [f64; 3], axis: usize, t_end: f64) -> f64 {
    let t = pretensioned_star(v);
    let net = Network::new(&t).unwrap();
    let ring = net.layout().point(t.point_id("ring").unwrap()).unwrap();
    let (mut q, mut p) = net.initial_state(&t);
    let mut crossings = Vec::new();
    let mut last = (0.0, 0.0);
    integrate(&net, &mut q, &mut p, t_end, 1e-11, |t, q, _| {
        let x = q[ring][axis];
        if last.1 > 0.0 && x <= 0.0 {
            crossings.push(last.0 + (t - last.0) * last.1 / (last.1 - x));
        }
        last = (t, x);
    });
    let periods = (crossings.len() - 1) as f64;
    2.0 * std::f64::consts::PI * periods / (crossings[crossings.len() - 1] - crossings[0])
}

#[test]
fn a_pretensioned_star_oscillates_with_its_geometric_stiffness() {
    // One line's tangent stiffness at the ring, with u its direction and
    // l = 110 m its stretched length: (EA / L) u u^T + (T0 / l) (I - u u^T),
    // the second term the geometric stiffness of the pretension. Summed
    // over three lines 120 degrees apart in the plane (sum of u u^T = 1.5
    // I in the plane, 0 across it):
    //   in the plane:  K = 1.5 (EA / L + T0 / l)  (1636.4 N/m)
    //   across it:     K = 3 T0 / l               (272.7 N/m, geometric only)
    // and w = sqrt(K / m). Without the geometric term the in-plane
    // frequency would be 12.247 rad/s, 4.3 % lower.
    let (ea_l, t0_l, m): (f64, f64, f64) = (1e5 / 100.0, 1e4 / 110.0, 10.0);
    let in_plane = (1.5 * (ea_l + t0_l) / m).sqrt();
    let across = (3.0 * t0_l / m).sqrt();
    let measured_in = ring_frequency([0.01, 0.0, 0.0], 0, 10.0);
    let measured_across = ring_frequency([0.0, 0.0, 0.01], 2, 20.0);
    let e_in = (measured_in - in_plane).abs() / in_plane;
    let e_across = (measured_across - across).abs() / across;
    eprintln!(
        "pretensioned star: in plane {measured_in:.7} against {in_plane:.7} rad/s ({e_in:.1e}), \
         across {measured_across:.7} against {across:.7} ({e_across:.1e})"
    );
    // Bound 1e-5: amplitudes of 1 mm or less against 110 m lines shift
    // the frequencies by (A / l)^2 EA / T0, below 1e-9; the crossings and
    // the integrator's phase error (1e-11) are below 1e-7.
    assert!(e_in < 1e-5 && e_across < 1e-5);
}

#[test]
fn a_run_advances_to_communication_points_by_the_driver() {
    // The steady spin through the driver, both methods: the tension stays
    // m w^2 r at every communication point (bound as in the steady test).
    let r = steady_radius(1.0);
    let t = spokes(1, r, 1.0, 0.0, 0.0);
    for method in [
        tether_model::solver::Method::Implicit,
        tether_model::solver::Method::Explicit,
    ] {
        let net = Network::new(&t).unwrap();
        let (q, p) = net.initial_state(&t);
        let mut run = Run::new(net, q, p, method, 1e-10);
        for k in 1..=20 {
            run.advance(k as f64).expect("a steady spin integrates");
            assert_eq!(run.t, k as f64);
            for s in run.network.segments() {
                let tension = run.network.segment_force(s, &run.q, &run.p).tension;
                assert!(
                    (tension / (100.0 * r) - 1.0).abs() < 1e-6,
                    "{method:?} at {k} s: {tension}"
                );
            }
        }
        assert!(run.stats().steps > 0);
    }
}

/// A line of 100 m (EA 1e6 N, 1 kg/m) of `segments` segments between
/// fixed points 99 m apart at one height, under g = 9.81 m/s^2.
fn hanging_line(segments: usize) -> Topology {
    let text = format!(
        "version = 1\n[environment]\ngravity = \"uniform\"\ng = 9.81\n\
         [[material]]\nname = \"cable\"\nea = 1e6\ndamping = 0.0\nlinear_density = 1.0\n\
         [[point]]\nname = \"left\"\nkind = \"fixed\"\nposition = [0.0, 0.0, 0.0]\n\
         [[point]]\nname = \"right\"\nkind = \"fixed\"\nposition = [99.0, 0.0, 0.0]\n\
         [[line]]\nname = \"cable\"\nmaterial = \"cable\"\na = \"left\"\nb = \"right\"\n\
         length = 100.0\nsegments = {segments}\n"
    );
    topology::parse(&text, "catenary.toml").expect("a valid network")
}

/// The horizontal tension H (N) of the elastic catenary (Irvine, Cable
/// Structures, 1981) of unstretched length L, weight w per unstretched
/// length and axial stiffness EA between supports at one height a span l
/// apart: l = H L / EA + (2 H / w) asinh(w L / (2 H)), solved by bisection.
fn catenary_h(l: f64, big_l: f64, w: f64, ea: f64) -> f64 {
    let span = |h: f64| h * big_l / ea + 2.0 * h / w * libm::asinh(w * big_l / (2.0 * h));
    let (mut lo, mut hi) = (1e-3, 1e7);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if span(mid) < l {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The lumped-mass line's horizontal tension at static equilibrium (N),
/// and the largest imbalance of its support reactions against the weight
/// of its moving nodes (N).
fn hanging_h(segments: usize) -> (f64, f64) {
    let t = hanging_line(segments);
    let net = Network::new(&t).unwrap();
    let (mut q, _) = net.initial_state(&t);
    // Start on a parabola 101 m long (sag 8.6 m), its nodes at equal arc
    // lengths, so that every segment starts taut: a straight start 99 m
    // long would leave every segment slack, and evenly spaced x the
    // flattest ones.
    let sag = 8.6;
    let z = |x: f64| -4.0 * sag * x * (99.0 - x) / (99.0 * 99.0);
    let fine = 20_000;
    let mut arc = vec![0.0];
    for k in 1..=fine {
        let (x0, x1) = (
            99.0 * (k - 1) as f64 / fine as f64,
            99.0 * k as f64 / fine as f64,
        );
        let ds = ((x1 - x0) * (x1 - x0) + (z(x1) - z(x0)) * (z(x1) - z(x0))).sqrt();
        arc.push(arc[k - 1] + ds);
    }
    let layout = net.layout();
    let id = topology::LineId::new(0);
    for k in 1..segments {
        let target = arc[fine] * k as f64 / segments as f64;
        let j = arc.partition_point(|&a| a < target).min(fine);
        let x = 99.0 * j as f64 / fine as f64;
        let b = layout.line_node(id, k).unwrap();
        q[b] = Vec3::new(x, 0.0, z(x));
    }
    // Tolerance 1e-7 m/s^2: round-off of the accelerations is about 1e-9
    // (positions of 100 m to epsilon, times segment stiffnesses of 2e5 N/m,
    // over node masses of 2.5 to 5 kg).
    let eq = statics::equilibrium(&net, &q, 1e-7, 50).expect("the line hangs");
    let rest = vec![Vec3::zeros(); q.len()];
    let forces: Vec<SegmentForce> = net
        .segments()
        .iter()
        .map(|s| net.segment_force(s, &eq.q, &rest))
        .collect();
    let h = forces[0].tension * forces[0].direction[0];
    let last = forces[forces.len() - 1];
    let vertical = forces[0].tension * forces[0].direction[2] - last.tension * last.direction[2];
    let weight: f64 = net.masses().iter().sum::<f64>() * 9.81;
    (h, (-vertical - weight).abs())
}

#[test]
fn a_hanging_line_converges_to_the_elastic_catenary() {
    let expected = catenary_h(99.0, 100.0, 9.81, 1e6);
    let (h20, imbalance20) = hanging_h(20);
    let (h40, imbalance40) = hanging_h(40);
    let (e20, e40) = (
        (h20 - expected).abs() / expected,
        (h40 - expected).abs() / expected,
    );
    eprintln!(
        "catenary H {expected:.4} N: 20 segments {h20:.4} ({e20:.2e}), 40 segments {h40:.4} \
         ({e40:.2e}), ratio {:.2}; reactions against weight {imbalance20:.1e}, {imbalance40:.1e} N",
        e20 / e40
    );
    // The supports carry the weight of the moving nodes: static
    // equilibrium, to the Newton residual (1e-7 m/s^2 times 100 kg).
    assert!(imbalance20 < 1e-5 && imbalance40 < 1e-5);
    // Lumped masses converge to the continuous catenary at second order in
    // the segment length: doubling the segments divides the error by
    // about 4 (bound: by more than 3), and at 40 segments it is below
    // 1e-3 of H.
    assert!(e20 / e40 > 3.0, "order: {:.2}", e20 / e40);
    assert!(e40 < 1e-3, "{e40:.2e}");
    // Richardson's extrapolation of the two removes the second-order term;
    // what is left is of fourth order, about e20^2 (1e-6): bound 1e-5.
    let extrapolated = (4.0 * h40 - h20) / 3.0;
    let e_rich = (extrapolated - expected).abs() / expected;
    eprintln!("extrapolated H {extrapolated:.4} N ({e_rich:.1e})");
    assert!(e_rich < 1e-5, "{e_rich:.2e}");
}

#[test]
fn a_bouncing_mass_keeps_the_period_of_its_slack_and_taut_arcs() {
    // A 10 kg point hangs from a fixed point by a massless line (10 m,
    // EA 1e4 N: k = 1000 N/m) under g = 9.81 m/s^2, starting where the
    // line is unstretched and moving up at v0 = 2 m/s. The line goes slack
    // at once: a ballistic arc of 2 v0 / g back to the same point. Taut,
    // the mass oscillates about the static stretch d = m g / k at w =
    // sqrt(k / m), with amplitude A = sqrt(d^2 + (v0 / w)^2), and is taut
    // for the arc below the unstretched point: (2 pi - 2 acos(d / A)) / w.
    // The motion repeats with the sum of the two as its period.
    let text = "version = 1\n[environment]\ngravity = \"uniform\"\ng = 9.81\n\
        [[material]]\nname = \"line\"\nea = 1e4\ndamping = 0.0\nlinear_density = 0.0\n\
        [[point]]\nname = \"top\"\nkind = \"fixed\"\nposition = [0.0, 0.0, 10.0]\n\
        [[point]]\nname = \"mass\"\nmass = 10.0\nposition = [0.0, 0.0, 0.0]\nvelocity = [0.0, 0.0, 2.0]\n\
        [[line]]\nname = \"line\"\nmaterial = \"line\"\na = \"top\"\nb = \"mass\"\nlength = 10.0\nsegments = 1\n";
    let t = topology::parse(text, "bounce.toml").unwrap();
    let (g, v0, k, m): (f64, f64, f64, f64) = (9.81, 2.0, 1000.0, 10.0);
    let (d, w) = (m * g / k, (k / m).sqrt());
    let amplitude = (d * d + (v0 / w) * (v0 / w)).sqrt();
    let period = 2.0 * v0 / g + (2.0 * std::f64::consts::PI - 2.0 * libm::acos(d / amplitude)) / w;
    let net = Network::new(&t).unwrap();
    let mass = net.layout().point(t.point_id("mass").unwrap()).unwrap();
    let (q, p) = net.initial_state(&t);
    let mut run = Run::new(net, q, p, tether_model::solver::Method::Implicit, 1e-10);
    run.advance(10.0 * period).expect("the bounce integrates");
    let (z, vz) = (run.q[mass][2], run.p[mass][2]);
    eprintln!(
        "bounce: period {period:.9} s; after 10 periods z = {z:.2e} m, v = {vz:.9} m/s, {} steps",
        run.stats().steps
    );
    // Bound 1e-6 m and 1e-5 m/s after 10 periods (20 switches): each
    // switching time is resolved to the tolerance's order (1e-10 of the
    // system's scales, the line's 10 m and its bounce rate), and a timing
    // error dt shifts the phase by v0 dt.
    assert!(
        z.abs() < 1e-6 && (vz - v0).abs() < 1e-5,
        "z {z:.2e}, v {vz}"
    );
}
