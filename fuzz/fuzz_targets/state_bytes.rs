//! Random serialized FMU states fed to fmi2DeSerializeFMUstate and
//! fmi2SetFMUstate, then a doStep from the restored time.
//!
//! Input layout: byte 0 selects what the harness does, the rest is the
//! serialized state.
//! - bit 0: recompute the FNV-1a checksum at the end of the bytes before
//!   passing them, so that mutations get past the framing into the model's
//!   decoder (without it nearly every mutation stops at the checksum);
//! - bit 1: initialize the instance first (the state is then restored into
//!   a running instance rather than a fresh one);
//! - bits 2-3: the step size after the restore: 1e-3, 1e-2, 0.1 or 1 s
//!   (clamped to these so an input costs milliseconds; a state is free to
//!   hold fast dynamics, e.g. a body spinning at 3e5 rad/s, whose cost per
//!   simulated second is real: 6.9 s for that 1 s step, bounded by the
//!   model's step limits);
//! - bit 4: a second step, and a get/serialize of the restored state;
//! - bit 5, with bit 0: keep the saved GUID. With bit 0 and without bit 5
//!   the harness puts this build's GUID into the frame before the checksum
//!   (the GUID hashes the model description, so without this every change
//!   of a variable's text or default would leave the whole corpus stopping
//!   at the GUID check); bit 5 keeps the GUID check itself reachable.
//!
//! Checked: no panic, crash, hang or leak; every non-OK status comes with a
//! message; a state that was accepted serializes back to the same bytes.
//! Seeds: `cargo +nightly run --release --example make_seeds --` writes valid states of real runs
//! to corpus/state_bytes/.

#![no_main]

use libfuzzer_sys::fuzz_target;
use tether_fmu_fuzz::*;

fuzz_target!(|data: &[u8]| {
    let Some((&mode, blob)) = data.split_first() else {
        return;
    };
    let mut blob = blob.to_vec();
    if mode & 1 == 1 {
        if mode & 32 == 0 {
            set_guid(&mut blob, guid().to_bytes());
        }
        fix_checksum(&mut blob);
    }
    let sink = Sink::default();
    let cbs = callbacks(&sink, true);
    let c = unsafe { instantiate(c"state_bytes", &cbs, false) };
    assert!(!c.is_null());
    unsafe {
        if mode & 2 == 2 {
            assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(c), Status::Ok);
        }
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        let mark = sink.len();
        let s = fmi2DeSerializeFMUstate(c, blob.as_ptr() as *const fmi2Byte, blob.len(), &mut st);
        check_message(&sink, mark, "fmi2DeSerializeFMUstate", s, true);
        if s == Status::Ok {
            assert!(!st.is_null());
            let again = serialize(c, st);
            assert_eq!(
                again.as_ref(),
                Some(&blob),
                "serialize(deserialize(x)) != x"
            );
            let mark = sink.len();
            let s = fmi2SetFMUstate(c, st);
            check_message(&sink, mark, "fmi2SetFMUstate", s, true);
            if s == Status::Ok {
                // The restored time (an accepted state always holds it).
                let t = state_time(&blob).expect("an accepted state holds its time");
                let h = [1e-3, 1e-2, 0.1, 1.0][usize::from((mode >> 2) & 3)];
                let mark = sink.len();
                let s = fmi2DoStep(c, t, h, FMI2_FALSE);
                check_message(&sink, mark, "fmi2DoStep", s, true);
                // Outputs and a second step must not crash either (their
                // values may be anything the state said).
                let vrs = outputs_of(fmi2::variables::BaseType::Real);
                let mut out = vec![0.0; vrs.len()];
                let mark = sink.len();
                let g = fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                check_message(&sink, mark, "fmi2GetReal", g, true);
                if mode & 16 == 16 {
                    if s == Status::Ok {
                        let mark = sink.len();
                        let s2 = fmi2DoStep(c, t + h, h, FMI2_FALSE);
                        check_message(&sink, mark, "fmi2DoStep (second)", s2, true);
                    }
                    let mut st2: fmi2FMUstate = std::ptr::null_mut();
                    if fmi2GetFMUstate(c, &mut st2) == Status::Ok {
                        let _ = serialize(c, st2);
                        fmi2FreeFMUstate(c, &mut st2);
                    }
                }
            }
            assert_eq!(fmi2FreeFMUstate(c, &mut st), Status::Ok);
        }
        fmi2FreeInstance(c);
    }
});
