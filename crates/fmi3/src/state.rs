//! The FMI 3.0 co-simulation state machine (FMI 3.0 sections 2.3 and 4.2),
//! for an FMU without event mode, clocks or intermediate updates.
//!
//! What differs from FMI 2.0:
//! - one fmi3Error from any function sends the instance to Terminated
//!   (FMI 2.0 had an Error state); the host may then restore an FMU state
//!   or reset. A discarded step leaves the state as it was, and a fatal
//!   error ends the instance (only fmi3FreeInstance remains);
//! - every function of the super state "FMU State Setable" (debug logging,
//!   reset, the FMU-state functions) is allowed in every state but Fatal;
//! - values can be read in Instantiated (start values, or what was set);
//! - initialization ends in Step Mode, since the importer cannot use event
//!   mode (`hasEventMode` is false).

use fmu_core::variables::{Causality, Initial, ScalarVariable, Variability};

/// The states of an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum State {
    /// After `fmi3InstantiateCoSimulation` or `fmi3Reset`.
    Instantiated = 0,
    /// After `fmi3EnterConfigurationMode` from Instantiated: structural
    /// parameters may be set.
    ConfigurationMode = 1,
    /// Between `fmi3EnterInitializationMode` and
    /// `fmi3ExitInitializationMode`.
    InitializationMode = 2,
    /// Ready for `fmi3DoStep`.
    StepMode = 3,
    /// After `fmi3Terminate`, or after any fmi3Error.
    Terminated = 4,
    /// After fmi3Fatal (a panic): only `fmi3FreeInstance` is allowed.
    Fatal = 5,
}

impl State {
    /// The bit of this state in a mask.
    pub const fn bit(self) -> u8 {
        1 << (self as u8)
    }

    /// The name used in log messages.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::ConfigurationMode => "Configuration Mode",
            State::InitializationMode => "Initialization Mode",
            State::StepMode => "Step Mode",
            State::Terminated => "Terminated",
            State::Fatal => "Fatal",
        }
    }

    /// The state numbered `v` by `as u8`.
    pub fn from_u8(v: u8) -> Option<State> {
        Some(match v {
            0 => State::Instantiated,
            1 => State::ConfigurationMode,
            2 => State::InitializationMode,
            3 => State::StepMode,
            4 => State::Terminated,
            5 => State::Fatal,
            _ => return None,
        })
    }
}

/// Allowed-state masks per function.
pub mod mask {
    use super::State as S;

    const fn bits(states: &[S]) -> u8 {
        let mut m = 0;
        let mut i = 0;
        while i < states.len() {
            m |= states[i].bit();
            i += 1;
        }
        m
    }

    /// The super state "FMU State Setable": every state but Fatal
    /// (`fmi3SetDebugLogging`, `fmi3Reset`, the FMU-state functions).
    pub const SETABLE: u8 = bits(&[
        S::Instantiated,
        S::ConfigurationMode,
        S::InitializationMode,
        S::StepMode,
        S::Terminated,
    ]);
    /// `fmi3EnterConfigurationMode`.
    pub const ENTER_CONFIGURATION_MODE: u8 = bits(&[S::Instantiated]);
    /// `fmi3ExitConfigurationMode`.
    pub const EXIT_CONFIGURATION_MODE: u8 = bits(&[S::ConfigurationMode]);
    /// `fmi3EnterInitializationMode`.
    pub const ENTER_INITIALIZATION_MODE: u8 = bits(&[S::Instantiated]);
    /// `fmi3ExitInitializationMode`.
    pub const EXIT_INITIALIZATION_MODE: u8 = bits(&[S::InitializationMode]);
    /// `fmi3Terminate`.
    pub const TERMINATE: u8 = bits(&[S::StepMode]);
    /// `fmi3Get{Type}`.
    pub const GET: u8 = bits(&[
        S::Instantiated,
        S::ConfigurationMode,
        S::InitializationMode,
        S::StepMode,
        S::Terminated,
    ]);
    /// `fmi3Set{Type}` (further restricted per variable).
    pub const SET: u8 = bits(&[
        S::Instantiated,
        S::ConfigurationMode,
        S::InitializationMode,
        S::StepMode,
    ]);
    /// `fmi3GetNumberOfVariableDependencies`, `fmi3GetVariableDependencies`
    /// (FMI 3.0.2 lists no state; the standard's main branch lists these).
    pub const DEPENDENCIES: u8 = bits(&[
        S::Instantiated,
        S::InitializationMode,
        S::StepMode,
        S::Terminated,
    ]);
    /// `fmi3GetDirectionalDerivative`, `fmi3GetAdjointDerivative`.
    pub const DERIVATIVES: u8 = bits(&[S::InitializationMode, S::StepMode, S::Terminated]);
    /// `fmi3GetOutputDerivatives`.
    pub const OUTPUT_DERIVATIVES: u8 = bits(&[S::StepMode, S::Terminated]);
    /// `fmi3DoStep`.
    pub const DO_STEP: u8 = bits(&[S::StepMode]);
}

/// Whether `v` may be set in `state` (FMI 3.0 section 2.3):
/// - Instantiated: variability not constant and initial exact or approx
///   (inputs have initial exact);
/// - Configuration Mode: structural parameters;
/// - Initialization Mode: variability not constant and initial exact;
/// - Step Mode: inputs and tunable parameters.
///
/// Outputs, constants and the independent variable are never settable, and
/// structural parameters only in Configuration Mode.
pub fn settable(v: &ScalarVariable, state: State) -> bool {
    if v.variability == Variability::Constant
        || matches!(v.causality, Causality::Output | Causality::Independent)
    {
        return false;
    }
    if structural(v) || state == State::ConfigurationMode {
        return structural(v) && state == State::ConfigurationMode;
    }
    let input = v.causality == Causality::Input;
    let initial = v.effective_initial();
    match state {
        State::Instantiated => input || matches!(initial, Some(Initial::Exact | Initial::Approx)),
        State::InitializationMode => input || initial == Some(Initial::Exact),
        State::StepMode => {
            input || (v.causality == Causality::Parameter && v.variability == Variability::Tunable)
        }
        _ => false,
    }
}

/// Whether `v` is a structural parameter, settable in Configuration Mode
/// only (FMI 3.0 section 2.3.3; none of this FMU's is tunable, so there is
/// no Reconfiguration Mode).
fn structural(v: &ScalarVariable) -> bool {
    v.causality == Causality::StructuralParameter
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbering_round_trips() {
        for s in [
            State::Instantiated,
            State::ConfigurationMode,
            State::InitializationMode,
            State::StepMode,
            State::Terminated,
            State::Fatal,
        ] {
            assert_eq!(State::from_u8(s as u8), Some(s));
            assert_eq!(mask::SETABLE & s.bit() != 0, s != State::Fatal);
        }
        assert_eq!(State::from_u8(6), None);
    }

    #[test]
    fn who_may_be_set_when() {
        let input = ScalarVariable::real("u", 1).input();
        let fixed = ScalarVariable::real("p", 2).parameter().start(1.0);
        let tunable = ScalarVariable::real("k", 3)
            .parameter()
            .tunable()
            .start(1.0);
        let output = ScalarVariable::real("y", 4).output();
        for s in [
            State::Instantiated,
            State::InitializationMode,
            State::StepMode,
        ] {
            assert!(settable(&input, s) && settable(&tunable, s) && !settable(&output, s));
        }
        assert!(settable(&fixed, State::Instantiated));
        assert!(settable(&fixed, State::InitializationMode));
        assert!(!settable(&fixed, State::StepMode));
        for s in [State::Terminated, State::Fatal, State::ConfigurationMode] {
            assert!(!settable(&input, s) && !settable(&fixed, s));
        }
    }
}
