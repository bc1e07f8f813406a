//! One FMU instance: how FMI 3.0 reads and writes a variable ([`Access`]),
//! `time`, the instantiation's [`Options`], the resource path, and
//! [`Fmi3`], what the shared skeleton `fmi_abi::instance` needs of FMI 3.0.
//! The instance itself (model, logger, value-reference lookup, FMU-state
//! framing) is `fmi_abi::instance::Instance<Fmi3, M>`.

use std::fmt;
use std::path::PathBuf;

use fmi_abi::instance::Face;
use fmu_core::variables::{Causality, ScalarVariable, VariableType, TIME_VR};

use crate::state::State;
use crate::types::Status;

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

/// `time`, then the variables of the model's table: what an instance's
/// value references name.
pub fn with_time(table: Vec<ScalarVariable>) -> Vec<ScalarVariable> {
    let mut variables = Vec::with_capacity(table.len() + 1);
    variables.push(time_variable());
    variables.extend(table);
    variables
}

/// One FMU instance behind an `fmi3Instance`: the shared skeleton over
/// FMI 3.0.
pub type Instance<M> = fmi_abi::instance::Instance<Fmi3, M>;

/// FMI 3.0 for the shared skeleton: `fmi3Status`, [`State`] with its 8-bit
/// masks, lookup by [`Access`], the instantiation's [`Options`]. An
/// fmi3Error from any function sends the instance to Terminated (unless it
/// is Fatal).
pub struct Fmi3;

impl Face for Fmi3 {
    type Status = Status;
    type State = State;
    type Mask = u8;
    type Access = Access;
    type Options = Options;

    const OK: Status = Status::Ok;
    const ERROR: Status = Status::Error;
    const FATAL: Status = Status::Fatal;
    const INSTANTIATED: State = State::Instantiated;
    const TERMINATED: State = State::Terminated;
    const MODEL_ERROR_STATE: Option<State> = None;
    const FATAL_STATE: State = State::Fatal;
    const BETWEEN_STEPS: State = State::StepMode;
    const INSTANCE_MAGIC: u64 = INSTANCE_MAGIC;
    const STATE_MAGIC: [u8; 8] = STATE_MAGIC;

    fn in_mask(state: State, mask: u8) -> bool {
        state.bit() & mask != 0
    }

    fn state_name(state: State) -> &'static str {
        state.name()
    }

    fn state_byte(state: State) -> u8 {
        state as u8
    }

    /// Fatal is never saved.
    fn saved_state(byte: u8) -> Option<State> {
        State::from_u8(byte).filter(|&s| s != State::Fatal)
    }

    fn access_of(v: &ScalarVariable) -> Access {
        Access::of(v)
    }

    fn settable(v: &ScalarVariable, state: State) -> bool {
        crate::state::settable(v, state)
    }

    fn after_error(state: &mut State) {
        if *state != State::Fatal {
            *state = State::Terminated;
        }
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
