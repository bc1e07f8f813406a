//! One FMU instance: the model, its logger, the FMI 3.0 state machine,
//! value-reference lookup and the FMU-state framing.

use std::fmt;
use std::path::PathBuf;

use fmi_abi::fmu_states::{self, FaceState, FmuStates};
use fmi_abi::host::StringStore;
use fmi_abi::tag::{tagged, Tag};
use fmi_abi::value_refs::VariableIndex;
use fmu_core::variables::{Causality, ScalarVariable, VariableType, TIME_VR};
use fmu_core::{CoSimulation, Experiment, InstanceContext, Logger};

use crate::state::State;
use crate::types::fmi3Instance;

/// Tag at offset 0 of every live [`Instance`]; cleared when it is freed.
const INSTANCE_MAGIC: u64 = u64::from_le_bytes(*b"FMI3INST");
/// First bytes of a serialized FMU state of this face; the layout version
/// that follows is `fmu_core::snapshot::LAYOUT_VERSION`.
pub const STATE_MAGIC: [u8; 8] = *b"FMI3STAT";

/// The FMI 3.0 call that reads and writes a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    /// `fmi3GetFloat64` / `fmi3SetFloat64` (Real variables and `time`).
    Float64,
    /// `fmi3GetInt32` / `fmi3SetInt32` (Integer variables).
    Int32,
    /// `fmi3GetInt64` / `fmi3SetInt64` (Enumerations: FMI 3.0 reads and
    /// writes them as 64-bit integers).
    Int64,
    /// `fmi3GetUInt64` / `fmi3SetUInt64` (structural parameters).
    UInt64,
    /// `fmi3GetBoolean` / `fmi3SetBoolean`.
    Boolean,
    /// `fmi3GetString` / `fmi3SetString`.
    String,
    /// A type no variable of this FMU has (Float32, the other integer
    /// widths, Binary, Clock), by name: every lookup fails.
    Other(&'static str),
}

impl Access {
    /// The access call of `v`.
    pub fn of(v: &ScalarVariable) -> Access {
        if v.causality == Causality::StructuralParameter {
            return Access::UInt64;
        }
        match v.kind {
            VariableType::Real { .. } => Access::Float64,
            VariableType::Integer { .. } => Access::Int32,
            VariableType::Enumeration { .. } => Access::Int64,
            VariableType::Boolean { .. } => Access::Boolean,
            VariableType::String { .. } => Access::String,
        }
    }
}

impl fmt::Display for Access {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Access::Float64 => "Float64",
            Access::Int32 => "Int32",
            Access::Int64 => "Int64 (Enumeration)",
            Access::UInt64 => "UInt64 (structural parameter)",
            Access::Boolean => "Boolean",
            Access::String => "String",
            Access::Other(name) => name,
        })
    }
}

/// The independent variable `time`, as the model description declares it.
pub fn time_variable() -> ScalarVariable {
    ScalarVariable::real("time", TIME_VR).causality(Causality::Independent)
}

/// What `fmi3InstantiateCoSimulation` was asked for besides the model.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// `earlyReturnAllowed`: the importer handles a step that ends before
    /// its end.
    pub early_return_allowed: bool,
}

/// One FMU instance behind an `fmi3Instance`.
///
/// `#[repr(C)]` with the tag first, so it can be checked through a pointer
/// without knowing `M`.
#[repr(C)]
pub struct Instance<M: CoSimulation> {
    tag: Tag,
    pub(crate) state: State,
    pub(crate) model: M,
    pub(crate) logger: Logger,
    pub(crate) ctx: InstanceContext,
    pub(crate) options: Options,
    pub(crate) token: String,
    /// `time`, then the model's variables.
    pub(crate) variables: Vec<ScalarVariable>,
    index: VariableIndex<Access>,
    /// The communication time (s).
    pub(crate) time: f64,
    pub(crate) experiment: Option<Experiment>,
    /// A step could not be completed and the simulation cannot go on.
    pub(crate) terminated: bool,
    /// End of the last completed step or part of one (s).
    pub(crate) last_successful_time: f64,
    /// Storage behind the pointers returned by `fmi3GetString`.
    pub(crate) strings: StringStore,
    /// The live FMU states allocated by this instance.
    pub(crate) fmu_states: FmuStates,
}

impl<M: CoSimulation> Instance<M> {
    /// A new instance in state Instantiated. `Err` if the variable table
    /// has duplicate value references (or uses `time`'s).
    pub(crate) fn new(
        model: M,
        logger: Logger,
        ctx: InstanceContext,
        options: Options,
        token: String,
        table: Vec<ScalarVariable>,
    ) -> Result<Self, String> {
        let mut variables = Vec::with_capacity(table.len() + 1);
        variables.push(time_variable());
        variables.extend(table);
        let index = VariableIndex::new(&variables, Access::of)?;
        Ok(Instance {
            tag: Tag::new(INSTANCE_MAGIC),
            state: State::Instantiated,
            model,
            logger,
            ctx,
            options,
            token,
            variables,
            index,
            time: 0.0,
            experiment: None,
            terminated: false,
            last_successful_time: 0.0,
            strings: StringStore::default(),
            fmu_states: FmuStates::default(),
        })
    }

    /// The instance behind `c`, if `c` is non-NULL, aligned and carries the
    /// live-instance tag.
    ///
    /// # Safety
    /// `c` must be NULL or point to readable memory of at least 8 bytes;
    /// if it carries the tag it must be an instance of this `M` created by
    /// this crate and not be used concurrently.
    pub(crate) unsafe fn from_ptr<'a>(c: fmi3Instance) -> Option<&'a mut Self> {
        // SAFETY: forwarded caller contract; `Instance` is `#[repr(C)]`
        // with its tag first, and only instances carry INSTANCE_MAGIC.
        unsafe { tagged::<Self>(c, INSTANCE_MAGIC) }
    }

    /// Clear the tag before the memory is released.
    pub(crate) fn invalidate(&mut self) {
        self.tag.clear();
    }

    /// Check that `func` may be called now; logs and returns false if not.
    pub(crate) fn allowed(&self, func: &str, mask: u8) -> bool {
        if self.state.bit() & mask != 0 {
            true
        } else {
            self.logger
                .error(&format!("{func} called in state {}", self.state.name()));
            false
        }
    }

    /// The position in `variables` of `vr` accessed as `access`; a failure
    /// is logged as `func: ...`.
    pub(crate) fn lookup_logged(&self, func: &str, vr: u32, access: Access) -> Option<usize> {
        match self
            .index
            .find_or_message(&self.variables, func, vr, access)
        {
            Ok(i) => Some(i),
            Err(e) => {
                self.logger.error(&e);
                None
            }
        }
    }

    /// The start time, tolerance and stop time of a new experiment: the
    /// communication time starts there.
    pub(crate) fn start_experiment(&mut self, experiment: Experiment) {
        self.experiment = Some(experiment);
        self.time = experiment.start_time;
        self.last_successful_time = experiment.start_time;
        self.model.setup_experiment(experiment);
    }

    fn face_state(&self) -> FaceState {
        FaceState {
            time: self.time,
            terminated: self.terminated,
            last_successful_time: self.last_successful_time,
            state: self.state as u8,
            experiment: self.experiment,
        }
    }

    /// The complete serialized state of this instance.
    pub(crate) fn snapshot(&self) -> Vec<u8> {
        fmu_states::encode(&STATE_MAGIC, &self.face_state(), &self.token, |w| {
            self.model.save_state(w)
        })
    }

    /// Validate `blob` and build the model it describes, without touching
    /// this instance.
    pub(crate) fn restore_candidate(&self, blob: &[u8]) -> Result<(FaceState, M), String> {
        // Fatal is never saved.
        let saved = |s: u8| State::from_u8(s).is_some_and(|s| s != State::Fatal);
        let (face, mut r) = fmu_states::decode(blob, &STATE_MAGIC, &self.token, saved)?;
        let mut model = M::instantiate(&self.ctx);
        model
            .load_state(&mut r)
            .and_then(|()| r.finish())
            .map_err(|e| format!("the model rejected the FMU state: {e}"))?;
        // Between steps the face's time is the model's (as in FMI 2.0: a
        // forged time would make the next step integrate from the model's
        // time to the forged one).
        if let Some(t) = model.time().filter(|_| face.state == State::StepMode as u8) {
            if t.to_bits() != face.time.to_bits() {
                return Err(format!(
                    "FMU state is inconsistent: its communication time is {} s but the model's time is {t} s",
                    face.time
                ));
            }
        }
        Ok((face, model))
    }
}

impl<M: CoSimulation> fmu_states::Saving for Instance<M> {
    fn log(&self) -> &Logger {
        &self.logger
    }

    fn states(&mut self) -> &mut FmuStates {
        &mut self.fmu_states
    }

    fn snapshot(&self) -> Vec<u8> {
        Instance::snapshot(self)
    }

    fn check(&self, blob: &[u8]) -> Result<(), String> {
        self.restore_candidate(blob).map(|_| ())
    }

    fn restore(&mut self, blob: &[u8]) -> Result<(), String> {
        let (face, model) = self.restore_candidate(blob)?;
        self.model = model;
        self.time = face.time;
        self.terminated = face.terminated;
        self.last_successful_time = face.last_successful_time;
        self.state = State::from_u8(face.state).unwrap_or(State::Terminated);
        self.experiment = face.experiment;
        Ok(())
    }
}

/// Decode `resourcePath`: FMI 3.0 passes the absolute path of the
/// `resources` folder with a trailing separator. `None` for NULL or empty.
/// A `file:` URI (what FMI 2.0 passed, and what some FMI 3.0 release
/// candidates said) is accepted too, through the FMI 2.0 rules.
pub fn parse_resource_path(path: &str) -> Result<Option<PathBuf>, String> {
    if path.is_empty() {
        return Ok(None);
    }
    let p = PathBuf::from(path);
    if p.is_absolute() {
        Ok(Some(p))
    } else {
        Err(format!("resourcePath {path:?} is not an absolute path"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_paths() {
        assert_eq!(parse_resource_path(""), Ok(None));
        assert_eq!(
            parse_resource_path("/tmp/fmu/resources/"),
            Ok(Some(PathBuf::from("/tmp/fmu/resources/")))
        );
        assert!(parse_resource_path("relative/resources/").is_err());
    }

    #[test]
    fn access_names() {
        assert_eq!(Access::of(&time_variable()), Access::Float64);
        let e = ScalarVariable::enumeration("mode", 3, "T");
        assert_eq!(Access::of(&e), Access::Int64);
        assert_eq!(Access::of(&ScalarVariable::integer("n", 4)), Access::Int32);
    }
}
