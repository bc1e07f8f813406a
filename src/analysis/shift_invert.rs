//! The lowest and the fastest modes of a long tether without a dense
//! matrix: Krylov-Schur iteration (faer's `partial_eigen`) on two
//! matrix-free operators of the reduced state matrix `A = S P J V`
//! (module [`super::linear`]), each applied in O(N):
//!
//! - [`ShiftInvert`], `(A - sigma)^-1`, whose largest eigenvalues are the
//!   modes nearest `sigma`: one bordered block-tridiagonal solve per
//!   application;
//! - [`Product`], `A` itself (for checks: its largest eigenvalues, the
//!   fastest modes, cluster too tightly for a Krylov iteration to resolve
//!   in reasonable time; [`fastest_estimate`] estimates the fastest).
//!
//! ## The shifted solve
//!
//! `(A - sigma) y = b` for the reduced state `y` is, with `x = V y` the
//! whole first-order state `(u, v)` and `c = (c_q, c_p)` the uniform
//! translation that `P` removes:
//!
//! ```text
//! v - sigma u - T c_q = (V b)_q = beta
//! K u + D v - sigma v - T c_p = (V b)_p = gamma
//! C_qq u = 0,   C_pq u + C_pp v = 0          (x keeps the CM)
//! ```
//!
//! with `K = da/dq`, `D = da/dp`. Eliminating `v = sigma u + T c_q + beta`
//! leaves, in the unknowns `u`, `c_q`, `c_p`,
//!
//! ```text
//! (K + sigma D - sigma^2) u + (D - sigma) T c_q - T c_p = gamma - (D - sigma) beta
//! (C_pq + sigma C_pp) u + c_q = -C_pp beta
//! C_qq u = 0
//! ```
//!
//! a block-tridiagonal chain bordered by the reel and attitude blocks and
//! two more blocks, `c_q` and `c_p`, whose rows (the CM) and columns (a
//! translation of every node) are dense: the solver's
//! [`BorderedMatrix`], factored once. Components that are not
//! coordinates (the reference point, a prescribed A, the reel block's
//! unused slots) get an identity row and column.
//!
//! The shift ([`shift`]) is real and negative, below every mode of
//! interest but not zero, so that a neutral motion (a free spin about the
//! tether line) does not make the solve singular; its eigenvalue is then
//! among the largest of the inverse and is found, and dropped, first.

use super::linear::{Block, Jacobian, Reduction};
use crate::solver::{BorderedLu, BorderedMatrix, Mat3, Vec3};
use dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::matrix_free::eigen::{partial_eigen, partial_eigen_scratch, PartialEigenParams};
use faer::matrix_free::LinOp;
use faer::{c64, Col, Mat, MatMut, MatRef, Par};
use nalgebra::Complex;

/// Eigenvalues (1/s) and their eigenvectors (over the reduced state).
pub type Eigenpairs = (Vec<Complex<f64>>, Vec<Vec<Complex<f64>>>);

/// The shift of the inverse iteration (1/s) under uniform gravity; in
/// orbit it is half the orbit rate below zero ([`shift`]).
pub const SHIFT: f64 = -1e-6;

/// The shift for a system whose frame turns at `omega` (1/s): `-omega / 2`
/// in orbit, below every mode (the slowest, the librations and a slow
/// attitude, are at `omega` or near it) and far enough from a neutral
/// motion at zero that the inverse's largest eigenvalue, `2 / omega`,
/// does not swamp the others' accuracy (with `-1e-6` 1/s it did: 1.5e-7
/// relative on a slow attitude mode); [`SHIFT`] under uniform gravity.
pub fn shift(omega: f64) -> f64 {
    if omega > 0.0 {
        -0.5 * omega
    } else {
        SHIFT
    }
}

/// Which components of each state block are coordinates.
fn coordinate_slots(basis: &Reduction, blocks: usize) -> Vec<[bool; 3]> {
    let mut slots = vec![[false; 3]; blocks];
    for c in &basis.full {
        slots[c.block][c.axis] = true;
    }
    slots
}

/// Block vectors (one 3-vector per state block) of a whole first-order
/// vector's displacements and rates.
fn to_blocks(basis: &Reduction, x: &[f64], blocks: usize) -> (Vec<Vec3>, Vec<Vec3>) {
    let nf = basis.full.len();
    let (mut q, mut p) = (vec![Vec3::zeros(); blocks], vec![Vec3::zeros(); blocks]);
    for (k, c) in basis.full.iter().enumerate() {
        q[c.block][c.axis] = x[k];
        p[c.block][c.axis] = x[nf + k];
    }
    (q, p)
}

/// `(A - sigma)^-1`, factored.
#[derive(Debug)]
pub struct ShiftInvert<'a> {
    basis: &'a Reduction,
    da_dp: &'a BorderedMatrix,
    lu: BorderedLu,
    sigma: f64,
    slots: Vec<[bool; 3]>,
    /// The blocks of `c_q` and `c_p` in the bordered system (when free).
    translation: Option<(usize, usize)>,
}

impl<'a> ShiftInvert<'a> {
    /// Assemble and factor the shifted system (module docs).
    pub fn new(basis: &'a Reduction, jac: &'a Jacobian, sigma: f64) -> Result<Self, String> {
        let blocks = jac.da_dq.len();
        let slots = coordinate_slots(basis, blocks);
        let n_chain = jac.da_dq.n_chain();
        let n_extra = jac.da_dq.n_extra();
        let translation = basis.constraint.as_ref().map(|_| (blocks, blocks + 1));
        let mut m = BorderedMatrix::default();
        m.resize_zeroed(n_chain, n_extra + if translation.is_some() { 2 } else { 0 });
        for r in 0..blocks {
            for (c, k) in jac.da_dq.row_entries(r) {
                let d = jac.da_dp.block(r, c);
                let mut blk = k + d * sigma;
                if r == c {
                    blk -= Mat3::identity() * (sigma * sigma);
                }
                *m.block_mut(r, c) = blk;
            }
        }
        if let (Some((eq, ep)), Some(c)) = (translation, &basis.constraint) {
            translation_blocks(basis, jac, &mut m, sigma, c, eq, ep);
        }
        for r in 0..m.len() {
            for (col, _) in m.row_entries(r) {
                let blk = m.block_mut(r, col);
                for a in 0..3 {
                    for b in 0..3 {
                        let row_ok = r >= blocks || slots[r][a];
                        let col_ok = col >= blocks || slots[col][b];
                        if !(row_ok && col_ok) {
                            blk[(a, b)] = if r == col && a == b { 1.0 } else { 0.0 };
                        }
                    }
                }
            }
        }
        let mut lu = BorderedLu::default();
        lu.factor(&m)
            .map_err(|e| format!("the shifted state matrix is singular ({e:?})"))?;
        Ok(ShiftInvert {
            basis,
            da_dp: &jac.da_dp,
            lu,
            sigma,
            slots,
            translation,
        })
    }

    /// `y = (A - sigma)^-1 b`.
    pub fn solve(&self, b: &[f64]) -> Vec<f64> {
        let basis = self.basis;
        let blocks = self.slots.len();
        let x = basis.expand(b);
        let (beta, gamma) = to_blocks(basis, &x, blocks);
        let mut d_beta = vec![Vec3::zeros(); blocks];
        self.da_dp.mul_vec(&beta, &mut d_beta);
        let extra = if self.translation.is_some() { 2 } else { 0 };
        let mut rhs = vec![Vec3::zeros(); blocks + extra];
        for r in 0..blocks {
            for a in 0..3 {
                if self.slots[r][a] {
                    rhs[r][a] = gamma[r][a] - d_beta[r][a] + self.sigma * beta[r][a];
                }
            }
        }
        if let (Some((eq, _)), Some(c)) = (self.translation, &basis.constraint) {
            let nf = basis.full.len();
            for i in 0..3 {
                rhs[eq][i] = -(0..nf).map(|k| c[(3 + i, nf + k)] * x[k]).sum::<f64>();
            }
        }
        self.lu.solve(&mut rhs);
        let c_q = self.translation.map_or(Vec3::zeros(), |(eq, _)| rhs[eq]);
        let nf = basis.full.len();
        let mut whole = vec![0.0; 2 * nf];
        for (k, coord) in basis.full.iter().enumerate() {
            let u = rhs[coord.block][coord.axis];
            let shift = match coord.kind {
                Block::Node(_) => c_q[coord.axis],
                _ => 0.0,
            };
            whole[k] = u;
            whole[nf + k] = self.sigma * u + shift + beta[coord.block][coord.axis];
        }
        basis.select(&whole)
    }
}

/// Fill the rows and columns of the translation blocks `eq` (`c_q`: its
/// column `(D - sigma) T`, its row the CM's rate) and `ep` (`c_p`: its
/// column `-T`, its row the CM's displacement) of the shifted system `m`.
fn translation_blocks(
    basis: &Reduction,
    jac: &Jacobian,
    m: &mut BorderedMatrix,
    sigma: f64,
    c: &Mat<f64>,
    eq: usize,
    ep: usize,
) {
    let nf = basis.full.len();
    let nodes: Vec<usize> = {
        let mut b: Vec<usize> = basis
            .full
            .iter()
            .filter(|c| matches!(c.kind, Block::Node(_)))
            .map(|c| c.block)
            .collect();
        b.dedup();
        b
    };
    let blocks = jac.da_dq.len();
    for r in 0..blocks {
        let mut col = Mat3::zeros();
        for (j, d) in jac.da_dp.row_entries(r) {
            if nodes.contains(&j) {
                col += d;
            }
        }
        if nodes.contains(&r) {
            col -= Mat3::identity() * sigma;
            *m.block_mut(r, ep) = -Mat3::identity();
        }
        *m.block_mut(r, eq) = col;
    }
    for (k, coord) in basis.full.iter().enumerate() {
        for i in 0..3 {
            m.block_mut(eq, coord.block)[(i, coord.axis)] +=
                c[(3 + i, k)] + sigma * c[(3 + i, nf + k)];
            m.block_mut(ep, coord.block)[(i, coord.axis)] += c[(i, k)];
        }
    }
    *m.block_mut(eq, eq) = Mat3::identity();
}

/// `A` itself, matrix-free: `S P J V y`.
#[derive(Debug)]
pub struct Product<'a> {
    basis: &'a Reduction,
    jac: &'a Jacobian,
}

impl<'a> Product<'a> {
    pub fn new(basis: &'a Reduction, jac: &'a Jacobian) -> Self {
        Product { basis, jac }
    }

    /// `A y`.
    pub fn apply(&self, y: &[f64]) -> Vec<f64> {
        let basis = self.basis;
        let blocks = self.jac.da_dq.len();
        let x = basis.expand(y);
        let (u, v) = to_blocks(basis, &x, blocks);
        let (mut ku, mut dv) = (vec![Vec3::zeros(); blocks], vec![Vec3::zeros(); blocks]);
        self.jac.da_dq.mul_vec(&u, &mut ku);
        self.jac.da_dp.mul_vec(&v, &mut dv);
        let nf = basis.full.len();
        let mut z = vec![0.0; 2 * nf];
        for (k, c) in basis.full.iter().enumerate() {
            z[k] = v[c.block][c.axis];
            z[nf + k] = ku[c.block][c.axis] + dv[c.block][c.axis];
        }
        basis.project(&mut z);
        basis.select(&z)
    }
}

/// A real operator applied column by column.
pub(super) trait Apply: Sync + std::fmt::Debug {
    fn dim(&self) -> usize;
    fn apply_to(&self, x: &[f64]) -> Vec<f64>;
}

impl Apply for ShiftInvert<'_> {
    fn dim(&self) -> usize {
        2 * self.basis.n()
    }
    fn apply_to(&self, x: &[f64]) -> Vec<f64> {
        self.solve(x)
    }
}

/// The operator as faer sees it.
#[derive(Debug)]
struct Operator<'a, T: Apply>(&'a T);

impl<T: Apply> LinOp<f64> for Operator<'_, T> {
    fn apply_scratch(&self, _rhs_ncols: usize, _par: Par) -> StackReq {
        StackReq::EMPTY
    }
    fn nrows(&self) -> usize {
        self.0.dim()
    }
    fn ncols(&self) -> usize {
        self.0.dim()
    }
    fn apply(
        &self,
        mut out: MatMut<'_, f64>,
        rhs: MatRef<'_, f64>,
        _par: Par,
        _stack: &mut MemStack,
    ) {
        for j in 0..rhs.ncols() {
            let x: Vec<f64> = (0..rhs.nrows()).map(|i| rhs[(i, j)]).collect();
            for (i, v) in self.0.apply_to(&x).into_iter().enumerate() {
                out[(i, j)] = v;
            }
        }
    }
    fn conj_apply(
        &self,
        out: MatMut<'_, f64>,
        rhs: MatRef<'_, f64>,
        par: Par,
        stack: &mut MemStack,
    ) {
        self.apply(out, rhs, par, stack)
    }
}

/// The pairs `(mu, v)` of `values` and `vectors` that are eigenpairs of
/// `op`, `|op v - mu v| <= bound |mu| |v|` (with `op` real, the real and
/// imaginary parts of `v` are applied separately), and the repeated
/// eigenvalues of those.
///
/// An exactly repeated eigenvalue (the hanging cable's swings in x and in
/// y) comes back twice with the right value but, the second time, a wrong
/// vector (residual/|mu| 1e-2 to 30 measured: faer computes eigenvectors
/// from the Schur form, which divides by the difference of the two
/// eigenvalues). Such a pair is kept, with the vector of its verified
/// twin: the two modes are one physical motion in two directions.
pub(super) fn verified<T: Apply>(
    op: &T,
    values: Vec<Complex<f64>>,
    vectors: Vec<Vec<Complex<f64>>>,
    bound: f64,
) -> Eigenpairs {
    let good: Vec<bool> = values
        .iter()
        .zip(&vectors)
        .map(|(mu, v)| relative_residual(op, *mu, v) <= bound)
        .collect();
    let twin = |k: usize| {
        (0..values.len())
            .find(|&j| good[j] && (values[j] - values[k]).norm() <= 1e-9 * values[k].norm())
    };
    let kept: Vec<(usize, usize)> = (0..values.len())
        .filter_map(|k| {
            if good[k] {
                Some((k, k))
            } else {
                twin(k).map(|j| (k, j))
            }
        })
        .collect();
    kept.into_iter()
        .map(|(k, j)| (values[k], vectors[j].clone()))
        .unzip()
}

/// `|op v - mu v| / (|mu| |v|)`.
pub(super) fn relative_residual<T: Apply>(op: &T, mu: Complex<f64>, v: &[Complex<f64>]) -> f64 {
    let re: Vec<f64> = v.iter().map(|z| z.re).collect();
    let im: Vec<f64> = v.iter().map(|z| z.im).collect();
    let (a_re, a_im) = (op.apply_to(&re), op.apply_to(&im));
    let (residual, norm) =
        v.iter()
            .zip(a_re.iter().zip(&a_im))
            .fold((0.0, 0.0), |(r, s), (z, (&ar, &ai))| {
                let d = Complex::new(ar, ai) - mu * z;
                (r + d.norm_sqr(), s + z.norm_sqr())
            });
    residual.sqrt() / (mu.norm() * norm.sqrt())
}

/// One run of faer's Krylov-Schur iteration for the `count` eigenvalues of
/// largest magnitude of `op`, with a subspace of at most `max_dim`, from
/// the start vector [`start_vector`] `start`: the pairs it reports
/// converged.
pub(super) fn krylov_schur<T: Apply>(
    op: &T,
    count: usize,
    max_dim: usize,
    tolerance: f64,
    start: u64,
) -> Result<Eigenpairs, String> {
    let n = op.dim();
    let params = PartialEigenParams {
        min_dim: (count + 4).min(n),
        max_dim,
        max_restarts: 200,
        ..PartialEigenParams::default()
    };
    let a = Operator(op);
    let v0 = start_vector(n, start);
    let mut mem = MemBuffer::new(partial_eigen_scratch(&a, count, Par::Seq, params));
    let mut vectors = Mat::<c64>::zeros(n, count);
    let mut values = vec![c64::new(0.0, 0.0); count];
    let info = partial_eigen(
        vectors.as_mut(),
        &mut values,
        &a,
        v0.as_ref(),
        tolerance,
        Par::Seq,
        MemStack::new(&mut mem),
        params,
    );
    let found = info.n_converged_eigen;
    let vals = values[..found]
        .iter()
        .map(|v| Complex::new(v.re, v.im))
        .collect();
    let vecs = (0..found)
        .map(|k| {
            (0..n)
                .map(|i| Complex::new(vectors[(i, k)].re, vectors[(i, k)].im))
                .collect()
        })
        .collect();
    Ok((vals, vecs))
}

/// A unit start vector of `n` components, every one nonzero: `start` 0 is
/// the fixed pattern `1 + (7919 i mod 101) / 101`, others a reproducible
/// pseudo-random vector (a 64-bit linear congruential generator seeded by
/// `start`), independent of the first, so that a deflated run does not
/// start without a component along a degenerate partner (module
/// [`super::deflation`]).
fn start_vector(n: usize, start: u64) -> Col<f64> {
    let mut state = start.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    let mut v0 = Col::<f64>::from_fn(n, |i| {
        if start == 0 {
            1.0 + ((i * 7919) % 101) as f64 / 101.0
        } else {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            // In [0.5, 1.5), with a random sign.
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            if state & 1 == 0 {
                0.5 + u
            } else {
                -0.5 - u
            }
        }
    });
    let norm = v0.norm_l2();
    v0 /= norm;
    v0
}

/// The eigenvalues of `A` nearest the shift `sigma` (1/s), with
/// eigenvectors: every one below the `modes`-th mode's magnitude that is
/// not a neutral motion (|lambda| at most `neutral`, 1/s), and some more
/// (module [`super::deflation`]).
pub fn nearest_shift(
    basis: &Reduction,
    jac: &Jacobian,
    modes: usize,
    sigma: f64,
    neutral: f64,
) -> Result<Eigenpairs, String> {
    let op = ShiftInvert::new(basis, jac, sigma)?;
    let wanted = super::deflation::Wanted {
        modes,
        sigma,
        neutral,
    };
    let (mu, vecs) = super::deflation::largest(&op, &wanted, 1e-10)?;
    let one = Complex::new(1.0, 0.0);
    Ok((mu.iter().map(|m| one / m + sigma).collect(), vecs))
}

/// The fastest eigenvalue of `A`, estimated from the chain's rows: block
/// Gershgorin bounds (block 2-norms, so that the tether's direction does
/// not matter) of the stiffness, `kappa = max_i sum_j |K_ij|`, and at the
/// row of that maximum of the damping, `2 alpha = sum_j |D_ij|`, give
/// `lambda = -alpha + i sqrt(kappa - alpha^2)`. For a uniform chain the
/// bound is the zigzag mode's `omega^2` up to the factor
/// `cos^2(pi / (2 N))`, and Kelvin-Voigt damping is proportional to the
/// axial stiffness, so the estimate errs by up to `(pi / (2 N))^2` (half
/// of it on a lightly damped mode): 2.5e-4 at 100 segments, 2.5e-6 at
/// 1000. A Krylov iteration on `A` does not do
/// better in reasonable time: the fastest eigenvalues cluster
/// (measured: 9 s at 1000 segments for six of them).
pub fn fastest_estimate(basis: &Reduction, jac: &Jacobian) -> Complex<f64> {
    let nodes: Vec<usize> = basis
        .full
        .iter()
        .filter(|c| matches!(c.kind, Block::Node(_)) && c.axis == 0)
        .map(|c| c.block)
        .collect();
    let row_norm = |m: &BorderedMatrix, r: usize| -> f64 {
        m.row_entries(r)
            .into_iter()
            .filter(|(c, _)| nodes.contains(c))
            .map(|(_, b)| spectral_norm(&b))
            .sum()
    };
    let (kappa, row) = nodes
        .iter()
        .map(|&r| (row_norm(&jac.da_dq, r), r))
        .fold((0.0, 0), |best, x| if x.0 > best.0 { x } else { best });
    let alpha = 0.5 * row_norm(&jac.da_dp, row);
    if kappa >= alpha * alpha {
        Complex::new(-alpha, (kappa - alpha * alpha).sqrt())
    } else {
        Complex::new(-alpha - (alpha * alpha - kappa).sqrt(), 0.0)
    }
}

/// The 2-norm of a 3x3 block.
fn spectral_norm(b: &Mat3) -> f64 {
    (b.transpose() * b)
        .symmetric_eigenvalues()
        .max()
        .max(0.0)
        .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::end::End;
    use crate::model::{Params, Simulation};

    /// The shifted solve inverts `A - sigma`: `A y - sigma y = b` for the
    /// matrix-free product `A`, on a free system with rigid ends and a
    /// tension-mode reel (every border block) and on a held A. The bound,
    /// 1e-7 of `b`, is the round-off 1e-16 times the shifted matrix's
    /// condition number, (omega_max / sigma)^2 = 1e9 here; measured 6e-10.
    #[test]
    fn the_shifted_solve_inverts_the_product() {
        let rigid = Params::default().with(|p| {
            p.reel.tension_mode = true;
            p.physics.ends[End::A].body.rigid = true;
            p.physics.ends[End::B].body.rigid = true;
        });
        let held = Params::default().with(|p| p.physics.a_fixed = true);
        for params in [rigid, held] {
            let sim = Simulation::new(&params, 0.0, 0.0, 1e-6).expect("valid");
            let basis = Reduction::new(&sim.system, sim.t, &sim.q, &sim.p);
            let jac = Jacobian::new(&sim.system, sim.t, &sim.q, &sim.p);
            let sigma = -3e-4;
            let op = ShiftInvert::new(&basis, &jac, sigma).expect("regular");
            let b: Vec<f64> = (0..2 * basis.n())
                .map(|i| ((i * 37) % 11) as f64 - 5.0)
                .collect();
            let y = op.solve(&b);
            let ay = Product::new(&basis, &jac).apply(&y);
            let norm = b.iter().map(|x| x * x).sum::<f64>().sqrt();
            let err = ay
                .iter()
                .zip(&y)
                .zip(&b)
                .map(|((a, y), b)| (a - sigma * y - b).powi(2))
                .sum::<f64>()
                .sqrt();
            assert!(err < 1e-7 * norm, "{:e}", err / norm);
        }
    }
}
