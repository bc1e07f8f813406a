//! Derived quantities: tensions, lengths, libration angles, energy
//! (docs/physics.md section 4, docs/interface.md outputs).

use super::end::{End, Ends};
use super::gravity::Gravity;
use super::init::OrbitalFrame;
use super::rigid_body;
use super::system::{FrameState, TetherSystem};
use crate::solver::{Mat3, Vec3};
use nalgebra::{Rotation3, UnitQuaternion};

/// Points of `tension.profile` and the shape by default (`profile.points`),
/// and always in FMI 2.0: its numbered scalars `tension.profile[1]` to
/// `[11]`.
pub const PROFILE_POINTS: usize = 11;

/// Modes the linear analysis reports by default (`modes.count`), and
/// always in FMI 2.0 (`modes.period[1]` to `[8]`).
pub const MODES: usize = 8;

/// The resolution of the profile outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutputParams {
    /// Points of the tension profile and the shape, equally spaced along
    /// the unstretched arc length from A to B, both ends included.
    pub profile_points: i32,
}

impl OutputParams {
    /// The profile's points, as a length.
    pub fn profile_points(&self) -> usize {
        usize::try_from(self.profile_points).unwrap_or(0)
    }
}

/// The lowest modes of the last linear analysis (`analysis.modes`), as
/// the FMU reports them. A mode that is not available (no analysis yet,
/// one that could not be done, fewer modes) has period 0 and kind 0.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ModesOutputs {
    /// Time of the analysis' operating point (s).
    pub time: f64,
    /// Undamped natural period `2 pi / |lambda|` (s), slowest first.
    pub period: Vec<f64>,
    /// Damping ratio `-Re(lambda) / |lambda|` (1).
    pub damping: Vec<f64>,
    /// Class code (`analysis::modes::Kind`) and rank within the class.
    pub kind: Vec<i32>,
    pub order: Vec<i32>,
    /// Period of the fastest mode (s).
    pub fastest_period: f64,
    /// Largest stable step of the explicit integrator on this spectrum (s).
    pub explicit_step: f64,
}

impl ModesOutputs {
    /// No analysis (yet) at `time` (s), for `count` modes: every mode not
    /// available.
    pub fn none(time: f64, count: usize) -> Self {
        ModesOutputs {
            time,
            period: vec![0.0; count],
            damping: vec![0.0; count],
            kind: vec![0; count],
            order: vec![0; count],
            ..ModesOutputs::default()
        }
    }
}

/// What the FMU reports about one end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndOutputs {
    /// Tension of the segment at this end's attachment, damping included (N).
    pub tension: f64,
    /// Absolute position (m) and velocity (m/s) of the body's centre of
    /// mass (ECI or ground frame).
    pub position: Vec3,
    pub velocity: Vec3,
    /// Magnitude of the aerodynamic drag on the body (N).
    pub drag: f64,
    /// Attitude quaternion (w, x, y, z), body axes to the CM's orbital
    /// frame; `(1, 0, 0, 0)` for a point mass.
    pub attitude: [f64; 4],
    /// Absolute angular velocity in body axes (rad/s); zero for a point mass.
    pub rate: Vec3,
}

impl Default for EndOutputs {
    fn default() -> Self {
        EndOutputs {
            tension: 0.0,
            position: Vec3::zeros(),
            velocity: Vec3::zeros(),
            drag: 0.0,
            attitude: [1.0, 0.0, 0.0, 0.0],
            rate: Vec3::zeros(),
        }
    }
}

/// Everything the FMU reports at a communication point.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Outputs {
    /// What belongs to each end.
    pub ends: Ends<EndOutputs>,
    /// Largest segment tension (N).
    pub tension_max: f64,
    /// Tension at `profile.points` equally spaced points of the unstretched
    /// arc length from A, both ends included (0, 10%, ..., 100% for 11) (N).
    pub tension_profile: Vec<f64>,
    /// Stretched minus unstretched length (m).
    pub elongation: f64,
    /// Largest segment strain (1).
    pub strain_max: f64,
    /// Deployed unstretched length (m).
    pub length_unstretched: f64,
    /// Arc length of the polyline (m).
    pub length_stretched: f64,
    /// Straight-line distance between A and B (m).
    pub distance: f64,
    /// In-plane and out-of-plane libration (rad).
    pub pitch: f64,
    pub roll: f64,
    /// Altitude of the centre of mass (m): above the sphere of
    /// `planet.radius` (central) or z (uniform).
    pub cm_altitude: f64,
    /// Kinetic + gravitational + elastic energy (J).
    pub energy_total: f64,
    /// Total mass (kg).
    pub mass_total: f64,
    /// Current number of segments.
    pub segments: i32,
    /// Some segment carries zero tension.
    pub slack: bool,
    /// B relative to A in the CM orbital frame (m): radial, along-track, normal.
    pub relative: Vec3,
    /// Magnitudes of the total aerodynamic drag on the tether and of the
    /// electrodynamic force on the tether (N).
    pub drag_tether: f64,
    pub electrodynamic: f64,
    /// The tether has severed.
    pub broken: bool,
    /// Payout speed at the reel (m/s): the effective `reel.rate`, or the
    /// state of a tension-mode reel.
    pub reel_speed: f64,
    /// The tether's shape: positions at the points of `tension_profile`,
    /// relative to the tether's end at A, in the CM orbital frame (m):
    /// radial, along-track, normal.
    pub shape: Vec<Vec3>,
    /// The largest segment tension over the internal steps of the last
    /// communication step, its start included (N), and when (s).
    pub tension_peak: f64,
    pub tension_peak_time: f64,
    /// Accepted and rejected internal steps, and Newton failures, since
    /// initialization.
    pub solver_steps: i32,
    pub solver_rejected: i32,
    pub solver_newton_failures: i32,
    /// The last linear analysis.
    pub modes: ModesOutputs,
}

/// The segments' tensions, lengths and elastic energy.
struct Segments {
    /// Tension of each segment (N).
    tensions: Vec<f64>,
    /// Unstretched arc length from A of each segment's midpoint and of
    /// each node (m).
    mid_arc: Vec<f64>,
    node_arc: Vec<f64>,
    /// Sum of the segment lengths (m), largest strain (1) and tension (N),
    /// some segment slack, elastic energy (J).
    stretched: f64,
    strain_max: f64,
    tension_max: f64,
    slack: bool,
    elastic: f64,
}

fn segments(sys: &TetherSystem, t: f64, q: &[Vec3], p: &[Vec3]) -> Segments {
    let n = sys.segments();
    let mut s = Segments {
        tensions: Vec::with_capacity(n),
        mid_arc: Vec::with_capacity(n),
        node_arc: Vec::with_capacity(n + 1),
        stretched: 0.0,
        strain_max: f64::NEG_INFINITY,
        tension_max: 0.0,
        slack: false,
        elastic: 0.0,
    };
    s.node_arc.push(0.0);
    let mut arc = 0.0;
    for k in 0..n {
        let l = sys.segment_length(k, t, q, p);
        let seg = sys.segment_state(k, t, q, p);
        s.tensions.push(seg.tension);
        s.mid_arc.push(arc + 0.5 * l);
        arc += l;
        s.node_arc.push(arc);
        s.stretched += seg.length;
        s.tension_max = s.tension_max.max(seg.tension);
        s.slack |= seg.tension <= 0.0;
        // A severed segment spans the gap between the two pieces: it has
        // neither strain nor elastic energy.
        if sys.broken_segment() != Some(k) {
            s.strain_max = s.strain_max.max(seg.strain);
            s.elastic += sys.material.strain_energy(seg.strain, l);
        }
    }
    if s.strain_max == f64::NEG_INFINITY {
        // One segment, severed: nothing is strained.
        s.strain_max = 0.0;
    }
    s
}

/// Kinetic, gravitational and rigid-body energy (J) of the bodies and
/// nodes, and the absolute centres (m, m/s) of the end bodies. A rigid
/// body's mass sits at its centre of mass, its node keeps the tether's
/// share.
fn energy_and_centres(
    sys: &TetherSystem,
    f: &FrameState,
    t: f64,
    q: &[Vec3],
    p: &[Vec3],
    m: &[f64],
    absolute: &[(Vec3, Vec3)],
) -> (f64, Ends<(Vec3, Vec3)>) {
    let n = sys.segments();
    let masses = sys.masses(t, q, p);
    let mut kinetic = 0.0;
    let mut potential = 0.0;
    let mut point = |mass: f64, (r, v): (Vec3, Vec3)| {
        kinetic += 0.5 * mass * v.norm_squared();
        potential += mass * sys.gravity.potential(&r);
    };
    let mut attitude_energy = 0.0;
    let mut node_mass = m.to_vec();
    let mut centres = Ends::new(absolute[0], absolute[n]);
    for end in End::BOTH {
        if let Some((body, _, kin)) = sys.body_kinematics(end, f, q, p) {
            let i = sys.node_of(end);
            let mb = masses.body(end);
            node_mass[i] -= mb;
            let (dx, dv) = sys.body_offset(end, f, q, p);
            let centre = f.to_inertial(&(q[0] + q[i] + dx), &(p[0] + p[i] + dv));
            point(mb, centre);
            centres[end] = centre;
            attitude_energy += rigid_body::rotational_energy(body, &kin.omega);
            if let Gravity::Central { mu, .. } = sys.gravity {
                let radial = kin.rot.transpose() * f.rot.transpose() * centre.0.normalize();
                attitude_energy +=
                    rigid_body::gravity_gradient_energy(body, mu, centre.0.norm(), &radial);
            }
        }
    }
    for i in 1..=n + 1 {
        point(node_mass[i], absolute[i - 1]);
    }
    (kinetic + potential + attitude_energy, centres)
}

/// Attitude quaternion (w >= 0) of each rigid end body in the orbital
/// frame `frame`, and its body rate.
fn attitudes(
    sys: &TetherSystem,
    f: &FrameState,
    frame: &OrbitalFrame,
    q: &[Vec3],
    p: &[Vec3],
    ends: &mut Ends<EndOutputs>,
) {
    let to_orbital =
        Mat3::from_columns(&[frame.radial, frame.along_track, frame.normal]).transpose() * f.rot;
    for (end, out) in ends.iter_mut() {
        if let Some((_, _, kin)) = sys.body_kinematics(end, f, q, p) {
            let rot = Rotation3::from_matrix_unchecked(to_orbital * kin.rot);
            let c = UnitQuaternion::from_rotation_matrix(&rot)
                .into_inner()
                .coords;
            // The sign with w >= 0 (q and -q are the same attitude).
            let sign = if c.w < 0.0 { -1.0 } else { 1.0 };
            out.attitude = [c.w * sign, c.x * sign, c.y * sign, c.z * sign];
            out.rate = kin.omega;
        }
    }
}

/// Distance, relative position of B and libration angles from the
/// straight line A to B in `frame`.
fn line_of_sight(out: &mut Outputs, frame: &OrbitalFrame, ab: Vec3) {
    out.distance = ab.norm();
    out.relative = Vec3::new(
        ab.dot(&frame.radial),
        ab.dot(&frame.along_track),
        ab.dot(&frame.normal),
    );
    if out.distance > 0.0 {
        let mut u = ab / out.distance;
        if u.dot(&frame.radial) < 0.0 {
            u = -u;
        }
        out.pitch = libm::atan2(u.dot(&frame.along_track), u.dot(&frame.radial));
        out.roll = libm::asin(u.dot(&frame.normal).clamp(-1.0, 1.0));
    }
}

/// Compute the outputs at time `t` (s) from the state `(q, p)`.
pub fn compute(
    sys: &TetherSystem,
    planet_radius: f64,
    points: usize,
    t: f64,
    q: &[Vec3],
    p: &[Vec3],
) -> Outputs {
    let n = sys.segments();
    let mut m = vec![0.0; n + 2];
    sys.node_masses(t, q, p, &mut m);
    let f = sys.frame(t);
    // Absolute positions and velocities of every node.
    let absolute: Vec<(Vec3, Vec3)> = (1..=n + 1)
        .map(|i| f.to_inertial(&(q[0] + q[i]), &(p[0] + p[i])))
        .collect();
    let mut out = Outputs {
        broken: sys.broken_segment.is_some(),
        segments: n as i32,
        reel_speed: sys.payout(t, q, p).1,
        ..Default::default()
    };
    let seg = segments(sys, t, q, p);
    let arc = seg.node_arc[n];
    out.length_stretched = seg.stretched;
    out.strain_max = seg.strain_max;
    out.tension_max = seg.tension_max;
    out.slack = seg.slack;
    out.length_unstretched = arc;
    out.elongation = out.length_stretched - arc;
    out.ends[End::A].tension = seg.tensions[0];
    out.ends[End::B].tension = seg.tensions[n - 1];
    out.tension_profile = (0..points)
        .map(|k_pt| {
            let s = arc * k_pt as f64 / (points - 1) as f64;
            interpolate(&seg.mid_arc, &seg.tensions, s)
        })
        .collect();
    out.tension_profile[0] = seg.tensions[0];
    out.tension_profile[points - 1] = seg.tensions[n - 1];

    let total: f64 = m[1..].iter().sum();
    let (mechanical, centres) = energy_and_centres(sys, &f, t, q, p, &m, &absolute);
    let (cm, cm_v) = sys.centre_of_mass(t, q, p);
    let (cm_abs, cm_vel) = f.to_inertial(&(q[0] + cm), &(p[0] + cm_v));
    out.mass_total = total;
    out.energy_total = mechanical + seg.elastic;
    for (end, e) in out.ends.iter_mut() {
        (e.position, e.velocity) = centres[end];
    }

    let frame = match sys.gravity {
        Gravity::Central { .. } => {
            out.cm_altitude = cm_abs.norm() - planet_radius;
            OrbitalFrame::of_orbit(&cm_abs, &cm_vel)
        }
        Gravity::Uniform { .. } => {
            out.cm_altitude = cm_abs.z;
            OrbitalFrame::ground()
        }
    };
    if sys.environment.active() {
        let mut scratch = vec![Vec3::zeros(); q.len()];
        let env = sys.environment_forces(t, &f, q, p, &mut scratch);
        out.drag_tether = env.drag_tether.norm();
        for (end, e) in out.ends.iter_mut() {
            e.drag = env.drag[end].norm();
        }
        out.electrodynamic = env.electrodynamic.norm();
    }
    attitudes(sys, &f, &frame, q, p, &mut out.ends);
    out.shape = shape(&frame, &seg.node_arc, &absolute, points);
    line_of_sight(&mut out, &frame, absolute[n].0 - absolute[0].0);
    out
}

/// `count` points equally spaced along the unstretched arc length, ends
/// included, from the nodes' arc coordinates `node_arc` (m, from A) and
/// absolute positions, as positions relative to the first node in `frame`
/// (m): piecewise linear between nodes, the ends exact.
fn shape(
    frame: &OrbitalFrame,
    node_arc: &[f64],
    absolute: &[(Vec3, Vec3)],
    count: usize,
) -> Vec<Vec3> {
    let origin = absolute[0].0;
    let axes = [frame.radial, frame.along_track, frame.normal];
    let total = node_arc[node_arc.len() - 1];
    let mut points = vec![Vec3::zeros(); count];
    let mut component = vec![0.0; absolute.len()];
    for (c, axis) in axes.iter().enumerate() {
        for (y, (r, _)) in component.iter_mut().zip(absolute) {
            *y = (r - origin).dot(axis);
        }
        for (k, point) in points.iter_mut().enumerate() {
            let s = total * k as f64 / (count - 1) as f64;
            point[c] = interpolate(node_arc, &component, s);
        }
    }
    points
}

/// Piecewise-linear interpolation through `(xs, ys)`, constant beyond the ends.
fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    if x <= xs[0] {
        return ys[0];
    }
    let last = xs.len() - 1;
    if x >= xs[last] {
        return ys[last];
    }
    let i = xs.partition_point(|&xi| xi <= x).clamp(1, last);
    let (x0, x1) = (xs[i - 1], xs[i]);
    let w = (x - x0) / (x1 - x0);
    ys[i - 1] * (1.0 - w) + ys[i] * w
}

#[cfg(test)]
mod tests {
    use super::interpolate;

    #[test]
    fn interpolation_is_linear_between_midpoints_and_flat_outside() {
        let xs = [0.5, 1.5, 2.5];
        let ys = [10.0, 20.0, 40.0];
        assert_eq!(interpolate(&xs, &ys, 0.0), 10.0);
        assert_eq!(interpolate(&xs, &ys, 1.0), 15.0);
        assert_eq!(interpolate(&xs, &ys, 2.0), 30.0);
        assert_eq!(interpolate(&xs, &ys, 3.0), 40.0);
    }
}
