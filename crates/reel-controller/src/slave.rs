//! The controller behind the generic FMI 2.0 layer: the variable table (the
//! single source of truth for `modelDescription.xml` and the README table),
//! get/set, the step (the program integration) and the FMU state.

use crate::law::{Law, ProgramState};
use crate::params::{defaults, fmt, Kind, NP, P, PARAMETERS};
use fmi2::slave::{Experiment, InstanceContext, Slave, StepOutcome};
use fmi2::variables::{
    Causality, DefaultExperiment, EnumerationType, ModelInfo, ScalarVariable, Unit, Variability,
};
use fmi2::Logger;

/// Value reference of the first parameter; parameters follow in
/// [`PARAMETERS`] order.
const VR_PARAMETERS: u32 = 1;
/// Value reference of the first input.
const VR_INPUTS: u32 = 100;
/// Value reference of the first output.
const VR_OUTPUTS: u32 = 200;

/// The inputs: name, unit, lower bound, meaning. All Real, start 0,
/// continuous, upper bound [`INPUT_LIMIT`].
pub const INPUTS: [(&str, &str, f64, &str); 3] = [
    ("length.unstretched", "m", 0.0, "Measured deployed length L (Tether's length.unstretched)"),
    ("reel.speed", "m/s", -INPUT_LIMIT, "Measured payout speed L', positive paying out (Tether's reel.speed)"),
    ("tension.A", "N", 0.0, "Measured tension at the reel (Tether's tension.A); monitored only: tension.error = tension.A - the law's tension"),
];

/// The largest magnitude of an input (m, m/s, N).
const INPUT_LIMIT: f64 = 1e12;

/// The supported range of input `k`, for the documentation and messages.
pub fn input_range(k: usize) -> String {
    format!("[{}, 1e12]", fmt(INPUTS[k].2))
}

/// The outputs: name, unit ("" for Integer / Boolean), meaning.
pub const OUTPUTS: [(&str, &str, &str); 11] = [
    ("reel.tensionCommand", "N", "Tension mode: the Rupp law max(0, m Omega^2 [a (L_p - L_k) + b L_p'/Omega + c L_k] + K_L (L - L_p) + K_V (L' - L_p')), m = m_red + rho L_p / 2; 0 in rate mode"),
    ("reel.rate", "m/s", "Rate mode: L_p' - rate.gain (L - L_p); 0 in tension mode"),
    ("program.length", "m", "Nominal length L_p of the program at the current time"),
    ("program.speed", "m/s", "Nominal speed L_p' of the program"),
    ("program.pitch", "rad", "In-plane libration angle of the program's two-body model"),
    ("program.pitchRate", "rad/s", "Rate of program.pitch"),
    ("program.tension", "N", "Nominal (feedforward) term of the law along the program, m Omega^2 [a (L_p - L_k) + b L_p'/Omega + c L_k]"),
    ("tension.error", "N", "tension.A - max(0, the law's tension) (monitoring, in both modes)"),
    ("orbit.rate", "rad/s", "Orbit rate Omega = sqrt(planet.mu / (planet.radius + orbit.altitude)^3)"),
    ("program.phase", "", "1 deploying to / station-keeping at program.targetLength, 2 retrieving to program.finalLength"),
    ("command.saturated", "", "The law asked for a negative tension, clipped to 0 (a reel cannot push)"),
];
const O_PHASE: usize = 9;
const O_SATURATED: usize = 10;

/// Values of the outputs at the current time and inputs.
struct Outputs {
    real: [f64; 9],
    phase: i32,
    saturated: bool,
}

/// The controller instance.
pub struct ReelController {
    /// Parameter values in [`PARAMETERS`] order.
    params: [f64; NP],
    /// Input values in [`INPUTS`] order.
    inputs: [f64; 3],
    /// Start time of the experiment (s).
    start_time: f64,
    /// Time of `program` (s).
    time: f64,
    /// Program state at `time`.
    program: ProgramState,
    /// fmi2ExitInitializationMode succeeded.
    initialized: bool,
    /// Tolerance of fmi2SetupExperiment (not used; warned about when absurd).
    tolerance: Option<f64>,
}

impl ReelController {
    fn law(&self) -> Law {
        let p = &self.params;
        let (ma, mb) = (p[P::MASS_A], p[P::MASS_B]);
        Law {
            a: p[P::A],
            b: p[P::B],
            c: p[P::C],
            k_l: p[P::K_L],
            k_v: p[P::K_V],
            m_red: ma * mb / (ma + mb),
            rho: p[P::RHO],
            omega: (p[P::MU] / (p[P::RADIUS] + p[P::ALTITUDE]).powi(3)).sqrt(),
        }
    }

    /// Retrieving (L_k = program.finalLength) at time `t` (s).
    fn retrieving(&self, t: f64) -> bool {
        self.params[P::RETRIEVE] == 1.0 && t >= self.params[P::RETRIEVE_TIME]
    }

    fn target(&self, t: f64) -> f64 {
        if self.retrieving(t) {
            self.params[P::FINAL]
        } else {
            self.params[P::TARGET]
        }
    }

    /// Program back to its initial state at the start time.
    fn restart_program(&mut self) {
        self.time = self.start_time;
        self.program = [self.params[P::L0], self.params[P::V0], 0.0, 0.0];
    }

    fn outputs(&self) -> Outputs {
        let law = self.law();
        let target = self.target(self.time);
        let [length, speed, tension_a] = self.inputs;
        let (raw, nominal) = law.tension_command(&self.program, target, length, speed);
        let tension = raw.max(0.0);
        let rate = self.program[1] - self.params[P::RATE_GAIN] * (length - self.program[0]);
        let tension_mode = self.params[P::MODE] == 1.0;
        Outputs {
            real: [
                if tension_mode { tension } else { 0.0 },
                if tension_mode { 0.0 } else { rate },
                self.program[0],
                self.program[1],
                self.program[2],
                self.program[3],
                nominal,
                tension_a - tension,
                law.omega,
            ],
            phase: if self.retrieving(self.time) { 2 } else { 1 },
            saturated: tension_mode && raw < 0.0,
        }
    }

    fn param_index(vr: u32) -> Option<usize> {
        vr.checked_sub(VR_PARAMETERS)
            .map(|i| i as usize)
            .filter(|&i| i < NP)
    }

    /// The message for parameter `i` holding the unsupported value shown as
    /// `shown`.
    fn range_error(i: usize, shown: &str) -> String {
        let spec = &PARAMETERS[i];
        let unit = if spec.unit.is_empty() || spec.unit == "1" {
            String::new()
        } else {
            format!(" {}", spec.unit)
        };
        format!(
            "{} = {shown}{unit} is outside the allowed range {}",
            spec.name,
            spec.range()
        )
    }

    /// Set parameter `vr` to `x` (shown as `shown` in messages). A value that
    /// is not a number, of a tunable parameter, or of an enumeration or
    /// Boolean is refused here; the range of a fixed Real parameter is
    /// checked at fmi2ExitInitializationMode, as for Tether.
    fn set_param(&mut self, vr: u32, x: f64, shown: &str) -> Result<(), String> {
        let i = Self::param_index(vr)
            .ok_or_else(|| format!("value reference {vr} is not a parameter"))?;
        let spec = &PARAMETERS[i];
        if (!x.is_finite() || spec.tunable || spec.kind != Kind::Real) && !spec.accepts(x) {
            return Err(Self::range_error(i, shown));
        }
        self.params[i] = x;
        if !self.initialized {
            self.restart_program();
        }
        Ok(())
    }

    /// Every check that needs more than one parameter, and finite initial
    /// outputs.
    fn check_initial(&self) -> Result<(), String> {
        for (i, x) in self.params.iter().enumerate() {
            if !PARAMETERS[i].accepts(*x) {
                return Err(Self::range_error(i, &fmt(*x)));
            }
        }
        let omega = self.law().omega;
        if !(omega.is_finite() && omega > 0.0) {
            return Err(format!(
                "orbit rate sqrt(planet.mu / (planet.radius + orbit.altitude)^3) = {} rad/s is not a positive number (planet.mu = {}, planet.radius = {} m, orbit.altitude = {} m)",
                fmt(omega), fmt(self.params[P::MU]), fmt(self.params[P::RADIUS]), fmt(self.params[P::ALTITUDE])
            ));
        }
        let o = self.outputs();
        let bad: Vec<String> = o
            .real
            .iter()
            .zip(OUTPUTS.iter())
            .filter(|(x, _)| !x.is_finite())
            .map(|(x, (n, _, _))| format!("{n} = {x}"))
            .collect();
        if !bad.is_empty() {
            return Err(format!(
                "the initial state gives non-finite outputs ({}): the parameters and inputs are beyond what the model can represent",
                bad.join(", ")
            ));
        }
        Ok(())
    }
}

/// The interface description.
pub fn model_info() -> ModelInfo {
    let mut variables = Vec::new();
    for (i, spec) in PARAMETERS.iter().enumerate() {
        let vr = VR_PARAMETERS + i as u32;
        let var = match spec.kind {
            Kind::Real => ScalarVariable::real(spec.name, vr)
                .unit(spec.unit)
                .start(spec.default),
            Kind::Mode => {
                ScalarVariable::enumeration(spec.name, vr, "ControlMode").start(spec.default as i32)
            }
            Kind::Boolean => ScalarVariable::boolean(spec.name, vr).start(spec.default != 0.0),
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
    for (k, (name, unit, _, description)) in INPUTS.iter().enumerate() {
        variables.push(
            ScalarVariable::real(name, VR_INPUTS + k as u32)
                .causality(Causality::Input)
                .variability(Variability::Continuous)
                .unit(unit)
                .start(0.0)
                .description(description),
        );
    }
    for (k, (name, unit, description)) in OUTPUTS.iter().enumerate() {
        let vr = VR_OUTPUTS + k as u32;
        let var = match k {
            O_PHASE => ScalarVariable::integer(name, vr).variability(Variability::Discrete),
            O_SATURATED => ScalarVariable::boolean(name, vr).variability(Variability::Discrete),
            _ => {
                let v = ScalarVariable::real(name, vr)
                    .variability(Variability::Continuous)
                    .unit(unit);
                match *unit {
                    "rad" => v.display_unit("deg"),
                    "rad/s" => v.display_unit("deg/s"),
                    _ => v,
                }
            }
        };
        variables.push(var.causality(Causality::Output).description(description));
    }
    let deg = 180.0 / std::f64::consts::PI;
    ModelInfo {
        model_name: "ReelController".into(),
        model_identifier: "ReelController".into(),
        description: "Rupp-type tether deployment/retrieval controller for Tether.fmu: a nominal length program integrated inside the FMU (two-body pendulum of varying length, RK4) plus length and speed feedback, commanding the reel tension or rate".into(),
        author: "tether-fmu developers".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        generation_tool: format!("tether-fmu reel-controller {}", env!("CARGO_PKG_VERSION")),
        log_categories: Vec::new(),
        default_experiment: Some(DefaultExperiment { start_time: 0.0, stop_time: 10862.0, step_size: 1.0, tolerance: None }),
        unit_definitions: vec![
            Unit::si("1", [0; 8]),
            Unit::si("1/s", [0, 0, -1, 0, 0, 0, 0, 0]),
            Unit::si("s", [0, 0, 1, 0, 0, 0, 0, 0]),
            Unit::si("m", [0, 1, 0, 0, 0, 0, 0, 0]).with_display_unit("km", 1e-3, 0.0),
            Unit::si("m3/s2", [0, 3, -2, 0, 0, 0, 0, 0]),
            Unit::si("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
            Unit::si("rad", [0, 0, 0, 0, 0, 0, 0, 1]).with_display_unit("deg", deg, 0.0),
            Unit::si("rad/s", [0, 0, -1, 0, 0, 0, 0, 1]).with_display_unit("deg/s", deg, 0.0),
            Unit::si("kg", [1, 0, 0, 0, 0, 0, 0, 0]),
            Unit::si("kg/m", [1, -1, 0, 0, 0, 0, 0, 0]),
            Unit::si("N", [1, 1, -2, 0, 0, 0, 0, 0]),
            Unit::si("N/m", [1, 0, -2, 0, 0, 0, 0, 0]),
            Unit::si("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0]),
        ],
        type_definitions: vec![EnumerationType::new(
            "ControlMode",
            &[
                ("tension", 1, "Command reel.tensionCommand (Tether reel.mode = tension)"),
                ("rate", 2, "Command reel.rate (Tether reel.mode = rate)"),
            ],
        )],
        variables,
    }
}

/// Tag and layout version of the saved state; bump the number whenever
/// `save_state` writes something different.
const STATE_TAG: &[u8; 8] = b"RCTL0001";

/// Bytes of a saved state: the tag, parameters, inputs, start time, time,
/// program, then the initialized flag.
const STATE_LEN: usize = 8 + 8 * (NP + 3 + 2 + 4) + 1;

impl Slave for ReelController {
    /// About 11.6 days. With program.step >= 0.1 s a step is at most 1e7
    /// RK4 steps (about a second).
    const MAX_COMMUNICATION_STEP: f64 = 1e6;

    fn model_info() -> ModelInfo {
        model_info()
    }

    fn instantiate(_ctx: &InstanceContext) -> Self {
        let mut c = ReelController {
            params: defaults(),
            inputs: [0.0; 3],
            start_time: 0.0,
            time: 0.0,
            program: [0.0; 4],
            initialized: false,
            tolerance: None,
        };
        c.restart_program();
        c
    }

    fn setup_experiment(&mut self, experiment: Experiment) {
        self.start_time = experiment.start_time;
        self.tolerance = experiment.tolerance;
        self.restart_program();
    }

    /// The tolerance of fmi2SetupExperiment is not used (the program has a
    /// fixed step); one outside [1e-12, 1e-2] is warned about.
    fn exit_initialization_mode(&mut self, log: &Logger) -> Result<(), String> {
        if let Some(tol) = self.tolerance.filter(|t| !(1e-12..=1e-2).contains(t)) {
            log.warning(&format!(
                "fmi2SetupExperiment tolerance = {} is outside [1e-12, 1e-2]; the controller does not use it (its program has the fixed step program.step)",
                fmt(tol)
            ));
        }
        self.restart_program();
        self.check_initial()?;
        self.initialized = true;
        Ok(())
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        if let Some(i) = Self::param_index(vr) {
            return Ok(self.params[i]);
        }
        if let Some(k) = vr
            .checked_sub(VR_INPUTS)
            .map(|k| k as usize)
            .filter(|&k| k < INPUTS.len())
        {
            return Ok(self.inputs[k]);
        }
        match vr.checked_sub(VR_OUTPUTS).map(|k| k as usize) {
            Some(k) if k < 9 => Ok(self.outputs().real[k]),
            _ => Err(format!("value reference {vr} is not a Real")),
        }
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        if Self::param_index(vr) == Some(P::MODE) {
            return Ok(self.params[P::MODE] as i32);
        }
        if vr == VR_OUTPUTS + O_PHASE as u32 {
            return Ok(self.outputs().phase);
        }
        Err(format!("value reference {vr} is not an Integer"))
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        if Self::param_index(vr) == Some(P::RETRIEVE) {
            return Ok(self.params[P::RETRIEVE] != 0.0);
        }
        if vr == VR_OUTPUTS + O_SATURATED as u32 {
            return Ok(self.outputs().saturated);
        }
        Err(format!("value reference {vr} is not a Boolean"))
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        if let Some(k) = vr
            .checked_sub(VR_INPUTS)
            .map(|k| k as usize)
            .filter(|&k| k < INPUTS.len())
        {
            let (name, unit, lo, _) = INPUTS[k];
            if !(value.is_finite() && value >= lo && value <= INPUT_LIMIT) {
                return Err(format!(
                    "{name} = {} {unit} is outside the allowed range {} {unit}",
                    fmt(value),
                    input_range(k)
                ));
            }
            self.inputs[k] = value;
            return Ok(());
        }
        self.set_param(vr, value, &fmt(value))
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        self.set_param(vr, f64::from(value), &value.to_string())
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        self.set_param(
            vr,
            f64::from(u8::from(value)),
            if value { "true" } else { "false" },
        )
    }

    fn do_step(&mut self, current_time: f64, step: f64, _log: &Logger) -> StepOutcome {
        if !self.initialized {
            return StepOutcome::Error("the model was not initialized".into());
        }
        let law = self.law();
        let t_end = current_time + step;
        let max_h = self.params[P::STEP];
        let switch = self.params[P::RETRIEVE_TIME];
        while self.time < t_end {
            // Integrate up to the retrieval switch, then on to the end.
            let stop = if self.params[P::RETRIEVE] == 1.0 && self.time < switch && switch < t_end {
                switch
            } else {
                t_end
            };
            let target = self.target(self.time);
            let t0 = self.time;
            let n = ((stop - t0) / max_h).ceil().max(1.0);
            let h = (stop - t0) / n;
            let n = n as u64;
            for k in 0..n {
                let y = law.rk4_step(&self.program, h, target);
                if !(y.iter().all(|x| x.is_finite()) && y[0] > 0.0) {
                    return StepOutcome::Discard {
                        last_successful_time: self.time,
                        message: format!(
                            "the nominal program left its domain after t = {} s (L_p = {} m, L_p' = {} m/s would become L_p = {} m): it reached zero length or diverged; check program.* and program.step",
                            self.time, fmt(self.program[0]), fmt(self.program[1]), fmt(y[0])
                        ),
                    };
                }
                self.program = y;
                self.time = if k + 1 == n {
                    stop
                } else {
                    t0 + (k + 1) as f64 * h
                };
            }
        }
        self.time = t_end;
        StepOutcome::Complete
    }

    fn save_state(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(STATE_TAG);
        let times = [self.start_time, self.time];
        let nums = self
            .params
            .iter()
            .chain(self.inputs.iter())
            .chain(times.iter())
            .chain(self.program.iter());
        for x in nums {
            out.extend_from_slice(&x.to_le_bytes());
        }
        out.push(u8::from(self.initialized));
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        if bytes.len() != STATE_LEN {
            return Err(format!(
                "saved state is {} bytes, expected {STATE_LEN}",
                bytes.len()
            ));
        }
        if &bytes[..8] != STATE_TAG {
            return Err(format!(
                "saved state has layout tag {:?}, expected {:?}",
                String::from_utf8_lossy(&bytes[..8]),
                String::from_utf8_lossy(STATE_TAG)
            ));
        }
        let initialized = match bytes[STATE_LEN - 1] {
            0 => false,
            1 => true,
            b => {
                return Err(format!(
                    "saved state has initialized flag {b}, expected 0 or 1"
                ))
            }
        };
        let f = |i: usize| {
            let mut b = [0u8; 8];
            b.copy_from_slice(&bytes[8 + 8 * i..16 + 8 * i]);
            f64::from_le_bytes(b)
        };
        let mut params = [0.0; NP];
        for (i, x) in params.iter_mut().enumerate() {
            *x = f(i);
            // Before initialization a fixed Real parameter may hold a value
            // that fmi2ExitInitializationMode will refuse (as when it was set).
            let deferred = !initialized
                && !PARAMETERS[i].tunable
                && PARAMETERS[i].kind == Kind::Real
                && x.is_finite();
            if !deferred && !PARAMETERS[i].accepts(*x) {
                return Err(format!(
                    "saved state holds {} = {}, outside the allowed range {}",
                    PARAMETERS[i].name,
                    fmt(*x),
                    PARAMETERS[i].range()
                ));
            }
        }
        let mut inputs = [0.0; 3];
        for (k, x) in inputs.iter_mut().enumerate() {
            *x = f(NP + k);
            if !(x.is_finite() && *x >= INPUTS[k].2 && *x <= INPUT_LIMIT) {
                return Err(format!(
                    "saved state holds {} = {}, outside {}",
                    INPUTS[k].0,
                    fmt(*x),
                    input_range(k)
                ));
            }
        }
        let (start_time, time) = (f(NP + 3), f(NP + 4));
        let program = [f(NP + 5), f(NP + 6), f(NP + 7), f(NP + 8)];
        if !(start_time.is_finite()
            && time.is_finite()
            && program.iter().all(|x| x.is_finite())
            && (program[0] > 0.0 || !initialized))
        {
            return Err(
                "saved state holds a non-finite time or program state, or a program length <= 0"
                    .into(),
            );
        }
        *self = ReelController {
            params,
            inputs,
            start_time,
            time,
            program,
            initialized,
            tolerance: self.tolerance,
        };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variable_table_is_valid() {
        if let Err(problems) = model_info().validate() {
            panic!("{}", problems.join("\n"));
        }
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
            "crates/reel-controller/modelDescription/modelDescription.xml is stale: run `cargo run -p reel-controller --bin package -- --write-model-description`"
        );
    }

    /// The README's variable table is the one generated from the table.
    #[test]
    fn readme_table_is_current() {
        let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
            .unwrap_or_default();
        let table = crate::documentation::markdown_variable_table();
        assert!(
            readme.contains(&format!("<!-- VARIABLES:BEGIN -->\n{table}<!-- VARIABLES:END -->")),
            "crates/reel-controller/README.md's variable table is stale: run `cargo run -p reel-controller --bin package -- --markdown-table`"
        );
    }

    /// Saving after a few steps, restoring into a new instance and going on
    /// gives the same program bit for bit; a truncated state is refused.
    #[test]
    fn state_round_trip_and_step_splitting() {
        let log = Logger::null();
        let ctx = InstanceContext::default();
        let mut a = ReelController::instantiate(&ctx);
        a.exit_initialization_mode(&log).unwrap();
        assert_eq!(a.do_step(0.0, 10.0, &log), StepOutcome::Complete);
        let mut saved = Vec::new();
        a.save_state(&mut saved);
        assert_eq!(a.do_step(10.0, 7.5, &log), StepOutcome::Complete);
        let mut b = ReelController::instantiate(&ctx);
        b.load_state(&saved).unwrap();
        assert_eq!(b.do_step(10.0, 7.5, &log), StepOutcome::Complete);
        assert_eq!(a.program, b.program);
        assert!(b.load_state(&saved[..saved.len() - 1]).is_err());
        // A 17.5 s program in 1 s steps, whether in one communication step or several.
        let mut c = ReelController::instantiate(&ctx);
        c.exit_initialization_mode(&log).unwrap();
        assert_eq!(c.do_step(0.0, 17.5, &log), StepOutcome::Complete);
        assert!((c.program[0] - a.program[0]).abs() < 1e-9 * a.program[0]);
    }

    /// A program driven to zero length is discarded at the last good time.
    #[test]
    fn program_through_zero_length_is_discarded() {
        let log = Logger::null();
        let mut c = ReelController::instantiate(&InstanceContext::default());
        c.set_real(VR_PARAMETERS + P::V0 as u32, -60.0).unwrap();
        c.exit_initialization_mode(&log).unwrap();
        assert_eq!(c.do_step(0.0, 1.0, &log), StepOutcome::Complete);
        match c.do_step(1.0, 1.0, &log) {
            StepOutcome::Discard {
                last_successful_time,
                ..
            } => assert_eq!(last_successful_time, 1.0),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn out_of_range_values_are_named() {
        let mut c = ReelController::instantiate(&InstanceContext::default());
        c.set_real(VR_PARAMETERS + P::L0 as u32, -1.0).unwrap();
        let e = c.exit_initialization_mode(&Logger::null()).unwrap_err();
        assert!(
            e.contains("program.initialLength = -1 m is outside the allowed range (0, 1e7]"),
            "{e}"
        );
        let e = c.set_real(VR_INPUTS, f64::NAN).unwrap_err();
        assert!(
            e.contains("length.unstretched = NaN m is outside the allowed range [0, 1e12] m"),
            "{e}"
        );
    }
}
