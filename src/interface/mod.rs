//! The tether as an FMU: its variable table (the single source of truth for
//! `modelDescription.xml`, the documentation, get/set, the range checks and
//! the saved settings; rows in [`parameters`] and [`signals`]) and the
//! [`Model`] behind it, which runs a [`Simulation`].
//!
//! Nothing here is FMI-version specific: the FMI 2.0 and 3.0 C ABIs are
//! the `fmi2` and `fmi3` crates', applied to [`crate::Fmu`] by
//! `crates/fmus/fmi2-tether` and `crates/fmus/fmi3-tether`.

mod parameters;
mod relations;
mod signals;

pub use relations::validate;
pub use signals::INPUT_LIMIT;

use crate::model::end::{End, Ends};
use crate::model::outputs::{ModesOutputs, Outputs};
use crate::model::{Params, Simulation};
use crate::solver::{SolverStats, Vec3};
use fmu_core::snapshot::{Reader, Writer};
use fmu_core::variables::{Causality, DefaultExperiment, EnumerationType, ModelInfo, Variability};
use fmu_core::{Experiment, InstanceContext, Logger, Model, Row, StepOutcome, Table};

/// What the host can set on one end.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EndInputs {
    /// External force (N), components in the CM's orbital frame: radial,
    /// along-track, normal.
    pub thrust: Vec3,
    /// Torque about the body's centre of mass (N m), body axes.
    pub torque: Vec3,
}

/// The inputs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// Commanded reel rate (m/s), positive paying out.
    pub reel_rate: f64,
    /// Tether current (A), positive from A towards B.
    pub current: f64,
    /// Braking tension of a tension-mode reel (N).
    pub tension_command: f64,
    /// Per end: thrust and torque.
    pub ends: Ends<EndInputs>,
}

/// Everything the host sets: parameters and inputs.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Settings {
    /// The parameters.
    pub params: Params,
    /// The inputs.
    pub inputs: Inputs,
}

/// A row of Tether's table.
pub(crate) type R = Row<Settings, Outputs>;

/// Tether's variable table, in value-reference order.
pub fn table() -> Table<Settings, Outputs> {
    let mut rows = parameters::system();
    rows.extend(parameters::end_bodies());
    rows.extend(signals::inputs());
    rows.extend(signals::scalar_outputs());
    rows.extend(signals::end_outputs());
    rows.extend(signals::profiles());
    rows.extend(signals::modes());
    rows.sort_by_key(|r| r.vr);
    Table::new(rows)
}

/// Hand the input values to a simulation.
pub fn apply_inputs(sim: &mut Simulation, inputs: &Inputs) {
    sim.set_reel_rate(inputs.reel_rate);
    for (end, e) in inputs.ends.iter() {
        sim.set_thrust(end, e.thrust);
        sim.set_torque(end, e.torque);
    }
    sim.set_current(inputs.current);
    sim.set_reel_tension(inputs.tension_command);
}

/// The solver counters of one communication step, for `logSolver`.
fn solver_counts(s: &SolverStats) -> String {
    format!(
        "{} steps, {} rejected, {} Newton iterations, {} Newton failures, {} RHS evaluations, {} Jacobians",
        s.steps, s.rejected, s.newton_iterations, s.newton_failures, s.rhs_evaluations, s.jacobians
    )
}

/// The tether FMU's state: the experiment and the simulation.
#[derive(Debug, Default)]
pub struct Tether {
    experiment: Experiment,
    /// Before initialization a preview of the initial state, for outputs
    /// read in initialization mode, rebuilt whenever something it was built
    /// from changes; after it, the running simulation.
    sim: Option<Simulation>,
    /// `ExitInitializationMode` succeeded.
    initialized: bool,
    /// The linear model has been written for the present
    /// `analysis.exportFile` and `analysis.exportTime`.
    exported: bool,
    /// Why `init.trim` could not be done, to log at initialization.
    trim_failure: Option<String>,
}

/// Value references of the export's settings: a change re-arms it.
const VR_EXPORT_FILE: u32 = 74;
const VR_EXPORT_TIME: u32 = 75;

impl Tether {
    /// The running simulation (after initialization), for tools such as
    /// the linear model's export.
    pub fn running(&self) -> Option<&Simulation> {
        self.sim.as_ref().filter(|_| self.initialized)
    }

    fn rel_tol(&self, params: &Params) -> f64 {
        self.experiment.tolerance.unwrap_or(params.solver.rel_tol)
    }

    /// The simulation, built from the settings if needed.
    fn simulation(&mut self, settings: &Settings) -> Result<&mut Simulation, String> {
        if self.sim.is_none() {
            validate(&settings.params)?;
            let rel_tol = self.rel_tol(&settings.params);
            let t0 = self.experiment.start_time;
            let mut sim =
                Simulation::new(&settings.params, t0, settings.inputs.reel_rate, rel_tol)?;
            apply_inputs(&mut sim, &settings.inputs);
            self.trim_failure = None;
            if settings.params.physics.initial.trim {
                let (mut q, mut p) = (sim.q.clone(), sim.p.clone());
                match crate::analysis::trim::trim(&sim.system, sim.t, &mut q, &mut p) {
                    Ok(_) => sim.replace_state(&q, &p),
                    Err(why) => {
                        self.trim_failure =
                            Some(format!("init.trim: {why}; starting from the straight line"))
                    }
                }
            }
            self.sim = Some(sim);
        }
        self.sim.as_mut().ok_or_else(|| "no simulation".to_string())
    }

    /// A tolerance given to `SetupExperiment` outside [1e-12, 1e-2] is
    /// clamped with a warning; one that is not a positive number is refused.
    fn check_tolerance(&mut self, log: &Logger) -> Result<(), String> {
        let Some(tol) = self.experiment.tolerance else {
            return Ok(());
        };
        if !(tol > 0.0 && tol.is_finite()) {
            return Err(format!("the experiment's tolerance = {tol:e} is not a positive number; allowed range [1e-12, 1e-2]"));
        }
        if !(1e-12..=1e-2).contains(&tol) {
            log.warning(&format!(
                "the experiment's tolerance = {tol:e} is outside [1e-12, 1e-2]; clamped"
            ));
            self.experiment.tolerance = Some(tol.clamp(1e-12, 1e-2));
        }
        Ok(())
    }

    /// Make the linear analysis of the current state when it is on and due
    /// (at initialization, then every `analysis.interval`). One that cannot
    /// be done is logged as a warning, and its outputs say "not
    /// available"; the simulation goes on untouched.
    fn analyse_if_due(sim: &mut Simulation, params: &Params, at_init: bool, log: &Logger) {
        let analysis = &params.analysis;
        if !analysis.modes {
            return;
        }
        let due = match sim.modes() {
            _ if at_init => true,
            Some(last) => {
                analysis.interval > 0.0 && sim.t >= last.time + analysis.interval * (1.0 - 1e-12)
            }
            None => true,
        };
        if !due {
            return;
        }
        let modes = crate::analysis::modes_outputs(sim).unwrap_or_else(|why| {
            log.warning(&why);
            ModesOutputs::none(sim.t, sim.params.analysis.modes_count())
        });
        if log.debug_enabled("logEvents") && modes.period[0] > 0.0 {
            log.event(&format!(
                "t = {} s: linear analysis: slowest period {:.6} s, fastest {:.6} s, explicit step {:.6} s",
                sim.t, modes.period[0], modes.fastest_period, modes.explicit_step
            ));
        }
        sim.set_modes(modes);
    }

    /// Write the linear model to `analysis.exportFile` when it is set, not
    /// yet written and due (`analysis.exportTime`). A state without a
    /// linear model (slack, broken) is a warning and nothing is written;
    /// a file that cannot be written is an error naming it.
    fn export_if_due(
        sim: &Simulation,
        params: &Params,
        exported: &mut bool,
        log: &Logger,
    ) -> Result<(), String> {
        let path = &params.analysis.export_file;
        if *exported || path.is_empty() || sim.t < params.analysis.export_time * (1.0 - 1e-12) {
            return Ok(());
        }
        *exported = true;
        match crate::analysis::linear_model(sim) {
            Err(why) => {
                log.warning(&format!("{why}; \"{path}\" is not written"));
                Ok(())
            }
            Ok((model, spectrum)) => {
                model
                    .export(&spectrum, std::path::Path::new(path))
                    .map_err(|e| format!("analysis.exportFile: {e}"))?;
                if log.debug_enabled("logEvents") {
                    log.event(&format!(
                        "t = {} s: linear model written to \"{path}\"",
                        sim.t
                    ));
                }
                Ok(())
            }
        }
    }

    /// A communication step to `t_end` (s); with `stop_at_events`, one
    /// that ends early where the tether breaks or the retrieval first
    /// reaches `reel.minLength` (FMI 3.0's early return).
    fn advance(
        &mut self,
        settings: &Settings,
        t_end: f64,
        stop_at_events: bool,
        log: &Logger,
    ) -> StepOutcome {
        let Some(sim) = self.sim.as_mut().filter(|_| self.initialized) else {
            return StepOutcome::Error("the model was not initialized".into());
        };
        let stats_before = sim.stats();
        match sim.advance_with(t_end, stop_at_events) {
            Ok(report) => {
                Self::log_step(sim, sim.t, &report, log);
                Self::analyse_if_due(sim, &settings.params, false, log);
                if let Err(e) = Self::export_if_due(sim, &settings.params, &mut self.exported, log)
                {
                    return StepOutcome::Error(e);
                }
                if sim.t < t_end {
                    let reason = if report.broke {
                        "the tether broke"
                    } else {
                        "the retrieval reached reel.minLength"
                    };
                    return StepOutcome::EarlyReturn {
                        time: sim.t,
                        reason: reason.into(),
                    };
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

    /// The events and solver counts of a completed communication step.
    fn log_step(
        sim: &Simulation,
        t_end: f64,
        report: &crate::model::simulation::AdvanceReport,
        log: &Logger,
    ) {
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
    }
}

impl Model for Tether {
    type Settings = Settings;
    type Outputs = Outputs;

    /// About 116 days (some 1800 low orbits): beyond any communication step
    /// a co-simulation uses, and one that the default system integrates in
    /// seconds. A step of 1e8 s takes a minute, 1e300 s would take forever.
    const MAX_COMMUNICATION_STEP: f64 = 1e7;

    fn identity() -> ModelInfo {
        // One orbit of the default system (its circular orbit's period).
        let p = Params::default().physics;
        let a = p.planet.radius + p.orbit.altitude;
        let period = std::f64::consts::TAU * (a.powi(3) / p.planet.mu).sqrt();
        ModelInfo {
            model_name: "Tether".into(),
            model_identifier: "Tether".into(),
            description: "Extensible, massive space tether between two end bodies in orbit: lumped-mass cable, central/J2/uniform gravity, reel deployment and retrieval, implicit SDIRK4 or explicit Dormand-Prince integration".into(),
            author: "tether-fmu developers".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            generation_tool: format!("tether-fmu {}", env!("CARGO_PKG_VERSION")),
            log_categories: Vec::new(),
            default_experiment: Some(DefaultExperiment { start_time: 0.0, stop_time: (period * 10.0).round() / 10.0, step_size: 10.0, tolerance: None }),
            type_definitions: vec![
                EnumerationType::new("GravityModel", &[("central", 1, "Point-mass planet with optional J2"), ("uniform", 2, "Constant g along -z of a ground frame")]),
                EnumerationType::new("SolverMethod", &[("implicit", 1, "SDIRK4, L-stable, block-tridiagonal Newton"), ("explicit", 2, "Dormand-Prince 5(4)")]),
            ],
            // FMI 3.0: a step ends early at the break and at reel.minLength.
            might_return_early: true,
            ..ModelInfo::default()
        }
    }

    fn table() -> Table<Settings, Outputs> {
        table()
    }

    fn new(_ctx: &InstanceContext) -> Self {
        Tether::default()
    }

    fn setup_experiment(&mut self, experiment: Experiment) {
        self.experiment = experiment;
        self.sim = None;
    }

    fn setting_changed(&mut self, settings: &Settings, row: &R) {
        if row.vr == VR_EXPORT_FILE || row.vr == VR_EXPORT_TIME {
            self.exported = false;
            return;
        }
        if row.causality == Causality::Input && self.initialized {
            if let Some(sim) = self.sim.as_mut() {
                apply_inputs(sim, &settings.inputs);
            }
        } else if row.variability == Variability::Tunable && self.initialized {
            let rel_tol = self.rel_tol(&settings.params);
            if let Some(sim) = self.sim.as_mut() {
                sim.rel_tol = rel_tol;
                sim.params.solver.max_steps = settings.params.solver.max_steps;
            }
        } else {
            // Before initialization the initial state depends on every
            // setting, inputs included (paid-out material moves with the
            // reel): rebuild the preview when it is next read.
            self.sim = None;
        }
    }

    fn exit_initialization_mode(
        &mut self,
        settings: &Settings,
        log: &Logger,
    ) -> Result<(), String> {
        self.check_tolerance(log)?;
        self.sim = None;
        self.simulation(settings)?;
        if let Some(why) = &self.trim_failure {
            log.warning(why);
        }
        let sim = self.sim.as_mut().ok_or("no simulation")?;
        Self::analyse_if_due(sim, &settings.params, true, log);
        let mut exported = false;
        Self::export_if_due(sim, &settings.params, &mut exported, log)?;
        if log.debug_enabled("logEvents") {
            let rel_tol = sim.rel_tol;
            let o = sim.outputs();
            log.event(&format!(
                "initialized: {} segments, tension A {:.6} N, B {:.6} N, elongation {:.6} m, relTol {:e}",
                o.segments, o.ends[End::A].tension, o.ends[End::B].tension, o.elongation, rel_tol
            ));
        }
        self.exported = exported;
        self.initialized = true;
        Ok(())
    }

    fn initialized(&self) -> bool {
        self.initialized
    }

    fn time(&self) -> Option<f64> {
        self.sim.as_ref().filter(|_| self.initialized).map(|s| s.t)
    }

    fn outputs(&mut self, settings: &Settings) -> Result<&Outputs, String> {
        Ok(self.simulation(settings)?.outputs())
    }

    fn do_step(
        &mut self,
        settings: &Settings,
        current_time: f64,
        step: f64,
        log: &Logger,
    ) -> StepOutcome {
        self.advance(settings, current_time + step, false, log)
    }

    fn do_step_returning_early(
        &mut self,
        settings: &Settings,
        current_time: f64,
        step: f64,
        log: &Logger,
    ) -> StepOutcome {
        self.advance(settings, current_time + step, true, log)
    }

    fn save(&self, w: &mut Writer) {
        w.f64(self.experiment.start_time);
        w.opt_f64(self.experiment.tolerance);
        w.opt_f64(self.experiment.stop_time);
        w.bool(self.initialized);
        w.bool(self.exported);
        w.bool(self.sim.is_some());
        if let Some(sim) = &self.sim {
            sim.save(w);
        }
    }

    fn load(&mut self, settings: &Settings, r: &mut Reader) -> Result<(), String> {
        let start_time = r.f64()?;
        let (tolerance, stop_time) = (r.opt_f64()?, r.opt_f64()?);
        let initialized = r.bool()?;
        let exported = r.bool()?;
        let sim = if r.bool()? {
            validate(&settings.params)
                .map_err(|e| format!("saved state cannot be rebuilt: {e}"))?;
            Some(Simulation::load(&settings.params, r)?)
        } else {
            None
        };
        if !start_time.is_finite() || tolerance.is_some_and(|t| !(t > 0.0 && t.is_finite())) {
            return Err("saved state holds a non-finite start time or an invalid tolerance".into());
        }
        if initialized && sim.is_none() {
            return Err("saved state is initialized but holds no simulation".into());
        }
        *self = Tether {
            experiment: Experiment {
                tolerance,
                start_time,
                stop_time,
            },
            sim,
            initialized,
            exported,
            trim_failure: None,
        };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Fmu;
    use fmu_core::{CoSimulation, Value};

    const VR_REEL_RATE: u32 = 100;

    fn vr(name: &str) -> u32 {
        table().named(name).map(|r| r.vr).unwrap_or(u32::MAX)
    }

    fn velocity_b_x(s: &mut Fmu) -> f64 {
        s.get_real(vr("endB.velocity.x")).unwrap()
    }

    #[test]
    fn variable_table_is_valid_and_in_the_ledger() {
        if let Err(problems) = Fmu::model_info().validate() {
            panic!("{}", problems.join("\n"));
        }
        let ledger = include_str!("../../modelDescription/ledger.tsv");
        if let Err(problems) = fmu_core::table::check_ledger(&table(), ledger) {
            panic!("{}", problems.join("\n"));
        }
    }

    /// Every row reaches its own field: setting a distinct value through
    /// each settable row and reading every row back finds exactly that
    /// value (no two rows share a field, per-end rows reach their end).
    #[test]
    fn every_setting_row_reaches_its_own_field() {
        let t = table();
        let mut s = Settings::default();
        let settable: Vec<_> = t.settings().collect();
        for (k, (row, _, set)) in settable.iter().enumerate() {
            let v = match row.base() {
                fmu_core::table::Base::Real => Value::Real(1000.0 + k as f64),
                fmu_core::table::Base::Integer => Value::Integer(1000 + k as i32),
                fmu_core::table::Base::Boolean => Value::Boolean(true),
                fmu_core::table::Base::String => continue,
            };
            set(&mut s, row.index, v);
        }
        for (k, (row, get, _)) in settable.iter().enumerate() {
            match get(&s, row.index) {
                Value::Real(x) => assert_eq!(x, 1000.0 + k as f64, "{}", row.name),
                // Modes (1 or 2) are stored as flags; counts are stored as set.
                Value::Integer(i) if row.range.is_some_and(|r| r.max > 2.0) => {
                    assert_eq!(i, 1000 + k as i32, "{}", row.name)
                }
                _ => {}
            }
        }
    }

    /// Outputs read in initialization mode follow an input set after they
    /// were first read, also through a saved and restored state; after
    /// initialization an input no longer changes the initial state.
    #[test]
    fn initialization_mode_outputs_follow_inputs() {
        let log = Logger::null();
        let ctx = InstanceContext::default();
        let mut fresh = Fmu::instantiate(&ctx);
        fresh.set_real(VR_REEL_RATE, 5.0).unwrap();
        let expected = velocity_b_x(&mut fresh);

        let mut s = Fmu::instantiate(&ctx);
        let at_rest = velocity_b_x(&mut s);
        assert_ne!(at_rest, expected);
        let state = s.snapshot();
        s.set_real(VR_REEL_RATE, 5.0).unwrap();
        assert_eq!(velocity_b_x(&mut s), expected);

        let mut r = Fmu::restored(&InstanceContext::default(), &state).unwrap();
        assert_eq!(velocity_b_x(&mut r), at_rest);
        r.set_real(VR_REEL_RATE, 5.0).unwrap();
        assert_eq!(velocity_b_x(&mut r), expected);

        let mut i = Fmu::instantiate(&ctx);
        i.exit_initialization_mode(&log).unwrap();
        i.set_real(VR_REEL_RATE, 5.0).unwrap();
        assert_eq!(velocity_b_x(&mut i), at_rest);
        let state = i.snapshot();
        let mut j = Fmu::restored(&InstanceContext::default(), &state).unwrap();
        j.set_real(VR_REEL_RATE, 0.0).unwrap();
        assert_eq!(velocity_b_x(&mut j), at_rest);
        assert!(Fmu::restored(&InstanceContext::default(), &state[..state.len() - 1]).is_err());
    }

    /// Inputs beyond [-1e12, 1e12] are refused with the range; a parameter
    /// outside its range is refused at initialization, and outputs are not
    /// computed from it in initialization mode.
    #[test]
    fn absurd_values_are_refused_with_their_range() {
        let log = Logger::null();
        let mut s = Fmu::instantiate(&InstanceContext::default());
        let e = s.set_real(VR_REEL_RATE, 1e154).unwrap_err();
        assert!(
            e.contains("reel.rate = 1e154 m/s is outside the allowed range [-1e12, 1e12] m/s"),
            "{e}"
        );
        assert!(s.set_real(VR_REEL_RATE, -1e12).is_ok());
        let e = s.set_real(vr("reel.tensionCommand"), -1.0).unwrap_err();
        assert!(
            e.contains("reel.tensionCommand = -1 N is outside the allowed range [0, 1e12] N"),
            "{e}"
        );
        s.set_real(vr("endA.mass"), -1.0).unwrap();
        let e = s.get_real(vr("elongation")).unwrap_err();
        assert!(
            e.contains("endA.mass = -1 kg is outside the allowed range (0, 1e12] kg"),
            "{e}"
        );
        let e = s.exit_initialization_mode(&log).unwrap_err();
        assert!(
            e.contains("endA.mass = -1 kg is outside the allowed range (0, 1e12] kg"),
            "{e}"
        );
        let e = s.set_real(vr("tether.EA"), f64::NAN).unwrap_err();
        assert!(
            e.contains("tether.EA = NaN N is outside the allowed range (0, 1e13] N"),
            "{e}"
        );
        let e = s.set_integer(vr("tether.segments"), 0).unwrap_err();
        assert!(
            e.contains("tether.segments = 0 is outside the allowed range [1, 100000]"),
            "{e}"
        );
        let e = s.set_real(vr("orbit.eccentricity"), 1.0);
        assert!(e.is_ok(), "a fixed Real is checked at initialization");
        s.set_real(vr("endA.mass"), 1e5).unwrap();
        let e = s.exit_initialization_mode(&log).unwrap_err();
        assert!(
            e.contains("orbit.eccentricity = 1 is outside the allowed range [0, 1)"),
            "{e}"
        );
    }

    /// A logger that keeps its warnings.
    fn recording() -> (Logger, std::sync::Arc<std::sync::Mutex<Vec<String>>>) {
        struct Keep(std::sync::Arc<std::sync::Mutex<Vec<String>>>);
        impl fmu_core::logger::Sink for Keep {
            fn write(&self, _: fmu_core::logger::Severity, _: &str, message: &str) {
                if let Ok(mut v) = self.0.lock() {
                    v.push(message.to_owned());
                }
            }
        }
        let kept = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
        let log = Logger::new(Some(Box::new(Keep(kept.clone()))), &[], true);
        (log, kept)
    }

    /// The linear analysis is off by default (its outputs say "not
    /// available"); switched on it reports the modes at initialization and
    /// every `analysis.interval` (tunable) at the first communication
    /// point at or after it, and an FMU state carries the last analysis.
    #[test]
    fn modes_are_reported_when_switched_on_and_follow_the_interval() {
        let ctx = InstanceContext::default();
        let log = Logger::null();
        let mut off = Fmu::instantiate(&ctx);
        off.exit_initialization_mode(&log).unwrap();
        assert_eq!(off.get_real(vr("modes.period[1]")).unwrap(), 0.0);
        assert_eq!(off.get_integer(vr("modes.kind[1]")).unwrap(), 0);

        let mut on = Fmu::instantiate(&ctx);
        on.set_boolean(vr("analysis.modes"), true).unwrap();
        on.exit_initialization_mode(&log).unwrap();
        let pitch = on.get_real(vr("modes.period[1]")).unwrap();
        assert!(pitch > 3000.0 && pitch < 3300.0, "{pitch}");
        assert_eq!(on.get_integer(vr("modes.kind[1]")).unwrap(), 1);
        assert_eq!(on.get_integer(vr("modes.order[1]")).unwrap(), 1);
        assert!(on.get_real(vr("modes.fastestPeriod")).unwrap() > 0.0);
        assert!(on.get_real(vr("modes.explicitStep")).unwrap() > 0.0);
        on.set_real(vr("analysis.interval"), 100.0).unwrap();
        for (t, analysed) in [(0.0, 0.0), (60.0, 120.0), (120.0, 120.0), (180.0, 240.0)] {
            assert_eq!(on.do_step(t, 60.0, &log), StepOutcome::Complete);
            assert_eq!(
                on.get_real(vr("modes.time")).unwrap(),
                analysed,
                "step from {t} s"
            );
        }
        let state = on.snapshot();
        let mut back = Fmu::restored(&ctx, &state).unwrap();
        for name in [
            "modes.period[1]",
            "modes.period[8]",
            "modes.damping[3]",
            "modes.explicitStep",
            "modes.time",
        ] {
            assert_eq!(
                back.get_real(vr(name)).unwrap(),
                on.get_real(vr(name)).unwrap(),
                "{name}"
            );
        }
        assert_eq!(
            back.get_integer(vr("modes.kind[5]")).unwrap(),
            on.get_integer(vr("modes.kind[5]")).unwrap()
        );
    }

    /// A slack tether has no linear model: the analysis is refused with a
    /// warning, its outputs say "not available", and the run goes on.
    #[test]
    fn the_modes_of_a_slack_tether_are_not_available_with_a_warning() {
        let (log, kept) = recording();
        let mut s = Fmu::instantiate(&InstanceContext::default());
        s.set_boolean(vr("analysis.modes"), true).unwrap();
        s.set_boolean(vr("init.equilibriumStretch"), false).unwrap();
        s.exit_initialization_mode(&log).unwrap();
        let warnings = kept.lock().unwrap().clone();
        assert!(
            warnings
                .iter()
                .any(|w| w.contains("t = 0 s: no linear analysis") && w.contains("slack")),
            "{warnings:?}"
        );
        assert_eq!(s.get_real(vr("modes.period[1]")).unwrap(), 0.0);
        assert_eq!(s.get_integer(vr("modes.kind[1]")).unwrap(), 0);
        assert_eq!(s.do_step(0.0, 10.0, &log), StepOutcome::Complete);
    }
}
