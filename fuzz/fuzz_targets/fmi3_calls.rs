//! Random FMI 3.0 call sequences with random arguments, through the C
//! functions Tether-fmi3.fmu exports, as a careless host would make them.
//!
//! Checked: no panic escapes, no crash, no hang, no leak; every status
//! other than fmi3OK comes with an error-level message; outputs (scalars
//! and the arrays, at the length the structural parameters give) read with
//! fmi3OK are finite; after fmi3Error the instance is Terminated, so the
//! next fmi3DoStep fails until fmi3Reset or fmi3SetFMUState; an fmi3DoStep
//! with fmi3OK reports a `lastSuccessfulTime` at the end of the step or,
//! with `earlyReturn`, inside it; and a state serialized, deserialized and
//! serialized again gives the same bytes.
//!
//! The harness never does what C makes undefined for a host: every pointer
//! is NULL or valid, freed instances and FMU states are not passed again.
//! Clamped as in `fmi_calls`: step sizes to at most `MAX_STEP` s,
//! `tether.segments` to `MAX_SEGMENTS`, `profile.points` to
//! `MAX_POINTS`, `MAX_OPS` calls and `MAX_STEPS` steps per input.

#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use std::ffi::CString;
use tether_fmu_fuzz::fmi3::*;
use tether_fmu_fuzz::{param_vr, variables, Real, Sink, PARAMETERS};

const MAX_STEP: f64 = 1.0;
const MAX_SEGMENTS: i32 = 16;
const MAX_POINTS: u64 = 64;
const MAX_OPS: usize = 48;
const MAX_STEPS: usize = 12;
const SLOTS: usize = 3;
/// `profile.points`, `modes.count` (structural parameters, UInt64).
const STRUCTURAL: [u32; 2] = [77, 78];
/// `tension.profile` (Float64[profile.points]) and `modes.kind`
/// (Int32[modes.count]).
const PROFILE: u32 = 334;

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Vr {
    Param(u8),
    Output(u8),
    Profile,
    Raw(u32),
}

impl Vr {
    fn get(self) -> u32 {
        match self {
            Vr::Param(i) => param_vr(usize::from(i) % PARAMETERS.len()),
            Vr::Output(i) => {
                let outs: Vec<u32> = variables()
                    .iter()
                    .filter(|v| v.output)
                    .map(|v| v.vr)
                    .collect();
                outs[usize::from(i) % outs.len()]
            }
            Vr::Profile => PROFILE,
            Vr::Raw(x) => x,
        }
    }
}

#[derive(Arbitrary, Debug)]
enum Op {
    Instantiate {
        early_return: bool,
    },
    Reinstantiate,
    EnterConfiguration,
    ExitConfiguration,
    SetStructural(bool, u64),
    EnterInit {
        start: Real,
        stop: Option<Real>,
        tol: Option<Real>,
    },
    ExitInit,
    Terminate,
    Reset,
    SetFloat64(Vec<(Vr, Real)>),
    SetInt32(Vec<(Vr, i32)>),
    SetInt64(Vec<(Vr, i64)>),
    SetBoolean(Vec<(Vr, u8)>),
    /// Read `vrs` with `nValues` = their element count plus `delta`.
    GetFloat64 {
        vrs: Vec<Vr>,
        delta: i8,
    },
    GetInt32(Vec<Vr>),
    GetBoolean(Vec<Vr>),
    DoStep {
        offset: Option<Real>,
        h: Real,
    },
    GetState(u8),
    SetState(u8),
    FreeState(u8),
    Serialize(u8),
    Deserialize {
        from: u8,
        to: u8,
        flip: Option<(u16, u8)>,
    },
    Refused(u8),
    DebugLogging(bool),
}

#[derive(Arbitrary, Debug)]
struct Input {
    logging_on: bool,
    no_logger: bool,
    ops: Vec<Op>,
}

struct Host<'a> {
    sink: &'a Sink,
    has_logger: bool,
    logging_on: bool,
    c: fmi3Instance,
    states: [fmi3FMUState; SLOTS],
    bytes: Vec<Vec<u8>>,
    /// The time the harness believes is current (s).
    time: f64,
    /// After an fmi3Error: Terminated until Reset or SetFMUState.
    terminated: bool,
    /// Error messages switched off (fmi3SetDebugLogging): errors may be
    /// silent.
    muted: bool,
    steps: usize,
}

impl Host<'_> {
    fn instantiate(&mut self, early_return: bool) {
        self.free();
        let name = CString::new("fuzz3").expect("no NUL");
        let log: LogMessage = if self.has_logger { Some(record3) } else { None };
        // SAFETY: valid strings, the sink outlives the instance.
        self.c = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token().as_ptr(),
                std::ptr::null(),
                0,
                u8::from(self.logging_on),
                0,
                u8::from(early_return),
                std::ptr::null(),
                0,
                self.sink as *const Sink as *mut std::ffi::c_void,
                log,
                std::ptr::null(),
            )
        };
        assert!(
            !self.c.is_null(),
            "instantiation with the right token failed"
        );
        self.time = 0.0;
        self.terminated = false;
    }

    fn free(&mut self) {
        if !self.c.is_null() {
            // SAFETY: a live instance and its live states.
            unsafe {
                if !self.states[0].is_null() {
                    fmi3FreeFMUState(self.c, &mut self.states[0]);
                }
                fmi3FreeInstance(self.c);
            }
        }
        self.c = std::ptr::null_mut();
        self.states = [std::ptr::null_mut(); SLOTS];
    }

    /// Run `f` and check the status rules.
    fn call(&mut self, func: &str, f: impl FnOnce(&mut Self) -> Status3) -> Status3 {
        let mark = self.sink.len();
        let s = f(self);
        if s != Status3::Ok && self.has_logger && !self.muted {
            // A message of at least the returned status.
            let msgs = self.sink.since(mark);
            assert!(
                msgs.iter().any(|m| m.status >= s as i32),
                "{func} returned {s:?} without a message of that status: {msgs:?}"
            );
        }
        if s == Status3::Error {
            self.terminated = true;
        }
        s
    }

    fn count(&self, vrs: &[u32]) -> usize {
        vrs.iter()
            .map(|&vr| if vr == PROFILE { self.structural(0) } else { 1 })
            .sum()
    }

    fn structural(&self, k: usize) -> usize {
        let mut n = 0u64;
        // SAFETY: one value reference, one value.
        let s = unsafe { fmi3GetUInt64(self.c, &STRUCTURAL[k], 1, &mut n, 1) };
        if s == Status3::Ok {
            usize::try_from(n).unwrap_or(0)
        } else {
            11
        }
    }

    fn run(&mut self, op: Op) {
        let c = self.c;
        match op {
            Op::Instantiate { early_return } => self.instantiate(early_return),
            Op::Reinstantiate => self.instantiate(false),
            Op::EnterConfiguration => {
                self.call("fmi3EnterConfigurationMode", |_| unsafe {
                    fmi3EnterConfigurationMode(c)
                });
            }
            Op::ExitConfiguration => {
                self.call("fmi3ExitConfigurationMode", |_| unsafe {
                    fmi3ExitConfigurationMode(c)
                });
            }
            Op::SetStructural(which, n) => {
                let vr = STRUCTURAL[usize::from(which)];
                let n = if vr == STRUCTURAL[0] {
                    n.min(MAX_POINTS)
                } else {
                    n
                };
                self.call("fmi3SetUInt64", |_| unsafe {
                    fmi3SetUInt64(c, &vr, 1, &n, 1)
                });
            }
            Op::EnterInit { start, stop, tol } => {
                let start = start.get();
                let s = self.call("fmi3EnterInitializationMode", |_| unsafe {
                    fmi3EnterInitializationMode(
                        c,
                        u8::from(tol.is_some()),
                        tol.map_or(0.0, Real::get),
                        start,
                        u8::from(stop.is_some()),
                        stop.map_or(0.0, Real::get),
                    )
                });
                if s == Status3::Ok {
                    self.time = start;
                }
            }
            Op::ExitInit => {
                self.call("fmi3ExitInitializationMode", |_| unsafe {
                    fmi3ExitInitializationMode(c)
                });
            }
            Op::Terminate => {
                self.call("fmi3Terminate", |_| unsafe { fmi3Terminate(c) });
            }
            Op::Reset => {
                if self.call("fmi3Reset", |_| unsafe { fmi3Reset(c) }) == Status3::Ok {
                    self.time = 0.0;
                    self.terminated = false;
                }
            }
            Op::SetFloat64(v) => {
                let (vrs, xs): (Vec<u32>, Vec<f64>) =
                    v.iter().take(8).map(|(r, x)| (r.get(), x.get())).unzip();
                let n = self.count(&vrs);
                let xs: Vec<f64> = xs.iter().copied().cycle().take(n).collect();
                self.call("fmi3SetFloat64", |_| unsafe {
                    fmi3SetFloat64(c, vrs.as_ptr(), vrs.len(), xs.as_ptr(), xs.len())
                });
            }
            Op::SetInt32(v) => {
                let segments = PARAMETERS
                    .iter()
                    .position(|p| p.name == "tether.segments")
                    .map(param_vr);
                let (vrs, xs): (Vec<u32>, Vec<i32>) = v
                    .iter()
                    .take(8)
                    .map(|(r, x)| {
                        let vr = r.get();
                        (
                            vr,
                            if Some(vr) == segments {
                                (*x).min(MAX_SEGMENTS)
                            } else {
                                *x
                            },
                        )
                    })
                    .unzip();
                self.call("fmi3SetInt32", |_| unsafe {
                    fmi3SetInt32(c, vrs.as_ptr(), vrs.len(), xs.as_ptr(), xs.len())
                });
            }
            Op::SetInt64(v) => {
                let (vrs, xs): (Vec<u32>, Vec<i64>) =
                    v.iter().take(8).map(|(r, x)| (r.get(), *x)).unzip();
                self.call("fmi3SetInt64", |_| unsafe {
                    fmi3SetInt64(c, vrs.as_ptr(), vrs.len(), xs.as_ptr(), xs.len())
                });
            }
            Op::SetBoolean(v) => {
                let (vrs, xs): (Vec<u32>, Vec<u8>) =
                    v.iter().take(8).map(|(r, x)| (r.get(), *x)).unzip();
                self.call("fmi3SetBoolean", |_| unsafe {
                    fmi3SetBoolean(c, vrs.as_ptr(), vrs.len(), xs.as_ptr(), xs.len())
                });
            }
            Op::GetFloat64 { vrs, delta } => self.get_float64(&vrs, delta),
            Op::GetInt32(v) => {
                let vrs: Vec<u32> = v.iter().take(16).map(|r| r.get()).collect();
                let mut out = vec![0; vrs.len()];
                self.call("fmi3GetInt32", |_| unsafe {
                    fmi3GetInt32(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
                });
            }
            Op::GetBoolean(v) => {
                let vrs: Vec<u32> = v.iter().take(16).map(|r| r.get()).collect();
                let mut out = vec![7u8; vrs.len()];
                let s = self.call("fmi3GetBoolean", |_| unsafe {
                    fmi3GetBoolean(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
                });
                if s == Status3::Ok {
                    assert!(out.iter().all(|&b| b <= 1), "booleans {out:?}");
                }
            }
            Op::DoStep { offset, h } => self.do_step(offset, h),
            Op::GetState(k) => {
                let k = usize::from(k) % SLOTS;
                let mut st = self.states[k];
                self.call("fmi3GetFMUState", |_| unsafe {
                    fmi3GetFMUState(c, &mut st)
                });
                self.states[k] = st;
            }
            Op::SetState(k) => {
                let st = self.states[usize::from(k) % SLOTS];
                if self.call("fmi3SetFMUState", |_| unsafe { fmi3SetFMUState(c, st) })
                    == Status3::Ok
                {
                    self.terminated = false;
                    self.resync_time();
                }
            }
            Op::FreeState(k) => {
                let k = usize::from(k) % SLOTS;
                let mut st = self.states[k];
                if self.call("fmi3FreeFMUState", |_| unsafe {
                    fmi3FreeFMUState(c, &mut st)
                }) == Status3::Ok
                {
                    assert!(st.is_null(), "fmi3FreeFMUState left the pointer set");
                }
                self.states[k] = st;
            }
            Op::Serialize(k) => self.serialize(usize::from(k) % SLOTS),
            Op::Deserialize { from, to, flip } => {
                if self.bytes.is_empty() {
                    return;
                }
                let mut b = self.bytes[usize::from(from) % self.bytes.len()].clone();
                if let Some((pos, x)) = flip {
                    let p = usize::from(pos) % b.len();
                    b[p] ^= x.max(1);
                }
                let k = usize::from(to) % SLOTS;
                let mut st = self.states[k];
                self.call("fmi3DeserializeFMUState", |_| unsafe {
                    fmi3DeserializeFMUState(c, b.as_ptr(), b.len(), &mut st)
                });
                self.states[k] = st;
            }
            Op::Refused(which) => {
                let mut n = 0usize;
                let s = self.call("refused", |_| unsafe {
                    match which % 3 {
                        0 => fmi3EnterEventMode(c),
                        1 => fmi3EnterStepMode(c),
                        _ => fmi3GetNumberOfVariableDependencies(c, 100, &mut n),
                    }
                });
                assert_ne!(s, Status3::Ok, "a refused function returned fmi3OK");
            }
            Op::DebugLogging(on) => {
                let cats = [c"logEvents".as_ptr(), c"logStatusError".as_ptr()];
                let s = self.call("fmi3SetDebugLogging", |_| unsafe {
                    fmi3SetDebugLogging(c, u8::from(on), 2, cats.as_ptr())
                });
                if s == Status3::Ok && !on {
                    self.muted = true;
                }
            }
        }
    }

    fn get_float64(&mut self, vrs: &[Vr], delta: i8) {
        let c = self.c;
        let vrs: Vec<u32> = vrs.iter().take(16).map(|r| r.get()).collect();
        let n = self.count(&vrs);
        let n_values = n.saturating_add_signed(isize::from(delta % 3));
        let mut out = vec![0.0; n_values];
        let s = self.call("fmi3GetFloat64", |_| unsafe {
            fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
        });
        if s == Status3::Ok {
            assert_eq!(
                n_values, n,
                "fmi3GetFloat64 accepted nValues {n_values} for {n} elements"
            );
            let outputs: Vec<u32> = variables()
                .iter()
                .filter(|v| v.output)
                .map(|v| v.vr)
                .collect();
            let mut at = 0;
            for &vr in &vrs {
                let len = if vr == PROFILE { self.structural(0) } else { 1 };
                if vr == PROFILE || outputs.contains(&vr) {
                    for x in &out[at..at + len] {
                        assert!(x.is_finite(), "output {vr} = {x} after fmi3OK");
                    }
                }
                at += len;
            }
        }
    }

    fn do_step(&mut self, offset: Option<Real>, h: Real) {
        if self.steps >= MAX_STEPS {
            return;
        }
        self.steps += 1;
        let c = self.c;
        let h = match h.get() {
            x if x.is_finite() && x > 0.0 => x.min(MAX_STEP),
            x => x,
        };
        let t = self.time + offset.map_or(0.0, Real::get);
        let was_terminated = self.terminated;
        let (mut event, mut terminate, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        let s = self.call("fmi3DoStep", |_| unsafe {
            fmi3DoStep(
                c,
                t,
                h,
                1,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        });
        if was_terminated {
            assert_ne!(s, Status3::Ok, "fmi3DoStep succeeded after an fmi3Error");
        }
        if s == Status3::Ok {
            assert_eq!(
                (event, terminate),
                (0, 0),
                "eventHandlingNeeded or terminateSimulation set"
            );
            if early == 1 {
                assert!(
                    t < last && last < t + h,
                    "early return at {last} outside ({t}, {})",
                    t + h
                );
            } else {
                assert_eq!(early, 0);
                assert!(
                    (last - (t + h)).abs() <= 1e-9 * (t + h).abs().max(1.0),
                    "lastSuccessfulTime {last} after a whole step to {}",
                    t + h
                );
            }
            self.time = last;
        }
    }

    fn serialize(&mut self, k: usize) {
        let (c, st) = (self.c, self.states[k]);
        // SAFETY: a live instance, a live or NULL state.
        let Some(b) = (unsafe { serialize3(c, st) }) else {
            self.terminated = true;
            return;
        };
        let mut back: fmi3FMUState = std::ptr::null_mut();
        // SAFETY: the bytes just serialized, a writable state pointer.
        let s = unsafe { fmi3DeserializeFMUState(c, b.as_ptr(), b.len(), &mut back) };
        assert_eq!(s, Status3::Ok, "the FMU refused its own serialized state");
        // SAFETY: the state just deserialized.
        let again = unsafe { serialize3(c, back) };
        assert_eq!(again.as_ref(), Some(&b), "serialize(deserialize(x)) != x");
        // SAFETY: the state just deserialized, freed once.
        unsafe { fmi3FreeFMUState(c, &mut back) };
        if self.bytes.len() >= 4 {
            self.bytes.remove(0);
        }
        self.bytes.push(b);
    }

    /// After fmi3SetFMUState the time is the state's: `time` (VR 0).
    fn resync_time(&mut self) {
        let mut t = f64::NAN;
        // SAFETY: one value reference, one value.
        if unsafe { fmi3GetFloat64(self.c, &0, 1, &mut t, 1) } == Status3::Ok {
            self.time = t;
        }
    }
}

fuzz_target!(|input: Input| {
    let sink = Sink::default();
    let mut host = Host {
        sink: &sink,
        has_logger: !input.no_logger,
        logging_on: input.logging_on,
        c: std::ptr::null_mut(),
        states: [std::ptr::null_mut(); SLOTS],
        bytes: Vec::new(),
        time: 0.0,
        terminated: false,
        muted: false,
        steps: 0,
    };
    host.instantiate(false);
    for op in input.ops.into_iter().take(MAX_OPS) {
        host.run(op);
        if sink.len() > 2000 {
            sink.clear();
        }
    }
    host.free();
});
