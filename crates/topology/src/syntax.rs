//! The network file as written: the serde structures TOML is read into,
//! before any check of values or references. Every table denies unknown
//! keys, so that a misspelt key is an error naming it. Numbers stay
//! optional where the file may leave them out, so that the checks
//! ([`crate::validate`]) know what was given and apply the defaults
//! themselves. Units are those of docs/network-file.md (SI throughout).

use serde::Deserialize;

/// The whole file.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct File {
    /// Format version; only 1 exists.
    pub version: Option<i64>,
    pub orbit: Option<Orbit>,
    pub environment: Option<Environment>,
    pub solver: Option<Solver>,
    pub outputs: Option<Outputs>,
    #[serde(default)]
    pub material: Vec<Material>,
    #[serde(default)]
    pub point: Vec<Point>,
    #[serde(default)]
    pub body: Vec<Body>,
    #[serde(default)]
    pub line: Vec<Line>,
}

/// `[orbit]`: the reference orbit (m, rad).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Orbit {
    pub altitude: Option<f64>,
    pub eccentricity: Option<f64>,
    pub inclination: Option<f64>,
    pub raan: Option<f64>,
    pub arg_perigee: Option<f64>,
    pub true_anomaly: Option<f64>,
}

/// `gravity = "central" | "uniform"`.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum Gravity {
    Central,
    Uniform,
}

/// `[environment]`: planet, gravity, atmosphere, magnetic field.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Environment {
    pub gravity: Option<Gravity>,
    pub g: Option<f64>,
    pub mu: Option<f64>,
    pub planet_radius: Option<f64>,
    pub j2: Option<f64>,
    pub rotation_rate: Option<f64>,
    pub atmosphere: Option<bool>,
    pub b0: Option<f64>,
    pub tilt: Option<f64>,
    pub tilt_longitude: Option<f64>,
}

/// `method = "implicit" | "explicit"`.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum Method {
    Implicit,
    Explicit,
}

/// `[solver]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Solver {
    pub method: Option<Method>,
    pub rel_tol: Option<f64>,
    pub max_steps: Option<i64>,
}

/// `[outputs]`: the optional outputs.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Outputs {
    pub segment_elongation: Option<bool>,
    pub tension_profile_points: Option<i64>,
}

/// `law = "bilinear" | "low-tension"`.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum Law {
    Bilinear,
    LowTension,
}

/// The line properties a material gives and a line may override: the
/// keys both `[[material]]` and `[[line]]` accept.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Properties {
    /// Axial stiffness EA (N).
    pub ea: Option<f64>,
    /// Spring constant of a whole line (N/m): EA = ke L.
    pub ke: Option<f64>,
    /// Kelvin-Voigt coefficient c (N s).
    pub damping: Option<f64>,
    /// Damper constant of a whole line (N s/m): c = ka L.
    pub ka: Option<f64>,
    /// kg/m.
    pub linear_density: Option<f64>,
    /// m.
    pub diameter: Option<f64>,
    pub drag_coefficient: Option<f64>,
    /// N.
    pub breaking_tension: Option<f64>,
    pub law: Option<Law>,
    /// N.
    pub kappa: Option<f64>,
}

/// `[[material]]`: a line type.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Material {
    pub name: String,
    pub ea: Option<f64>,
    pub ke: Option<f64>,
    pub damping: Option<f64>,
    pub ka: Option<f64>,
    pub linear_density: Option<f64>,
    pub diameter: Option<f64>,
    pub drag_coefficient: Option<f64>,
    pub breaking_tension: Option<f64>,
    pub law: Option<Law>,
    pub kappa: Option<f64>,
}

impl Material {
    /// The properties it gives.
    pub fn properties(&self) -> Properties {
        Properties {
            ea: self.ea,
            ke: self.ke,
            damping: self.damping,
            ka: self.ka,
            linear_density: self.linear_density,
            diameter: self.diameter,
            drag_coefficient: self.drag_coefficient,
            breaking_tension: self.breaking_tension,
            law: self.law,
            kappa: self.kappa,
        }
    }
}

/// `kind = "free" | "fixed" | "coupled"`.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum PointKind {
    #[default]
    Free,
    Fixed,
    Coupled,
}

/// `[[point]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Point {
    pub name: String,
    #[serde(default)]
    pub kind: PointKind,
    pub position: [f64; 3],
    pub velocity: Option<[f64; 3]>,
    pub mass: Option<f64>,
    pub drag_area: Option<f64>,
}

/// `kind = "point" | "rigid"`.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum BodyKind {
    #[default]
    Point,
    Rigid,
}

/// `[[body.attachment]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Attachment {
    pub name: String,
    pub offset: [f64; 3],
}

/// `[[body]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Body {
    pub name: String,
    #[serde(default)]
    pub kind: BodyKind,
    pub mass: f64,
    /// `[xx, yy, zz]` or `[xx, yy, zz, xy, xz, yz]` (kg m^2).
    pub inertia: Option<Vec<f64>>,
    pub position: [f64; 3],
    pub velocity: Option<[f64; 3]>,
    /// `[w, x, y, z]`.
    pub attitude: Option<[f64; 4]>,
    pub angular_velocity: Option<[f64; 3]>,
    pub drag_coefficient: Option<f64>,
    pub drag_area: Option<f64>,
    #[serde(default)]
    pub attachment: Vec<Attachment>,
}

/// `end = "a" | "b"`.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum End {
    #[default]
    A,
    B,
}

/// `mode = "rate" | "tension"`.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum ReelMode {
    #[default]
    Rate,
    Tension,
}

/// `[line.reel]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Reel {
    #[serde(default)]
    pub end: End,
    #[serde(default)]
    pub mode: ReelMode,
    pub rate: Option<f64>,
    pub tension: Option<f64>,
    pub min_length: Option<f64>,
    pub segment_length: Option<f64>,
    pub inertia: Option<f64>,
    pub max_speed: Option<f64>,
    pub max_acceleration: Option<f64>,
}

/// `[[line]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Line {
    pub name: String,
    pub material: Option<String>,
    pub segment_materials: Option<Vec<String>>,
    pub segment_lengths: Option<Vec<f64>>,
    pub a: String,
    pub b: String,
    pub length: f64,
    pub segments: i64,
    pub ea: Option<f64>,
    pub ke: Option<f64>,
    pub damping: Option<f64>,
    pub ka: Option<f64>,
    pub linear_density: Option<f64>,
    pub diameter: Option<f64>,
    pub drag_coefficient: Option<f64>,
    pub breaking_tension: Option<f64>,
    pub law: Option<Law>,
    pub kappa: Option<f64>,
    pub reel: Option<Reel>,
}

impl Line {
    /// The properties it gives inline, over its material's.
    pub fn properties(&self) -> Properties {
        Properties {
            ea: self.ea,
            ke: self.ke,
            damping: self.damping,
            ka: self.ka,
            linear_density: self.linear_density,
            diameter: self.diameter,
            drag_coefficient: self.drag_coefficient,
            breaking_tension: self.breaking_tension,
            law: self.law,
            kappa: self.kappa,
        }
    }
}

/// A serde message in the words of the network file: `invalid type:
/// string "x", expected i64` becomes `expected an integer, found a string
/// "x"`. Other messages (unknown or missing field, unknown variant) are
/// kept.
pub(crate) fn describe(message: &str) -> String {
    let message = message.trim();
    let Some(rest) = message.strip_prefix("invalid type: ") else {
        return message.to_owned();
    };
    let Some((found, expected)) = rest.rsplit_once(", expected ") else {
        return message.to_owned();
    };
    let expected = match expected {
        "i64" => "an integer",
        "f64" => "a number",
        "a sequence" => "an array",
        "a boolean" | "a string" => expected,
        e if e.starts_with("struct ") => "a table",
        e => e,
    };
    let literal = |s: &str| s.trim_matches('`').to_owned();
    let found = match found.split_once(' ') {
        Some(("string", s)) => format!("a string {s}"),
        Some(("integer", n)) => format!("an integer {}", literal(n)),
        Some(("floating", f)) => format!("a float {}", literal(f.trim_start_matches("point "))),
        Some(("boolean", b)) => format!("a boolean {}", literal(b)),
        _ => match found {
            "map" => "a table".to_owned(),
            "sequence" => "an array".to_owned(),
            f => f.to_owned(),
        },
    };
    format!("expected {expected}, found {found}")
}
