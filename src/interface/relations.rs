//! The relations between Tether's parameters, which no row's range can
//! check alone, in the FMU's variable names: a problem names the
//! variables, their values and what is allowed, as the table's range
//! checks do. The physics of a check is the model's (what makes an
//! inertia tensor physical: `model::rigid_body`); its message is here.

use crate::model::end::End;
use crate::model::params::{BodyParams, Params};
use crate::model::rigid_body::UnphysicalInertia;
use fmu_core::table::format_real;

/// Check the relations between parameters (each value's own range is the
/// variable table's to check) before a run is built from them. All
/// problems are reported, one per line.
pub fn validate(params: &Params) -> Result<(), String> {
    let mut problems = Vec::new();
    let (phys, reel) = (&params.physics, &params.reel);
    let (length, segments) = (phys.tether.length, phys.tether.segments.max(1) as f64);
    if reel.segment_length > 0.0 && reel.segment_length < 1e-3 * length / segments {
        problems.push(format!(
            "reel.segmentLength = {:e} m is below 1e-3 of the initial segment length {:e} m; allowed: 0 or [{:e}, 1e8] m",
            reel.segment_length,
            length / segments,
            1e-3 * length / segments
        ));
    }
    for (end, p) in phys.ends.iter() {
        if p.body.rigid {
            problems.extend(inertia_problem(&p.body, end.prefix()));
        }
    }
    if phys.ends[End::A].body.rigid && phys.a_fixed {
        problems.push("endA.rigid = true with endA.fixed = true: a prescribed A has no attitude dynamics; allowed: at most one of them true".to_string());
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems.join("\n"))
    }
}

/// The problem with the inertia tensor of the body of the end whose
/// variables start with `end`, if it is not that of a real mass
/// distribution.
fn inertia_problem(body: &BodyParams, end: &str) -> Option<String> {
    let unphysical = body.unphysical_inertia()?;
    let [xx, yy, zz, xy, xz, yz] = body.inertia;
    let listed = format!(
        "{end}.inertia.xx = {}, .yy = {}, .zz = {}, .xy = {}, .xz = {}, .yz = {} kg.m2",
        format_real(xx),
        format_real(yy),
        format_real(zz),
        format_real(xy),
        format_real(xz),
        format_real(yz)
    );
    Some(match unphysical {
        UnphysicalInertia::NotPositiveDefinite([a, b, c]) => format!("{listed} is not positive definite (principal moments {a:e}, {b:e}, {c:e}); allowed: a positive definite tensor"),
        UnphysicalInertia::LargestExceedsSum([a, b, c]) => format!("{listed} has principal moments {a:e}, {b:e}, {c:e}: the largest exceeds the sum of the other two, which no mass distribution gives; allowed: I3 <= I1 + I2"),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        validate(&Params::default()).expect("defaults valid");
    }

    #[test]
    fn a_reel_segment_below_a_thousandth_of_the_initial_one_is_named() {
        let mut p = Params::default();
        p.reel.segment_length = 0.5;
        let msg = validate(&p).unwrap_err();
        assert_eq!(msg, "reel.segmentLength = 5e-1 m is below 1e-3 of the initial segment length 1e3 m; allowed: 0 or [1e0, 1e8] m");
        p.reel.segment_length = 1.0;
        validate(&p).expect("at the bound");
    }

    #[test]
    fn unphysical_inertia_tensors_are_named_with_their_moments() {
        let mut p = Params::default();
        let b = &mut p.physics.ends[End::B].body;
        b.rigid = true;
        b.inertia = [100.0, 100.0, 300.0, 0.0, 0.0, 0.0];
        let msg = validate(&p).unwrap_err();
        assert!(
            msg.contains("endB.inertia.xx = 100") && msg.contains("I3 <= I1 + I2"),
            "{msg}"
        );
        p.physics.ends[End::B].body.inertia = [100.0, 100.0, 100.0, 150.0, 0.0, 0.0];
        let msg = validate(&p).unwrap_err();
        assert!(msg.contains("not positive definite"), "{msg}");
        p.physics.ends[End::B].body.inertia = [100.0, 100.0, 300.0, 0.0, 0.0, 0.0];
        p.physics.ends[End::B].body.rigid = false;
        validate(&p).expect("ignored for a point mass");
        p.physics.ends[End::A].body.rigid = true;
        p.physics.a_fixed = true;
        assert!(validate(&p)
            .unwrap_err()
            .contains("endA.rigid = true with endA.fixed = true"));
    }

    /// The FMU checks the relations wherever it builds a run: the preview
    /// of initialization mode's outputs and the initialization itself.
    #[test]
    fn the_fmu_refuses_a_relation_that_does_not_hold() {
        use crate::Fmu;
        use fmu_core::{CoSimulation, InstanceContext, Logger};
        let vr = |name: &str| super::super::table().named(name).map_or(u32::MAX, |r| r.vr);
        let mut s = Fmu::instantiate(&InstanceContext::default());
        s.set_boolean(vr("endA.rigid"), true).unwrap();
        s.set_boolean(vr("endA.fixed"), true).unwrap();
        let expected = "endA.rigid = true with endA.fixed = true";
        let e = s.get_real(vr("elongation")).unwrap_err();
        assert!(e.contains(expected), "{e}");
        let e = s.exit_initialization_mode(&Logger::null()).unwrap_err();
        assert!(e.contains(expected), "{e}");
    }
}
