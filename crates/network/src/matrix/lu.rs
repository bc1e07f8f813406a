//! The factorisation of a [`NetworkMatrix`]: block Thomas on each chain,
//! then the Schur complement of the chains on the border.
//!
//! With `A` the chains, `B` and `C` their links to the border and `D` the
//! border's own blocks, `S = D - C A^-1 B`. Because chains do not touch,
//! `A^-1 B` is non-zero only on the chains each border block is linked to:
//! one chain solve per (chain, border block) pair, and `S` gets a block
//! `(e, f)` only where `e` and `f` are linked to one chain (or `D` has
//! one). Solving: `x0 = A^-1 f`, `y = S^-1 (g - C x0)`, `x = x0 - A^-1 B y`.
//!
//! A chain linked at its last block only (an "arrow" chain: a line from a
//! junction to a free end, oriented toward the junction) makes no spike:
//! its term is `C D'^-1 B` of its last pivot `D'`, and its solve is one
//! chain solve whose back substitution waits for the border's unknowns,
//! so that a star of `k` such lines costs `k` lines and a constant.

use super::{NetworkMatrix, Pattern};
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use nalgebra::{DMatrix, DVector, Dyn, LU};
use std::sync::Arc;
use tether_model::solver::{BlockThomas, Mat3, SingularBlock, Vec3};

/// The largest border (in blocks) whose Schur complement is factored
/// densely when the choice is [`BorderSolve::Auto`]: 40 blocks, a 120 x
/// 120 matrix. Measured (`cargo bench -p tether-network`, square lattices
/// of junctions joined by chains of 10 blocks, a factorisation and ten
/// solves): the dense path costs 0.78x the sparse one at 16 junctions,
/// 0.89x at 25, 0.95x at 36, 1.29x at 49 and 2.45x at 100.
pub const DENSE_BORDER_BLOCKS: usize = 40;

/// How the Schur complement on the border is factored.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BorderSolve {
    /// Densely up to [`DENSE_BORDER_BLOCKS`], sparse beyond.
    #[default]
    Auto,
    /// LU with partial pivoting of the dense complement (nalgebra).
    Dense,
    /// faer's sparse LU, its symbolic factorisation kept while the
    /// pattern stays.
    Sparse,
}

/// The factored Schur complement.
#[derive(Clone, Debug, Default)]
enum BorderFactor {
    /// No border.
    #[default]
    None,
    Dense(LU<f64, Dyn, Dyn>),
    Sparse(Box<Lu<usize, f64>>),
}

/// The sparse complement's structure, for one pattern: its scalar
/// compressed columns and their symbolic LU.
#[derive(Clone, Debug)]
struct SparseShape {
    pattern: Arc<Pattern>,
    csc: SymbolicSparseColMat<usize>,
    symbolic: SymbolicLu<usize>,
    /// Per Schur block, where its columns' values start: entry `(r, c)` of
    /// the block is value `start[c] + r`.
    start: Vec<[usize; 3]>,
}

/// The factorisation of a [`NetworkMatrix`].
#[derive(Clone, Debug, Default)]
pub struct NetworkLu {
    choice: BorderSolve,
    pattern: Option<Arc<Pattern>>,
    chains: Vec<BlockThomas>,
    /// Per chain of `L` blocks with touches `t`: `A_c^-1 B_c(:, t[k])` at
    /// `k * L + j`; for an arrow chain only its last block, at `k`.
    ainv_b: Vec<Vec<Mat3>>,
    /// Copies of `B` and `C`.
    col: Vec<Mat3>,
    row: Vec<Mat3>,
    /// The Schur complement's blocks (the pattern's Schur order).
    schur: Vec<Mat3>,
    sparse: Option<SparseShape>,
    values: Vec<f64>,
    border: BorderFactor,
}

impl NetworkLu {
    /// An empty factorisation that will factor its border as `choice` says.
    pub fn new(choice: BorderSolve) -> NetworkLu {
        NetworkLu {
            choice,
            ..NetworkLu::default()
        }
    }

    /// The border was factored by the sparse LU.
    pub fn border_is_sparse(&self) -> bool {
        matches!(self.border, BorderFactor::Sparse(_))
    }

    /// Factor `m`, reusing this object's storage (and, for a sparse border
    /// of the same pattern, the symbolic factorisation). Fails when a chain
    /// pivot or the Schur complement is singular or not finite; the row is
    /// the failing chain block's, or the border's first for the complement.
    pub fn factor(&mut self, m: &NetworkMatrix) -> Result<(), SingularBlock> {
        let p = Arc::clone(m.pattern());
        let (chains, col, row, _) = m.parts();
        self.border = BorderFactor::None;
        self.chains.resize_with(chains.len(), Default::default);
        for (c, (f, a)) in self.chains.iter_mut().zip(chains).enumerate() {
            f.factor(a).map_err(|e| SingularBlock {
                row: p.chain_range(c).start + e.row,
            })?;
        }
        self.col.clear();
        self.col.extend_from_slice(col);
        self.row.clear();
        self.row.extend_from_slice(row);
        self.pattern = Some(Arc::clone(&p));
        if p.n_border() == 0 {
            return Ok(());
        }
        self.form_schur(m);
        let singular = SingularBlock { row: p.n_chain() };
        if !self.schur.iter().all(|b| b.iter().all(|x| x.is_finite())) {
            return Err(singular);
        }
        let sparse = match self.choice {
            BorderSolve::Auto => p.n_border() > DENSE_BORDER_BLOCKS,
            BorderSolve::Dense => false,
            BorderSolve::Sparse => true,
        };
        self.border = if sparse {
            BorderFactor::Sparse(Box::new(self.factor_sparse(&p).ok_or(singular)?))
        } else {
            BorderFactor::Dense(self.factor_dense(&p).ok_or(singular)?)
        };
        Ok(())
    }

    /// `S = D - C A^-1 B`, and `A^-1 B` on the way.
    fn form_schur(&mut self, m: &NetworkMatrix) {
        let p = Arc::clone(m.pattern());
        let (_, col, row, corner) = m.parts();
        self.schur.clear();
        self.schur.resize(p.schur().len(), Mat3::zeros());
        for (k, &s) in p.corner_in_schur().iter().enumerate() {
            self.schur[s] += corner[k];
        }
        self.ainv_b.resize_with(p.chains(), Vec::new);
        for c in 0..p.chains() {
            if p.is_arrow(c) {
                self.arrow_schur(&p, c, col, row);
            } else {
                self.spike_schur(&p, c, col, row);
            }
        }
    }

    /// Chain `c`'s term of the Schur complement when its links reach
    /// inside it: `A_c^-1 B_c` is a full "spike" for each linked border
    /// block, one chain solve each, kept for the solve.
    fn spike_schur(&mut self, p: &Pattern, c: usize, col: &[Mat3], row: &[Mat3]) {
        let start = p.chain_range(c).start;
        let len = p.chain_range(c).len();
        let touches = p.touches(c);
        let x = &mut self.ainv_b[c];
        x.clear();
        x.resize(len * touches.len(), Mat3::zeros());
        for (k, t) in touches.iter().enumerate() {
            let column = &mut x[k * len..(k + 1) * len];
            for &l in &t.links {
                column[p.links()[l].1 - start] = col[l];
            }
            self.chains[c].solve_blocks(column);
        }
        let at = p.chain_schur(c);
        let nt = touches.len();
        for (k, t) in touches.iter().enumerate() {
            for &l in &t.links {
                let j = p.links()[l].1 - start;
                for n in 0..nt {
                    self.schur[at[k * nt + n]] -= row[l] * x[n * len + j];
                }
            }
        }
    }

    /// Chain `c`'s term of the Schur complement when it is linked at its
    /// last block only: `C_last D'^-1 B_last`, with `D'` the last pivot.
    fn arrow_schur(&mut self, p: &Pattern, c: usize, col: &[Mat3], row: &[Mat3]) {
        let touches = p.touches(c);
        let x = &mut self.ainv_b[c];
        x.clear();
        let Some(pivot_inv) = self.chains[c].last_pivot_inverse() else {
            return;
        };
        // One link per touch: the pattern's links are distinct pairs.
        x.extend(touches.iter().map(|t| pivot_inv * col[t.links[0]]));
        let at = p.chain_schur(c);
        let nt = touches.len();
        for (k, t) in touches.iter().enumerate() {
            for n in 0..nt {
                self.schur[at[k * nt + n]] -= row[t.links[0]] * x[n];
            }
        }
    }

    fn factor_dense(&self, p: &Pattern) -> Option<LU<f64, Dyn, Dyn>> {
        let nb = p.n_border();
        let mut s = DMatrix::<f64>::zeros(3 * nb, 3 * nb);
        for (b, &(e, f)) in p.schur().iter().enumerate() {
            s.view_mut((3 * e, 3 * f), (3, 3)).copy_from(&self.schur[b]);
        }
        let lu = s.lu();
        lu.is_invertible().then_some(lu)
    }

    fn factor_sparse(&mut self, p: &Arc<Pattern>) -> Option<Lu<usize, f64>> {
        let fresh = match &self.sparse {
            Some(shape) => !Arc::ptr_eq(&shape.pattern, p) && *shape.pattern != **p,
            None => true,
        };
        if fresh {
            self.sparse = Some(sparse_shape(p)?);
        }
        let shape = self.sparse.as_ref()?;
        self.values.clear();
        self.values.resize(shape.csc.row_idx().len(), 0.0);
        for (b, start) in shape.start.iter().enumerate() {
            for (c, &s) in start.iter().enumerate() {
                for r in 0..3 {
                    self.values[s + r] = self.schur[b][(r, c)];
                }
            }
        }
        let mat = SparseColMatRef::new(shape.csc.as_ref(), &self.values);
        Lu::try_new_with_symbolic(shape.symbolic.clone(), mat).ok()
    }

    /// Solve in place: `rhs <- M^{-1} rhs`. A singular complement the
    /// sparse LU did not detect leaves non-finite values, which the
    /// caller's convergence test rejects.
    pub fn solve(&self, rhs: &mut [Vec3]) {
        let Some(p) = &self.pattern else {
            return;
        };
        let n = p.n_chain();
        let (x, y) = rhs.split_at_mut(n);
        // Arrow chains: the forward elimination only, and their last
        // unknown without the border's part; the back substitution waits
        // for the border.
        let mut last = vec![Vec3::zeros(); p.chains()];
        for (c, f) in self.chains.iter().enumerate() {
            let range = p.chain_range(c);
            if p.is_arrow(c) {
                f.forward_blocks(&mut x[range.clone()]);
                if let Some(pivot_inv) = f.last_pivot_inverse() {
                    last[c] = pivot_inv * x[range.end - 1];
                }
            } else {
                f.solve(&mut x[range]);
            }
        }
        let nb = p.n_border();
        if nb == 0 {
            return;
        }
        let mut g = vec![0.0; 3 * nb];
        for e in 0..nb {
            g[3 * e..3 * e + 3].copy_from_slice(y[e].as_slice());
        }
        for (l, &(e, i)) in p.links().iter().enumerate() {
            let c = p.chain_of(i);
            let xi = if p.is_arrow(c) { last[c] } else { x[i] };
            let v = self.row[l] * xi;
            for r in 0..3 {
                g[3 * e + r] -= v[r];
            }
        }
        self.solve_border(&mut g);
        for e in 0..nb {
            y[e] = Vec3::new(g[3 * e], g[3 * e + 1], g[3 * e + 2]);
        }
        for (c, ainv_b) in self.ainv_b.iter().enumerate() {
            let range = p.chain_range(c);
            let touches = p.touches(c);
            if p.is_arrow(c) {
                let end = range.end - 1;
                for t in touches {
                    x[end] -= self.col[t.links[0]] * y[t.border];
                }
                self.chains[c].backward_blocks(&mut x[range]);
                continue;
            }
            let len = range.len();
            for (k, t) in touches.iter().enumerate() {
                let ye = y[t.border];
                for (xi, a) in x[range.clone()].iter_mut().zip(&ainv_b[k * len..]) {
                    *xi -= a * ye;
                }
            }
        }
    }

    fn solve_border(&self, g: &mut [f64]) {
        match &self.border {
            BorderFactor::None => {}
            BorderFactor::Dense(lu) => {
                let mut v = DVector::from_column_slice(g);
                if !lu.solve_mut(&mut v) {
                    v.fill(f64::NAN);
                }
                g.copy_from_slice(v.as_slice());
            }
            BorderFactor::Sparse(lu) => {
                let rows = g.len();
                lu.solve_in_place(faer::MatMut::from_column_major_slice_mut(g, rows, 1));
            }
        }
    }
}

/// The scalar compressed-column structure of `p`'s Schur complement (every
/// entry of every block, so that the structure never depends on values)
/// and its symbolic LU.
fn sparse_shape(p: &Arc<Pattern>) -> Option<SparseShape> {
    let nb = p.n_border();
    let mut by_column: Vec<Vec<usize>> = vec![Vec::new(); nb];
    for (b, &(_, f)) in p.schur().iter().enumerate() {
        by_column[f].push(b);
    }
    let mut col_ptr = vec![0usize];
    let mut row_idx = Vec::new();
    let mut start = vec![[0usize; 3]; p.schur().len()];
    for (f, blocks) in by_column.iter().enumerate() {
        for c in 0..3 {
            for &b in blocks {
                let e = p.schur()[b].0;
                start[b][c] = row_idx.len();
                row_idx.extend(3 * e..3 * e + 3);
            }
            col_ptr.push(row_idx.len());
            debug_assert_eq!(col_ptr.len(), 3 * f + c + 2);
        }
    }
    let csc = SymbolicSparseColMat::new_checked(3 * nb, 3 * nb, col_ptr, None, row_idx);
    let symbolic = SymbolicLu::try_new(csc.as_ref()).ok()?;
    Some(SparseShape {
        pattern: Arc::clone(p),
        csc,
        symbolic,
        start,
    })
}
