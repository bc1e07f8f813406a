//! Block-tridiagonal matrices with a dense border, and their solve by a
//! Schur complement.
//!
//! The Newton matrix of a chain couples each block only to its neighbours,
//! but a few extra unknowns may couple to any blocks of the chain and to
//! each other. These extra blocks come last in the state and form the
//! border:
//!
//! ```text
//! [ A  B ] [x]   [f]      A: block tridiagonal, n_chain blocks
//! [ C  D ] [y] = [g]      B, C, D: dense, n_extra blocks wide
//! ```
//!
//! Factoring: `A` by block Thomas, then `A^-1 B` (3 n_extra right-hand
//! sides) and the Schur complement `S = D - C A^-1 B`, a small dense matrix
//! factored by LU with partial pivoting. Solving: `x0 = A^-1 f`,
//! `y = S^-1 (g - C x0)`, `x = x0 - (A^-1 B) y`. With no extra blocks this is
//! exactly the block-Thomas solve; with `k` extra blocks a solve costs one
//! chain solve plus O(N k).

use super::{BlockThomas, BlockTridiagonal, Mat3, NewtonMatrix, SingularBlock, Vec3};
use nalgebra::{DMatrix, DVector, LU};

/// A block-tridiagonal chain of `n_chain` 3x3 blocks bordered by `n_extra`
/// dense block rows and columns.
#[derive(Clone, Debug, Default)]
pub struct BorderedMatrix {
    /// The chain part `A`.
    pub chain: BlockTridiagonal,
    /// Number of extra blocks.
    n_extra: usize,
    /// `B`, row-major by chain block: block `(i, e)` at `i * n_extra + e`.
    col: Vec<Mat3>,
    /// `C`, row-major by extra block: block `(e, i)` at `e * n_chain + i`.
    row: Vec<Mat3>,
    /// `D`: block `(e, f)` at `e * n_extra + f`.
    corner: Vec<Mat3>,
}

impl BorderedMatrix {
    /// Resize to `n_chain + n_extra` blocks and zero everything.
    pub fn resize_zeroed(&mut self, n_chain: usize, n_extra: usize) {
        self.chain.resize_zeroed(n_chain);
        self.n_extra = n_extra;
        for (v, len) in [
            (&mut self.col, n_chain * n_extra),
            (&mut self.row, n_chain * n_extra),
            (&mut self.corner, n_extra * n_extra),
        ] {
            v.clear();
            v.resize(len, Mat3::zeros());
        }
    }

    /// Number of chain blocks.
    pub fn n_chain(&self) -> usize {
        self.chain.len()
    }

    /// Number of extra blocks.
    pub fn n_extra(&self) -> usize {
        self.n_extra
    }

    /// Total number of blocks.
    pub fn len(&self) -> usize {
        self.n_chain() + self.n_extra
    }

    /// True for the empty matrix.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The block coupling row block `r` to column block `c` (any of the four
    /// parts), to add into. Chain blocks more than one apart are not
    /// representable: that is a programming error.
    pub fn block_mut(&mut self, r: usize, c: usize) -> &mut Mat3 {
        let n = self.n_chain();
        match (r < n, c < n) {
            (true, true) => {
                if c == r {
                    &mut self.chain.diag[r]
                } else if c + 1 == r {
                    &mut self.chain.lower[r]
                } else if c == r + 1 {
                    &mut self.chain.upper[r]
                } else {
                    panic!("chain blocks {r} and {c} are not neighbours")
                }
            }
            (true, false) => &mut self.col[r * self.n_extra + (c - n)],
            (false, true) => &mut self.row[(r - n) * n + c],
            (false, false) => &mut self.corner[(r - n) * self.n_extra + (c - n)],
        }
    }

    /// The blocks of row `r` that can be non-zero, with their column
    /// indices: the chain neighbours and every extra block.
    pub fn row_entries(&self, r: usize) -> Vec<(usize, Mat3)> {
        let n = self.n_chain();
        let mut cols: Vec<usize> = if r < n {
            (r.saturating_sub(1)..(r + 2).min(n)).collect()
        } else {
            (0..n).collect()
        };
        cols.extend(n..n + self.n_extra);
        cols.into_iter().map(|c| (c, *self.block(r, c))).collect()
    }

    /// The block coupling row block `r` to column block `c`.
    pub fn block(&self, r: usize, c: usize) -> &Mat3 {
        let n = self.n_chain();
        match (r < n, c < n) {
            (true, true) => {
                if c == r {
                    &self.chain.diag[r]
                } else if c + 1 == r {
                    &self.chain.lower[r]
                } else {
                    &self.chain.upper[r]
                }
            }
            (true, false) => &self.col[r * self.n_extra + (c - n)],
            (false, true) => &self.row[(r - n) * n + c],
            (false, false) => &self.corner[(r - n) * self.n_extra + (c - n)],
        }
    }

    /// Replace every block `X` of row `r` by `m X`.
    pub fn left_multiply_row(&mut self, r: usize, m: &Mat3) {
        let n = self.n_chain();
        let k = self.n_extra;
        let scale = |b: &mut Mat3| *b = m * *b;
        if r < n {
            scale(&mut self.chain.lower[r]);
            scale(&mut self.chain.diag[r]);
            scale(&mut self.chain.upper[r]);
            self.col[r * k..(r + 1) * k].iter_mut().for_each(scale);
        } else {
            let e = r - n;
            self.row[e * n..(e + 1) * n].iter_mut().for_each(scale);
            self.corner[e * k..(e + 1) * k].iter_mut().for_each(scale);
        }
    }

    /// Every entry, for a saved state: the chain's lower, diagonal and upper
    /// blocks, then `B`, `C` and `D`, each block column-major.
    pub fn to_flat(&self) -> Vec<f64> {
        let c = &self.chain;
        [
            &c.lower,
            &c.diag,
            &c.upper,
            &self.col,
            &self.row,
            &self.corner,
        ]
        .into_iter()
        .flat_map(|blocks| blocks.iter().flat_map(|b| b.iter().copied()))
        .collect()
    }

    /// The matrix of `n_chain + n_extra` blocks written by [`Self::to_flat`];
    /// `None` when `data` has the wrong length.
    pub fn from_flat(n_chain: usize, n_extra: usize, data: &[f64]) -> Option<Self> {
        // Checked arithmetic: the sizes may come from a host's saved state.
        let border = n_chain.checked_mul(n_extra)?;
        let sizes = [
            n_chain,
            n_chain,
            n_chain,
            border,
            border,
            n_extra.checked_mul(n_extra)?,
        ];
        let total = sizes
            .iter()
            .try_fold(0usize, |acc, &k| acc.checked_add(k))
            .and_then(|n| n.checked_mul(9))?;
        if data.len() != total {
            return None;
        }
        let mut blocks = data.chunks_exact(9).map(Mat3::from_column_slice);
        let mut take = |k: usize| -> Vec<Mat3> { blocks.by_ref().take(k).collect() };
        let (lower, diag, upper) = (take(sizes[0]), take(sizes[1]), take(sizes[2]));
        let (col, row, corner) = (take(sizes[3]), take(sizes[4]), take(sizes[5]));
        Some(BorderedMatrix {
            chain: BlockTridiagonal { lower, diag, upper },
            n_extra,
            col,
            row,
            corner,
        })
    }

    /// `out = self * x`.
    pub fn mul_vec(&self, x: &[Vec3], out: &mut [Vec3]) {
        let n = self.n_chain();
        let k = self.n_extra;
        self.chain.mul_vec(&x[..n], &mut out[..n]);
        for i in 0..n {
            for e in 0..k {
                out[i] += self.col[i * k + e] * x[n + e];
            }
        }
        for e in 0..k {
            let mut acc = Vec3::zeros();
            for i in 0..n {
                acc += self.row[e * n + i] * x[i];
            }
            for f in 0..k {
                acc += self.corner[e * k + f] * x[n + f];
            }
            out[n + e] = acc;
        }
    }

    /// `self = I - s1 * a1 - s2 * a2`, the Newton matrix of a stage.
    pub fn set_identity_minus(
        &mut self,
        s1: f64,
        a1: &BorderedMatrix,
        s2: f64,
        a2: &BorderedMatrix,
    ) {
        self.chain.set_identity_minus(s1, &a1.chain, s2, &a2.chain);
        self.n_extra = a1.n_extra;
        let combine = |out: &mut Vec<Mat3>, x: &[Mat3], y: &[Mat3]| {
            out.clear();
            out.extend(x.iter().zip(y).map(|(x, y)| -(x * s1) - y * s2));
        };
        combine(&mut self.col, &a1.col, &a2.col);
        combine(&mut self.row, &a1.row, &a2.row);
        combine(&mut self.corner, &a1.corner, &a2.corner);
        for e in 0..self.n_extra {
            self.corner[e * self.n_extra + e] += Mat3::identity();
        }
    }
}

impl NewtonMatrix for BorderedMatrix {
    type Lu = BorderedLu;

    fn mul_vec(&self, x: &[Vec3], out: &mut [Vec3]) {
        BorderedMatrix::mul_vec(self, x, out)
    }

    fn set_identity_minus(&mut self, s1: f64, a1: &Self, s2: f64, a2: &Self) {
        BorderedMatrix::set_identity_minus(self, s1, a1, s2, a2)
    }

    fn factor_into(&self, lu: &mut BorderedLu) -> Result<(), SingularBlock> {
        lu.factor(self)
    }

    fn solve_with(lu: &BorderedLu, rhs: &mut [Vec3]) {
        lu.solve(rhs)
    }

    fn flat_shape(&self) -> (usize, usize) {
        (self.n_chain(), self.n_extra())
    }

    fn to_flat(&self) -> Vec<f64> {
        BorderedMatrix::to_flat(self)
    }

    fn load_flat(&mut self, (n_chain, n_extra): (usize, usize), data: &[f64]) -> bool {
        match BorderedMatrix::from_flat(n_chain, n_extra, data) {
            Some(m) => {
                *self = m;
                true
            }
            None => false,
        }
    }
}

/// The factorisation of a [`BorderedMatrix`].
#[derive(Clone, Debug, Default)]
pub struct BorderedLu {
    chain: BlockThomas,
    n_extra: usize,
    /// `A^-1 B`, laid out like `B`.
    ainv_b: Vec<Mat3>,
    /// Copy of `C`.
    row: Vec<Mat3>,
    /// LU of the Schur complement `D - C A^-1 B` (3 n_extra square).
    schur: Option<LU<f64, nalgebra::Dyn, nalgebra::Dyn>>,
}

impl BorderedLu {
    /// Factor `m`, reusing this object's storage. Fails when a chain pivot
    /// or the Schur complement is singular or not finite.
    pub fn factor(&mut self, m: &BorderedMatrix) -> Result<(), SingularBlock> {
        self.chain.factor(&m.chain)?;
        let n = m.n_chain();
        let k = m.n_extra;
        self.n_extra = k;
        self.schur = None;
        if k == 0 {
            return Ok(());
        }
        // A^-1 B, one extra block column (three scalar columns) at a time.
        self.ainv_b.clear();
        self.ainv_b.resize(n * k, Mat3::zeros());
        let mut column = vec![Mat3::zeros(); n];
        for e in 0..k {
            for i in 0..n {
                column[i] = m.col[i * k + e];
            }
            self.chain.solve_blocks(&mut column);
            for i in 0..n {
                self.ainv_b[i * k + e] = column[i];
            }
        }
        self.row.clear();
        self.row.extend_from_slice(&m.row);
        let mut s = DMatrix::<f64>::zeros(3 * k, 3 * k);
        for e in 0..k {
            for f in 0..k {
                let mut blk = m.corner[e * k + f];
                for i in 0..n {
                    blk -= m.row[e * n + i] * self.ainv_b[i * k + f];
                }
                s.view_mut((3 * e, 3 * f), (3, 3)).copy_from(&blk);
            }
        }
        if !s.iter().all(|x| x.is_finite()) {
            return Err(SingularBlock { row: n });
        }
        let lu = s.lu();
        if !lu.is_invertible() {
            return Err(SingularBlock { row: n });
        }
        self.schur = Some(lu);
        Ok(())
    }

    /// Solve in place: `rhs <- M^{-1} rhs`.
    pub fn solve(&self, rhs: &mut [Vec3]) {
        let k = self.n_extra;
        let n = rhs.len() - k;
        let (x, y) = rhs.split_at_mut(n);
        self.chain.solve(x);
        let Some(schur) = &self.schur else {
            return;
        };
        let mut g = DVector::<f64>::zeros(3 * k);
        for e in 0..k {
            let mut acc = y[e];
            for i in 0..n {
                acc -= self.row[e * n + i] * x[i];
            }
            g.fixed_rows_mut::<3>(3 * e).copy_from(&acc);
        }
        if !schur.solve_mut(&mut g) {
            // Cannot happen for an invertible LU; leave a non-finite result
            // so that the caller's convergence test rejects the step.
            g.fill(f64::NAN);
        }
        for e in 0..k {
            y[e] = g.fixed_rows::<3>(3 * e).into_owned();
        }
        for i in 0..n {
            for e in 0..k {
                x[i] -= self.ainv_b[i * k + e] * y[e];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::solver::test_support::lcg;

    fn random_block(s: &mut u64, scale: f64) -> Mat3 {
        Mat3::from_fn(|_, _| lcg(s) * scale)
    }

    /// A bordered system whose three border blocks couple to the chain's
    /// ends, solved against a dense LU of the same
    /// matrix built independently from `mul_vec`.
    #[test]
    fn bordered_solve_matches_a_dense_solve() {
        let (n, k) = (30, 3);
        let mut s = 11u64;
        let mut m = BorderedMatrix::default();
        m.resize_zeroed(n, k);
        for i in 0..n {
            *m.block_mut(i, i) = random_block(&mut s, 0.3) + Mat3::identity() * 4.0;
            if i > 0 {
                *m.block_mut(i, i - 1) = random_block(&mut s, 0.3);
                *m.block_mut(i - 1, i) = random_block(&mut s, 0.3);
            }
        }
        for (e, nodes) in [(0usize, [1usize, 2]), (1, [1, 2]), (2, [n - 2, n - 1])] {
            for i in nodes {
                *m.block_mut(i, n + e) = random_block(&mut s, 1.0);
                *m.block_mut(n + e, i) = random_block(&mut s, 1.0);
            }
            for f in 0..k {
                *m.block_mut(n + e, n + f) = random_block(&mut s, 0.5);
            }
        }
        let total = n + k;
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
        let rhs: Vec<Vec3> = (0..total)
            .map(|_| Vec3::new(lcg(&mut s), lcg(&mut s), lcg(&mut s)))
            .collect();
        let b = DVector::from_iterator(3 * total, rhs.iter().flat_map(|v| v.iter().copied()));
        let expected = dense.lu().solve(&b).expect("nonsingular");
        let mut lu = BorderedLu::default();
        lu.factor(&m).expect("nonsingular");
        let mut x = rhs.clone();
        lu.solve(&mut x);
        for (i, xi) in x.iter().enumerate() {
            let e = expected.fixed_rows::<3>(3 * i).into_owned();
            assert!((xi - e).norm() < 1e-11, "block {i}: {xi} vs {e}");
        }
    }

    #[test]
    fn singular_schur_complement_is_reported() {
        let mut m = BorderedMatrix::default();
        m.resize_zeroed(2, 1);
        for i in 0..2 {
            *m.block_mut(i, i) = Mat3::identity();
        }
        let mut lu = BorderedLu::default();
        assert!(lu.factor(&m).is_err(), "a zero corner with no coupling");
    }
}
