//! One FMU instance: the FMI 2.0 co-simulation state machine ([`FmiState`],
//! [`mask`], [`settable`]), the resource location, and [`Fmi2`], what the
//! shared skeleton `fmi_abi::instance` needs of FMI 2.0. The instance
//! itself (model, logger, value-reference lookup, FMU-state framing) is
//! `fmi_abi::instance::Instance<Fmi2, M>`.

use std::path::PathBuf;

use crate::types::Status;
use crate::variables::{BaseType, Causality, Initial, ScalarVariable, Variability};

/// Tag at offset 0 of every live [`Instance`]; cleared when it is freed.
pub(crate) const INSTANCE_MAGIC: u64 = u64::from_le_bytes(*b"FMI2INST");
/// First bytes of a serialized FMU state of this face; the layout version
/// that follows is [`fmu_core::snapshot::LAYOUT_VERSION`].
pub const STATE_MAGIC: [u8; 8] = *b"FMI2STAT";

/// The states of the FMI 2.0 co-simulation state machine (section 4.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum FmiState {
    /// After `fmi2Instantiate` / `fmi2Reset`.
    Instantiated = 0,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode = 1,
    /// Ready for `fmi2DoStep`.
    StepComplete = 2,
    /// `fmi2DoStep` returned fmi2Discard.
    StepFailed = 3,
    /// Never entered: no asynchronous steps.
    StepCanceled = 4,
    /// After `fmi2Terminate`.
    Terminated = 5,
    /// After fmi2Error from the model.
    Error = 6,
    /// After a panic (fmi2Fatal).
    Fatal = 7,
}

impl FmiState {
    /// The bit of this state in a mask.
    pub const fn bit(self) -> u16 {
        1 << (self as u8)
    }

    /// The name used in log messages.
    pub fn name(self) -> &'static str {
        match self {
            FmiState::Instantiated => "Instantiated",
            FmiState::InitializationMode => "InitializationMode",
            FmiState::StepComplete => "StepComplete",
            FmiState::StepFailed => "StepFailed",
            FmiState::StepCanceled => "StepCanceled",
            FmiState::Terminated => "Terminated",
            FmiState::Error => "Error",
            FmiState::Fatal => "Fatal",
        }
    }

    fn from_u8(v: u8) -> Option<FmiState> {
        Some(match v {
            0 => FmiState::Instantiated,
            1 => FmiState::InitializationMode,
            2 => FmiState::StepComplete,
            3 => FmiState::StepFailed,
            4 => FmiState::StepCanceled,
            5 => FmiState::Terminated,
            6 => FmiState::Error,
            7 => FmiState::Fatal,
            _ => return None,
        })
    }
}

/// Allowed-state masks per function, from the co-simulation call table of
/// FMI 2.0 section 4.2.4.
pub mod mask {
    use super::FmiState as S;

    const fn bits(states: &[S]) -> u16 {
        let mut m = 0;
        let mut i = 0;
        while i < states.len() {
            m |= states[i].bit();
            i += 1;
        }
        m
    }

    /// Every state but Fatal in which an instance exists and has not failed
    /// fatally (`fmi2Reset`, FMU-state functions).
    pub const ALL_BUT_FATAL: u16 = bits(&[
        S::Instantiated,
        S::InitializationMode,
        S::StepComplete,
        S::StepFailed,
        S::StepCanceled,
        S::Terminated,
        S::Error,
    ]);
    /// `fmi2SetDebugLogging`.
    pub const SET_DEBUG_LOGGING: u16 = ALL_BUT_FATAL;
    /// `fmi2SetupExperiment`.
    pub const SETUP_EXPERIMENT: u16 = bits(&[S::Instantiated]);
    /// `fmi2EnterInitializationMode`.
    pub const ENTER_INITIALIZATION_MODE: u16 = bits(&[S::Instantiated]);
    /// `fmi2ExitInitializationMode`.
    pub const EXIT_INITIALIZATION_MODE: u16 = bits(&[S::InitializationMode]);
    /// `fmi2Terminate`.
    pub const TERMINATE: u16 = bits(&[S::StepComplete, S::StepFailed]);
    /// `fmi2Reset`.
    pub const RESET: u16 = ALL_BUT_FATAL;
    /// `fmi2GetReal/Integer/Boolean/String`.
    pub const GET: u16 = bits(&[
        S::InitializationMode,
        S::StepComplete,
        S::StepFailed,
        S::StepCanceled,
        S::Terminated,
        S::Error,
    ]);
    /// `fmi2SetReal/Integer/Boolean/String` (further restricted per variable).
    pub const SET: u16 = bits(&[S::Instantiated, S::InitializationMode, S::StepComplete]);
    /// `fmi2GetFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate` and the
    /// serialization functions.
    pub const FMU_STATE: u16 = ALL_BUT_FATAL;
    /// `fmi2GetDirectionalDerivative`.
    pub const GET_DIRECTIONAL_DERIVATIVE: u16 = GET;
    /// `fmi2SetRealInputDerivatives`.
    pub const SET_REAL_INPUT_DERIVATIVES: u16 =
        bits(&[S::Instantiated, S::InitializationMode, S::StepComplete]);
    /// `fmi2GetRealOutputDerivatives`.
    pub const GET_REAL_OUTPUT_DERIVATIVES: u16 = bits(&[
        S::StepComplete,
        S::StepFailed,
        S::StepCanceled,
        S::Terminated,
        S::Error,
    ]);
    /// `fmi2DoStep`.
    pub const DO_STEP: u16 = bits(&[S::StepComplete]);
    /// `fmi2GetStatus` and the typed status functions.
    pub const GET_STATUS: u16 = bits(&[S::StepComplete, S::StepFailed, S::Terminated]);
}

/// Whether `v` may be set in `state` (FMI 2.0 sections 2.2.7 and 4.2.4):
/// - Instantiated: variability not constant and initial exact or approx, or
///   causality input (as fmpy and FMI 3.0 read it);
/// - InitializationMode: variability not constant and initial exact, or
///   causality input;
/// - StepComplete: causality input, or a tunable parameter.
///
/// Outputs, constants and the independent variable are never settable.
pub fn settable(v: &ScalarVariable, state: FmiState) -> bool {
    if v.variability == Variability::Constant
        || matches!(v.causality, Causality::Output | Causality::Independent)
    {
        return false;
    }
    let input = v.causality == Causality::Input;
    let initial = v.effective_initial();
    match state {
        FmiState::Instantiated => {
            input || matches!(initial, Some(Initial::Exact | Initial::Approx))
        }
        FmiState::InitializationMode => input || initial == Some(Initial::Exact),
        FmiState::StepComplete => {
            input || (v.causality == Causality::Parameter && v.variability == Variability::Tunable)
        }
        _ => false,
    }
}

/// Decode `fmuResourceLocation`.
///
/// `Ok(None)` for an empty string; `Ok(Some(dir))` for `file:/path`,
/// `file:///path` and `file://localhost/path`, with percent-escapes decoded
/// and a trailing slash removed; `Err` with the reason for anything else.
pub fn parse_resource_location(uri: &str) -> Result<Option<PathBuf>, String> {
    if uri.is_empty() {
        return Ok(None);
    }
    let scheme_ok = uri.len() >= 5 && uri.as_bytes()[..5].eq_ignore_ascii_case(b"file:");
    if !scheme_ok {
        return Err(format!("resource location {uri:?} is not a file: URI"));
    }
    let rest = &uri[5..];
    let path = if let Some(after) = rest.strip_prefix("//") {
        let slash = after
            .find('/')
            .ok_or_else(|| format!("resource location {uri:?} has no path"))?;
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location {uri:?} names host {host:?}; only local files are supported"
            ));
        }
        &after[slash..]
    } else if rest.starts_with('/') {
        rest
    } else {
        return Err(format!(
            "resource location {uri:?} is not an absolute file URI"
        ));
    };
    let bytes = percent_decode(path).map_err(|e| format!("resource location {uri:?}: {e}"))?;
    let mut bytes = bytes;
    while bytes.len() > 1 && bytes.last() == Some(&b'/') {
        bytes.pop();
    }
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStringExt;
        Ok(Some(PathBuf::from(std::ffi::OsString::from_vec(bytes))))
    }
    #[cfg(not(unix))]
    {
        String::from_utf8(bytes)
            .map(|s| Some(PathBuf::from(s)))
            .map_err(|_| format!("resource location {uri:?} is not UTF-8"))
    }
}

fn percent_decode(s: &str) -> Result<Vec<u8>, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = |c: u8| (c as char).to_digit(16);
            match (
                b.get(i + 1).and_then(|&c| hex(c)),
                b.get(i + 2).and_then(|&c| hex(c)),
            ) {
                (Some(h), Some(l)) => {
                    out.push((h * 16 + l) as u8);
                    i += 3;
                }
                _ => return Err(format!("invalid percent-escape at byte {i}")),
            }
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    Ok(out)
}

/// One FMU instance behind an `fmi2Component`: the shared skeleton over
/// FMI 2.0.
pub type Instance<M> = fmi_abi::instance::Instance<Fmi2, M>;

/// FMI 2.0 for the shared skeleton: `fmi2Status`, [`FmiState`] with its
/// 16-bit masks, lookup by [`BaseType`]. An fmi2Error leaves the state as
/// the function set it (the Error state is the model's).
pub struct Fmi2;

impl fmi_abi::instance::Face for Fmi2 {
    type Status = Status;
    type State = FmiState;
    type Mask = u16;
    type Access = BaseType;
    type Options = ();

    const OK: Status = Status::Ok;
    const ERROR: Status = Status::Error;
    const FATAL: Status = Status::Fatal;
    const INSTANTIATED: FmiState = FmiState::Instantiated;
    const TERMINATED: FmiState = FmiState::Terminated;
    const MODEL_ERROR_STATE: Option<FmiState> = Some(FmiState::Error);
    const FATAL_STATE: FmiState = FmiState::Fatal;
    const BETWEEN_STEPS: FmiState = FmiState::StepComplete;
    const INSTANCE_MAGIC: u64 = INSTANCE_MAGIC;
    const STATE_MAGIC: [u8; 8] = STATE_MAGIC;

    fn in_mask(state: FmiState, mask: u16) -> bool {
        state.bit() & mask != 0
    }

    fn state_name(state: FmiState) -> &'static str {
        state.name()
    }

    fn state_byte(state: FmiState) -> u8 {
        state as u8
    }

    /// Neither Fatal nor StepCanceled (no asynchronous steps) is ever saved.
    fn saved_state(byte: u8) -> Option<FmiState> {
        FmiState::from_u8(byte).filter(|s| !matches!(s, FmiState::Fatal | FmiState::StepCanceled))
    }

    fn access_of(v: &ScalarVariable) -> BaseType {
        v.base_type()
    }

    fn settable(v: &ScalarVariable, state: FmiState) -> bool {
        settable(v, state)
    }

    fn after_error(_state: &mut FmiState) {}
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Experiment;
    use fmi_abi::fmu_states::{self, FaceState};
    use fmi_abi::instance::Face;
    use fmu_core::snapshot::{Reader, Writer};

    // The FMU-state framing of this face (what `Instance::snapshot` and
    // `restore_candidate` do around the model's bytes).
    /// The layer's part of an FMU state.
    #[derive(Clone, Debug, PartialEq)]
    struct LayerState {
        pub time: f64,
        pub terminated: bool,
        pub last_successful_time: f64,
        pub state: FmiState,
        pub experiment: Option<Experiment>,
    }

    /// Write the face's fields, then the model's state, into an FMU-state
    /// payload, and seal it (magic, layout version, GUID, checksum).
    fn encode_state(layer: &LayerState, guid: &str, save: impl FnOnce(&mut Writer)) -> Vec<u8> {
        let face = FaceState {
            time: layer.time,
            terminated: layer.terminated,
            last_successful_time: layer.last_successful_time,
            state: layer.state as u8,
            experiment: layer.experiment,
        };
        fmu_states::encode(&STATE_MAGIC, &face, guid, save)
    }

    /// Check a serialized FMU state and read the face's fields; returns them
    /// and a reader positioned at the model's state.
    fn decode_state<'a>(
        bytes: &'a [u8],
        expected_guid: &str,
    ) -> Result<(LayerState, Reader<'a>), String> {
        let saved = |s: u8| Fmi2::saved_state(s).is_some();
        let (face, r) = fmu_states::decode(bytes, &STATE_MAGIC, expected_guid, saved)?;
        let layer = LayerState {
            time: face.time,
            terminated: face.terminated,
            last_successful_time: face.last_successful_time,
            state: FmiState::from_u8(face.state).unwrap_or(FmiState::Error),
            experiment: face.experiment,
        };
        Ok((layer, r))
    }

    #[test]
    fn resource_locations() {
        let ok = |s: &str| parse_resource_location(s).unwrap().unwrap();
        assert_eq!(parse_resource_location("").unwrap(), None);
        assert_eq!(ok("file:/tmp/a"), PathBuf::from("/tmp/a"));
        assert_eq!(ok("file:///tmp/a/"), PathBuf::from("/tmp/a"));
        assert_eq!(ok("file://localhost/tmp/a%20b/"), PathBuf::from("/tmp/a b"));
        assert_eq!(ok("FILE:///x%2Fy"), PathBuf::from("/x/y"));
        assert_eq!(ok("file:///"), PathBuf::from("/"));
        for bad in [
            "http://example.com/x",
            "garbage",
            "file:relative",
            "file://server/share",
            "file:///bad%2",
            "file:///bad%zz",
            "file://localhost",
        ] {
            assert!(parse_resource_location(bad).is_err(), "{bad}");
        }
    }

    fn layer() -> LayerState {
        LayerState {
            time: 1.5,
            terminated: false,
            last_successful_time: 1.5,
            state: FmiState::StepComplete,
            experiment: Some(Experiment {
                tolerance: Some(1e-6),
                start_time: 0.0,
                stop_time: None,
            }),
        }
    }

    #[test]
    fn state_blob_round_trip_and_rejections() {
        let layer = layer();
        let blob = encode_state(&layer, "{g}", |w| w.bytes(b"payload"));
        let (l, mut p) = decode_state(&blob, "{g}").unwrap();
        assert_eq!(l, layer);
        assert_eq!(p.bytes().unwrap(), b"payload");
        assert!(decode_state(&blob, "{h}").unwrap_err().contains("GUID"));
        for n in 0..blob.len() {
            assert!(decode_state(&blob[..n], "{g}").is_err(), "truncated at {n}");
        }
        for i in 0..blob.len() {
            let mut c = blob.clone();
            c[i] ^= 0x40;
            assert!(decode_state(&c, "{g}").is_err(), "flipped byte {i}");
        }
        let mut longer = blob.clone();
        longer.push(0);
        assert!(decode_state(&longer, "{g}")
            .unwrap_err()
            .contains("trailing"));
        let mut v = blob.clone();
        v[8] = 9;
        assert!(decode_state(&v, "{g}").unwrap_err().contains("version"));
        let mut m = blob;
        m[0] = b'X';
        assert!(decode_state(&m, "{g}").unwrap_err().contains("magic"));
    }

    /// Well framed, but holding what no instance saves.
    #[test]
    fn state_blob_with_impossible_fields_is_rejected() {
        let layer = layer();
        let bad = |l: LayerState| {
            let blob = encode_state(&l, "{g}", |w| w.bytes(b"p"));
            decode_state(&blob, "{g}").err().unwrap_or_default()
        };
        for state in [FmiState::StepCanceled, FmiState::Fatal] {
            assert!(bad(LayerState {
                state,
                ..layer.clone()
            })
            .contains("invalid FMI state"));
        }
        for time in [f64::NAN, f64::INFINITY] {
            assert!(bad(LayerState {
                time,
                ..layer.clone()
            })
            .contains("non-finite time"));
            let l = LayerState {
                last_successful_time: time,
                ..layer.clone()
            };
            assert!(bad(l).contains("non-finite time"));
        }
        for e in [
            Experiment {
                tolerance: Some(f64::NAN),
                start_time: 0.0,
                stop_time: None,
            },
            Experiment {
                tolerance: Some(-1.0),
                start_time: 0.0,
                stop_time: None,
            },
            Experiment {
                tolerance: None,
                start_time: f64::NAN,
                stop_time: None,
            },
            Experiment {
                tolerance: None,
                start_time: 2.0,
                stop_time: Some(1.0),
            },
        ] {
            let l = LayerState {
                experiment: Some(e),
                ..layer.clone()
            };
            assert!(bad(l).contains("invalid experiment"));
        }
    }
}
