//! The skeleton both faces' C functions run on: one FMU instance behind an
//! opaque pointer ([`Instance`]), the guard every C function runs its body
//! in ([`with_instance`]), and the checks they share (the state mask, the
//! value-reference lookup, "check every value reference, then set").
//!
//! It is generic over a [`Face`]: what differs between FMI 2.0 and FMI 3.0
//! (the status type, the state type and its masks, how a call looks a
//! variable up, what an error does to the state, the magic numbers). Each
//! face implements [`Face`] for a unit type (`fmi2::instance::Fmi2`,
//! `fmi3::instance::Fmi3`) and names `Instance<ThatFace, M>` its `Instance<M>`;
//! its C functions stay in its `ffi/` modules.

use std::ffi::{c_char, c_void};
use std::fmt::Display;

use fmu_core::guard::guarded;
use fmu_core::variables::{ScalarVariable, LOG_EVENTS};
use fmu_core::{CoSimulation, Experiment, InstanceContext, Logger};

use crate::fmu_states::{self, FaceState, FmuStates};
use crate::host::{self, StringStore};
use crate::step::{check_experiment, check_step, StepLimits};
use crate::tag::{tagged, Tag};
use crate::value_refs::VariableIndex;

/// What an FMI version's face gives the shared skeleton.
pub trait Face: Sized + 'static {
    /// The C status (`fmi2Status`, `fmi3Status`).
    type Status: Copy + PartialEq;
    /// The state of the face's state machine.
    type State: Copy + PartialEq;
    /// A set of states: where a function may be called.
    type Mask: Copy;
    /// How a call reads or writes a variable (the key of the lookup).
    type Access: Copy + PartialEq + Display;
    /// What the instantiation asked for besides the model (`()` if
    /// nothing).
    type Options;

    /// `fmiXOK`.
    const OK: Self::Status;
    /// `fmiXError`.
    const ERROR: Self::Status;
    /// `fmiXFatal`.
    const FATAL: Self::Status;
    /// The state after instantiation.
    const INSTANTIATED: Self::State;
    /// The state after `fmiXTerminate`.
    const TERMINATED: Self::State;
    /// The state after the model refused a change of mode (FMI 2.0:
    /// Error; FMI 3.0: none, [`Face::after_error`] decides).
    const MODEL_ERROR_STATE: Option<Self::State>;
    /// The state after a panic: only freeing the instance is allowed.
    const FATAL_STATE: Self::State;
    /// The state between steps, in which the communication time of an FMU
    /// state must be its model's time.
    const BETWEEN_STEPS: Self::State;
    /// The tag at offset 0 of every live instance.
    const INSTANCE_MAGIC: u64;
    /// The first bytes of a serialized FMU state of this face.
    const STATE_MAGIC: [u8; 8];

    /// Whether `state` is in `mask`.
    fn in_mask(state: Self::State, mask: Self::Mask) -> bool;
    /// The state's name in log messages.
    fn state_name(state: Self::State) -> &'static str;
    /// The state's number in a serialized FMU state.
    fn state_byte(state: Self::State) -> u8;
    /// The state numbered `byte` if an FMU state may hold it (never Fatal).
    fn saved_state(byte: u8) -> Option<Self::State>;
    /// The access call of `v`.
    fn access_of(v: &ScalarVariable) -> Self::Access;
    /// Whether `v` may be set in `state`.
    fn settable(v: &ScalarVariable, state: Self::State) -> bool;
    /// What a function's fmiXError does to the state (FMI 3.0: Terminated;
    /// FMI 2.0: nothing, the function sets the Error state itself).
    fn after_error(state: &mut Self::State);

    /// The status of a call of [`fmu_states`] (which logged any failure).
    fn status_of(r: Result<(), fmu_states::Logged>) -> Self::Status {
        match r {
            Ok(()) => Self::OK,
            Err(fmu_states::Logged) => Self::ERROR,
        }
    }
}

/// One FMU instance behind an opaque `fmi2Component` / `fmi3Instance`.
///
/// `#[repr(C)]` with the tag first, so it can be checked through a pointer
/// without knowing `F` or `M`.
#[repr(C)]
pub struct Instance<F: Face, M> {
    tag: Tag,
    /// The state-machine state.
    pub state: F::State,
    /// The model.
    pub model: M,
    /// The host logger.
    pub logger: Logger,
    /// The instance name and resource folder the model was made with.
    pub ctx: InstanceContext,
    /// The GUID (FMI 2.0) or instantiation token (FMI 3.0).
    pub token: String,
    /// The variables the value references name.
    pub variables: Vec<ScalarVariable>,
    index: VariableIndex<F::Access>,
    /// The communication time (s).
    pub time: f64,
    /// The experiment, once set up.
    pub experiment: Option<Experiment>,
    /// A step could not be completed and the simulation cannot go on.
    pub terminated: bool,
    /// End of the last completed step or part of one (s).
    pub last_successful_time: f64,
    /// Storage behind the pointers returned by `fmiXGetString`.
    pub strings: StringStore,
    /// The live FMU states allocated by this instance.
    pub fmu_states: FmuStates,
    /// What the instantiation asked for besides the model.
    pub options: F::Options,
}

impl<F: Face, M: CoSimulation> Instance<F, M> {
    /// A new instance in state [`Face::INSTANTIATED`]. `Err` if two
    /// variables share a value reference.
    pub fn new(
        model: M,
        logger: Logger,
        ctx: InstanceContext,
        token: String,
        variables: Vec<ScalarVariable>,
        options: F::Options,
    ) -> Result<Self, String> {
        let index = VariableIndex::new(&variables, F::access_of)?;
        Ok(Instance {
            tag: Tag::new(F::INSTANCE_MAGIC),
            state: F::INSTANTIATED,
            model,
            logger,
            ctx,
            token,
            variables,
            index,
            time: 0.0,
            experiment: None,
            terminated: false,
            last_successful_time: 0.0,
            strings: StringStore::default(),
            fmu_states: FmuStates::default(),
            options,
        })
    }

    /// The instance behind `c`, if `c` is non-NULL, aligned and carries the
    /// live-instance tag.
    ///
    /// # Safety
    /// `c` must be NULL or point to readable memory of at least 8 bytes;
    /// if it carries the tag it must be an instance of this `F` and `M`
    /// and not be used concurrently.
    pub unsafe fn from_ptr<'a>(c: *mut c_void) -> Option<&'a mut Self> {
        // SAFETY: forwarded caller contract; `Instance` is `#[repr(C)]`
        // with its tag first, and only instances carry INSTANCE_MAGIC.
        unsafe { tagged::<Self>(c, F::INSTANCE_MAGIC) }
    }

    /// Move the instance to the heap: the pointer the host gets.
    pub fn into_raw(self) -> *mut c_void {
        Box::into_raw(Box::new(self)) as *mut c_void
    }

    /// Check that `func` may be called now; logs and returns false if not.
    pub fn allowed(&self, func: &str, mask: F::Mask) -> bool {
        if F::in_mask(self.state, mask) {
            true
        } else {
            self.logger.error(&format!(
                "{func} called in state {}",
                F::state_name(self.state)
            ));
            false
        }
    }

    /// Log that `func` is not provided, and why; fmiXError.
    pub fn not_supported(&self, func: &str, why: &str) -> F::Status {
        self.logger
            .error(&format!("{func} is not supported: {why}"));
        F::ERROR
    }

    /// The position in `variables` of `vr` accessed as `access`; a failure
    /// is logged as `func: ...`.
    pub fn lookup_logged(&self, func: &str, vr: u32, access: F::Access) -> Option<usize> {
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

    /// Check every value reference of `vrs` (known, of the call's type,
    /// settable in the current state) before `set` passes any value of
    /// `vals` to the model; the first failure is logged as `func: ...`.
    pub fn set_checked<T: Copy>(
        &mut self,
        func: &str,
        access: F::Access,
        vrs: &[u32],
        vals: &[T],
        mut set: impl FnMut(&mut Self, u32, T) -> Result<(), String>,
    ) -> F::Status {
        for &r in vrs {
            let Some(i) = self.lookup_logged(func, r, access) else {
                return F::ERROR;
            };
            let v = &self.variables[i];
            if !F::settable(v, self.state) {
                self.logger.error(&format!(
                    "{func}: variable \"{}\" (vr {r}, causality {}, variability {}) cannot be set in state {}",
                    v.name,
                    v.causality,
                    v.variability,
                    F::state_name(self.state)
                ));
                return F::ERROR;
            }
        }
        for (&r, &x) in vrs.iter().zip(vals) {
            if let Err(e) = set(self, r, x) {
                self.logger.error(&format!("{func}: {e}"));
                return F::ERROR;
            }
        }
        F::OK
    }

    /// The start time, tolerance and stop time of a new experiment: the
    /// communication time starts there.
    pub fn start_experiment(&mut self, experiment: Experiment) {
        self.experiment = Some(experiment);
        self.time = experiment.start_time;
        self.last_successful_time = experiment.start_time;
        self.model.setup_experiment(experiment);
    }

    /// Check the experiment of `fmi2SetupExperiment` /
    /// `fmi3EnterInitializationMode` (a finite start time, a finite
    /// positive tolerance, a stop time not before the start) and start it;
    /// false, logged as `func: ...`, if it is refused.
    pub fn begin_experiment(
        &mut self,
        func: &str,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> bool {
        let exp = match check_experiment(tolerance, start_time, stop_time) {
            Ok(exp) => exp,
            Err(e) => {
                self.logger.error(&format!("{func}: {e}"));
                return false;
            }
        };
        if self.logger.debug_enabled(LOG_EVENTS) {
            self.logger.event(&format!("{func}: {exp:?}"));
        }
        self.start_experiment(exp);
        true
    }

    /// `fmiXSetDebugLogging` on this instance: the `n_categories` category
    /// names at `categories` (NULL, or none, for every category).
    ///
    /// # Safety
    /// `categories` NULL or `n_categories` pointers, each NULL or
    /// NUL-terminated.
    pub unsafe fn set_debug_logging(
        &mut self,
        func: &str,
        logging_on: bool,
        categories: *const *const c_char,
        n_categories: usize,
    ) -> F::Status {
        // SAFETY: forwarded caller contract.
        let Some(ptrs) =
            (unsafe { host::slice(&self.logger, func, "categories", categories, n_categories) })
        else {
            return F::ERROR;
        };
        let mut names = Vec::with_capacity(ptrs.len());
        for (i, &p) in ptrs.iter().enumerate() {
            // SAFETY: NULL or NUL-terminated by the caller's contract.
            match unsafe { host::string(p) } {
                Some(s) => names.push(s),
                None => {
                    self.logger
                        .error(&format!("{func}: categories[{i}] is NULL"));
                    return F::ERROR;
                }
            }
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        match self.logger.set_debug_logging(func, logging_on, &refs) {
            Ok(()) => F::OK,
            Err(e) => {
                self.logger.error(&e);
                F::ERROR
            }
        }
    }

    /// `fmiXTerminate` on this instance: the model's `terminate`, state
    /// Terminated.
    pub fn terminate(&mut self, func: &str) -> F::Status {
        self.model.terminate();
        self.state = F::TERMINATED;
        self.logger.event(&format!("{func}: state Terminated"));
        F::OK
    }

    /// `fmiXReset` on this instance: a fresh model with every start value,
    /// time 0, state Instantiated; debug-logging settings and FMU states
    /// are kept.
    pub fn reset(&mut self, func: &str) -> F::Status {
        self.model = M::instantiate(&self.ctx);
        self.state = F::INSTANTIATED;
        self.time = 0.0;
        self.last_successful_time = 0.0;
        self.terminated = false;
        self.experiment = None;
        self.strings.clear();
        self.logger.event(&format!("{func}: state Instantiated"));
        F::OK
    }

    /// Check the arguments of a step from `t` over `h` (s)
    /// ([`check_step`]; `stop_set_by` is the
    /// function that set the stop time) and log the step at debug level;
    /// false, logged as `func: ...`, if it is refused.
    pub fn step_allowed(&self, func: &str, t: f64, h: f64, stop_set_by: &str) -> bool {
        let limits = StepLimits {
            now: self.time,
            max_step: M::MAX_COMMUNICATION_STEP,
            stop_time: self.experiment.and_then(|e| e.stop_time),
            stop_set_by,
        };
        if let Err(e) = check_step(limits, t, h) {
            self.logger.error(&format!("{func}: {e}"));
            return false;
        }
        if self.logger.debug_enabled(LOG_EVENTS) {
            self.logger.event(&format!("{func}: t = {t:?}, h = {h:?}"));
        }
        true
    }

    /// A step (or part of one) ended at `time` (s): the communication time
    /// and the last successful time from then on.
    pub fn step_reached(&mut self, time: f64) {
        self.time = time;
        self.last_successful_time = time;
    }

    /// The model discarded a step at `last_successful_time` (s), saying
    /// `message`: logged (Discard), the simulation cannot go on, the
    /// instance at the time the model reached.
    pub fn step_discarded(&mut self, func: &str, last_successful_time: f64, message: &str) {
        self.logger.discard(&format!(
            "{func}: step discarded at t = {last_successful_time:?}: {message}"
        ));
        self.terminated = true;
        self.step_reached(last_successful_time);
    }

    /// `fmiXSetFMUState` on this instance: the state behind `state`
    /// restored (checked completely first: on error nothing changes), and
    /// the state-machine state it holds logged.
    pub fn restore_fmu_state(&mut self, func: &str, state: *mut c_void) -> F::Status {
        let r = fmu_states::set(self, func, state);
        if r.is_ok() {
            self.logger.event(&format!(
                "{func}: restored, state {}",
                F::state_name(self.state)
            ));
        }
        F::status_of(r)
    }

    /// The model's answer `result` to `func`'s change of mode: Ok is state
    /// `next`, logged as `func: state <name>`; Err is logged as `func: ...`,
    /// state [`Face::MODEL_ERROR_STATE`] (if any) and fmiXError.
    pub fn mode_changed(
        &mut self,
        func: &str,
        result: Result<(), String>,
        next: F::State,
    ) -> F::Status {
        match result {
            Ok(()) => {
                self.state = next;
                self.logger
                    .event(&format!("{func}: state {}", F::state_name(next)));
                F::OK
            }
            Err(e) => {
                self.logger.error(&format!("{func}: {e}"));
                if let Some(s) = F::MODEL_ERROR_STATE {
                    self.state = s;
                }
                F::ERROR
            }
        }
    }

    /// The face's part of an FMU state.
    pub fn face_state(&self) -> FaceState {
        FaceState {
            time: self.time,
            terminated: self.terminated,
            last_successful_time: self.last_successful_time,
            state: F::state_byte(self.state),
            experiment: self.experiment,
        }
    }

    /// The complete serialized state of this instance.
    pub fn snapshot(&self) -> Vec<u8> {
        fmu_states::encode(&F::STATE_MAGIC, &self.face_state(), &self.token, |w| {
            self.model.save_state(w)
        })
    }

    /// Validate `blob` and build the model it describes, without touching
    /// this instance.
    pub fn restore_candidate(&self, blob: &[u8]) -> Result<(FaceState, M), String> {
        let saved = |s: u8| F::saved_state(s).is_some();
        let (face, mut r) = fmu_states::decode(blob, &F::STATE_MAGIC, &self.token, saved)?;
        let mut model = M::instantiate(&self.ctx);
        model
            .load_state(&mut r)
            .and_then(|()| r.finish())
            .map_err(|e| format!("the model rejected the FMU state: {e}"))?;
        // Between steps the face's time is the model's (fuzz/state_bytes,
        // finding 6: a forged time made the next step integrate from the
        // model's time to the forged one).
        let between_steps = face.state == F::state_byte(F::BETWEEN_STEPS);
        if let Some(t) = model.time().filter(|_| between_steps) {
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

impl<F: Face, M: CoSimulation> fmu_states::Saving for Instance<F, M> {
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
        let Some(state) = F::saved_state(face.state) else {
            // Unreachable: `restore_candidate` accepts only saved states.
            return Err(format!("FMU state holds state {}", face.state));
        };
        self.model = model;
        self.time = face.time;
        self.terminated = face.terminated;
        self.last_successful_time = face.last_successful_time;
        self.state = state;
        self.experiment = face.experiment;
        Ok(())
    }
}

/// Run `body` on the instance behind `c` if it is valid and `func` is
/// allowed in its state. An invalid pointer is fmiXError; an fmiXError
/// (including a call in the wrong state) goes through
/// [`Face::after_error`]; a panic becomes fmiXFatal and state Fatal, with
/// a message, and never unwinds into the host.
///
/// # Safety
/// `c` must be NULL or a pointer to at least 8 readable bytes.
pub unsafe fn with_instance<F: Face, M: CoSimulation>(
    c: *mut c_void,
    func: &str,
    mask: F::Mask,
    body: impl FnOnce(&mut Instance<F, M>) -> F::Status,
) -> F::Status {
    // SAFETY: forwarded caller contract.
    let Some(inst) = (unsafe { Instance::<F, M>::from_ptr(c) }) else {
        return F::ERROR;
    };
    let result = guarded(|| {
        if !inst.allowed(func, mask) {
            return F::ERROR;
        }
        body(&mut *inst)
    });
    match result {
        Ok(s) => {
            if s == F::ERROR {
                F::after_error(&mut inst.state);
            }
            s
        }
        Err(panic) => {
            inst.state = F::FATAL_STATE;
            let msg = format!("{func}: internal error (panic): {panic}");
            // Logging must not unwind into the host either.
            let _ = guarded(|| inst.logger.fatal(&msg));
            F::FATAL
        }
    }
}

/// The state of the instance behind `c` (`None` for an invalid pointer).
/// A diagnostic for Rust-side tests; not an FMI function.
///
/// # Safety
/// As [`with_instance`].
pub unsafe fn state_of<F: Face, M: CoSimulation>(c: *mut c_void) -> Option<F::State> {
    // SAFETY: forwarded caller contract.
    unsafe { Instance::<F, M>::from_ptr(c) }.map(|i| i.state)
}

/// `fmiXFreeInstance`: frees the instance behind `c` and every FMU state it
/// still owns, logging `func`. Accepted in every state; an invalid pointer
/// is ignored, and a panic is caught.
///
/// # Safety
/// As [`with_instance`]; `c` is not used after.
pub unsafe fn free<F: Face, M: CoSimulation>(c: *mut c_void, func: &str) {
    // SAFETY: forwarded caller contract.
    let Some(inst) = (unsafe { Instance::<F, M>::from_ptr(c) }) else {
        return;
    };
    let _ = guarded(|| {
        inst.logger.event(func);
        inst.fmu_states.free_all();
        inst.tag.clear();
        // SAFETY: `c` was created by `Instance::into_raw` (the tag proved
        // it is an instance of this `F` and `M`).
        drop(unsafe { Box::from_raw(c as *mut Instance<F, M>) });
    });
}

/// What an instantiation is checked against and serves: the expected GUID
/// (FMI 2.0) or instantiation token (FMI 3.0), and the variables.
pub struct Interface {
    /// The expected GUID or instantiation token.
    pub expected: String,
    /// The variables, in the face's view.
    pub variables: Vec<fmu_core::variables::ScalarVariable>,
    /// The resource folder, when the interface had it read already.
    pub resource_dir: Option<Option<std::path::PathBuf>>,
}

/// The interface of an instance named `name`: the build's own (`own`:
/// its expected GUID or token and variables), or, where the model's comes
/// from its resources ([`CoSimulation::INTERFACE_FROM_RESOURCES`]), the
/// one it reads from `resources()`, hashed and viewed for the face by
/// `view`. An `Err` is the model's message on its resources.
pub fn interface<M: CoSimulation>(
    name: &str,
    resources: impl FnOnce() -> Option<std::path::PathBuf>,
    own: impl FnOnce() -> (String, Vec<fmu_core::variables::ScalarVariable>),
    view: impl FnOnce(
        &fmu_core::variables::ModelInfo,
    ) -> (String, Vec<fmu_core::variables::ScalarVariable>),
) -> Result<Interface, String> {
    if !M::INTERFACE_FROM_RESOURCES {
        let (expected, variables) = own();
        return Ok(Interface {
            expected,
            variables,
            resource_dir: None,
        });
    }
    let ctx = InstanceContext {
        instance_name: name.to_owned(),
        resource_dir: resources(),
    };
    let (expected, variables) = view(&M::instance_model_info(&ctx)?);
    Ok(Interface {
        expected,
        variables,
        resource_dir: Some(ctx.resource_dir),
    })
}
