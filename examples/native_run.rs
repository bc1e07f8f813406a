//! Run a scenario directly on the model (no FMI), printing outputs and
//! solver counters: `cargo run --release --example native_run -- [name=value ...] [--stop T] [--dt H] [--rate R] [--tension T] [--every K] [--full]
//! [--inputs-until T] [--thrust-a X,Y,Z] [--thrust-b X,Y,Z] [--torque-a X,Y,Z] [--torque-b X,Y,Z] [--current I]`
//! (constant inputs: thrust in N, torque in N m, tether current in A).
//!
//! `--inputs-until T` zeroes the constant inputs from time T (s) on, for a
//! pulse (applied from the first communication point at or after T).
//!
//! `--full` prints, at every communication point, the time and every output
//! at full round-trip precision (`{:?}`), the advance's report and a hash
//! of the saved state, for bit-for-bit comparisons of two builds.

use fmu_core::table::{Access, Base};
use fmu_core::Value;
use std::time::Instant;
use tether_fmu::interface::{table, validate, Settings};
use tether_fmu::model::{End, Simulation};
use tether_fmu::solver::Vec3;

/// `X,Y,Z` as a vector.
fn vec3(text: &str) -> Vec3 {
    let c: Vec<f64> = text.split(',').map(|x| x.parse().expect("X,Y,Z")).collect();
    Vec3::new(c[0], c[1], c[2])
}

fn main() {
    let table = table();
    let mut settings = Settings::default();
    let mut stop = 5431.0;
    let mut dt = 10.0;
    let mut rate = 0.0;
    let mut every = 50usize;
    let mut tension = 0.0;
    let mut full = false;
    let mut inputs_until = f64::INFINITY;
    let mut inputs: Vec<(String, String)> = Vec::new();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--stop" => {
                stop = args[i + 1].parse().expect("stop");
                i += 2;
                continue;
            }
            "--dt" => {
                dt = args[i + 1].parse().expect("dt");
                i += 2;
                continue;
            }
            "--rate" => {
                rate = args[i + 1].parse().expect("rate");
                i += 2;
                continue;
            }
            "--tension" => {
                tension = args[i + 1].parse().expect("tension");
                i += 2;
                continue;
            }
            "--thrust-a" | "--thrust-b" | "--torque-a" | "--torque-b" | "--current" => {
                inputs.push((args[i].clone(), args[i + 1].clone()));
                i += 2;
                continue;
            }
            "--inputs-until" => {
                inputs_until = args[i + 1].parse().expect("inputs-until");
                i += 2;
                continue;
            }
            "--full" => {
                full = true;
                i += 1;
                continue;
            }
            "--every" => {
                every = args[i + 1].parse().expect("every");
                i += 2;
                continue;
            }
            _ => {}
        }
        let (name, value) = args[i].split_once('=').expect("name=value");
        let row = table
            .named(name)
            .unwrap_or_else(|| panic!("unknown variable {name}"));
        if let Access::Text { set, .. } = row.access {
            set(&mut settings, value);
            i += 1;
            continue;
        }
        let v = match row.base() {
            Base::Real => Value::Real(value.parse().expect("real")),
            Base::Integer => Value::Integer(value.parse().expect("int")),
            Base::Boolean => Value::Boolean(value == "true" || value == "1"),
            Base::String => unreachable!("String rows are Text rows"),
        };
        match row.access {
            Access::Setting { set, .. } => set(&mut settings, row.index, v),
            Access::Output(_) | Access::Text { .. } => panic!("{name} is an output"),
        }
        i += 1;
    }
    let params = settings.params.clone();
    validate(&params).unwrap_or_else(|e| panic!("{e}"));
    let t0 = Instant::now();
    let mut sim = Simulation::new(&params, 0.0, rate, params.solver.rel_tol)
        .unwrap_or_else(|e| panic!("{e}"));
    sim.set_reel_tension(tension);
    for (name, value) in &inputs {
        match name.as_str() {
            "--thrust-a" => sim.set_thrust(End::A, vec3(value)),
            "--thrust-b" => sim.set_thrust(End::B, vec3(value)),
            "--torque-a" => sim.set_torque(End::A, vec3(value)),
            "--torque-b" => sim.set_torque(End::B, vec3(value)),
            _ => sim.set_current(value.parse().expect("current")),
        }
    }
    let mut k = 0usize;
    let e0 = sim.outputs().energy_total;
    let print = |sim: &mut Simulation| {
        let o = sim.outputs().clone();
        print!("dE/E={:+.3e} ", (o.energy_total - e0) / e0.abs());
        println!(
            "t={:9.1} TA={:9.4} TB={:9.4} elong={:8.4} pitch={:8.4}deg roll={:8.4}deg L={:9.2} E={:.9e} M={:.12e} seg={} steps={} rej={}",
            sim.t, o.ends[End::A].tension, o.ends[End::B].tension, o.elongation, o.pitch.to_degrees(), o.roll.to_degrees(),
            o.length_unstretched, o.energy_total, o.mass_total, o.segments, sim.stats().steps, sim.stats().rejected
        );
        println!(
            "    reel.speed={:+.5} qA={:?} wA={:?} qB={:?} wB={:?}",
            o.reel_speed,
            o.ends[End::A].attitude,
            o.ends[End::A].rate.as_slice(),
            o.ends[End::B].attitude,
            o.ends[End::B].rate.as_slice()
        );
    };
    let print_full = |sim: &mut Simulation| {
        let mut state = Vec::new();
        sim.save(&mut fmu_core::snapshot::Writer::new(&mut state));
        // FNV-1a over the saved state's bytes.
        let hash = state.iter().fold(0xcbf29ce484222325u64, |h, &b| {
            (h ^ u64::from(b)).wrapping_mul(0x100000001b3)
        });
        let t = sim.t;
        println!("t={t:?} state={hash:016x} {:?}", sim.outputs());
    };
    print(&mut sim);
    if full {
        print_full(&mut sim);
    }
    while sim.t < stop - 1e-9 {
        if sim.t >= inputs_until - 1e-9 {
            sim.set_thrust(End::A, Vec3::zeros());
            sim.set_thrust(End::B, Vec3::zeros());
            sim.set_torque(End::A, Vec3::zeros());
            sim.set_torque(End::B, Vec3::zeros());
            sim.set_current(0.0);
        }
        let t_next = (sim.t + dt).min(stop);
        match sim.advance(t_next) {
            Ok(report) if full => println!("{report:?}"),
            Ok(_) => {}
            Err(e) => {
                println!("FAILED: {e:?}");
                break;
            }
        }
        k += 1;
        if full {
            print_full(&mut sim);
        }
        if k.is_multiple_of(every) {
            print(&mut sim);
        }
    }
    print(&mut sim);
    println!(
        "wall {:.3} s, stats {:?}",
        t0.elapsed().as_secs_f64(),
        sim.stats()
    );
}
