//! `cargo bench -p tether-network --bench network_matrix`: the cost of one
//! factorisation and one solve of a network's Newton matrix, by shape,
//! printed as a table (best of several repetitions, in one run, so that
//! the ratios between rows are what to read; the machine is noisy).
//!
//! - one chain of 1000 blocks, by the network solve and by the bordered
//!   solve the Tether model uses (`BorderedLu`);
//! - three chains of 1000 blocks meeting at a junction (the star of issue
//!   25's speed target: at most 3.5x one chain);
//! - stars of three lines from 100 to 10 000 blocks in all (the slope of
//!   the cost against the size: at most 1.15);
//! - a ring of 20 junctions, and lattices of up to 400 junctions with the
//!   border dense and sparse.

// Timing code, not model code: the platform's logarithm is fine here.
#![allow(clippy::disallowed_methods)]

use std::hint::black_box;
use std::sync::Arc;
use std::time::Instant;
use tether_model::solver::{BorderedLu, BorderedMatrix, Mat3, Vec3};
use tether_network::matrix::{BorderSolve, NetworkLu, NetworkMatrix, Pattern};

#[path = "../src/matrix/shapes.rs"]
mod shapes;
use shapes::{arrow_star as star, lattice, random_block, random_matrix, ring};

/// Best time (s) of `reps` runs of `f`.
fn best(reps: usize, mut f: impl FnMut()) -> f64 {
    (0..reps)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// The factorisation and one solve, each the best of `reps` (s).
fn network_cost(pattern: Arc<Pattern>, choice: BorderSolve, reps: usize) -> (f64, f64) {
    let m = random_matrix(Arc::clone(&pattern), 1);
    let mut lu = NetworkLu::new(choice);
    lu.factor(&m).expect("nonsingular");
    let mut x = vec![Vec3::new(1.0, 2.0, 3.0); pattern.len()];
    let factor = best(reps, || lu.factor(black_box(&m)).expect("nonsingular"));
    let solve = best(reps, || lu.solve(black_box(&mut x)));
    (factor, solve)
}

fn bordered_chain_cost(n: usize, reps: usize) -> (f64, f64) {
    let mut s = 1u64;
    let mut m = BorderedMatrix::default();
    m.resize_zeroed(n, 0);
    for i in 0..n {
        *m.block_mut(i, i) = random_block(&mut s, 0.3) + Mat3::identity() * 4.0;
        if i > 0 {
            *m.block_mut(i, i - 1) = random_block(&mut s, 0.3);
            *m.block_mut(i - 1, i) = random_block(&mut s, 0.3);
        }
    }
    let mut lu = BorderedLu::default();
    lu.factor(&m).expect("nonsingular");
    let mut x = vec![Vec3::new(1.0, 2.0, 3.0); n];
    let factor = best(reps, || lu.factor(black_box(&m)).expect("nonsingular"));
    let solve = best(reps, || lu.solve(black_box(&mut x)));
    (factor, solve)
}

/// A step of the implicit integrator factors once and solves about ten
/// times (five stages, two Newton iterations each): the cost compared.
const SOLVES_PER_FACTOR: f64 = 10.0;

fn main() {
    println!(
        "{:<46} {:>6} {:>6} {:>11} {:>10} {:>12}",
        "shape", "blocks", "border", "factor", "solve", "per block*"
    );
    let row = |name: &str, p: &Arc<Pattern>, (f, s): (f64, f64)| {
        let step = f + SOLVES_PER_FACTOR * s;
        println!(
            "{:<46} {:>6} {:>6} {:>8.1} us {:>7.1} us {:>9.1} ns",
            name,
            p.len(),
            p.n_border(),
            f * 1e6,
            s * 1e6,
            step * 1e9 / p.len() as f64
        );
        step
    };
    let one = Arc::new(Pattern::new(&[1000], 0, &[], &[]).expect("a chain"));
    let t_one = row(
        "one chain of 1000",
        &one,
        network_cost(Arc::clone(&one), BorderSolve::Auto, 200),
    );
    row(
        "one chain of 1000, BorderedLu (Tether's)",
        &one,
        bordered_chain_cost(1000, 200),
    );
    let three = star(3, 1000);
    let t_three = row(
        "three chains of 1000 at a junction",
        &three,
        network_cost(Arc::clone(&three), BorderSolve::Auto, 100),
    );
    println!("  three chains / one chain: {:.2}", t_three / t_one);
    let mut sizes = Vec::new();
    for total in [100, 300, 1000, 3000, 10_000] {
        let p = star(3, total / 3);
        let name = format!("star of 3 lines, {total} blocks");
        let t = row(
            &name,
            &p,
            network_cost(Arc::clone(&p), BorderSolve::Auto, 50),
        );
        sizes.push((p.len() as f64, t));
    }
    let (first, last) = (sizes[0], sizes[sizes.len() - 1]);
    let slope = (last.1 / first.1).ln() / (last.0 / first.0).ln();
    println!("  slope of cost against blocks, 100 to 10 000: {slope:.3}");
    let r = ring(20, 50);
    row(
        "ring of 20 junctions, chains of 50",
        &r,
        network_cost(Arc::clone(&r), BorderSolve::Auto, 50),
    );
    for k in [4, 5, 6, 7, 8, 10, 15, 20] {
        let p = lattice(k, 10);
        for choice in [BorderSolve::Dense, BorderSolve::Sparse] {
            if choice == BorderSolve::Dense && k > 15 {
                continue;
            }
            let name = format!("lattice {k}x{k} junctions, chains of 10, {choice:?}");
            row(&name, &p, network_cost(Arc::clone(&p), choice, 5));
        }
    }
    println!("* per block: (factor + {SOLVES_PER_FACTOR} solves) / blocks");
}
