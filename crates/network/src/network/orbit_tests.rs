//! A chain of three bodies in a circular orbit against closed forms: the
//! tensions of its exact relative equilibrium (solved here from Newton's
//! law of gravitation alone), and the in-plane and out-of-plane libration
//! frequencies `sqrt(3) n` and `2 n` of Hill's equations.

use super::*;
use nalgebra::{Matrix4, Vector4};
use tether_model::model::rigid_body;
use tether_model::solver::Method;

const MU: f64 = 3.986004418e14;
const RADIUS: f64 = 6_378_137.0;
const ALTITUDE: f64 = 450e3;
const EA: f64 = 1e5;

/// The three bodies, from the top: name and mass (kg). Unequal, so that
/// the centre of mass is not the middle body's.
const BODIES: [(&str, f64); 3] = [("upper", 1000.0), ("middle", 2000.0), ("lower", 1500.0)];

/// A chain on the local vertical of a circular orbit of 450 km (no J2):
/// `upper - middle - lower`, lines of unstretched `lengths` (m) and
/// `segments` each, of `density` kg/m and EA 1e5 N, the bodies at radial
/// offsets `x` (m) from the reference point, then turned by `pitch` about
/// the orbit normal and by `roll` about the along-track axis, moving
/// along-track at `drift (R + x)` (m/s, rad/s times the distance from the
/// planet's centre) before the turn: turning at `n + drift` about the
/// planet, `n` the reference's mean motion.
struct Chain {
    lengths: [f64; 2],
    segments: usize,
    density: f64,
    damping: f64,
    x: [f64; 3],
    drift: f64,
    pitch: f64,
    roll: f64,
}

impl Chain {
    fn topology(&self) -> Topology {
        let mut text = format!(
            "version = 1\n[orbit]\naltitude = {ALTITUDE:e}\neccentricity = 0.0\n\
             inclination = 0.0\n[environment]\nj2 = 0.0\n\
             [[material]]\nname = \"line\"\nea = {EA:e}\ndamping = {:e}\nlinear_density = {:e}\n",
            self.damping, self.density
        );
        let turn = nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), self.pitch)
            * nalgebra::Rotation3::from_axis_angle(&Vec3::y_axis(), -self.roll);
        for ((name, mass), x) in BODIES.iter().zip(self.x) {
            let r = turn * Vec3::new(x, 0.0, 0.0);
            let v = turn * Vec3::new(0.0, self.drift * (RADIUS + ALTITUDE + x), 0.0);
            text += &format!(
                "[[body]]\nname = \"{name}\"\nmass = {mass:e}\nposition = [{:e}, {:e}, {:e}]\n\
                 velocity = [{:e}, {:e}, {:e}]\n",
                r.x, r.y, r.z, v.x, v.y, v.z
            );
        }
        for (i, length) in self.lengths.iter().enumerate() {
            text += &format!(
                "[[line]]\nname = \"line{i}\"\nmaterial = \"line\"\na = \"{}\"\nb = \"{}\"\n\
                 length = {length:e}\nsegments = {}\n",
                BODIES[i].0,
                BODIES[i + 1].0,
                self.segments
            );
        }
        topology::parse(&text, "chain.toml").expect("a valid network")
    }
}

/// The relative equilibrium of three point masses on massless lines of
/// unstretched `lengths` (m), turning rigidly on the local vertical about
/// the planet at rate `w`: radii `r` (m) with the centre of mass at the
/// reference orbit's radius `R`, from
///
/// - `m_i (w^2 r_i - mu / r_i^2) = T_above - T_below` (outward positive:
///   each body's gravity and centrifugal force against its lines), with
///   `T = EA (d / L - 1)` of each line's length `d`, and
/// - `sum m_i r_i = M R`,
///
/// by Newton's method on these four equations in `(r_1, r_2, r_3, w)`.
/// Returns the offsets `r_i - R` (m), `w` (rad/s) and the two tensions (N).
fn exact_equilibrium(lengths: [f64; 2]) -> ([f64; 3], f64, [f64; 2]) {
    let big_r = RADIUS + ALTITUDE;
    let m = BODIES.map(|b| b.1);
    let residual = |u: &Vector4<f64>| {
        let (r, w) = ([u[0], u[1], u[2]], u[3]);
        let t = [
            EA * ((r[0] - r[1]) / lengths[0] - 1.0),
            EA * ((r[1] - r[2]) / lengths[1] - 1.0),
        ];
        let pull = |i: usize| m[i] * (w * w * r[i] - MU / (r[i] * r[i]));
        Vector4::new(
            pull(0) - t[0],
            pull(1) + t[0] - t[1],
            pull(2) + t[1],
            (m[0] * r[0] + m[1] * r[1] + m[2] * r[2]) / big_r - (m[0] + m[1] + m[2]),
        )
    };
    let n = (MU / big_r.powi(3)).sqrt();
    let mut u = Vector4::new(big_r + lengths[0], big_r, big_r - lengths[1], n);
    for _ in 0..20 {
        let f = residual(&u);
        let mut jac = Matrix4::zeros();
        for c in 0..4 {
            let h = if c == 3 { 1e-9 * n } else { 1e-3 };
            let mut up = u;
            up[c] += h;
            let mut um = u;
            um[c] -= h;
            jac.set_column(c, &((residual(&up) - residual(&um)) / (2.0 * h)));
        }
        u -= jac.lu().solve(&f).expect("a regular system");
    }
    let r = [u[0], u[1], u[2]];
    let tensions = [
        EA * ((r[0] - r[1]) / lengths[0] - 1.0),
        EA * ((r[1] - r[2]) / lengths[1] - 1.0),
    ];
    (r.map(|r| r - big_r), u[3], tensions)
}

/// The mean motion of the reference orbit (rad/s).
fn mean_motion() -> f64 {
    (MU / (RADIUS + ALTITUDE).powi(3)).sqrt()
}

#[test]
fn a_chain_in_orbit_holds_the_tensions_of_its_exact_equilibrium() {
    let lengths = [2000.0, 3000.0];
    let (x, w, expected) = exact_equilibrium(lengths);
    let n = mean_motion();
    // Massless single-segment lines: the lumped model is then the exact
    // physics, and the equilibrium above is its own. Turning at w, not at
    // the reference's n (they differ by 1.3e-7 relative, the centre of
    // mass's orbit of an extended body), the chain moves along-track in
    // the reference's frame at (w - n) r.
    let chain = Chain {
        lengths,
        segments: 1,
        density: 0.0,
        damping: 0.0,
        x,
        drift: w - n,
        pitch: 0.0,
        roll: 0.0,
    };
    let t = chain.topology();
    let net = Network::new(&t).expect("a chain of point masses in orbit");
    assert!(net.field().follows_cm);
    let (q, p) = net.initial_state(&t);
    let mut run = Run::new(net, q, p, Method::Implicit, 1e-9);
    let period = 2.0 * std::f64::consts::PI / n;
    let mut worst: f64 = 0.0;
    for k in 1..=100 {
        run.advance(period * k as f64 / 100.0)
            .expect("the run goes on");
        for (s, tension) in run.network.segments().iter().zip(expected) {
            let f = run.network.segment_force(s, &run.q, &run.p);
            worst = worst.max((f.tension - tension).abs() / tension);
        }
    }
    eprintln!(
        "chain in orbit: tensions {:.6} N and {:.6} N held over an orbit to {worst:.2e} \
         ({} steps)",
        expected[0],
        expected[1],
        run.stats().steps
    );
    // The Hill tensions 3 n^2 (mass above) x, as a sanity check of the
    // solve: they agree to the order of the offsets over the radius.
    let hill = 3.0 * n * n * BODIES[0].1 * x[0];
    assert!((hill - expected[0]).abs() < 1e-3 * expected[0]);
    // Bound 1e-7: the error norm measures each line's length error
    // against its stretch (0.2 m), so each step errs by about 1e-9 of the
    // tensions; summed without cancellation over the 109 steps of the
    // orbit, 1.1e-7.
    assert!(worst < 1e-7, "{worst:.2e}");
}

#[test]
fn a_mass_below_a_fixed_point_in_orbit_hangs_at_its_exact_tension() {
    // A fixed point stays at the reference point, which moves on its
    // circular Kepler orbit at n; a 500 kg body on a massless 1 km line
    // below it turns with it at n, on the radius r = R - d, so that
    // EA (d / L - 1) = m (mu / r^2 - n^2 r): solved here for d by Newton.
    let (m, l) = (500.0, 1000.0);
    let big_r = RADIUS + ALTITUDE;
    let n = mean_motion();
    let tension = |d: f64| m * (MU / (big_r - d).powi(2) - n * n * (big_r - d));
    let mut d = l;
    for _ in 0..20 {
        let f = EA * (d / l - 1.0) - tension(d);
        let h = 1e-3;
        let slope = EA / l - (tension(d + h) - tension(d - h)) / (2.0 * h);
        d -= f / slope;
    }
    let expected = tension(d);
    let text = format!(
        "version = 1\n[orbit]\naltitude = {ALTITUDE:e}\neccentricity = 0.0\n\
         [environment]\nj2 = 0.0\n\
         [[material]]\nname = \"line\"\nea = {EA:e}\ndamping = 0.0\nlinear_density = 0.0\n\
         [[point]]\nname = \"station\"\nkind = \"fixed\"\nposition = [0.0, 0.0, 0.0]\n\
         [[body]]\nname = \"weight\"\nmass = {m:e}\nposition = [{:e}, 0.0, 0.0]\n\
         [[line]]\nname = \"line\"\nmaterial = \"line\"\na = \"station\"\nb = \"weight\"\n\
         length = {l:e}\nsegments = 1\n",
        -d
    );
    let t = topology::parse(&text, "hanging.toml").expect("a valid network");
    let net = Network::new(&t).expect("a fixed point in orbit");
    assert!(!net.field().follows_cm);
    let (q, p) = net.initial_state(&t);
    let mut run = Run::new(net, q, p, Method::Implicit, 1e-9);
    let period = 2.0 * std::f64::consts::PI / n;
    let mut worst: f64 = 0.0;
    for k in 1..=50 {
        run.advance(period * k as f64 / 50.0)
            .expect("the run goes on");
        let s = &run.network.segments()[0];
        let f = run.network.segment_force(s, &run.q, &run.p);
        worst = worst.max((f.tension - expected).abs() / expected);
    }
    eprintln!("hanging in orbit: {expected:.6} N held over an orbit to {worst:.2e}");
    // Bound 1e-7, as for the chain: about 1e-9 of the tension per step
    // over the steps of one orbit.
    assert!(worst < 1e-7, "{worst:.2e}");
}

/// The chord angles (rad) from the lower body to the upper one: in the
/// orbit plane from the local vertical (pitch), and out of it (roll).
fn chord_angles(net: &Network, t: &Topology, q: &[Vec3]) -> (f64, f64) {
    let x = net.frame_positions(q);
    let at = |name: &str| x[net.layout().body(t.body_id(name).unwrap()).unwrap()];
    let d = at("upper") - at("lower");
    (
        libm::atan2(d.y, d.x),
        libm::atan2(d.z, (d.x * d.x + d.y * d.y).sqrt()),
    )
}

/// The angular frequency (rad/s) of a sampled oscillation about zero:
/// from its first and last upward crossings, linearly interpolated.
fn frequency(samples: &[(f64, f64)]) -> f64 {
    let crossings: Vec<f64> = samples
        .windows(2)
        .filter(|w| w[0].1 < 0.0 && w[1].1 >= 0.0)
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1))
        .collect();
    assert!(crossings.len() >= 2, "{} crossings", crossings.len());
    let periods = (crossings.len() - 1) as f64;
    2.0 * std::f64::consts::PI * periods / (crossings[crossings.len() - 1] - crossings[0])
}

#[test]
fn a_chain_in_orbit_librates_at_the_frequencies_of_hills_equations() {
    // Massive lines of 8 segments each, turned rigidly out of the
    // vertical by 2 mrad in the orbit plane and 1 mrad across it. In
    // Hill's equations, a straight chain of any masses held in tension by
    // the tidal pull 3 n^2 x has the rigid turn of its equilibrium as
    // exact modes: in the plane at theta'' = -3 n^2 theta, across it at
    // phi'' = -4 n^2 phi (the lines' transverse force is the angle times
    // the radial one). The start is the massless equilibrium, so the
    // lines' own mass and the lumping excite axial vibrations near
    // 0.1 rad/s; their damping (2e-2 s of EA) takes them out, and they do
    // not turn the chord.
    let lengths = [2000.0, 3000.0];
    let (x, w, _) = exact_equilibrium(lengths);
    let n = mean_motion();
    let chain = Chain {
        lengths,
        segments: 8,
        density: 2e-3,
        damping: 2e3,
        x,
        drift: w - n,
        pitch: 2e-3,
        roll: 1e-3,
    };
    let t = chain.topology();
    let net = Network::new(&t).expect("a chain with massive lines in orbit");
    let (q, p) = net.initial_state(&t);
    let mut run = Run::new(net, q, p, Method::Implicit, 1e-8);
    let (mut pitch, mut roll) = (Vec::new(), Vec::new());
    let dt = 5.0;
    let end = 2.5 * 2.0 * std::f64::consts::PI / (3f64.sqrt() * n);
    let mut time = 0.0;
    while time < end {
        time += dt;
        run.advance(time).expect("the run goes on");
        let (theta, phi) = chord_angles(&run.network, &t, &run.q);
        // The equilibrium turns at w - n in the reference's frame.
        pitch.push((time, theta - (w - n) * time));
        roll.push((time, phi));
    }
    let in_plane = frequency(&pitch) / n;
    let out_of_plane = frequency(&roll) / n;
    let errors = [
        (in_plane - 3f64.sqrt()).abs() / 3f64.sqrt(),
        (out_of_plane - 2.0).abs() / 2.0,
    ];
    eprintln!(
        "chain libration: in plane {in_plane:.7} n (sqrt 3: {:.2e}), out of plane \
         {out_of_plane:.7} n (2: {:.2e}); {} steps",
        errors[0],
        errors[1],
        run.stats().steps
    );
    // Bound 1e-3: Hill's equations drop terms of the order of the
    // offsets over the radius (3 km over 6829 km: 4.4e-4) next to the
    // tidal ones; the amplitudes shift the frequencies by their squares
    // (4e-6), the lines' axial vibrations by (n / 0.1 rad/s)^2 (1e-4),
    // and the crossings, interpolated over 5 s steps where the curvature
    // vanishes, are exact to 1e-6 of the period.
    assert!(errors.iter().all(|&e| e < 1e-3), "{errors:?}");
}

#[test]
fn a_rigid_body_in_orbit_pitches_at_its_gravity_gradient_frequency() {
    // A lone rigid body (principal inertias 100, 300 and 350 kg m^2 about
    // the radial, along-track and normal axes) turned 1 mrad about the
    // orbit normal: the gravity-gradient torque -3 n^2 (I_y - I_x) theta
    // makes it pitch at w^2 = 3 n^2 (I_y - I_x) / I_z (the classical
    // result for a rigid satellite in a circular orbit). A network needs a
    // line: a slack one (10 m, the ends 5 m apart along-track, where a
    // gram at rest is in relative equilibrium) to a free point, from the
    // body's centre, which carries no force.
    let n = mean_motion();
    let half = 0.5e-3f64;
    let text = format!(
        "version = 1\n[orbit]\naltitude = {ALTITUDE:e}\neccentricity = 0.0\n\
         [environment]\nj2 = 0.0\n\
         [[body]]\nname = \"sat\"\nkind = \"rigid\"\nmass = 1000.0\n\
         inertia = [100.0, 300.0, 350.0]\nposition = [0.0, 0.0, 0.0]\n\
         attitude = [{:e}, 0.0, 0.0, {:e}]\n\
         [[point]]\nname = \"gram\"\nmass = 1e-3\nposition = [0.0, 5.0, 0.0]\n\
         [[material]]\nname = \"thread\"\nea = 1.0\nlinear_density = 0.0\n\
         [[line]]\nname = \"thread\"\nmaterial = \"thread\"\na = \"sat\"\nb = \"gram\"\n\
         length = 10.0\nsegments = 1\n",
        libm::cos(half),
        libm::sin(half)
    );
    let t = topology::parse(&text, "sat.toml").expect("a valid network");
    let net = Network::new(&t).expect("a rigid body in orbit");
    let (q, p) = net.initial_state(&t);
    let k = net.rigid()[0].attitude;
    let mut run = Run::new(net, q, p, Method::Implicit, 1e-9);
    let expected = (3.0 * n * n * 200.0 / 350.0).sqrt();
    let end = 2.5 * 2.0 * std::f64::consts::PI / expected;
    let mut samples = Vec::new();
    let mut time = 0.0;
    while time < end {
        time += 10.0;
        run.advance(time).expect("the run goes on");
        let r = &run.network.rigid()[0];
        let rot = rigid_body::attitude(&r.body.reference, &run.q[k]);
        let x_axis = rot * Vec3::x();
        samples.push((time, libm::atan2(x_axis.y, x_axis.x)));
    }
    let measured = frequency(&samples);
    let error = (measured - expected).abs() / expected;
    eprintln!(
        "rigid body pitch in orbit: {:.7} n against {:.7} n ({error:.2e})",
        measured / n,
        expected / n
    );
    // Bound 1e-5: the amplitude (1 mrad) shifts the frequency by its
    // square; the crossings are interpolated over 10 s (1/430 of a
    // period) where the curvature vanishes.
    assert!(error < 1e-5, "{error:.2e}");
}
