//! Random parameter sets (a value for every parameter, tunable and fixed,
//! decoded from the input), random inputs and tolerance, then
//! initialization and one short step.
//!
//! Checked: every call returns fmi2OK or an error status with a message
//! (fmi2Error; fmi2Discard for a step the solver cannot complete, also with
//! a message), never a panic, abort or hang; after fmi2OK every Real output
//! is finite (no NaN, no infinity), in initialization mode, after
//! fmi2ExitInitializationMode and after the step.
//!
//! Clamped, to keep one input at milliseconds: `tether.segments` to at most
//! `MAX_SEGMENTS` (the model allows 100 000: about a second per step), and
//! the step to 1e-3, 1e-2, 0.1 or 1 s. Both matter beyond throughput: some
//! in-range corners (a tether of a few centimetres in 64 segments, or a
//! damping time of years) are so stiff that the implicit integrator takes
//! nanosecond steps, and one 1 s step then runs for many minutes (bounded
//! by the model's step limit; see docs/fuzzing.md). With at
//! most 16 segments and 1 s most such inputs cost seconds, not minutes
//! (a few still take minutes: see docs/fuzzing.md). These slow-but-bounded
//! inputs are the physics asked for, not hangs; run with -fork=1
//! -ignore_timeouts=1 to keep fuzzing past them.

#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use tether_fmu_fuzz::*;

const MAX_SEGMENTS: i32 = 16;

#[derive(Arbitrary, Debug)]
struct Input {
    /// Values in PARAMETERS order; missing ones keep their default.
    values: Vec<ParamValue>,
    /// (input index, value).
    inputs: Vec<(u8, Real)>,
    tolerance: Option<Real>,
    start: i16,
    step: u8,
    /// Set the parameters in initialization mode instead of before it.
    in_init_mode: bool,
    /// Read the outputs in initialization mode.
    peek: bool,
}

unsafe fn set_param(c: fmi2Component, sink: &Sink, i: usize, v: ParamValue) {
    let spec = &PARAMETERS[i];
    let vr = [param_vr(i)];
    let mark = sink.len();
    let (func, s) = unsafe {
        match (spec.kind, spec.default) {
            (Kind::Real, Value::Real(d)) => {
                let x = [v.real(&spec.range, d)];
                ("fmi2SetReal", fmi2SetReal(c, vr.as_ptr(), 1, x.as_ptr()))
            }
            (Kind::Integer, Value::Integer(d)) => {
                let mut x = v.integer(&spec.range, d);
                if spec.name == "tether.segments" {
                    x = x.min(MAX_SEGMENTS);
                }
                (
                    "fmi2SetInteger",
                    fmi2SetInteger(c, vr.as_ptr(), 1, [x].as_ptr()),
                )
            }
            (Kind::Boolean, Value::Boolean(d)) => {
                let x = [v.boolean(d)];
                (
                    "fmi2SetBoolean",
                    fmi2SetBoolean(c, vr.as_ptr(), 1, x.as_ptr()),
                )
            }
            _ => return,
        }
    };
    check_message(sink, mark, func, s, true);
    assert!(
        matches!(s, Status::Ok | Status::Error),
        "{func}({}) returned {}",
        spec.name,
        s.name()
    );
}

fuzz_target!(|input: Input| {
    let sink = Sink::default();
    let cbs = callbacks(&sink, true);
    let c = unsafe { instantiate(c"parameters", &cbs, false) };
    assert!(!c.is_null());
    unsafe {
        let tol = input.tolerance.map(Real::get);
        let start = f64::from(input.start);
        let mark = sink.len();
        let s = fmi2SetupExperiment(
            c,
            tol.is_some().into(),
            tol.unwrap_or(0.0),
            start,
            FMI2_FALSE,
            0.0,
        );
        check_message(&sink, mark, "fmi2SetupExperiment", s, true);
        if s != Status::Ok {
            fmi2FreeInstance(c);
            return;
        }
        let set_all = |c| {
            for (i, v) in input.values.iter().enumerate().take(PARAMETERS.len()) {
                set_param(c, &sink, i, *v);
            }
            for (k, x) in input.inputs.iter().take(8) {
                let vr = [input_vr(usize::from(*k) % 15)];
                let mark = sink.len();
                let s = fmi2SetReal(c, vr.as_ptr(), 1, [x.get()].as_ptr());
                check_message(&sink, mark, "fmi2SetReal(input)", s, true);
            }
        };
        if !input.in_init_mode {
            set_all(c);
        }
        let mark = sink.len();
        let s = fmi2EnterInitializationMode(c);
        check_message(&sink, mark, "fmi2EnterInitializationMode", s, true);
        assert_eq!(s, Status::Ok);
        if input.in_init_mode {
            set_all(c);
        }
        if input.peek {
            check_outputs_finite(c, &sink, "initialization mode");
        }
        let mark = sink.len();
        let s = fmi2ExitInitializationMode(c);
        check_message(&sink, mark, "fmi2ExitInitializationMode", s, true);
        assert!(
            matches!(s, Status::Ok | Status::Warning | Status::Error),
            "{}",
            s.name()
        );
        if s != Status::Error {
            check_outputs_finite(c, &sink, "after initialization");
            let h = [1e-3, 1e-2, 0.1, 1.0][usize::from(input.step & 3)];
            let mark = sink.len();
            let s = fmi2DoStep(c, start, h, FMI2_TRUE);
            check_message(&sink, mark, "fmi2DoStep", s, true);
            assert!(
                matches!(
                    s,
                    Status::Ok | Status::Warning | Status::Discard | Status::Error
                ),
                "fmi2DoStep returned {}",
                s.name()
            );
            if matches!(s, Status::Ok | Status::Warning) {
                check_outputs_finite(c, &sink, "after the step");
            }
        }
        fmi2FreeInstance(c);
    }
});
