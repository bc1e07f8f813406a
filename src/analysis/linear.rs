//! The state matrix of the tether's own equations about its current state.
//!
//! ## Coordinates
//!
//! The simulation's state is in the rotating orbital frame of a reference
//! orbit, and its reference point `q[0]` follows the system's centre of
//! mass (module `model::system`). The linear model takes the CM's orbit as
//! given (the CM orbital frame): `q[0]` and its rate are held, and the
//! coordinates are
//!
//! - the displacements of the tether's nodes (A's attachment, the interior
//!   nodes, B's attachment) in the CM orbital frame, m;
//! - the attitude rotation vector of each rigid end body, rad;
//! - the payout of a tension-mode reel, m (its `y`, `z` slots of the state
//!   block carry nothing and are left out; a reel locked at
//!   `reel.minLength` is left out too);
//!
//! and the state is those displacements followed by their rates.
//!
//! Holding the CM where it is takes three coordinates and their rates out:
//! the node with the largest lumped mass (normally A's) is not a state, its
//! displacement follows from the others through the CM ([`Elimination`]).
//! With `endA.fixed` nothing is eliminated and A's node, which follows its
//! prescribed path, is not a state.
//!
//! ## The Jacobian
//!
//! The accelerations' Jacobian is the one the implicit integrator uses
//! ([`TetherSystem::jacobian`]), completed where the integrator's Newton
//! iteration may simplify ([`TetherSystem::exact_jacobian`]: the J2
//! gradient, the environment forces, the attitude's kinematic terms).
//! Its rows omit the reference point's
//! acceleration, the mass-weighted mean that every node's acceleration
//! carries (a dense coupling, equal in every node row). That term is a
//! uniform translation of all nodes, which is exactly what holding the CM
//! removes: the state matrix is `S P J V`, with `V` the expansion of the
//! reduced state into all coordinates (the eliminated node from the CM
//! constraint `C`), `P = 1 - T C` the projection along the uniform
//! translations `T` onto perturbations that keep the CM, and `S` the
//! selection of the kept coordinates. So the omitted term drops out
//! exactly, and the result is the linearisation of the equations the
//! simulation integrates, not of a simplified copy.
//!
//! The CM's position `sum m_i q_i / M` is taken with the masses of the
//! operating point: a tension-mode reel's payout moves half a segment's
//! mass between A and the next node, a shift of the CM of order
//! `rho l / M` per metre paid out, which the model holds at zero.

use crate::model::end::End;
use crate::model::system::TetherSystem;
use crate::solver::{BorderedMatrix, Vec3};
use faer::Mat;

/// What a block of the simulation's state is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Block {
    /// Node `i` of the tether: 0 is A's attachment, N (the number of
    /// segments) is B's.
    Node(usize),
    /// The payout of a tension-mode reel.
    Reel,
    /// The attitude of a rigid end body.
    Attitude(End),
}

/// One coordinate: component `axis` (0 radial, 1 along-track, 2 normal,
/// or body axis x, y, z for an attitude) of the state block `block` (its
/// index in the simulation's `q`, `p`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Coordinate {
    pub block: usize,
    pub axis: usize,
    pub kind: Block,
}

/// The node held by the centre of mass: its displacement and rate as a
/// linear function of the reduced state.
#[derive(Clone, Debug)]
pub struct Elimination {
    /// The eliminated node's block in the simulation's state.
    pub block: usize,
    /// The index in the full coordinates of its first coordinate.
    pub at: usize,
    /// Its three coordinates: position `x_e = w[0..3] y`, rate `w[3..6] y`
    /// (6 x 2n, for the reduced state `y`).
    pub w: Mat<f64>,
}

/// The coordinates of the linear model and how they make up the whole
/// state: every coordinate (`full`), the kept ones (the state's), the CM
/// constraint and the eliminated node.
#[derive(Clone, Debug)]
pub struct Reduction {
    /// Time of the operating point (s).
    pub t: f64,
    /// Every coordinate, the eliminated node's included.
    pub full: Vec<Coordinate>,
    /// The kept coordinates: state `k < n` is the displacement of
    /// `coordinates[k]`, state `n + k` its rate.
    pub coordinates: Vec<Coordinate>,
    /// The index in `full` of each kept coordinate.
    pub kept: Vec<usize>,
    /// The node that the CM constraint eliminates (none with `endA.fixed`).
    pub eliminated: Option<Elimination>,
    /// The CM constraint `C` (6 x 2 nf; [`cm_constraint`]), when free.
    pub constraint: Option<Mat<f64>>,
}

/// The linear state equation `y' = A y` of the coordinates about the
/// operating point (frozen time: see [`StateMatrix::new`]).
#[derive(Clone, Debug)]
pub struct StateMatrix {
    /// The coordinates.
    pub basis: Reduction,
    /// `A` (2n x 2n): the upper half `[0 1]`, the lower half the
    /// accelerations' Jacobian (1/s^2, 1/s).
    pub a: Mat<f64>,
}

/// The accelerations' Jacobian at the operating point, bordered block
/// tridiagonal over the simulation's state blocks.
#[derive(Clone, Debug, Default)]
pub struct Jacobian {
    /// `da/dq` (1/s^2) and `da/dp` (1/s).
    pub da_dq: BorderedMatrix,
    pub da_dp: BorderedMatrix,
}

impl Jacobian {
    /// [`TetherSystem::exact_jacobian`] at `(t, q, p)`.
    pub fn new(sys: &TetherSystem, t: f64, q: &[Vec3], p: &[Vec3]) -> Self {
        let mut j = Jacobian::default();
        sys.exact_jacobian(t, q, p, &mut j.da_dq, &mut j.da_dp);
        j
    }
}

/// Every coordinate of the state in order, the eliminated node's included.
fn all_coordinates(sys: &TetherSystem) -> Vec<Coordinate> {
    let n = sys.segments();
    let x = sys.extras();
    let first = if sys.a_prescribed() { 2 } else { 1 };
    let mut coords = Vec::new();
    let mut push = |block: usize, axes: usize, kind: Block| {
        coords.extend((0..axes).map(|axis| Coordinate { block, axis, kind }));
    };
    for block in first..=n + 1 {
        push(block, 3, Block::Node(block - 1));
    }
    if let (Some(r), Some(reel)) = (x.reel, sys.tension_reel()) {
        if !reel.locked {
            push(r, 1, Block::Reel);
        }
    }
    for end in End::BOTH {
        if let Some(k) = x.attitude[end] {
            push(k, 3, Block::Attitude(end));
        }
    }
    coords
}

/// The dense first-order Jacobian `[[0, 1], [da/dq, da/dp]]` over
/// `coords` (2 nf x 2 nf).
fn dense_jacobian(
    coords: &[Coordinate],
    da_dq: &BorderedMatrix,
    da_dp: &BorderedMatrix,
) -> Mat<f64> {
    let nf = coords.len();
    let mut index = vec![[usize::MAX; 3]; da_dq.len()];
    for (k, c) in coords.iter().enumerate() {
        index[c.block][c.axis] = k;
    }
    let mut j = Mat::<f64>::zeros(2 * nf, 2 * nf);
    for k in 0..nf {
        j[(k, nf + k)] = 1.0;
    }
    for (row, c) in coords.iter().enumerate() {
        for (jac, offset) in [(da_dq, 0), (da_dp, nf)] {
            for (col_block, blk) in jac.row_entries(c.block) {
                for (b, &col) in index[col_block].iter().enumerate() {
                    if col != usize::MAX {
                        j[(nf + row, offset + col)] = blk[(c.axis, b)];
                    }
                }
            }
        }
    }
    j
}

/// The CM constraint `C` (6 x 2 nf): rows 0..3 the CM's displacement,
/// 3..6 its rate, per unit displacement and rate of each coordinate,
/// relative to the total mass (so that `C T = 1` for the uniform
/// translations `T`). Node columns are the mass fractions; attitude
/// columns (a rigid body's centre sits off its node) are central
/// differences of [`TetherSystem::centre_of_mass`], which is linear in
/// the nodes and smooth in the attitude.
fn cm_constraint(
    sys: &TetherSystem,
    t: f64,
    q: &[Vec3],
    p: &[Vec3],
    coords: &[Coordinate],
) -> Mat<f64> {
    let nf = coords.len();
    let masses = sys.masses(t, q, p);
    let total = masses.total();
    let mut c = Mat::<f64>::zeros(6, 2 * nf);
    let (mut qh, mut ph) = (q.to_vec(), p.to_vec());
    for (k, coord) in coords.iter().enumerate() {
        match coord.kind {
            Block::Node(_) => {
                let w = masses.at(coord.block) / total;
                c[(coord.axis, k)] = w;
                c[(3 + coord.axis, nf + k)] = w;
            }
            Block::Attitude(_) => {
                for (rate, offset) in [(false, 0), (true, nf)] {
                    let (dq, dp) = cm_derivative(sys, t, &mut qh, &mut ph, coord, rate);
                    for i in 0..3 {
                        c[(i, offset + k)] = dq[i];
                        c[(3 + i, offset + k)] = dp[i];
                    }
                }
            }
            Block::Reel => {}
        }
    }
    c
}

/// The derivative of the CM's displacement and rate (each relative to
/// the total mass) with respect to coordinate `coord`'s displacement, or
/// its rate when `rate`: a central difference over 1e-6 rad (the offset of
/// a body's centre is a rotation of its attachment, whose second
/// derivative is of order 1: the truncation error is 1e-12 of the offset).
fn cm_derivative(
    sys: &TetherSystem,
    t: f64,
    q: &mut [Vec3],
    p: &mut [Vec3],
    coord: &Coordinate,
    rate: bool,
) -> (Vec3, Vec3) {
    const H: f64 = 1e-6;
    let at = |x: &mut [Vec3], y: &mut [Vec3], h: f64| {
        let slot = if rate {
            &mut y[coord.block][coord.axis]
        } else {
            &mut x[coord.block][coord.axis]
        };
        let base = *slot;
        *slot = base + h;
        let cm = sys.centre_of_mass(t, x, y);
        let slot = if rate {
            &mut y[coord.block][coord.axis]
        } else {
            &mut x[coord.block][coord.axis]
        };
        *slot = base;
        cm
    };
    let up = at(q, p, H);
    let down = at(q, p, -H);
    ((up.0 - down.0) / (2.0 * H), (up.1 - down.1) / (2.0 * H))
}

impl Reduction {
    /// The coordinates of `sys` at `(t, q, p)`; when A is free, the CM
    /// constraint and the elimination of the heaviest node.
    pub fn new(sys: &TetherSystem, t: f64, q: &[Vec3], p: &[Vec3]) -> Self {
        let full = all_coordinates(sys);
        if sys.a_prescribed() {
            return Reduction {
                t,
                kept: (0..full.len()).collect(),
                coordinates: full.clone(),
                full,
                eliminated: None,
                constraint: None,
            };
        }
        let c = cm_constraint(sys, t, q, p, &full);
        let masses = sys.masses(t, q, p);
        let e = (1..=sys.segments() + 1)
            .max_by(|&a, &b| masses.at(a).total_cmp(&masses.at(b)))
            .unwrap_or(1);
        let nf = full.len();
        let k0 = full.iter().position(|c| c.block == e).unwrap_or(0);
        let kept: Vec<usize> = (0..nf).filter(|k| !(k0..k0 + 3).contains(k)).collect();
        let n = kept.len();
        let weight = c[(0, k0)];
        // x_e = -(1/w) C[0..3, kept] y, v_e = -(1/w) C[3..6, kept] y.
        let w = Mat::<f64>::from_fn(6, 2 * n, |i, r| {
            let col = if r < n { kept[r] } else { nf + kept[r - n] };
            -c[(i, col)] / weight
        });
        Reduction {
            t,
            coordinates: kept.iter().map(|&k| full[k]).collect(),
            kept,
            full,
            eliminated: Some(Elimination {
                block: e,
                at: k0,
                w,
            }),
            constraint: Some(c),
        }
    }

    /// Number of kept coordinates `n` (the state has `2 n`).
    pub fn n(&self) -> usize {
        self.coordinates.len()
    }

    /// The column of the full first-order vector (2 nf) of reduced state
    /// `k` (2 n).
    fn full_column(&self, k: usize) -> usize {
        let n = self.n();
        if k < n {
            self.kept[k]
        } else {
            self.full.len() + self.kept[k - n]
        }
    }

    /// The whole first-order vector (2 nf: displacements, then rates, of
    /// every coordinate) of the reduced state `y` (2 n): `V y`.
    pub fn expand(&self, y: &[f64]) -> Vec<f64> {
        let nf = self.full.len();
        let mut x = vec![0.0; 2 * nf];
        for (k, v) in y.iter().enumerate() {
            x[self.full_column(k)] = *v;
        }
        if let Some(e) = &self.eliminated {
            for i in 0..6 {
                let v: f64 = (0..y.len()).map(|k| e.w[(i, k)] * y[k]).sum();
                x[if i < 3 { e.at + i } else { nf + e.at + i - 3 }] = v;
            }
        }
        x
    }

    /// `P x`: `x` (2 nf) less the uniform translation (of the nodes'
    /// displacements and rates) that its CM's displacement and rate make.
    pub fn project(&self, x: &mut [f64]) {
        let Some(c) = &self.constraint else { return };
        let nf = self.full.len();
        let cx: Vec<f64> = (0..6)
            .map(|i| (0..2 * nf).map(|k| c[(i, k)] * x[k]).sum())
            .collect();
        for (k, coord) in self.full.iter().enumerate() {
            if let Block::Node(_) = coord.kind {
                x[k] -= cx[coord.axis];
                x[nf + k] -= cx[3 + coord.axis];
            }
        }
    }

    /// The kept entries of a whole first-order vector (`S x`).
    pub fn select(&self, x: &[f64]) -> Vec<f64> {
        (0..2 * self.n()).map(|k| x[self.full_column(k)]).collect()
    }
}

impl StateMatrix {
    /// The linearisation of the simulated equations at `(t, q, p)`, with
    /// the inputs, segment lengths and reel in force at `t`.
    ///
    /// Frozen time: the matrix is the Jacobian at this instant, whether or
    /// not the state is an equilibrium. About a relative equilibrium (the
    /// tether at rest in the orbital frame of a circular orbit, the reel
    /// still) it is the exact linear model, valid for all time. Elsewhere
    /// (a libration in progress, a deployment, an eccentric orbit) it
    /// describes perturbations over times short against those on which the
    /// operating point itself changes; its eigenvalues are then the
    /// instantaneous spectrum, not a statement about stability.
    pub fn new(sys: &TetherSystem, t: f64, q: &[Vec3], p: &[Vec3]) -> Self {
        let jac = Jacobian::new(sys, t, q, p);
        let basis = Reduction::new(sys, t, q, p);
        let j = dense_jacobian(&basis.full, &jac.da_dq, &jac.da_dp);
        let a = match (&basis.eliminated, &basis.constraint) {
            (Some(e), Some(c)) => reduce(&basis, &j, c, e),
            _ => j,
        };
        StateMatrix { basis, a }
    }

    /// Number of coordinates `n` (the state has `2 n`).
    pub fn n(&self) -> usize {
        self.basis.n()
    }
}

/// `S P J V` (module docs), densely.
fn reduce(basis: &Reduction, j: &Mat<f64>, c: &Mat<f64>, e: &Elimination) -> Mat<f64> {
    let nf = basis.full.len();
    let n = basis.n();
    let k0 = e.at;
    let e_cols = [k0, k0 + 1, k0 + 2, nf + k0, nf + k0 + 1, nf + k0 + 2];
    let j_kept = Mat::<f64>::from_fn(2 * nf, 2 * n, |r, k| j[(r, basis.full_column(k))]);
    let j_e = Mat::<f64>::from_fn(2 * nf, 6, |r, k| j[(r, e_cols[k])]);
    let jv = &j_kept + &j_e * &e.w;
    // P = 1 - T C: subtract the CM's part as a uniform translation of the
    // nodes (their displacements for rows 0..3 of C, rates for 3..6).
    let cjv = c * &jv;
    let mut pjv = jv;
    for (k, coord) in basis.full.iter().enumerate() {
        if let Block::Node(_) = coord.kind {
            for col in 0..2 * n {
                pjv[(k, col)] -= cjv[(coord.axis, col)];
                pjv[(nf + k, col)] -= cjv[(3 + coord.axis, col)];
            }
        }
    }
    Mat::<f64>::from_fn(2 * n, 2 * n, |r, col| pjv[(basis.full_column(r), col)])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::GravityModel;
    use crate::model::{Params, Simulation};

    /// The state `(q, p)` displaced by `s` times the reduced vector `y`.
    fn displaced(
        lin: &StateMatrix,
        q: &[Vec3],
        p: &[Vec3],
        y: &[f64],
        s: f64,
    ) -> (Vec<Vec3>, Vec<Vec3>) {
        let (mut q, mut p) = (q.to_vec(), p.to_vec());
        let x = lin.basis.expand(y);
        let nf = lin.basis.full.len();
        for (k, c) in lin.basis.full.iter().enumerate() {
            q[c.block][c.axis] += s * x[k];
            p[c.block][c.axis] += s * x[nf + k];
        }
        (q, p)
    }

    /// The state matrix by central differences of the simulated
    /// accelerations, through the same expansion and projection.
    fn finite_difference(sim: &Simulation, lin: &StateMatrix, h_q: f64, h_p: f64) -> Mat<f64> {
        let sys = &sim.system;
        let (t, q, p) = (sim.t, &sim.q, &sim.p);
        let full = all_coordinates(sys);
        let nf = full.len();
        let c = (!sys.a_prescribed()).then(|| cm_constraint(sys, t, q, p, &full));
        let n = lin.n();
        let mut a = Mat::<f64>::zeros(2 * n, 2 * n);
        for col in 0..2 * n {
            let mut y = vec![0.0; 2 * n];
            y[col] = 1.0;
            // Attitudes are perturbed by 1e-5 rad: their nonlinearity is of
            // order 1 per radian.
            let h = match lin.basis.coordinates[col % n].kind {
                Block::Attitude(_) => 1e-5,
                _ if col < n => h_q,
                _ => h_p,
            };
            let rate = |s: f64| {
                let (qs, ps) = displaced(lin, q, p, &y, s);
                let mut acc = vec![Vec3::zeros(); qs.len()];
                sys.acceleration(t, &qs, &ps, &mut acc);
                let mut x = vec![0.0; 2 * nf];
                for (k, f) in full.iter().enumerate() {
                    x[k] = ps[f.block][f.axis];
                    x[nf + k] = acc[f.block][f.axis];
                }
                x
            };
            let (up, down) = (rate(h), rate(-h));
            let mut d: Vec<f64> = up
                .iter()
                .zip(&down)
                .map(|(u, v)| (u - v) / (2.0 * h))
                .collect();
            if let Some(c) = &c {
                let cd: Vec<f64> = (0..6)
                    .map(|i| (0..2 * nf).map(|k| c[(i, k)] * d[k]).sum())
                    .collect();
                for (k, f) in full.iter().enumerate() {
                    if let Block::Node(_) = f.kind {
                        d[k] -= cd[f.axis];
                        d[nf + k] -= cd[3 + f.axis];
                    }
                }
            }
            for (r, coord) in lin.basis.coordinates.iter().enumerate() {
                let k = full.iter().position(|f| f == coord).unwrap();
                a[(r, col)] = d[k];
                a[(n + r, col)] = d[nf + k];
            }
        }
        a
    }

    /// The largest difference between the analytic and the finite-difference
    /// matrix, per column relative to the column's norm.
    fn worst_column_error(params: &Params) -> (f64, usize, usize, f64, f64, f64) {
        let mut sim = Simulation::new(params, 0.0, 0.0, 1e-6).expect("valid");
        sim.set_current(1.0);
        let lin = StateMatrix::new(&sim.system, sim.t, &sim.q, &sim.p);
        let shortest = sim.system.shortest_segment(sim.t, &sim.q, &sim.p);
        let fd = finite_difference(&sim, &lin, 1e-6 * shortest, 1e-3);
        let m = lin.a.nrows();
        let mut worst = (0.0, 0, 0, 0.0, 0.0, 0.0);
        for col in 0..m {
            let norm = (0..m).map(|r| fd[(r, col)].powi(2)).sum::<f64>().sqrt();
            if norm < 1e-15 {
                continue;
            }
            for r in 0..m {
                let e = (lin.a[(r, col)] - fd[(r, col)]).abs() / norm.max(1e-300);
                if e > worst.0 {
                    worst = (e, r, col, norm, lin.a[(r, col)], fd[(r, col)]);
                }
            }
        }
        worst
    }

    /// The state matrix agrees with central differences of the simulated
    /// accelerations, through the same CM elimination and projection, in
    /// every entry to 1e-7 of its column's norm, on five systems: the
    /// default, rigid ends, a tension-mode reel, a hanging cable with A
    /// fixed, and drag; each with a 1 A current (the electrodynamic
    /// force). Steps of 1e-6 of the shortest segment (m), 1e-3 m/s and 1e-5
    /// rad, rad/s for the attitudes: the round-off of node offsets of up
    /// to 1e4 m (1e-12 m) divided by the step is 2e-9 of a column; the
    /// truncation error, of order the step squared over the scale of the
    /// nonlinearity (a segment's length; one radian), is 1e-10 or less.
    /// Measured: 1.2e-9 at most (4e-7 with attitude steps of 1e-3 rad,
    /// 3e-8 with node steps of 1e-5 m on 1 km segments: round-off).
    /// Without the completions of `exact_jacobian` the J2 gradient alone
    /// misses by 6e-7, the attitude's kinematic terms by 2e-2 and the
    /// electrodynamic force by 3e-4.
    #[test]
    fn state_matrix_matches_finite_differences() {
        let rigid = Params::default().with(|p| {
            let ends = &mut p.physics.ends;
            ends[End::A].body.rigid = true;
            ends[End::A].body.attachment = [10.0, 0.0, 0.0];
            ends[End::B].body.rigid = true;
            ends[End::B].body.attachment = [-0.75, 0.0, 0.0];
        });
        let drag = Params::default().with(|p| {
            p.physics.environment.exponential_atmosphere = true;
            p.physics.orbit.altitude = 250e3;
            p.physics.ends[End::B].drag_area = 1.0;
        });
        let cases = [
            ("default", Params::default()),
            ("rigid", rigid),
            (
                "reel",
                Params::default().with(|p| p.reel.tension_mode = true),
            ),
            (
                "hanging",
                Params::default().with(|p| {
                    p.physics.gravity.model = GravityModel::Uniform;
                    p.physics.a_fixed = true;
                    p.physics.tether.length = 100.0;
                    p.physics.initial.deploy_up = false;
                }),
            ),
            ("drag", drag),
        ];
        for (name, p) in cases {
            let worst = worst_column_error(&p);
            println!("{name}: {worst:?}");
            assert!(worst.0 < 1e-7, "{name}: {worst:?}");
        }
    }
}
