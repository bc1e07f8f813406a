//! The input rows (value references 100 to 199) and output rows (200 on)
//! of Tether's variable table. Rows of the two ends are generated per end
//! from one row each, with both ends' value references.

use super::R;
use crate::analysis::modes::Kind;
use crate::model::end::End;
use crate::model::outputs::{Outputs, MODES, PROFILE_POINTS};

use super::Settings;
use fmu_core::table::OutputSpec;
use fmu_core::{Range, Type, Value};

/// The largest magnitude of any input (m/s, N, A, N.m). Far beyond every
/// physical value (and beyond the 1e12 m/s of reel.rate with which tests
/// provoke a discard), yet small enough that the state and outputs such as
/// energy.total (m v^2) stay finite: at reel.rate = 1e154 m/s the initial
/// kinetic energy was infinite.
pub const INPUT_LIMIT: f64 = 1e12;

/// The axes of the CM's orbital frame, in the order of vector components.
const ORBITAL_AXES: [&str; 3] = ["radial", "alongTrack", "normal"];
/// Body (and ECI) axes.
const AXES: [&str; 3] = ["x", "y", "z"];

/// Index of component `k` of end `e` in a per-end vector family.
const fn at(e: usize, k: usize) -> usize {
    3 * e + k
}

/// A Real output.
fn real(
    vr: u32,
    name: impl Into<String>,
    unit: &'static str,
    get: fn(&Outputs, usize) -> Value,
    description: impl Into<String>,
) -> R {
    R::output(vr, name, Type::Real(unit), get).describe(description)
}

/// The inputs.
#[rustfmt::skip]
pub(super) fn inputs() -> Vec<R> {
    let any = Range::symmetric(INPUT_LIMIT);
    let mut rows = vec![
        R::input(100, "reel.rate", "m/s", |s, _| Value::Real(s.inputs.reel_rate), |s, _, v| s.inputs.reel_rate = v.real()).range(any)
            .describe("Rate of change of the unstretched deployed length at A; positive pays out"),
        R::input(107, "tether.current", "A", |s, _| Value::Real(s.inputs.current), |s, _, v| s.inputs.current = v.real()).range(any)
            .describe("Current in the tether, positive from A towards B; force I dl x B per segment in the dipole field"),
        R::input(108, "reel.tensionCommand", "N", |s, _| Value::Real(s.inputs.tension_command), |s, _, v| s.inputs.tension_command = v.real())
            .range(Range::non_negative(INPUT_LIMIT))
            .describe("Braking tension of the reel in tension mode (reel.mode = tension), >= 0: the payout accelerates while tension.A exceeds it and slows (or reels in) while it is larger"),
    ];
    for e in End::BOTH {
        let (end, i) = (e.prefix(), e.index());
        let letter = &end[3..];
        for (k, axis) in ORBITAL_AXES.iter().enumerate() {
            let ignored = if e == End::A { " (ignored when endA.fixed)" } else { "" };
            let axis_name = ["radial", "along-track", "orbit-normal"][k];
            rows.push(R::input(101 + 3 * i as u32 + k as u32, format!("{end}.thrust.{axis}"), "N",
                |s, j| Value::Real(s.inputs.ends.0[j / 3].thrust[j % 3]), |s, j, v| s.inputs.ends.0[j / 3].thrust[j % 3] = v.real())
                .range(any).at(at(i, k))
                .describe(format!("External force on {letter}, {axis_name} component in the CM's orbital frame{ignored}")));
        }
        for (k, axis) in AXES.iter().enumerate() {
            rows.push(R::input(109 + 3 * i as u32 + k as u32, format!("{end}.torque.{axis}"), "N.m",
                |s, j| Value::Real(s.inputs.ends.0[j / 3].torque[j % 3]), |s, j, v| s.inputs.ends.0[j / 3].torque[j % 3] = v.real())
                .range(any).at(at(i, k))
                .describe(format!("Torque on rigid {letter} about its centre of mass, body axis {axis} (ignored unless {end}.rigid)")));
        }
    }
    rows
}

const fn out(
    vr: u32,
    name: &'static str,
    ty: Type,
    get: fn(&Outputs, usize) -> Value,
    description: &'static str,
) -> OutputSpec<Outputs> {
    OutputSpec::new(vr, name, ty, get, description)
}

/// The scalar outputs: tensions, lengths, angles, energy and the counters.
#[rustfmt::skip]
const SCALAR_OUTPUTS: &[OutputSpec<Outputs>] = &[
    out(200, "tension.A", Type::Real("N"), |o, _| Value::Real(o.ends[End::A].tension), "Tension in the segment at A's attachment, damping included"),
    out(201, "tension.B", Type::Real("N"), |o, _| Value::Real(o.ends[End::B].tension), "Tension in the segment at B's attachment, damping included"),
    out(202, "tension.max", Type::Real("N"), |o, _| Value::Real(o.tension_max), "Largest segment tension"),
    out(214, "elongation", Type::Real("m"), |o, _| Value::Real(o.elongation), "length.stretched - length.unstretched"),
    out(215, "strain.max", Type::Real("1"), |o, _| Value::Real(o.strain_max), "Largest segment strain"),
    out(216, "length.unstretched", Type::Real("m"), |o, _| Value::Real(o.length_unstretched), "Deployed unstretched length"),
    out(217, "length.stretched", Type::Real("m"), |o, _| Value::Real(o.length_stretched), "Sum of segment lengths (arc length of the polyline)"),
    out(218, "distance", Type::Real("m"), |o, _| Value::Real(o.distance), "Straight-line distance between the attachment points"),
    out(219, "libration.pitch", Type::Real("rad"), |o, _| Value::Real(o.pitch), "In-plane libration: atan2(u.t, u.r) of the upward tether line in the CM orbital frame"),
    out(220, "libration.roll", Type::Real("rad"), |o, _| Value::Real(o.roll), "Out-of-plane libration: asin(u.h)"),
    out(221, "cm.altitude", Type::Real("m"), |o, _| Value::Real(o.cm_altitude), "Altitude of the system centre of mass (above planet.radius; z under uniform gravity)"),
    out(222, "energy.total", Type::Real("J"), |o, _| Value::Real(o.energy_total), "Kinetic + gravitational + elastic energy of bodies and deployed tether"),
    out(223, "mass.total", Type::Real("kg"), |o, _| Value::Real(o.mass_total), "End bodies (including tether on the reel) + deployed tether"),
    out(224, "segments", Type::Integer, |o, _| Value::Integer(o.segments), "Current number of segments"),
    out(225, "slack", Type::Boolean, |o, _| Value::Boolean(o.slack), "Some segment carries zero tension"),
    out(241, "drag.tether", Type::Real("N"), |o, _| Value::Real(o.drag_tether), "Magnitude of the total aerodynamic drag on the tether segments"),
    out(242, "drag.endA", Type::Real("N"), |o, _| Value::Real(o.ends[End::A].drag), "Magnitude of the aerodynamic drag on A"),
    out(243, "drag.endB", Type::Real("N"), |o, _| Value::Real(o.ends[End::B].drag), "Magnitude of the aerodynamic drag on B"),
    out(244, "electrodynamic.force", Type::Real("N"), |o, _| Value::Real(o.electrodynamic), "Magnitude of the total electrodynamic force I dl x B on the tether"),
    out(245, "broken", Type::Boolean, |o, _| Value::Boolean(o.broken), "The tether has severed at a segment whose tension reached tether.breakingTension"),
    out(246, "solver.steps", Type::Integer, |o, _| Value::Integer(o.solver_steps), "Accepted internal integrator steps since initialization"),
    out(247, "solver.rejectedSteps", Type::Integer, |o, _| Value::Integer(o.solver_rejected), "Rejected internal integrator steps (error test or Newton failure) since initialization"),
    out(331, "tension.peak", Type::Real("N"), |o, _| Value::Real(o.tension_peak), "Largest segment tension over the last communication step, its start and every internal step included: a snap between communication points shows here, not in tension.max"),
    out(332, "tension.peakTime", Type::Real("s"), |o, _| Value::Real(o.tension_peak_time), "Time of tension.peak"),
    out(333, "solver.newtonFailures", Type::Integer, |o, _| Value::Integer(o.solver_newton_failures), "Internal step attempts whose Newton iteration failed (implicit method; counted among solver.rejectedSteps) since initialization"),
    out(248, "reel.speed", Type::Real("m/s"), |o, _| Value::Real(o.reel_speed), "Payout speed at the reel, positive paying out: the applied reel.rate (zero once retrieval stops at reel.minLength), or the state of a tension-mode reel"),
];

/// The scalar outputs as rows.
pub(super) fn scalar_outputs() -> Vec<R> {
    SCALAR_OUTPUTS.iter().map(OutputSpec::row).collect()
}

/// The outputs of the two ends: positions, velocities, attitudes and rates.
#[rustfmt::skip]
pub(super) fn end_outputs() -> Vec<R> {
    let mut rows = Vec::new();
    for e in End::BOTH {
        let (end, i) = (e.prefix(), e.index());
        let base = 226 + 6 * i as u32;
        for (k, axis) in AXES.iter().enumerate() {
            rows.push(real(base + k as u32, format!("{end}.position.{axis}"), "m", |o, j| Value::Real(o.ends.0[j / 3].position[j % 3]),
                format!("Position of {end}, {axis} (ECI; ground frame under uniform gravity)")).at(at(i, k)));
            rows.push(real(base + 3 + k as u32, format!("{end}.velocity.{axis}"), "m/s", |o, j| Value::Real(o.ends.0[j / 3].velocity[j % 3]),
                format!("Velocity of {end}, {axis} (ECI; ground frame under uniform gravity)")).at(at(i, k)));
        }
        let base = 249 + 7 * i as u32;
        for (k, c) in ["w", "x", "y", "z"].into_iter().enumerate() {
            rows.push(real(base + k as u32, format!("{end}.attitude.{c}"), "1", |o, j| Value::Real(o.ends.0[j / 4].attitude[j % 4]),
                format!("Attitude quaternion of {end}, component {c}: body axes to the CM's orbital frame (radial, along-track, normal), w >= 0; 1, 0, 0, 0 for a point mass")).at(4 * i + k));
        }
        for (k, axis) in AXES.iter().enumerate() {
            rows.push(real(base + 4 + k as u32, format!("{end}.rate.{axis}"), "rad/s", |o, j| Value::Real(o.ends.0[j / 3].rate[j % 3]),
                format!("Absolute angular velocity of {end}, body axis {axis} (what a gyro measures); 0 for a point mass")).at(at(i, k)));
        }
    }
    rows
}

/// The profiles along the tether: tension (203 to 213), B relative to A
/// (238 to 240) and the shape (263 to 295), as FMI 2.0's numbered scalars;
/// FMI 3.0's arrays of `profile.points` elements: `tension.profile` (334)
/// and the shape (335 to 337).
#[rustfmt::skip]
pub(super) fn profiles() -> Vec<R> {
    let mut rows = Vec::new();
    let tension = "Tension at equally spaced points of the unstretched arc length from A, both ends included (piecewise linear through segment-midpoint tensions)";
    for k in 0..PROFILE_POINTS {
        rows.push(real(203 + k as u32, format!("tension.profile[{}]", k + 1), "N", |o, k| Value::Real(element(&o.tension_profile, k)),
            format!("Tension at {}% of the unstretched arc length from A (piecewise linear through segment-midpoint tensions)", 10 * k)).at(k).fmi2_only());
    }
    rows.push(R::output_array(334, "tension.profile", Type::Real("N"), PROFILE_POINTS_VR, profile_points,
        |o, k| Value::Real(element(&o.tension_profile, k))).describe(tension));
    for (c, axis) in ORBITAL_AXES.iter().enumerate() {
        rows.push(real(238 + c as u32, format!("relative.{axis}"), "m", |o, c| Value::Real(o.relative[c]),
            format!("B relative to A in the system CM's orbital frame: {axis}")).at(c));
        for k in 0..PROFILE_POINTS {
            let vr = 263 + (PROFILE_POINTS * c + k) as u32;
            rows.push(real(vr, format!("shape.{axis}[{}]", k + 1), "m", |o, i| Value::Real(shape(o, i % PROFILE_POINTS, i / PROFILE_POINTS)),
                format!("Tether shape: {axis} position, in the CM's orbital frame, of the point at {}% of the unstretched arc length from A, relative to the tether's end at A (piecewise linear between nodes)", 10 * k))
                .at(PROFILE_POINTS * c + k).fmi2_only());
        }
    }
    let get: [fn(&Outputs, usize) -> Value; 3] = [
        |o, k| Value::Real(shape(o, k, 0)),
        |o, k| Value::Real(shape(o, k, 1)),
        |o, k| Value::Real(shape(o, k, 2)),
    ];
    for (c, axis) in ORBITAL_AXES.iter().enumerate() {
        rows.push(R::output_array(335 + c as u32, format!("shape.{axis}"), Type::Real("m"), PROFILE_POINTS_VR, profile_points, get[c])
            .describe(format!("Tether shape: {axis} positions, in the CM's orbital frame, of the points of tension.profile, relative to the tether's end at A (piecewise linear between nodes)")));
    }
    rows
}

/// Value reference of `profile.points`.
const PROFILE_POINTS_VR: u32 = 77;
/// Value reference of `modes.count`.
const MODES_COUNT_VR: u32 = 78;

fn profile_points(s: &Settings) -> usize {
    s.params.outputs.profile_points()
}

fn modes_count(s: &Settings) -> usize {
    s.params.analysis.modes_count()
}

/// Element `k` of an output array; 0 beyond its end (the FMI 2.0 numbered
/// scalars read the first 11 of arrays that FMI 3.0 may make shorter).
fn element<T: Copy + Default>(values: &[T], k: usize) -> T {
    values.get(k).copied().unwrap_or_default()
}

/// Component `c` of shape point `k` (m); 0 beyond the points.
fn shape(o: &Outputs, k: usize, c: usize) -> f64 {
    o.shape.get(k).map_or(0.0, |p| p[c])
}

/// The lowest modes of the linear analysis (296 to 330) as FMI 2.0's
/// numbered scalars, and FMI 3.0's arrays of `modes.count` elements (338
/// to 341).
#[rustfmt::skip]
pub(super) fn modes() -> Vec<R> {
    let kinds: Vec<String> = Kind::ALL.iter().map(|k| format!("{} {}", *k as i32, k.label())).collect();
    let kinds = kinds.join(", ");
    let mut rows = Vec::new();
    for k in 0..MODES {
        let nth = k + 1;
        rows.push(real(296 + k as u32, format!("modes.period[{nth}]"), "s", |o, k| Value::Real(element(&o.modes.period, k)),
            format!("Undamped natural period 2 pi / abs(lambda) of mode {nth} of the linear analysis, slowest first; 0: not available")).at(k).fmi2_only());
        rows.push(real(304 + k as u32, format!("modes.damping[{nth}]"), "1", |o, k| Value::Real(element(&o.modes.damping, k)),
            format!("Damping ratio -Re(lambda) / abs(lambda) of mode {nth} (1 or more: overdamped, negative: divergent)")).at(k).fmi2_only());
        rows.push(R::output(312 + k as u32, format!("modes.kind[{nth}]"), Type::Integer, |o, k| Value::Integer(element(&o.modes.kind, k)))
            .describe(format!("Class of mode {nth}, from its shape: {kinds}")).at(k).fmi2_only());
        rows.push(R::output(320 + k as u32, format!("modes.order[{nth}]"), Type::Integer, |o, k| Value::Integer(element(&o.modes.order, k)))
            .describe(format!("Rank of mode {nth} by frequency within its class (lateral in-plane 2 is the second in-plane string mode; longitudinal 1 is the bounce); 0: not available")).at(k).fmi2_only());
    }
    rows.extend([
        R::output_array(338, "modes.period", Type::Real("s"), MODES_COUNT_VR, modes_count, |o, k| Value::Real(element(&o.modes.period, k)))
            .describe("Undamped natural periods 2 pi / abs(lambda) of the modes of the linear analysis, slowest first; 0: not available"),
        R::output_array(339, "modes.damping", Type::Real("1"), MODES_COUNT_VR, modes_count, |o, k| Value::Real(element(&o.modes.damping, k)))
            .describe("Damping ratios -Re(lambda) / abs(lambda) of the modes of modes.period (1 or more: overdamped, negative: divergent)"),
        R::output_array(340, "modes.kind", Type::Integer, MODES_COUNT_VR, modes_count, |o, k| Value::Integer(element(&o.modes.kind, k)))
            .describe(format!("Classes of the modes of modes.period, from their shapes: {kinds}")),
        R::output_array(341, "modes.order", Type::Integer, MODES_COUNT_VR, modes_count, |o, k| Value::Integer(element(&o.modes.order, k)))
            .describe("Ranks of the modes of modes.period by frequency within their class; 0: not available"),
    ]);
    rows.extend([
        real(328, "modes.fastestPeriod", "s", |o, _| Value::Real(o.modes.fastest_period),
            "Period of the fastest mode of the linear analysis (the fastest axial wave of the mesh): exact up to 5 segments, beyond a block-Gershgorin bound of the chain, short by up to (pi / (2 N))^2 (3e-3 at 20 segments; the exported model has the exact value); 0: not available"),
        real(329, "modes.explicitStep", "s", |o, _| Value::Real(o.modes.explicit_step),
            "Largest step of the explicit integrator (Dormand-Prince 5(4)) that is stable on every decaying mode of the linear analysis: seed 002 eq. 8 for this system; 0: not available"),
        real(330, "modes.time", "s", |o, _| Value::Real(o.modes.time),
            "Time of the operating point of the last linear analysis"),
    ]);
    rows
}
