//! Every lowest mode, none missing: Krylov-Schur runs on the shift-invert
//! operator `T = (A - sigma)^-1` (module [`super::shift_invert`]), each
//! deflated of the invariant subspace that the runs before it found, until
//! a run finds nothing more among the wanted modes.
//!
//! ## Why one run is not enough
//!
//! A single-vector Krylov iteration sees, of an eigenvalue with two
//! eigenvectors, only the one direction its start vector picks: the
//! hanging cable's swings in x and in y, and the lateral string modes of a
//! straight line in and out of the orbit plane (1e-4 apart on the rigid
//! case), come back as one mode, the partner only through round-off if at
//! all. Asked for more than 12 modes, one run missed such partners
//! (measured at 16 modes on the hanging cable, 24 on the rigid case).
//!
//! ## Deflation
//!
//! Let `Q` be an orthonormal basis of the real invariant subspace of the
//! pairs found so far (the real and imaginary parts of their vectors) and
//! `P = 1 - Q Q^T`. The deflated operator `P T P` ([`Deflated`]) has the
//! eigenvalues of `T` that `Q` does not hold, and 0 on `Q`: in the basis
//! `[Q, Q_perp]`, `T = [[R, X], [0, B]]` and `P T P = [[0, 0], [0, B]]`.
//! A run on it, from a new start vector, finds the largest of the rest,
//! the partner of a degenerate pair among them: its own start vector has a
//! component along it. Each run asks for at most [`CHUNK`] eigenvalues,
//! where faer's subspace of 64 is cheap to restart.
//!
//! ## When it stops
//!
//! Every eigenvalue `lambda` with `|lambda| <= w`, for `w` the magnitude
//! of the `modes`-th mode found, has `|mu| = 1 / |lambda - sigma| >= 1 /
//! (w + |sigma|)` ([`Wanted::bound`]). The iteration stops when a deflated
//! run's verified pairs all lie below that bound: the deflated operator's
//! largest eigenvalues, which a Krylov-Schur run converges first, are
//! then none of the wanted ones. (The undeflated first run alone cannot
//! say so: the textbook count, Sylvester's inertia of `K - w^2 M`, needs a
//! symmetric pencil, and the orbiting tether's is not one: the Coriolis
//! terms are gyroscopic and the Hill frame's radial stiffness is
//! negative.)
//!
//! ## Eigenvectors
//!
//! A deflated run's vectors are those of `P T P`, not of `T`. When a
//! deflated run found any wanted mode, the pairs are recomputed by a
//! Rayleigh-Ritz projection of `T` on the whole subspace found, which is
//! invariant (`T z = mu z + Q Q^T T z` for a vector `z` of `P T P`):
//! every eigenpair of `T` in it, degenerate ones included, each checked
//! against `T` itself ([`RITZ_BOUND`]). When only the first run gave
//! wanted modes (the usual case up to 12 modes) its pairs are returned as
//! they are.
//!
//! ## Limits
//!
//! Checked against the dense decomposition (module `modes` tests) for up
//! to 48 modes on the default orbit, rigid ends with a tension reel and the
//! hanging cable at 20 segments, the first two at 100 and the default at
//! 400: every eigenvalue within 1e-7, none missing. On the hanging cable
//! at 100 segments one mode of an exactly repeated swing pair (the 20th
//! in-plane, 452 rad/s) comes 1.9e-6 off. `super::modes_outputs`
//! decomposes meshes up to 100 segments densely beyond 12 modes.

use super::shift_invert::{krylov_schur, verified, Apply, Eigenpairs};
use faer::{c64, Mat};
use nalgebra::Complex;

/// The most eigenvalues one Krylov-Schur run is asked for (faer's subspace
/// is then its minimum of 64).
pub const CHUNK: usize = 32;

/// The eigenvalues a run is asked for once every wanted mode is in hand:
/// enough that the largest of the rest is among them.
pub const CHECK: usize = 8;

/// What the caller needs: the lowest `modes` modes of `A`, from the
/// eigenvalues `mu` of `(A - sigma)^-1`, leaving out neutral motions.
#[derive(Clone, Copy, Debug)]
pub struct Wanted {
    /// Modes (one per complex-conjugate pair or real eigenvalue).
    pub modes: usize,
    /// The shift (1/s).
    pub sigma: f64,
    /// Eigenvalues `lambda` with `|lambda|` at most this (1/s) are neutral
    /// motions, not modes.
    pub neutral: f64,
}

impl Wanted {
    /// The least `|mu|` of every eigenvalue at or below the `modes`-th mode
    /// among `values`, `1 / (w + |sigma|)` (s); `None` while `values` hold
    /// fewer modes.
    pub fn bound(&self, values: &[Complex<f64>]) -> Option<f64> {
        let one = Complex::new(1.0, 0.0);
        let mut w: Vec<f64> = values
            .iter()
            .map(|&mu| one / mu + self.sigma)
            .filter(|l| l.im >= 0.0 && l.norm() > self.neutral)
            .map(|l| l.norm())
            .collect();
        let modes = self.modes.max(1);
        if w.len() < modes {
            return None;
        }
        w.sort_by(f64::total_cmp);
        Some(1.0 / (w[modes - 1] + self.sigma.abs()))
    }

    /// The deflated runs allowed: twice the chunks that the wanted
    /// eigenvalues (both of each pair, and room for neutral motions) fill,
    /// and four more.
    fn rounds(&self) -> u64 {
        4 + 2 * (2 * self.modes + 8).div_ceil(CHUNK) as u64
    }
}

/// Orthonormal real vectors.
#[derive(Debug, Default)]
struct Orthonormal(Vec<Vec<f64>>);

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

impl Orthonormal {
    /// `x - Q Q^T x`.
    fn project_out(&self, x: &mut [f64]) {
        for q in &self.0 {
            let c = dot(q, x);
            x.iter_mut().zip(q).for_each(|(v, q)| *v -= c * q);
        }
    }

    /// Add `x` (Gram-Schmidt twice; a vector that is, to 1e-8, in the span
    /// already adds nothing): whether it added a dimension.
    fn push(&mut self, mut x: Vec<f64>) -> bool {
        let scale = dot(&x, &x).sqrt();
        if scale == 0.0 {
            return false;
        }
        self.project_out(&mut x);
        self.project_out(&mut x);
        let norm = dot(&x, &x).sqrt();
        if norm > 1e-8 * scale {
            x.iter_mut().for_each(|v| *v /= norm);
            self.0.push(x);
            true
        } else {
            false
        }
    }

    /// Add the real and imaginary parts of the vectors of `pairs`: the
    /// eigenvalues whose vectors added to the span, a complex pair's two
    /// with the first of them. A repeated eigenvalue that came with its
    /// twin's vector ([`verified`]) adds nothing; its partner's direction
    /// is still to be found.
    fn extend(&mut self, (values, vectors): &Eigenpairs) -> Vec<Complex<f64>> {
        let mut added = Vec::new();
        for (mu, v) in values.iter().zip(vectors) {
            if mu.im < 0.0 {
                continue;
            }
            let re = self.push(v.iter().map(|z| z.re).collect());
            let im = mu.im > 0.0 && self.push(v.iter().map(|z| z.im).collect());
            if re || im {
                added.push(*mu);
                if mu.im > 0.0 {
                    added.push(mu.conj());
                }
            }
        }
        added
    }
}

/// `P T P` for `P = 1 - Q Q^T` (module docs).
#[derive(Debug)]
struct Deflated<'a, T: Apply> {
    op: &'a T,
    space: &'a Orthonormal,
}

impl<T: Apply> Apply for Deflated<'_, T> {
    fn dim(&self) -> usize {
        self.op.dim()
    }
    fn apply_to(&self, x: &[f64]) -> Vec<f64> {
        let mut y = x.to_vec();
        self.space.project_out(&mut y);
        let mut z = self.op.apply_to(&y);
        self.space.project_out(&mut z);
        z
    }
}

/// The eigenpairs of the small dense matrix `h`, every vector good: a
/// vector with `|h y - mu y| > 1e-10 |mu| |y|` (faer computes the vectors
/// from the Schur form, dividing by the difference of two eigenvalues: the
/// second vector of an exactly repeated eigenvalue comes back wrong, with
/// relative residuals of 1e-1 to 1e2 measured on the hanging cable's
/// swings in x and y) is replaced, with the rest of its cluster (the
/// eigenvalues within 1e-6 of it), by the right singular vectors of the
/// cluster's smallest singular values of `h - mu`: the null space of a
/// semisimple repeated eigenvalue, which a Rayleigh quotient each turns
/// into eigenpairs.
fn small_eigenpairs(h: &Mat<f64>) -> Result<Eigenpairs, String> {
    let k = h.nrows();
    let eigen = h.eigen().map_err(|e| {
        format!("the Rayleigh-Ritz matrix of {k} Krylov vectors has no eigen-decomposition ({e:?})")
    })?;
    let mut values: Vec<Complex<f64>> = (0..k)
        .map(|j| Complex::new(eigen.S()[j].re, eigen.S()[j].im))
        .collect();
    let mut vectors: Vec<Vec<Complex<f64>>> = (0..k)
        .map(|j| {
            (0..k)
                .map(|i| Complex::new(eigen.U()[(i, j)].re, eigen.U()[(i, j)].im))
                .collect()
        })
        .collect();
    let mut done = vec![false; k];
    for j in 0..k {
        if done[j] || small_residual(h, values[j], &vectors[j]) <= 1e-10 {
            continue;
        }
        let mu = values[j];
        let cluster: Vec<usize> = (0..k)
            .filter(|&i| !done[i] && (values[i] - mu).norm() <= 1e-6 * mu.norm())
            .collect();
        let (nus, zs) = repeated(h, mu, cluster.len())?;
        for ((&i, nu), z) in cluster.iter().zip(nus).zip(zs) {
            values[i] = nu;
            vectors[i] = z;
            done[i] = true;
        }
    }
    Ok((values, vectors))
}

/// `h y` for a real `h` and a complex `y`.
fn mat_vec(h: &Mat<f64>, y: &[Complex<f64>]) -> Vec<Complex<f64>> {
    (0..h.nrows())
        .map(|i| (0..h.ncols()).map(|j| y[j] * h[(i, j)]).sum())
        .collect()
}

/// `|h y - mu y| / (|mu| |y|)`.
fn small_residual(h: &Mat<f64>, mu: Complex<f64>, y: &[Complex<f64>]) -> f64 {
    let hy = mat_vec(h, y);
    let r: f64 = hy.iter().zip(y).map(|(a, b)| (a - mu * b).norm_sqr()).sum();
    let n: f64 = y.iter().map(|b| b.norm_sqr()).sum();
    (r / n).sqrt() / mu.norm()
}

/// The `m` eigenpairs of `h` of the cluster at `mu` ([`small_eigenpairs`]):
/// the right singular vectors `Y` of the `m` smallest singular values of
/// `h - mu`, and the eigenpairs of `Y^H h Y` where their vectors are good,
/// else each singular vector with its Rayleigh quotient (a semisimple
/// repeated eigenvalue: `Y^H h Y` is `mu` times the identity).
fn repeated(h: &Mat<f64>, mu: Complex<f64>, m: usize) -> Result<Eigenpairs, String> {
    let k = h.nrows();
    let shifted = Mat::<c64>::from_fn(k, k, |r, c| {
        let d = if r == c { mu } else { Complex::new(0.0, 0.0) };
        c64::new(h[(r, c)] - d.re, -d.im)
    });
    let svd = shifted
        .svd()
        .map_err(|e| format!("the SVD of a {k} x {k} Rayleigh-Ritz matrix failed ({e:?})"))?;
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by(|&a, &b| svd.S()[a].re.total_cmp(&svd.S()[b].re));
    let y: Vec<Vec<Complex<f64>>> = order[..m]
        .iter()
        .map(|&col| {
            (0..k)
                .map(|r| Complex::new(svd.V()[(r, col)].re, svd.V()[(r, col)].im))
                .collect()
        })
        .collect();
    let hy: Vec<Vec<Complex<f64>>> = y.iter().map(|v| mat_vec(h, v)).collect();
    let g = Mat::<c64>::from_fn(m, m, |a, b| {
        let z: Complex<f64> = y[a].iter().zip(&hy[b]).map(|(u, w)| u.conj() * w).sum();
        c64::new(z.re, z.im)
    });
    let small = g.eigen().ok();
    Ok((0..m)
        .map(|slot| {
            let from_g = small.as_ref().map(|e| {
                let nu = Complex::new(e.S()[slot].re, e.S()[slot].im);
                let z: Vec<Complex<f64>> = (0..k)
                    .map(|r| {
                        (0..m)
                            .map(|a| {
                                let c = e.U()[(a, slot)];
                                y[a][r] * Complex::new(c.re, c.im)
                            })
                            .sum()
                    })
                    .collect();
                (nu, z)
            });
            match from_g {
                Some((nu, z)) if small_residual(h, nu, &z) <= 1e-10 => (nu, z),
                _ => {
                    let q: Complex<f64> = y[slot]
                        .iter()
                        .zip(&hy[slot])
                        .map(|(a, b)| a.conj() * b)
                        .sum();
                    (q, y[slot].clone())
                }
            }
        })
        .unzip())
}

/// The largest Krylov subspace dimension faer 0.24's `partial_eigen`
/// uses when asked for `asked` with `count` eigenvalues of an `n`-state
/// operator: at least `max(64, 2 count)`, at most `n`.
fn subspace(asked: usize, count: usize, n: usize) -> usize {
    asked.max(64).max(2 * count).min(n)
}

/// The conjugate of each complex pair whose conjugate `pairs` lack (exact
/// for a real operator), so that a mode found only as `lambda` with
/// `Im < 0` is not lost once its real subspace is deflated.
fn with_conjugates((mut values, mut vectors): Eigenpairs) -> Eigenpairs {
    for k in 0..values.len() {
        let c = values[k].conj();
        if values[k].im != 0.0 && !values.iter().any(|v| (v - c).norm() <= 1e-9 * c.norm()) {
            values.push(c);
            vectors.push(vectors[k].iter().map(|z| z.conj()).collect());
        }
    }
    (values, vectors)
}

/// One Krylov-Schur run for `ask` eigenvalues of `op` from start vector
/// `start`: the pairs that are eigenpairs of `op` (relative residual at
/// most `sqrt(tolerance)`) and their conjugates.
fn run<T: Apply>(op: &T, ask: usize, tolerance: f64, start: u64) -> Result<Eigenpairs, String> {
    let n = op.dim();
    let ask = ask.min(n);
    let max_dim = subspace(3 * ask / 2 + 8, ask, n);
    let (values, vectors) = krylov_schur(op, ask, max_dim, tolerance, start)?;
    Ok(with_conjugates(verified(
        op,
        values,
        vectors,
        tolerance.sqrt(),
    )))
}

/// The relative residual a Rayleigh-Ritz pair may have. The subspace is
/// made of pairs each within 1e-5 of an eigenpair ([`verified`]), and the
/// Ritz values of a nearly invariant subspace are not invented the way a
/// Krylov-Schur run's unconverged pairs are (their residuals, 2e-2 to 0.9
/// of |mu|, are what the check is for). The second mode of a nearly
/// degenerate pair (the rigid case's string modes in and out of the
/// plane, 1e-5 apart) comes at residuals up to 8e-5, its eigenvalue still
/// within 1.2e-9 of the dense decomposition's (measured at 100 segments).
const RITZ_BOUND: f64 = 1e-3;

/// Steps of subspace iteration before the Rayleigh-Ritz projection.
const REFINEMENT: usize = 2;

/// The eigenpairs of `op` in the span of `space` (Rayleigh-Ritz) after
/// [`REFINEMENT`] steps of subspace iteration (`Q <- orth(op Q)`), each
/// checked against `op` (relative residual at most `bound`).
///
/// The space found is the dominant invariant subspace of `op` only to the
/// accuracy of the vectors that make it up, and faer's vectors of a nearly
/// degenerate pair are poor (relative residuals up to 4e-6 measured, on the
/// rigid case's string pairs 1e-5 apart, beside 1e-12 for the others).
/// Each step of subspace iteration shrinks the components outside the
/// subspace by the ratio of the largest eigenvalue outside to the least
/// inside. Measured on the rigid case at 100 segments, with [`RITZ_BOUND`]:
/// no step, 2 and 6 steps all leave the second mode of some nearly
/// degenerate pairs at residuals of 1e-5 to 8e-5 (that mixing stays
/// inside the subspace); 2 steps give the fewest such.
fn rayleigh_ritz<T: Apply>(op: &T, space: &Orthonormal, bound: f64) -> Result<Eigenpairs, String> {
    let mut refined = Orthonormal(space.0.clone());
    for _ in 0..REFINEMENT {
        let mut next = Orthonormal::default();
        for v in &refined.0 {
            next.push(op.apply_to(v));
        }
        refined = next;
    }
    let q = &refined.0;
    let k = q.len();
    let images: Vec<Vec<f64>> = q.iter().map(|v| op.apply_to(v)).collect();
    let h = Mat::<f64>::from_fn(k, k, |i, j| dot(&q[i], &images[j]));
    let (values, small) = small_eigenpairs(&h)?;
    let n = op.dim();
    let vectors: Vec<Vec<Complex<f64>>> = small
        .iter()
        .map(|y| {
            let mut v = vec![Complex::new(0.0, 0.0); n];
            for (qi, c) in q.iter().zip(y) {
                v.iter_mut().zip(qi).for_each(|(v, x)| *v += c * x);
            }
            v
        })
        .collect();
    Ok(verified(op, values, vectors, bound))
}

/// The eigenvalues of largest magnitude of `op` (the shift-invert
/// operator), with eigenvectors, that hold every one of the `wanted`
/// modes (module docs), or why not.
pub(super) fn largest<T: Apply>(
    op: &T,
    wanted: &Wanted,
    tolerance: f64,
) -> Result<Eigenpairs, String> {
    let n = op.dim();
    let first = run(op, (2 * wanted.modes + 8).min(CHUNK), tolerance, 0)?;
    let mut space = Orthonormal::default();
    let mut values = space.extend(&first);
    let mut later = false;
    for start in 1..=wanted.rounds() {
        if space.0.len() + 2 > n {
            break;
        }
        let bound = wanted.bound(&values);
        let deflated = Deflated { op, space: &space };
        // With the wanted modes all in hand, a few of the largest left
        // tell whether one is missing.
        let ask = if bound.is_some() { CHECK } else { CHUNK };
        let pairs = run(&deflated, ask, tolerance, start)?;
        let vals = &pairs.0;
        let found_wanted = vals.iter().any(|mu| bound.is_none_or(|b| mu.norm() >= b));
        if !found_wanted && !vals.is_empty() {
            space.extend(&pairs);
            return if later {
                rayleigh_ritz(op, &space, RITZ_BOUND)
            } else {
                Ok(first)
            };
        }
        later |= found_wanted;
        let added = space.extend(&pairs);
        values.extend(added);
    }
    if space.0.len() + 2 > n {
        // The whole spectrum is found.
        return if later {
            rayleigh_ritz(op, &space, RITZ_BOUND)
        } else {
            Ok(first)
        };
    }
    Err(format!(
        "the deflated Krylov-Schur iteration on {n} states did not find all of the lowest {} modes in {} runs \
         (a deflated run kept finding more)",
        wanted.modes,
        wanted.rounds() + 1
    ))
}
