//! The initial state (docs/interface.md, "Frames and the initial state"):
//! the centre of mass (A when fixed) on the orbit of the `orbit.*`
//! elements, the tether straight at `init.pitch` / `init.roll` from the
//! local vertical, the whole system
//! turning rigidly with the orbital frame plus the initial libration rates,
//! and each segment at the stretch of the relative equilibrium on the local
//! vertical (quiet start) or unstretched.
//!
//! When the reel is already paying out at t = 0 (`reel.rate` set before
//! initialisation), the deployed tether and B start moving away from A at
//! the payout speed, as in steady deployment; otherwise the start would be
//! an impulsive jerk of the reel.

use super::end::{End, Ends};
use super::environment::Environment;
use super::error_norm::ErrorScales;
use super::frame::{FrameState, Reference, Trajectory};
use super::gravity::Gravity;
use super::orbit::KeplerOrbit;
use super::params::{GravityModel, Params, PhysicsParams};
use super::rigid_body::{rotation_from_matrix, RigidBody};
use super::system::{EndBody, TensionReel, TetherSystem};
use crate::solver::Vec3;
use fmu_core::table::format_real;

/// The initial state's parameters: the straight line's direction and
/// libration rates, its stretch, or the relative equilibrium.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitialParams {
    /// In-plane libration angle of the straight tether (rad).
    pub pitch: f64,
    /// Out-of-plane libration angle of the straight tether (rad).
    pub roll: f64,
    /// Pitch rate relative to the orbital frame (rad/s).
    pub pitch_rate: f64,
    /// Roll rate relative to the orbital frame (rad/s).
    pub roll_rate: f64,
    /// B starts above A (radially outwards; up under uniform gravity),
    /// else below.
    pub deploy_up: bool,
    /// The segments start at the stretch of the relative equilibrium on
    /// the local vertical, else unstretched.
    pub equilibrium_stretch: bool,
    /// Start at the relative equilibrium under the initial inputs (the
    /// linear analysis' trim) instead of the straight line.
    pub trim: bool,
}

/// The orbital frame at the reference point: radial, along-track and normal
/// unit vectors (ground frame: z, x, y) and the frame's angular velocity.
#[derive(Clone, Copy, Debug)]
pub struct OrbitalFrame {
    pub radial: Vec3,
    pub along_track: Vec3,
    pub normal: Vec3,
    /// Angular velocity of the frame (rad/s).
    pub omega: Vec3,
}

impl OrbitalFrame {
    /// The frame of a body at `r` (m) moving at `v` (m/s) around the origin.
    pub fn of_orbit(r: &Vec3, v: &Vec3) -> Self {
        let h = r.cross(v);
        let radial = r.normalize();
        let normal = h.normalize();
        Self {
            radial,
            along_track: normal.cross(&radial),
            normal,
            omega: h / r.norm_squared(),
        }
    }

    /// The ground frame of uniform gravity: "radial" is up (z), "along-track"
    /// is x, "normal" is y.
    pub fn ground() -> Self {
        Self {
            radial: Vec3::z(),
            along_track: Vec3::x(),
            normal: Vec3::y(),
            omega: Vec3::zeros(),
        }
    }

    /// Unit vector at pitch `theta` and roll `phi` from the radial direction
    /// (docs/physics.md section 4), and its derivatives with respect to both.
    pub fn direction(&self, theta: f64, phi: f64) -> (Vec3, Vec3, Vec3) {
        let (st, ct) = libm::sincos(theta);
        let (sp, cp) = libm::sincos(phi);
        let u = self.radial * (cp * ct) + self.along_track * (cp * st) + self.normal * sp;
        let du_dtheta = (self.along_track * ct - self.radial * st) * cp;
        let du_dphi = self.normal * cp - (self.radial * ct + self.along_track * st) * sp;
        (u, du_dtheta, du_dphi)
    }
}

/// The initial system, positions and velocities.
pub struct InitialState {
    pub system: TetherSystem,
    /// The scales of the integrator's error norm.
    pub scales: ErrorScales,
    pub q: Vec<Vec3>,
    pub p: Vec<Vec3>,
}

/// Build the initial state at time `t0` (s) with the reel paying out at
/// `reel_rate` (m/s). Parameters must already be valid.
pub fn initial_state(params: &Params, t0: f64, reel_rate: f64) -> Result<InitialState, String> {
    let phys = &params.physics;
    let n = phys.tether.segments as usize;
    let l = phys.tether.length / n as f64;
    let origin = origin(phys, t0);
    let mut system = tether_system(params, &origin, vec![l; n], t0, reel_rate);
    let (mut q, mut p, strains) = straight_line(phys, &system, &origin, t0, reel_rate);
    // To components and rates in the reference's rotating frame.
    let f = system.trajectory.reference().frame_at(t0);
    for (x, v) in q.iter_mut().zip(p.iter_mut()) {
        (*x, *v) = f.from_inertial(x, v);
    }
    add_extra_blocks(phys, &mut system, &f, &mut q, &mut p, reel_rate)?;
    if phys.a_fixed {
        p[1] = Vec3::zeros();
    } else {
        system.recentre(t0, &mut q, &mut p);
        q[0] = Vec3::zeros();
        p[0] = Vec3::zeros();
    }
    if !q
        .iter()
        .chain(p.iter())
        .all(|v| v.iter().all(|x| x.is_finite()))
    {
        return Err(format!(
            "the initial state is not finite; {}",
            orbit_summary(phys)
        ));
    }
    check_above_surface(phys, &system, &f, &q, &strains)?;
    let scales = ErrorScales::new(phys, origin.omega_ref);
    Ok(InitialState {
        system,
        scales,
        q,
        p,
    })
}

/// Where the state is measured from at `t0`.
struct Origin {
    gravity: Gravity,
    reference: Reference,
    /// The orbital frame at the reference point.
    frame: OrbitalFrame,
    /// Inertial position of the reference point (m).
    r_ref: Vec3,
    /// Characteristic angular rate of the motion (rad/s): the mean motion of
    /// the orbit, or the pendulum rate under uniform gravity.
    omega_ref: f64,
}

/// The gravity model and the reference of the state at `t0` (s): the orbit
/// of the `orbit.*` elements, or the fixed ground frame.
fn origin(phys: &PhysicsParams, t0: f64) -> Origin {
    let planet = &phys.planet;
    match phys.gravity.model {
        GravityModel::Central => {
            let el = phys.orbit.elements(planet.radius);
            let orbit = KeplerOrbit::from_elements(planet.mu, &el, t0);
            let gravity = Gravity::Central {
                mu: planet.mu,
                radius: planet.radius,
                j2: planet.j2,
            };
            let omega = (planet.mu / orbit.semi_major_axis().powi(3)).sqrt();
            Origin {
                gravity,
                reference: Reference::Kepler(orbit),
                frame: OrbitalFrame::of_orbit(&orbit.r0, &orbit.v0),
                r_ref: orbit.r0,
                omega_ref: omega,
            }
        }
        GravityModel::Uniform => {
            let omega = (phys.gravity.g / phys.tether.length).sqrt().max(1e-6);
            Origin {
                gravity: Gravity::Uniform { g: phys.gravity.g },
                reference: Reference::Fixed,
                frame: OrbitalFrame::ground(),
                r_ref: Vec3::zeros(),
                omega_ref: omega,
            }
        }
    }
}

/// The system of `params` with segments of unstretched lengths `seg_len`
/// (m) at `t0` (s), the reel paying out at `reel_rate` (m/s); point-mass
/// ends (rigid bodies are added with their attitude blocks).
fn tether_system(
    params: &Params,
    origin: &Origin,
    seg_len: Vec<f64>,
    t0: f64,
    reel_rate: f64,
) -> TetherSystem {
    let (phys, reel) = (&params.physics, &params.reel);
    TetherSystem {
        gravity: origin.gravity,
        material: phys.tether.material,
        density: phys.tether.linear_density,
        ends: Ends(phys.ends.0.map(|e| EndBody {
            mass: e.mass,
            thrust: Vec3::zeros(),
            drag_area: e.drag_coefficient * e.drag_area,
            rigid: None,
        })),
        seg_len,
        trajectory: Trajectory::new(origin.reference),
        a_prescribed: phys.a_fixed,
        t_ref: t0,
        reel_rate,
        environment: environment(phys, 0.0),
        broken_segment: None,
        tension_reel: reel.tension_mode.then_some(TensionReel {
            command: 0.0,
            inertia: reel.inertia,
            locked: false,
            limits: reel.limits,
        }),
    }
}

/// The nodes on the straight tether at `init.pitch` / `init.roll`, turning
/// with the orbital frame plus the libration rates, the deployed part moving
/// out at `reel_rate` (m/s): inertial offsets from the reference point (m)
/// and their rates (m/s), and the segments' strains (1).
fn straight_line(
    phys: &PhysicsParams,
    system: &TetherSystem,
    origin: &Origin,
    t0: f64,
    reel_rate: f64,
) -> (Vec<Vec3>, Vec<Vec3>, Vec<f64>) {
    let n = system.segments();
    let l = system.seg_len[0];
    let frame = &origin.frame;
    let mut masses = vec![0.0; n + 2];
    system.node_masses(t0, &[], &[], &mut masses);
    let init = &phys.initial;
    let sign = if init.deploy_up { 1.0 } else { -1.0 };
    let strains = if init.equilibrium_stretch {
        equilibrium_strains(phys, system, &masses, &origin.r_ref, frame, sign)
    } else {
        vec![0.0; n]
    };
    let (s_node, pivot) = stations(l, &strains, &masses, phys.a_fixed);
    let (u, du_dtheta, du_dphi) = frame.direction(init.pitch, init.roll);
    let line = u * sign;
    let libration_velocity = du_dtheta * init.pitch_rate + du_dphi * init.roll_rate;
    let mut q = vec![Vec3::zeros(); n + 2];
    let mut p = vec![Vec3::zeros(); n + 2];
    for i in 1..n + 2 {
        let sigma = s_node[i] - pivot;
        q[i] = line * sigma;
        p[i] = frame.omega.cross(&q[i]) + libration_velocity * (sign * sigma);
        if i >= 2 {
            p[i] += line * (reel_rate * (1.0 + strains[0]));
        }
    }
    (q, p, strains)
}

/// Extra blocks: the reel's payout (zero since t_ref) at the initial
/// speed `reel_rate` (m/s), then the rigid bodies' attitudes, aligned with
/// the orbital frame of `f` and turning at their initial rates relative to
/// it.
fn add_extra_blocks(
    phys: &PhysicsParams,
    system: &mut TetherSystem,
    f: &FrameState,
    q: &mut Vec<Vec3>,
    p: &mut Vec<Vec3>,
    reel_rate: f64,
) -> Result<(), String> {
    if system.tension_reel.is_some() {
        q.push(Vec3::zeros());
        p.push(Vec3::new(reel_rate, 0.0, 0.0));
    }
    let aligned = rotation_from_matrix(&f.orbital_basis(&Vec3::zeros(), &Vec3::zeros()))
        .ok_or_else(|| {
            format!(
                "the orbital frame at t = 0 is not finite; {}",
                orbit_summary(phys)
            )
        })?;
    for end in End::BOTH {
        let body = &phys.ends[end].body;
        if body.rigid {
            system.ends[end].rigid = Some(RigidBody {
                inertia: body.inertia_matrix(),
                attachment: Vec3::from(body.attachment),
                reference: aligned,
                torque: Vec3::zeros(),
            });
        }
    }
    for body in [&phys.ends[End::A].body, &phys.ends[End::B].body] {
        if body.rigid {
            q.push(Vec3::zeros());
            p.push(Vec3::from(body.initial_rate));
        }
    }
    Ok(())
}

/// In central gravity, every node of the initial state `q` (frame `f`)
/// must lie above the planet's surface; `strains` (1) for the message.
fn check_above_surface(
    phys: &PhysicsParams,
    system: &TetherSystem,
    f: &FrameState,
    q: &[Vec3],
    strains: &[f64],
) -> Result<(), String> {
    let Gravity::Central { .. } = system.gravity else {
        return Ok(());
    };
    let l = system.seg_len[0];
    for (i, x) in q.iter().enumerate().skip(1) {
        let r = (f.k + x).norm();
        if r <= phys.planet.radius {
            let stretched: f64 = strains.iter().map(|e| l * (1.0 + e)).sum();
            return Err(format!(
                "the initial tether reaches below the planet surface: node {i} at radius {r:e} m < planet.radius = {} m, with orbit.altitude = {} m, tether.length = {} m ({} m stretched; tether.EA = {} N, tether.linearDensity = {} kg/m), endA.mass = {} kg, endB.mass = {} kg; allowed: parameters that keep the whole initial tether above the surface",
                format_real(phys.planet.radius),
                format_real(phys.orbit.altitude),
                format_real(phys.tether.length),
                format_real(stretched),
                format_real(phys.tether.material.ea),
                format_real(phys.tether.linear_density),
                format_real(phys.ends[End::A].mass),
                format_real(phys.ends[End::B].mass),
            ));
        }
    }
    Ok(())
}

/// The parameters that shape the initial state, for messages.
fn orbit_summary(phys: &PhysicsParams) -> String {
    format!(
        "planet.mu = {} m3/s2, planet.radius = {} m, orbit.altitude = {} m, orbit.eccentricity = {}, tether.length = {} m, tether.EA = {} N, tether.linearDensity = {} kg/m, endA.mass = {} kg, endB.mass = {} kg",
        format_real(phys.planet.mu),
        format_real(phys.planet.radius),
        format_real(phys.orbit.altitude),
        format_real(phys.orbit.eccentricity),
        format_real(phys.tether.length),
        format_real(phys.tether.material.ea),
        format_real(phys.tether.linear_density),
        format_real(phys.ends[End::A].mass),
        format_real(phys.ends[End::B].mass),
    )
}

/// The environment of the physical system, with tether current `current`
/// (A).
pub fn environment(phys: &PhysicsParams, current: f64) -> Environment {
    let magnetic = &phys.environment.magnetic;
    Environment {
        atmosphere: phys.environment.exponential_atmosphere
            && phys.gravity.model == GravityModel::Central,
        radius: phys.planet.radius,
        rotation_rate: phys.planet.rotation_rate,
        tether_cd: phys.tether.drag_coefficient,
        tether_diameter: phys.tether.diameter,
        b0: magnetic.b0,
        tilt: magnetic.tilt,
        tilt_longitude: magnetic.tilt_longitude,
        current,
    }
}

/// Distance of each node from A along the straight tether (m, indexed like
/// the state: `[1]` is A) for segments of unstretched length `l` at
/// `strains`, and the distance of the pivot (the centre of mass, or A when A
/// is prescribed) from A.
fn stations(l: f64, strains: &[f64], masses: &[f64], a_prescribed: bool) -> (Vec<f64>, f64) {
    let n = strains.len();
    let mut s_node = vec![0.0; n + 2];
    for k in 0..n {
        s_node[k + 2] = s_node[k + 1] + l * (1.0 + strains[k]);
    }
    let pivot = if a_prescribed {
        0.0
    } else {
        let total: f64 = masses[1..].iter().sum();
        (1..n + 2).map(|i| masses[i] * s_node[i]).sum::<f64>() / total
    };
    (s_node, pivot)
}

/// Strains of the relative equilibrium on the local vertical: the tension
/// of each segment balances gravity (J2 included), the centrifugal force of
/// the frame turning at the orbit's rate (the rate the initial velocities
/// use) and the tension of the next one, summed from B inwards, relative to
/// the centre of mass (to A when A is prescribed). The stretch changes the
/// positions, so this is iterated (strains are small; four passes converge
/// to rounding for any realistic tether).
fn equilibrium_strains(
    phys: &PhysicsParams,
    system: &TetherSystem,
    masses: &[f64],
    r_ref: &Vec3,
    frame: &OrbitalFrame,
    sign: f64,
) -> Vec<f64> {
    let n = system.segments();
    let l = system.seg_len[0];
    let mut strains = vec![0.0; n];
    let line = frame.radial * sign;
    for _ in 0..4 {
        let (s_node, pivot) = stations(l, &strains, masses, phys.a_fixed);
        let positions: Vec<Vec3> = (0..n + 2)
            .map(|i| r_ref + line * (s_node[i] - pivot))
            .collect();
        // Specific force along the line at each node in the frame turning at
        // the orbit's rate (m/s^2, pointing away from A): gravity (with J2)
        // plus centrifugal.
        let omega2 = frame.omega.norm_squared();
        let mut along: Vec<f64> = (0..n + 2)
            .map(|i| {
                (system.gravity.acceleration(&positions[i]) + positions[i] * omega2).dot(&line)
            })
            .collect();
        if !phys.a_fixed {
            // Relative to the centre of mass, which carries the mean: the
            // recursion then closes exactly at A whatever the rate, and a free
            // fall under uniform gravity gives zero tension.
            let total: f64 = masses[1..].iter().sum();
            let mean = (1..n + 2).map(|i| masses[i] * along[i]).sum::<f64>() / total;
            for a in along.iter_mut() {
                *a -= mean;
            }
        }
        let mut tension = 0.0;
        for s in (0..n).rev() {
            // Segment s holds node s+2 and everything beyond it.
            tension += masses[s + 2] * along[s + 2];
            strains[s] = if tension > 0.0 {
                system.material.strain_at(tension)
            } else {
                0.0
            };
        }
    }
    strains
}
