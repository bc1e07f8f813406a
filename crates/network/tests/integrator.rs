//! The implicit integrator (tether-model's SDIRK4) on a network's Newton
//! matrix. A chain stepped with the network matrix repeats the bordered
//! matrix's numbers to the bit (the same block Thomas); a star of springs
//! stepped with its junction in the border agrees with the same star
//! written as one bordered chain, conserves its momentum, and agrees with
//! the explicit Dormand-Prince integrator.

use std::sync::Arc;
use tether_model::solver::dopri5::Dopri5;
use tether_model::solver::sdirk4::Sdirk4;
use tether_model::solver::{
    Attempt, BorderedMatrix, Mat3, NewtonMatrix, OneStepMethod, SecondOrderSystem, SolverStats,
    Step, Vec3,
};
use tether_network::matrix::{NetworkMatrix, Pattern};

/// Writing Jacobian blocks into either matrix type.
trait Blocks: NewtonMatrix {
    /// Zero, with the structure of `template`.
    fn zeroed_like(&mut self, template: &Self);
    fn add(&mut self, r: usize, c: usize, m: Mat3);
}

impl Blocks for BorderedMatrix {
    fn zeroed_like(&mut self, template: &Self) {
        self.resize_zeroed(template.n_chain(), template.n_extra());
    }
    fn add(&mut self, r: usize, c: usize, m: Mat3) {
        *self.block_mut(r, c) += m;
    }
}

impl Blocks for NetworkMatrix {
    fn zeroed_like(&mut self, template: &Self) {
        *self = NetworkMatrix::zeros(Arc::clone(template.pattern()));
    }
    fn add(&mut self, r: usize, c: usize, m: Mat3) {
        *self.block_mut(r, c) += m;
    }
}

/// Point masses (kg) joined by linear springs of zero rest length
/// (stiffness `k` N/m, damping `c` N s/m) between blocks `(i, j)`; no
/// other force. Linear: the Jacobian is exact and constant.
struct Springs<M> {
    masses: Vec<f64>,
    springs: Vec<(usize, usize)>,
    k: f64,
    c: f64,
    /// The structure of the Jacobian.
    template: M,
}

impl<M: Blocks> SecondOrderSystem for Springs<M> {
    type Matrix = M;

    fn acceleration(&self, _t: f64, q: &[Vec3], p: &[Vec3], a: &mut [Vec3]) {
        a.iter_mut().for_each(|x| *x = Vec3::zeros());
        for &(i, j) in &self.springs {
            let f = (q[j] - q[i]) * self.k + (p[j] - p[i]) * self.c;
            a[i] += f / self.masses[i];
            a[j] -= f / self.masses[j];
        }
    }

    fn jacobian(&self, _t: f64, _q: &[Vec3], _p: &[Vec3], dq: &mut M, dp: &mut M) {
        dq.zeroed_like(&self.template);
        dp.zeroed_like(&self.template);
        let id = Mat3::identity();
        for &(i, j) in &self.springs {
            for (m, s) in [(&mut *dq, self.k), (&mut *dp, self.c)] {
                let (mi, mj) = (self.masses[i], self.masses[j]);
                m.add(i, i, -id * (s / mi));
                m.add(i, j, id * (s / mi));
                m.add(j, j, -id * (s / mj));
                m.add(j, i, id * (s / mj));
            }
        }
    }

    fn error_weights(&self, q: &[Vec3], _p: &[Vec3], _rtol: f64, w: &mut Vec<f64>) {
        w.clear();
        w.resize(q.len(), 1.0);
    }

    /// RMS of every component (absolute: m and m/s).
    fn weighted_norm(&self, _w: &[f64], eq: &[Vec3], ep: &[Vec3]) -> f64 {
        let sum: f64 = eq.iter().chain(ep).map(|v| v.norm_squared()).sum();
        (sum / (6 * eq.len()) as f64).sqrt()
    }
}

/// `steps` fixed steps of `h` (s) by `method`; every one must be accepted.
fn run<M: Blocks>(
    method: &mut impl OneStepMethod<M>,
    sys: &Springs<M>,
    q: &mut [Vec3],
    p: &mut [Vec3],
    h: f64,
    steps: usize,
) {
    let mut stats = SolverStats::default();
    for n in 0..steps {
        let step = Step {
            t: n as f64 * h,
            h,
            rtol: 1e-3,
        };
        let outcome = method.attempt(sys, step, q, p, &mut stats);
        assert!(
            matches!(outcome, Attempt::Accepted { .. }),
            "step {n}: {outcome:?}"
        );
    }
}

/// A reproducible start: block `i` displaced and moving off its rest.
fn start(n: usize) -> (Vec<Vec3>, Vec<Vec3>) {
    let q = (0..n)
        .map(|i| {
            let x = i as f64;
            Vec3::new(x, 0.3 * libm::sin(x), 0.1 * libm::cos(2.0 * x))
        })
        .collect();
    let p = (0..n)
        .map(|i| Vec3::new(0.0, 0.05 * libm::cos(i as f64), 0.02))
        .collect();
    (q, p)
}

#[test]
fn a_chain_steps_to_the_bit_as_the_bordered_chain() {
    let n = 30;
    let masses: Vec<f64> = (0..n).map(|i| 1.0 + 0.1 * i as f64).collect();
    let springs: Vec<(usize, usize)> = (0..n - 1).map(|i| (i, i + 1)).collect();
    let mut bordered = BorderedMatrix::default();
    bordered.resize_zeroed(n, 0);
    let pattern = Arc::new(Pattern::new(&[n], 0, &[], &[]).unwrap());
    let (k, c) = (400.0, 0.5);
    let chain_b = Springs {
        masses: masses.clone(),
        springs: springs.clone(),
        k,
        c,
        template: bordered,
    };
    let chain_n = Springs {
        masses,
        springs,
        k,
        c,
        template: NetworkMatrix::zeros(pattern),
    };
    let (mut qb, mut pb) = start(n);
    let (mut qn, mut pn) = (qb.clone(), pb.clone());
    run(
        &mut Sdirk4::<BorderedMatrix>::default(),
        &chain_b,
        &mut qb,
        &mut pb,
        0.01,
        300,
    );
    run(
        &mut Sdirk4::<NetworkMatrix>::default(),
        &chain_n,
        &mut qn,
        &mut pn,
        0.01,
        300,
    );
    let bits = |v: &[Vec3]| -> Vec<u64> {
        v.iter()
            .flat_map(|x| x.iter().map(|c| c.to_bits()))
            .collect()
    };
    assert_eq!(bits(&qb), bits(&qn));
    assert_eq!(bits(&pb), bits(&pn));
}

/// Three lines of `len` masses from a hub of mass 5 kg: in the network
/// layout the lines are arrow chains (ordered from their free end to the
/// hub) and the hub is the border; as a bordered matrix the three lines
/// are one chain without coupling between them, the hub its extra block.
fn star<M>(len: usize, template: M) -> Springs<M> {
    let lines = 3;
    let hub = lines * len;
    let mut masses = vec![0.0; hub + 1];
    let mut springs = Vec::new();
    for l in 0..lines {
        for j in 0..len {
            masses[l * len + j] = 0.5 + 0.05 * (l + j) as f64;
            if j + 1 < len {
                springs.push((l * len + j, l * len + j + 1));
            }
        }
        springs.push((l * len + len - 1, hub));
    }
    masses[hub] = 5.0;
    Springs {
        masses,
        springs,
        k: 900.0,
        c: 0.0,
        template,
    }
}

fn star_network(len: usize) -> Springs<NetworkMatrix> {
    let links: Vec<(usize, usize)> = (0..3).map(|l| (l * len + len - 1, 0)).collect();
    let pattern = Arc::new(Pattern::new(&[len; 3], 1, &links, &[]).unwrap());
    assert!((0..3).all(|c| pattern.is_arrow(c)));
    star(len, NetworkMatrix::zeros(pattern))
}

fn star_bordered(len: usize) -> Springs<BorderedMatrix> {
    let mut m = BorderedMatrix::default();
    m.resize_zeroed(3 * len, 1);
    star(len, m)
}

fn momentum<M>(sys: &Springs<M>, p: &[Vec3]) -> Vec3 {
    sys.masses.iter().zip(p).map(|(m, v)| v * *m).sum()
}

#[test]
fn a_star_steps_as_the_same_star_in_one_bordered_chain() {
    let len = 20;
    let (net, bor) = (star_network(len), star_bordered(len));
    let (mut qn, mut pn) = start(3 * len + 1);
    let (mut qb, mut pb) = (qn.clone(), pn.clone());
    run(
        &mut Sdirk4::<NetworkMatrix>::default(),
        &net,
        &mut qn,
        &mut pn,
        0.005,
        400,
    );
    run(
        &mut Sdirk4::<BorderedMatrix>::default(),
        &bor,
        &mut qb,
        &mut pb,
        0.005,
        400,
    );
    // Bound 1e-12 relative to the largest coordinate: the two differ only
    // in how the Schur complement on the hub is formed and solved, a
    // round-off difference, propagated over 400 steps of a neutrally
    // stable (undamped) system.
    let scale = qb.iter().map(|x| x.amax()).fold(0.0, f64::max);
    let dq = qn
        .iter()
        .zip(&qb)
        .map(|(a, b)| (a - b).amax())
        .fold(0.0, f64::max);
    let dp = pn
        .iter()
        .zip(&pb)
        .map(|(a, b)| (a - b).amax())
        .fold(0.0, f64::max);
    eprintln!("network against bordered: dq {dq:.2e}, dp {dp:.2e} of {scale:.2e}");
    assert!(
        dq < 1e-12 * scale && dp < 1e-12 * scale,
        "dq {dq:.2e}, dp {dp:.2e}"
    );
}

#[test]
fn a_free_star_conserves_momentum_and_follows_the_explicit_integrator() {
    let len = 20;
    let net = star_network(len);
    let (q0, p0) = start(3 * len + 1);
    let (mut q, mut p) = (q0.clone(), p0.clone());
    let p_start = momentum(&net, &p);
    // 2 s: the fastest mode of these springs is about 2 sqrt(k / m_min) =
    // 85 rad/s, so h = 1e-3 s keeps h w below 0.09 for both methods.
    run(
        &mut Sdirk4::<NetworkMatrix>::default(),
        &net,
        &mut q,
        &mut p,
        1e-3,
        2000,
    );
    // Internal forces only: every Runge-Kutta method keeps the linear
    // invariant (total momentum) but for round-off. Each force `f` enters
    // two accelerations as `f / m`, which give back `f` to a relative
    // epsilon when multiplied by the mass; a step adds its five stages'
    // accelerations with weights of absolute sum 17 (SDIRK4's `b`). The
    // bound is that round-off summed without cancellation: steps x h x 17
    // x epsilon x the sum of the spring forces (their largest, taken at
    // the start, where the springs are stretched most: zero rest length).
    let force_sum: f64 = net
        .springs
        .iter()
        .map(|&(i, j)| net.k * (q0[j] - q0[i]).norm())
        .sum();
    let bound = 2000.0 * 1e-3 * 17.0 * f64::EPSILON * force_sum;
    let drift = (momentum(&net, &p) - p_start).norm();
    eprintln!("momentum drift {drift:.2e}, bound {bound:.2e}");
    assert!(
        drift < bound,
        "momentum drift {drift:.2e}, bound {bound:.2e}"
    );
    let (mut qe, mut pe) = (q0, p0);
    run(&mut Dopri5::default(), &net, &mut qe, &mut pe, 1e-3, 2000);
    // Bound 1e-6 of the star's size: SDIRK4's local error is of order
    // (h w)^5 / 5! for the fastest mode, about 5e-8 per step relative,
    // accumulated over 2000 steps as a phase error of about 1e-5 at worst
    // for that mode, whose amplitude here is a few per cent of the size;
    // Dormand-Prince's is smaller still.
    let size = qe.iter().map(|x| x.amax()).fold(0.0, f64::max);
    let dq = q
        .iter()
        .zip(&qe)
        .map(|(a, b)| (a - b).amax())
        .fold(0.0, f64::max);
    eprintln!("SDIRK4 against Dormand-Prince: {dq:.2e} of {size:.2e}");
    assert!(
        dq < 1e-6 * size,
        "SDIRK4 against Dormand-Prince: {dq:.2e} of {size:.2e}"
    );
}
