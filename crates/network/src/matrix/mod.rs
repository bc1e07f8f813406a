//! The Newton matrix of a network and its solve.
//!
//! A network's state is planned as block-tridiagonal chains (each maximal
//! path of lines through points of degree two or less) and a border
//! (junctions, bodies with several lines, loop breaks, reels, attitudes:
//! docs/network-layout.md). Each chain couples to the border through a few
//! blocks at its ends, and the border blocks couple to each other sparsely.
//! [`NetworkMatrix`] stores exactly those blocks ([`Pattern`]);
//! [`NetworkLu`] factors each chain by block Thomas and the Schur
//! complement of the chains on the border, densely for a small border and
//! by faer's sparse LU, with its symbolic factorisation kept, for a large
//! one. A factorisation costs O(chain blocks x links per chain + border
//! work), a solve O(chain blocks + links + Schur entries).

mod lu;
mod pattern;

pub use lu::{BorderSolve, NetworkLu, DENSE_BORDER_BLOCKS};
pub use pattern::{Pattern, PatternError, Touch};

use std::sync::Arc;
use tether_model::solver::{BlockTridiagonal, Mat3, NewtonMatrix, SingularBlock, Vec3};

/// A matrix of 3x3 blocks with the structure of a [`Pattern`]; the
/// default is the empty matrix.
#[derive(Clone, Debug, Default)]
pub struct NetworkMatrix {
    pattern: Arc<Pattern>,
    /// The chains `A_c`.
    chains: Vec<BlockTridiagonal>,
    /// `B(i, e)`, in the order of the pattern's links.
    col: Vec<Mat3>,
    /// `C(e, i)`, in the order of the pattern's links.
    row: Vec<Mat3>,
    /// `D(e, f)`, in the order of the pattern's corner.
    corner: Vec<Mat3>,
}

impl NetworkMatrix {
    /// The zero matrix of `pattern`.
    pub fn zeros(pattern: Arc<Pattern>) -> NetworkMatrix {
        let chains = (0..pattern.chains())
            .map(|c| BlockTridiagonal::zeros(pattern.chain_range(c).len()))
            .collect();
        let links = pattern.links().len();
        let corner = vec![Mat3::zeros(); pattern.corner().len()];
        NetworkMatrix {
            chains,
            col: vec![Mat3::zeros(); links],
            row: vec![Mat3::zeros(); links],
            corner,
            pattern,
        }
    }

    /// The pattern.
    pub fn pattern(&self) -> &Arc<Pattern> {
        &self.pattern
    }

    /// Zero every block, keeping the pattern.
    pub fn set_zero(&mut self) {
        for chain in &mut self.chains {
            let n = chain.len();
            chain.resize_zeroed(n);
        }
        for v in [&mut self.col, &mut self.row, &mut self.corner] {
            v.iter_mut().for_each(|b| *b = Mat3::zeros());
        }
    }

    /// Chain `c`'s block-tridiagonal part.
    pub fn chain(&self, c: usize) -> &BlockTridiagonal {
        &self.chains[c]
    }

    /// The block coupling row block `r` to column block `c` (state
    /// indices: chain blocks, then the border), if the pattern has it.
    pub fn block(&self, r: usize, c: usize) -> Option<&Mat3> {
        let p = &self.pattern;
        let n = p.n_chain();
        match (r < n, c < n) {
            (true, true) => {
                let ch = p.chain_of(r);
                let range = p.chain_range(ch);
                let chain = &self.chains[ch];
                let j = r - range.start;
                if !range.contains(&c) {
                    None
                } else if c == r {
                    Some(&chain.diag[j])
                } else if c + 1 == r {
                    Some(&chain.lower[j])
                } else if c == r + 1 {
                    Some(&chain.upper[j])
                } else {
                    None
                }
            }
            (true, false) => p.link_index(c - n, r).map(|k| &self.col[k]),
            (false, true) => p.link_index(r - n, c).map(|k| &self.row[k]),
            (false, false) => p.corner_index(r - n, c - n).map(|k| &self.corner[k]),
        }
    }

    /// The block coupling row block `r` to column block `c`, to add into.
    /// A block outside the pattern is a programming error (the model's
    /// Jacobian and its layout disagree), as in the chain's own matrix.
    pub fn block_mut(&mut self, r: usize, c: usize) -> &mut Mat3 {
        // Disjoint fields: the pattern is read while a block is lent.
        let p = &self.pattern;
        let n = p.n_chain();
        let missing = || -> ! { panic!("block ({r}, {c}) is not in the network's pattern") };
        match (r < n, c < n) {
            (true, true) => {
                let ch = p.chain_of(r);
                let range = p.chain_range(ch);
                let chain = &mut self.chains[ch];
                let j = r - range.start;
                if !range.contains(&c) {
                    missing()
                } else if c == r {
                    &mut chain.diag[j]
                } else if c + 1 == r {
                    &mut chain.lower[j]
                } else if c == r + 1 {
                    &mut chain.upper[j]
                } else {
                    missing()
                }
            }
            (true, false) => match p.link_index(c - n, r) {
                Some(k) => &mut self.col[k],
                None => missing(),
            },
            (false, true) => match p.link_index(r - n, c) {
                Some(k) => &mut self.row[k],
                None => missing(),
            },
            (false, false) => match p.corner_index(r - n, c - n) {
                Some(k) => &mut self.corner[k],
                None => missing(),
            },
        }
    }

    /// Zero every block, taking `pattern` (reusing the storage when it is
    /// the pattern already held).
    pub fn reset(&mut self, pattern: &Arc<Pattern>) {
        if Arc::ptr_eq(&self.pattern, pattern) {
            self.set_zero();
        } else {
            *self = NetworkMatrix::zeros(Arc::clone(pattern));
        }
    }

    /// `out = self * x`.
    pub fn mul_vec(&self, x: &[Vec3], out: &mut [Vec3]) {
        let p = &self.pattern;
        let n = p.n_chain();
        for (c, chain) in self.chains.iter().enumerate() {
            let range = p.chain_range(c);
            chain.mul_vec(&x[range.clone()], &mut out[range]);
        }
        out[n..].iter_mut().for_each(|o| *o = Vec3::zeros());
        for (k, &(e, i)) in p.links().iter().enumerate() {
            out[i] += self.col[k] * x[n + e];
            out[n + e] += self.row[k] * x[i];
        }
        for (k, &(e, f)) in p.corner().iter().enumerate() {
            out[n + e] += self.corner[k] * x[n + f];
        }
    }

    /// `self = I - s1 * a1 - s2 * a2`, the Newton matrix of a stage; `a1`
    /// and `a2` have one pattern, which `self` takes.
    pub fn set_identity_minus(&mut self, s1: f64, a1: &NetworkMatrix, s2: f64, a2: &NetworkMatrix) {
        self.pattern = Arc::clone(&a1.pattern);
        self.chains.resize_with(a1.chains.len(), Default::default);
        for ((out, x), y) in self.chains.iter_mut().zip(&a1.chains).zip(&a2.chains) {
            out.set_identity_minus(s1, x, s2, y);
        }
        let combine = |out: &mut Vec<Mat3>, x: &[Mat3], y: &[Mat3]| {
            out.clear();
            out.extend(x.iter().zip(y).map(|(x, y)| -(x * s1) - y * s2));
        };
        combine(&mut self.col, &a1.col, &a2.col);
        combine(&mut self.row, &a1.row, &a2.row);
        combine(&mut self.corner, &a1.corner, &a2.corner);
        for (k, &(e, f)) in self.pattern.corner().iter().enumerate() {
            if e == f {
                self.corner[k] += Mat3::identity();
            }
        }
    }

    /// The link blocks `B` and `C`, and the corner, for the factorisation.
    pub(crate) fn parts(&self) -> (&[BlockTridiagonal], &[Mat3], &[Mat3], &[Mat3]) {
        (&self.chains, &self.col, &self.row, &self.corner)
    }
}

/// The implicit integrator's view (tether-model's `Sdirk4<NetworkMatrix>`).
impl NewtonMatrix for NetworkMatrix {
    type Lu = NetworkLu;

    fn mul_vec(&self, x: &[Vec3], out: &mut [Vec3]) {
        NetworkMatrix::mul_vec(self, x, out)
    }

    fn set_identity_minus(&mut self, s1: f64, a1: &Self, s2: f64, a2: &Self) {
        NetworkMatrix::set_identity_minus(self, s1, a1, s2, a2)
    }

    fn factor_into(&self, lu: &mut NetworkLu) -> Result<(), SingularBlock> {
        lu.factor(self)
    }

    fn solve_with(lu: &NetworkLu, rhs: &mut [Vec3]) {
        lu.solve(rhs)
    }

    fn flat_shape(&self) -> (usize, usize) {
        (self.pattern.n_chain(), self.pattern.n_border())
    }

    /// The chains' lower, diagonal and upper blocks chain by chain, then
    /// `B`, `C` and the corner, each block column-major.
    fn to_flat(&self) -> Vec<f64> {
        let chains = self
            .chains
            .iter()
            .flat_map(|c| [&c.lower, &c.diag, &c.upper]);
        chains
            .chain([&self.col, &self.row, &self.corner])
            .flat_map(|blocks| blocks.iter().flat_map(|b| b.iter().copied()))
            .collect()
    }

    /// The pattern is this matrix's own (the network's layout, which a
    /// saved state does not carry): `shape` and the length of `data` must
    /// match it.
    fn load_flat(&mut self, shape: (usize, usize), data: &[f64]) -> bool {
        let blocks = 3 * self.pattern.n_chain()
            + 2 * self.pattern.links().len()
            + self.pattern.corner().len();
        if shape != self.flat_shape() || Some(data.len()) != blocks.checked_mul(9) {
            return false;
        }
        let mut from = data.chunks_exact(9).map(Mat3::from_column_slice);
        let chains = self
            .chains
            .iter_mut()
            .flat_map(|c| [&mut c.lower, &mut c.diag, &mut c.upper]);
        for part in chains.chain([&mut self.col, &mut self.row, &mut self.corner]) {
            for (b, f) in part.iter_mut().zip(from.by_ref()) {
                *b = f;
            }
        }
        true
    }
}

#[cfg(test)]
mod tests;
