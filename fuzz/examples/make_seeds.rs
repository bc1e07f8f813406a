//! Writes the seed corpus of the `state_bytes` target: valid serialized
//! FMU states of real runs (several configurations, at several points of
//! the life cycle), each prefixed with the target's mode byte.
//!
//! `cargo +nightly run --release --example make_seeds -- corpus/state_bytes`

use std::ffi::CStr;
use tether_fmu_fuzz::*;

fn param(name: &str) -> (u32, &'static ParamSpec) {
    let i = PARAMETERS
        .iter()
        .position(|p| p.name == name)
        .unwrap_or_else(|| panic!("no parameter {name}"));
    (param_vr(i), &PARAMETERS[i])
}

unsafe fn set(c: fmi2Component, name: &str, x: f64) {
    let (vr, spec) = param(name);
    let s = unsafe {
        match spec.kind {
            Kind::Real => fmi2SetReal(c, [vr].as_ptr(), 1, [x].as_ptr()),
            Kind::Boolean => fmi2SetBoolean(c, [vr].as_ptr(), 1, [x as i32].as_ptr()),
            _ => fmi2SetInteger(c, [vr].as_ptr(), 1, [x as i32].as_ptr()),
        }
    };
    assert_eq!(s, Status::Ok, "{name} = {x}");
}

unsafe fn set_input(c: fmi2Component, k: usize, x: f64) {
    assert_eq!(
        unsafe { fmi2SetReal(c, [input_vr(k)].as_ptr(), 1, [x].as_ptr()) },
        Status::Ok
    );
}

unsafe fn snapshot(c: fmi2Component) -> Vec<u8> {
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        assert_eq!(fmi2GetFMUstate(c, &mut st), Status::Ok);
        let b = serialize(c, st).expect("serialize");
        fmi2FreeFMUstate(c, &mut st);
        b
    }
}

/// A configuration: name, parameter values, (input index, value).
type Config = (
    &'static str,
    &'static [(&'static str, f64)],
    &'static [(usize, f64)],
);

fn main() {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "corpus/state_bytes".into());
    std::fs::create_dir_all(&dir).expect("corpus folder");
    let configs: &[Config] = &[
        ("default", &[("tether.segments", 4.0)], &[]),
        (
            "explicit",
            &[
                ("solver.method", 2.0),
                ("tether.segments", 3.0),
                ("tether.length", 2e3),
            ],
            &[],
        ),
        (
            "tension_reel",
            &[("reel.mode", 2.0), ("tether.segments", 3.0)],
            &[(8, 30.0), (0, 0.5)],
        ),
        (
            "rigid",
            &[
                ("endA.rigid", 1.0),
                ("endB.rigid", 1.0),
                ("endB.attachment.x", 0.75),
                ("endB.inertia.xy", 10.0),
                ("tether.segments", 3.0),
            ],
            &[(12, 0.01)],
        ),
        (
            "breakable",
            &[("tether.breakingTension", 30.0), ("tether.segments", 3.0)],
            &[],
        ),
        (
            "uniform",
            &[
                ("gravity.model", 2.0),
                ("endA.fixed", 1.0),
                ("tether.length", 100.0),
                ("tether.segments", 3.0),
            ],
            &[(4, 1.0)],
        ),
        (
            "deploying",
            &[("tether.segments", 2.0), ("tether.length", 200.0)],
            &[(0, 5.0)],
        ),
        (
            "drag",
            &[
                ("atmosphere.model", 2.0),
                ("endB.dragArea", 1.0),
                ("tether.kappa", 0.1),
                ("tether.segments", 3.0),
            ],
            &[(7, 0.5)],
        ),
    ];
    let sink = Sink::default();
    let cbs = callbacks(&sink, true);
    let mut n = 0;
    for (name, params, inputs) in configs {
        unsafe {
            let c = instantiate(c"seeds", &cbs, false);
            assert!(!c.is_null());
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
            for (p, x) in *params {
                set(c, p, *x);
            }
            for (k, x) in *inputs {
                set_input(c, *k, *x);
            }
            let mut states = vec![("instantiated", snapshot(c))];
            assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
            let mut x = [0.0];
            assert_eq!(
                fmi2GetReal(c, [200].as_ptr(), 1, x.as_mut_ptr()),
                Status::Ok
            );
            states.push(("init_mode", snapshot(c)));
            let s = fmi2ExitInitializationMode(c);
            assert_eq!(s, Status::Ok, "{name}: {:?}", sink.since(0));
            let mut t = 0.0;
            for _ in 0..3 {
                let s = fmi2DoStep(c, t, 1.0, FMI2_TRUE);
                assert!(matches!(s, Status::Ok | Status::Discard), "{name}");
                t += 1.0;
                if s != Status::Ok {
                    break;
                }
            }
            states.push(("stepped", snapshot(c)));
            if fmi2Terminate(c) == Status::Ok {
                states.push(("terminated", snapshot(c)));
            }
            fmi2FreeInstance(c);
            let mut seeds: Vec<(String, u8, &[u8])> = Vec::new();
            for (i, (when, blob)) in states.iter().enumerate() {
                // Mode byte: fix the checksum; step sizes and the second
                // step vary over the seeds.
                let mode = 1u8 | ((i as u8 & 3) << 2) | if i % 2 == 1 { 16 } else { 0 };
                seeds.push((when.to_string(), mode, blob));
            }
            // The stepped state once more, restored into an initialized
            // instance (bit 1), with 0.1 s steps, the second step and the
            // get/serialize of the restored state (bit 4): every path of
            // the target starts from a seed.
            if let Some((_, blob)) = states.iter().find(|(w, _)| *w == "stepped") {
                seeds.push(("stepped_running".into(), 1 | 2 | (2 << 2) | 16, blob));
            }
            for (when, mode, blob) in seeds {
                let mut data = vec![mode];
                data.extend_from_slice(blob);
                let path = format!("{dir}/seed-{name}-{when}");
                std::fs::write(&path, &data).expect("write seed");
                n += 1;
            }
        }
    }
    let v: &CStr = unsafe { CStr::from_ptr(fmi2GetVersion()) };
    println!("{n} seeds written to {dir} (FMI {})", v.to_string_lossy());
}
