//! One FMU instance: the model, its logger, the FMI 2.0 co-simulation state
//! machine, value-reference lookup and the FMU-state framing.

use std::ffi::CString;
use std::path::PathBuf;

use crate::logger::Logger;
use crate::slave::{Experiment, InstanceContext, Slave};
use crate::types::fmi2Component;
use crate::variables::{BaseType, Causality, Initial, ScalarVariable, Variability};

/// Tag at offset 0 of every live [`Instance`]; cleared when it is freed.
pub(crate) const INSTANCE_MAGIC: u64 = u64::from_le_bytes(*b"FMI2INST");
/// Tag at offset 0 of every live [`FmuStateBox`]; cleared when it is freed.
pub(crate) const STATE_BOX_MAGIC: u64 = u64::from_le_bytes(*b"FMI2SBOX");
/// First bytes of a serialized FMU state.
pub const STATE_MAGIC: [u8; 8] = *b"FMI2STAT";
/// Version of the serialized FMU-state layout written by this crate.
pub const STATE_FORMAT_VERSION: u32 = 1;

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

/// The layer's part of an FMU state.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct LayerState {
    pub time: f64,
    pub terminated: bool,
    pub last_successful_time: f64,
    pub state: FmiState,
    pub experiment: Option<Experiment>,
}

/// FNV-1a, 64 bit.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Serialize: magic, version, layer fields, GUID, model payload, checksum.
pub(crate) fn encode_state(layer: &LayerState, guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut b = Vec::with_capacity(80 + guid.len() + payload.len());
    b.extend_from_slice(&STATE_MAGIC);
    b.extend_from_slice(&STATE_FORMAT_VERSION.to_le_bytes());
    b.extend_from_slice(&layer.time.to_le_bytes());
    b.push(u8::from(layer.terminated));
    b.extend_from_slice(&layer.last_successful_time.to_le_bytes());
    b.push(layer.state as u8);
    let e = layer.experiment;
    let flags = u8::from(e.is_some())
        | u8::from(e.is_some_and(|e| e.tolerance.is_some())) << 1
        | u8::from(e.is_some_and(|e| e.stop_time.is_some())) << 2;
    b.push(flags);
    let (tol, start, stop) = match e {
        Some(e) => (
            e.tolerance.unwrap_or(0.0),
            e.start_time,
            e.stop_time.unwrap_or(0.0),
        ),
        None => (0.0, 0.0, 0.0),
    };
    for x in [tol, start, stop] {
        b.extend_from_slice(&x.to_le_bytes());
    }
    b.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    b.extend_from_slice(guid.as_bytes());
    b.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    b.extend_from_slice(payload);
    let sum = fnv1a64(&b);
    b.extend_from_slice(&sum.to_le_bytes());
    b
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| {
                format!(
                    "FMU state is truncated: {} bytes, reading {what} needs {n} bytes at offset {}",
                    self.bytes.len(),
                    self.pos
                )
            })?;
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], String> {
        let s = self.take(N, what)?;
        let mut a = [0u8; N];
        a.copy_from_slice(s);
        Ok(a)
    }
    fn u8(&mut self, what: &str) -> Result<u8, String> {
        Ok(self.array::<1>(what)?[0])
    }
    fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }
    fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array(what)?))
    }
    fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array(what)?))
    }
}

/// Validate and split a serialized FMU state; returns the layer fields and
/// the model payload. Checks, in order: magic, format version, lengths
/// (truncation), trailing bytes, checksum, GUID, field values.
pub(crate) fn decode_state<'a>(
    bytes: &'a [u8],
    expected_guid: &str,
) -> Result<(LayerState, &'a [u8]), String> {
    let mut r = Reader { bytes, pos: 0 };
    let magic = r.array::<8>("the magic")?;
    if magic != STATE_MAGIC {
        return Err("FMU state has a wrong magic number (not an FMU state of this layer)".into());
    }
    let version = r.u32("the format version")?;
    if version != STATE_FORMAT_VERSION {
        return Err(format!(
            "FMU state has format version {version}, this FMU reads version {STATE_FORMAT_VERSION}"
        ));
    }
    let time = r.f64("the time")?;
    let terminated = r.u8("the terminated flag")?;
    let last_successful_time = r.f64("the last successful time")?;
    let state = r.u8("the FMI state")?;
    let flags = r.u8("the experiment flags")?;
    let tol = r.f64("the tolerance")?;
    let start = r.f64("the start time")?;
    let stop = r.f64("the stop time")?;
    let guid_len = r.u32("the GUID length")? as usize;
    let guid = r.take(guid_len, "the GUID")?;
    let payload_len = usize::try_from(r.u64("the model data length")?)
        .map_err(|_| "FMU state has an impossible model data length".to_owned())?;
    let payload = r.take(payload_len, "the model data")?;
    let body_end = r.pos;
    let sum = r.u64("the checksum")?;
    if r.pos != bytes.len() {
        return Err(format!(
            "FMU state has {} trailing bytes after the checksum",
            bytes.len() - r.pos
        ));
    }
    if fnv1a64(&bytes[..body_end]) != sum {
        return Err("FMU state checksum mismatch: the data is corrupted".into());
    }
    if guid != expected_guid.as_bytes() {
        return Err(format!(
            "FMU state belongs to GUID {:?}, this FMU has GUID {expected_guid:?}",
            String::from_utf8_lossy(guid)
        ));
    }
    // Neither Fatal nor StepCanceled (no asynchronous steps) is ever saved.
    let state = FmiState::from_u8(state)
        .filter(|s| !matches!(s, FmiState::Fatal | FmiState::StepCanceled))
        .ok_or_else(|| format!("FMU state has an invalid FMI state {state}"))?;
    if terminated > 1 || flags > 7 || (flags & 1 == 0 && flags != 0) {
        return Err("FMU state has invalid flag values".into());
    }
    if !(time.is_finite() && last_successful_time.is_finite()) {
        return Err(format!(
            "FMU state has a non-finite time ({time:?} s, last successful time {last_successful_time:?} s)"
        ));
    }
    let experiment = (flags & 1 == 1).then_some(Experiment {
        tolerance: (flags & 2 != 0).then_some(tol),
        start_time: start,
        stop_time: (flags & 4 != 0).then_some(stop),
    });
    if let Some(e) = experiment {
        // What fmi2SetupExperiment accepts.
        let tol_ok = e.tolerance.is_none_or(|t| t.is_finite() && t > 0.0);
        let stop_ok = e.stop_time.is_none_or(|t| t >= e.start_time);
        if !(e.start_time.is_finite() && tol_ok && stop_ok) {
            return Err(format!("FMU state has an invalid experiment {e:?}"));
        }
    }
    Ok((
        LayerState {
            time,
            terminated: terminated == 1,
            last_successful_time,
            state,
            experiment,
        },
        payload,
    ))
}

/// A saved FMU state handed to the host as `fmi2FMUstate`.
#[repr(C)]
pub(crate) struct FmuStateBox {
    pub magic: u64,
    pub blob: Vec<u8>,
}

/// One FMU instance behind an `fmi2Component`.
///
/// `#[repr(C)]` with the magic tag first, so it can be checked through a
/// pointer without knowing `M`.
#[repr(C)]
pub struct Instance<M: Slave> {
    magic: u64,
    pub(crate) state: FmiState,
    pub(crate) model: M,
    pub(crate) logger: Logger,
    pub(crate) ctx: InstanceContext,
    pub(crate) guid: String,
    pub(crate) variables: Vec<ScalarVariable>,
    /// (value reference, index into `variables`), sorted by value reference.
    by_vr: Vec<(u32, usize)>,
    pub(crate) time: f64,
    pub(crate) experiment: Option<Experiment>,
    pub(crate) terminated: bool,
    pub(crate) last_successful_time: f64,
    /// Storage behind the pointers returned by `fmi2GetString`.
    pub(crate) strings: Vec<CString>,
    /// Addresses of the live FMU states allocated by this instance.
    pub(crate) fmu_states: Vec<usize>,
}

/// Why a value reference cannot be used by a call.
pub(crate) enum LookupError {
    Unknown,
    WrongType(usize),
}

impl<M: Slave> Instance<M> {
    /// A new instance in state Instantiated. `Err` if the variable table has
    /// duplicate value references.
    pub(crate) fn new(
        model: M,
        logger: Logger,
        ctx: InstanceContext,
        guid: String,
        variables: Vec<ScalarVariable>,
    ) -> Result<Self, String> {
        let mut by_vr: Vec<(u32, usize)> = variables
            .iter()
            .enumerate()
            .map(|(i, v)| (v.value_reference, i))
            .collect();
        by_vr.sort_unstable();
        if let Some(w) = by_vr.windows(2).find(|w| w[0].0 == w[1].0) {
            return Err(format!(
                "the variable table has value reference {} twice ({:?} and {:?})",
                w[0].0, variables[w[0].1].name, variables[w[1].1].name
            ));
        }
        Ok(Instance {
            magic: INSTANCE_MAGIC,
            state: FmiState::Instantiated,
            model,
            logger,
            ctx,
            guid,
            variables,
            by_vr,
            time: 0.0,
            experiment: None,
            terminated: false,
            last_successful_time: 0.0,
            strings: Vec::new(),
            fmu_states: Vec::new(),
        })
    }

    /// The instance behind `c`, if `c` is non-NULL, aligned and carries the
    /// live-instance tag.
    ///
    /// # Safety
    /// `c` must be NULL or point to readable memory of at least 8 bytes;
    /// if it carries the tag it must be an instance of this `M` created by
    /// this crate and not be used concurrently.
    pub(crate) unsafe fn from_ptr<'a>(c: fmi2Component) -> Option<&'a mut Self> {
        if c.is_null() || !c.cast::<Self>().is_aligned() {
            return None;
        }
        // SAFETY: non-NULL and aligned; readable by the caller's contract.
        let magic = unsafe { std::ptr::read_volatile(c as *const u64) };
        if magic != INSTANCE_MAGIC {
            return None;
        }
        // SAFETY: the tag says this is a live instance created by us.
        Some(unsafe { &mut *(c as *mut Self) })
    }

    /// Clear the tag before the memory is released.
    pub(crate) fn invalidate(&mut self) {
        // SAFETY: writing our own field.
        unsafe { std::ptr::write_volatile(&mut self.magic, 0) };
    }

    /// Check that `func` may be called now; logs and returns false if not.
    pub(crate) fn allowed(&self, func: &str, mask: u16) -> bool {
        if self.state.bit() & mask != 0 {
            true
        } else {
            self.logger
                .error(&format!("{func} called in state {}", self.state.name()));
            false
        }
    }

    /// Find the variable of `vr` accessed as `base`.
    pub(crate) fn lookup(&self, vr: u32, base: BaseType) -> Result<usize, LookupError> {
        match self.by_vr.binary_search_by_key(&vr, |&(v, _)| v) {
            Err(_) => Err(LookupError::Unknown),
            Ok(pos) => {
                let idx = self.by_vr[pos].1;
                if self.variables[idx].base_type() == base {
                    Ok(idx)
                } else {
                    Err(LookupError::WrongType(idx))
                }
            }
        }
    }

    /// Look up and log a failure as `func: ...`.
    pub(crate) fn lookup_logged(&self, func: &str, vr: u32, base: BaseType) -> Option<usize> {
        match self.lookup(vr, base) {
            Ok(i) => Some(i),
            Err(LookupError::Unknown) => {
                self.logger
                    .error(&format!("{func}: unknown value reference {vr}"));
                None
            }
            Err(LookupError::WrongType(i)) => {
                let v = &self.variables[i];
                self.logger.error(&format!(
                    "{func}: value reference {vr} is variable \"{}\" of type {}, not {base}",
                    v.name,
                    v.base_type()
                ));
                None
            }
        }
    }

    pub(crate) fn layer_state(&self) -> LayerState {
        LayerState {
            time: self.time,
            terminated: self.terminated,
            last_successful_time: self.last_successful_time,
            state: self.state,
            experiment: self.experiment,
        }
    }

    /// The complete serialized state of this instance.
    pub(crate) fn snapshot(&self) -> Vec<u8> {
        let mut payload = Vec::new();
        self.model.save_state(&mut payload);
        encode_state(&self.layer_state(), &self.guid, &payload)
    }

    /// Validate `blob` and build the model it describes, without touching
    /// this instance.
    pub(crate) fn restore_candidate(&self, blob: &[u8]) -> Result<(LayerState, M), String> {
        let (layer, payload) = decode_state(blob, &self.guid)?;
        let mut model = M::instantiate(&self.ctx);
        model
            .load_state(payload)
            .map_err(|e| format!("the model rejected the FMU state: {e}"))?;
        Ok((layer, model))
    }

    /// Whether `p` is a live FMU state allocated by this instance.
    pub(crate) fn owns_state(&self, p: *mut std::ffi::c_void) -> bool {
        !p.is_null() && self.fmu_states.contains(&(p as usize)) && {
            // SAFETY: registered states are live boxes allocated by us.
            let b = unsafe { &*(p as *const FmuStateBox) };
            b.magic == STATE_BOX_MAGIC
        }
    }

    /// Allocate and register a new FMU state.
    pub(crate) fn new_state(&mut self, blob: Vec<u8>) -> *mut std::ffi::c_void {
        let p = Box::into_raw(Box::new(FmuStateBox {
            magic: STATE_BOX_MAGIC,
            blob,
        })) as *mut std::ffi::c_void;
        self.fmu_states.push(p as usize);
        p
    }

    /// The blob of a state for which [`Self::owns_state`] is true.
    pub(crate) fn state_blob(&mut self, p: *mut std::ffi::c_void) -> &mut Vec<u8> {
        // SAFETY: callers check `owns_state(p)` first.
        unsafe { &mut (*(p as *mut FmuStateBox)).blob }
    }

    /// Free a state for which [`Self::owns_state`] is true.
    pub(crate) fn free_state(&mut self, p: *mut std::ffi::c_void) {
        self.fmu_states.retain(|&a| a != p as usize);
        // SAFETY: registered, live, allocated with Box by `new_state`.
        let mut b = unsafe { Box::from_raw(p as *mut FmuStateBox) };
        b.magic = 0;
        drop(b);
    }

    /// Free every state still registered (at `fmi2FreeInstance`).
    pub(crate) fn free_all_states(&mut self) {
        for a in std::mem::take(&mut self.fmu_states) {
            // SAFETY: registered, live, allocated with Box by `new_state`.
            let mut b = unsafe { Box::from_raw(a as *mut FmuStateBox) };
            b.magic = 0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn state_blob_round_trip_and_rejections() {
        let layer = LayerState {
            time: 1.5,
            terminated: false,
            last_successful_time: 1.5,
            state: FmiState::StepComplete,
            experiment: Some(Experiment {
                tolerance: Some(1e-6),
                start_time: 0.0,
                stop_time: None,
            }),
        };
        let blob = encode_state(&layer, "{g}", b"payload");
        let (l, p) = decode_state(&blob, "{g}").unwrap();
        assert_eq!(l, layer);
        assert_eq!(p, b"payload");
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
        // Well framed, but holding what no instance saves.
        let bad = |l: LayerState| decode_state(&encode_state(&l, "{g}", b"p"), "{g}").unwrap_err();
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
