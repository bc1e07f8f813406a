//! The modes of the linearised tether: eigenvalues of the state matrix
//! ([`super::linear::StateMatrix`]) with their periods, damping ratios and
//! a classification read from their shapes.
//!
//! ## Conventions
//!
//! - Each complex-conjugate pair is one mode; a real eigenvalue (an
//!   overdamped or a divergent motion) is a mode of its own.
//! - Period and damping ratio follow MATLAB's `damp`: the natural
//!   frequency is `|lambda|`, the period `2 pi / |lambda|`, the damping
//!   ratio `-Re(lambda) / |lambda|` (1 or more overdamped, negative
//!   divergent). A lightly damped mode rings at `2 pi / |Im lambda|`,
//!   longer by the factor `1 / sqrt(1 - zeta^2)`.
//! - Eigenvalues below 1e-7 of the largest (and below 1e-2 of the orbit
//!   rate) are neutral motions (a free spin of a symmetric body about the
//!   tether line, for example), not modes, and are not listed.
//!
//! ## Classification
//!
//! A mode's shape is weighed by kinetic energy: at each node `m |dx|^2`
//! of its tether mass, and for a rigid body `m |dx|^2` of its centre
//! (node and attitude together), each split along the local tether
//! direction (axial), the in-plane normal and the out-of-plane normal;
//! `dphi^H I dphi` for each rigid body's attitude; `m_r |ds|^2` for the
//! reel. The largest share names the
//! class. An in-plane (out-of-plane) mode is a pitch (roll) libration
//! when more than half of its mass-weighted lateral motion is a rotation
//! of the straight line about the CM, otherwise a lateral string mode.
//! The order of a mode is its rank by frequency within its class: the
//! first longitudinal mode is the bounce, lateral in-plane 2 the second
//! in-plane string mode. The plane is the orbit plane (under uniform
//! gravity, the ground frame's x-z plane).

use super::linear::{Block, Coordinate, Jacobian, Reduction, StateMatrix};
use super::shift_invert;
use crate::model::end::End;
use crate::model::system::TetherSystem;
use crate::solver::{dopri5, Vec3};
use faer::c64;
use nalgebra::Complex;

/// The class of a mode (`modes.kind`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// Not available: the analysis is off, could not be done, or found
    /// fewer modes.
    Unavailable = 0,
    /// In-plane libration of the line about the CM.
    Pitch = 1,
    /// Out-of-plane libration.
    Roll = 2,
    /// Longitudinal (axial) modes; the first is the bounce.
    Longitudinal = 3,
    /// Lateral string modes in the orbit plane.
    LateralInPlane = 4,
    /// Lateral string modes out of the plane.
    LateralOutOfPlane = 5,
    /// The attitude of rigid A, or of rigid B.
    AttitudeA = 6,
    AttitudeB = 7,
    /// The payout of a tension-mode reel.
    Reel = 8,
}

impl Kind {
    /// The classes in the order of their codes, for documentation.
    pub const ALL: [Kind; 9] = [
        Kind::Unavailable,
        Kind::Pitch,
        Kind::Roll,
        Kind::Longitudinal,
        Kind::LateralInPlane,
        Kind::LateralOutOfPlane,
        Kind::AttitudeA,
        Kind::AttitudeB,
        Kind::Reel,
    ];

    /// What the class means.
    pub fn label(self) -> &'static str {
        match self {
            Kind::Unavailable => "not available",
            Kind::Pitch => "pitch libration",
            Kind::Roll => "roll libration",
            Kind::Longitudinal => "longitudinal (the first: bounce)",
            Kind::LateralInPlane => "lateral in-plane",
            Kind::LateralOutOfPlane => "lateral out-of-plane",
            Kind::AttitudeA => "attitude of A",
            Kind::AttitudeB => "attitude of B",
            Kind::Reel => "reel",
        }
    }
}

/// One mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    /// The eigenvalue (1/s), with `Im >= 0`.
    pub eigenvalue: Complex<f64>,
    /// `2 pi / |lambda|` (s).
    pub period: f64,
    /// `-Re(lambda) / |lambda|` (1).
    pub damping: f64,
    pub kind: Kind,
    /// Rank by frequency within its class, from 1.
    pub order: u32,
}

/// The spectrum of one linearisation.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    /// Every mode, slowest first.
    pub modes: Vec<Mode>,
    /// Every eigenvalue computed (1/s), conjugates included, neutral ones
    /// too: all of them (dense), or the lowest and the fastest few.
    pub eigenvalues: Vec<Complex<f64>>,
    /// The largest step of the explicit integrator (Dormand-Prince 5(4))
    /// that is stable on every decaying mode (s): seed 002 eq. 8 for this
    /// system, from its own spectrum.
    pub explicit_step: f64,
}

impl Spectrum {
    /// The fastest mode's period (s), 0 without modes.
    pub fn fastest_period(&self) -> f64 {
        let largest = self
            .eigenvalues
            .iter()
            .map(|v| v.norm())
            .fold(0.0, f64::max);
        if largest > 0.0 {
            std::f64::consts::TAU / largest
        } else {
            0.0
        }
    }
}

/// The eigenvalues and modes of `lin`, the linearisation of `sys` at
/// `q` (dense eigen-decomposition: O(n^3) in the number of coordinates):
/// every mode.
pub fn spectrum(sys: &TetherSystem, q: &[Vec3], lin: &StateMatrix) -> Result<Spectrum, String> {
    let eigen = lin.a.eigen().map_err(|e| {
        format!(
            "the eigen-decomposition of the {0}x{0} state matrix did not converge ({e:?})",
            lin.a.nrows()
        )
    })?;
    let m = lin.a.nrows();
    let values: Vec<Complex<f64>> = (0..m)
        .map(|k| {
            let v: c64 = eigen.S()[k];
            Complex::new(v.re, v.im)
        })
        .collect();
    let vector = |k: usize| -> Vec<Complex<f64>> {
        (0..m)
            .map(|r| {
                let v: c64 = eigen.U()[(r, k)];
                Complex::new(v.re, v.im)
            })
            .collect()
    };
    Ok(assemble(
        sys,
        q,
        &lin.basis,
        &values,
        vector,
        values.clone(),
        usize::MAX,
    ))
}

/// The lowest `count` modes of the linearisation of `sys` at `(t, q, p)`
/// and its fastest eigenvalues, by deflated Krylov-Schur iteration on O(N)
/// operators (modules `shift_invert` and `deflation`).
pub fn lowest_spectrum(
    sys: &TetherSystem,
    q: &[Vec3],
    basis: &Reduction,
    jac: &Jacobian,
    count: usize,
) -> Result<Spectrum, String> {
    let omega = sys.frame(basis.t).omega;
    let sigma = shift_invert::shift(omega);
    let fastest = shift_invert::fastest_estimate(basis, jac);
    let neutral = neutral_threshold(fastest.norm(), omega);
    let (values, vectors) = shift_invert::nearest_shift(basis, jac, count, sigma, neutral)?;
    let mut all = values.clone();
    all.extend([fastest, fastest.conj()]);
    Ok(assemble(
        sys,
        q,
        basis,
        &values,
        |k| vectors[k].clone(),
        all,
        count,
    ))
}

/// The modes of the eigenvalues `values` (eigenvectors by index from
/// `vector`), the slowest `count` of them; `all` holds every eigenvalue
/// known (for the neutral threshold, the fastest mode and the explicit
/// step).
fn assemble(
    sys: &TetherSystem,
    q: &[Vec3],
    basis: &Reduction,
    values: &[Complex<f64>],
    vector: impl Fn(usize) -> Vec<Complex<f64>>,
    all: Vec<Complex<f64>>,
    count: usize,
) -> Spectrum {
    let largest = all.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let neutral = neutral_threshold(largest, sys.frame(basis.t).omega);
    let shapes = Shapes::new(sys, q, basis);
    let mut order: Vec<usize> = (0..values.len())
        .filter(|&k| values[k].im >= 0.0 && values[k].norm() > neutral)
        .collect();
    order.sort_by(|&a, &b| values[a].norm().total_cmp(&values[b].norm()));
    order.truncate(count);
    let mut modes: Vec<Mode> = order
        .into_iter()
        .map(|k| {
            let lambda = values[k];
            let w = lambda.norm();
            Mode {
                eigenvalue: lambda,
                period: std::f64::consts::TAU / w,
                damping: -lambda.re / w,
                kind: shapes.classify(&vector(k)),
                order: 0,
            }
        })
        .collect();
    number_within_classes(&mut modes);
    let explicit_step = explicit_step(&all, largest);
    Spectrum {
        modes,
        eigenvalues: all,
        explicit_step,
    }
}

/// Below this (1/s) an eigenvalue is a neutral motion, not a mode:
/// 1e-7 of the largest eigenvalue, 80 times the round-off that splits the
/// double zero eigenvalue of a neutral motion in a dense decomposition
/// (measured 1.3e-9 of the largest, a free spin about the tether line),
/// but never above 1e-2 of the orbit rate `omega` (1/s, 0 under uniform
/// gravity), so that a very fine mesh's fast modes cannot hide a libration.
fn neutral_threshold(largest: f64, omega: f64) -> f64 {
    let relative = 1e-7 * largest;
    if omega > 0.0 {
        relative.min(1e-2 * omega)
    } else {
        relative
    }
}

/// Give each mode its rank by frequency within its class.
fn number_within_classes(modes: &mut [Mode]) {
    let mut counts = std::collections::HashMap::new();
    for m in modes.iter_mut() {
        let c = counts.entry(m.kind).or_insert(0u32);
        *c += 1;
        m.order = *c;
    }
}

/// The largest stable step of the explicit integrator over the decaying
/// (or neutral) eigenvalues (s). Only those above half the largest can
/// bind: the stability region of Dormand-Prince 5(4) reaches between 2.9
/// and 3.7 from the origin in every direction of the left half-plane.
fn explicit_step(values: &[Complex<f64>], largest: f64) -> f64 {
    values
        .iter()
        .filter(|v| v.re <= 0.0 && v.norm() >= 0.5 * largest)
        .map(|&v| dopri5::stable_step(v))
        .fold(f64::INFINITY, f64::min)
}

/// What the classification needs of the operating point.
struct Shapes<'a> {
    lin: &'a Reduction,
    /// The nodes: their tether mass, local directions and arm.
    nodes: Vec<NodeFrame>,
    /// The rigid bodies, by end.
    bodies: [Option<BodyFrame>; 2],
    reel_inertia: f64,
}

/// A node's mass (kg), local directions and signed distance along the
/// line from the libration's pivot (m).
struct NodeFrame {
    block: usize,
    mass: f64,
    axial: Vec3,
    in_plane: Vec3,
    out_of_plane: Vec3,
    arm: f64,
}

/// A rigid end body: its mass sits at its centre, whose displacement is
/// its node's plus `lever` times its attitude's (frame components).
struct BodyFrame {
    node: usize,
    mass: f64,
    inertia: crate::solver::Mat3,
    lever: crate::solver::Mat3,
}

impl<'a> Shapes<'a> {
    fn new(sys: &TetherSystem, q: &[Vec3], lin: &'a Reduction) -> Self {
        let t = lin.t;
        let n = sys.segments();
        let p0 = vec![Vec3::zeros(); q.len()];
        let masses = sys.masses(t, q, &p0);
        let f = sys.frame(t);
        let plane_normal = if f.ground { Vec3::y() } else { Vec3::z() };
        let (a, b) = (q[1], q[n + 1]);
        let line = (b - a).try_normalize(0.0).unwrap_or_else(Vec3::x);
        // Librations turn the line about the CM, or about A when A is held.
        let pivot = if sys.a_prescribed() {
            q[1]
        } else {
            sys.centre_of_mass(t, q, &p0).0
        };
        let bodies = End::BOTH.map(|end| {
            sys.body_kinematics(end, &f, q, &p0)
                .map(|(body, _, kin)| BodyFrame {
                    node: sys.node_of(end),
                    mass: masses.body(end),
                    inertia: body.inertia,
                    // offset = -R d: d(offset) = R [d]x J_r dphi.
                    lever: kin.rot * body.attachment.cross_matrix() * kin.jr,
                })
        });
        let nodes = (1..=n + 1)
            .map(|i| {
                let before = q[i.saturating_sub(1).max(1)];
                let after = q[(i + 1).min(n + 1)];
                let axial = (after - before).try_normalize(0.0).unwrap_or(line);
                let out = (plane_normal - axial * plane_normal.dot(&axial))
                    .try_normalize(1e-12)
                    .unwrap_or_else(|| axial.cross(&Vec3::x()).normalize());
                let body = bodies
                    .iter()
                    .flatten()
                    .find(|b| b.node == i)
                    .map_or(0.0, |b| b.mass);
                NodeFrame {
                    block: i,
                    mass: masses.at(i) - body,
                    axial,
                    in_plane: out.cross(&axial),
                    out_of_plane: out,
                    arm: (q[i] - pivot).dot(&line),
                }
            })
            .collect();
        Shapes {
            lin,
            nodes,
            bodies,
            reel_inertia: sys.tension_reel().map_or(0.0, |r| r.inertia),
        }
    }

    /// The displacement of every block (complex, frame components) in the
    /// eigenvector `y` (positions in its first half).
    fn displacements(&self, y: &[Complex<f64>]) -> Vec<(Coordinate, Complex<f64>)> {
        let n = self.lin.n();
        let mut out: Vec<(Coordinate, Complex<f64>)> = self
            .lin
            .coordinates
            .iter()
            .zip(y)
            .map(|(c, v)| (*c, *v))
            .collect();
        if let Some(e) = &self.lin.eliminated {
            for axis in 0..3 {
                let v: Complex<f64> = (0..2 * n).map(|k| y[k] * e.w[(axis, k)]).sum();
                let coord = Coordinate {
                    block: e.block,
                    axis,
                    kind: Block::Node(e.block - 1),
                };
                out.push((coord, v));
            }
        }
        out
    }

    /// The class of the mode with eigenvector `y`.
    fn classify(&self, y: &[Complex<f64>]) -> Kind {
        let zero = Complex::new(0.0, 0.0);
        let mut node = vec![[zero; 3]; self.nodes.len() + 2];
        let mut attitude = [[zero; 3]; 2];
        let mut reel = 0.0;
        for (c, v) in self.displacements(y) {
            match c.kind {
                Block::Node(_) => node[c.block][c.axis] = v,
                Block::Attitude(end) => attitude[end.index()][c.axis] = v,
                Block::Reel => reel = self.reel_inertia * v.norm_sqr(),
            }
        }
        // Masses with their displacement and frame: the nodes' tether
        // share, and each rigid body's mass at its centre.
        let mut points: Vec<(f64, [Complex<f64>; 3], &NodeFrame)> = self
            .nodes
            .iter()
            .map(|f| (f.mass, node[f.block], f))
            .collect();
        let mut rotational = [0.0; 2];
        for (e, body) in self.bodies.iter().enumerate() {
            let Some(b) = body else { continue };
            let d = &attitude[e];
            let mut centre = node[b.node];
            for r in 0..3 {
                for c in 0..3 {
                    centre[r] += d[c] * b.lever[(r, c)];
                    rotational[e] += (d[r].conj() * d[c] * b.inertia[(r, c)]).re;
                }
            }
            if let Some(f) = self.nodes.iter().find(|f| f.block == b.node) {
                points.push((b.mass, centre, f));
            }
        }
        let along = |d: &[Complex<f64>; 3], e: &Vec3| d[0] * e.x + d[1] * e.y + d[2] * e.z;
        let (mut axial, mut inp, mut outp) = (0.0, 0.0, 0.0);
        let (mut rot_in, mut rot_out, mut arm2) = (zero, zero, 0.0);
        for (m, d, f) in points {
            let (wa, wi, wo) = (
                along(&d, &f.axial),
                along(&d, &f.in_plane),
                along(&d, &f.out_of_plane),
            );
            axial += m * wa.norm_sqr();
            inp += m * wi.norm_sqr();
            outp += m * wo.norm_sqr();
            rot_in += wi * (m * f.arm);
            rot_out += wo * (m * f.arm);
            arm2 += m * f.arm * f.arm;
        }
        let libration = |rot: Complex<f64>, lateral: f64| rot.norm_sqr() > 0.5 * lateral * arm2;
        let shares = [
            (axial, Kind::Longitudinal),
            (
                inp,
                if libration(rot_in, inp) {
                    Kind::Pitch
                } else {
                    Kind::LateralInPlane
                },
            ),
            (
                outp,
                if libration(rot_out, outp) {
                    Kind::Roll
                } else {
                    Kind::LateralOutOfPlane
                },
            ),
            (rotational[0], Kind::AttitudeA),
            (rotational[1], Kind::AttitudeB),
            (reel, Kind::Reel),
        ];
        shares
            .into_iter()
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map_or(Kind::Unavailable, |s| s.1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::end::End;
    use crate::model::{Params, Simulation};

    /// The Krylov-Schur path (shift-invert on the O(N) solve) finds the same
    /// lowest modes and classes as the dense eigen-decomposition, to 1e-7
    /// of each eigenvalue, none missing and none invented, for 1 to 48
    /// modes ([`COUNTS`]), on the default, rigid ends with a tension-mode
    /// reel (a free spin about the tether line, a slow attitude mode of
    /// B, and the uncontrolled reel's divergence, a real eigenvalue), and
    /// a hanging cable with A fixed. Measured: 1e-12 on the librations,
    /// 1.8e-8 on the divergent real eigenvalue (both methods' round-off
    /// there: the dense one's is 1e-16 of the matrix norm, 1e2 1/s^2,
    /// against an eigenvalue of 1.5e-3 1/s).
    #[test]
    fn the_krylov_path_agrees_with_the_dense_decomposition() {
        // The default mesh: 20 segments.
        for (name, params) in cases(20) {
            let sim = Simulation::new(&params, 0.0, 0.0, 1e-6).expect("valid");
            let lin = StateMatrix::new(&sim.system, sim.t, &sim.q, &sim.p);
            let dense = spectrum(&sim.system, &sim.q, &lin).expect("converged");
            let jac = Jacobian::new(&sim.system, sim.t, &sim.q, &sim.p);
            for count in COUNTS {
                let sparse = lowest_spectrum(&sim.system, &sim.q, &lin.basis, &jac, count)
                    .expect("converged");
                assert_eq!(sparse.modes.len(), count, "{name}");
                let worst = assert_modes_agree(
                    &format!("{name}, {count} modes"),
                    &dense.modes,
                    &sparse.modes,
                );
                println!("{name}, {count} modes: worst eigenvalue error {worst:e}");
            }
            let sparse =
                lowest_spectrum(&sim.system, &sim.q, &lin.basis, &jac, 8).expect("converged");
            // The fastest mode is the chain's Gershgorin estimate, which errs
            // by up to (pi / (2 N))^2 = 6.2e-3 at 20 segments for a uniform
            // chain (measured: 3.1e-3 on the lightly damped default, 6.8e-3
            // on the hanging cable, whose fastest mode is overdamped).
            let bound = 1.25 * (std::f64::consts::PI / 40.0).powi(2);
            let err =
                (dense.fastest_period() - sparse.fastest_period()).abs() / dense.fastest_period();
            println!("{name}: fastest period {err:e}");
            assert!(
                err < bound,
                "{name}: fastest {} {}",
                dense.fastest_period(),
                sparse.fastest_period()
            );
            let err = (dense.explicit_step - sparse.explicit_step).abs() / dense.explicit_step;
            println!("{name}: explicit step {err:e}");
            assert!(
                err < bound,
                "{name}: explicit step {} {}",
                dense.explicit_step,
                sparse.explicit_step
            );
        }
    }

    /// The `modes.count` values checked against the dense decomposition,
    /// 1 to 48 (`MAX_MODES` of the interface). Without the deflated runs
    /// (module `deflation`) a mode went missing where two are (nearly)
    /// degenerate: at 16 on the hanging cable (swings in x and in y of one
    /// frequency, of which a single-vector Krylov iteration finds the
    /// second only through round-off), at 24 on the rigid case (a string
    /// mode pair in and out of the plane, 1e-4 apart, whose second vector
    /// faer gets wrong).
    const COUNTS: [usize; 6] = [1, 4, 8, 12, 24, 48];

    /// Each of the first dense modes against the nearest Krylov one, to 1e-7
    /// of its eigenvalue, and of the same class where its |eigenvalue| is
    /// distinct. Both lists are sorted by |eigenvalue|, but the rigid
    /// case's divergence is a +-lambda pair whose two norms agree to 4e-8,
    /// so their order is round-off (it flipped when the elementary
    /// functions moved to libm). A degenerate pair's shapes are any mix of
    /// the two (the hanging cable's swings in x and y), and the order
    /// within a class of two modes of one |eigenvalue| is round-off too.
    fn assert_modes_agree(name: &str, dense: &[Mode], sparse: &[Mode]) -> f64 {
        let mut worst = 0.0_f64;
        let mut unmatched: Vec<&Mode> = sparse.iter().collect();
        for d in dense.iter().take(sparse.len()) {
            let nearest = (0..unmatched.len())
                .min_by(|&i, &j| {
                    let di = (d.eigenvalue - unmatched[i].eigenvalue).norm();
                    let dj = (d.eigenvalue - unmatched[j].eigenvalue).norm();
                    di.total_cmp(&dj)
                })
                .expect("one Krylov mode per dense one");
            let s = unmatched.swap_remove(nearest);
            let err = (d.eigenvalue - s.eigenvalue).norm() / d.eigenvalue.norm();
            assert!(err < 1e-7, "{name}: {d:?} {s:?} {err:e}");
            worst = worst.max(err);
            let norm = d.eigenvalue.norm();
            let distinct = dense
                .iter()
                .filter(|o| (o.eigenvalue.norm() - norm).abs() < 1e-6 * norm)
                .count()
                == 1;
            if distinct {
                assert_eq!((d.kind, d.order), (s.kind, s.order), "{name}: {d:?}");
            }
        }
        worst
    }

    /// The cases of the larger meshes: the default orbit, rigid ends with a
    /// tension-mode reel, and the hanging cable with A fixed, with
    /// `segments` segments.
    fn cases(segments: i32) -> [(&'static str, Params); 3] {
        let rigid = Params::default().with(|p| {
            p.reel.tension_mode = true;
            p.physics.tether.segments = segments;
            let ends = &mut p.physics.ends;
            ends[End::A].body.rigid = true;
            ends[End::A].body.attachment = [10.0, 0.0, 0.0];
            ends[End::B].body.rigid = true;
            ends[End::B].body.attachment = [-0.75, 0.0, 0.0];
            ends[End::B].body.inertia = [125.0, 150.0, 175.0, 0.0, 0.0, 0.0];
        });
        let hanging = Params::default().with(|p| {
            p.physics.gravity.model = crate::model::params::GravityModel::Uniform;
            p.physics.a_fixed = true;
            p.physics.tether.length = 100.0;
            p.physics.initial.deploy_up = false;
            p.physics.tether.segments = segments;
        });
        let default = Params::default().with(|p| p.physics.tether.segments = segments);
        [("default", default), ("rigid", rigid), ("hanging", hanging)]
    }

    /// 48 modes at 100 segments (600 states) on the default and rigid
    /// cases: the same
    /// modes and classes as the dense decomposition, to 1e-7 of each
    /// eigenvalue, every degenerate pair with both its modes (the matching
    /// is one to one). The Krylov path before deflation took 5.6 s for the
    /// default case. (The hanging cable at 100 segments is not here: one
    /// mode of an exactly degenerate swing pair, the 20th in-plane at 452
    /// rad/s, comes 1.9e-6 off; `modes_outputs` decomposes it densely,
    /// `analysis::DENSE_MANY_STATES`.)
    #[test]
    fn forty_eight_modes_agree_with_the_dense_decomposition_at_100_segments() {
        for (name, params) in cases(100).into_iter().take(2) {
            let sim = Simulation::new(&params, 0.0, 0.0, 1e-6).expect("valid");
            let lin = StateMatrix::new(&sim.system, sim.t, &sim.q, &sim.p);
            let dense = spectrum(&sim.system, &sim.q, &lin).expect("converged");
            let jac = Jacobian::new(&sim.system, sim.t, &sim.q, &sim.p);
            let sparse =
                lowest_spectrum(&sim.system, &sim.q, &lin.basis, &jac, 48).expect("converged");
            assert_eq!(sparse.modes.len(), 48, "{name}");
            let worst = assert_modes_agree(
                &format!("{name}, 100 segments"),
                &dense.modes,
                &sparse.modes,
            );
            println!("{name}, 100 segments, 48 modes: worst eigenvalue error {worst:e}");
        }
    }

    /// The lowest `count` modes' eigenvalues among every eigenvalue
    /// `values` of a dense decomposition (the selection of `assemble`).
    fn lowest_of(values: &[Complex<f64>], omega: f64, count: usize) -> Vec<Complex<f64>> {
        let largest = values.iter().map(|v| v.norm()).fold(0.0, f64::max);
        let neutral = neutral_threshold(largest, omega);
        let mut low: Vec<Complex<f64>> = values
            .iter()
            .copied()
            .filter(|v| v.im >= 0.0 && v.norm() > neutral)
            .collect();
        low.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
        low.truncate(count);
        low
    }

    /// 48 modes at 400 segments (2400 states, the dense export's limit) on
    /// the default orbit: the eigenvalues of the dense decomposition's 48
    /// lowest modes (the eigenvalues alone: with eigenvectors the 2400 x
    /// 2400 decomposition takes 10 to 17 s here), to 1e-7 each, one to
    /// one. The first of them are the librations of the formulas: pitch
    /// 2 pi / (sqrt(3) Omega), roll pi / Omega, to first order in L / r
    /// (5e-3 at 20 km, as tests/python/test_modes.py, with J2 off).
    #[test]
    fn forty_eight_modes_agree_with_the_dense_eigenvalues_at_400_segments() {
        let params = Params::default().with(|p| {
            p.physics.tether.segments = 400;
            p.physics.planet.j2 = 0.0;
        });
        let sim = Simulation::new(&params, 0.0, 0.0, 1e-6).expect("valid");
        let lin = StateMatrix::new(&sim.system, sim.t, &sim.q, &sim.p);
        let values: Vec<Complex<f64>> = lin
            .a
            .eigenvalues()
            .expect("converged")
            .into_iter()
            .map(|v: c64| Complex::new(v.re, v.im))
            .collect();
        let omega = sim.system.frame(sim.t).omega;
        let dense = lowest_of(&values, omega, 48);
        let jac = Jacobian::new(&sim.system, sim.t, &sim.q, &sim.p);
        let sparse = lowest_spectrum(&sim.system, &sim.q, &lin.basis, &jac, 48).expect("converged");
        assert_eq!(sparse.modes.len(), 48);
        let mut unmatched: Vec<Complex<f64>> = sparse.modes.iter().map(|m| m.eigenvalue).collect();
        let mut worst = 0.0_f64;
        for d in &dense {
            let (k, err) = unmatched
                .iter()
                .enumerate()
                .map(|(k, s)| (k, (d - s).norm() / d.norm()))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .expect("one Krylov mode per dense one");
            assert!(err < 1e-7, "{d} {} {err:e}", unmatched[k]);
            worst = worst.max(err);
            unmatched.swap_remove(k);
        }
        println!("400 segments, 48 modes: worst eigenvalue error {worst:e}");
        let tau = std::f64::consts::TAU;
        let pitch = tau / (3f64.sqrt() * omega);
        let roll = tau / (2.0 * omega);
        let m = &sparse.modes;
        assert_eq!((m[0].kind, m[1].kind), (Kind::Pitch, Kind::Roll));
        let (e_p, e_r) = (
            (m[0].period - pitch).abs() / pitch,
            (m[1].period - roll).abs() / roll,
        );
        println!(
            "pitch {} s ({e_p:e}), roll {} s ({e_r:e})",
            m[0].period, m[1].period
        );
        assert!(e_p < 5e-3 && e_r < 5e-3);
    }

    /// 48 modes of a heavy subsatellite's line (B at 10 t, 400 segments,
    /// J2 off) by the deflated Krylov path: the librations, then the
    /// lateral string modes in and out of the plane, each order k of both
    /// present, against the lumped string between fixed ends,
    /// `omega_k = 2 (N / L) sqrt(T / rho) sin(k pi / (2 N))` (the continuum's
    /// `k pi / L sqrt(T / rho)` less the mesh's `(k pi / 2N)^2 / 6`), T the
    /// mean of the two ends' tensions, within 2% (the bound of
    /// tests/python/test_modes.py for the first): the formula wants a
    /// uniform tension and fixed ends, and the tether's 100 kg changes the
    /// tension along it by 1%, B's finite mass and the gravity-gradient and
    /// Coriolis terms shift a string mode by `rho L / (m_B (k pi)^2)` and
    /// `(Omega / omega)^2`. Measured: 22 orders of each, 3.2e-3 at worst
    /// (order 22).
    #[test]
    fn string_modes_of_a_heavy_subsatellite_match_the_lumped_string() {
        let params = Params::default().with(|p| {
            p.physics.tether.segments = 400;
            p.physics.planet.j2 = 0.0;
            p.physics.ends[End::B].mass = 1e4;
        });
        let mut sim = Simulation::new(&params, 0.0, 0.0, 1e-6).expect("valid");
        let ends = sim.outputs().ends;
        let tension = 0.5 * (ends[End::A].tension + ends[End::B].tension);
        let basis = Reduction::new(&sim.system, sim.t, &sim.q, &sim.p);
        let jac = Jacobian::new(&sim.system, sim.t, &sim.q, &sim.p);
        let spectrum = lowest_spectrum(&sim.system, &sim.q, &basis, &jac, 48).expect("converged");
        let line = &params.physics.tether;
        let (l, rho, n) = (line.length, line.linear_density, 400.0);
        let mut worst = (0.0_f64, 0);
        let mut counts = [0u32; 2];
        for m in &spectrum.modes {
            let side = match m.kind {
                Kind::LateralInPlane => 0,
                Kind::LateralOutOfPlane => 1,
                _ => continue,
            };
            counts[side] += 1;
            let k = f64::from(m.order);
            let omega = 2.0
                * (n / l)
                * (tension / rho).sqrt()
                * libm::sin(k * std::f64::consts::PI / (2.0 * n));
            let err =
                (m.period - std::f64::consts::TAU / omega).abs() * omega / std::f64::consts::TAU;
            if err > worst.0 {
                worst = (err, m.order);
            }
            assert!(
                err < 2e-2,
                "{:?} order {}: {} s against {} s",
                m.kind,
                m.order,
                m.period,
                std::f64::consts::TAU / omega
            );
        }
        println!(
            "string modes {counts:?}: worst {:e} at order {}",
            worst.0, worst.1
        );
        assert_eq!(
            (spectrum.modes[0].kind, spectrum.modes[1].kind),
            (Kind::Pitch, Kind::Roll)
        );
        assert!(
            counts[0] >= 20 && counts[1] >= 20 && counts[0].abs_diff(counts[1]) <= 1,
            "{counts:?}"
        );
    }
}

/// The cost table of docs/linear-analysis.md: `cargo test --release --lib
/// modes_cost_table -- --ignored --nocapture` prints the wall time of one
/// analysis (`modes_outputs`, as the FMU runs it: Jacobian, reduction and
/// modes) for 8, 12 and 48 modes at 20, 100 and 400 segments, the median
/// of five runs, and of the dense decomposition of the same state matrix
/// (median of three). A benchmark, not a test: nothing is asserted.
#[cfg(test)]
mod cost {
    use super::*;
    use crate::model::{Params, Simulation};
    use std::time::{Duration, Instant};

    fn median(runs: usize, mut f: impl FnMut()) -> Duration {
        let mut times: Vec<Duration> = (0..runs)
            .map(|_| {
                let t0 = Instant::now();
                f();
                t0.elapsed()
            })
            .collect();
        times.sort();
        times[runs / 2]
    }

    #[test]
    #[ignore]
    fn modes_cost_table() {
        println!("| segments | states | 8 modes | 12 modes | 48 modes | dense (every mode) |");
        println!("|---|---|---|---|---|---|");
        for n in [20, 100, 400] {
            let mut row = Vec::new();
            let mut states = 0;
            for count in [8, 12, 48] {
                let params = Params::default().with(|p| {
                    p.physics.tether.segments = n;
                    p.analysis.modes_count = count;
                });
                let sim = Simulation::new(&params, 0.0, 0.0, 1e-6).expect("valid");
                let t = median(5, || {
                    let out = crate::analysis::modes_outputs(&sim).expect("analysable");
                    assert_eq!(out.period.len(), count as usize);
                });
                row.push(format!("{:.1} ms", t.as_secs_f64() * 1e3));
                let lin = StateMatrix::new(&sim.system, sim.t, &sim.q, &sim.p);
                states = lin.a.nrows();
            }
            let params = Params::default().with(|p| p.physics.tether.segments = n);
            let sim = Simulation::new(&params, 0.0, 0.0, 1e-6).expect("valid");
            let dense = median(3, || {
                let lin = StateMatrix::new(&sim.system, sim.t, &sim.q, &sim.p);
                spectrum(&sim.system, &sim.q, &lin).expect("converged");
            });
            println!(
                "| {n} | {states} | {} | {} | {} | {:.1} ms |",
                row[0],
                row[1],
                row[2],
                dense.as_secs_f64() * 1e3
            );
        }
    }
}
