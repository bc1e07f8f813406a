//! The controller as an FMU: its variable table (the single source of truth
//! for `modelDescription.xml`, the documentation, get/set, the range checks
//! and the saved settings) and the [`Model`] behind it: the program
//! integration and its state.

use crate::law::ProgramState;
use crate::params::{Mode, Settings};
use fmu_core::snapshot::{Reader, Writer};
use fmu_core::table::{format_real as fmt, Getter, ParameterSpec, Setter};
use fmu_core::variables::{DefaultExperiment, EnumerationType, ModelInfo};
use fmu_core::{
    Experiment, InstanceContext, Logger, Model, Range, Row, StepOutcome, Table, Type, Value,
};

/// The largest magnitude of an input (m, m/s, N).
const INPUT_LIMIT: f64 = 1e12;

/// The outputs at the current time and inputs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// Commanded braking tension (N); 0 in rate mode.
    pub tension_command: f64,
    /// Commanded reel rate (m/s); 0 in tension mode.
    pub rate: f64,
    /// Program length (m), speed (m/s), pitch (rad), pitch rate (rad/s).
    pub program: ProgramState,
    /// Nominal (feedforward) tension (N).
    pub nominal: f64,
    /// tension.A - the law's tension (N).
    pub tension_error: f64,
    /// Orbit rate (rad/s).
    pub omega: f64,
    /// 1 deploying / station-keeping, 2 retrieving.
    pub phase: i32,
    /// The law asked for a negative tension.
    pub saturated: bool,
}

type R = Row<Settings, Outputs>;

/// Accessors of a Real field of the parameters.
macro_rules! param {
    ($field:ident) => {
        (
            (|s: &Settings, _| Value::Real(s.params.$field)) as Getter<Settings>,
            (|s: &mut Settings, _, v: Value| s.params.$field = v.real()) as Setter<Settings>,
        )
    };
}

/// Accessors of a Real output.
macro_rules! out {
    ($($field:tt)+) => {
        |o: &Outputs, _| Value::Real(o.$($field)+)
    };
}

/// The Real parameters, as data.
#[rustfmt::skip]
const REALS: &[ParameterSpec<Settings>] = &[
    ParameterSpec::real(2, "gain.a", "1", Range::symmetric(1e3), param!(a), "Rupp gain a on L_p - L_k"),
    ParameterSpec::real(3, "gain.b", "1", Range::symmetric(1e3), param!(b), "Rupp gain b on L_p' / Omega"),
    ParameterSpec::real(4, "gain.c", "1", Range::symmetric(1e3), param!(c), "Rupp gain c on L_k (3: the end state is the gravity-gradient equilibrium 3 m Omega^2 L_k)"),
    ParameterSpec::real(5, "gain.KL", "N/m", Range::non_negative(1e9), param!(k_l), "Length feedback gain K_L on L - L_p").tunable(),
    ParameterSpec::real(6, "gain.KV", "N.s/m", Range::non_negative(1e9), param!(k_v), "Speed feedback gain K_V on L' - L_p'").tunable(),
    ParameterSpec::real(7, "rate.gain", "1/s", Range::non_negative(10.0), param!(rate_gain), "Rate mode: gain on L - L_p in reel.rate = L_p' - rate.gain (L - L_p)").tunable(),
    ParameterSpec::real(8, "program.initialLength", "m", Range::positive(1e7), param!(initial_length), "Program length L_p at the start time"),
    ParameterSpec::real(9, "program.initialSpeed", "m/s", Range::symmetric(1e3), param!(initial_speed), "Program speed L_p' at the start time, positive paying out"),
    ParameterSpec::real(10, "program.targetLength", "m", Range::positive(1e7), param!(target_length), "Target length L_k of the deployment; the program then station-keeps there"),
    ParameterSpec::real(12, "program.retrieveTime", "s", Range::symmetric(1e10), param!(retrieve_time), "Simulation time at which retrieval starts (when program.retrieve)"),
    ParameterSpec::real(13, "program.finalLength", "m", Range::positive(1e7), param!(final_length), "Target length of the retrieval"),
    ParameterSpec::real(14, "program.step", "s", Range::closed(0.1, 100.0), param!(step), "Fixed RK4 step of the program integration (shorter at the end of a communication step and at the retrieval switch)"),
    ParameterSpec::real(15, "system.massA", "kg", Range::positive(1e12), param!(mass_a), "Mass of the deployer A"),
    ParameterSpec::real(16, "system.massB", "kg", Range::positive(1e12), param!(mass_b), "Mass of the deployed body B"),
    ParameterSpec::real(17, "system.linearDensity", "kg/m", Range::non_negative(1e3), param!(linear_density), "Tether linear density rho: the command's nominal mass is m_red + rho L_p / 2"),
    ParameterSpec::real(18, "planet.mu", "m3/s2", Range::positive(1e22), param!(mu), "Gravitational parameter"),
    ParameterSpec::real(19, "planet.radius", "m", Range::positive(1e9), param!(radius), "Planet radius"),
    ParameterSpec::real(20, "orbit.altitude", "m", Range::non_negative(1e9), param!(altitude), "Altitude of the circular orbit: Omega = sqrt(mu / (radius + altitude)^3)"),
];

/// The parameters: value references 1 to 20.
#[rustfmt::skip]
fn parameters() -> Vec<R> {
    let mut rows: Vec<R> = REALS.iter().map(ParameterSpec::row).collect();
    rows.extend([
        R::parameter(1, "controller.mode", Type::Enumeration("ControlMode"),
            |s, _| Value::Integer(s.params.mode as i32),
            |s, _, v| s.params.mode = if v.integer() == 2 { Mode::Rate } else { Mode::Tension })
            .range(Range::closed(1.0, 2.0))
            .describe("Which command the controller drives: tension (the Rupp law on reel.tensionCommand, for a Tether with reel.mode = tension) or rate (reel.rate = L_p' - rate.gain (L - L_p), for reel.mode = rate); the other output is 0"),
        R::parameter(11, "program.retrieve", Type::Boolean, |s, _| Value::Boolean(s.params.retrieve), |s, _, v| s.params.retrieve = v.boolean())
            .describe("Retrieve after station-keeping: from program.retrieveTime on, L_k is program.finalLength"),
    ]);
    rows
}

/// The inputs (100 to 102) and outputs (200 to 210).
#[rustfmt::skip]
fn signals() -> Vec<R> {
    let measured = Range::closed(0.0, INPUT_LIMIT);
    vec![
        R::input(100, "length.unstretched", "m", |s, _| Value::Real(s.inputs.length), |s, _, v| s.inputs.length = v.real()).range(measured)
            .describe("Measured deployed length L (Tether's length.unstretched)"),
        R::input(101, "reel.speed", "m/s", |s, _| Value::Real(s.inputs.speed), |s, _, v| s.inputs.speed = v.real()).range(Range::symmetric(INPUT_LIMIT))
            .describe("Measured payout speed L', positive paying out (Tether's reel.speed)"),
        R::input(102, "tension.A", "N", |s, _| Value::Real(s.inputs.tension_a), |s, _, v| s.inputs.tension_a = v.real()).range(measured)
            .describe("Measured tension at the reel (Tether's tension.A); monitored only: tension.error = tension.A - the law's tension"),
        R::output(200, "reel.tensionCommand", Type::Real("N"), out!(tension_command))
            .describe("Tension mode: the Rupp law max(0, m Omega^2 [a (L_p - L_k) + b L_p'/Omega + c L_k] + K_L (L - L_p) + K_V (L' - L_p')), m = m_red + rho L_p / 2; 0 in rate mode"),
        R::output(201, "reel.rate", Type::Real("m/s"), out!(rate)).describe("Rate mode: L_p' - rate.gain (L - L_p); 0 in tension mode"),
        R::output(202, "program.length", Type::Real("m"), out!(program[0])).describe("Nominal length L_p of the program at the current time"),
        R::output(203, "program.speed", Type::Real("m/s"), out!(program[1])).describe("Nominal speed L_p' of the program"),
        R::output(204, "program.pitch", Type::Real("rad"), out!(program[2])).describe("In-plane libration angle of the program's two-body model"),
        R::output(205, "program.pitchRate", Type::Real("rad/s"), out!(program[3])).describe("Rate of program.pitch"),
        R::output(206, "program.tension", Type::Real("N"), out!(nominal))
            .describe("Nominal (feedforward) term of the law along the program, m Omega^2 [a (L_p - L_k) + b L_p'/Omega + c L_k]"),
        R::output(207, "tension.error", Type::Real("N"), out!(tension_error)).describe("tension.A - max(0, the law's tension) (monitoring, in both modes)"),
        R::output(208, "orbit.rate", Type::Real("rad/s"), out!(omega)).describe("Orbit rate Omega = sqrt(planet.mu / (planet.radius + orbit.altitude)^3)"),
        R::output(209, "program.phase", Type::Integer, |o, _| Value::Integer(o.phase))
            .describe("1 deploying to / station-keeping at program.targetLength, 2 retrieving to program.finalLength"),
        R::output(210, "command.saturated", Type::Boolean, |o, _| Value::Boolean(o.saturated))
            .describe("The law asked for a negative tension, clipped to 0 (a reel cannot push)"),
    ]
}

/// The controller's state: the nominal program and where it stands.
#[derive(Clone, Debug, Default)]
pub struct ReelController {
    /// Start time of the experiment (s).
    start_time: f64,
    /// Time of `program` (s).
    time: f64,
    /// Program state at `time`.
    program: ProgramState,
    /// `ExitInitializationMode` succeeded.
    initialized: bool,
    /// Tolerance of `SetupExperiment` (not used; warned about when absurd).
    tolerance: Option<f64>,
    /// The outputs last computed.
    outputs: Outputs,
}

impl ReelController {
    /// Program back to its initial state at the start time.
    fn restart_program(&mut self, settings: &Settings) {
        self.time = self.start_time;
        let p = &settings.params;
        self.program = [p.initial_length, p.initial_speed, 0.0, 0.0];
    }

    fn compute_outputs(&self, settings: &Settings) -> Outputs {
        let p = &settings.params;
        let law = p.law();
        let target = p.target(self.time);
        let i = settings.inputs;
        let (raw, nominal) = law.tension_command(&self.program, target, i.length, i.speed);
        let tension = raw.max(0.0);
        let rate = self.program[1] - p.rate_gain * (i.length - self.program[0]);
        let tension_mode = p.mode == Mode::Tension;
        Outputs {
            tension_command: if tension_mode { tension } else { 0.0 },
            rate: if tension_mode { 0.0 } else { rate },
            program: self.program,
            nominal,
            tension_error: i.tension_a - tension,
            omega: law.omega,
            phase: if p.retrieving(self.time) { 2 } else { 1 },
            saturated: tension_mode && raw < 0.0,
        }
    }

    /// Integrate the program from `self.time` to `stop` (s) at constant
    /// target, in equal RK4 steps no longer than `program.step`.
    fn integrate_to(&mut self, settings: &Settings, stop: f64) -> Result<(), String> {
        let p = &settings.params;
        let law = p.law();
        let target = p.target(self.time);
        let t0 = self.time;
        let n = ((stop - t0) / p.step).ceil().max(1.0);
        let h = (stop - t0) / n;
        let n = n as u64;
        for k in 0..n {
            let y = law.rk4_step(&self.program, h, target);
            if !(y.iter().all(|x| x.is_finite()) && y[0] > 0.0) {
                return Err(format!(
                    "the nominal program left its domain after t = {} s (L_p = {} m, L_p' = {} m/s would become L_p = {} m): it reached zero length or diverged; check program.* and program.step",
                    self.time, fmt(self.program[0]), fmt(self.program[1]), fmt(y[0])
                ));
            }
            self.program = y;
            self.time = if k + 1 == n {
                stop
            } else {
                t0 + (k + 1) as f64 * h
            };
        }
        Ok(())
    }
}

impl Model for ReelController {
    type Settings = Settings;
    type Outputs = Outputs;

    /// About 11.6 days. With program.step >= 0.1 s a step is at most 1e7
    /// RK4 steps (about a second).
    const MAX_COMMUNICATION_STEP: f64 = 1e6;

    fn identity() -> ModelInfo {
        ModelInfo {
            model_name: "ReelController".into(),
            model_identifier: "ReelController".into(),
            description: "Rupp-type tether deployment/retrieval controller for Tether.fmu: a nominal length program integrated inside the FMU (two-body pendulum of varying length, RK4) plus length and speed feedback, commanding the reel tension or rate".into(),
            author: "tether-fmu developers".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            generation_tool: format!("tether-fmu reel-controller {}", env!("CARGO_PKG_VERSION")),
            log_categories: Vec::new(),
            default_experiment: Some(DefaultExperiment { start_time: 0.0, stop_time: 10862.0, step_size: 1.0, tolerance: None }),
            type_definitions: vec![EnumerationType::new(
                "ControlMode",
                &[
                    ("tension", 1, "Command reel.tensionCommand (Tether reel.mode = tension)"),
                    ("rate", 2, "Command reel.rate (Tether reel.mode = rate)"),
                ],
            )],
            ..ModelInfo::default()
        }
    }

    fn table() -> Table<Settings, Outputs> {
        let mut rows = parameters();
        rows.extend(signals());
        rows.sort_by_key(|r| r.vr);
        Table::new(rows)
    }

    fn new(_ctx: &InstanceContext) -> Self {
        ReelController::default()
    }

    fn setup_experiment(&mut self, experiment: Experiment) {
        self.start_time = experiment.start_time;
        self.time = experiment.start_time;
        self.tolerance = experiment.tolerance;
    }

    /// Nothing to do: before initialization the outputs follow the
    /// settings when read; after it, the program owns its state.
    fn setting_changed(&mut self, _settings: &Settings, _row: &R) {}

    /// The tolerance of `SetupExperiment` is not used (the program has a
    /// fixed step); one outside [1e-12, 1e-2] is warned about.
    fn exit_initialization_mode(
        &mut self,
        settings: &Settings,
        log: &Logger,
    ) -> Result<(), String> {
        if let Some(tol) = self.tolerance.filter(|t| !(1e-12..=1e-2).contains(t)) {
            log.warning(&format!(
                "the experiment's tolerance = {} is outside [1e-12, 1e-2]; the controller does not use it (its program has the fixed step program.step)",
                fmt(tol)
            ));
        }
        let p = &settings.params;
        let omega = p.law().omega;
        if !(omega.is_finite() && omega > 0.0) {
            return Err(format!(
                "orbit rate sqrt(planet.mu / (planet.radius + orbit.altitude)^3) = {} rad/s is not a positive number (planet.mu = {}, planet.radius = {} m, orbit.altitude = {} m)",
                fmt(omega), fmt(p.mu), fmt(p.radius), fmt(p.altitude)
            ));
        }
        self.restart_program(settings);
        self.initialized = true;
        Ok(())
    }

    fn initialized(&self) -> bool {
        self.initialized
    }

    fn time(&self) -> Option<f64> {
        self.initialized.then_some(self.time)
    }

    fn outputs(&mut self, settings: &Settings) -> Result<&Outputs, String> {
        if !self.initialized {
            self.restart_program(settings);
        }
        self.outputs = self.compute_outputs(settings);
        Ok(&self.outputs)
    }

    fn do_step(
        &mut self,
        settings: &Settings,
        current_time: f64,
        step: f64,
        _log: &Logger,
    ) -> StepOutcome {
        if !self.initialized {
            return StepOutcome::Error("the model was not initialized".into());
        }
        let t_end = current_time + step;
        let p = &settings.params;
        while self.time < t_end {
            // Integrate up to the retrieval switch, then on to the end.
            let switch = p.retrieve_time;
            let stop = if p.retrieve && self.time < switch && switch < t_end {
                switch
            } else {
                t_end
            };
            if let Err(message) = self.integrate_to(settings, stop) {
                return StepOutcome::Discard {
                    last_successful_time: self.time,
                    message,
                };
            }
        }
        self.time = t_end;
        StepOutcome::Complete
    }

    fn save(&self, w: &mut Writer) {
        w.f64(self.start_time);
        w.f64(self.time);
        w.f64s(&self.program);
        w.opt_f64(self.tolerance);
        w.bool(self.initialized);
    }

    fn load(&mut self, _settings: &Settings, r: &mut Reader) -> Result<(), String> {
        let (start_time, time) = (r.f64()?, r.f64()?);
        let program: ProgramState = r.f64s()?[..]
            .try_into()
            .map_err(|_| "saved state holds a program state that is not 4 numbers".to_string())?;
        let tolerance = r.opt_f64()?;
        let initialized = r.bool()?;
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
            start_time,
            time,
            program,
            initialized,
            tolerance,
            outputs: Outputs::default(),
        };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Fmu;
    use fmu_core::CoSimulation;

    fn program(c: &Fmu) -> ProgramState {
        c.model().program
    }

    #[test]
    fn variable_table_is_valid_and_in_the_ledger() {
        if let Err(problems) = Fmu::model_info().validate() {
            panic!("{}", problems.join("\n"));
        }
        let ledger = include_str!("../modelDescription/ledger.tsv");
        if let Err(problems) = fmu_core::table::check_ledger(&ReelController::table(), ledger) {
            panic!("{}", problems.join("\n"));
        }
    }

    /// Saving after a few steps, restoring into a new instance and going on
    /// gives the same program bit for bit; a truncated state is refused.
    #[test]
    fn state_round_trip_and_step_splitting() {
        let log = Logger::null();
        let ctx = InstanceContext::default();
        let mut a = Fmu::instantiate(&ctx);
        a.exit_initialization_mode(&log).unwrap();
        assert_eq!(a.do_step(0.0, 10.0, &log), StepOutcome::Complete);
        let state = a.snapshot();
        assert_eq!(a.do_step(10.0, 7.5, &log), StepOutcome::Complete);
        let mut b = Fmu::restored(&InstanceContext::default(), &state).unwrap();
        assert_eq!(b.do_step(10.0, 7.5, &log), StepOutcome::Complete);
        assert_eq!(program(&a), program(&b));
        assert!(Fmu::restored(&InstanceContext::default(), &state[..state.len() - 1]).is_err());
        // A 17.5 s program in 1 s steps, whether in one communication step or several.
        let mut c = Fmu::instantiate(&ctx);
        c.exit_initialization_mode(&log).unwrap();
        assert_eq!(c.do_step(0.0, 17.5, &log), StepOutcome::Complete);
        assert!((program(&c)[0] - program(&a)[0]).abs() < 1e-9 * program(&a)[0]);
    }

    /// A program driven to zero length is discarded at the last good time.
    #[test]
    fn program_through_zero_length_is_discarded() {
        let log = Logger::null();
        let mut c = Fmu::instantiate(&InstanceContext::default());
        c.set_real(9, -60.0).unwrap();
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
        let mut c = Fmu::instantiate(&InstanceContext::default());
        c.set_real(8, -1.0).unwrap();
        let e = c.exit_initialization_mode(&Logger::null()).unwrap_err();
        assert!(
            e.contains("program.initialLength = -1 m is outside the allowed range (0, 1e7] m"),
            "{e}"
        );
        let e = c.set_real(100, f64::NAN).unwrap_err();
        assert!(
            e.contains("length.unstretched = NaN m is outside the allowed range [0, 1e12] m"),
            "{e}"
        );
        let e = c.set_integer(1, 3).unwrap_err();
        assert!(
            e.contains("controller.mode = 3 is outside the allowed range [1, 2]"),
            "{e}"
        );
    }

    /// Outputs read before initialization follow the parameters; the
    /// defaults give the SEDS-like start (100 m at 2 m/s).
    #[test]
    fn outputs_before_initialization_follow_the_parameters() {
        let mut c = Fmu::instantiate(&InstanceContext::default());
        assert_eq!(c.get_real(202).unwrap(), 100.0);
        c.set_real(8, 250.0).unwrap();
        assert_eq!(c.get_real(202).unwrap(), 250.0);
        assert_eq!(c.get_integer(209).unwrap(), 1);
    }
}
