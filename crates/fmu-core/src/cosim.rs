//! The contract between an FMI face (the C ABI of one FMI version) and one
//! co-simulation unit.
//!
//! A face does everything version-specific: the C ABI, argument and
//! state-machine checks, value-reference lookup against the model
//! description, the FMU-state frame and panics. It drives a
//! [`CoSimulation`], which never sees a raw pointer. Models normally do not
//! implement this trait themselves: they declare a variable table and
//! implement [`crate::Model`], and [`crate::Component`] implements
//! [`CoSimulation`] for them.

use crate::logger::Logger;
use crate::snapshot::{Reader, Writer};
use crate::variables::ModelInfo;

/// What the host asked for in `SetupExperiment` (FMI 2.0) or
/// `EnterInitializationMode` (FMI 3.0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    /// `tolerance` when `toleranceDefined` was true.
    pub tolerance: Option<f64>,
    /// Start time (s).
    pub start_time: f64,
    /// `stopTime` when `stopTimeDefined` was true. Models must not let it
    /// change their internal step sequence (libcosim and Ecos never pass it).
    pub stop_time: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Experiment {
            tolerance: None,
            start_time: 0.0,
            stop_time: None,
        }
    }
}

/// Where the instance lives, from `Instantiate`.
#[derive(Clone, Debug, Default)]
pub struct InstanceContext {
    /// `instanceName` given to `Instantiate`.
    pub instance_name: String,
    /// Resource folder, decoded from the resource location; `None` when the
    /// host passed NULL or an empty string.
    pub resource_dir: Option<std::path::PathBuf>,
}

/// Result of one communication step.
#[derive(Clone, Debug, PartialEq)]
pub enum StepOutcome {
    /// The step reached `current_time + step`.
    Complete,
    /// The step could not be completed; the model stopped at
    /// `last_successful_time` (s), which it must be able to report. The face
    /// returns a discard (FMI 2.0: fmi2Discard with Terminated set).
    Discard {
        /// End of the part of the step that was completed (s).
        last_successful_time: f64,
        /// Why the step could not be completed (logged by the face).
        message: String,
    },
    /// The step ended before `current_time + step`, at an event the
    /// importer should see at its time (FMI 3.0's early return). Only
    /// [`CoSimulation::do_step_returning_early`] returns it.
    EarlyReturn {
        /// The time the step ended (s), where the state is valid.
        time: f64,
        /// What happened there (logged by the face).
        reason: String,
    },
    /// The instance is unusable; an error.
    Error(String),
}

/// One co-simulation unit behind an FMI face.
///
/// The face guarantees before each call: the value reference exists and has
/// the type of the call; the call is legal in the current state; a set is
/// legal for the variable's causality and variability in that state.
/// The unit checks the *value* (NaN, range) and answers with a message that
/// names the variable, the value and the allowed range.
pub trait CoSimulation: Sized + Send + 'static {
    /// The longest communication step (s) a step accepts; a longer one is
    /// refused with an error (the instance stays usable). A host that
    /// passes an absurd step (1e300 s, an uninitialised double) would
    /// otherwise wait for as long as the model takes to integrate it.
    const MAX_COMMUNICATION_STEP: f64 = f64::INFINITY;

    /// The interface: identifiers, units, types, variables, log categories,
    /// default experiment. Must be deterministic: the GUID is a hash of the
    /// model description generated from it.
    fn model_info() -> ModelInfo;

    /// Whether each instance's interface comes from its resources (an FMU
    /// generated from a file, whose binary is the same for every such
    /// FMU): the faces then take the GUID or instantiation token and the
    /// variables from [`Self::instance_model_info`] instead of
    /// [`Self::model_info`].
    const INTERFACE_FROM_RESOURCES: bool = false;

    /// The interface of an instance in `ctx`, where
    /// [`Self::INTERFACE_FROM_RESOURCES`]; an `Err` refuses the
    /// instantiation with its message (naming the file and what is wrong
    /// in it). The default is [`Self::model_info`].
    fn instance_model_info(ctx: &InstanceContext) -> Result<ModelInfo, String> {
        let _ = ctx;
        Ok(Self::model_info())
    }

    /// A new instance holding every start value.
    fn instantiate(ctx: &InstanceContext) -> Self;

    /// `SetupExperiment`.
    fn setup_experiment(&mut self, experiment: Experiment);

    /// `EnterInitializationMode`.
    fn enter_initialization_mode(&mut self, log: &Logger) -> Result<(), String> {
        let _ = log;
        Ok(())
    }

    /// `ExitInitializationMode`: validate every parameter and build the
    /// initial state. An `Err` message names the variable, its value and the
    /// allowed range.
    fn exit_initialization_mode(&mut self, log: &Logger) -> Result<(), String>;

    /// Value getters; `vr` is known to be a variable of that type.
    fn get_real(&mut self, vr: u32) -> Result<f64, String>;
    /// Integer and Enumeration getter.
    fn get_integer(&mut self, vr: u32) -> Result<i32, String>;
    /// Boolean getter.
    fn get_boolean(&mut self, vr: u32) -> Result<bool, String>;
    /// The number of values variable `vr` has now: 1 for a scalar; for an
    /// FMI 3.0 array, its length (the value of its structural parameter).
    fn element_count(&self, vr: u32) -> usize {
        let _ = vr;
        1
    }

    /// Every value of Real variable `vr`, appended to `out`: its value, or
    /// an array's elements in order. The scalar getters refuse an array.
    fn get_real_elements(&mut self, vr: u32, out: &mut Vec<f64>) -> Result<(), String> {
        out.push(self.get_real(vr)?);
        Ok(())
    }

    /// Every value of Integer variable `vr`, as [`Self::get_real_elements`].
    fn get_integer_elements(&mut self, vr: u32, out: &mut Vec<i32>) -> Result<(), String> {
        out.push(self.get_integer(vr)?);
        Ok(())
    }

    /// String getter; the default knows no String variable.
    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        Err(format!("no String variable with value reference {vr}"))
    }

    /// Value setters; `vr` is known to be settable now. Enumerations go
    /// through the Integer calls.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String>;
    /// Integer and Enumeration setter.
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String>;
    /// Boolean setter.
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String>;
    /// String setter; the default knows no String variable.
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), String> {
        let _ = value;
        Err(format!("no String variable with value reference {vr}"))
    }

    /// `DoStep` from `current_time` (s) over `step` (s > 0).
    fn do_step(&mut self, current_time: f64, step: f64, log: &Logger) -> StepOutcome;

    /// `DoStep` for an importer that allows early return (FMI 3.0): as
    /// [`Self::do_step`], but the step may end at an event inside it with
    /// [`StepOutcome::EarlyReturn`]. The default takes the whole step.
    fn do_step_returning_early(
        &mut self,
        current_time: f64,
        step: f64,
        log: &Logger,
    ) -> StepOutcome {
        self.do_step(current_time, step, log)
    }

    /// `Terminate`.
    fn terminate(&mut self) {}

    /// The unit's own time (s) once initialized, for the face to check a
    /// restored state against its own; `None` when the unit keeps none.
    fn time(&self) -> Option<f64> {
        None
    }

    /// The complete state: parameters, inputs, time, physics and solver
    /// state. Restoring it and continuing must reproduce the original
    /// continuation bit for bit. The face frames it (magic, layout version,
    /// GUID, checksum).
    fn save_state(&self, w: &mut Writer);

    /// Restore from what `save_state` of the same build wrote. Must reject
    /// anything malformed with a message, never panic.
    fn load_state(&mut self, r: &mut Reader) -> Result<(), String>;
}
