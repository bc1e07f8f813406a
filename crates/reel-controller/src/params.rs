//! The controller's parameters: names, units, defaults, supported ranges.
//! Every value is held as an f64 (enumerations and Booleans as whole
//! numbers), indexed by [`P`].

/// Format a number as messages and the README print it: shortest
/// round-trip text, in exponent form outside [1e-4, 1e7).
pub fn fmt(x: f64) -> String {
    if x == 0.0 || (1e-4..1e7).contains(&x.abs()) || !x.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// FMI type of a parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// Real.
    Real,
    /// Enumeration `ControlMode` (1 tension, 2 rate).
    Mode,
    /// Boolean (0 false, 1 true).
    Boolean,
}

/// One parameter.
#[derive(Clone, Copy, Debug)]
pub struct ParamSpec {
    /// Variable name.
    pub name: &'static str,
    /// FMI type.
    pub kind: Kind,
    /// Unit ("" for non-Real).
    pub unit: &'static str,
    /// Default (start) value.
    pub default: f64,
    /// Lower bound and whether it is excluded.
    pub min: (f64, bool),
    /// Upper bound (included).
    pub max: f64,
    /// Settable after initialization.
    pub tunable: bool,
    /// Meaning.
    pub description: &'static str,
}

impl ParamSpec {
    /// The supported range as text, e.g. `(0, 1e7]`.
    pub fn range(&self) -> String {
        match self.kind {
            Kind::Boolean => "true/false".into(),
            Kind::Mode => "[1, 2]".into(),
            Kind::Real => format!(
                "{}{}, {}]",
                if self.min.1 { "(" } else { "[" },
                fmt(self.min.0),
                fmt(self.max)
            ),
        }
    }

    /// Whether `x` is a supported value.
    pub fn accepts(&self, x: f64) -> bool {
        match self.kind {
            Kind::Boolean => x == 0.0 || x == 1.0,
            Kind::Mode => x == 1.0 || x == 2.0,
            Kind::Real => {
                x.is_finite()
                    && x <= self.max
                    && if self.min.1 {
                        x > self.min.0
                    } else {
                        x >= self.min.0
                    }
            }
        }
    }
}

/// Indices of the parameters in [`PARAMETERS`].
#[allow(missing_docs)]
pub mod p {
    pub const MODE: usize = 0;
    pub const A: usize = 1;
    pub const B: usize = 2;
    pub const C: usize = 3;
    pub const K_L: usize = 4;
    pub const K_V: usize = 5;
    pub const RATE_GAIN: usize = 6;
    pub const L0: usize = 7;
    pub const V0: usize = 8;
    pub const TARGET: usize = 9;
    pub const RETRIEVE: usize = 10;
    pub const RETRIEVE_TIME: usize = 11;
    pub const FINAL: usize = 12;
    pub const STEP: usize = 13;
    pub const MASS_A: usize = 14;
    pub const MASS_B: usize = 15;
    pub const RHO: usize = 16;
    pub const MU: usize = 17;
    pub const RADIUS: usize = 18;
    pub const ALTITUDE: usize = 19;
}
pub use p as P;

/// Number of parameters.
pub const NP: usize = 20;

const fn real(
    name: &'static str,
    unit: &'static str,
    default: f64,
    min: (f64, bool),
    max: f64,
    tunable: bool,
    description: &'static str,
) -> ParamSpec {
    ParamSpec {
        name,
        kind: Kind::Real,
        unit,
        default,
        min,
        max,
        tunable,
        description,
    }
}

/// The parameters, in value-reference order (vr = index + 1).
pub const PARAMETERS: [ParamSpec; NP] = [
    ParamSpec { name: "controller.mode", kind: Kind::Mode, unit: "", default: 1.0, min: (1.0, false), max: 2.0, tunable: false,
        description: "Which command the controller drives: tension (the Rupp law on reel.tensionCommand, for a Tether with reel.mode = tension) or rate (reel.rate = L_p' - rate.gain (L - L_p), for reel.mode = rate); the other output is 0" },
    real("gain.a", "1", 4.6, (-1e3, false), 1e3, false, "Rupp gain a on L_p - L_k"),
    real("gain.b", "1", 3.5, (-1e3, false), 1e3, false, "Rupp gain b on L_p' / Omega"),
    real("gain.c", "1", 3.0, (-1e3, false), 1e3, false, "Rupp gain c on L_k (3: the end state is the gravity-gradient equilibrium 3 m Omega^2 L_k)"),
    real("gain.KL", "N/m", 1.0, (0.0, false), 1e9, true, "Length feedback gain K_L on L - L_p"),
    real("gain.KV", "N.s/m", 1.0, (0.0, false), 1e9, true, "Speed feedback gain K_V on L' - L_p'"),
    real("rate.gain", "1/s", 0.01, (0.0, false), 10.0, true, "Rate mode: gain on L - L_p in reel.rate = L_p' - rate.gain (L - L_p)"),
    real("program.initialLength", "m", 100.0, (0.0, true), 1e7, false, "Program length L_p at the start time"),
    real("program.initialSpeed", "m/s", 2.0, (-1e3, false), 1e3, false, "Program speed L_p' at the start time, positive paying out"),
    real("program.targetLength", "m", 20e3, (0.0, true), 1e7, false, "Target length L_k of the deployment; the program then station-keeps there"),
    ParamSpec { name: "program.retrieve", kind: Kind::Boolean, unit: "", default: 0.0, min: (0.0, false), max: 1.0, tunable: false,
        description: "Retrieve after station-keeping: from program.retrieveTime on, L_k is program.finalLength" },
    real("program.retrieveTime", "s", 21724.0, (-1e10, false), 1e10, false, "Simulation time at which retrieval starts (when program.retrieve)"),
    real("program.finalLength", "m", 1000.0, (0.0, true), 1e7, false, "Target length of the retrieval"),
    real("program.step", "s", 1.0, (0.1, false), 100.0, false, "Fixed RK4 step of the program integration (shorter at the end of a communication step and at the retrieval switch)"),
    real("system.massA", "kg", 1e5, (0.0, true), 1e12, false, "Mass of the deployer A"),
    real("system.massB", "kg", 500.0, (0.0, true), 1e12, false, "Mass of the deployed body B"),
    real("system.linearDensity", "kg/m", 5e-3, (0.0, false), 1e3, false, "Tether linear density rho: the command's nominal mass is m_red + rho L_p / 2"),
    real("planet.mu", "m3/s2", 3.986004418e14, (0.0, true), 1e22, false, "Gravitational parameter"),
    real("planet.radius", "m", 6378137.0, (0.0, true), 1e9, false, "Planet radius"),
    real("orbit.altitude", "m", 300e3, (0.0, false), 1e9, false, "Altitude of the circular orbit: Omega = sqrt(mu / (radius + altitude)^3)"),
];

/// The default values, by index.
pub fn defaults() -> [f64; NP] {
    let mut v = [0.0; NP];
    for (x, s) in v.iter_mut().zip(PARAMETERS.iter()) {
        *x = s.default;
    }
    v
}
