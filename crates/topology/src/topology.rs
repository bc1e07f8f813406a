//! The validated network: every value in SI units with its default
//! applied, every reference resolved to a typed id, items in file order.
//! A [`Topology`] exists only when every check passed.

use crate::ids::{BodyId, LineId, MaterialId, PointId};

/// A validated network file.
#[derive(Clone, Debug, PartialEq)]
pub struct Topology {
    /// Format version of the file (1).
    pub version: u32,
    pub orbit: Orbit,
    pub environment: Environment,
    pub solver: Solver,
    pub outputs: Outputs,
    /// Line types, in file order (indexed by [`MaterialId`]).
    pub materials: Vec<Material>,
    /// Indexed by [`PointId`].
    pub points: Vec<Point>,
    /// Indexed by [`BodyId`].
    pub bodies: Vec<Body>,
    /// Indexed by [`LineId`].
    pub lines: Vec<Line>,
}

/// The reference orbit (`[orbit]`): the origin of the frame of positions
/// under central gravity. Ignored under uniform gravity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orbit {
    /// Perigee altitude above a sphere of the planet's radius (m).
    pub altitude: f64,
    /// Eccentricity (1).
    pub eccentricity: f64,
    /// Inclination (rad).
    pub inclination: f64,
    /// Right ascension of the ascending node (rad).
    pub raan: f64,
    /// Argument of perigee (rad).
    pub arg_perigee: f64,
    /// True anomaly of the reference point at t = 0 (rad).
    pub true_anomaly: f64,
}

/// Gravity field.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Gravity {
    /// Point-mass planet plus J2; positions in the reference orbit's frame.
    Central,
    /// Constant g along -z of a ground frame.
    Uniform,
}

/// `[environment]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Environment {
    pub gravity: Gravity,
    /// Uniform gravity (m/s^2).
    pub g: f64,
    /// Gravitational parameter (m^3/s^2).
    pub mu: f64,
    /// Equatorial radius (m).
    pub planet_radius: f64,
    /// Oblateness coefficient (1).
    pub j2: f64,
    /// Planet rotation rate (rad/s).
    pub rotation_rate: f64,
    /// Drag in the exponential atmosphere.
    pub atmosphere: bool,
    /// Dipole field at the magnetic equator on the surface (T).
    pub b0: f64,
    /// Dipole tilt from the spin axis (rad).
    pub tilt: f64,
    /// Inertial longitude of the dipole's northern end at t = 0 (rad).
    pub tilt_longitude: f64,
}

/// Integrator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// SDIRK4.
    Implicit,
    /// Dormand-Prince 5(4).
    Explicit,
}

/// `[solver]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solver {
    pub method: Method,
    /// Relative tolerance (1).
    pub rel_tol: f64,
    /// Step attempts per communication step; 0: automatic.
    pub max_steps: u32,
}

/// `[outputs]`: the optional outputs to publish.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Outputs {
    /// Elongation of every segment of every line.
    pub segment_elongation: bool,
    /// Points of each line's tension profile, both ends included; 0: none.
    pub tension_profile_points: u32,
}

/// Tension law of a segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Law {
    /// Linear when taut, zero when slack (docs/physics.md section 2.2).
    Bilinear,
    /// Seed 001 eq. 1, strain = T / EA - (kappa / T)^2 (section 2.3).
    LowTension {
        /// N, > 0.
        kappa: f64,
    },
}

/// Axial stiffness as a material gives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stiffness {
    /// EA (N).
    Ea(f64),
    /// Spring constant of a whole line (N/m): EA = ke L.
    Ke(f64),
}

/// Kelvin-Voigt damping as a material gives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Damping {
    /// The coefficient c (N s): damping tension = c d(strain)/dt.
    Coefficient(f64),
    /// Damper constant of a whole line (N s/m): c = ka L.
    Ka(f64),
}

/// A line type (`[[material]]`), as given; lines resolve it per segment.
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    pub name: String,
    pub stiffness: Stiffness,
    pub damping: Damping,
    /// kg/m (per unstretched length); may be 0.
    pub linear_density: f64,
    /// m.
    pub diameter: f64,
    /// 1.
    pub drag_coefficient: f64,
    /// N; 0: unbreakable.
    pub breaking_tension: f64,
    pub law: Law,
}

/// How a point moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointKind {
    /// By its equation of motion.
    Free,
    /// Stays where it is in the frame.
    Fixed,
    /// Driven by the FMU's position and velocity inputs.
    Coupled,
}

/// A `[[point]]`: a connection node, possibly with a mass.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    pub name: String,
    pub kind: PointKind,
    /// m, in the frame of positions (docs/network-file.md).
    pub position: [f64; 3],
    /// m/s, relative to that frame.
    pub velocity: [f64; 3],
    /// kg.
    pub mass: f64,
    /// Drag coefficient times area (m^2).
    pub drag_area: f64,
}

/// What a body is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BodyKind {
    /// A point mass: no attitude.
    Point,
    /// A rigid body with attitude.
    Rigid(Rigid),
}

/// The attitude part of a rigid body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rigid {
    /// Inertia tensor about the centre of mass, body axes (kg m^2): `xx,
    /// yy, zz, xy, xz, yz` (the products are the matrix's off-diagonal
    /// entries). Positive definite, each principal moment at most the sum
    /// of the other two.
    pub inertia: [f64; 6],
    /// Unit quaternion `[w, x, y, z]` of the body axes in the frame.
    pub attitude: [f64; 4],
    /// rad/s, body axes, relative to the frame.
    pub angular_velocity: [f64; 3],
}

/// Where lines attach to a body.
#[derive(Clone, Debug, PartialEq)]
pub struct Attachment {
    pub name: String,
    /// m, body axes, from the centre of mass.
    pub offset: [f64; 3],
}

/// A `[[body]]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    pub name: String,
    pub kind: BodyKind,
    /// kg, > 0.
    pub mass: f64,
    /// m, of the centre of mass.
    pub position: [f64; 3],
    /// m/s.
    pub velocity: [f64; 3],
    /// 1.
    pub drag_coefficient: f64,
    /// m^2; 0: no drag.
    pub drag_area: f64,
    /// At least one: `cm` at the centre of mass when the file lists none.
    pub attachments: Vec<Attachment>,
}

/// A line's end.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Anchor {
    Point(PointId),
    Body {
        body: BodyId,
        /// Index into the body's attachments.
        attachment: usize,
    },
}

/// One segment of a line, its properties resolved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Unstretched length (m).
    pub length: f64,
    /// The material it came from; None when the line gives everything
    /// inline.
    pub material: Option<MaterialId>,
    /// Axial stiffness EA (N).
    pub ea: f64,
    /// Kelvin-Voigt coefficient c (N s).
    pub damping: f64,
    /// kg/m.
    pub linear_density: f64,
    /// m.
    pub diameter: f64,
    /// 1.
    pub drag_coefficient: f64,
    /// N; 0: unbreakable.
    pub breaking_tension: f64,
    pub law: Law,
}

impl Segment {
    /// kg.
    pub fn mass(&self) -> f64 {
        self.linear_density * self.length
    }
}

/// How a reel is driven.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReelMode {
    /// The payout follows a commanded rate.
    Rate,
    /// A commanded tension brakes the payout, whose speed is a state.
    Tension,
}

/// A reel, always at the line's end A (segment 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reel {
    pub mode: ReelMode,
    /// Initial payout rate (m/s), positive paying out.
    pub rate: f64,
    /// Initial braking tension command (N).
    pub tension: f64,
    /// Retrieval stops at this unstretched length (m).
    pub min_length: f64,
    /// Length of the segments inserted or removed at the reel (m); 0: the
    /// initial mean segment length.
    pub segment_length: f64,
    /// Equivalent inertia at the tether exit (kg).
    pub inertia: f64,
    /// m/s.
    pub max_speed: f64,
    /// m/s^2.
    pub max_acceleration: f64,
}

/// A `[[line]]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    pub name: String,
    /// End A: segment 0's end; the reel's end when there is a reel.
    pub a: Anchor,
    /// End B: the last segment's end.
    pub b: Anchor,
    /// Unstretched length (m), as the file gives it: the sum of the
    /// segments' lengths to 1e-9.
    pub length: f64,
    /// Segments from A to B, at least one.
    pub segments: Vec<Segment>,
    pub reel: Option<Reel>,
    /// The file's `b` is this line's A (the file put the reel at `b`): the
    /// anchors are swapped and the per-segment lists reversed.
    pub reversed: bool,
}

impl Line {
    /// kg.
    pub fn mass(&self) -> f64 {
        self.segments.iter().map(Segment::mass).sum()
    }
}

impl Topology {
    /// The material named `name`.
    pub fn material_id(&self, name: &str) -> Option<MaterialId> {
        self.materials
            .iter()
            .position(|m| m.name == name)
            .map(MaterialId::new)
    }

    /// The point named `name`.
    pub fn point_id(&self, name: &str) -> Option<PointId> {
        self.points
            .iter()
            .position(|p| p.name == name)
            .map(PointId::new)
    }

    /// The body named `name`.
    pub fn body_id(&self, name: &str) -> Option<BodyId> {
        self.bodies
            .iter()
            .position(|b| b.name == name)
            .map(BodyId::new)
    }

    /// The line named `name`.
    pub fn line_id(&self, name: &str) -> Option<LineId> {
        self.lines
            .iter()
            .position(|l| l.name == name)
            .map(LineId::new)
    }

    pub fn material(&self, id: MaterialId) -> Option<&Material> {
        self.materials.get(id.index())
    }

    pub fn point(&self, id: PointId) -> Option<&Point> {
        self.points.get(id.index())
    }

    pub fn body(&self, id: BodyId) -> Option<&Body> {
        self.bodies.get(id.index())
    }

    pub fn line(&self, id: LineId) -> Option<&Line> {
        self.lines.get(id.index())
    }

    /// Mass of every point, body and line (kg), prescribed points
    /// included.
    pub fn total_mass(&self) -> f64 {
        let points: f64 = self.points.iter().map(|p| p.mass).sum();
        let bodies: f64 = self.bodies.iter().map(|b| b.mass).sum();
        let lines: f64 = self.lines.iter().map(Line::mass).sum();
        points + bodies + lines
    }

    /// Segments of all lines.
    pub fn segment_count(&self) -> usize {
        self.lines.iter().map(|l| l.segments.len()).sum()
    }

    /// A readable name of an anchor: `point "p"` or `body "b".cm`.
    pub fn anchor_name(&self, anchor: Anchor) -> String {
        match anchor {
            Anchor::Point(p) => match self.point(p) {
                Some(p) => p.name.clone(),
                None => p.to_string(),
            },
            Anchor::Body { body, attachment } => match self.body(body) {
                Some(b) => match b.attachments.get(attachment) {
                    Some(a) => format!("{}.{}", b.name, a.name),
                    None => format!("{}.{attachment}", b.name),
                },
                None => body.to_string(),
            },
        }
    }
}
