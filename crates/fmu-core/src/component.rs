//! A model declared by its variable table ([`Model`]), and the generic
//! co-simulation unit built from it ([`Component`]), which every FMI face
//! drives through [`CoSimulation`].
//!
//! The component owns the settings (parameters and inputs) and does for
//! every model alike: get and set by value reference, the range checks and
//! their messages, the check that no output handed out is a non-finite
//! number, and the saving of the settings in FMU states. The model owns its
//! dynamic state and is told when a setting changes.

use crate::cosim::{CoSimulation, Experiment, InstanceContext, StepOutcome};
use crate::logger::Logger;
use crate::snapshot::{Reader, Writer};
use crate::table::{Access, Base, Row, Table, Value};
use crate::units;
use crate::variables::ModelInfo;

/// One model, declared by its variable table.
pub trait Model: Sized + Send + 'static {
    /// Parameters and inputs: what the table's settable rows read and write.
    type Settings: Default + Send;
    /// What the table's output rows read.
    type Outputs;

    /// The longest communication step (s) a step accepts (see
    /// [`CoSimulation::MAX_COMMUNICATION_STEP`]).
    const MAX_COMMUNICATION_STEP: f64 = f64::INFINITY;

    /// What identifies the model in its model description: names,
    /// version, default experiment, enumeration types, log categories. Its
    /// `variables` and `unit_definitions` stay empty: the table gives them.
    fn identity() -> ModelInfo;

    /// The variable table. Must be deterministic.
    fn table() -> Table<Self::Settings, Self::Outputs>;

    /// Whether each instance's table comes from its resources
    /// ([`CoSimulation::INTERFACE_FROM_RESOURCES`]): then
    /// [`Self::table_for`] and [`Self::settings_for`] give them.
    const INTERFACE_FROM_RESOURCES: bool = false;

    /// The table of an instance in `ctx`; an `Err` names the file and
    /// what is wrong in it. The default is [`Self::table`].
    fn table_for(ctx: &InstanceContext) -> Result<Table<Self::Settings, Self::Outputs>, String> {
        let _ = ctx;
        Ok(Self::table())
    }

    /// What identifies an instance in `ctx` ([`Self::identity`] for a
    /// table from the resources: its names may come from there too). The
    /// default is [`Self::identity`].
    fn identity_for(ctx: &InstanceContext) -> Result<ModelInfo, String> {
        let _ = ctx;
        Ok(Self::identity())
    }

    /// The start settings of an instance in `ctx` (those of
    /// [`Self::table_for`]'s start values). The default is
    /// `Settings::default()`.
    fn settings_for(ctx: &InstanceContext) -> Self::Settings {
        let _ = ctx;
        Self::Settings::default()
    }

    /// A new instance (settings hold their start values).
    fn new(ctx: &InstanceContext) -> Self;

    /// `SetupExperiment`.
    fn setup_experiment(&mut self, experiment: Experiment);

    /// `row` was just set to a supported value (or, for a fixed Real
    /// parameter, to a finite value checked at initialization).
    fn setting_changed(
        &mut self,
        settings: &Self::Settings,
        row: &Row<Self::Settings, Self::Outputs>,
    );

    /// `ExitInitializationMode`, after every setting was found supported:
    /// check the relations between settings and build the initial state.
    fn exit_initialization_mode(
        &mut self,
        settings: &Self::Settings,
        log: &Logger,
    ) -> Result<(), String>;

    /// Whether `exit_initialization_mode` succeeded.
    fn initialized(&self) -> bool;

    /// The outputs at the current time (before initialization: of the
    /// initial state the settings describe).
    fn outputs(&mut self, settings: &Self::Settings) -> Result<&Self::Outputs, String>;

    /// `DoStep` from `current_time` (s) over `step` (s).
    fn do_step(
        &mut self,
        settings: &Self::Settings,
        current_time: f64,
        step: f64,
        log: &Logger,
    ) -> StepOutcome;

    /// `DoStep` with early return allowed (see
    /// [`CoSimulation::do_step_returning_early`]); the default takes the
    /// whole step.
    fn do_step_returning_early(
        &mut self,
        settings: &Self::Settings,
        current_time: f64,
        step: f64,
        log: &Logger,
    ) -> StepOutcome {
        self.do_step(settings, current_time, step, log)
    }

    /// `Terminate`.
    fn terminate(&mut self) {}

    /// The model's own time (s) once initialized (see
    /// [`CoSimulation::time`]); `None` when it keeps none.
    fn time(&self) -> Option<f64> {
        None
    }

    /// The dynamic state, after the settings in an FMU state.
    fn save(&self, w: &mut Writer);

    /// Restore what `save` wrote, for `settings` restored just before.
    fn load(&mut self, settings: &Self::Settings, r: &mut Reader) -> Result<(), String>;
}

/// The model description of `M`: its identity, the table's variables and
/// the catalogue definitions of exactly the units they use.
pub fn model_info<M: Model>() -> ModelInfo {
    model_info_of(M::identity(), &M::table())
}

/// The model description of `identity` with `table`'s variables and the
/// catalogue definitions of exactly the units they use (for a table built
/// at run time: [`Model::table_for`]).
pub fn model_info_of<S, O>(identity: ModelInfo, table: &Table<S, O>) -> ModelInfo {
    ModelInfo {
        // The table only names catalogue units (Table::new checks it);
        // seconds always, for FMI 3.0's independent variable `time`.
        unit_definitions: units::definitions_for(table.units().into_iter().chain(["s"]))
            .unwrap_or_default(),
        variables: table.scalar_variables(),
        ..identity
    }
}

/// A model behind the generic co-simulation contract.
pub struct Component<M: Model> {
    table: Table<M::Settings, M::Outputs>,
    settings: M::Settings,
    model: M,
    ctx: InstanceContext,
    /// The last `SetupExperiment`, to hand to a model rebuilt after a failed
    /// initialization.
    experiment: Option<Experiment>,
}

impl<M: Model> Component<M> {
    /// The model (for tests and native use).
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The settings.
    pub fn settings(&self) -> &M::Settings {
        &self.settings
    }

    /// The table.
    pub fn table(&self) -> &Table<M::Settings, M::Outputs> {
        &self.table
    }

    /// The complete state in the snapshot encoding, without a face's frame
    /// (for tests and native use; faces frame it themselves).
    pub fn snapshot(&self) -> Vec<u8> {
        let mut out = Vec::new();
        self.save_state(&mut Writer::new(&mut out));
        out
    }

    /// A new instance in the state `bytes` describe (from
    /// [`Self::snapshot`]); every byte must be used.
    pub fn restored(ctx: &InstanceContext, bytes: &[u8]) -> Result<Self, String> {
        let mut c = Self::instantiate(ctx);
        let mut r = Reader::new(bytes);
        c.load_state(&mut r)?;
        r.finish()?;
        Ok(c)
    }

    fn get(&mut self, vr: u32, base: Base) -> Result<Value, String> {
        let mut value = None;
        self.elements(vr, base, |v| value = Some(v), true)?;
        value.ok_or_else(|| format!("value reference {vr} has no value"))
    }

    /// Every value of `vr` read as `base`, in order, handed to `push`: one
    /// for a scalar, the elements of an array. `scalar` refuses an array
    /// (the scalar calls of FMI 2.0 and FMI 3.0).
    fn elements(
        &mut self,
        vr: u32,
        base: Base,
        mut push: impl FnMut(Value),
        scalar: bool,
    ) -> Result<(), String> {
        let row = self.table.readable(vr, base)?;
        let get = match row.access {
            Access::Setting { get, .. } => {
                push(get(&self.settings, row.index));
                return Ok(());
            }
            Access::Output(get) => get,
            Access::Text { .. } => return Err(format!("{} is a String variable", row.name)),
        };
        let positions = match (row.array, scalar) {
            (None, _) => row.index..row.index + 1,
            (Some(shape), false) => 0..(shape.len)(&self.settings),
            (Some(shape), true) => {
                return Err(format!(
                    "{} is an array of {} elements",
                    row.name,
                    (shape.len)(&self.settings)
                ))
            }
        };
        if !self.model.initialized() {
            // Outputs in initialization mode come from the initial state the
            // settings describe: never from unsupported ones.
            let bad = self.table.unsupported(&self.settings);
            if !bad.is_empty() {
                return Err(format!(
                    "{} cannot be computed: {}",
                    row.name,
                    bad.join("; ")
                ));
            }
        }
        let outputs = self.model.outputs(&self.settings)?;
        for i in positions {
            match get(outputs, i) {
                Value::Real(x) if !x.is_finite() => {
                    return Err(format!(
                        "{} = {x} is not finite: the parameters and inputs are beyond what the model can represent",
                        row.name
                    ))
                }
                v => push(v),
            }
        }
        Ok(())
    }

    fn set(&mut self, vr: u32, base: Base, value: Value) -> Result<(), String> {
        let (row, set) = self.table.writable(vr, base)?;
        if row.checked_when_set(value) {
            row.check(value)?;
        }
        set(&mut self.settings, row.index, value);
        self.model.setting_changed(&self.settings, row);
        Ok(())
    }

    /// A step's outcome, checked: never OK (or an early return) with
    /// outputs that are not numbers. Such a state is beyond repair (it can
    /// only come from a forged FMU state or a model bug), so an error.
    fn checked(&mut self, outcome: StepOutcome, t_end: f64) -> StepOutcome {
        let t = match &outcome {
            StepOutcome::Complete => t_end,
            StepOutcome::EarlyReturn { time, .. } => *time,
            _ => return outcome,
        };
        match self.non_finite_outputs() {
            Ok(bad) if bad.is_empty() => outcome,
            Ok(bad) => StepOutcome::Error(format!(
                "the state at t = {t} s gives non-finite outputs ({})",
                bad.join(", ")
            )),
            Err(e) => StepOutcome::Error(e),
        }
    }

    /// `name = value` of every Real output that is not finite.
    fn non_finite_outputs(&mut self) -> Result<Vec<String>, String> {
        let outputs = self.model.outputs(&self.settings)?;
        Ok(self
            .table
            .rows()
            .iter()
            .filter_map(|row| match row.access {
                Access::Output(get) => match get(outputs, row.index) {
                    Value::Real(x) if !x.is_finite() => Some(format!("{} = {x}", row.name)),
                    _ => None,
                },
                Access::Setting { .. } | Access::Text { .. } => None,
            })
            .collect())
    }
}

impl<M: Model> CoSimulation for Component<M> {
    const MAX_COMMUNICATION_STEP: f64 = M::MAX_COMMUNICATION_STEP;

    fn model_info() -> ModelInfo {
        model_info::<M>()
    }

    const INTERFACE_FROM_RESOURCES: bool = M::INTERFACE_FROM_RESOURCES;

    fn instance_model_info(ctx: &InstanceContext) -> Result<ModelInfo, String> {
        Ok(model_info_of(M::identity_for(ctx)?, &M::table_for(ctx)?))
    }

    fn instantiate(ctx: &InstanceContext) -> Self {
        Component {
            // A face instantiates only after `instance_model_info` gave
            // this table; the build's own table stands in otherwise.
            table: M::table_for(ctx).unwrap_or_else(|_| M::table()),
            settings: M::settings_for(ctx),
            model: M::new(ctx),
            ctx: ctx.clone(),
            experiment: None,
        }
    }

    fn setup_experiment(&mut self, experiment: Experiment) {
        self.experiment = Some(experiment);
        self.model.setup_experiment(experiment);
    }

    fn exit_initialization_mode(&mut self, log: &Logger) -> Result<(), String> {
        let bad = self.table.unsupported(&self.settings);
        if !bad.is_empty() {
            return Err(bad.join("\n"));
        }
        self.model.exit_initialization_mode(&self.settings, log)?;
        let bad = self.non_finite_outputs()?;
        if bad.is_empty() {
            Ok(())
        } else {
            // The model goes back to before initialization; the settings
            // stay as the host set them.
            self.model = M::new(&self.ctx);
            if let Some(e) = self.experiment {
                self.model.setup_experiment(e);
            }
            Err(format!(
                "the initial state gives non-finite outputs ({}): the parameters and inputs are beyond what the model can represent",
                bad.join(", ")
            ))
        }
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        self.get(vr, Base::Real).map(Value::real)
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        self.get(vr, Base::Integer).map(Value::integer)
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        self.get(vr, Base::Boolean).map(Value::boolean)
    }

    fn element_count(&self, vr: u32) -> usize {
        match self.table.row(vr).and_then(|r| r.array) {
            Some(shape) => (shape.len)(&self.settings),
            None => 1,
        }
    }

    fn get_real_elements(&mut self, vr: u32, out: &mut Vec<f64>) -> Result<(), String> {
        self.elements(vr, Base::Real, |v| out.push(v.real()), false)
    }

    fn get_integer_elements(&mut self, vr: u32, out: &mut Vec<i32>) -> Result<(), String> {
        self.elements(vr, Base::Integer, |v| out.push(v.integer()), false)
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        self.set(vr, Base::Real, Value::Real(value))
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        self.set(vr, Base::Integer, Value::Integer(value))
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        self.set(vr, Base::Boolean, Value::Boolean(value))
    }

    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        let (_, get, _) = self.table.text(vr)?;
        Ok(get(&self.settings).to_owned())
    }

    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), String> {
        let (row, _, set) = self.table.text(vr)?;
        row.check_text(value)?;
        set(&mut self.settings, value);
        self.model.setting_changed(&self.settings, row);
        Ok(())
    }

    fn do_step(&mut self, current_time: f64, step: f64, log: &Logger) -> StepOutcome {
        let outcome = self.model.do_step(&self.settings, current_time, step, log);
        self.checked(outcome, current_time + step)
    }

    fn do_step_returning_early(
        &mut self,
        current_time: f64,
        step: f64,
        log: &Logger,
    ) -> StepOutcome {
        let outcome = self
            .model
            .do_step_returning_early(&self.settings, current_time, step, log);
        self.checked(outcome, current_time + step)
    }

    fn terminate(&mut self) {
        self.model.terminate();
    }

    fn time(&self) -> Option<f64> {
        self.model.time()
    }

    fn save_state(&self, w: &mut Writer) {
        w.bool(self.model.initialized());
        self.table.save(&self.settings, w);
        self.model.save(w);
    }

    fn load_state(&mut self, r: &mut Reader) -> Result<(), String> {
        let initialized = r.bool()?;
        let mut settings = M::Settings::default();
        self.table.load(&mut settings, r, initialized)?;
        let mut model = M::new(&self.ctx);
        model.load(&settings, r)?;
        if model.initialized() != initialized {
            return Err("saved state is inconsistent: its initialized flags differ".into());
        }
        self.settings = settings;
        self.model = model;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::{Range, Type};

    /// `y = gain / divisor`: an output that becomes infinite (divisor 0)
    /// or NaN (both 0) with settings inside their ranges.
    #[derive(Clone, Copy, Debug)]
    struct Settings {
        gain: f64,
        divisor: f64,
    }

    impl Default for Settings {
        fn default() -> Self {
            Settings {
                gain: 1.0,
                divisor: 2.0,
            }
        }
    }

    #[derive(Default)]
    struct Ratio {
        initialized: bool,
        y: f64,
    }

    impl Model for Ratio {
        type Settings = Settings;
        type Outputs = f64;

        fn identity() -> ModelInfo {
            ModelInfo {
                model_name: "Ratio".into(),
                model_identifier: "Ratio".into(),
                ..ModelInfo::default()
            }
        }

        fn table() -> Table<Settings, f64> {
            Table::new(vec![
                Row::parameter(
                    1,
                    "gain",
                    Type::Real("1"),
                    |s: &Settings, _| Value::Real(s.gain),
                    |s, _, v| s.gain = v.real(),
                )
                .range(Range::symmetric(10.0)),
                Row::parameter(
                    2,
                    "divisor",
                    Type::Real("1"),
                    |s: &Settings, _| Value::Real(s.divisor),
                    |s, _, v| s.divisor = v.real(),
                )
                .range(Range::closed(0.0, 10.0)),
                Row::output(3, "y", Type::Real("1"), |o: &f64, _| Value::Real(*o)),
            ])
        }

        fn new(_ctx: &InstanceContext) -> Self {
            Ratio::default()
        }

        fn setup_experiment(&mut self, _experiment: Experiment) {}

        fn setting_changed(&mut self, _settings: &Settings, _row: &Row<Settings, f64>) {}

        fn exit_initialization_mode(
            &mut self,
            _settings: &Settings,
            _log: &Logger,
        ) -> Result<(), String> {
            self.initialized = true;
            Ok(())
        }

        fn initialized(&self) -> bool {
            self.initialized
        }

        fn outputs(&mut self, settings: &Settings) -> Result<&f64, String> {
            self.y = settings.gain / settings.divisor;
            Ok(&self.y)
        }

        fn do_step(
            &mut self,
            _settings: &Settings,
            _t: f64,
            _h: f64,
            _log: &Logger,
        ) -> StepOutcome {
            StepOutcome::Complete
        }

        fn save(&self, w: &mut Writer) {
            w.bool(self.initialized);
        }

        fn load(&mut self, _settings: &Settings, r: &mut Reader) -> Result<(), String> {
            self.initialized = r.bool()?;
            Ok(())
        }
    }

    type C = Component<Ratio>;

    /// An initial state with a non-finite output fails initialization
    /// naming it, and leaves the instance before initialization with the
    /// settings the host made (fuzz finding 5: such outputs were read with
    /// OK); a non-finite output is never handed out.
    #[test]
    fn non_finite_outputs_fail_initialization_and_are_never_read() {
        let log = Logger::null();
        let mut c = C::instantiate(&InstanceContext::default());
        assert_eq!(c.get_real(3), Ok(0.5));
        c.set_real(2, 0.0).unwrap();
        let e = c.get_real(3).unwrap_err();
        assert!(e.contains("y = inf is not finite"), "{e}");
        let e = c.exit_initialization_mode(&log).unwrap_err();
        assert!(
            e.contains("the initial state gives non-finite outputs (y = inf)"),
            "{e}"
        );
        assert!(!c.model().initialized());
        assert_eq!(c.settings().divisor, 0.0);
        c.set_real(1, 0.0).unwrap();
        assert!(c.get_real(3).unwrap_err().contains("y = NaN"));
        c.set_real(2, 4.0).unwrap();
        c.exit_initialization_mode(&log).unwrap();
        assert_eq!(c.get_real(3), Ok(0.0));
    }

    /// Before initialization, outputs are not computed from an unsupported
    /// setting; a fixed Real out of range is refused at initialization.
    #[test]
    fn outputs_are_not_computed_from_unsupported_settings() {
        let mut c = C::instantiate(&InstanceContext::default());
        c.set_real(2, 20.0).unwrap();
        let e = c.get_real(3).unwrap_err();
        assert!(
            e.contains("y cannot be computed: divisor = 20 is outside the allowed range [0, 10]"),
            "{e}"
        );
        let e = c.exit_initialization_mode(&Logger::null()).unwrap_err();
        assert_eq!(e, "divisor = 20 is outside the allowed range [0, 10]");
        assert!(c
            .set_real(1, f64::NAN)
            .unwrap_err()
            .contains("gain = NaN is outside"));
        assert_eq!(c.settings().gain, 1.0, "a refused value is not stored");
    }
}
