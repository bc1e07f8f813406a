//! `cargo bench`: the cost of the model's inner loop, without FMI or Python.
//!
//! - `orbit/<N>`: one orbit of the default scenario (docs/interface.md defaults,
//!   10 s communication steps) with `N` segments, the whole `Simulation`
//!   (implicit SDIRK4).
//! - `rhs/<N>`: one evaluation of the accelerations.
//! - `newton/<N>`: one Jacobian, Newton-matrix factorisation and solve.
//! - `modes/<N>`: one linear analysis (`analysis.modes`): the state matrix
//!   and the lowest modes with their classes (dense up to 25 segments,
//!   Krylov-Schur on O(N) operators above).
//!
//! The per-segment cost of `rhs` and `newton` should be flat in `N` (O(N)
//! work); BENCHMARKS.md keeps the latest numbers.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;
use tether_fmu::model::params::Params;
use tether_fmu::model::Simulation;
use tether_fmu::solver::{BorderedLu, BorderedMatrix, Vec3};

fn simulation(segments: i32) -> Simulation {
    let mut params = Params::default();
    params.physics.tether.segments = segments;
    Simulation::new(&params, 0.0, 0.0, params.solver.rel_tol).expect("valid defaults")
}

fn one_orbit(segments: i32) -> f64 {
    let mut sim = simulation(segments);
    let mut t: f64 = 0.0;
    while t < 5431.0 {
        t = (t + 10.0).min(5431.0);
        sim.advance(t).expect("the default scenario integrates");
    }
    sim.outputs().ends[tether_fmu::model::End::B].tension
}

fn orbit(c: &mut Criterion) {
    let mut g = c.benchmark_group("orbit");
    g.sample_size(10);
    for n in [20, 200, 1000] {
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter(|| black_box(one_orbit(n)))
        });
    }
    g.finish();
}

fn rhs_and_newton(c: &mut Criterion) {
    let mut g = c.benchmark_group("rhs");
    for n in [20, 1000, 10000] {
        let sim = simulation(n);
        let mut a = vec![Vec3::zeros(); sim.q.len()];
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| {
                sim.system
                    .acceleration(0.0, &sim.q, &sim.p, black_box(&mut a))
            })
        });
    }
    g.finish();
    let mut g = c.benchmark_group("newton");
    for n in [20, 1000, 10000] {
        let sim = simulation(n);
        let (mut dq, mut dp, mut m) = Default::default();
        let mut lu = BorderedLu::default();
        let mut rhs = vec![Vec3::new(1.0, 2.0, 3.0); sim.q.len()];
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| {
                sim.system.jacobian(0.0, &sim.q, &sim.p, &mut dq, &mut dp);
                let hg = 2.5;
                BorderedMatrix::set_identity_minus(&mut m, hg, &dp, hg * hg, &dq);
                lu.factor(&m).expect("nonsingular");
                lu.solve(black_box(&mut rhs));
            })
        });
    }
    g.finish();
}

fn modes(c: &mut Criterion) {
    let mut g = c.benchmark_group("modes");
    g.sample_size(10);
    for n in [20, 100, 200, 1000, 10000] {
        let sim = simulation(n);
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| black_box(tether_fmu::analysis::modes_outputs(&sim).expect("analysable")))
        });
    }
    g.finish();
}

criterion_group!(benches, orbit, rhs_and_newton, modes);
criterion_main!(benches);
