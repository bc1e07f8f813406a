//! Model parameters in SI units, with their defaults ([`Params::default`]).
//! Their FMI names, supported ranges and meanings are the rows of the
//! FMU's variable table (`crate::interface`), which checks every value
//! against its range; [`Params::validate`] checks the relations between
//! parameters.

use super::end::{End, Ends};
use fmu_core::table::format_real;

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
    /// The end bodies.
    pub ends: Ends<EndParams>,
    /// A follows its unperturbed path (`endA.fixed`; B has no such option).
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
    /// Largest payout or retrieval speed of a tension-mode reel (m/s).
    pub reel_max_speed: f64,
    /// Largest payout acceleration of a tension-mode reel, either way
    /// (m/s^2).
    pub reel_max_acceleration: f64,
    /// The linear analysis (modes) is made at initialization.
    pub analysis_modes: bool,
    /// Points of the tension profile and the shape, from A to B (FMI 3.0
    /// structural parameter `profile.points`; FMI 2.0 has 11).
    pub profile_points: i32,
    /// Modes the linear analysis reports (FMI 3.0 structural parameter
    /// `modes.count`; FMI 2.0 has 8).
    pub modes_count: i32,
    /// Simulated time between analyses after initialization (s); 0: at
    /// initialization only. Tunable.
    pub analysis_interval: f64,
    /// Start at the relative equilibrium under the initial inputs (the
    /// linear analysis' trim) instead of the straight line.
    pub init_trim: bool,
    /// The MAT-file the linear model is written to; empty: none. Tunable.
    pub analysis_export_file: String,
    /// When the linear model is written (s): at the first communication
    /// point at or after it (at initialization if it is not after the
    /// start). Tunable.
    pub analysis_export_time: f64,
}

/// The parameters of one end body (`endA.*`, `endB.*`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndParams {
    /// Mass at t = 0 (kg); A's includes the tether still on its reel.
    pub mass: f64,
    /// Drag coefficient (1).
    pub drag_coefficient: f64,
    /// Drag reference area (m^2); 0: no drag.
    pub drag_area: f64,
    /// Rigid-body description.
    pub body: BodyParams,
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

impl Params {
    /// `profile.points`, as a length.
    pub fn profile_points(&self) -> usize {
        usize::try_from(self.profile_points).unwrap_or(0)
    }

    /// `modes.count`, as a length.
    pub fn modes_count(&self) -> usize {
        usize::try_from(self.modes_count).unwrap_or(0)
    }
}

impl Default for Params {
    /// The FMU's defaults: a TSS-like system, a 20 km, 1e5 N tether between
    /// a 100 t orbiter and a 500 kg subsatellite in a 300 km orbit inclined
    /// 28.5 deg, on the local vertical at its equilibrium stretch.
    fn default() -> Self {
        Params {
            planet_mu: 3.986004418e14,
            planet_radius: 6378137.0,
            planet_j2: 1.08262668e-3,
            planet_rotation_rate: 7.2921159e-5,
            gravity_model: GravityModel::Central,
            gravity_g: 9.80665,
            orbit_altitude: 300e3,
            orbit_eccentricity: 0.0,
            orbit_inclination: 0.497419,
            orbit_raan: 0.0,
            orbit_arg_perigee: 0.0,
            orbit_true_anomaly: 0.0,
            ends: Ends::new(
                EndParams {
                    mass: 1e5,
                    body: BodyParams {
                        inertia: [1e7, 1e7, 1e7, 0.0, 0.0, 0.0],
                        ..BodyParams::default()
                    },
                    ..EndParams::default()
                },
                EndParams {
                    mass: 500.0,
                    body: BodyParams {
                        inertia: [125.0, 125.0, 125.0, 0.0, 0.0, 0.0],
                        ..BodyParams::default()
                    },
                    ..EndParams::default()
                },
            ),
            end_a_fixed: false,
            tether_length: 20e3,
            tether_ea: 1e5,
            tether_linear_density: 5e-3,
            // damping / EA = 2e-3 s: seed 002's Kevlar time constant.
            tether_damping: 200.0,
            tether_kappa: 0.0,
            atmosphere_exponential: false,
            tether_drag_coefficient: 2.2,
            tether_diameter: 2.5e-3,
            magnetic_b0: 3.12e-5,
            magnetic_tilt: 0.0,
            magnetic_tilt_longitude: 0.0,
            tether_breaking_tension: 0.0,
            tether_segments: 20,
            init_pitch: 0.0,
            init_roll: 0.0,
            init_pitch_rate: 0.0,
            init_roll_rate: 0.0,
            init_deploy_up: true,
            init_equilibrium_stretch: true,
            solver_method: SolverMethod::Implicit,
            solver_max_steps: 0,
            solver_rel_tol: 1e-6,
            reel_min_length: 10.0,
            reel_segment_length: 0.0,
            reel_tension_mode: false,
            reel_inertia: 10.0,
            reel_max_speed: 25.0,
            reel_max_acceleration: 5.0,
            analysis_modes: false,
            profile_points: crate::model::outputs::PROFILE_POINTS as i32,
            modes_count: crate::model::outputs::MODES as i32,
            analysis_interval: 0.0,
            init_trim: false,
            analysis_export_file: String::new(),
            analysis_export_time: 0.0,
        }
    }
}

impl Default for EndParams {
    fn default() -> Self {
        EndParams {
            mass: 0.0,
            drag_coefficient: 2.2,
            drag_area: 0.0,
            body: BodyParams::default(),
        }
    }
}

impl Params {
    /// Validate the relations between parameters (each value's own range
    /// is the variable table's to check). All problems are reported, one
    /// per line.
    pub fn validate(&self) -> Result<(), String> {
        let mut problems = Vec::new();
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
        for (end, p) in self.ends.iter() {
            if p.body.rigid {
                problems.extend(p.body.check(end.prefix()));
            }
        }
        if self.ends[End::A].body.rigid && self.end_a_fixed {
            problems.push("endA.rigid = true with endA.fixed = true: a prescribed A has no attitude dynamics; allowed: at most one of them true".to_string());
        }
        if problems.is_empty() {
            Ok(())
        } else {
            Err(problems.join("\n"))
        }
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
    fn unphysical_inertia_tensors_are_named_with_their_moments() {
        let mut p = Params::default();
        let b = &mut p.ends[End::B].body;
        b.rigid = true;
        b.inertia = [100.0, 100.0, 300.0, 0.0, 0.0, 0.0];
        let msg = p.validate().unwrap_err();
        assert!(
            msg.contains("endB.inertia.xx = 100") && msg.contains("I3 <= I1 + I2"),
            "{msg}"
        );
        p.ends[End::B].body.inertia = [100.0, 100.0, 100.0, 150.0, 0.0, 0.0];
        let msg = p.validate().unwrap_err();
        assert!(msg.contains("not positive definite"), "{msg}");
        p.ends[End::B].body.inertia = [100.0, 100.0, 300.0, 0.0, 0.0, 0.0];
        p.ends[End::B].body.rigid = false;
        p.validate().expect("ignored for a point mass");
        p.ends[End::A].body.rigid = true;
        p.end_a_fixed = true;
        assert!(p
            .validate()
            .unwrap_err()
            .contains("endA.rigid = true with endA.fixed = true"));
    }
}
