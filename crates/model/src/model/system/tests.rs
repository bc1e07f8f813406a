//! The system's own checks: its Newton Jacobian against central finite
//! differences of its accelerations, and the momentum and angular momentum
//! its internal forces conserve.

use super::*;
use crate::model::Params;

/// A free chain of `n` segments of 10 m in zero gravity (no frame, no
/// environment force): bodies of 100 kg and 5 kg at the ends, damped.
fn free_chain(n: usize) -> TetherSystem {
    TetherSystem {
        gravity: Gravity::Uniform { g: 0.0 },
        material: Material {
            ea: 1e5,
            damping: 200.0,
            kappa: 0.0,
        },
        density: 0.01,
        ends: Ends::new(EndBody::point(100.0), EndBody::point(5.0)),
        seg_len: vec![10.0; n],
        trajectory: Trajectory::new(Reference::Fixed),
        a_prescribed: false,
        t_ref: 0.0,
        reel_rate: 0.0,
        environment: crate::model::init::environment(&Params::default().physics, 0.0),
        broken_segment: None,
        tension_reel: None,
    }
}

/// A stretched, bent and moving state of `sys` (every segment taut: 1% to
/// 3% strain), deterministic.
fn bent_state(sys: &TetherSystem) -> (Vec<Vec3>, Vec<Vec3>) {
    let blocks = sys.segments() + 2 + sys.extras().count;
    let mut q = vec![Vec3::zeros(); blocks];
    let mut p = vec![Vec3::zeros(); blocks];
    for s in 0..sys.segments() {
        let angle = 0.3 * libm::sin(s as f64);
        let stretch = 1.01 + 0.01 * (s % 3) as f64;
        let d = Vec3::new(libm::cos(angle), libm::sin(angle), 0.1 * angle) * (10.0 * stretch);
        q[s + 2] = q[s + 1] + d;
    }
    for (i, v) in p.iter_mut().enumerate().skip(1) {
        let x = i as f64;
        *v = Vec3::new(0.01 * libm::cos(x), -0.02 * libm::sin(x), 0.005 * x);
    }
    (q, p)
}

/// Central differences of the accelerations along one coordinate of `q`
/// (`of_q`) or `p`: the column `(block c, component k)` of `da/dq` or
/// `da/dp`.
fn fd_column(
    sys: &TetherSystem,
    (q, p): (&[Vec3], &[Vec3]),
    (c, k): (usize, usize),
    of_q: bool,
    h: f64,
) -> Vec<Vec3> {
    let eval = |sign: f64| {
        let (mut q, mut p) = (q.to_vec(), p.to_vec());
        let x = if of_q { &mut q[c][k] } else { &mut p[c][k] };
        *x += sign * h;
        let mut a = vec![Vec3::zeros(); q.len()];
        sys.acceleration(0.0, &q, &p, &mut a);
        a
    };
    let (plus, minus) = (eval(1.0), eval(-1.0));
    plus.iter()
        .zip(&minus)
        .map(|(a, b)| (a - b) / (2.0 * h))
        .collect()
}

/// The largest difference between the Newton Jacobian and central
/// differences over the node blocks `1..`, relative to the largest entry.
fn jacobian_error(sys: &TetherSystem, q: &[Vec3], p: &[Vec3], h: f64) -> [f64; 2] {
    let (mut dq, mut dp) = (BorderedMatrix::default(), BorderedMatrix::default());
    sys.jacobian(0.0, q, p, &mut dq, &mut dp);
    let n = q.len();
    let mut errors = [0.0; 2];
    for (m, of_q, e) in [(&dq, true, 0), (&dp, false, 1)] {
        let (mut worst, mut largest) = (0.0f64, 0.0f64);
        for c in 1..n {
            for k in 0..3 {
                let col = fd_column(sys, (q, p), (c, k), of_q, h);
                for (r, fd) in col.iter().enumerate().skip(1) {
                    let exact = if r.abs_diff(c) <= 1 {
                        m.block(r, c).column(k).into_owned()
                    } else {
                        Vec3::zeros()
                    };
                    worst = worst.max((exact - fd).amax());
                    largest = largest.max(exact.amax());
                }
            }
        }
        errors[e] = worst / largest;
    }
    errors
}

#[test]
fn the_newton_jacobian_matches_central_differences() {
    // Central differences err by about h^2 |d3a/dq3| (truncation) and
    // eps |a| / h (round-off); at h = 1e-4 m (1e-5 of a segment) both are
    // below 1e-9 of the largest entry (measured at h from 1e-2 to 1e-6), so
    // 1e-7 catches any missing or wrong term. One term is left out on
    // purpose (a simplified Newton iteration only converges more slowly):
    // the turning of the damping tension's direction with q,
    // c u (d_dot^T (I - u u^T)) / (l |d|), about c |d_dot| / (EA |d|), 1e-5
    // of the axial stiffness here. So da/dq is checked on an undamped chain,
    // da/dp on the damped one, and the left-out part against its estimate.
    let damped = free_chain(6);
    let mut undamped = damped.clone();
    undamped.material.damping = 0.0;
    let (q, p) = bent_state(&damped);
    let [left_out, dp] = jacobian_error(&damped, &q, &p, 1e-4);
    let [dq, _] = jacobian_error(&undamped, &q, &p, 1e-4);
    println!(
        "free chain, 6 segments: Jacobian against central differences: da/dq {dq:.2e}, \
         da/dp {dp:.2e} of the largest entry (da/dq with damping {left_out:.2e}: \
         the damping's geometric term, left out)"
    );
    assert!(dq < 1e-7 && dp < 1e-7, "da/dq {dq:e}, da/dp {dp:e}");
    assert!(left_out < 1e-4, "{left_out:e}");
}

#[test]
fn internal_forces_conserve_momentum_and_angular_momentum() {
    // No gravity, no environment, a fixed reference: the tensions are the
    // only forces, equal and opposite along each segment, so the
    // accelerations weighted by the node masses sum to zero, and so do
    // their moments. Bound: round-off of the sum of |m a| terms.
    let sys = free_chain(8);
    let (q, p) = bent_state(&sys);
    let mut a = vec![Vec3::zeros(); q.len()];
    sys.acceleration(0.0, &q, &p, &mut a);
    let mut m = vec![0.0; q.len()];
    sys.node_masses(0.0, &q, &p, &mut m);
    let force: Vec3 = (1..q.len()).map(|i| a[i] * m[i]).sum();
    let torque: Vec3 = (1..q.len()).map(|i| q[i].cross(&(a[i] * m[i]))).sum();
    let scale: f64 = (1..q.len()).map(|i| (a[i] * m[i]).norm()).sum();
    let arm: f64 = q.iter().map(|x| x.norm()).fold(0.0, f64::max);
    println!(
        "sum m a = {:.2e} N, sum q x m a = {:.2e} N m, of {scale:.2e} N",
        force.norm(),
        torque.norm()
    );
    assert!(force.norm() < 1e-12 * scale, "{force:?}");
    assert!(torque.norm() < 1e-12 * scale * arm, "{torque:?}");
}
