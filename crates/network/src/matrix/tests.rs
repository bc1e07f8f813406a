//! The network solve against a dense LU of the same matrix, built
//! independently from `mul_vec`, for the shapes a network's layout makes:
//! a star, a bridle's corner, a ring's loop break and a lattice with a
//! large border.

use super::*;
use nalgebra::{DMatrix, DVector};
use tether_model::solver::SingularBlock;

#[path = "shapes.rs"]
mod shapes;
use shapes::{lattice, lcg, random_matrix, ring};

fn dense_of(m: &NetworkMatrix) -> DMatrix<f64> {
    let total = m.pattern().len();
    let mut dense = DMatrix::<f64>::zeros(3 * total, 3 * total);
    let mut unit = vec![Vec3::zeros(); total];
    let mut out = vec![Vec3::zeros(); total];
    for c in 0..3 * total {
        unit.iter_mut().for_each(|u| *u = Vec3::zeros());
        unit[c / 3][c % 3] = 1.0;
        m.mul_vec(&unit, &mut out);
        for (r, o) in out.iter().enumerate() {
            dense.fixed_view_mut::<3, 1>(3 * r, c).copy_from(o);
        }
    }
    dense
}

/// The largest block error of the network solve against the dense one,
/// relative to the solution's largest block.
fn solve_error(m: &NetworkMatrix, choice: BorderSolve, seed: u64) -> f64 {
    let total = m.pattern().len();
    let mut s = seed;
    let rhs: Vec<Vec3> = (0..total)
        .map(|_| Vec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s)))
        .collect();
    let b = DVector::from_iterator(3 * total, rhs.iter().flat_map(|v| v.iter().copied()));
    let expected = dense_of(m).lu().solve(&b).expect("nonsingular");
    let mut lu = NetworkLu::new(choice);
    lu.factor(m).expect("nonsingular");
    let mut x = rhs;
    lu.solve(&mut x);
    let scale = expected.amax();
    x.iter()
        .enumerate()
        .map(|(i, xi)| (xi - expected.fixed_rows::<3>(3 * i)).amax() / scale)
        .fold(0.0, f64::max)
}

/// Three chains of 40 blocks meeting at one junction (border block 0,
/// linked to each chain's first block); the far end of chain 1 on a reel
/// (border block 1, linked to its last two blocks, as a reel couples to
/// both nodes of its segment); a body's attitude (border 2) on the
/// junction (a corner block).
fn star() -> Arc<Pattern> {
    let links = [(0, 0), (40, 0), (80, 0), (78, 1), (79, 1)];
    Arc::new(Pattern::new(&[40, 40, 40], 3, &links, &[(0, 2)]).unwrap())
}

// Bound: 1e-12 relative. The matrices are block diagonally dominant
// (condition numbers of order 10), so both solves agree to a few hundred
// ulps; an error in the Schur assembly or a missed link shows as an O(1)
// difference.
const AGREE: f64 = 1e-12;

#[test]
fn a_star_with_a_reel_and_an_attitude_solves_as_the_dense_matrix() {
    let m = random_matrix(star(), 3);
    for choice in [BorderSolve::Dense, BorderSolve::Sparse] {
        let err = solve_error(&m, choice, 5);
        assert!(err < AGREE, "{choice:?}: {err:.2e}");
    }
}

/// Three chains of 30 blocks linked to a junction (border 0) at their last
/// blocks, one of them also to a reel (border 1) there: arrow chains.
fn arrow_star() -> Arc<Pattern> {
    let links = [(29, 0), (59, 0), (89, 0), (59, 1)];
    Arc::new(Pattern::new(&[30, 30, 30], 2, &links, &[(0, 1)]).unwrap())
}

#[test]
fn arrow_chains_solve_as_the_dense_matrix() {
    let pattern = arrow_star();
    assert!((0..3).all(|c| pattern.is_arrow(c)));
    let m = random_matrix(pattern, 41);
    for choice in [BorderSolve::Dense, BorderSolve::Sparse] {
        let err = solve_error(&m, choice, 43);
        assert!(err < AGREE, "{choice:?}: {err:.2e}");
    }
}

#[test]
fn a_ring_solves_as_the_dense_matrix() {
    let m = random_matrix(ring(20, 12), 7);
    for choice in [BorderSolve::Dense, BorderSolve::Sparse] {
        let err = solve_error(&m, choice, 9);
        assert!(err < AGREE, "{choice:?}: {err:.2e}");
    }
}

#[test]
fn a_lattice_of_81_junctions_goes_sparse_and_solves_as_the_dense_matrix() {
    // 81 junctions, 144 chains of 2 blocks: 369 blocks, small enough for
    // the dense reference.
    let m = random_matrix(lattice(9, 2), 11);
    let mut lu = NetworkLu::default();
    lu.factor(&m).unwrap();
    assert!(
        lu.border_is_sparse(),
        "81 border blocks > {DENSE_BORDER_BLOCKS}"
    );
    let err = solve_error(&m, BorderSolve::Auto, 13);
    assert!(err < AGREE, "{err:.2e}");
}

#[test]
fn the_symbolic_factorisation_is_kept_and_refactored_with_new_values() {
    let pattern = lattice(6, 4);
    let mut lu = NetworkLu::new(BorderSolve::Sparse);
    for seed in [17, 19] {
        let m = random_matrix(Arc::clone(&pattern), seed);
        lu.factor(&m).unwrap();
        let mut s = seed;
        let x: Vec<Vec3> = (0..pattern.len())
            .map(|_| Vec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s)))
            .collect();
        let mut b = vec![Vec3::zeros(); x.len()];
        m.mul_vec(&x, &mut b);
        lu.solve(&mut b);
        let err = x
            .iter()
            .zip(&b)
            .map(|(a, b)| (a - b).amax())
            .fold(0.0, f64::max);
        assert!(err < AGREE, "seed {seed}: {err:.2e}");
    }
}

#[test]
fn without_a_border_the_chains_solve_alone() {
    let pattern = Arc::new(Pattern::new(&[5, 7], 0, &[], &[]).unwrap());
    let m = random_matrix(Arc::clone(&pattern), 23);
    let err = solve_error(&m, BorderSolve::Auto, 29);
    assert!(err < AGREE, "{err:.2e}");
}

#[test]
fn the_stage_matrix_is_identity_minus_the_jacobians() {
    let a1 = random_matrix(star(), 31);
    let a2 = random_matrix(star(), 37);
    let mut m = NetworkMatrix::zeros(star());
    m.set_identity_minus(0.3, &a1, 0.05, &a2);
    let expected = DMatrix::identity(3 * 123, 3 * 123) - dense_of(&a1) * 0.3 - dense_of(&a2) * 0.05;
    assert!((dense_of(&m) - expected).amax() < 1e-15);
}

#[test]
fn a_singular_border_is_reported_at_the_border() {
    let pattern = Arc::new(Pattern::new(&[3], 1, &[(2, 0)], &[]).unwrap());
    let mut m = NetworkMatrix::zeros(Arc::clone(&pattern));
    for i in 0..3 {
        *m.block_mut(i, i) = Mat3::identity();
    }
    for choice in [BorderSolve::Dense, BorderSolve::Sparse] {
        let mut lu = NetworkLu::new(choice);
        // A zero corner and zero links: S = 0.
        let result = lu.factor(&m);
        if choice == BorderSolve::Dense {
            assert_eq!(result, Err(SingularBlock { row: 3 }));
        } else if result.is_ok() {
            // faer's numeric LU does not report a zero pivot: the solve
            // must then leave non-finite values, never a finite answer.
            let mut x = vec![Vec3::new(1.0, 2.0, 3.0); 4];
            lu.solve(&mut x);
            assert!(x[3].iter().any(|v| !v.is_finite()), "{:?}", x[3]);
        }
    }
}

#[test]
#[should_panic(expected = "not in the network's pattern")]
fn a_block_outside_the_pattern_is_a_programming_error() {
    let mut m = NetworkMatrix::zeros(star());
    // Chain 0's last block and chain 1's first do not touch.
    *m.block_mut(39, 40) = Mat3::identity();
}
