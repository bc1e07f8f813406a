//! Random FMI 2.0 call sequences with random arguments, through the C
//! functions Tether.fmu exports, as a (careless) host would make them.
//!
//! Checked: no panic escapes (libfuzzer-sys aborts on any panic, even one
//! the FMU would catch and turn into fmi2Fatal), no crash, no hang (run
//! with -timeout), no leak (ASan's leak check at exit), every non-OK status
//! comes with a message, outputs read with fmi2OK are finite, and a state
//! serialized, deserialized and serialized again gives the same bytes.
//!
//! The harness never does what the C standard makes undefined for a host:
//! every pointer it passes is NULL or valid, a freed instance or FMU state
//! is never passed again, and it frees everything it instantiated.
//!
//! Clamped, to keep one input at milliseconds (fuzzing throughput):
//! - `fmi2DoStep` step sizes: finite positive ones are clamped to at most
//!   `MAX_STEP` (s); NaN, infinite, zero and negative ones are passed as
//!   they are, since rejecting them is instant.
//! - `tether.segments`: values above `MAX_SEGMENTS` are clamped (the model
//!   accepts 100 000; a run at that size costs about a second per step, and
//!   stiff corners of the parameter space cost minutes per step at 64
//!   segments, see fuzz_targets/parameters.rs).
//! - at most `MAX_OPS` calls per input, `MAX_STEPS` doSteps per input.

#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use std::ffi::{c_int, CString};
use tether_fmu_fuzz::*;

const MAX_STEP: f64 = 1.0;
const MAX_SEGMENTS: i32 = 16;
const MAX_OPS: usize = 48;
const MAX_STEPS: usize = 12;
const SLOTS: usize = 3;

/// A value reference: of a parameter, an input, an output (by index into
/// its group) or any number.
#[derive(Arbitrary, Debug, Clone, Copy)]
enum Vr {
    Param(u8),
    Input(u8),
    Output(u8),
    Raw(u32),
}

impl Vr {
    fn get(self) -> u32 {
        let vars = variables();
        let pick = |f: &dyn Fn(&Var) -> bool, i: u8| {
            let v: Vec<u32> = vars.iter().filter(|v| f(v)).map(|v| v.vr).collect();
            v[usize::from(i) % v.len()]
        };
        match self {
            Vr::Param(i) => param_vr(usize::from(i) % PARAMETERS.len()),
            Vr::Input(i) => pick(&|v| v.input, i),
            Vr::Output(i) => pick(&|v| v.output, i),
            Vr::Raw(x) => x,
        }
    }
}

/// `currentCommunicationPoint` as the host passes it.
#[derive(Arbitrary, Debug, Clone, Copy)]
enum TimeArg {
    /// The time the harness believes is current.
    Current,
    /// Current plus a small offset (inside or outside the FMU's tolerance).
    Offset(i8),
    Any(Real),
}

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Cat {
    Events,
    Solver,
    StatusError,
    StatusWarning,
    Unknown,
}

#[derive(Arbitrary, Debug)]
enum Op {
    Instantiate(bool),
    FreeInstance(bool),
    Setup {
        tol_defined: bool,
        tol: Real,
        start: Real,
        stop_defined: bool,
        stop: Real,
    },
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    SetReal(Vec<(Vr, Real)>),
    SetInteger(Vec<(Vr, i32)>),
    SetBoolean(Vec<(Vr, i32)>),
    SetString(Vec<(Vr, Option<String>)>),
    GetReal(Vec<Vr>),
    GetInteger(Vec<Vr>),
    GetBoolean(Vec<Vr>),
    GetString(Vec<Vr>),
    /// Set and get with a NULL array while n > 0.
    NullArrays {
        which: u8,
        n: u8,
    },
    DoStep {
        t: TimeArg,
        h: Real,
        no_prior: bool,
    },
    GetState(u8),
    SetState(u8),
    FreeState(u8),
    Serialize(u8),
    /// Deserialize bytes slot `from` into state slot `to`, perhaps with one
    /// byte changed (and the checksum then fixed or not).
    Deserialize {
        from: u8,
        to: u8,
        flip: Option<(u16, u8, bool)>,
    },
    /// Serialize into a buffer `short` bytes too small.
    SerializeShort(u8, u8),
    DebugLogging(bool, Vec<Cat>),
    Status(u8, c_int),
    Unsupported(u8),
    /// Switch the instance the next calls go to.
    Use(bool),
}

#[derive(Arbitrary, Debug)]
struct Input {
    logging_on: bool,
    no_logger: bool,
    ops: Vec<Op>,
}

/// One host-side instance and what the harness knows of it.
struct Inst {
    c: fmi2Component,
    states: [fmi2FMUstate; SLOTS],
    /// Time the harness believes the FMU is at.
    time: f64,
    /// Status categories disabled: errors may legitimately be silent.
    muted: bool,
}

struct Host<'a> {
    sink: &'a Sink,
    cbs: fmi2CallbackFunctions,
    logging_on: bool,
    has_logger: bool,
    insts: [Option<Inst>; 2],
    cur: usize,
    bytes: Vec<Vec<u8>>,
    steps: usize,
}

impl Host<'_> {
    fn expect(&self, i: &Inst) -> bool {
        self.has_logger && !i.muted
    }

    /// Run `f` on the current instance and check its status's message.
    fn call(&mut self, func: &str, f: impl FnOnce(&mut Inst) -> Status) -> Option<Status> {
        let cur = self.cur;
        let sink = self.sink;
        let has_logger = self.has_logger;
        let inst = self.insts[cur].as_mut()?;
        let mark = sink.len();
        let s = f(inst);
        check_message(sink, mark, func, s, has_logger && !inst.muted);
        Some(s)
    }

    fn free(&mut self, k: usize) {
        if let Some(i) = self.insts[k].take() {
            // fmi2FreeInstance frees its FMU states too; free some of them
            // one by one first, as a tidy host would.
            let mut states = i.states;
            for s in states.iter_mut().take(1) {
                if !s.is_null() {
                    unsafe { fmi2FreeFMUstate(i.c, s) };
                }
            }
            unsafe { fmi2FreeInstance(i.c) };
        }
    }

    fn run(&mut self, op: Op) {
        match op {
            Op::Instantiate(k) => {
                let k = usize::from(k);
                self.free(k);
                let name = CString::new(format!("fuzz{k}")).unwrap();
                let c = unsafe { instantiate(&name, &self.cbs, self.logging_on) };
                assert!(
                    !c.is_null(),
                    "fmi2Instantiate with the right GUID returned NULL"
                );
                self.insts[k] = Some(Inst {
                    c,
                    states: [std::ptr::null_mut(); SLOTS],
                    time: 0.0,
                    muted: false,
                });
                self.cur = k;
            }
            Op::FreeInstance(k) => self.free(usize::from(k)),
            Op::Use(k) => self.cur = usize::from(k),
            Op::Setup {
                tol_defined,
                tol,
                start,
                stop_defined,
                stop,
            } => {
                let start = start.get();
                self.call("fmi2SetupExperiment", |i| {
                    let s = unsafe {
                        fmi2SetupExperiment(
                            i.c,
                            tol_defined.into(),
                            tol.get(),
                            start,
                            stop_defined.into(),
                            stop.get(),
                        )
                    };
                    if s == Status::Ok {
                        i.time = start;
                    }
                    s
                });
            }
            Op::EnterInit => {
                self.call("fmi2EnterInitializationMode", |i| unsafe {
                    fmi2EnterInitializationMode(i.c)
                });
            }
            Op::ExitInit => {
                self.call("fmi2ExitInitializationMode", |i| unsafe {
                    fmi2ExitInitializationMode(i.c)
                });
            }
            Op::Terminate => {
                self.call("fmi2Terminate", |i| unsafe { fmi2Terminate(i.c) });
            }
            Op::Reset => {
                self.call("fmi2Reset", |i| {
                    let s = unsafe { fmi2Reset(i.c) };
                    if s == Status::Ok {
                        i.time = 0.0;
                    }
                    s
                });
            }
            Op::SetReal(v) => {
                let (vrs, vals): (Vec<u32>, Vec<f64>) =
                    v.iter().take(8).map(|(r, x)| (r.get(), x.get())).unzip();
                self.call("fmi2SetReal", |i| unsafe {
                    fmi2SetReal(i.c, vrs.as_ptr(), vrs.len(), vals.as_ptr())
                });
            }
            Op::SetInteger(v) => {
                let segments = PARAMETERS
                    .iter()
                    .position(|p| p.name == "tether.segments")
                    .map(param_vr);
                let (vrs, vals): (Vec<u32>, Vec<i32>) = v
                    .iter()
                    .take(8)
                    .map(|(r, x)| {
                        let vr = r.get();
                        let x = if Some(vr) == segments {
                            (*x).min(MAX_SEGMENTS)
                        } else {
                            *x
                        };
                        (vr, x)
                    })
                    .unzip();
                self.call("fmi2SetInteger", |i| unsafe {
                    fmi2SetInteger(i.c, vrs.as_ptr(), vrs.len(), vals.as_ptr())
                });
            }
            Op::SetBoolean(v) => {
                let (vrs, vals): (Vec<u32>, Vec<i32>) =
                    v.iter().take(8).map(|(r, x)| (r.get(), *x)).unzip();
                self.call("fmi2SetBoolean", |i| unsafe {
                    fmi2SetBoolean(i.c, vrs.as_ptr(), vrs.len(), vals.as_ptr())
                });
            }
            Op::SetString(v) => {
                let owned: Vec<(u32, Option<CString>)> = v
                    .iter()
                    .take(4)
                    .map(|(r, s)| {
                        (
                            r.get(),
                            s.as_ref()
                                .map(|s| CString::new(s.replace('\0', "")).unwrap()),
                        )
                    })
                    .collect();
                let vrs: Vec<u32> = owned.iter().map(|o| o.0).collect();
                let ptrs: Vec<fmi2String> = owned
                    .iter()
                    .map(|o| o.1.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()))
                    .collect();
                self.call("fmi2SetString", |i| unsafe {
                    fmi2SetString(i.c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr())
                });
            }
            Op::GetReal(v) => {
                let vrs: Vec<u32> = v.iter().take(16).map(|r| r.get()).collect();
                let mut out = vec![0.0; vrs.len()];
                let s = self.call("fmi2GetReal", |i| unsafe {
                    fmi2GetReal(i.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                });
                if s == Some(Status::Ok) {
                    let vars = variables();
                    for (vr, x) in vrs.iter().zip(&out) {
                        let var = vars.iter().find(|v| v.vr == *vr);
                        if var.is_some_and(|v| v.output) {
                            assert!(
                                x.is_finite(),
                                "output {:?} = {x} after fmi2OK",
                                var.map(|v| &v.name)
                            );
                        }
                    }
                }
            }
            Op::GetInteger(v) => {
                let vrs: Vec<u32> = v.iter().take(16).map(|r| r.get()).collect();
                let mut out = vec![0; vrs.len()];
                self.call("fmi2GetInteger", |i| unsafe {
                    fmi2GetInteger(i.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                });
            }
            Op::GetBoolean(v) => {
                let vrs: Vec<u32> = v.iter().take(16).map(|r| r.get()).collect();
                let mut out = vec![7; vrs.len()];
                let s = self.call("fmi2GetBoolean", |i| unsafe {
                    fmi2GetBoolean(i.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                });
                if s == Some(Status::Ok) {
                    assert!(out.iter().all(|&b| b == 0 || b == 1), "booleans {out:?}");
                }
            }
            Op::GetString(v) => {
                let vrs: Vec<u32> = v.iter().take(8).map(|r| r.get()).collect();
                let mut out = vec![std::ptr::null(); vrs.len()];
                let s = self.call("fmi2GetString", |i| unsafe {
                    fmi2GetString(i.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                });
                if s == Some(Status::Ok) {
                    for p in out {
                        assert!(!p.is_null());
                        let _ = unsafe { std::ffi::CStr::from_ptr(p) }.to_bytes().len();
                    }
                }
            }
            Op::NullArrays { which, n } => {
                let n = usize::from(n % 4) + 1;
                let vr = [1u32; 4];
                self.call("NULL arrays", |i| unsafe {
                    match which % 6 {
                        0 => fmi2GetReal(i.c, std::ptr::null(), n, std::ptr::null_mut()),
                        1 => fmi2GetReal(i.c, vr.as_ptr(), n, std::ptr::null_mut()),
                        2 => fmi2SetReal(i.c, vr.as_ptr(), n, std::ptr::null()),
                        3 => fmi2SetInteger(i.c, std::ptr::null(), n, std::ptr::null()),
                        4 => fmi2GetFMUstate(i.c, std::ptr::null_mut()),
                        _ => fmi2SetDebugLogging(i.c, 1, n, std::ptr::null()),
                    }
                });
            }
            Op::DoStep { t, h, no_prior } => {
                if self.steps >= MAX_STEPS {
                    return;
                }
                self.steps += 1;
                let mut h = h.get();
                if h.is_finite() && h > MAX_STEP {
                    h = MAX_STEP;
                }
                self.call("fmi2DoStep", |i| {
                    let tc = match t {
                        TimeArg::Current => i.time,
                        TimeArg::Offset(k) => i.time + f64::from(k) * 1e-10 * i.time.abs().max(1.0),
                        TimeArg::Any(x) => x.get(),
                    };
                    let s = unsafe { fmi2DoStep(i.c, tc, h, no_prior.into()) };
                    match s {
                        Status::Ok => i.time = tc + h,
                        Status::Discard => {
                            let mut t = f64::NAN;
                            let r = unsafe {
                                fmi2GetRealStatus(i.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t)
                            };
                            assert_eq!(r, Status::Ok, "LastSuccessfulTime after a Discard");
                            i.time = t;
                        }
                        _ => {}
                    }
                    s
                });
            }
            Op::GetState(k) => {
                let k = usize::from(k) % SLOTS;
                self.call("fmi2GetFMUstate", |i| unsafe {
                    fmi2GetFMUstate(i.c, &mut i.states[k])
                });
            }
            Op::SetState(k) => {
                let k = usize::from(k) % SLOTS;
                let other = self.insts[1 - self.cur].as_ref().map(|o| o.states[k]);
                let s = self.call("fmi2SetFMUstate", |i| {
                    // Sometimes hand over the other instance's state: it
                    // must be refused, not dereferenced.
                    let st = match other {
                        Some(o) if i.states[k].is_null() => o,
                        _ => i.states[k],
                    };
                    unsafe { fmi2SetFMUstate(i.c, st) }
                });
                if s == Some(Status::Ok) {
                    self.resync_time();
                }
            }
            Op::FreeState(k) => {
                let k = usize::from(k) % SLOTS;
                self.call("fmi2FreeFMUstate", |i| unsafe {
                    fmi2FreeFMUstate(i.c, &mut i.states[k])
                });
            }
            Op::Serialize(k) => {
                let k = usize::from(k) % SLOTS;
                let cur = self.cur;
                let Some(i) = self.insts[cur].as_ref() else {
                    return;
                };
                if i.states[k].is_null() {
                    return;
                }
                let mark = self.sink.len();
                let blob = unsafe { serialize(i.c, i.states[k]) };
                if blob.is_none() {
                    check_message(
                        self.sink,
                        mark,
                        "fmi2SerializeFMUstate",
                        Status::Error,
                        self.expect(i),
                    );
                }
                if let Some(b) = blob {
                    // Round trip: deserialize into a new state, serialize
                    // again, compare, free.
                    let mut st: fmi2FMUstate = std::ptr::null_mut();
                    let mark = self.sink.len();
                    let s = unsafe {
                        fmi2DeSerializeFMUstate(
                            i.c,
                            b.as_ptr() as *const fmi2Byte,
                            b.len(),
                            &mut st,
                        )
                    };
                    check_message(
                        self.sink,
                        mark,
                        "fmi2DeSerializeFMUstate",
                        s,
                        self.expect(i),
                    );
                    assert_eq!(s, Status::Ok, "a state the FMU serialized is refused");
                    let again = unsafe { serialize(i.c, st) };
                    assert_eq!(again.as_ref(), Some(&b), "serialize(deserialize(x)) != x");
                    unsafe { fmi2FreeFMUstate(i.c, &mut st) };
                    assert!(st.is_null());
                    if self.bytes.len() >= 4 {
                        self.bytes.remove(0);
                    }
                    self.bytes.push(b);
                }
            }
            Op::SerializeShort(k, short) => {
                let k = usize::from(k) % SLOTS;
                self.call("fmi2SerializeFMUstate(short)", |i| {
                    let mut size = 0;
                    let s = unsafe { fmi2SerializedFMUstateSize(i.c, i.states[k], &mut size) };
                    if s != Status::Ok {
                        return s;
                    }
                    let n = size.saturating_sub(usize::from(short).max(1));
                    let mut buf = vec![0u8; n];
                    let s = unsafe {
                        fmi2SerializeFMUstate(
                            i.c,
                            i.states[k],
                            buf.as_mut_ptr() as *mut fmi2Byte,
                            n,
                        )
                    };
                    assert_ne!(s, Status::Ok, "serialized into a buffer that is too small");
                    s
                });
            }
            Op::Deserialize { from, to, flip } => {
                if self.bytes.is_empty() {
                    return;
                }
                let mut b = self.bytes[usize::from(from) % self.bytes.len()].clone();
                if let Some((pos, x, fix)) = flip {
                    let p = usize::from(pos) % b.len();
                    b[p] ^= x.max(1);
                    if fix {
                        fix_checksum(&mut b);
                    }
                }
                let k = usize::from(to) % SLOTS;
                self.call("fmi2DeSerializeFMUstate", |i| unsafe {
                    fmi2DeSerializeFMUstate(
                        i.c,
                        b.as_ptr() as *const fmi2Byte,
                        b.len(),
                        &mut i.states[k],
                    )
                });
            }
            Op::DebugLogging(on, cats) => {
                let names: Vec<&std::ffi::CStr> = cats
                    .iter()
                    .take(4)
                    .map(|c| match c {
                        Cat::Events => c"logEvents",
                        Cat::Solver => c"logSolver",
                        Cat::StatusError => c"logStatusError",
                        Cat::StatusWarning => c"logStatusWarning",
                        Cat::Unknown => c"logNoSuchCategory",
                    })
                    .collect();
                let ptrs: Vec<fmi2String> = names.iter().map(|c| c.as_ptr()).collect();
                let mutes = !on
                    && cats
                        .iter()
                        .take(4)
                        .any(|c| matches!(c, Cat::StatusError | Cat::StatusWarning));
                let s = self.call("fmi2SetDebugLogging", |i| unsafe {
                    fmi2SetDebugLogging(i.c, on.into(), ptrs.len(), ptrs.as_ptr())
                });
                if s == Some(Status::Ok) && mutes {
                    if let Some(i) = self.insts[self.cur].as_mut() {
                        i.muted = true;
                    }
                }
            }
            Op::Status(which, kind) => {
                self.call("fmi2Get*Status", |i| unsafe {
                    match which % 5 {
                        0 => {
                            let mut v = 0;
                            fmi2GetStatus(i.c, kind, &mut v)
                        }
                        1 => {
                            let mut v = 0.0;
                            fmi2GetRealStatus(i.c, kind, &mut v)
                        }
                        2 => {
                            let mut v = 0;
                            fmi2GetIntegerStatus(i.c, kind, &mut v)
                        }
                        3 => {
                            let mut v = 0;
                            let s = fmi2GetBooleanStatus(i.c, kind, &mut v);
                            if s == Status::Ok {
                                assert!(v == 0 || v == 1);
                            }
                            s
                        }
                        _ => {
                            let mut v = std::ptr::null();
                            fmi2GetStringStatus(i.c, kind, &mut v)
                        }
                    }
                });
            }
            Op::Unsupported(which) => {
                let vr = [200u32];
                let mut out = [0.0f64];
                let order = [1];
                self.call("unsupported", |i| unsafe {
                    match which % 4 {
                        0 => fmi2GetDirectionalDerivative(
                            i.c,
                            vr.as_ptr(),
                            1,
                            vr.as_ptr(),
                            1,
                            out.as_ptr(),
                            out.as_mut_ptr(),
                        ),
                        1 => fmi2SetRealInputDerivatives(
                            i.c,
                            vr.as_ptr(),
                            1,
                            order.as_ptr(),
                            out.as_ptr(),
                        ),
                        2 => fmi2GetRealOutputDerivatives(
                            i.c,
                            vr.as_ptr(),
                            1,
                            order.as_ptr(),
                            out.as_mut_ptr(),
                        ),
                        _ => fmi2CancelStep(i.c),
                    }
                });
            }
        }
    }

    /// After fmi2SetFMUstate: the FMU's time is the state's; read it back
    /// where the status functions allow it, else from the state bytes.
    fn resync_time(&mut self) {
        let cur = self.cur;
        if let Some(i) = self.insts[cur].as_mut() {
            let mut t = f64::NAN;
            if unsafe { fmi2GetRealStatus(i.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) } == Status::Ok {
                i.time = t;
            } else {
                // Take a state of the current point and read its time
                // field (the first field of the payload).
                let mut st: fmi2FMUstate = std::ptr::null_mut();
                if unsafe { fmi2GetFMUstate(i.c, &mut st) } == Status::Ok {
                    if let Some(t) = unsafe { serialize(i.c, st) }
                        .as_deref()
                        .and_then(state_time)
                    {
                        i.time = t;
                    }
                    unsafe { fmi2FreeFMUstate(i.c, &mut st) };
                }
            }
        }
    }
}

fuzz_target!(|input: Input| {
    let sink = Sink::default();
    let has_logger = !input.no_logger;
    let cbs = callbacks(&sink, has_logger);
    let mut host = Host {
        sink: &sink,
        cbs,
        logging_on: input.logging_on,
        has_logger,
        insts: [None, None],
        cur: 0,
        bytes: Vec::new(),
        steps: 0,
    };
    // Every sequence starts with one instance, as a host's does.
    host.run(Op::Instantiate(false));
    for op in input.ops.into_iter().take(MAX_OPS) {
        host.run(op);
        if sink.len() > 2000 {
            sink.clear();
        }
    }
    host.free(0);
    host.free(1);
});
