//! A tension-mode reel in the states where it could run away: locked at
//! `reel.minLength`, the tether cut at the reel or further out, no load, a
//! slack line, a command above the breaking tension. Each runs the whole
//! model and checks what follows from the reel's law and its drive limits
//! (`reel.maxSpeed`, `reel.maxAcceleration`), or from the energy balance.
//!
//! The first two cases failed before the drive limits and the floor
//! handling: the floor case with "step size -2.6e-1 s below the minimum"
//! (and -inf) at t = 190 s, the cut case at t = 127.787 s with a 1.1e-12 s
//! step after the reel had retrieved 4 km at 63 m/s and the energy output
//! had reached 5e21 J.

use super::params::{GravityModel, Params};
use super::reel::reel_length;
use super::simulation::SolverFailure;
use super::{End, Simulation};
use crate::solver::Vec3;

/// One communication point of a run.
#[derive(Clone, Copy, Debug)]
struct Sample {
    /// Time (s).
    t: f64,
    /// Payout speed (m/s).
    speed: f64,
    /// Length the reel can retrieve (m).
    reel_length: f64,
    /// Total energy (J).
    energy: f64,
    broken: bool,
    locked: bool,
}

fn sample(sim: &mut Simulation) -> Sample {
    let locked = sim.system.tension_reel().is_some_and(|r| r.locked);
    let broken = sim.system.broken_segment().is_some();
    let reel_length = reel_length(&sim.system);
    let t = sim.t;
    let o = sim.outputs();
    Sample {
        t,
        speed: o.reel_speed,
        reel_length,
        energy: o.energy_total,
        broken,
        locked,
    }
}

/// A tension-mode run of `params` at `command` (N), starting at payout
/// speed `speed` (m/s), sampled every `dt` (s) to `stop` (s). `pulse`: a
/// thrust on B (N, frame components) until `pulse.1` (s).
fn run(
    params: &Params,
    (command, speed): (f64, f64),
    pulse: (Vec3, f64),
    (dt, stop): (f64, f64),
) -> Result<Vec<Sample>, SolverFailure> {
    let params = params.clone().with(|p| p.reel.tension_mode = true);
    let mut sim = Simulation::new(&params, 0.0, speed, params.solver.rel_tol).expect("valid");
    sim.set_reel_tension(command);
    sim.set_thrust(End::B, pulse.0);
    let mut samples = vec![sample(&mut sim)];
    while sim.t < stop {
        if sim.t >= pulse.1 {
            sim.set_thrust(End::B, Vec3::zeros());
        }
        sim.advance(sim.t + dt)?;
        samples.push(sample(&mut sim));
    }
    Ok(samples)
}

/// Between every two samples the speed stays within `reel.maxSpeed` and
/// changes no faster than `reel.maxAcceleration` allows (the mean value
/// theorem), to round-off. A lock zeroes the speed at once and is
/// excused.
fn assert_within_drive_limits(params: &Params, samples: &[Sample]) {
    let limits = params.reel.limits;
    let (v_max, a_max) = (limits.max_speed, limits.max_acceleration);
    for w in samples.windows(2) {
        let (a, b) = (w[0], w[1]);
        assert!(b.speed.abs() <= v_max * (1.0 + 1e-9), "{b:?}");
        if !b.locked {
            let rate = (b.speed - a.speed).abs() / (b.t - a.t);
            assert!(
                rate <= a_max * (1.0 + 1e-9),
                "{rate} m/s2 between {a:?} and {b:?}"
            );
        }
    }
}

/// The shortest retrievable length of a run (m).
fn lowest_reel_length(samples: &[Sample]) -> f64 {
    samples
        .iter()
        .map(|s| s.reel_length)
        .fold(f64::INFINITY, f64::min)
}

fn short_tether() -> Params {
    Params::default().with(|p| {
        p.physics.tether.length = 1000.0;
        p.reel.min_length = 500.0;
    })
}

#[test]
fn a_tension_reel_stops_at_its_floor_and_the_run_goes_on() {
    // 20 N retrieves the 1 km tether (its gravity-gradient tension is
    // 2 N); the floor is at 500 m. Before: "step size -2.6e-1 s below the
    // minimum" at 190 s, the reel having retrieved past the floor within a
    // step and resumed from below it.
    let params = short_tether();
    let samples = run(&params, (20.0, 0.0), (Vec3::zeros(), 0.0), (1.0, 400.0)).unwrap();
    let floor = params.reel.min_length;
    let lowest = lowest_reel_length(&samples);
    // The landing is refined to 1e-9 of the nominal segment length or the
    // floor, whichever is larger.
    assert!(lowest >= floor * (1.0 - 1e-9), "{lowest}");
    let first = samples
        .iter()
        .position(|s| s.locked)
        .expect("locked at the floor");
    let landing = samples[first].reel_length - floor;
    println!(
        "floor: held at t = {} s, {landing:e} m from the floor, lowest {:e} m",
        samples[first].t,
        lowest - floor
    );
    assert!(landing.abs() <= 1e-9 * floor);
    assert!(samples.iter().all(|s| !s.locked || s.speed == 0.0));
    assert_within_drive_limits(&params, &samples);
}

#[test]
fn with_early_return_a_tension_reel_stops_the_step_at_its_floor() {
    let params = short_tether().with(|p| p.reel.tension_mode = true);
    let mut sim = Simulation::new(&params, 0.0, 0.0, params.solver.rel_tol).unwrap();
    sim.set_reel_tension(20.0);
    let mut report = sim.advance_with(1000.0, true).unwrap();
    while !report.reached_min_length {
        assert!(sim.t < 1000.0, "no early return");
        report = sim.advance_with(1000.0, true).unwrap();
    }
    assert!(sim.t < 1000.0);
    let length = reel_length(&sim.system);
    assert!(
        (length - params.reel.min_length).abs() <= 1e-9 * params.reel.min_length,
        "{length}"
    );
    assert!(sim.system.tension_reel().is_some_and(|r| r.locked));
}

/// The case of the issue: rigid ends, 5 segments, a break at 43 N, which
/// the 44 N of the start exceeds in segment 1, at the reel.
fn cut_at_the_reel() -> Params {
    Params::default().with(|p| {
        p.physics.tether.segments = 5;
        p.physics.tether.breaking_tension = 43.0;
        p.physics.ends[End::A].body.rigid = true;
        p.physics.ends[End::B].body.rigid = true;
    })
}

#[test]
fn a_reel_whose_segment_is_cut_holds_and_the_energy_stays_put() {
    // Before: the reel retrieved the severed segment at a speed growing by
    // 0.5 m/s every second, and the run failed at 127.787 s.
    let params = cut_at_the_reel();
    let samples = run(&params, (5.0, 0.5), (Vec3::zeros(), 0.0), (1.0, 300.0)).unwrap();
    let cut = samples.iter().position(|s| s.broken).expect("broke");
    assert!(cut <= 1, "the start is above the breaking tension");
    let e_cut = samples[cut + 1].energy;
    let drift = samples[cut + 1..]
        .iter()
        .map(|s| (s.energy - e_cut).abs())
        .fold(0.0, f64::max);
    println!(
        "cut at the reel: energy drift after the cut {:e} relative",
        drift / e_cut.abs()
    );
    for s in &samples[cut + 1..] {
        assert!(s.locked && s.speed == 0.0, "{s:?}");
        // Two pieces in free flight and a reel that holds: the energy is
        // constant but for the line's internal damping, which can only
        // lower it, to the integrator's tolerance (relTol 1e-6 on the
        // state; measured 2e-11 relative).
        assert!(
            (s.energy - e_cut).abs() <= 1e-9 * e_cut.abs(),
            "{s:?} {e_cut}"
        );
    }
    assert_within_drive_limits(&params, &samples);
}

/// A 1 km line hanging from a fixed A in uniform gravity, with a 1 kg tip
/// mass, cut at the tip by a 300 N downward pulse on B.
fn hanging_cut_at_the_tip() -> Params {
    Params::default().with(|p| {
        let phys = &mut p.physics;
        phys.gravity.model = GravityModel::Uniform;
        phys.a_fixed = true;
        phys.initial.deploy_up = false;
        phys.tether.length = 1000.0;
        phys.tether.breaking_tension = 100.0;
        phys.ends[End::B].mass = 1.0;
    })
}

#[test]
fn a_cut_stub_is_reeled_in_within_the_drive_limits_and_stops_at_the_floor() {
    let params = hanging_cut_at_the_tip();
    let command = 60.0;
    let pulse = (Vec3::new(0.0, 0.0, -300.0), 3.0);
    let samples = run(&params, (command, 0.0), pulse, (0.5, 120.0)).unwrap();
    let cut = samples.iter().position(|s| s.broken).expect("broke");
    let end = samples.last().unwrap();
    // The whole stub in: the reel holds at the floor.
    assert!(end.locked && end.speed == 0.0, "{end:?}");
    let floor = params.reel.min_length;
    assert!(
        (end.reel_length - floor).abs() <= 1e-9 * floor.max(50.0),
        "{end:?}"
    );
    // Somewhere on the way it ran at its speed limit: 990 m of stub at
    // 5 m/s2 reach 25 m/s within 5 s.
    let fastest = samples.iter().map(|s| s.speed.abs()).fold(0.0, f64::max);
    println!(
        "cut stub: fastest {fastest} m/s, held at t = {} s, {:e} m from the floor",
        samples.iter().find(|s| s.locked).map_or(f64::NAN, |s| s.t),
        end.reel_length - floor
    );
    assert!(fastest >= 0.999 * params.reel.limits.max_speed, "{fastest}");
    assert_within_drive_limits(&params, &samples);
    // Energy balance of the reel, from the end of the pulse: the tether
    // gains at most the work of the drive's pull over the length
    // retrieved (the pull is the command, or less while the reel runs at
    // its speed limit), plus the kinetic energy of the reel's equivalent
    // mass, which is outside the tether's energy. Gravity's work is in
    // the energy already; the line's damping only lowers it.
    let start = samples
        .iter()
        .position(|s| s.t >= pulse.1)
        .expect("after the pulse")
        .max(cut);
    let s0 = samples[start];
    let reel_ke = 0.5 * params.reel.inertia * s0.speed * s0.speed;
    let mut margin = f64::INFINITY;
    for s in &samples[start..] {
        let retrieved = s0.reel_length - s.reel_length;
        let bound = command * retrieved.max(0.0) + reel_ke;
        margin = margin.min(bound - (s.energy - s0.energy));
        assert!(
            s.energy - s0.energy <= bound * (1.0 + 1e-6),
            "{s:?}: {bound}"
        );
    }
    let end_bound = command * (s0.reel_length - end.reel_length) + reel_ke;
    println!(
        "cut stub: energy gain {:.1} J, bound at the end {end_bound:.1} J, least margin {margin:.1} J",
        end.energy - s0.energy
    );
}

#[test]
fn with_no_load_command_a_falling_tip_is_held_to_the_drive_limits() {
    // A 500 kg tip hanging from 1 km of line in uniform gravity, no brake:
    // the reel would let it fall at g; the drive pays out at 5 m/s2 up to
    // 25 m/s instead, the line taut under m (g - a).
    let params = Params::default().with(|p| {
        let phys = &mut p.physics;
        phys.gravity.model = GravityModel::Uniform;
        phys.a_fixed = true;
        phys.initial.deploy_up = false;
        phys.tether.length = 1000.0;
        phys.ends[End::B].mass = 500.0;
    });
    let samples = run(&params, (0.0, 0.0), (Vec3::zeros(), 0.0), (0.5, 40.0)).unwrap();
    assert_within_drive_limits(&params, &samples);
    // 5 m/s2 for 5 s, then the band's settling (time constant 0.05 s).
    let at = |t: f64| samples.iter().find(|s| s.t >= t).unwrap().speed;
    let limits = params.reel.limits;
    let (v_max, a_max) = (limits.max_speed, limits.max_acceleration);
    assert!((at(2.0) - 2.0 * a_max).abs() <= 1e-6 * a_max, "{}", at(2.0));
    assert!((at(10.0) - v_max).abs() <= 1e-6 * v_max);
    assert!(samples
        .iter()
        .all(|s| s.speed.abs() <= v_max * (1.0 + 1e-9)));
}

#[test]
fn a_slack_line_is_reeled_in_within_the_drive_limits() {
    // No gravity, an unstretched line at rest: no tension, and the reel
    // pulls the 5 kg tip in at most at 25 m/s until it holds at its floor
    // (at 87 s). What follows is the line's, not the reel's: the tip
    // arriving at 23 m/s on 10 m of line meshed in half-metre segments
    // rings until the step size collapses at 100 s, as it does when a rate
    // -mode reel retrieves it at 20 m/s (at 51 s).
    let params = Params::default().with(|p| {
        let phys = &mut p.physics;
        phys.gravity.model = GravityModel::Uniform;
        phys.gravity.g = 0.0;
        phys.a_fixed = true;
        phys.initial.equilibrium_stretch = false;
        phys.tether.length = 1000.0;
        phys.ends[End::B].mass = 5.0;
    });
    let samples = run(&params, (5.0, 0.0), (Vec3::zeros(), 0.0), (1.0, 92.0)).unwrap();
    assert_within_drive_limits(&params, &samples);
    // It held at the floor, and let go only to pay out (the tip's
    // rebound pulls harder than the command).
    assert!(samples.iter().any(|s| s.locked));
    let floor = params.reel.min_length;
    let lowest = lowest_reel_length(&samples);
    assert!(lowest >= floor * (1.0 - 1e-9), "{lowest}");
}

#[test]
fn a_command_above_the_breaking_tension_breaks_the_line_and_the_reel_holds() {
    // 60 N against a 50 N breaking tension: the reel retrieves until the
    // line breaks at the reel's segment, where the tension is largest.
    let params = Params::default().with(|p| p.physics.tether.breaking_tension = 50.0);
    let samples = run(&params, (60.0, 0.0), (Vec3::zeros(), 0.0), (2.0, 400.0)).unwrap();
    assert_within_drive_limits(&params, &samples);
    let cut = samples.iter().position(|s| s.broken).expect("broke");
    assert!(samples[cut + 1..]
        .iter()
        .all(|s| s.locked && s.speed == 0.0));
}
