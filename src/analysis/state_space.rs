//! The linear model `y' = A y + B u`, `z = C y + D u` of the simulated
//! equations about the current state, with the names and units of its
//! states, inputs and outputs, and its export as a MAT-file.
//!
//! - `A` is the state matrix of [`super::linear`] (the CM orbital frame;
//!   the heaviest node eliminated through the CM).
//! - `B` is `S P df/du`: the accelerations' dependence on each input,
//!   through the same projection. The accelerations are affine in the
//!   thrusts, torques, tension command and current and quadratic in the
//!   reel rate, so central differences (steps of 1 in the input's unit,
//!   1e-2 m/s for the rate) are exact up to round-off.
//! - `C` and `D` are the outputs' derivatives with respect to every
//!   coordinate and input, by central differences of the FMU's own output
//!   computation (steps of 1e-6 of the shortest segment and 1e-3 m/s;
//!   the outputs are smooth where the tether is taut), then `C V` for
//!   the reduced state. A rigid body's attitude angles (its rotation
//!   vector `phi`, body axes, about the operating attitude) are states,
//!   and their outputs are those states.

use super::linear::{Block, Reduction, StateMatrix};
use super::matfile::{self, MatFile};
use super::modes::Spectrum;
use crate::model::end::End;
use crate::model::inputs::Input;
use crate::model::outputs::{self, Outputs};
use crate::model::system::TetherSystem;
use crate::model::Simulation;
use crate::solver::Vec3;
use faer::Mat;
use std::path::Path;

/// The outputs of the linear model: the FMU outputs that matter for
/// control, by name, unit and how to read them.
const OUTPUTS: [(&str, &str); 10] = [
    ("tension.A", "N"),
    ("tension.B", "N"),
    ("elongation", "m"),
    ("libration.pitch", "rad"),
    ("libration.roll", "rad"),
    ("relative.radial", "m"),
    ("relative.alongTrack", "m"),
    ("relative.normal", "m"),
    ("reel.speed", "m/s"),
    ("length.unstretched", "m"),
];

fn read(o: &Outputs, k: usize) -> f64 {
    match k {
        0 => o.ends[End::A].tension,
        1 => o.ends[End::B].tension,
        2 => o.elongation,
        3 => o.pitch,
        4 => o.roll,
        5..=7 => o.relative[k - 5],
        8 => o.reel_speed,
        _ => o.length_unstretched,
    }
}

/// The linear model and its operating point.
pub struct StateSpace {
    /// Time of the operating point (s).
    pub t: f64,
    pub a: Mat<f64>,
    pub b: Mat<f64>,
    pub c: Mat<f64>,
    pub d: Mat<f64>,
    /// Names and units of the states, inputs and outputs.
    pub states: Vec<(String, &'static str)>,
    pub inputs: Vec<(String, &'static str)>,
    pub outputs: Vec<(String, &'static str)>,
    /// The operating point: states, inputs, outputs.
    pub x0: Vec<f64>,
    pub u0: Vec<f64>,
    pub z0: Vec<f64>,
}

/// The name and unit of a coordinate's displacement.
fn coordinate_name(kind: Block, axis: usize, ground: bool) -> (String, &'static str) {
    const ORBITAL: [&str; 3] = ["radial", "alongTrack", "normal"];
    // The ground frame's components are x, y, z with z up: the radial of
    // the outputs (`relative.radial`) is z there, along-track x, normal y.
    const GROUND: [&str; 3] = ["alongTrack", "normal", "radial"];
    const BODY: [&str; 3] = ["x", "y", "z"];
    let node_axes = if ground { GROUND } else { ORBITAL };
    match kind {
        Block::Node(i) => (format!("node[{i}].{}", node_axes[axis]), "m"),
        Block::Reel => ("reel.payout".into(), "m"),
        Block::Attitude(end) => (format!("{}.phi.{}", end.prefix(), BODY[axis]), "rad"),
    }
}

/// The rate unit of a displacement unit.
fn rate_unit(unit: &str) -> &'static str {
    if unit == "rad" {
        "rad/s"
    } else {
        "m/s"
    }
}

impl StateSpace {
    /// The linear model of `sim` at its current state, whose state matrix
    /// is `lin` (dense: `A` has `(2 n)^2` entries).
    pub fn new(sim: &Simulation, lin: StateMatrix) -> Self {
        let (sys, t, q, p) = (&sim.system, sim.t, &sim.q, &sim.p);
        let basis = &lin.basis;
        let ground = sys.frame(t).ground;
        let mut states: Vec<(String, &'static str)> = basis
            .coordinates
            .iter()
            .map(|c| coordinate_name(c.kind, c.axis, ground))
            .collect();
        let rates: Vec<(String, &'static str)> = states
            .iter()
            .map(|(s, u)| (format!("der({s})"), rate_unit(u)))
            .collect();
        states.extend(rates);
        let x0 = basis
            .coordinates
            .iter()
            .map(|c| q[c.block][c.axis])
            .chain(basis.coordinates.iter().map(|c| p[c.block][c.axis]))
            .collect();
        let inputs = sys.inputs();
        let b = input_matrix(sys, t, q, p, basis, &inputs);
        let (c, d, outputs, z0) = output_matrices(sim, basis, &inputs);
        StateSpace {
            t,
            a: lin.a,
            b,
            c,
            d,
            states,
            inputs: inputs.iter().map(|i| i.name()).collect(),
            outputs,
            x0,
            u0: inputs.iter().map(|&i| sys.input(i)).collect(),
            z0,
        }
    }

    /// The MAT-file of the model: `A`, `B`, `C`, `D`, the names and units
    /// (cell columns), the operating point `x0`, `u0`, `y0` and its time
    /// `t`, the eigenvalues of `A` (complex column) and the modes of
    /// `spectrum` (`period`, `damping`, `kind`, `order`).
    pub fn mat_file(&self, spectrum: &Spectrum) -> Vec<u8> {
        let mut f = MatFile::new(&format!(
            "tether-fmu {} linear model at t = {} s",
            env!("CARGO_PKG_VERSION"),
            self.t
        ));
        let put = |f: &mut MatFile, name: &str, m: &Mat<f64>| {
            f.matrix(name, m.nrows(), m.ncols(), |r, c| m[(r, c)])
        };
        put(&mut f, "A", &self.a);
        put(&mut f, "B", &self.b);
        put(&mut f, "C", &self.c);
        put(&mut f, "D", &self.d);
        for (name, list) in [
            ("states", &self.states),
            ("inputs", &self.inputs),
            ("outputs", &self.outputs),
        ] {
            f.strings(name, &list.iter().map(|x| x.0.clone()).collect::<Vec<_>>());
            let units: Vec<String> = list.iter().map(|x| x.1.to_string()).collect();
            f.strings(&format!("{}_units", &name[..name.len() - 1]), &units);
        }
        f.column("x0", &self.x0);
        f.column("u0", &self.u0);
        f.column("y0", &self.z0);
        f.column("t", &[self.t]);
        let eig: Vec<(f64, f64)> = spectrum.eigenvalues.iter().map(|v| (v.re, v.im)).collect();
        f.complex_column("eigenvalues", &eig);
        let modes = &spectrum.modes;
        f.column(
            "period",
            &modes.iter().map(|m| m.period).collect::<Vec<_>>(),
        );
        f.column(
            "damping",
            &modes.iter().map(|m| m.damping).collect::<Vec<_>>(),
        );
        f.column(
            "kind",
            &modes
                .iter()
                .map(|m| m.kind as i32 as f64)
                .collect::<Vec<_>>(),
        );
        f.column(
            "order",
            &modes.iter().map(|m| m.order as f64).collect::<Vec<_>>(),
        );
        f.string(
            "description",
            "y' = A y + B u, z = C y + D u about the operating point (x0, u0, y0) at time t: y the states \
             (displacements and rates of the tether's nodes in the CM orbital frame, relative to the CM, the \
             heaviest node held by the CM; rigid bodies' attitude rotation vectors; a tension-mode reel's payout), \
             u the inputs, z the outputs; frozen time where the operating point is not an equilibrium",
        );
        f.into_bytes()
    }

    /// Write the MAT-file to `path` (nothing is left behind on failure).
    pub fn export(&self, spectrum: &Spectrum, path: &Path) -> Result<(), String> {
        matfile::write_atomically(path, &self.mat_file(spectrum))
    }
}

/// `B = S P df/du` by central differences over each input.
fn input_matrix(
    sys: &TetherSystem,
    t: f64,
    q: &[Vec3],
    p: &[Vec3],
    basis: &Reduction,
    inputs: &[Input],
) -> Mat<f64> {
    let n = basis.n();
    let nf = basis.full.len();
    let mut b = Mat::<f64>::zeros(2 * n, inputs.len());
    let mut acc = vec![Vec3::zeros(); q.len()];
    for (j, &input) in inputs.iter().enumerate() {
        let h = input_step(input);
        let mut rate = |value: f64| -> Vec<f64> {
            let mut s = sys.clone();
            s.set_input(input, value);
            s.acceleration(t, q, p, &mut acc);
            let mut x = vec![0.0; 2 * nf];
            for (k, c) in basis.full.iter().enumerate() {
                x[nf + k] = acc[c.block][c.axis];
            }
            x
        };
        let u0 = sys.input(input);
        let (up, down) = (rate(u0 + h), rate(u0 - h));
        let mut d: Vec<f64> = up
            .iter()
            .zip(&down)
            .map(|(a, b)| (a - b) / (2.0 * h))
            .collect();
        basis.project(&mut d);
        for (r, v) in basis.select(&d).into_iter().enumerate() {
            b[(r, j)] = v;
        }
    }
    b
}

/// The central-difference step of an input (module docs): 1 in its unit,
/// 1e-2 m/s for the reel rate.
fn input_step(input: Input) -> f64 {
    if input == Input::ReelRate {
        1e-2
    } else {
        1.0
    }
}

/// The values of [`OUTPUTS`] at `(t, q, p)`.
fn output_values(s: &TetherSystem, radius: f64, t: f64, q: &[Vec3], p: &[Vec3]) -> Vec<f64> {
    // (The linear model's outputs hold no profile point but its ends.)
    let o = outputs::compute(s, radius, 2, t, q, p);
    (0..OUTPUTS.len()).map(|k| read(&o, k)).collect()
}

/// The outputs' names, values, and `C V`, `D` by central differences.
#[allow(clippy::type_complexity)]
fn output_matrices(
    sim: &Simulation,
    basis: &Reduction,
    inputs: &[Input],
) -> (Mat<f64>, Mat<f64>, Vec<(String, &'static str)>, Vec<f64>) {
    let (sys, t, radius) = (&sim.system, sim.t, sim.params.physics.planet.radius);
    let attitude: Vec<usize> = (0..basis.n())
        .filter(|&k| matches!(basis.coordinates[k].kind, Block::Attitude(_)))
        .collect();
    let mut names: Vec<(String, &'static str)> =
        OUTPUTS.iter().map(|(n, u)| (n.to_string(), *u)).collect();
    names.extend(
        attitude
            .iter()
            .map(|&k| coordinate_name(basis.coordinates[k].kind, basis.coordinates[k].axis, false)),
    );
    let z0: Vec<f64> = output_values(sys, radius, t, &sim.q, &sim.p)
        .into_iter()
        .chain(attitude.iter().map(|&k| {
            let c = basis.coordinates[k];
            sim.q[c.block][c.axis]
        }))
        .collect();
    let full = output_gradient(sim, basis);
    // C V: the kept columns plus the eliminated node's through W.
    let (n, nf) = (basis.n(), basis.full.len());
    let mut c = Mat::<f64>::zeros(names.len(), 2 * n);
    for k in 0..2 * n {
        let mut y = vec![0.0; 2 * n];
        y[k] = 1.0;
        let e = basis.expand(&y);
        for r in 0..OUTPUTS.len() {
            c[(r, k)] = (0..2 * nf).map(|j| full[(r, j)] * e[j]).sum();
        }
    }
    for (i, &k) in attitude.iter().enumerate() {
        c[(OUTPUTS.len() + i, k)] = 1.0;
    }
    let mut d = Mat::<f64>::zeros(names.len(), inputs.len());
    for (j, &input) in inputs.iter().enumerate() {
        let (h, u0) = (input_step(input), sys.input(input));
        let eval = |v: f64| {
            let mut s = sys.clone();
            s.set_input(input, v);
            output_values(&s, radius, t, &sim.q, &sim.p)
        };
        let (up, down) = (eval(u0 + h), eval(u0 - h));
        for r in 0..OUTPUTS.len() {
            d[(r, j)] = (up[r] - down[r]) / (2.0 * h);
        }
    }
    (c, d, names, z0)
}

/// The derivatives of [`OUTPUTS`] with respect to every coordinate's
/// displacement, then rate (`OUTPUTS.len()` x 2 nf), by central
/// differences (module docs).
fn output_gradient(sim: &Simulation, basis: &Reduction) -> Mat<f64> {
    let (sys, t, radius) = (&sim.system, sim.t, sim.params.physics.planet.radius);
    let nf = basis.full.len();
    let shortest = sys.shortest_segment(t, &sim.q, &sim.p);
    let mut full = Mat::<f64>::zeros(OUTPUTS.len(), 2 * nf);
    let (mut q, mut p) = (sim.q.clone(), sim.p.clone());
    for col in 0..2 * nf {
        let c = basis.full[col % nf];
        let rate = col >= nf;
        let h = match (c.kind, rate) {
            (Block::Attitude(_), _) => 1e-6,
            (_, false) => 1e-6 * shortest,
            (_, true) => 1e-3,
        };
        let base = if rate {
            p[c.block][c.axis]
        } else {
            q[c.block][c.axis]
        };
        let at = |v: f64, q: &mut Vec<Vec3>, p: &mut Vec<Vec3>| {
            if rate {
                p[c.block][c.axis] = v;
            } else {
                q[c.block][c.axis] = v;
            }
            output_values(sys, radius, t, q, p)
        };
        let up = at(base + h, &mut q, &mut p);
        let down = at(base - h, &mut q, &mut p);
        at(base, &mut q, &mut p);
        for r in 0..OUTPUTS.len() {
            full[(r, col)] = (up[r] - down[r]) / (2.0 * h);
        }
    }
    full
}
