//! The parameters of a run, in SI units, grouped by concern: the physical
//! system ([`PhysicsParams`]), the reel ([`ReelParams`]), the integrator
//! ([`SolverParams`]), the linear analysis ([`AnalysisParams`]) and the
//! resolution of the profile outputs ([`OutputParams`]). Each group is
//! defined in the module of its concept and re-exported here; the defaults
//! of all of them are [`Params::default`]'s.
//!
//! Their names and supported ranges are the rows of the FMU's variable
//! table (`tether_fmu::interface`), which checks every value against its
//! range and the relations between them (`tether_fmu::interface::validate`) before a
//! run is built.

pub use super::end::EndParams;
use super::end::Ends;
pub use super::environment::{EnvironmentParams, MagneticParams};
pub use super::gravity::{GravityModel, GravityParams, PlanetParams};
pub use super::init::InitialParams;
pub use super::orbit::OrbitParams;
pub use super::outputs::OutputParams;
pub use super::reel::{DriveLimits, ReelParams};
pub use super::rigid_body::BodyParams;
pub use super::tether::{LineParams, Material};
pub use crate::solver::{Method, SolverParams};

/// All parameters of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// The physical system.
    pub physics: PhysicsParams,
    /// The reel at A.
    pub reel: ReelParams,
    /// The integrator.
    pub solver: SolverParams,
    /// The linear analysis.
    pub analysis: AnalysisParams,
    /// The profile outputs.
    pub outputs: OutputParams,
}

/// The physical system: the planet and its fields, the orbit, the end
/// bodies, the tether between them and the state they start in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhysicsParams {
    /// The central body.
    pub planet: PlanetParams,
    /// The gravity field.
    pub gravity: GravityParams,
    /// The reference point's orbit at t = 0 (central gravity).
    pub orbit: OrbitParams,
    /// The end bodies.
    pub ends: Ends<EndParams>,
    /// A follows its unperturbed path: the reference orbit, or the origin
    /// under uniform gravity (B has no such option).
    pub a_fixed: bool,
    /// The tether.
    pub tether: LineParams,
    /// The atmosphere and the magnetic field.
    pub environment: EnvironmentParams,
    /// The initial state.
    pub initial: InitialParams,
}

/// Largest supported segment count at t = 0.
pub const MAX_SEGMENTS: i32 = 100_000;

impl Params {
    /// Nominal unstretched length of the segments inserted or removed at the
    /// reel when `deployed` metres are deployed (m): the reel's segment
    /// length when set, else `deployed` over the initial segment count. The
    /// default keeps the mesh at about that many segments per e-fold of
    /// deployed length while paying out (100 m to 20 km with 20 segments:
    /// about 120 segments, fine near B, as coarse near A as the initial mesh
    /// was for its length), and re-divides the remaining tether while
    /// retrieving, so that a short tether is still resolved.
    pub fn nominal_segment_length(&self, deployed: f64) -> f64 {
        if self.reel.segment_length > 0.0 {
            self.reel.segment_length
        } else {
            deployed / self.physics.tether.segments.max(1) as f64
        }
    }

    /// These parameters changed by `change` (for tests: the defaults with a
    /// few of them changed).
    pub fn with(mut self, change: impl FnOnce(&mut Params)) -> Params {
        change(&mut self);
        self
    }
}

impl Default for Params {
    /// The FMU's defaults: a TSS-like system, a 20 km, 1e5 N tether between
    /// a 100 t orbiter and a 500 kg subsatellite in a 300 km orbit inclined
    /// 28.5 deg, on the local vertical at its equilibrium stretch.
    fn default() -> Self {
        Params {
            physics: PhysicsParams::default(),
            reel: ReelParams {
                min_length: 10.0,
                segment_length: 0.0,
                tension_mode: false,
                inertia: 10.0,
                limits: DriveLimits {
                    max_speed: 25.0,
                    max_acceleration: 5.0,
                },
            },
            solver: SolverParams {
                method: Method::Implicit,
                max_steps: 0,
                rel_tol: 1e-6,
            },
            analysis: AnalysisParams {
                modes: false,
                modes_count: super::outputs::MODES as i32,
                interval: 0.0,
                export_file: String::new(),
                export_time: 0.0,
            },
            outputs: OutputParams {
                profile_points: super::outputs::PROFILE_POINTS as i32,
            },
        }
    }
}

impl Default for PhysicsParams {
    /// The physical system of [`Params::default`].
    fn default() -> Self {
        PhysicsParams {
            planet: PlanetParams {
                mu: 3.986004418e14,
                radius: 6378137.0,
                j2: 1.08262668e-3,
                rotation_rate: 7.2921159e-5,
            },
            gravity: GravityParams {
                model: GravityModel::Central,
                g: 9.80665,
            },
            orbit: OrbitParams {
                altitude: 300e3,
                eccentricity: 0.0,
                inclination: 0.497419,
                raan: 0.0,
                arg_perigee: 0.0,
                true_anomaly: 0.0,
            },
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
            a_fixed: false,
            tether: LineParams {
                length: 20e3,
                segments: 20,
                material: Material {
                    ea: 1e5,
                    // damping / EA = 2e-3 s: seed 002's Kevlar time constant.
                    damping: 200.0,
                    kappa: 0.0,
                },
                linear_density: 5e-3,
                drag_coefficient: 2.2,
                diameter: 2.5e-3,
                breaking_tension: 0.0,
            },
            environment: EnvironmentParams {
                exponential_atmosphere: false,
                magnetic: MagneticParams {
                    b0: 3.12e-5,
                    tilt: 0.0,
                    tilt_longitude: 0.0,
                },
            },
            initial: InitialParams {
                pitch: 0.0,
                roll: 0.0,
                pitch_rate: 0.0,
                roll_rate: 0.0,
                deploy_up: true,
                equilibrium_stretch: true,
                trim: false,
            },
        }
    }
}

impl Default for EndParams {
    /// A point mass of no mass (to be set), the free-molecular drag
    /// coefficient and no drag area.
    fn default() -> Self {
        EndParams {
            mass: 0.0,
            drag_coefficient: 2.2,
            drag_area: 0.0,
            body: BodyParams::default(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_match_the_interface() {
        let p = Params::default();
        assert_eq!(p.physics.planet.mu, 3.986004418e14);
        assert_eq!(p.physics.tether.segments, 20);
        let phys = &p.physics;
        assert!(phys.initial.deploy_up && phys.initial.equilibrium_stretch && !phys.a_fixed);
        assert_eq!(p.solver.method, Method::Implicit);
    }
}

/// The linear analysis' parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct AnalysisParams {
    /// The modes are analysed at the start of the run (and every
    /// `interval`).
    pub modes: bool,
    /// Modes reported, slowest first.
    pub modes_count: i32,
    /// Simulated time between analyses after the start (s); 0: at the
    /// start only. It may change during a run.
    pub interval: f64,
    /// The MAT-file the linear model is written to; empty: none. It may
    /// change during a run.
    pub export_file: String,
    /// When the linear model is written (s): at the first communication
    /// point at or after it (at the start if it is not after the start
    /// time). It may change during a run.
    pub export_time: f64,
}

impl AnalysisParams {
    /// The modes reported, as a length.
    pub fn modes_count(&self) -> usize {
        usize::try_from(self.modes_count).unwrap_or(0)
    }
}
