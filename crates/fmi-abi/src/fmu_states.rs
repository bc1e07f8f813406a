//! The FMU states an instance hands out (`fmi2FMUstate`, `fmi3FMUState`)
//! and the frame of their bytes.
//!
//! A state is a box holding its serialized bytes, so that getting,
//! setting, serializing and deserializing are all one encoding
//! (`fmu_core::snapshot`). The instance keeps the address of every box it
//! allocated: a pointer is used only when it is one of them, so a host
//! passing a freed, foreign or forged pointer gets an error.

use std::ffi::c_void;

use fmu_core::snapshot::{self, Reader, Writer};
use fmu_core::Experiment;

/// Tag at offset 0 of every live state box; cleared when it is freed.
const BOX_MAGIC: u64 = u64::from_le_bytes(*b"FMUSTBOX");

#[repr(C)]
struct StateBox {
    magic: u64,
    blob: Vec<u8>,
}

/// The live FMU states of one instance. Dropping it frees them all.
#[derive(Debug, Default)]
pub struct FmuStates {
    live: Vec<usize>,
}

impl FmuStates {
    /// Whether `p` is a live state of this registry.
    pub fn owns(&self, p: *mut c_void) -> bool {
        !p.is_null() && self.live.contains(&(p as usize)) && {
            // SAFETY: registered addresses are live boxes allocated by us.
            let b = unsafe { &*(p as *const StateBox) };
            b.magic == BOX_MAGIC
        }
    }

    /// A new state holding `blob`.
    pub fn allocate(&mut self, blob: Vec<u8>) -> *mut c_void {
        let p = Box::into_raw(Box::new(StateBox {
            magic: BOX_MAGIC,
            blob,
        })) as *mut c_void;
        self.live.push(p as usize);
        p
    }

    /// The bytes of `p`, if it is a live state of this registry.
    pub fn blob(&mut self, p: *mut c_void) -> Option<&mut Vec<u8>> {
        if !self.owns(p) {
            return None;
        }
        // SAFETY: owned, so a live box allocated by `allocate`.
        Some(unsafe { &mut (*(p as *mut StateBox)).blob })
    }

    /// Free `p`; false (nothing done) if it is not a live state of this
    /// registry.
    pub fn free(&mut self, p: *mut c_void) -> bool {
        if !self.owns(p) {
            return false;
        }
        self.live.retain(|&a| a != p as usize);
        // SAFETY: registered, live, allocated with Box by `allocate`.
        unsafe { Self::release(p as usize) };
        true
    }

    /// Free every live state.
    pub fn free_all(&mut self) {
        for a in std::mem::take(&mut self.live) {
            // SAFETY: registered, live, allocated with Box by `allocate`.
            unsafe { Self::release(a) };
        }
    }

    /// # Safety
    /// `a` must be the address of a live box from `allocate`, freed once.
    unsafe fn release(a: usize) {
        // SAFETY: the caller's contract.
        let mut b = unsafe { Box::from_raw(a as *mut StateBox) };
        b.magic = 0;
    }
}

impl Drop for FmuStates {
    fn drop(&mut self) {
        self.free_all();
    }
}

/// The face's part of an FMU state, before the model's.
#[derive(Clone, Debug, PartialEq)]
pub struct FaceState {
    /// The communication time (s).
    pub time: f64,
    /// A step ended the simulation (FMI 2.0's fmi2Terminated status).
    pub terminated: bool,
    /// End of the last completed step or part of one (s).
    pub last_successful_time: f64,
    /// The state-machine state, as the face numbers it.
    pub state: u8,
    /// The experiment set up.
    pub experiment: Option<Experiment>,
}

/// Write the face's fields, then the model's state, and seal them with
/// `magic`, the layout version, the GUID or token and a checksum.
pub fn encode(
    magic: &[u8; 8],
    face: &FaceState,
    token: &str,
    save: impl FnOnce(&mut Writer),
) -> Vec<u8> {
    let mut payload = Vec::new();
    let mut w = Writer::new(&mut payload);
    w.f64(face.time);
    w.bool(face.terminated);
    w.f64(face.last_successful_time);
    w.u8(face.state);
    w.bool(face.experiment.is_some());
    if let Some(e) = face.experiment {
        w.opt_f64(e.tolerance);
        w.f64(e.start_time);
        w.opt_f64(e.stop_time);
    }
    save(&mut w);
    snapshot::seal(magic, token, &payload)
}

/// Check the frame of serialized bytes and read the face's fields; returns
/// them and a reader positioned at the model's state. `state_ok` says
/// which state numbers a saved state may hold.
pub fn decode<'a>(
    bytes: &'a [u8],
    magic: &[u8; 8],
    token: &str,
    state_ok: impl Fn(u8) -> bool,
) -> Result<(FaceState, Reader<'a>), String> {
    let payload = snapshot::open(bytes, magic, token)?;
    let mut r = Reader::new(payload);
    let time = r.f64()?;
    let terminated = r.bool()?;
    let last_successful_time = r.f64()?;
    let state = r.u8()?;
    let experiment = if r.bool()? {
        let tolerance = r.opt_f64()?;
        let start_time = r.f64()?;
        let stop_time = r.opt_f64()?;
        Some(Experiment {
            tolerance,
            start_time,
            stop_time,
        })
    } else {
        None
    };
    if !state_ok(state) {
        return Err(format!("FMU state has an invalid FMI state {state}"));
    }
    if !(time.is_finite() && last_successful_time.is_finite()) {
        return Err(format!(
            "FMU state has a non-finite time ({time:?} s, last successful time {last_successful_time:?} s)"
        ));
    }
    if let Some(e) = experiment {
        // What the faces' experiment setup accepts.
        let tol_ok = e.tolerance.is_none_or(|t| t.is_finite() && t > 0.0);
        let stop_ok = e.stop_time.is_none_or(|t| t >= e.start_time);
        if !(e.start_time.is_finite() && tol_ok && stop_ok) {
            return Err(format!("FMU state has an invalid experiment {e:?}"));
        }
    }
    let face = FaceState {
        time,
        terminated,
        last_successful_time,
        state,
        experiment,
    };
    Ok((face, r))
}

/// A call failed, and its reason was logged.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Logged;

/// What the FMU-state calls need of an instance, whatever the face.
pub trait Saving {
    /// The instance's logger.
    fn log(&self) -> &fmu_core::Logger;
    /// The instance's live states.
    fn states(&mut self) -> &mut FmuStates;
    /// The instance's complete serialized state now.
    fn snapshot(&self) -> Vec<u8>;
    /// Check serialized bytes completely without changing the instance.
    fn check(&self, blob: &[u8]) -> Result<(), String>;
    /// Restore serialized bytes (checked the same way); on `Err` the
    /// instance is unchanged.
    fn restore(&mut self, blob: &[u8]) -> Result<(), String>;
}

/// The bytes of `p`, or `Err` (logged) if it is not a live state of `inst`.
fn owned_blob<I: Saving>(inst: &mut I, func: &str, p: *mut c_void) -> Result<Vec<u8>, Logged> {
    match inst.states().blob(p) {
        Some(b) => Ok(b.clone()),
        None => {
            inst.log().error(&format!(
                "{func}: FMUState is NULL or not a live FMU state of this instance"
            ));
            Err(Logged)
        }
    }
}

/// Put `blob` into `*state`: a new state when `*state` is NULL, else the
/// host's existing state of this instance, overwritten.
///
/// # Safety
/// `state` must be NULL or valid for reads and writes.
unsafe fn store<I: Saving>(
    inst: &mut I,
    func: &str,
    state: *mut *mut c_void,
    blob: impl FnOnce(&I) -> Result<Vec<u8>, String>,
) -> Result<(), Logged> {
    if state.is_null() {
        inst.log()
            .error(&format!("{func}: argument FMUState is NULL"));
        return Err(Logged);
    }
    // SAFETY: non-NULL; valid by the caller's contract.
    let existing = unsafe { *state };
    if !existing.is_null() && !inst.states().owns(existing) {
        inst.log().error(&format!(
            "{func}: *FMUState is neither NULL nor a live FMU state of this instance"
        ));
        return Err(Logged);
    }
    let blob = blob(inst).map_err(|e| {
        inst.log().error(&format!("{func}: {e}"));
        Logged
    })?;
    match inst.states().blob(existing) {
        Some(b) => *b = blob,
        // SAFETY: as above.
        None => unsafe { *state = inst.states().allocate(blob) },
    }
    Ok(())
}

/// `Get FMU state`: a new state, or the host's `*state` overwritten when it
/// is a state of this instance.
///
/// # Safety
/// `state` must be NULL or valid for reads and writes.
pub unsafe fn get<I: Saving>(
    inst: &mut I,
    func: &str,
    state: *mut *mut c_void,
) -> Result<(), Logged> {
    // SAFETY: forwarded caller contract.
    unsafe { store(inst, func, state, |i| Ok(i.snapshot())) }
}

/// `Set FMU state`: checked completely (magic, version, token, checksum,
/// model data) before anything changes; on error the instance is
/// unchanged.
pub fn set<I: Saving>(inst: &mut I, func: &str, state: *mut c_void) -> Result<(), Logged> {
    let blob = owned_blob(inst, func, state)?;
    inst.restore(&blob).map_err(|e| {
        inst.log().error(&format!("{func}: {e}"));
        Logged
    })
}

/// `Free FMU state`: NULL `state` or `*state` is a no-op; sets `*state` to
/// NULL.
///
/// # Safety
/// `state` must be NULL or valid for reads and writes.
pub unsafe fn free<I: Saving>(
    inst: &mut I,
    func: &str,
    state: *mut *mut c_void,
) -> Result<(), Logged> {
    // SAFETY: NULL checked; valid by the caller's contract.
    if state.is_null() || unsafe { (*state).is_null() } {
        return Ok(());
    }
    // SAFETY: as above.
    let p = unsafe { *state };
    if !inst.states().free(p) {
        inst.log().error(&format!(
            "{func}: *FMUState is not a live FMU state of this instance"
        ));
        return Err(Logged);
    }
    // SAFETY: as above.
    unsafe { *state = std::ptr::null_mut() };
    Ok(())
}

/// `Serialized FMU state size`.
///
/// # Safety
/// `size` must be NULL or writable.
pub unsafe fn size<I: Saving>(
    inst: &mut I,
    func: &str,
    state: *mut c_void,
    size: *mut usize,
) -> Result<(), Logged> {
    if size.is_null() {
        inst.log().error(&format!("{func}: argument size is NULL"));
        return Err(Logged);
    }
    let n = owned_blob(inst, func, state)?.len();
    // SAFETY: non-NULL; writable by the caller's contract.
    unsafe { *size = n };
    Ok(())
}

/// `Serialize FMU state`: a buffer smaller than the serialized size is an
/// error.
///
/// # Safety
/// `buf` must be NULL or `size` writable bytes.
pub unsafe fn serialize<I: Saving>(
    inst: &mut I,
    func: &str,
    state: *mut c_void,
    buf: *mut u8,
    size: usize,
) -> Result<(), Logged> {
    let blob = owned_blob(inst, func, state)?;
    if size < blob.len() {
        inst.log().error(&format!(
            "{func}: buffer of {size} bytes is too small, the state needs {} bytes",
            blob.len()
        ));
        return Err(Logged);
    }
    // SAFETY: forwarded caller contract.
    let out =
        unsafe { crate::host::slice_mut(inst.log(), func, "serializedState", buf, blob.len()) }
            .ok_or(Logged)?;
    out.copy_from_slice(&blob);
    Ok(())
}

/// `Deserialize FMU state`: the bytes are checked completely (framing,
/// token, checksum, and the model's reading of them) before `*state` is
/// created or overwritten. Reads exactly `size` bytes.
///
/// # Safety
/// `buf` must be NULL or `size` readable bytes; `state` NULL or valid for
/// reads and writes.
pub unsafe fn deserialize<I: Saving>(
    inst: &mut I,
    func: &str,
    buf: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Result<(), Logged> {
    if size == 0 {
        inst.log().error(&format!("{func}: size is 0"));
        return Err(Logged);
    }
    // SAFETY: forwarded caller contract.
    let bytes = unsafe { crate::host::slice(inst.log(), func, "serializedState", buf, size) }
        .ok_or(Logged)?;
    // SAFETY: forwarded caller contract.
    unsafe {
        store(inst, func, state, |i| {
            i.check(bytes)?;
            Ok(bytes.to_vec())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MAGIC: [u8; 8] = *b"TESTSTAT";

    fn face() -> FaceState {
        FaceState {
            time: 1.5,
            terminated: false,
            last_successful_time: 1.5,
            state: 2,
            experiment: Some(Experiment {
                tolerance: Some(1e-6),
                start_time: 0.0,
                stop_time: None,
            }),
        }
    }

    fn valid(s: u8) -> bool {
        s < 4
    }

    #[test]
    fn registry_owns_only_its_live_states() {
        let mut states = FmuStates::default();
        let a = states.allocate(vec![1, 2]);
        let b = states.allocate(vec![3]);
        assert!(states.owns(a) && states.owns(b));
        assert_eq!(states.blob(a).map(|v| v.clone()), Some(vec![1, 2]));
        assert!(states.free(a));
        assert!(!states.owns(a) && !states.free(a) && states.blob(a).is_none());
        let mut other = 0u64;
        assert!(!states.owns(&mut other as *mut u64 as *mut c_void));
        assert!(!states.owns(std::ptr::null_mut()));
        states.free_all();
        assert!(!states.owns(b));
    }

    #[test]
    fn round_trip_and_rejections() {
        let face = face();
        let blob = encode(&MAGIC, &face, "{g}", |w| w.bytes(b"payload"));
        let (f, mut p) = decode(&blob, &MAGIC, "{g}", valid).unwrap();
        assert_eq!(f, face);
        assert_eq!(p.bytes().unwrap(), b"payload");
        assert!(decode(&blob, &MAGIC, "{h}", valid)
            .unwrap_err()
            .contains("GUID"));
        assert!(decode(&blob, b"OTHERSTA", "{g}", valid)
            .unwrap_err()
            .contains("magic"));
        for n in 0..blob.len() {
            assert!(
                decode(&blob[..n], &MAGIC, "{g}", valid).is_err(),
                "truncated at {n}"
            );
        }
        for i in 0..blob.len() {
            let mut c = blob.clone();
            c[i] ^= 0x40;
            assert!(
                decode(&c, &MAGIC, "{g}", valid).is_err(),
                "flipped byte {i}"
            );
        }
    }

    /// Well framed, but holding what no instance saves.
    #[test]
    fn impossible_fields_are_rejected() {
        let bad = |f: FaceState| {
            let blob = encode(&MAGIC, &f, "{g}", |w| w.bytes(b"p"));
            decode(&blob, &MAGIC, "{g}", valid)
                .err()
                .unwrap_or_default()
        };
        assert!(bad(FaceState { state: 9, ..face() }).contains("invalid FMI state"));
        for t in [f64::NAN, f64::INFINITY] {
            assert!(bad(FaceState { time: t, ..face() }).contains("non-finite time"));
            let f = FaceState {
                last_successful_time: t,
                ..face()
            };
            assert!(bad(f).contains("non-finite time"));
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
            let f = FaceState {
                experiment: Some(e),
                ..face()
            };
            assert!(bad(f).contains("invalid experiment"));
        }
    }
}
