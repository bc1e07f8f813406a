//! The sections that are not items: `version`, `[orbit]`,
//! `[environment]`, `[solver]`, `[outputs]`. Defaults and ranges are the
//! Tether FMU's (`Params::default` in crates/model/src/model/params.rs, the ranges of
//! src/interface/parameters.rs, docs/variables.md).

use super::{Item, Range, Report};
use crate::syntax;
use crate::topology::{Environment, Gravity, Method, Orbit, Outputs, Solver};
use std::f64::consts::PI;

/// The only format version there is.
pub(crate) const VERSION: u32 = 1;

/// Largest `[outputs] tension_profile_points`, the FMU's `profile.points`.
pub(crate) const MAX_PROFILE_POINTS: i64 = 1001;

/// The default orbit: the Tether FMU's, 300 km inclined 28.5 deg.
pub(crate) const ORBIT: Orbit = Orbit {
    altitude: 300e3,
    eccentricity: 0.0,
    inclination: 0.497419,
    raan: 0.0,
    arg_perigee: 0.0,
    true_anomaly: 0.0,
};

/// The default environment: the Tether FMU's Earth, J2 on, no atmosphere.
pub(crate) const ENVIRONMENT: Environment = Environment {
    gravity: Gravity::Central,
    g: 9.80665,
    mu: 3.986004418e14,
    planet_radius: 6378137.0,
    j2: 1.08262668e-3,
    rotation_rate: 7.2921159e-5,
    atmosphere: false,
    b0: 3.12e-5,
    tilt: 0.0,
    tilt_longitude: 0.0,
};

/// The default solver: implicit, relTol 1e-6, automatic step budget.
pub(crate) const SOLVER: Solver = Solver {
    method: Method::Implicit,
    rel_tol: 1e-6,
    max_steps: 0,
};

pub(super) fn version(report: &mut Report<'_, '_>, version: Option<i64>) -> u32 {
    match version {
        None => VERSION,
        Some(v) if v == i64::from(VERSION) => VERSION,
        Some(v) => {
            let message = format!("version = {v}; allowed: {VERSION}");
            report.key(&Item::network(), "version", message);
            VERSION
        }
    }
}

pub(super) fn orbit(report: &mut Report<'_, '_>, orbit: Option<&syntax::Orbit>) -> Orbit {
    let o = orbit.map_or_else(Default::default, Clone::clone);
    let item = Item::section("orbit");
    let d = ORBIT;
    let angle = Range::symmetric(10.0);
    Orbit {
        altitude: report.real(
            &item,
            "altitude",
            o.altitude,
            d.altitude,
            "m",
            Range::positive(1e9),
        ),
        eccentricity: report.real(
            &item,
            "eccentricity",
            o.eccentricity,
            d.eccentricity,
            "1",
            Range::right_open(0.0, 1.0),
        ),
        inclination: report.real(
            &item,
            "inclination",
            o.inclination,
            d.inclination,
            "rad",
            Range::closed(0.0, PI),
        ),
        raan: report.real(&item, "raan", o.raan, d.raan, "rad", angle),
        arg_perigee: report.real(
            &item,
            "arg_perigee",
            o.arg_perigee,
            d.arg_perigee,
            "rad",
            angle,
        ),
        true_anomaly: report.real(
            &item,
            "true_anomaly",
            o.true_anomaly,
            d.true_anomaly,
            "rad",
            angle,
        ),
    }
}

pub(super) fn environment(
    report: &mut Report<'_, '_>,
    environment: Option<&syntax::Environment>,
) -> Environment {
    let e = environment.map_or_else(Default::default, Clone::clone);
    let item = Item::section("environment");
    let d = ENVIRONMENT;
    Environment {
        gravity: match e.gravity {
            None | Some(syntax::Gravity::Central) => Gravity::Central,
            Some(syntax::Gravity::Uniform) => Gravity::Uniform,
        },
        g: report.real(&item, "g", e.g, d.g, "m/s2", Range::non_negative(1e3)),
        mu: report.real(&item, "mu", e.mu, d.mu, "m3/s2", Range::positive(1e22)),
        planet_radius: report.real(
            &item,
            "planet_radius",
            e.planet_radius,
            d.planet_radius,
            "m",
            Range::positive(1e9),
        ),
        j2: report.real(&item, "j2", e.j2, d.j2, "1", Range::symmetric(0.1)),
        rotation_rate: report.real(
            &item,
            "rotation_rate",
            e.rotation_rate,
            d.rotation_rate,
            "rad/s",
            Range::symmetric(1e-2),
        ),
        atmosphere: e.atmosphere.unwrap_or(d.atmosphere),
        b0: report.real(&item, "b0", e.b0, d.b0, "T", Range::non_negative(1.0)),
        tilt: report.real(&item, "tilt", e.tilt, d.tilt, "rad", Range::closed(0.0, PI)),
        tilt_longitude: report.real(
            &item,
            "tilt_longitude",
            e.tilt_longitude,
            d.tilt_longitude,
            "rad",
            Range::symmetric(10.0),
        ),
    }
}

pub(super) fn solver(report: &mut Report<'_, '_>, solver: Option<&syntax::Solver>) -> Solver {
    let item = Item::section("solver");
    let d = SOLVER;
    let Some(s) = solver else { return d };
    let max_steps = match s.max_steps {
        None => d.max_steps,
        Some(n) => match u32::try_from(n) {
            Ok(n) if n <= 1_000_000_000 => n,
            _ => {
                report.key(
                    &item,
                    "max_steps",
                    format!("max_steps = {n}; allowed: [0, 1e9]"),
                );
                d.max_steps
            }
        },
    };
    Solver {
        method: match s.method {
            None | Some(syntax::Method::Implicit) => Method::Implicit,
            Some(syntax::Method::Explicit) => Method::Explicit,
        },
        rel_tol: report.real(
            &item,
            "rel_tol",
            s.rel_tol,
            d.rel_tol,
            "1",
            Range::closed(1e-12, 1e-2),
        ),
        max_steps,
    }
}

pub(super) fn outputs(report: &mut Report<'_, '_>, outputs: Option<&syntax::Outputs>) -> Outputs {
    let item = Item::section("outputs");
    let Some(o) = outputs else {
        return Outputs {
            segment_elongation: false,
            tension_profile_points: 0,
        };
    };
    let points = match o.tension_profile_points {
        None => 0,
        Some(n) if n == 0 || (2..=MAX_PROFILE_POINTS).contains(&n) => n as u32,
        Some(n) => {
            let message = format!(
                "tension_profile_points = {n}; allowed: 0 (none) or [2, {MAX_PROFILE_POINTS}]"
            );
            report.key(&item, "tension_profile_points", message);
            0
        }
    };
    Outputs {
        segment_elongation: o.segment_elongation.unwrap_or(false),
        tension_profile_points: points,
    }
}
