//! The parameter rows of Tether's variable table: value references 1 to 99.
//! The defaults are [`Params::default`]'s; the ranges are what the model
//! supports. Rows of the end bodies are generated per end from one row
//! each, with both ends' value references.

use super::{Settings, R};
use crate::model::params::{GravityModel, Method, MAX_SEGMENTS};
use fmu_core::table::ParameterSpec;
use fmu_core::{Range, Type, Value};
use std::f64::consts::{FRAC_PI_2, PI};

type Get = fn(&Settings, usize) -> Value;
type Set = fn(&mut Settings, usize, Value);

/// The accessors of a Real field of the parameters.
macro_rules! real {
    ($($field:tt)+) => {
        (
            (|s: &Settings, _| Value::Real(s.params.$($field)+)) as Get,
            (|s: &mut Settings, _, v: Value| s.params.$($field)+ = v.real()) as Set,
        )
    };
}

/// The accessors of a Boolean field of the parameters.
macro_rules! boolean {
    ($($field:tt)+) => {
        (
            (|s: &Settings, _| Value::Boolean(s.params.$($field)+)) as Get,
            (|s: &mut Settings, _, v: Value| s.params.$($field)+ = v.boolean()) as Set,
        )
    };
}

/// A Real parameter (a row of a data table).
const fn real(
    vr: u32,
    name: &'static str,
    unit: &'static str,
    range: Range,
    access: (Get, Set),
    description: &'static str,
) -> ParameterSpec<Settings> {
    ParameterSpec::real(vr, name, unit, range, access, description)
}

/// A Boolean parameter.
fn boolean(vr: u32, name: &str, (get, set): (Get, Set), description: &str) -> R {
    R::parameter(vr, name, Type::Boolean, get, set).describe(description)
}

/// An Integer-valued parameter whose values are `1..=n` modes, as an FMI
/// Integer or Enumeration.
fn mode(vr: u32, name: &str, ty: Type, n: f64, (get, set): (Get, Set), description: &str) -> R {
    R::parameter(vr, name, ty, get, set)
        .range(Range::closed(1.0, n))
        .describe(description)
}

/// The Real parameters of the system, as data: value reference, name,
/// unit, supported range, accessors, meaning.
#[rustfmt::skip]
const REALS: &[ParameterSpec<Settings>] = &[
    real(1, "planet.mu", "m3/s2", Range::positive(1e22), real!(physics.planet.mu), "Gravitational parameter"),
    real(2, "planet.radius", "m", Range::positive(1e9), real!(physics.planet.radius), "Equatorial radius"),
    real(3, "planet.J2", "1", Range::symmetric(0.1), real!(physics.planet.j2), "Oblateness coefficient J2; 0 switches it off"),
    real(4, "planet.rotationRate", "rad/s", Range::symmetric(1e-2), real!(physics.planet.rotation_rate), "Planet rotation rate, for the co-rotating atmosphere and magnetic field"),
    real(6, "gravity.g", "m/s2", Range::non_negative(1e3), real!(physics.gravity.g), "Uniform gravity (uniform model only)"),
    real(7, "orbit.altitude", "m", Range::positive(1e9), real!(physics.orbit.altitude), "Perigee altitude above a sphere of planet.radius of the CM's orbit (A's orbit when endA.fixed)"),
    real(8, "orbit.eccentricity", "1", Range::right_open(0.0, 1.0), real!(physics.orbit.eccentricity), "Orbit eccentricity"),
    real(9, "orbit.inclination", "rad", Range::closed(0.0, PI), real!(physics.orbit.inclination), "Orbit inclination"),
    real(10, "orbit.raan", "rad", Range::symmetric(10.0), real!(physics.orbit.raan), "Right ascension of the ascending node"),
    real(11, "orbit.argPerigee", "rad", Range::symmetric(10.0), real!(physics.orbit.arg_perigee), "Argument of perigee"),
    real(12, "orbit.trueAnomaly", "rad", Range::symmetric(10.0), real!(physics.orbit.true_anomaly), "True anomaly of the CM (of A when fixed) at t = 0"),
    real(16, "tether.length", "m", Range::positive(1e8), real!(physics.tether.length), "Initial unstretched deployed length"),
    real(17, "tether.EA", "N", Range::positive(1e13), real!(physics.tether.material.ea), "Axial stiffness"),
    real(18, "tether.linearDensity", "kg/m", Range::positive(1e4), real!(physics.tether.linear_density), "Mass per unstretched length"),
    real(19, "tether.damping", "N.s", Range::non_negative(1e13), real!(physics.tether.material.damping), "Kelvin-Voigt coefficient: damping tension = damping * d(strain)/dt. Default: damping/EA = 2e-3 s, the material time constant of seed 002's Kevlar (Ka l / (Ke l)), a loss factor of about 0.013 at 1 Hz as measured for aramid fibre"),
    real(21, "init.pitch", "rad", Range::symmetric(FRAC_PI_2), real!(physics.initial.pitch), "Initial in-plane libration angle of the straight tether"),
    real(22, "init.roll", "rad", Range::symmetric(FRAC_PI_2), real!(physics.initial.roll), "Initial out-of-plane libration angle of the straight tether"),
    real(23, "init.pitchRate", "rad/s", Range::symmetric(1.0), real!(physics.initial.pitch_rate), "Initial pitch rate relative to the orbital frame"),
    real(24, "init.rollRate", "rad/s", Range::symmetric(1.0), real!(physics.initial.roll_rate), "Initial roll rate relative to the orbital frame"),
    real(29, "reel.minLength", "m", Range::positive(1e8), real!(reel.min_length), "Retrieval stops at this deployed length (a warning is logged once)"),
    real(30, "reel.segmentLength", "m", Range::non_negative(1e8), real!(reel.segment_length), "Unstretched length of segments inserted or removed at the reel; 0: (deployed length) / tether.segments"),
    real(31, "tether.kappa", "N", Range::non_negative(1e6), real!(physics.tether.material.kappa), "Low-tension coefficient of seed 001 eq. 1, strain = -(kappa/T)^2 + T/EA (wrinkles straightening at small tension); 0: bilinear law"),
    real(33, "tether.dragCoefficient", "1", Range::non_negative(10.0), real!(physics.tether.drag_coefficient), "Drag coefficient of the tether, on the velocity component normal to it (free-molecular cylinder: 2.2)"),
    real(34, "tether.diameter", "m", Range::non_negative(1.0), real!(physics.tether.diameter), "Tether diameter for drag (TSS-1: 2.5 mm)"),
    real(39, "magnetic.B0", "T", Range::non_negative(1.0), real!(physics.environment.magnetic.b0), "Dipole field strength at the magnetic equator on the planet's surface"),
    real(40, "magnetic.tilt", "rad", Range::closed(0.0, PI), real!(physics.environment.magnetic.tilt), "Dipole tilt from the spin axis"),
    real(41, "magnetic.tiltLongitude", "rad", Range::symmetric(10.0), real!(physics.environment.magnetic.tilt_longitude), "Inertial longitude of the dipole's northern end at t = 0; it turns with the planet"),
    real(42, "tether.breakingTension", "N", Range::non_negative(1e12), real!(physics.tether.breaking_tension), "Tension at which a segment severs (as TSS-1R's did); 0: unbreakable. Both pieces fly on with their bodies"),
    real(44, "reel.inertia", "kg", Range::positive(1e9), real!(reel.inertia), "Equivalent inertia of the reel referred to the tether exit, I_reel / r_reel^2 (tension mode): inertia * d(reel.speed)/dt = tension.A - reel.tensionCommand"),
    real(79, "reel.maxSpeed", "m/s", Range::positive(1e6), real!(reel.limits.max_speed), "Largest payout or retrieval speed of the tension-mode reel: its drive holds reel.speed within +-maxSpeed whatever the tether does (a cut or slack tether is reeled in at this speed at most). Rate mode follows reel.rate as commanded"),
    real(80, "reel.maxAcceleration", "m/s2", Range::positive(1e6), real!(reel.limits.max_acceleration), "Largest payout acceleration of the tension-mode reel, either way: d(reel.speed)/dt = (tension.A - reel.tensionCommand) / reel.inertia, limited to +-maxAcceleration"),
];

/// The largest `profile.points`: a point every 0.1% of the tether.
const MAX_PROFILE_POINTS: f64 = 1001.0;
/// The largest `modes.count`: up to 48 modes the deflated Krylov-Schur
/// path's results are checked against the dense decomposition, at 20, 100
/// and 400 segments (`analysis::modes` tests); 48 modes cost about 1 s of
/// analysis at 400 segments (docs/linear-analysis.md).
const MAX_MODES: f64 = 48.0;

/// The planet, gravity, orbit, tether, initial state, solver, reel,
/// environment and breaking parameters.
#[rustfmt::skip]
pub(super) fn system() -> Vec<R> {
    let mut rows: Vec<R> = REALS.iter().map(ParameterSpec::row).collect();
    rows.extend([
        mode(5, "gravity.model", Type::Enumeration("GravityModel"), 2.0, (
            |s, _| Value::Integer(s.params.physics.gravity.model as i32),
            |s, _, v| s.params.physics.gravity.model = if v.integer() == 2 { GravityModel::Uniform } else { GravityModel::Central },
        ), "Gravity field: central (1) or uniform (2)"),
        boolean(15, "endA.fixed", boolean!(physics.a_fixed), "A follows its unperturbed path: its Kepler orbit (central) or the origin (uniform)"),
        R::parameter(20, "tether.segments", Type::Integer,
            |s, _| Value::Integer(s.params.physics.tether.segments), |s, _, v| s.params.physics.tether.segments = v.integer())
            .range(Range::closed(1.0, f64::from(MAX_SEGMENTS)))
            .describe("Number of segments at t = 0; deployment may insert or remove segments (output segments)"),
        boolean(25, "init.deployUp", boolean!(physics.initial.deploy_up), "B starts above A (true) or below"),
        boolean(26, "init.equilibriumStretch", boolean!(physics.initial.equilibrium_stretch), "Segments start at the stretch of the relative equilibrium on the local vertical; false: unstretched"),
        mode(27, "solver.method", Type::Enumeration("SolverMethod"), 2.0, (
            |s, _| Value::Integer(match s.params.solver.method { Method::Implicit => 1, Method::Explicit => 2 }),
            |s, _, v| s.params.solver.method = if v.integer() == 2 { Method::Explicit } else { Method::Implicit },
        ), "Integrator: implicit (1, SDIRK4) or explicit (2, Dormand-Prince 5(4))"),
        real(28, "solver.relTol", "1", Range::closed(1e-12, 1e-2), real!(solver.rel_tol), "Relative tolerance of the integrator; a tolerance given by the importer when it sets up the experiment takes precedence").tunable().row(),
        mode(32, "atmosphere.model", Type::Integer, 2.0, (
            |s, _| Value::Integer(if s.params.physics.environment.exponential_atmosphere { 2 } else { 1 }),
            |s, _, v| s.params.physics.environment.exponential_atmosphere = v.integer() == 2,
        ), "Atmosphere for aerodynamic drag: none (1) or exponential (2, Vallado table 8-4 after CIRA-72, co-rotating). An Integer rather than an FMI Enumeration so that every importer can set it (OSP libcosim ignores Enumeration variables)"),
        mode(43, "reel.mode", Type::Integer, 2.0, (
            |s, _| Value::Integer(if s.params.reel.tension_mode { 2 } else { 1 }),
            |s, _, v| s.params.reel.tension_mode = v.integer() == 2,
        ), "Reel drive: rate (1, the payout follows reel.rate) or tension (2, reel.tensionCommand brakes the payout, whose speed is a state; the initial speed is reel.rate's value at initialization). An Integer rather than an FMI Enumeration so that every importer can set it (OSP libcosim ignores Enumeration variables)"),
        R::parameter(71, "solver.maxSteps", Type::Integer,
            |s, _| Value::Integer(s.params.solver.max_steps), |s, _, v| s.params.solver.max_steps = v.integer())
            .range(Range::closed(0.0, 1e9))
            .tunable()
            .describe("Internal step attempts (accepted or rejected) allowed in one communication step before it gives up with a discard status; 0: automatic, 2e6 / (number of nodes) but at least 500 (90 909 for 20 segments), which bounds a hopeless step to seconds of CPU at any mesh size"),
        boolean(72, "analysis.modes", boolean!(analysis.modes), "Linear analysis at initialization (and every analysis.interval): the modes of the simulated equations linearised about the current state in the CM orbital frame, outputs modes.*; off by default (it costs about 3.5 ms at 20 segments, 70 ms at 1000)"),
        real(73, "analysis.interval", "s", Range::non_negative(1e9), real!(analysis.interval), "Simulated time between linear analyses after initialization, at the first communication point at or after each interval (the modes then follow a deployment); 0: at initialization only").tunable().row(),
        R::structural(77, "profile.points",
            |s, _| Value::Integer(s.params.outputs.profile_points), |s, _, v| s.params.outputs.profile_points = v.integer())
            .range(Range::closed(2.0, MAX_PROFILE_POINTS))
            .describe("FMI 3.0: points of the arrays tension.profile and shape.*, equally spaced along the unstretched arc length from A to B, both ends included (11: every 10%); set in Configuration Mode. FMI 2.0 has 11, as the numbered outputs tension.profile[1] to [11]"),
        R::structural(78, "modes.count", 
            |s, _| Value::Integer(s.params.analysis.modes_count), |s, _, v| s.params.analysis.modes_count = v.integer())
            .range(Range::closed(1.0, MAX_MODES))
            .describe("FMI 3.0: modes of the linear analysis in the arrays modes.period, modes.damping, modes.kind and modes.order, slowest first; set in Configuration Mode. FMI 2.0 has 8, as the numbered outputs modes.period[1] to [8]"),
        boolean(76, "init.trim", boolean!(physics.initial.trim), "Start at the relative equilibrium under the initial inputs, found by a Newton solve of the model's own equations in the CM orbital frame: the shape curved by the electrodynamic force of tether.current or by drag, the rigid bodies' attitudes, a tension-mode reel's length at which the tether pulls reel.tensionCommand. If it does not converge (or reel.rate pays out), a warning and the start of init.equilibriumStretch"),
        R::text(74, "analysis.exportFile", |s| &s.params.analysis.export_file, |s, v| s.params.analysis.export_file = v.to_owned())
            .tunable()
            .describe("MAT-file (MATLAB Level 5: MATLAB load, scipy.io.loadmat) to write the linear model to at analysis.exportTime: A, B, C, D, the names and units of states, inputs and outputs, the operating point and the eigenvalues (docs/linear-analysis.md); empty: none. A path that cannot be written fails the call with an error status"),
        real(75, "analysis.exportTime", "s", Range::non_negative(1e12), real!(analysis.export_time), "When the linear model is written to analysis.exportFile: at the first communication point at or after this time, or at initialization when it is not after the start time").tunable().row(),

    ]);
    rows
}

/// The value references of a per-end row: `[endA, endB]`.
type Vrs = [u32; 2];

/// The index of a row of a per-end family of vector components: end `e`
/// (0 A, 1 B), component `k`.
const fn at(e: usize, k: usize) -> usize {
    e + 2 * k
}

/// The end and component of an index made by [`at`].
const fn end_and_component(i: usize) -> (usize, usize) {
    (i % 2, i / 2)
}

/// One Real row per end.
fn per_end(
    vrs: Vrs,
    field: &str,
    unit: &'static str,
    range: Range,
    (get, set): (Get, Set),
    describe: [&str; 2],
) -> Vec<R> {
    (0..2)
        .map(|e| {
            let name = format!("{}.{field}", ["endA", "endB"][e]);
            R::parameter(vrs[e], name, Type::Real(unit), get, set)
                .range(range)
                .describe(describe[e])
                .at(e)
        })
        .collect()
}

/// One Real row per end and component: `names[k]` is the field of
/// component `k`, `vrs[e][k]` its value reference at end `e`.
fn per_end_component<const K: usize>(
    vrs: [[u32; K]; 2],
    names: [&str; K],
    unit: &'static str,
    range: impl Fn(usize) -> Range,
    (get, set): (Get, Set),
    describe: impl Fn(usize, usize) -> String,
) -> Vec<R> {
    let mut rows = Vec::new();
    for (e, end) in ["endA", "endB"].into_iter().enumerate() {
        for (k, name) in names.iter().enumerate() {
            rows.push(
                R::parameter(
                    vrs[e][k],
                    format!("{end}.{name}"),
                    Type::Real(unit),
                    get,
                    set,
                )
                .range(range(k))
                .describe(describe(e, k))
                .at(at(e, k)),
            );
        }
    }
    rows
}

/// The end bodies' parameters: mass, drag and the rigid body.
#[rustfmt::skip]
pub(super) fn end_bodies() -> Vec<R> {
    let mut rows = per_end([13, 14], "mass", "kg", Range::positive(1e12), (
        |s, e| Value::Real(s.params.physics.ends.0[e].mass),
        |s, e, v| s.params.physics.ends.0[e].mass = v.real(),
    ), ["Mass of A at t = 0, including tether still on its reel", "Mass of B"]);
    rows.extend(per_end([35, 37], "dragCoefficient", "1", Range::non_negative(10.0), (
        |s, e| Value::Real(s.params.physics.ends.0[e].drag_coefficient),
        |s, e, v| s.params.physics.ends.0[e].drag_coefficient = v.real(),
    ), ["Drag coefficient of A", "Drag coefficient of B"]));
    rows.extend(per_end([36, 38], "dragArea", "m2", Range::non_negative(1e6), (
        |s, e| Value::Real(s.params.physics.ends.0[e].drag_area),
        |s, e, v| s.params.physics.ends.0[e].drag_area = v.real(),
    ), ["Drag reference area of A; 0: no drag on A", "Drag reference area of B; 0: no drag on B"]));
    for (e, vr) in [(0, 45), (1, 58)] {
        let end = ["endA", "endB"][e];
        rows.push(R::parameter(vr, format!("{end}.rigid"), Type::Boolean,
            |s, e| Value::Boolean(s.params.physics.ends.0[e].body.rigid),
            |s, e, v| s.params.physics.ends.0[e].body.rigid = v.boolean())
            .describe(format!("{end} is a rigid body with attitude (inertia, tether attachment offset, gravity-gradient torque, torque inputs) instead of a point mass"))
            .at(e));
    }
    let axes = ["x", "y", "z"];
    rows.extend(per_end_component([[46, 47, 48, 49, 50, 51], [59, 60, 61, 62, 63, 64]],
        ["inertia.xx", "inertia.yy", "inertia.zz", "inertia.xy", "inertia.xz", "inertia.yz"], "kg.m2",
        |k| if k < 3 { Range::positive(1e15) } else { Range::symmetric(1e15) },
        (|s, i| { let (e, k) = end_and_component(i); Value::Real(s.params.physics.ends.0[e].body.inertia[k]) },
         |s, i, v| { let (e, k) = end_and_component(i); s.params.physics.ends.0[e].body.inertia[k] = v.real() }),
        |e, k| {
            let end = ["endA", "endB"][e];
            match k {
                0..=2 => format!("Moment of inertia of {end} about its centre of mass, body axis {} (default: the seed-001 Table 1 value)", axes[k]),
                _ => {
                    let pair = ["x, y", "x, z", "y, z"][k - 3];
                    format!("Product of inertia of {end}: the ({pair}) entry of its inertia tensor (-sum m {})", pair.replace(", ", " "))
                }
            }
        }));
    let holder = ["10 m for the orbiter", "0.75 m for the subsatellite"];
    rows.extend(per_end_component([[52, 53, 54], [65, 66, 67]], ["attachment.x", "attachment.y", "attachment.z"], "m",
        |_| Range::symmetric(1e4),
        (|s, i| { let (e, k) = end_and_component(i); Value::Real(s.params.physics.ends.0[e].body.attachment[k]) },
         |s, i, v| { let (e, k) = end_and_component(i); s.params.physics.ends.0[e].body.attachment[k] = v.real() }),
        |e, k| format!("Tether attachment point of {} from its centre of mass, body axis {} (seed 001 Table 1: {})", ["endA", "endB"][e], axes[k], holder[e])));
    rows.extend(per_end_component([[55, 56, 57], [68, 69, 70]], ["initialRate.x", "initialRate.y", "initialRate.z"], "rad/s",
        |_| Range::symmetric(10.0),
        (|s, i| { let (e, k) = end_and_component(i); Value::Real(s.params.physics.ends.0[e].body.initial_rate[k]) },
         |s, i, v| { let (e, k) = end_and_component(i); s.params.physics.ends.0[e].body.initial_rate[k] = v.real() }),
        |e, k| format!("Initial angular rate of {} relative to the orbital frame, body axis {}; the body starts aligned with the CM's orbital frame (x radial, y along-track, z normal)", ["endA", "endB"][e], axes[k])));
    rows
}
