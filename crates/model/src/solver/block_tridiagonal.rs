//! Block-tridiagonal matrices with 3x3 blocks and their block-Thomas solve.
//!
//! The Newton matrix of the implicit integrator, `I - h g da/dp - (h g)^2
//! da/dq`, couples each block of a chain only to its neighbours. A
//! block-Thomas (block LU without pivoting) factorisation solves it in O(N);
//! the matrix is block diagonally dominant for a mass-spring chain (mass
//! plus positive semi-definite stiffness), so no pivoting between blocks is
//! needed. Each 3x3 pivot block is inverted by nalgebra's fixed-size inverse.

use super::{Mat3, Vec3};
use nalgebra::SMatrix;

/// A block-tridiagonal matrix of `n` block rows. `lower[0]` and
/// `upper[n-1]` are unused and kept zero.
#[derive(Clone, Debug, Default)]
pub struct BlockTridiagonal {
    /// Sub-diagonal blocks: `lower[i]` couples row `i` to column `i-1`.
    pub lower: Vec<Mat3>,
    /// Diagonal blocks.
    pub diag: Vec<Mat3>,
    /// Super-diagonal blocks: `upper[i]` couples row `i` to column `i+1`.
    pub upper: Vec<Mat3>,
}

impl BlockTridiagonal {
    /// An `n`-block zero matrix.
    pub fn zeros(n: usize) -> Self {
        let mut m = Self::default();
        m.resize_zeroed(n);
        m
    }

    /// Number of block rows.
    pub fn len(&self) -> usize {
        self.diag.len()
    }

    /// True for the empty matrix.
    pub fn is_empty(&self) -> bool {
        self.diag.is_empty()
    }

    /// Resize to `n` block rows and zero every block.
    pub fn resize_zeroed(&mut self, n: usize) {
        for v in [&mut self.lower, &mut self.diag, &mut self.upper] {
            v.clear();
            v.resize(n, Mat3::zeros());
        }
    }

    /// `out = self * x`.
    pub fn mul_vec(&self, x: &[Vec3], out: &mut [Vec3]) {
        let n = self.len();
        for i in 0..n {
            let mut acc = self.diag[i] * x[i];
            if i > 0 {
                acc += self.lower[i] * x[i - 1];
            }
            if i + 1 < n {
                acc += self.upper[i] * x[i + 1];
            }
            out[i] = acc;
        }
    }

    /// `self = I - s1 * a1 - s2 * a2`, the Newton matrix of a stage.
    pub fn set_identity_minus(
        &mut self,
        s1: f64,
        a1: &BlockTridiagonal,
        s2: f64,
        a2: &BlockTridiagonal,
    ) {
        let n = a1.len();
        self.resize_zeroed(n);
        for i in 0..n {
            self.diag[i] = Mat3::identity() - a1.diag[i] * s1 - a2.diag[i] * s2;
            self.lower[i] = -(a1.lower[i] * s1) - a2.lower[i] * s2;
            self.upper[i] = -(a1.upper[i] * s1) - a2.upper[i] * s2;
        }
    }
}

/// The block-Thomas factorisation of a [`BlockTridiagonal`] matrix.
#[derive(Clone, Debug, Default)]
pub struct BlockThomas {
    /// Inverses of the pivot blocks `D'_i = D_i - L_i D'_{i-1}^{-1} U_{i-1}`.
    pivot_inv: Vec<Mat3>,
    /// Elimination multipliers `W_i = L_i D'_{i-1}^{-1}`.
    multiplier: Vec<Mat3>,
    /// Copy of the super-diagonal blocks for the back substitution.
    upper: Vec<Mat3>,
}

/// A pivot block was singular (or not finite): the matrix cannot be factored
/// without pivoting.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SingularBlock {
    /// Block row of the failing pivot.
    pub row: usize,
}

impl BlockThomas {
    /// Factor `m`, reusing this object's storage.
    pub fn factor(&mut self, m: &BlockTridiagonal) -> Result<(), SingularBlock> {
        let n = m.len();
        self.pivot_inv.resize(n, Mat3::zeros());
        self.multiplier.resize(n, Mat3::zeros());
        self.upper.clear();
        self.upper.extend_from_slice(&m.upper);
        for i in 0..n {
            let pivot = if i == 0 {
                m.diag[0]
            } else {
                let w = m.lower[i] * self.pivot_inv[i - 1];
                self.multiplier[i] = w;
                m.diag[i] - w * m.upper[i - 1]
            };
            let inv = pivot.try_inverse().ok_or(SingularBlock { row: i })?;
            if !inv.iter().all(|x| x.is_finite()) {
                return Err(SingularBlock { row: i });
            }
            self.pivot_inv[i] = inv;
        }
        Ok(())
    }

    /// Solve in place: `rhs <- M^{-1} rhs`.
    pub fn solve(&self, rhs: &mut [Vec3]) {
        self.solve_blocks(rhs);
    }

    /// Solve in place for a block right-hand side of `C` columns (a vector
    /// for `C = 1`, a block column of a matrix for `C = 3`).
    pub fn solve_blocks<const C: usize>(&self, rhs: &mut [SMatrix<f64, 3, C>]) {
        self.forward_blocks(rhs);
        self.backward_blocks(rhs);
    }

    /// The first half of a solve, in place: the forward elimination
    /// `r_i <- r_i - W_i r_{i-1}`.
    pub fn forward_blocks<const C: usize>(&self, rhs: &mut [SMatrix<f64, 3, C>]) {
        let n = self.pivot_inv.len();
        if n == 0 {
            return;
        }
        let rhs = &mut rhs[..n];
        // The previous result carried in a local (no bounds checks).
        let mut prev = rhs[0];
        for (r, w) in rhs[1..].iter_mut().zip(&self.multiplier[1..]) {
            *r -= w * prev;
            prev = *r;
        }
    }

    /// The second half of a solve, in place, after [`Self::forward_blocks`]:
    /// the back substitution `x_i = D'_i^-1 (r_i - U_i x_{i+1})`.
    pub fn backward_blocks<const C: usize>(&self, rhs: &mut [SMatrix<f64, 3, C>]) {
        let n = self.pivot_inv.len();
        if n == 0 {
            return;
        }
        let rhs = &mut rhs[..n];
        let mut next = self.pivot_inv[n - 1] * rhs[n - 1];
        rhs[n - 1] = next;
        let back = rhs[..n - 1]
            .iter_mut()
            .zip(&self.pivot_inv[..n - 1])
            .zip(&self.upper[..n - 1])
            .rev();
        for ((r, inv), up) in back {
            *r = inv * (*r - up * next);
            next = *r;
        }
    }

    /// The inverse of the last pivot block `D'_{n-1}`: what the last
    /// unknown is, after the forward elimination, in terms of its
    /// right-hand side.
    pub fn last_pivot_inverse(&self) -> Option<&Mat3> {
        self.pivot_inv.last()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::solver::test_support::lcg;

    #[test]
    fn block_thomas_solves_a_diagonally_dominant_system() {
        let n = 50;
        let mut s = 7u64;
        let mut m = BlockTridiagonal::zeros(n);
        for i in 0..n {
            for r in 0..3 {
                for c in 0..3 {
                    m.diag[i][(r, c)] = lcg(&mut s) * 0.3;
                    if i > 0 {
                        m.lower[i][(r, c)] = lcg(&mut s) * 0.3;
                    }
                    if i + 1 < n {
                        m.upper[i][(r, c)] = lcg(&mut s) * 0.3;
                    }
                }
                m.diag[i][(r, r)] += 4.0;
            }
        }
        let x: Vec<Vec3> = (0..n)
            .map(|_| Vec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s)))
            .collect();
        let mut b = vec![Vec3::zeros(); n];
        m.mul_vec(&x, &mut b);
        let mut f = BlockThomas::default();
        f.factor(&m).expect("nonsingular");
        f.solve(&mut b);
        for (xi, bi) in x.iter().zip(&b) {
            assert!((xi - bi).norm() < 1e-12, "{xi} vs {bi}");
        }
    }

    #[test]
    fn singular_pivot_is_reported() {
        let m = BlockTridiagonal::zeros(3);
        let mut f = BlockThomas::default();
        assert_eq!(f.factor(&m), Err(SingularBlock { row: 0 }));
    }
}
