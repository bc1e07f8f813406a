//! Rigid bodies in a network: the Jacobian of their forces and torques
//! against central differences, the small rotations of a body held in
//! pretension by two lines (closed form), and the invariants of a free
//! spinning hub with spokes.

use super::*;
use tether_model::solver::Method;

/// Inertia of the test bodies (kg m^2), principal, body axes.
const INERTIA: [f64; 3] = [10.0, 20.0, 30.0];

/// A 100 kg rigid body at the origin, attitude `attitude` (a unit
/// quaternion `[w, x, y, z]`), held by two lines from attachments at
/// `offsets` (body axes) to fixed points at `anchors`; lines of EA 1e5 N,
/// unstretched 10 m, `segments` each of `density` kg/m and `damping` N s;
/// turning at `spin` (rad/s, body axes). Free space.
fn held_body(
    attitude: [f64; 4],
    offsets: [Vec3; 2],
    anchors: [Vec3; 2],
    segments: usize,
    density: f64,
    spin: Vec3,
) -> Topology {
    let [w, x, y, z] = attitude;
    let mut text = format!(
        "version = 1\n[environment]\ngravity = \"uniform\"\ng = 0.0\n\
         [[material]]\nname = \"line\"\nea = 1e5\ndamping = 0.0\nlinear_density = {density:e}\n\
         [[body]]\nname = \"body\"\nkind = \"rigid\"\nmass = 100.0\n\
         inertia = [{:e}, {:e}, {:e}]\nposition = [0.0, 0.0, 0.0]\n\
         attitude = [{w:e}, {x:e}, {y:e}, {z:e}]\nangular_velocity = [{:e}, {:e}, {:e}]\n",
        INERTIA[0], INERTIA[1], INERTIA[2], spin.x, spin.y, spin.z
    );
    for (i, d) in offsets.iter().enumerate() {
        text += &format!(
            "[[body.attachment]]\nname = \"a{i}\"\noffset = [{:e}, {:e}, {:e}]\n",
            d.x, d.y, d.z
        );
    }
    for (i, p) in anchors.iter().enumerate() {
        text += &format!(
            "[[point]]\nname = \"p{i}\"\nkind = \"fixed\"\nposition = [{:e}, {:e}, {:e}]\n\
             [[line]]\nname = \"l{i}\"\nmaterial = \"line\"\na = \"body.a{i}\"\nb = \"p{i}\"\n\
             length = 10.0\nsegments = {segments}\n",
            p.x, p.y, p.z
        );
    }
    topology::parse(&text, "held_body.toml").expect("a valid network")
}

/// The largest difference between `jac` and central differences of the
/// accelerations of `net` at `(q, p)` with respect to `q` (or `p`), and
/// the largest entry of `jac`.
fn against_differences(
    net: &Network,
    q: &[Vec3],
    p: &[Vec3],
    wrt_q: bool,
    jac: &NetworkMatrix,
) -> (f64, f64) {
    let n = q.len();
    let h = 1e-6;
    let (mut ap, mut am) = (vec![Vec3::zeros(); n], vec![Vec3::zeros(); n]);
    let (mut unit, mut column) = (vec![Vec3::zeros(); n], vec![Vec3::zeros(); n]);
    let (mut worst, mut largest): (f64, f64) = (0.0, 0.0);
    for col in 0..3 * n {
        let (b, c) = (col / 3, col % 3);
        let (mut qq, mut pp) = (q.to_vec(), p.to_vec());
        let x = if wrt_q { &mut qq } else { &mut pp };
        x[b][c] += h;
        net.acceleration(0.0, &qq, &pp, &mut ap);
        let x = if wrt_q { &mut qq } else { &mut pp };
        x[b][c] -= 2.0 * h;
        net.acceleration(0.0, &qq, &pp, &mut am);
        unit.iter_mut().for_each(|u| *u = Vec3::zeros());
        unit[b][c] = 1.0;
        jac.mul_vec(&unit, &mut column);
        for i in 0..n {
            let fd = (ap[i] - am[i]) / (2.0 * h);
            worst = worst.max((fd - column[i]).amax());
            largest = largest.max(column[i].amax());
        }
    }
    (worst, largest)
}

/// A body turned by 0.4 rad about (1, 1, 1), its attachments 1 m out
/// along the frame's +x and -x, held by lines of 3 massive segments
/// (0.5 kg/m) to fixed points 10.1 m beyond them: in pretension, with no
/// net force or torque.
fn balanced(damping: f64) -> (Network, Vec<Vec3>, Vec<Vec3>) {
    let axis = Vec3::new(1.0, 1.0, 1.0).normalize();
    let turn = nalgebra::UnitQuaternion::from_scaled_axis(axis * 0.4);
    let rt = turn.to_rotation_matrix().into_inner().transpose();
    let offsets = [rt * Vec3::x(), rt * -Vec3::x()];
    let anchors = [Vec3::new(11.1, 0.0, 0.0), Vec3::new(-11.1, 0.0, 0.0)];
    let qt = turn.quaternion();
    let t = held_body(
        [qt.w, qt.i, qt.j, qt.k],
        offsets,
        anchors,
        3,
        0.5,
        Vec3::zeros(),
    );
    let mut net = Network::new(&t).expect("a held rigid body");
    for s in &mut net.segments {
        s.material.damping = damping;
    }
    let (q, p) = net.initial_state(&t);
    (net, q, p)
}

#[test]
fn a_rigid_bodys_jacobian_matches_central_differences() {
    // At a state with no net torque the model's Jacobian leaves nothing
    // out (the terms it drops are the rotation vector's kinematics times
    // the angular acceleration or the body's rate): da/dq undamped and at
    // rest, da/dp damped, with the lines' nodes moving.
    let (net, q, p) = balanced(0.0);
    let (mut jq, mut unused) = (NetworkMatrix::default(), NetworkMatrix::default());
    net.jacobian(0.0, &q, &p, &mut jq, &mut unused);
    let (worst_q, largest_q) = against_differences(&net, &q, &p, true, &jq);
    let (damped, q, mut p) = balanced(300.0);
    for (b, v) in p.iter_mut().enumerate() {
        if damped.masses()[b] > 0.0 && b != damped.rigid()[0].block {
            *v = Vec3::new(0.3, -0.2, 0.1) * b as f64;
        }
    }
    let mut jp = NetworkMatrix::default();
    damped.jacobian(0.0, &q, &p, &mut unused, &mut jp);
    let (worst_p, largest_p) = against_differences(&damped, &q, &p, false, &jp);
    eprintln!(
        "rigid body Jacobian against central differences: da/dq {worst_q:.2e} of \
         {largest_q:.2e}, da/dp {worst_p:.2e} of {largest_p:.2e}"
    );
    // Bound 1e-6 of the largest entry: the differences' truncation,
    // h^2 |a'''| / 6 at h = 1e-6, and their round-off, eps |a| / h with
    // accelerations near 1e3 m/s^2, are each below 1e-7 of it.
    assert!(worst_q < 1e-6 * largest_q, "{worst_q:.2e}");
    assert!(worst_p < 1e-6 * largest_p, "{worst_p:.2e}");
}

#[test]
fn a_body_held_in_pretension_turns_at_its_closed_form_frequencies() {
    // Attachments d = 1 m out along +-x, massless lines of EA 1e5 N and
    // L = 10 m to fixed points l = 10.1 m beyond: pretension T0 = EA (l -
    // L) / L = 1000 N. Turned by a small angle theta about z (or y), each
    // attachment moves across its line by theta d; the line's force turns
    // by theta d / l and its lever grows by theta d, so the torque is
    // -2 T0 d (1 + d / l) theta, and the body turns at w^2 = 2 T0 d (1 + d
    // / l) / I about each axis across the lines. The centre stays put by
    // symmetry.
    let (d, l, t0) = (1.0, 10.1, 1000.0);
    let offsets = [Vec3::new(d, 0.0, 0.0), Vec3::new(-d, 0.0, 0.0)];
    let anchors = [Vec3::new(d + l, 0.0, 0.0), Vec3::new(-d - l, 0.0, 0.0)];
    let spin = Vec3::new(0.0, 0.001, 0.001);
    let t = held_body([1.0, 0.0, 0.0, 0.0], offsets, anchors, 1, 0.0, spin);
    let net = Network::new(&t).expect("a held rigid body");
    let (q, p) = net.initial_state(&t);
    let k = net.rigid()[0].attitude;
    let mut run = Run::new(net, q, p, Method::Implicit, 1e-10);
    let (mut about_y, mut about_z) = (Vec::new(), Vec::new());
    let dt = 0.005;
    for i in 1..=2000 {
        let time = dt * i as f64;
        run.advance(time).expect("the run goes on");
        about_y.push((time, run.q[k].y));
        about_z.push((time, run.q[k].z));
    }
    let frequency = |samples: &[(f64, f64)]| {
        let crossings: Vec<f64> = samples
            .windows(2)
            .filter(|w| w[0].1 > 0.0 && w[1].1 <= 0.0)
            .map(|w| w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1))
            .collect();
        let periods = (crossings.len() - 1) as f64;
        2.0 * std::f64::consts::PI * periods / (crossings[crossings.len() - 1] - crossings[0])
    };
    let expected = |inertia: f64| (2.0 * t0 * d * (1.0 + d / l) / inertia).sqrt();
    let errors = [
        (frequency(&about_y) - expected(INERTIA[1])).abs() / expected(INERTIA[1]),
        (frequency(&about_z) - expected(INERTIA[2])).abs() / expected(INERTIA[2]),
    ];
    eprintln!(
        "held body: about y {:.7} rad/s against {:.7}, about z {:.7} against {:.7} \
         ({:.2e}, {:.2e})",
        frequency(&about_y),
        expected(INERTIA[1]),
        frequency(&about_z),
        expected(INERTIA[2]),
        errors[0],
        errors[1]
    );
    // Bound 1e-6: turned by theta, each line stretches by about (d/2)(1 +
    // d/l) theta^2, which raises the pretension by EA/L times that: at the
    // amplitudes here (1e-4 rad) 5.5e-5 N, 5.5e-8 of T0, and the
    // frequencies by as much (measured: 6e-8; ten times the amplitude gives
    // 5e-6, the square law). The crossings are interpolated over 5 ms
    // (1/140 of a period) where the curvature vanishes, and the
    // integrator's phase error at 1e-10 over 10 s is far below.
    assert!(errors.iter().all(|&e| e < 1e-6), "{errors:?}");
}

#[test]
fn a_free_spinning_hub_conserves_momentum_angular_momentum_and_energy() {
    // A rigid hub with two massive spokes (4 segments each, 0.5 kg/m) to
    // 10 kg tips, spinning and breathing in free space, undamped.
    let rot = nalgebra::UnitQuaternion::from_scaled_axis(Vec3::new(0.3, 0.5, 0.2));
    let qt = rot.quaternion();
    let mut text = format!(
        "version = 1\n[environment]\ngravity = \"uniform\"\ng = 0.0\n\
         [[material]]\nname = \"spoke\"\nea = 1e5\ndamping = 0.0\nlinear_density = 0.5\n\
         [[body]]\nname = \"hub\"\nkind = \"rigid\"\nmass = 200.0\ninertia = [40.0, 60.0, 80.0]\n\
         position = [0.0, 0.0, 0.0]\nattitude = [{:e}, {:e}, {:e}, {:e}]\n\
         angular_velocity = [0.05, -0.1, 0.8]\n",
        qt.w, qt.i, qt.j, qt.k
    );
    for (i, d) in [Vec3::new(1.0, 0.2, 0.0), Vec3::new(-1.0, 0.0, 0.3)]
        .iter()
        .enumerate()
    {
        text += &format!(
            "[[body.attachment]]\nname = \"a{i}\"\noffset = [{:e}, {:e}, {:e}]\n",
            d.x, d.y, d.z
        );
        let x = rot * (d * 11.0);
        let v = rot * (Vec3::new(0.0, 0.0, 0.8).cross(&(d * 11.0)) + d * 0.5);
        text += &format!(
            "[[point]]\nname = \"tip{i}\"\nmass = 10.0\nposition = [{:e}, {:e}, {:e}]\n\
             velocity = [{:e}, {:e}, {:e}]\n\
             [[line]]\nname = \"s{i}\"\nmaterial = \"spoke\"\na = \"hub.a{i}\"\nb = \"tip{i}\"\n\
             length = 10.0\nsegments = 4\n",
            x.x, x.y, x.z, v.x, v.y, v.z
        );
    }
    let t = topology::parse(&text, "hub.toml").expect("a valid network");
    let net = Network::new(&t).expect("a rigid hub in free space");
    let (q, p) = net.initial_state(&t);
    let invariants = |net: &Network, q: &[Vec3], p: &[Vec3]| {
        let m = net.masses();
        let momentum: Vec3 = m.iter().zip(p).map(|(m, v)| v * *m).sum();
        let r = &net.rigid()[0];
        let kin = r.kinematics(q, p, &Vec3::zeros());
        let spin = kin.rot * (r.body.inertia * kin.omega);
        let orbital: Vec3 = m
            .iter()
            .zip(q)
            .zip(p)
            .map(|((m, x), v)| x.cross(&(v * *m)))
            .sum();
        let energy = net.kinetic_energy(q, p) + net.potential_energy(q, p);
        (momentum, orbital + spin, energy)
    };
    let (p0, l0, e0) = invariants(&net, &q, &p);
    let rtol = 1e-9;
    let mut run = Run::new(net, q, p, Method::Implicit, rtol);
    run.advance(10.0).expect("the run goes on");
    let (p1, l1, e1) = invariants(&run.network, &run.q, &run.p);
    let steps = run.stats().steps;
    let (dp, dl, de) = (
        (p1 - p0).norm(),
        (l1 - l0).norm() / l0.norm(),
        (e1 - e0).abs() / e0,
    );
    eprintln!(
        "free rigid hub over 10 s, {steps} steps: momentum {dp:.2e} kg m/s, angular \
         momentum {dl:.2e}, energy {de:.2e} (relative)"
    );
    // Momentum is linear in the state: round-off only (the momentum scale
    // is 20 kg x 9 m/s; 1e-6 kg m/s is 5e-9 of it). Angular momentum and
    // energy are quadratic: held to the local error per step, at most
    // steps x rtol without cancellation.
    assert!(dp < 1e-6, "{dp:.2e}");
    let bound = steps as f64 * rtol;
    assert!(dl < bound && de < bound, "bound {bound:.2e}");
}
