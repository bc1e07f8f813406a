//! Model parameters: one table gives each parameter's name, unit, default,
//! supported range and meaning. The FMI variable table, the validation at
//! initialisation and the documentation are all generated from it.

use std::f64::consts::FRAC_PI_2;

/// Gravity field model (`gravity.model`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GravityModel {
    /// Point-mass Earth `mu / r^2`, plus J2 when `planet.J2` is not zero.
    Central = 1,
    /// Constant `g` along -z of a ground frame.
    Uniform = 2,
}

/// Integrator (`solver.method`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolverMethod {
    /// SDIRK4, L-stable, block-tridiagonal Newton.
    Implicit = 1,
    /// Dormand-Prince 5(4).
    Explicit = 2,
}

/// All parameters, in SI units.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// Gravitational parameter (m^3/s^2).
    pub planet_mu: f64,
    /// Equatorial radius (m).
    pub planet_radius: f64,
    /// Oblateness coefficient (1).
    pub planet_j2: f64,
    /// Planet rotation rate (rad/s).
    pub planet_rotation_rate: f64,
    pub gravity_model: GravityModel,
    /// Uniform gravity (m/s^2).
    pub gravity_g: f64,
    /// Perigee altitude of the CM's (A's when fixed) orbit (m).
    pub orbit_altitude: f64,
    pub orbit_eccentricity: f64,
    /// Inclination (rad).
    pub orbit_inclination: f64,
    /// Right ascension of the ascending node (rad).
    pub orbit_raan: f64,
    /// Argument of perigee (rad).
    pub orbit_arg_perigee: f64,
    /// True anomaly at t = 0 (rad).
    pub orbit_true_anomaly: f64,
    /// Mass of A at t = 0, including tether on its reel (kg).
    pub end_a_mass: f64,
    /// Mass of B (kg).
    pub end_b_mass: f64,
    /// A follows its unperturbed path.
    pub end_a_fixed: bool,
    /// Deployed unstretched length at t = 0 (m).
    pub tether_length: f64,
    /// Axial stiffness (N).
    pub tether_ea: f64,
    /// Mass per unstretched length (kg/m).
    pub tether_linear_density: f64,
    /// Kelvin-Voigt coefficient (N s).
    pub tether_damping: f64,
    /// Low-tension coefficient of seed 001 eq. 1 (N); 0: bilinear law.
    pub tether_kappa: f64,
    /// Drag from the exponential atmosphere is on.
    pub atmosphere_exponential: bool,
    /// Tether drag coefficient (1) and diameter (m).
    pub tether_drag_coefficient: f64,
    pub tether_diameter: f64,
    /// End-body drag coefficients (1) and reference areas (m^2).
    pub end_a_drag_coefficient: f64,
    pub end_a_drag_area: f64,
    pub end_b_drag_coefficient: f64,
    pub end_b_drag_area: f64,
    /// Dipole field at the magnetic equator on the surface (T), its tilt
    /// from the spin axis and the inertial longitude of its northern end at
    /// t = 0 (rad).
    pub magnetic_b0: f64,
    pub magnetic_tilt: f64,
    pub magnetic_tilt_longitude: f64,
    /// Breaking tension (N); 0: unbreakable.
    pub tether_breaking_tension: f64,
    /// Segments at t = 0.
    pub tether_segments: i32,
    /// Initial in-plane libration angle (rad).
    pub init_pitch: f64,
    /// Initial out-of-plane libration angle (rad).
    pub init_roll: f64,
    /// Initial pitch rate relative to the orbital frame (rad/s).
    pub init_pitch_rate: f64,
    /// Initial roll rate relative to the orbital frame (rad/s).
    pub init_roll_rate: f64,
    pub init_deploy_up: bool,
    pub init_equilibrium_stretch: bool,
    pub solver_method: SolverMethod,
    /// Internal step attempts allowed in one communication step; 0: automatic
    /// ([`automatic_max_steps`]). Tunable.
    pub solver_max_steps: i32,
    /// Relative tolerance (1); tunable.
    pub solver_rel_tol: f64,
    /// Retrieval stops at this deployed length (m).
    pub reel_min_length: f64,
    /// Unstretched length of the segments inserted at the reel (m); 0 means
    /// `tether.length / tether.segments`.
    pub reel_segment_length: f64,
    /// The reel is driven by `reel.tensionCommand` (payout speed a state)
    /// instead of `reel.rate`.
    pub reel_tension_mode: bool,
    /// Equivalent inertia of the reel referred to the tether exit (kg).
    pub reel_inertia: f64,
    /// Rigid-body descriptions of A and B.
    pub end_a_body: BodyParams,
    pub end_b_body: BodyParams,
}

/// The rigid-body parameters of one end body (`endA.*`, `endB.*`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BodyParams {
    /// The body is rigid (with attitude) rather than a point mass.
    pub rigid: bool,
    /// Inertia tensor about the centre of mass, body axes (kg m^2):
    /// `xx, yy, zz, xy, xz, yz` (the products of inertia are the matrix's
    /// off-diagonal entries, so `I_xy = -sum m x y`).
    pub inertia: [f64; 6],
    /// Tether attachment point from the centre of mass, body axes (m).
    pub attachment: [f64; 3],
    /// Initial body rates relative to the orbital frame, body axes (rad/s).
    pub initial_rate: [f64; 3],
}

impl BodyParams {
    /// The inertia tensor as a matrix (kg m^2).
    pub fn inertia_matrix(&self) -> nalgebra::Matrix3<f64> {
        let [xx, yy, zz, xy, xz, yz] = self.inertia;
        nalgebra::Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
    }

    /// Physical-inertia check: positive definite, and each principal
    /// moment at most the sum of the other two (a real mass distribution).
    fn check(&self, end: &str) -> Option<String> {
        if !self.inertia.iter().all(|x| x.is_finite()) {
            // Already reported by the range check; an eigen-decomposition of
            // non-finite entries would not converge.
            return None;
        }
        let m = self.inertia_matrix();
        let mut eig: Vec<f64> = m.symmetric_eigenvalues().iter().copied().collect();
        eig.sort_by(f64::total_cmp);
        let (a, b, c) = (eig[0], eig[1], eig[2]);
        let [xx, yy, zz, xy, xz, yz] = self.inertia;
        let listed = format!(
            "{end}.inertia.xx = {}, .yy = {}, .zz = {}, .xy = {}, .xz = {}, .yz = {} kg.m2",
            format_real(xx),
            format_real(yy),
            format_real(zz),
            format_real(xy),
            format_real(xz),
            format_real(yz)
        );
        if a.is_nan() || a <= 0.0 {
            Some(format!("{listed} is not positive definite (principal moments {a:e}, {b:e}, {c:e}); allowed: a positive definite tensor"))
        } else if c > (a + b) * (1.0 + 1e-9) {
            Some(format!("{listed} has principal moments {a:e}, {b:e}, {c:e}: the largest exceeds the sum of the other two, which no mass distribution gives; allowed: I3 <= I1 + I2"))
        } else {
            None
        }
    }
}

/// Value of a parameter, by FMI type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    /// An enumeration item (the FMI Integer representation).
    Enumeration(i32),
}

/// The FMI type of a parameter, for the variable table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    /// With the name of its enumeration type.
    Enumeration(&'static str),
}

/// The supported range of a numeric parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub min: f64,
    pub max: f64,
    /// `min` itself is excluded.
    pub min_open: bool,
    /// `max` itself is excluded.
    pub max_open: bool,
}

impl Range {
    const fn closed(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_open: false,
            max_open: false,
        }
    }
    const fn positive(max: f64) -> Self {
        Self {
            min: 0.0,
            max,
            min_open: true,
            max_open: false,
        }
    }
    const fn non_negative(max: f64) -> Self {
        Self::closed(0.0, max)
    }

    /// True when `x` is finite and inside the range.
    pub fn contains(&self, x: f64) -> bool {
        let lo = if self.min_open {
            x > self.min
        } else {
            x >= self.min
        };
        let hi = if self.max_open {
            x < self.max
        } else {
            x <= self.max
        };
        x.is_finite() && lo && hi
    }

    /// Interval notation, e.g. `(0, 1e+12]`.
    pub fn describe(&self) -> String {
        format!(
            "{}{}, {}{}",
            if self.min_open { '(' } else { '[' },
            format_real(self.min),
            format_real(self.max),
            if self.max_open { ')' } else { ']' }
        )
    }
}

/// Plain notation for moderate magnitudes (`-5`, `0.25`, `300000`),
/// exponent notation otherwise (`3.986004418e14`, `1e-12`).
pub fn format_real(x: f64) -> String {
    if x == 0.0 || (1e-4..1e7).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// One row of the parameter table.
pub struct ParamSpec {
    /// FMI name (structured convention).
    pub name: &'static str,
    pub kind: Kind,
    /// Unit name, declared in the unit definitions ("" for none).
    pub unit: &'static str,
    pub default: Value,
    /// Supported range (numeric kinds; booleans ignore it).
    pub range: Range,
    /// Settable at communication points.
    pub tunable: bool,
    pub description: &'static str,
    pub get: fn(&Params) -> Value,
    pub set: fn(&mut Params, Value),
}

fn real(v: Value) -> f64 {
    match v {
        Value::Real(x) => x,
        Value::Integer(i) | Value::Enumeration(i) => i as f64,
        Value::Boolean(b) => f64::from(u8::from(b)),
    }
}
fn int(v: Value) -> i32 {
    match v {
        Value::Integer(i) | Value::Enumeration(i) => i,
        Value::Real(x) => x as i32,
        Value::Boolean(b) => i32::from(b),
    }
}
fn boolean(v: Value) -> bool {
    match v {
        Value::Boolean(b) => b,
        Value::Integer(i) | Value::Enumeration(i) => i != 0,
        Value::Real(x) => x != 0.0,
    }
}

macro_rules! real_param {
    ($name:literal, $field:ident, $unit:literal, $default:expr, $range:expr, $tunable:expr, $desc:literal) => {
        ParamSpec {
            name: $name,
            kind: Kind::Real,
            unit: $unit,
            default: Value::Real($default),
            range: $range,
            tunable: $tunable,
            description: $desc,
            get: |p| Value::Real(p.$field),
            set: |p, v| p.$field = real(v),
        }
    };
}
macro_rules! bool_param {
    ($name:literal, $field:ident, $default:expr, $desc:literal) => {
        ParamSpec {
            name: $name,
            kind: Kind::Boolean,
            unit: "",
            default: Value::Boolean($default),
            range: Range::closed(0.0, 1.0),
            tunable: false,
            description: $desc,
            get: |p| Value::Boolean(p.$field),
            set: |p, v| p.$field = boolean(v),
        }
    };
}

macro_rules! body_param {
    ($name:literal, $end:ident, $field:ident, $idx:literal, $unit:literal, $default:expr, $range:expr, $desc:literal) => {
        ParamSpec {
            name: $name,
            kind: Kind::Real,
            unit: $unit,
            default: Value::Real($default),
            range: $range,
            tunable: false,
            description: $desc,
            get: |p| Value::Real(p.$end.$field[$idx]),
            set: |p, v| p.$end.$field[$idx] = real(v),
        }
    };
}

/// The automatic budget of `solver.maxSteps`: internal step attempts
/// (accepted or not) per communication step for a state of `blocks`
/// 3-vector blocks: 2e6 node-attempts, never fewer than 500 attempts
/// (90 909 for the default 20 segments, 1996 for 1000). A communication
/// step of hundreds of seconds needs a few hundred at the default
/// tolerance. Measured (2 shared cores) until a hopeless step gives up:
/// about 1 s for the explicit integrator on a tether too stiff for it (200
/// segments, EA 1e13 N), 3 s for the implicit one stuck at microsecond
/// steps (1000 segments, EA 1e13 N), up to 17 s with the low-tension law,
/// whose every tension is a Newton solve.
pub fn automatic_max_steps(blocks: usize) -> u64 {
    (2_000_000 / blocks.max(1) as u64).max(500)
}

/// Largest supported segment count at t = 0.
pub const MAX_SEGMENTS: i32 = 100_000;

/// The parameter table, in the order of the FMI variable list.
pub static PARAMETERS: &[ParamSpec] = &[
    real_param!("planet.mu", planet_mu, "m3/s2", 3.986004418e14, Range::positive(1e22), false, "Gravitational parameter"),
    real_param!("planet.radius", planet_radius, "m", 6378137.0, Range::positive(1e9), false, "Equatorial radius"),
    real_param!("planet.J2", planet_j2, "1", 1.08262668e-3, Range::closed(-0.1, 0.1), false, "Oblateness coefficient J2; 0 switches it off"),
    real_param!("planet.rotationRate", planet_rotation_rate, "rad/s", 7.2921159e-5, Range::closed(-1e-2, 1e-2), false, "Planet rotation rate, for the co-rotating atmosphere and magnetic field"),
    ParamSpec {
        name: "gravity.model",
        kind: Kind::Enumeration("GravityModel"),
        unit: "",
        default: Value::Enumeration(1),
        range: Range::closed(1.0, 2.0),
        tunable: false,
        description: "Gravity field: central (1) or uniform (2)",
        get: |p| Value::Enumeration(p.gravity_model as i32),
        set: |p, v| {
            p.gravity_model = if int(v) == 2 { GravityModel::Uniform } else { GravityModel::Central }
        },
    },
    real_param!("gravity.g", gravity_g, "m/s2", 9.80665, Range::non_negative(1e3), false, "Uniform gravity (uniform model only)"),
    real_param!("orbit.altitude", orbit_altitude, "m", 300e3, Range::positive(1e9), false, "Perigee altitude above a sphere of planet.radius of the CM's orbit (A's orbit when endA.fixed)"),
    real_param!("orbit.eccentricity", orbit_eccentricity, "1", 0.0, Range { min: 0.0, max: 1.0, min_open: false, max_open: true }, false, "Orbit eccentricity"),
    real_param!("orbit.inclination", orbit_inclination, "rad", 0.497419, Range::closed(0.0, std::f64::consts::PI), false, "Orbit inclination"),
    real_param!("orbit.raan", orbit_raan, "rad", 0.0, Range::closed(-10.0, 10.0), false, "Right ascension of the ascending node"),
    real_param!("orbit.argPerigee", orbit_arg_perigee, "rad", 0.0, Range::closed(-10.0, 10.0), false, "Argument of perigee"),
    real_param!("orbit.trueAnomaly", orbit_true_anomaly, "rad", 0.0, Range::closed(-10.0, 10.0), false, "True anomaly of the CM (of A when fixed) at t = 0"),
    real_param!("endA.mass", end_a_mass, "kg", 1e5, Range::positive(1e12), false, "Mass of A at t = 0, including tether still on its reel"),
    real_param!("endB.mass", end_b_mass, "kg", 500.0, Range::positive(1e12), false, "Mass of B"),
    bool_param!("endA.fixed", end_a_fixed, false, "A follows its unperturbed path: its Kepler orbit (central) or the origin (uniform)"),
    real_param!("tether.length", tether_length, "m", 20e3, Range::positive(1e8), false, "Initial unstretched deployed length"),
    real_param!("tether.EA", tether_ea, "N", 1e5, Range::positive(1e13), false, "Axial stiffness"),
    real_param!("tether.linearDensity", tether_linear_density, "kg/m", 5e-3, Range::positive(1e4), false, "Mass per unstretched length"),
    real_param!("tether.damping", tether_damping, "N.s", 200.0, Range::non_negative(1e13), false, "Kelvin-Voigt coefficient: damping tension = damping * d(strain)/dt. Default: damping/EA = 2e-3 s, the material time constant of seed 002's Kevlar (Ka l / (Ke l)), a loss factor of about 0.013 at 1 Hz as measured for aramid fibre"),
    ParamSpec {
        name: "tether.segments",
        kind: Kind::Integer,
        unit: "",
        default: Value::Integer(20),
        range: Range::closed(1.0, MAX_SEGMENTS as f64),
        tunable: false,
        description: "Number of segments at t = 0; deployment may insert or remove segments (output segments)",
        get: |p| Value::Integer(p.tether_segments),
        set: |p, v| p.tether_segments = int(v),
    },
    real_param!("init.pitch", init_pitch, "rad", 0.0, Range::closed(-FRAC_PI_2, FRAC_PI_2), false, "Initial in-plane libration angle of the straight tether"),
    real_param!("init.roll", init_roll, "rad", 0.0, Range::closed(-FRAC_PI_2, FRAC_PI_2), false, "Initial out-of-plane libration angle of the straight tether"),
    real_param!("init.pitchRate", init_pitch_rate, "rad/s", 0.0, Range::closed(-1.0, 1.0), false, "Initial pitch rate relative to the orbital frame"),
    real_param!("init.rollRate", init_roll_rate, "rad/s", 0.0, Range::closed(-1.0, 1.0), false, "Initial roll rate relative to the orbital frame"),
    bool_param!("init.deployUp", init_deploy_up, true, "B starts above A (true) or below"),
    bool_param!("init.equilibriumStretch", init_equilibrium_stretch, true, "Segments start at the stretch of the relative equilibrium on the local vertical; false: unstretched"),
    ParamSpec {
        name: "solver.method",
        kind: Kind::Enumeration("SolverMethod"),
        unit: "",
        default: Value::Enumeration(1),
        range: Range::closed(1.0, 2.0),
        tunable: false,
        description: "Integrator: implicit (1, SDIRK4) or explicit (2, Dormand-Prince 5(4))",
        get: |p| Value::Enumeration(p.solver_method as i32),
        set: |p, v| {
            p.solver_method = if int(v) == 2 { SolverMethod::Explicit } else { SolverMethod::Implicit }
        },
    },
    real_param!("solver.relTol", solver_rel_tol, "1", 1e-6, Range::closed(1e-12, 1e-2), true, "Relative tolerance of the integrator; a tolerance given to fmi2SetupExperiment takes precedence"),
    real_param!("reel.minLength", reel_min_length, "m", 10.0, Range::positive(1e8), false, "Retrieval stops at this deployed length (a warning is logged once)"),
    real_param!("reel.segmentLength", reel_segment_length, "m", 0.0, Range::non_negative(1e8), false, "Unstretched length of segments inserted or removed at the reel; 0: (deployed length) / tether.segments"),
    real_param!(
        "tether.kappa",
        tether_kappa,
        "N",
        0.0,
        Range::non_negative(1e6),
        false,
        "Low-tension coefficient of seed 001 eq. 1, strain = -(kappa/T)^2 + T/EA (wrinkles straightening at small tension); 0: bilinear law"
    ),
    ParamSpec {
        name: "atmosphere.model",
        kind: Kind::Integer,
        unit: "",
        default: Value::Integer(1),
        range: Range::closed(1.0, 2.0),
        tunable: false,
        description: "Atmosphere for aerodynamic drag: none (1) or exponential (2, Vallado table 8-4 after CIRA-72, co-rotating). An Integer rather than an FMI Enumeration so that every importer can set it (OSP libcosim ignores Enumeration variables)",
        get: |p| Value::Integer(if p.atmosphere_exponential { 2 } else { 1 }),
        set: |p, v| p.atmosphere_exponential = int(v) == 2,
    },
    real_param!("tether.dragCoefficient", tether_drag_coefficient, "1", 2.2, Range::non_negative(10.0), false, "Drag coefficient of the tether, on the velocity component normal to it (free-molecular cylinder: 2.2)"),
    real_param!("tether.diameter", tether_diameter, "m", 2.5e-3, Range::non_negative(1.0), false, "Tether diameter for drag (TSS-1: 2.5 mm)"),
    real_param!("endA.dragCoefficient", end_a_drag_coefficient, "1", 2.2, Range::non_negative(10.0), false, "Drag coefficient of A"),
    real_param!("endA.dragArea", end_a_drag_area, "m2", 0.0, Range::non_negative(1e6), false, "Drag reference area of A; 0: no drag on A"),
    real_param!("endB.dragCoefficient", end_b_drag_coefficient, "1", 2.2, Range::non_negative(10.0), false, "Drag coefficient of B"),
    real_param!("endB.dragArea", end_b_drag_area, "m2", 0.0, Range::non_negative(1e6), false, "Drag reference area of B; 0: no drag on B"),
    real_param!("magnetic.B0", magnetic_b0, "T", 3.12e-5, Range::non_negative(1.0), false, "Dipole field strength at the magnetic equator on the planet's surface"),
    real_param!("magnetic.tilt", magnetic_tilt, "rad", 0.0, Range::closed(0.0, std::f64::consts::PI), false, "Dipole tilt from the spin axis"),
    real_param!("magnetic.tiltLongitude", magnetic_tilt_longitude, "rad", 0.0, Range::closed(-10.0, 10.0), false, "Inertial longitude of the dipole's northern end at t = 0; it turns with the planet"),
    real_param!("tether.breakingTension", tether_breaking_tension, "N", 0.0, Range::non_negative(1e12), false, "Tension at which a segment severs (as TSS-1R's did); 0: unbreakable. Both pieces fly on with their bodies"),
    ParamSpec {
        name: "reel.mode",
        kind: Kind::Integer,
        unit: "",
        default: Value::Integer(1),
        range: Range::closed(1.0, 2.0),
        tunable: false,
        description: "Reel drive: rate (1, the payout follows reel.rate) or tension (2, reel.tensionCommand brakes the payout, whose speed is a state; the initial speed is reel.rate's value at initialization). An Integer rather than an FMI Enumeration so that every importer can set it (OSP libcosim ignores Enumeration variables)",
        get: |p| Value::Integer(if p.reel_tension_mode { 2 } else { 1 }),
        set: |p, v| p.reel_tension_mode = int(v) == 2,
    },
    real_param!("reel.inertia", reel_inertia, "kg", 10.0, Range::positive(1e9), false, "Equivalent inertia of the reel referred to the tether exit, I_reel / r_reel^2 (tension mode): inertia * d(reel.speed)/dt = tension.A - reel.tensionCommand"),
    ParamSpec {
        name: "endA.rigid",
        kind: Kind::Boolean,
        unit: "",
        default: Value::Boolean(false),
        range: Range::closed(0.0, 1.0),
        tunable: false,
        description: "endA is a rigid body with attitude (inertia, tether attachment offset, gravity-gradient torque, torque inputs) instead of a point mass",
        get: |p| Value::Boolean(p.end_a_body.rigid),
        set: |p, v| p.end_a_body.rigid = boolean(v),
    },
    body_param!("endA.inertia.xx", end_a_body, inertia, 0, "kg.m2", 1e7, Range::positive(1e15), "Moment of inertia of endA about its centre of mass, body axis x (default: the seed-001 Table 1 value)"),
    body_param!("endA.inertia.yy", end_a_body, inertia, 1, "kg.m2", 1e7, Range::positive(1e15), "Moment of inertia of endA about its centre of mass, body axis y (default: the seed-001 Table 1 value)"),
    body_param!("endA.inertia.zz", end_a_body, inertia, 2, "kg.m2", 1e7, Range::positive(1e15), "Moment of inertia of endA about its centre of mass, body axis z (default: the seed-001 Table 1 value)"),
    body_param!("endA.inertia.xy", end_a_body, inertia, 3, "kg.m2", 0.0, Range::closed(-1e15, 1e15), "Product of inertia of endA: the (x, y) entry of its inertia tensor (-sum m x y)"),
    body_param!("endA.inertia.xz", end_a_body, inertia, 4, "kg.m2", 0.0, Range::closed(-1e15, 1e15), "Product of inertia of endA: the (x, z) entry of its inertia tensor (-sum m x z)"),
    body_param!("endA.inertia.yz", end_a_body, inertia, 5, "kg.m2", 0.0, Range::closed(-1e15, 1e15), "Product of inertia of endA: the (y, z) entry of its inertia tensor (-sum m y z)"),
    body_param!("endA.attachment.x", end_a_body, attachment, 0, "m", 0.0, Range::closed(-1e4, 1e4), "Tether attachment point of endA from its centre of mass, body axis x (seed 001 Table 1: 10 m for the orbiter)"),
    body_param!("endA.attachment.y", end_a_body, attachment, 1, "m", 0.0, Range::closed(-1e4, 1e4), "Tether attachment point of endA from its centre of mass, body axis y (seed 001 Table 1: 10 m for the orbiter)"),
    body_param!("endA.attachment.z", end_a_body, attachment, 2, "m", 0.0, Range::closed(-1e4, 1e4), "Tether attachment point of endA from its centre of mass, body axis z (seed 001 Table 1: 10 m for the orbiter)"),
    body_param!("endA.initialRate.x", end_a_body, initial_rate, 0, "rad/s", 0.0, Range::closed(-10.0, 10.0), "Initial angular rate of endA relative to the orbital frame, body axis x; the body starts aligned with the CM's orbital frame (x radial, y along-track, z normal)"),
    body_param!("endA.initialRate.y", end_a_body, initial_rate, 1, "rad/s", 0.0, Range::closed(-10.0, 10.0), "Initial angular rate of endA relative to the orbital frame, body axis y; the body starts aligned with the CM's orbital frame (x radial, y along-track, z normal)"),
    body_param!("endA.initialRate.z", end_a_body, initial_rate, 2, "rad/s", 0.0, Range::closed(-10.0, 10.0), "Initial angular rate of endA relative to the orbital frame, body axis z; the body starts aligned with the CM's orbital frame (x radial, y along-track, z normal)"),
    ParamSpec {
        name: "endB.rigid",
        kind: Kind::Boolean,
        unit: "",
        default: Value::Boolean(false),
        range: Range::closed(0.0, 1.0),
        tunable: false,
        description: "endB is a rigid body with attitude (inertia, tether attachment offset, gravity-gradient torque, torque inputs) instead of a point mass",
        get: |p| Value::Boolean(p.end_b_body.rigid),
        set: |p, v| p.end_b_body.rigid = boolean(v),
    },
    body_param!("endB.inertia.xx", end_b_body, inertia, 0, "kg.m2", 125.0, Range::positive(1e15), "Moment of inertia of endB about its centre of mass, body axis x (default: the seed-001 Table 1 value)"),
    body_param!("endB.inertia.yy", end_b_body, inertia, 1, "kg.m2", 125.0, Range::positive(1e15), "Moment of inertia of endB about its centre of mass, body axis y (default: the seed-001 Table 1 value)"),
    body_param!("endB.inertia.zz", end_b_body, inertia, 2, "kg.m2", 125.0, Range::positive(1e15), "Moment of inertia of endB about its centre of mass, body axis z (default: the seed-001 Table 1 value)"),
    body_param!("endB.inertia.xy", end_b_body, inertia, 3, "kg.m2", 0.0, Range::closed(-1e15, 1e15), "Product of inertia of endB: the (x, y) entry of its inertia tensor (-sum m x y)"),
    body_param!("endB.inertia.xz", end_b_body, inertia, 4, "kg.m2", 0.0, Range::closed(-1e15, 1e15), "Product of inertia of endB: the (x, z) entry of its inertia tensor (-sum m x z)"),
    body_param!("endB.inertia.yz", end_b_body, inertia, 5, "kg.m2", 0.0, Range::closed(-1e15, 1e15), "Product of inertia of endB: the (y, z) entry of its inertia tensor (-sum m y z)"),
    body_param!("endB.attachment.x", end_b_body, attachment, 0, "m", 0.0, Range::closed(-1e4, 1e4), "Tether attachment point of endB from its centre of mass, body axis x (seed 001 Table 1: 0.75 m for the subsatellite)"),
    body_param!("endB.attachment.y", end_b_body, attachment, 1, "m", 0.0, Range::closed(-1e4, 1e4), "Tether attachment point of endB from its centre of mass, body axis y (seed 001 Table 1: 0.75 m for the subsatellite)"),
    body_param!("endB.attachment.z", end_b_body, attachment, 2, "m", 0.0, Range::closed(-1e4, 1e4), "Tether attachment point of endB from its centre of mass, body axis z (seed 001 Table 1: 0.75 m for the subsatellite)"),
    body_param!("endB.initialRate.x", end_b_body, initial_rate, 0, "rad/s", 0.0, Range::closed(-10.0, 10.0), "Initial angular rate of endB relative to the orbital frame, body axis x; the body starts aligned with the CM's orbital frame (x radial, y along-track, z normal)"),
    body_param!("endB.initialRate.y", end_b_body, initial_rate, 1, "rad/s", 0.0, Range::closed(-10.0, 10.0), "Initial angular rate of endB relative to the orbital frame, body axis y; the body starts aligned with the CM's orbital frame (x radial, y along-track, z normal)"),
    body_param!("endB.initialRate.z", end_b_body, initial_rate, 2, "rad/s", 0.0, Range::closed(-10.0, 10.0), "Initial angular rate of endB relative to the orbital frame, body axis z; the body starts aligned with the CM's orbital frame (x radial, y along-track, z normal)"),
    ParamSpec {
        name: "solver.maxSteps",
        kind: Kind::Integer,
        unit: "",
        default: Value::Integer(0),
        range: Range::closed(0.0, 1e9),
        tunable: true,
        description: "Internal step attempts (accepted or rejected) allowed in one communication step before fmi2DoStep gives up with fmi2Discard; 0: automatic, 2e6 / (number of nodes) but at least 500 (90 909 for 20 segments), which bounds a hopeless step to seconds of CPU at any mesh size",
        get: |p| Value::Integer(p.solver_max_steps),
        set: |p, v| p.solver_max_steps = int(v),
    },
];

impl Default for Params {
    fn default() -> Self {
        let mut p = Params {
            planet_mu: 0.0,
            planet_radius: 0.0,
            planet_j2: 0.0,
            planet_rotation_rate: 0.0,
            gravity_model: GravityModel::Central,
            gravity_g: 0.0,
            orbit_altitude: 0.0,
            orbit_eccentricity: 0.0,
            orbit_inclination: 0.0,
            orbit_raan: 0.0,
            orbit_arg_perigee: 0.0,
            orbit_true_anomaly: 0.0,
            end_a_mass: 0.0,
            end_b_mass: 0.0,
            end_a_fixed: false,
            tether_length: 0.0,
            tether_ea: 0.0,
            tether_linear_density: 0.0,
            tether_damping: 0.0,
            tether_kappa: 0.0,
            atmosphere_exponential: false,
            tether_drag_coefficient: 0.0,
            tether_diameter: 0.0,
            end_a_drag_coefficient: 0.0,
            end_a_drag_area: 0.0,
            end_b_drag_coefficient: 0.0,
            end_b_drag_area: 0.0,
            magnetic_b0: 0.0,
            magnetic_tilt: 0.0,
            magnetic_tilt_longitude: 0.0,
            tether_breaking_tension: 0.0,
            tether_segments: 0,
            init_pitch: 0.0,
            init_roll: 0.0,
            init_pitch_rate: 0.0,
            init_roll_rate: 0.0,
            init_deploy_up: false,
            init_equilibrium_stretch: false,
            solver_method: SolverMethod::Implicit,
            solver_max_steps: 0,
            solver_rel_tol: 0.0,
            reel_min_length: 0.0,
            reel_segment_length: 0.0,
            reel_tension_mode: false,
            reel_inertia: 0.0,
            end_a_body: BodyParams::default(),
            end_b_body: BodyParams::default(),
        };
        for spec in PARAMETERS {
            (spec.set)(&mut p, spec.default);
        }
        p
    }
}

/// Format a value for a message: plain notation for moderate magnitudes
/// (`-5`, `0.25`), exponent notation otherwise (`3.986004418e14`).
pub fn describe_value(v: Value) -> String {
    match v {
        Value::Real(x) => format_real(x),
        Value::Integer(i) | Value::Enumeration(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

/// Check one value against its spec; the message names the variable, the
/// value and the allowed range.
pub fn check_value(spec: &ParamSpec, v: Value) -> Result<(), String> {
    let ok = match (spec.kind, v) {
        (Kind::Boolean, Value::Boolean(_)) => true,
        (Kind::Real, Value::Real(x)) => spec.range.contains(x),
        (Kind::Integer, Value::Integer(i)) | (Kind::Enumeration(_), Value::Enumeration(i)) => {
            spec.range.contains(i as f64)
        }
        _ => false,
    };
    if ok {
        Ok(())
    } else {
        Err(format!(
            "{} = {} is outside the allowed range {}{}",
            spec.name,
            describe_value(v),
            spec.range.describe(),
            if spec.unit.is_empty() || spec.unit == "1" {
                String::new()
            } else {
                format!(" {}", spec.unit)
            }
        ))
    }
}

impl Params {
    /// Validate every parameter and the relations between them. All
    /// problems are reported, one per line.
    pub fn validate(&self) -> Result<(), String> {
        let mut problems: Vec<String> = PARAMETERS
            .iter()
            .filter_map(|spec| check_value(spec, (spec.get)(self)).err())
            .collect();
        if self.reel_segment_length > 0.0
            && self.reel_segment_length
                < 1e-3 * self.tether_length / self.tether_segments.max(1) as f64
        {
            problems.push(format!(
                "reel.segmentLength = {:e} m is below 1e-3 of the initial segment length {:e} m; allowed: 0 or [{:e}, 1e8] m",
                self.reel_segment_length,
                self.tether_length / self.tether_segments.max(1) as f64,
                1e-3 * self.tether_length / self.tether_segments.max(1) as f64
            ));
        }
        for (end, body) in [("endA", &self.end_a_body), ("endB", &self.end_b_body)] {
            if body.rigid {
                problems.extend(body.check(end));
            }
        }
        if self.end_a_body.rigid && self.end_a_fixed {
            problems.push("endA.rigid = true with endA.fixed = true: a prescribed A has no attitude dynamics; allowed: at most one of them true".to_string());
        }
        if problems.is_empty() {
            Ok(())
        } else {
            Err(problems.join("\n"))
        }
    }

    /// Find a parameter's spec by name.
    pub fn spec(name: &str) -> Option<&'static ParamSpec> {
        PARAMETERS.iter().find(|s| s.name == name)
    }

    /// Nominal unstretched length of the segments inserted or removed at the
    /// reel when `deployed` metres are deployed (m): `reel.segmentLength`
    /// when set, else `deployed / tether.segments`. The default keeps the
    /// mesh at about `tether.segments` segments per e-fold of deployed length
    /// while paying out (100 m to 20 km with 20 segments: about 120
    /// segments, fine near B, as coarse near A as the initial mesh was for
    /// its length), and re-divides the remaining tether while retrieving, so
    /// that a short tether is still resolved.
    pub fn nominal_segment_length(&self, deployed: f64) -> f64 {
        if self.reel_segment_length > 0.0 {
            self.reel_segment_length
        } else {
            deployed / self.tether_segments.max(1) as f64
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_match_the_interface() {
        let p = Params::default();
        p.validate().expect("defaults valid");
        assert_eq!(p.planet_mu, 3.986004418e14);
        assert_eq!(p.tether_segments, 20);
        assert!(p.init_deploy_up && p.init_equilibrium_stretch && !p.end_a_fixed);
        assert_eq!(p.solver_method, SolverMethod::Implicit);
    }

    #[test]
    fn bad_values_are_named_with_value_and_range() {
        let mut p = Params {
            end_a_mass: -1.0,
            orbit_eccentricity: 1.0,
            tether_segments: 0,
            ..Default::default()
        };
        let msg = p.validate().unwrap_err();
        assert!(
            msg.contains("endA.mass = -1 is outside the allowed range (0, 1e12] kg"),
            "{msg}"
        );
        assert!(
            msg.contains("orbit.eccentricity = 1 is outside the allowed range [0, 1)"),
            "{msg}"
        );
        assert!(
            msg.contains("tether.segments = 0") && msg.contains("[1, 100000]"),
            "{msg}"
        );
        p = Params {
            tether_ea: f64::NAN,
            ..Default::default()
        };
        assert!(p.validate().unwrap_err().contains("tether.EA = NaN"));
    }

    #[test]
    fn unphysical_inertia_tensors_are_named_with_their_moments() {
        let mut p = Params::default();
        p.end_b_body.rigid = true;
        p.end_b_body.inertia = [100.0, 100.0, 300.0, 0.0, 0.0, 0.0];
        let msg = p.validate().unwrap_err();
        assert!(
            msg.contains("endB.inertia.xx = 100") && msg.contains("I3 <= I1 + I2"),
            "{msg}"
        );
        p.end_b_body.inertia = [100.0, 100.0, 100.0, 150.0, 0.0, 0.0];
        let msg = p.validate().unwrap_err();
        assert!(msg.contains("not positive definite"), "{msg}");
        p.end_b_body.inertia = [f64::NAN, 100.0, 100.0, 0.0, 0.0, f64::INFINITY];
        let msg = p.validate().unwrap_err();
        assert!(msg.contains("endB.inertia.xx = NaN"), "{msg}");
        p.end_b_body.inertia = [100.0, 100.0, 300.0, 0.0, 0.0, 0.0];
        p.end_b_body.rigid = false;
        p.validate().expect("ignored for a point mass");
        p.end_a_body.rigid = true;
        p.end_a_fixed = true;
        assert!(p
            .validate()
            .unwrap_err()
            .contains("endA.rigid = true with endA.fixed = true"));
    }

    #[test]
    fn names_are_unique() {
        let mut names: Vec<_> = PARAMETERS.iter().map(|s| s.name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), PARAMETERS.len());
    }
}
