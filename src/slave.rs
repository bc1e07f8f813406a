//! The tether model behind the generic FMI 2.0 layer: the variable table
//! (the single source of truth for `modelDescription.xml`), get/set, and the
//! step. Everything unsafe lives in the `fmi2` crate.

use crate::model::outputs::{Outputs, PROFILE_POINTS};
use crate::model::params::{check_value, describe_value, format_real, Kind, Value, PARAMETERS};
use crate::model::system::End;
use crate::model::{Params, Simulation};
use crate::solver::Vec3;
use fmi2::slave::{Experiment, InstanceContext, Slave, StepOutcome};
use fmi2::variables::{
    Causality, DefaultExperiment, EnumerationType, ModelInfo, ScalarVariable, Unit, Variability,
};
use fmi2::Logger;

/// Value reference of the first parameter; parameters follow in table order.
const VR_PARAMETERS: u32 = 1;
/// Value reference of `reel.rate`; the other inputs follow in [`INPUTS`]
/// order.
pub const VR_REEL_RATE: u32 = 100;

/// The inputs: name, unit, meaning. All Real, start 0, continuous.
const INPUTS: [(&str, &str, &str); 15] = [
    ("reel.rate", "m/s", "Rate of change of the unstretched deployed length at A; positive pays out"),
    ("endA.thrust.radial", "N", "External force on A, radial component in the CM's orbital frame (ignored when endA.fixed)"),
    ("endA.thrust.alongTrack", "N", "External force on A, along-track component in the CM's orbital frame (ignored when endA.fixed)"),
    ("endA.thrust.normal", "N", "External force on A, orbit-normal component in the CM's orbital frame (ignored when endA.fixed)"),
    ("endB.thrust.radial", "N", "External force on B, radial component in the CM's orbital frame"),
    ("endB.thrust.alongTrack", "N", "External force on B, along-track component in the CM's orbital frame"),
    ("endB.thrust.normal", "N", "External force on B, orbit-normal component in the CM's orbital frame"),
    ("tether.current", "A", "Current in the tether, positive from A towards B; force I dl x B per segment in the dipole field"),
    ("reel.tensionCommand", "N", "Braking tension of the reel in tension mode (reel.mode = tension), >= 0: the payout accelerates while tension.A exceeds it and slows (or reels in) while it is larger"),
    ("endA.torque.x", "N.m", "Torque on rigid A about its centre of mass, body axis x (ignored unless endA.rigid)"),
    ("endA.torque.y", "N.m", "Torque on rigid A about its centre of mass, body axis y (ignored unless endA.rigid)"),
    ("endA.torque.z", "N.m", "Torque on rigid A about its centre of mass, body axis z (ignored unless endA.rigid)"),
    ("endB.torque.x", "N.m", "Torque on rigid B about its centre of mass, body axis x (ignored unless endB.rigid)"),
    ("endB.torque.y", "N.m", "Torque on rigid B about its centre of mass, body axis y (ignored unless endB.rigid)"),
    ("endB.torque.z", "N.m", "Torque on rigid B about its centre of mass, body axis z (ignored unless endB.rigid)"),
];

/// Index in [`INPUTS`] of `reel.tensionCommand`, the one input with a
/// lower bound (0 N: a reel cannot push the tether).
const TENSION_COMMAND: usize = 8;

/// The largest magnitude of any input (m/s, N, A, N.m). Far beyond every
/// physical value (and beyond the 1e12 m/s of reel.rate with which tests
/// provoke a discard), yet small enough that the state and outputs such as
/// energy.total (m v^2) stay finite: at reel.rate = 1e154 m/s the initial
/// kinetic energy was infinite.
const INPUT_LIMIT: f64 = 1e12;

/// The values an input accepts, for the documentation and the messages.
pub fn input_allowed(name: &str) -> &'static str {
    if name == INPUTS[TENSION_COMMAND].0 {
        "[0, 1e12]"
    } else {
        "[-1e12, 1e12]"
    }
}

/// The input with value reference `vr`, by index.
fn input_index(vr: u32) -> Option<usize> {
    vr.checked_sub(VR_REEL_RATE)
        .map(|i| i as usize)
        .filter(|&i| i < INPUTS.len())
}
/// Value reference of the first output.
const VR_OUTPUTS: u32 = 200;

/// The value of an output, by FMI type.
enum Out {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// One output: name, unit ("" for Integer/Boolean), meaning, accessor.
struct OutputSpec {
    name: String,
    unit: &'static str,
    description: String,
    get: Box<dyn Fn(&Outputs) -> Out + Send + Sync>,
}

fn output_specs() -> Vec<OutputSpec> {
    fn real(
        name: &str,
        unit: &'static str,
        d: &str,
        f: impl Fn(&Outputs) -> f64 + Send + Sync + 'static,
    ) -> OutputSpec {
        OutputSpec {
            name: name.to_string(),
            unit,
            description: d.to_string(),
            get: Box::new(move |o| Out::Real(f(o))),
        }
    }
    fn discrete(
        name: &str,
        d: &str,
        f: impl Fn(&Outputs) -> Out + Send + Sync + 'static,
    ) -> OutputSpec {
        OutputSpec {
            name: name.to_string(),
            unit: "",
            description: d.to_string(),
            get: Box::new(f),
        }
    }
    let mut v = vec![
        real(
            "tension.A",
            "N",
            "Tension in the segment at A's attachment, damping included",
            |o| o.tension_a,
        ),
        real(
            "tension.B",
            "N",
            "Tension in the segment at B's attachment, damping included",
            |o| o.tension_b,
        ),
        real("tension.max", "N", "Largest segment tension", |o| {
            o.tension_max
        }),
    ];
    for k in 0..PROFILE_POINTS {
        v.push(real(
            &format!("tension.profile[{}]", k + 1),
            "N",
            &format!("Tension at {}% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)", 10 * k),
            move |o| o.tension_profile[k],
        ));
    }
    v.extend([
        real(
            "elongation",
            "m",
            "length.stretched - length.unstretched",
            |o| o.elongation,
        ),
        real("strain.max", "1", "Largest segment strain", |o| {
            o.strain_max
        }),
        real(
            "length.unstretched",
            "m",
            "Deployed unstretched length",
            |o| o.length_unstretched,
        ),
        real(
            "length.stretched",
            "m",
            "Sum of segment lengths (arc length of the polyline)",
            |o| o.length_stretched,
        ),
        real(
            "distance",
            "m",
            "Straight-line distance between the attachment points",
            |o| o.distance,
        ),
        real(
            "libration.pitch",
            "rad",
            "In-plane libration: atan2(u.t, u.r) of the upward tether line in the CM orbital frame",
            |o| o.pitch,
        ),
        real(
            "libration.roll",
            "rad",
            "Out-of-plane libration: asin(u.h)",
            |o| o.roll,
        ),
        real(
            "cm.altitude",
            "m",
            "Altitude of the system centre of mass (above planet.radius; z under uniform gravity)",
            |o| o.cm_altitude,
        ),
        real(
            "energy.total",
            "J",
            "Kinetic + gravitational + elastic energy of bodies and deployed tether",
            |o| o.energy_total,
        ),
        real(
            "mass.total",
            "kg",
            "End bodies (including tether on the reel) + deployed tether",
            |o| o.mass_total,
        ),
        discrete("segments", "Current number of segments", |o| {
            Out::Integer(o.segments)
        }),
        discrete("slack", "Some segment carries zero tension", |o| {
            Out::Boolean(o.slack)
        }),
    ]);
    for (body, pos, vel) in [("endA", 0usize, 0usize), ("endB", 1, 1)] {
        for (c, axis) in ["x", "y", "z"].iter().enumerate() {
            v.push(real(
                &format!("{body}.position.{axis}"),
                "m",
                &format!("Position of {body}, {axis} (ECI; ground frame under uniform gravity)"),
                move |o| if pos == 0 { o.pos_a[c] } else { o.pos_b[c] },
            ));
        }
        for (c, axis) in ["x", "y", "z"].iter().enumerate() {
            v.push(real(
                &format!("{body}.velocity.{axis}"),
                "m/s",
                &format!("Velocity of {body}, {axis} (ECI; ground frame under uniform gravity)"),
                move |o| if vel == 0 { o.vel_a[c] } else { o.vel_b[c] },
            ));
        }
    }
    for (c, axis) in ["radial", "alongTrack", "normal"].iter().enumerate() {
        v.push(real(
            &format!("relative.{axis}"),
            "m",
            &format!("B relative to A in the system CM's orbital frame: {axis}"),
            move |o| o.relative[c],
        ));
    }
    v.extend([
        real(
            "drag.tether",
            "N",
            "Magnitude of the total aerodynamic drag on the tether segments",
            |o| o.drag_tether,
        ),
        real(
            "drag.endA",
            "N",
            "Magnitude of the aerodynamic drag on A",
            |o| o.drag_a,
        ),
        real(
            "drag.endB",
            "N",
            "Magnitude of the aerodynamic drag on B",
            |o| o.drag_b,
        ),
        real(
            "electrodynamic.force",
            "N",
            "Magnitude of the total electrodynamic force I dl x B on the tether",
            |o| o.electrodynamic,
        ),
    ]);
    v.extend([
        discrete(
            "broken",
            "The tether has severed at a segment whose tension reached tether.breakingTension",
            |o| Out::Boolean(o.broken),
        ),
        discrete(
            "solver.steps",
            "Accepted internal integrator steps since initialization",
            |o| Out::Integer(o.solver_steps),
        ),
        discrete(
            "solver.rejectedSteps",
            "Rejected internal integrator steps (error test or Newton failure) since initialization",
            |o| Out::Integer(o.solver_rejected),
        ),
        real(
            "reel.speed",
            "m/s",
            "Payout speed at the reel, positive paying out: the applied reel.rate (zero once retrieval stops at reel.minLength), or the state of a tension-mode reel",
            |o| o.reel_speed,
        ),
    ]);
    for (end, attitude, rate) in [
        (
            "endA",
            (|o: &Outputs| o.attitude_a) as fn(&Outputs) -> [f64; 4],
            (|o: &Outputs| o.rate_a) as fn(&Outputs) -> Vec3,
        ),
        ("endB", |o: &Outputs| o.attitude_b, |o: &Outputs| o.rate_b),
    ] {
        for (k, c) in ["w", "x", "y", "z"].into_iter().enumerate() {
            v.push(real(
                &format!("{end}.attitude.{c}"),
                "1",
                &format!("Attitude quaternion of {end}, component {c}: body axes to the CM's orbital frame (radial, along-track, normal), w >= 0; 1, 0, 0, 0 for a point mass"),
                move |o| attitude(o)[k],
            ));
        }
        for (k, c) in ["x", "y", "z"].into_iter().enumerate() {
            v.push(real(
                &format!("{end}.rate.{c}"),
                "rad/s",
                &format!("Absolute angular velocity of {end}, body axis {c} (what a gyro measures); 0 for a point mass"),
                move |o| rate(o)[k],
            ));
        }
    }
    for (c, axis) in ["radial", "alongTrack", "normal"].into_iter().enumerate() {
        for k in 0..PROFILE_POINTS {
            v.push(real(
                &format!("shape.{axis}[{}]", k + 1),
                "m",
                &format!("Tether shape: {axis} position, in the CM's orbital frame, of the point at {}% of the unstretched arc length from A, relative to the tether's end at A (piecewise linear between nodes)", 10 * k),
                move |o| o.shape[k][c],
            ));
        }
    }
    v
}

/// The tether FMU instance.
pub struct TetherSlave {
    params: Params,
    /// Input values, in [`INPUTS`] order.
    inputs: [f64; INPUTS.len()],
    experiment: Experiment,
    sim: Option<Simulation>,
    /// fmi2ExitInitializationMode succeeded: the initial state is fixed and
    /// `sim` is the running simulation. Before that, `sim` is only a preview
    /// of the initial state for outputs read in initialization mode and is
    /// rebuilt whenever something it was built from changes.
    initialized: bool,
    outputs: Vec<OutputSpec>,
}

impl TetherSlave {
    fn param_spec(vr: u32) -> Option<&'static crate::model::params::ParamSpec> {
        vr.checked_sub(VR_PARAMETERS)
            .and_then(|i| PARAMETERS.get(i as usize))
    }

    fn output(&self, vr: u32) -> Option<&OutputSpec> {
        vr.checked_sub(VR_OUTPUTS)
            .and_then(|i| self.outputs.get(i as usize))
    }

    fn rel_tol(&self) -> f64 {
        self.experiment
            .tolerance
            .unwrap_or(self.params.solver_rel_tol)
    }

    /// The simulation, built from the current parameters if needed (in
    /// initialization mode outputs are computed from the initial state).
    fn simulation(&mut self) -> Result<&Simulation, String> {
        if self.sim.is_none() {
            let mut sim = Simulation::new(
                &self.params,
                self.experiment.start_time,
                self.inputs[0],
                self.rel_tol(),
            )?;
            apply_inputs(&mut sim, &self.inputs);
            self.sim = Some(sim);
        }
        self.sim.as_ref().ok_or_else(|| "no simulation".to_string())
    }

    fn read_output(&mut self, vr: u32) -> Result<Out, String> {
        let spec_index = vr - VR_OUTPUTS;
        self.simulation()?;
        let sim = self.sim.as_mut().ok_or("no simulation")?;
        let spec = &self.outputs[spec_index as usize];
        match (spec.get)(sim.outputs()) {
            // Never fmi2OK with a value that is not a number (found by
            // fuzz/parameters: in initialization mode, parameters at the
            // edge of their ranges gave an infinite elongation).
            Out::Real(x) if !x.is_finite() => Err(format!(
                "{} = {x} is not finite: the parameters and inputs are beyond what the model can represent",
                spec.name
            )),
            out => Ok(out),
        }
    }

    fn set_param(&mut self, vr: u32, v: Value) -> Result<(), String> {
        let spec = Self::param_spec(vr)
            .ok_or_else(|| format!("value reference {vr} is not a parameter"))?;
        if let Value::Real(x) = v {
            if !x.is_finite() {
                return Err(format!(
                    "{} = {} is not a finite number; allowed range {}",
                    spec.name,
                    describe_value(v),
                    spec.range.describe()
                ));
            }
        }
        if spec.tunable {
            check_value(spec, v)?;
        }
        (spec.set)(&mut self.params, v);
        if spec.tunable {
            let tol = self.rel_tol();
            if let Some(sim) = self.sim.as_mut() {
                sim.rel_tol = tol;
                sim.params.solver_max_steps = self.params.solver_max_steps;
            }
        } else {
            self.sim = None;
        }
        Ok(())
    }

    /// `name = value` of every Real output that is not finite.
    fn non_finite_outputs(&mut self) -> Vec<String> {
        let Some(sim) = self.sim.as_mut() else {
            return Vec::new();
        };
        let o = sim.outputs();
        self.outputs
            .iter()
            .filter_map(|spec| match (spec.get)(o) {
                Out::Real(x) if !x.is_finite() => Some(format!("{} = {x}", spec.name)),
                _ => None,
            })
            .collect()
    }

    fn get_param(&self, vr: u32) -> Result<Value, String> {
        Self::param_spec(vr)
            .map(|s| (s.get)(&self.params))
            .ok_or_else(|| format!("value reference {vr} is not a parameter"))
    }
}

/// The solver counters of one communication step, for `logSolver`.
fn solver_counts(s: &crate::solver::SolverStats) -> String {
    format!(
        "{} steps, {} rejected, {} Newton iterations, {} Newton failures, {} RHS evaluations, {} Jacobians",
        s.steps, s.rejected, s.newton_iterations, s.newton_failures, s.rhs_evaluations, s.jacobians
    )
}

/// Hand the input values to a simulation.
fn apply_inputs(sim: &mut Simulation, inputs: &[f64; INPUTS.len()]) {
    sim.set_reel_rate(inputs[0]);
    sim.set_thrust(false, Vec3::new(inputs[1], inputs[2], inputs[3]));
    sim.set_thrust(true, Vec3::new(inputs[4], inputs[5], inputs[6]));
    sim.set_current(inputs[7]);
    sim.set_reel_tension(inputs[TENSION_COMMAND]);
    sim.set_torque(End::A, Vec3::new(inputs[9], inputs[10], inputs[11]));
    sim.set_torque(End::B, Vec3::new(inputs[12], inputs[13], inputs[14]));
}

/// The interface description (units, types, variables, default experiment).
pub fn model_info() -> ModelInfo {
    let mut variables = Vec::new();
    for (i, spec) in PARAMETERS.iter().enumerate() {
        let vr = VR_PARAMETERS + i as u32;
        let var = match (spec.kind, spec.default) {
            (Kind::Real, Value::Real(x)) => {
                let mut v = ScalarVariable::real(spec.name, vr).unit(spec.unit).start(x);
                if spec.unit == "rad" || spec.unit == "rad/s" {
                    v = v.display_unit(if spec.unit == "rad" { "deg" } else { "deg/s" });
                }
                v
            }
            (Kind::Integer, Value::Integer(n)) => ScalarVariable::integer(spec.name, vr)
                .min(spec.range.min as i32)
                .max(spec.range.max as i32)
                .start(n),
            (Kind::Boolean, Value::Boolean(b)) => ScalarVariable::boolean(spec.name, vr).start(b),
            (Kind::Enumeration(t), Value::Enumeration(n)) => {
                ScalarVariable::enumeration(spec.name, vr, t).start(n)
            }
            _ => ScalarVariable::real(spec.name, vr),
        };
        variables.push(
            var.causality(Causality::Parameter)
                .variability(if spec.tunable {
                    Variability::Tunable
                } else {
                    Variability::Fixed
                })
                .description(spec.description),
        );
    }
    for (k, (name, unit, description)) in INPUTS.iter().enumerate() {
        variables.push(
            ScalarVariable::real(name, VR_REEL_RATE + k as u32)
                .causality(Causality::Input)
                .variability(Variability::Continuous)
                .unit(unit)
                .start(0.0)
                .description(description),
        );
    }
    for (i, spec) in output_specs().iter().enumerate() {
        let vr = VR_OUTPUTS + i as u32;
        // The FMI type follows from the type the accessor returns.
        let var = match (spec.get)(&Outputs::default()) {
            Out::Integer(_) => {
                ScalarVariable::integer(&spec.name, vr).variability(Variability::Discrete)
            }
            Out::Boolean(_) => {
                ScalarVariable::boolean(&spec.name, vr).variability(Variability::Discrete)
            }
            Out::Real(_) => {
                let v = ScalarVariable::real(&spec.name, vr)
                    .variability(Variability::Continuous)
                    .unit(spec.unit);
                if spec.unit == "rad" {
                    v.display_unit("deg")
                } else {
                    v
                }
            }
        };
        variables.push(
            var.causality(Causality::Output)
                .description(&spec.description),
        );
    }
    let mu = 3.986004418e14_f64;
    let a = 6378137.0 + 300e3_f64;
    let period = std::f64::consts::TAU * (a.powi(3) / mu).sqrt();
    ModelInfo {
        model_name: "Tether".into(),
        model_identifier: "Tether".into(),
        description: "Extensible, massive space tether between two end bodies in orbit: lumped-mass cable, central/J2/uniform gravity, reel deployment and retrieval, implicit SDIRK4 or explicit Dormand-Prince integration".into(),
        author: "tether-fmu developers".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        generation_tool: format!("tether-fmu {}", env!("CARGO_PKG_VERSION")),
        log_categories: Vec::new(),
        default_experiment: Some(DefaultExperiment { start_time: 0.0, stop_time: (period * 10.0).round() / 10.0, step_size: 10.0, tolerance: None }),
        unit_definitions: vec![
            Unit::si("1", [0; 8]),
            Unit::si("m", [0, 1, 0, 0, 0, 0, 0, 0]).with_display_unit("km", 1e-3, 0.0),
            Unit::si("m3/s2", [0, 3, -2, 0, 0, 0, 0, 0]),
            Unit::si("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
            Unit::si("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]),
            Unit::si("rad", [0, 0, 0, 0, 0, 0, 0, 1]).with_display_unit("deg", 180.0 / std::f64::consts::PI, 0.0),
            Unit::si("rad/s", [0, 0, -1, 0, 0, 0, 0, 1]).with_display_unit("deg/s", 180.0 / std::f64::consts::PI, 0.0),
            Unit::si("kg", [1, 0, 0, 0, 0, 0, 0, 0]),
            Unit::si("kg/m", [1, -1, 0, 0, 0, 0, 0, 0]),
            Unit::si("N", [1, 1, -2, 0, 0, 0, 0, 0]),
            Unit::si("N.s", [1, 1, -1, 0, 0, 0, 0, 0]),
            Unit::si("J", [1, 2, -2, 0, 0, 0, 0, 0]),
            Unit::si("m2", [0, 2, 0, 0, 0, 0, 0, 0]),
            Unit::si("A", [0, 0, 0, 1, 0, 0, 0, 0]),
            Unit::si("T", [1, 0, -2, -1, 0, 0, 0, 0]),
            Unit::si("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0]),
            Unit::si("N.m", [1, 2, -2, 0, 0, 0, 0, 0]),
        ],
        type_definitions: vec![
            EnumerationType::new("GravityModel", &[("central", 1, "Point-mass planet with optional J2"), ("uniform", 2, "Constant g along -z of a ground frame")]),
            EnumerationType::new("SolverMethod", &[("implicit", 1, "SDIRK4, L-stable, block-tridiagonal Newton"), ("explicit", 2, "Dormand-Prince 5(4)")]),
        ],
        variables,
    }
}

impl Slave for TetherSlave {
    /// About 116 days (some 1800 low orbits): beyond any communication step
    /// a co-simulation uses, and one that the default system integrates in
    /// seconds. A step of 1e8 s takes a minute, 1e300 s would take forever.
    const MAX_COMMUNICATION_STEP: f64 = 1e7;

    fn model_info() -> ModelInfo {
        model_info()
    }

    fn instantiate(_ctx: &InstanceContext) -> Self {
        TetherSlave {
            params: Params::default(),
            inputs: [0.0; INPUTS.len()],
            experiment: Experiment {
                tolerance: None,
                start_time: 0.0,
                stop_time: None,
            },
            sim: None,
            initialized: false,
            outputs: output_specs(),
        }
    }

    fn setup_experiment(&mut self, experiment: Experiment) {
        self.experiment = experiment;
        self.sim = None;
    }

    fn exit_initialization_mode(&mut self, log: &Logger) -> Result<(), String> {
        if let Some(tol) = self.experiment.tolerance {
            if !(tol > 0.0 && tol.is_finite()) {
                return Err(format!("fmi2SetupExperiment tolerance = {tol:e} is not a positive number; allowed range [1e-12, 1e-2]"));
            }
            if !(1e-12..=1e-2).contains(&tol) {
                log.warning(&format!(
                    "fmi2SetupExperiment tolerance = {tol:e} is outside [1e-12, 1e-2]; clamped"
                ));
                self.experiment.tolerance = Some(tol.clamp(1e-12, 1e-2));
            }
        }
        self.sim = None;
        self.simulation()?;
        let bad = self.non_finite_outputs();
        if !bad.is_empty() {
            self.sim = None;
            return Err(format!(
                "the initial state gives non-finite outputs ({}): the parameters and inputs are beyond what the model can represent",
                bad.join(", ")
            ));
        }
        self.initialized = true;
        if log.debug_enabled("logEvents") {
            if let Some(sim) = self.sim.as_mut() {
                let rel_tol = sim.rel_tol;
                let o = sim.outputs();
                log.event(&format!(
                    "initialized: {} segments, tension A {:.6} N, B {:.6} N, elongation {:.6} m, relTol {:e}",
                    o.segments, o.tension_a, o.tension_b, o.elongation, rel_tol
                ));
            }
        }
        Ok(())
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        if let Some(k) = input_index(vr) {
            return Ok(self.inputs[k]);
        }
        if self.output(vr).is_some() {
            return match self.read_output(vr)? {
                Out::Real(x) => Ok(x),
                _ => Err(format!("value reference {vr} is not a Real")),
            };
        }
        match self.get_param(vr)? {
            Value::Real(x) => Ok(x),
            _ => Err(format!("value reference {vr} is not a Real")),
        }
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        if self.output(vr).is_some() {
            return match self.read_output(vr)? {
                Out::Integer(i) => Ok(i),
                _ => Err(format!("value reference {vr} is not an Integer")),
            };
        }
        match self.get_param(vr)? {
            Value::Integer(i) | Value::Enumeration(i) => Ok(i),
            _ => Err(format!("value reference {vr} is not an Integer")),
        }
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        if self.output(vr).is_some() {
            return match self.read_output(vr)? {
                Out::Boolean(b) => Ok(b),
                _ => Err(format!("value reference {vr} is not a Boolean")),
            };
        }
        match self.get_param(vr)? {
            Value::Boolean(b) => Ok(b),
            _ => Err(format!("value reference {vr} is not a Boolean")),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        if let Some(k) = input_index(vr) {
            let (name, unit, _) = INPUTS[k];
            let allowed = input_allowed(name);
            if !value.is_finite() {
                return Err(format!(
                    "{name} = {value} is not a finite number; allowed range {allowed} {unit}"
                ));
            }
            if k == TENSION_COMMAND && value < 0.0 {
                return Err(format!(
                    "{name} = {} N is negative: a reel cannot push the tether; allowed range {allowed} N",
                    format_real(value)
                ));
            }
            if value.abs() > INPUT_LIMIT {
                return Err(format!(
                    "{name} = {} {unit} is outside the allowed range {allowed} {unit}",
                    format_real(value)
                ));
            }
            self.inputs[k] = value;
            if self.initialized {
                if let Some(sim) = self.sim.as_mut() {
                    apply_inputs(sim, &self.inputs);
                }
            } else {
                // Before fmi2ExitInitializationMode the initial state itself
                // depends on the inputs (paid-out material moves with the
                // reel): rebuild the preview, so that outputs read in
                // initialization mode see the new value.
                self.sim = None;
            }
            return Ok(());
        }
        self.set_param(vr, Value::Real(value))
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        let spec = Self::param_spec(vr)
            .ok_or_else(|| format!("value reference {vr} is not an Integer parameter"))?;
        // Checked when set: a mode stored as a flag (reel.mode,
        // atmosphere.model) would otherwise lose an out-of-range value.
        match spec.kind {
            Kind::Enumeration(_) => {
                check_value(spec, Value::Enumeration(value))?;
                self.set_param(vr, Value::Enumeration(value))
            }
            _ => {
                check_value(spec, Value::Integer(value))?;
                self.set_param(vr, Value::Integer(value))
            }
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        self.set_param(vr, Value::Boolean(value))
    }

    fn do_step(&mut self, current_time: f64, step: f64, log: &Logger) -> StepOutcome {
        let sim = match self.sim.as_mut() {
            Some(sim) => sim,
            None => return StepOutcome::Error("the model was not initialized".into()),
        };
        let t_end = current_time + step;
        let stats_before = sim.stats();
        match sim.advance(t_end) {
            Ok(report) => {
                for w in &report.warnings {
                    log.warning(w);
                }
                if log.debug_enabled("logEvents") {
                    for e in &report.events {
                        log.event(e);
                    }
                    if report.inserted + report.removed > 0 {
                        log.event(&format!(
                            "t = {t_end} s: {} nodes inserted, {} removed at the reel; {} segments",
                            report.inserted,
                            report.removed,
                            sim.system.segments()
                        ));
                    }
                }
                if log.debug_enabled("logSolver") {
                    log.solver(&format!("t = {t_end} s: {}", solver_counts(&report.stats)));
                }
                // Never fmi2OK with outputs that are not numbers: the state
                // is beyond repair (it can only come from a forged FMU
                // state or a model bug), so fmi2Error, state Error.
                let bad = self.non_finite_outputs();
                if !bad.is_empty() {
                    return StepOutcome::Error(format!(
                        "the state at t = {t_end} s gives non-finite outputs ({})",
                        bad.join(", ")
                    ));
                }
                StepOutcome::Complete
            }
            Err(f) => {
                // One logSolver line per communication step, failed ones too:
                // that is where the counts matter most.
                if log.debug_enabled("logSolver") {
                    log.solver(&format!(
                        "t = {} s (step to {t_end} s discarded): {}",
                        f.t,
                        solver_counts(&sim.stats().since(&stats_before))
                    ));
                }
                StepOutcome::Discard {
                    last_successful_time: f.t,
                    message: f.message,
                }
            }
        }
    }

    fn save_state(&self, out: &mut Vec<u8>) {
        for x in &self.inputs {
            out.extend_from_slice(&x.to_le_bytes());
        }
        out.extend_from_slice(&self.experiment.start_time.to_le_bytes());
        out.extend_from_slice(&self.experiment.tolerance.unwrap_or(-1.0).to_le_bytes());
        out.extend_from_slice(&self.experiment.stop_time.unwrap_or(f64::NAN).to_le_bytes());
        let mut params = Vec::new();
        for spec in PARAMETERS {
            params.extend_from_slice(
                &match (spec.get)(&self.params) {
                    Value::Real(x) => x,
                    Value::Integer(i) | Value::Enumeration(i) => i as f64,
                    Value::Boolean(b) => f64::from(u8::from(b)),
                }
                .to_le_bytes(),
            );
        }
        out.extend_from_slice(&params);
        out.push(u8::from(self.initialized));
        match &self.sim {
            Some(sim) => {
                out.push(1);
                sim.save(out);
            }
            None => out.push(0),
        }
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let ni = INPUTS.len();
        // Numbers, then the initialized flag and the simulation flag.
        let head = 8 * (ni + 3 + PARAMETERS.len()) + 2;
        if bytes.len() < head {
            return Err(format!(
                "saved state is {} bytes, shorter than its {head}-byte header",
                bytes.len()
            ));
        }
        let f = |i: usize| {
            let mut b = [0u8; 8];
            b.copy_from_slice(&bytes[8 * i..8 * i + 8]);
            f64::from_le_bytes(b)
        };
        let mut inputs = [0.0; INPUTS.len()];
        for (k, x) in inputs.iter_mut().enumerate() {
            *x = f(k);
        }
        let start_time = f(ni);
        let tol = f(ni + 1);
        let stop = f(ni + 2);
        let mut params = Params::default();
        for (k, spec) in PARAMETERS.iter().enumerate() {
            let x = f(ni + 3 + k);
            let v = match spec.default {
                Value::Real(_) => Value::Real(x),
                Value::Integer(_) => Value::Integer(x as i32),
                Value::Enumeration(_) => Value::Enumeration(x as i32),
                Value::Boolean(_) => Value::Boolean(x != 0.0),
            };
            (spec.set)(&mut params, v);
        }
        if !inputs.iter().all(|x| x.abs() <= INPUT_LIMIT)
            || inputs[TENSION_COMMAND] < 0.0
            || !start_time.is_finite()
        {
            return Err(
                "saved state holds an input outside its allowed range or a non-finite start time"
                    .into(),
            );
        }
        let initialized = match bytes[head - 2] {
            0 => false,
            1 => true,
            b => {
                return Err(format!(
                    "saved state has initialized flag {b}, expected 0 or 1"
                ))
            }
        };
        let sim = match bytes[head - 1] {
            0 => None,
            1 => Some(Simulation::load(&bytes[head..])?),
            b => {
                return Err(format!(
                    "saved state has simulation flag {b}, expected 0 or 1"
                ))
            }
        };
        self.params = params;
        self.inputs = inputs;
        self.experiment = Experiment {
            tolerance: if tol > 0.0 { Some(tol) } else { None },
            start_time,
            stop_time: if stop.is_finite() { Some(stop) } else { None },
        };
        if initialized && sim.is_none() {
            return Err("saved state is initialized but holds no simulation".into());
        }
        self.sim = sim;
        self.initialized = initialized;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variable_table_is_valid() {
        let info = model_info();
        if let Err(problems) = info.validate() {
            panic!("{}", problems.join("\n"));
        }
    }

    fn velocity_b_x(s: &mut TetherSlave) -> f64 {
        let vr = VR_OUTPUTS
            + output_specs()
                .iter()
                .position(|o| o.name == "endB.velocity.x")
                .unwrap() as u32;
        s.get_real(vr).unwrap()
    }

    /// Outputs read in initialization mode follow an input set after they
    /// were first read, also through a saved and restored state; after
    /// initialization an input no longer changes the initial state.
    #[test]
    fn initialization_mode_outputs_follow_inputs() {
        let log = Logger::null();
        let ctx = InstanceContext::default();
        let mut fresh = TetherSlave::instantiate(&ctx);
        fresh.set_real(VR_REEL_RATE, 5.0).unwrap();
        let expected = velocity_b_x(&mut fresh);

        let mut s = TetherSlave::instantiate(&ctx);
        let at_rest = velocity_b_x(&mut s);
        assert_ne!(at_rest, expected);
        let mut saved = Vec::new();
        s.save_state(&mut saved);
        s.set_real(VR_REEL_RATE, 5.0).unwrap();
        assert_eq!(velocity_b_x(&mut s), expected);

        let mut r = TetherSlave::instantiate(&ctx);
        r.load_state(&saved).unwrap();
        assert_eq!(velocity_b_x(&mut r), at_rest);
        r.set_real(VR_REEL_RATE, 5.0).unwrap();
        assert_eq!(velocity_b_x(&mut r), expected);

        let mut i = TetherSlave::instantiate(&ctx);
        i.exit_initialization_mode(&log).unwrap();
        i.set_real(VR_REEL_RATE, 5.0).unwrap();
        assert_eq!(velocity_b_x(&mut i), at_rest);
        let mut saved = Vec::new();
        i.save_state(&mut saved);
        let mut j = TetherSlave::instantiate(&ctx);
        j.load_state(&saved).unwrap();
        j.set_real(VR_REEL_RATE, 0.0).unwrap();
        assert_eq!(velocity_b_x(&mut j), at_rest);
        assert!(j.load_state(&saved[..saved.len() - 1]).is_err());
    }

    /// Inputs beyond [-1e12, 1e12] are refused with the range; and should
    /// an initial state still give a non-finite output (reel.rate = 1e154
    /// made energy.total infinite), initialization fails naming it.
    #[test]
    fn absurd_inputs_are_refused_and_non_finite_initial_outputs_fail() {
        let log = Logger::null();
        let mut s = TetherSlave::instantiate(&InstanceContext::default());
        let e = s.set_real(VR_REEL_RATE, 1e154).unwrap_err();
        assert!(
            e.contains("reel.rate = 1e154 m/s is outside the allowed range [-1e12, 1e12] m/s"),
            "{e}"
        );
        assert!(s.set_real(VR_REEL_RATE, -1e12).is_ok());
        s.inputs[0] = 1e154; // past every check
                             // Reading it in initialization mode is an error too, never a value
                             // that is not a number (fuzz/parameters found an infinite
                             // elongation read with fmi2OK there).
        let energy = s
            .outputs
            .iter()
            .position(|o| o.name == "energy.total")
            .unwrap();
        let Err(e) = s.read_output(VR_OUTPUTS + energy as u32) else {
            panic!("a non-finite output was read");
        };
        assert!(e.contains("energy.total = inf is not finite"), "{e}");
        let e = s.exit_initialization_mode(&log).unwrap_err();
        assert!(
            e.contains("non-finite outputs") && e.contains("energy.total = "),
            "{e}"
        );
        assert!(!s.initialized);
    }

    /// The checked-in modelDescription.xml is the one generated from the table.
    #[test]
    fn checked_in_model_description_is_current() {
        let generated = fmi2::xml::model_description(&model_info());
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/modelDescription/modelDescription.xml"
        );
        let on_disk = std::fs::read_to_string(path).unwrap_or_default();
        assert!(
            on_disk == generated,
            "modelDescription/modelDescription.xml is stale: run `cargo run --bin package -- --write-model-description`"
        );
    }
}
