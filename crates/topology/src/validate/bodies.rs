//! Points and bodies: their values, ranges and defaults. Positions are in
//! the frame of docs/network-file.md; a rigid body's inertia gets the
//! Tether FMU's physical check ([`super::inertia`]).

use super::{inertia, number, Item, Range, Report};
use crate::syntax;
use crate::topology::{Attachment, Body, BodyKind, Point, PointKind, Rigid};

/// Components of a position (m).
pub(crate) const POSITION: Range = Range::symmetric(1e9);
/// Components of a velocity (m/s).
pub(crate) const VELOCITY: Range = Range::symmetric(1e6);
/// Components of an angular velocity (rad/s), as `endA.initialRate.*`.
pub(crate) const ANGULAR_VELOCITY: Range = Range::symmetric(10.0);
/// Components of an attachment offset (m), as `endA.attachment.*`.
pub(crate) const OFFSET: Range = Range::symmetric(1e4);
/// Masses (kg), as `endA.mass` (a point's may be 0).
pub(crate) const MAX_MASS: f64 = 1e12;
/// Drag areas (m^2), as `endA.dragArea`.
pub(crate) const DRAG_AREA: Range = Range::non_negative(1e6);
/// Default drag coefficient of a body (`endA.dragCoefficient`).
pub(crate) const DRAG_COEFFICIENT: f64 = 2.2;
/// How far from 1 a quaternion's norm may be before it is refused rather
/// than normalised.
pub(crate) const UNIT_TOLERANCE: f64 = 1e-6;
/// The attachment a body without `[[body.attachment]]` has.
pub(crate) const CENTRE: &str = "cm";

fn point(report: &mut Report<'_, '_>, item: &Item, p: &syntax::Point) -> Option<Point> {
    let before = report.count();
    report.vector(item, "position", &p.position, "m", POSITION);
    let velocity = p.velocity.unwrap_or_default();
    report.vector(item, "velocity", &velocity, "m/s", VELOCITY);
    if p.kind == syntax::PointKind::Fixed && velocity != [0.0; 3] {
        let message = "a fixed point stays where it is: its velocity must be [0, 0, 0] or left out";
        report.key(item, "velocity", message.into());
    }
    let mass = report.real(
        item,
        "mass",
        p.mass,
        0.0,
        "kg",
        Range::non_negative(MAX_MASS),
    );
    let drag_area = report.real(item, "drag_area", p.drag_area, 0.0, "m2", DRAG_AREA);
    let kind = match p.kind {
        syntax::PointKind::Free => PointKind::Free,
        syntax::PointKind::Fixed => PointKind::Fixed,
        syntax::PointKind::Coupled => PointKind::Coupled,
    };
    (report.count() == before).then(|| Point {
        name: p.name.clone(),
        kind,
        position: p.position,
        velocity,
        mass,
        drag_area,
    })
}

/// Check every point.
pub(super) fn points(report: &mut Report<'_, '_>, points: &[syntax::Point]) -> Vec<Option<Point>> {
    points
        .iter()
        .enumerate()
        .map(|(i, p)| point(report, &Item::new("point", i, &p.name), p))
        .collect()
}

/// The inertia tensor `[xx, yy, zz, xy, xz, yz]` of a rigid body, checked.
fn inertia_tensor(
    report: &mut Report<'_, '_>,
    item: &Item,
    given: Option<&[f64]>,
) -> Option<[f64; 6]> {
    let Some(given) = given else {
        let message =
            "a rigid body needs its inertia (kg.m2): [xx, yy, zz] or [xx, yy, zz, xy, xz, yz]";
        report.item(item, message.into());
        return None;
    };
    let tensor = match *given {
        [xx, yy, zz] => [xx, yy, zz, 0.0, 0.0, 0.0],
        [xx, yy, zz, xy, xz, yz] => [xx, yy, zz, xy, xz, yz],
        _ => {
            let message = format!(
                "inertia has {} entries; allowed: [xx, yy, zz] or [xx, yy, zz, xy, xz, yz] (kg.m2)",
                given.len()
            );
            report.key(item, "inertia", message);
            return None;
        }
    };
    let mut ok = true;
    for (k, x) in tensor.iter().enumerate().take(given.len()) {
        let range = if k < 3 {
            Range::positive(1e15)
        } else {
            Range::symmetric(1e15)
        };
        let path = item.path().key("inertia").index(k);
        ok &= report.check_at(item, &path, &format!("inertia[{k}]"), *x, "kg.m2", range);
    }
    if !ok {
        return None;
    }
    match inertia::check(tensor) {
        Some(why) => {
            report.key(item, "inertia", why);
            None
        }
        None => Some(tensor),
    }
}

/// A unit quaternion `[w, x, y, z]`: normalised if within
/// [`UNIT_TOLERANCE`] of unit norm.
fn attitude(report: &mut Report<'_, '_>, item: &Item, q: Option<[f64; 4]>) -> Option<[f64; 4]> {
    let Some(q) = q else {
        return Some([1.0, 0.0, 0.0, 0.0]);
    };
    let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    if (norm - 1.0).abs() <= UNIT_TOLERANCE {
        Some(q.map(|x| x / norm))
    } else {
        let message = format!(
            "attitude has norm {}; allowed: a unit quaternion [w, x, y, z] (norm within {} of 1)",
            number(norm),
            number(UNIT_TOLERANCE)
        );
        report.key(item, "attitude", message);
        None
    }
}

/// The attitude part of body `b`: checked when rigid; refused when a
/// point body gives any of it.
fn kind(report: &mut Report<'_, '_>, item: &Item, b: &syntax::Body) -> Option<BodyKind> {
    if b.kind == syntax::BodyKind::Point {
        let given = [
            ("inertia", b.inertia.is_some()),
            ("attitude", b.attitude.is_some()),
            ("angular_velocity", b.angular_velocity.is_some()),
        ];
        for (key, _) in given.iter().filter(|(_, given)| *given) {
            let message = format!(
                "{key} applies to a rigid body only (kind = \"rigid\"); this is a point body"
            );
            report.key(item, key, message);
        }
        return given.iter().all(|(_, g)| !g).then_some(BodyKind::Point);
    }
    let inertia = inertia_tensor(report, item, b.inertia.as_deref());
    let attitude = attitude(report, item, b.attitude);
    let angular_velocity = b.angular_velocity.unwrap_or_default();
    let rates_ok = report.vector(
        item,
        "angular_velocity",
        &angular_velocity,
        "rad/s",
        ANGULAR_VELOCITY,
    );
    Some(BodyKind::Rigid(Rigid {
        inertia: inertia?,
        attitude: attitude?,
        angular_velocity,
    }))
    .filter(|_| rates_ok)
}

/// The attachments of body `b`, or its one implicit `cm`.
fn attachments(report: &mut Report<'_, '_>, item: &Item, b: &syntax::Body) -> Vec<Attachment> {
    if b.attachment.is_empty() {
        let offset = [0.0; 3];
        return vec![Attachment {
            name: CENTRE.to_owned(),
            offset,
        }];
    }
    let mut out = Vec::with_capacity(b.attachment.len());
    for (j, a) in b.attachment.iter().enumerate() {
        let path = item.path().key("attachment").index(j).key("offset");
        for (k, x) in a.offset.iter().enumerate() {
            let name = format!("attachment {:?}: offset[{k}]", a.name);
            report.check_at(item, &path.index(k), &name, *x, "m", OFFSET);
        }
        if b.kind == syntax::BodyKind::Point && a.offset != [0.0; 3] {
            let message = format!(
                "attachment {:?}: offset = [{}] m on a point body; allowed: [0, 0, 0] (a point body has no extent; make it rigid)",
                a.name,
                a.offset.map(number).join(", ")
            );
            report.at(item, &path, message);
        }
        out.push(Attachment {
            name: a.name.clone(),
            offset: a.offset,
        });
    }
    out
}

fn body(report: &mut Report<'_, '_>, item: &Item, b: &syntax::Body) -> Option<Body> {
    let before = report.count();
    report.check_at(
        item,
        &item.path().key("mass"),
        "mass",
        b.mass,
        "kg",
        Range::positive(MAX_MASS),
    );
    report.vector(item, "position", &b.position, "m", POSITION);
    let velocity = b.velocity.unwrap_or_default();
    report.vector(item, "velocity", &velocity, "m/s", VELOCITY);
    let drag_coefficient = report.real(
        item,
        "drag_coefficient",
        b.drag_coefficient,
        DRAG_COEFFICIENT,
        "1",
        Range::non_negative(10.0),
    );
    let drag_area = report.real(item, "drag_area", b.drag_area, 0.0, "m2", DRAG_AREA);
    let kind = kind(report, item, b);
    let attachments = attachments(report, item, b);
    let body = Body {
        name: b.name.clone(),
        kind: kind?,
        mass: b.mass,
        position: b.position,
        velocity,
        drag_coefficient,
        drag_area,
        attachments,
    };
    (report.count() == before).then_some(body)
}

/// Check every body.
pub(super) fn bodies(report: &mut Report<'_, '_>, bodies: &[syntax::Body]) -> Vec<Option<Body>> {
    bodies
        .iter()
        .enumerate()
        .map(|(i, b)| body(report, &Item::new("body", i, &b.name), b))
        .collect()
}
