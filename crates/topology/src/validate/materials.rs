//! Line properties: the `[[material]]` items, and the merge of a
//! material's properties with a line's inline ones into a segment's.
//! Each key is taken from the line when it gives it, else from the
//! material; `ea`/`ke` count as one key (the stiffness), and so do
//! `damping`/`ka`.

use super::{number, Item, Range, Report};
use crate::syntax::{self, Properties};
use crate::topology::{Damping, Law, Material, Stiffness};

/// Default drag coefficient of a line (the FMU's `tether.dragCoefficient`).
pub(crate) const DRAG_COEFFICIENT: f64 = 2.2;
/// Default diameter of a line (m; the FMU's `tether.diameter`).
pub(crate) const DIAMETER: f64 = 2.5e-3;
/// Largest axial stiffness (N), as `tether.EA`'s range.
const MAX_EA: f64 = 1e13;
/// Largest damping coefficient (N s), as `tether.damping`'s range.
const MAX_DAMPING: f64 = 1e13;

/// A segment's properties, resolved to SI for a line of a given length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Resolved {
    pub ea: f64,
    pub damping: f64,
    pub linear_density: f64,
    pub diameter: f64,
    pub drag_coefficient: f64,
    pub breaking_tension: f64,
    pub law: Law,
}

/// Ranges, and the keys that exclude each other, of one set of
/// properties as written (a material's, or a line's inline keys).
pub(super) fn check_set(report: &mut Report<'_, '_>, item: &Item, p: &Properties) -> bool {
    let before = report.count();
    let checks: [(&str, Option<f64>, &str, Range); 9] = [
        ("ea", p.ea, "N", Range::positive(MAX_EA)),
        ("ke", p.ke, "N/m", Range::positive(MAX_EA)),
        (
            "damping",
            p.damping,
            "N.s",
            Range::non_negative(MAX_DAMPING),
        ),
        ("ka", p.ka, "N.s/m", Range::non_negative(MAX_DAMPING)),
        (
            "linear_density",
            p.linear_density,
            "kg/m",
            Range::non_negative(1e4),
        ),
        ("diameter", p.diameter, "m", Range::non_negative(1.0)),
        (
            "drag_coefficient",
            p.drag_coefficient,
            "1",
            Range::non_negative(10.0),
        ),
        (
            "breaking_tension",
            p.breaking_tension,
            "N",
            Range::non_negative(1e12),
        ),
        ("kappa", p.kappa, "N", Range::non_negative(1e6)),
    ];
    for (key, value, unit, range) in checks {
        if let Some(x) = value {
            report.check_at(item, &item.path().key(key), key, x, unit, range);
        }
    }
    if p.ea.is_some() && p.ke.is_some() {
        report.key(
            item,
            "ke",
            "both ea and ke: give the stiffness one way".into(),
        );
    }
    if p.damping.is_some() && p.ka.is_some() {
        report.key(
            item,
            "ka",
            "both damping and ka: give the damping one way".into(),
        );
    }
    report.count() == before
}

/// `over` on top of `base`.
pub(super) fn merge(base: &Properties, over: &Properties) -> Properties {
    let (ea, ke) = if over.ea.is_some() || over.ke.is_some() {
        (over.ea, over.ke)
    } else {
        (base.ea, base.ke)
    };
    let (damping, ka) = if over.damping.is_some() || over.ka.is_some() {
        (over.damping, over.ka)
    } else {
        (base.damping, base.ka)
    };
    Properties {
        ea,
        ke,
        damping,
        ka,
        linear_density: over.linear_density.or(base.linear_density),
        diameter: over.diameter.or(base.diameter),
        drag_coefficient: over.drag_coefficient.or(base.drag_coefficient),
        breaking_tension: over.breaking_tension.or(base.breaking_tension),
        law: over.law.or(base.law),
        kappa: over.kappa.or(base.kappa),
    }
}

/// The tension law of `p`, or a problem when `law` and `kappa` disagree.
fn law(report: &mut Report<'_, '_>, item: &Item, p: &Properties) -> Option<Law> {
    let kappa = p.kappa.unwrap_or(0.0);
    if kappa < 0.0 {
        return None; // its range check has said so
    }
    match p.law.unwrap_or(syntax::Law::Bilinear) {
        syntax::Law::LowTension if kappa > 0.0 => Some(Law::LowTension { kappa }),
        syntax::Law::LowTension => {
            let message = "law = \"low-tension\" needs kappa > 0 (N; seed 001 eq. 1)".into();
            report.key(item, "kappa", message);
            None
        }
        syntax::Law::Bilinear if kappa > 0.0 => {
            let message = format!(
                "kappa = {} N applies to law = \"low-tension\" only; the law is bilinear",
                number(kappa)
            );
            report.key(item, "kappa", message);
            None
        }
        syntax::Law::Bilinear => Some(Law::Bilinear),
    }
}

/// A complete set of properties as a material: stiffness and linear
/// density given, law consistent.
fn material(report: &mut Report<'_, '_>, item: &Item, m: &syntax::Material) -> Option<Material> {
    let p = m.properties();
    let ok = check_set(report, item, &p);
    let law = law(report, item, &p);
    let stiffness = match (p.ea, p.ke) {
        (Some(ea), _) => Some(Stiffness::Ea(ea)),
        (None, Some(ke)) => Some(Stiffness::Ke(ke)),
        (None, None) => {
            report.item(item, "no stiffness: give ea (N) or ke (N/m)".into());
            None
        }
    };
    let damping = match (p.damping, p.ka) {
        (Some(c), _) => Damping::Coefficient(c),
        (None, Some(ka)) => Damping::Ka(ka),
        (None, None) => Damping::Coefficient(0.0),
    };
    if p.linear_density.is_none() {
        report.item(
            item,
            "no linear_density (kg/m; 0 for a massless cable)".into(),
        );
    }
    Some(Material {
        name: m.name.clone(),
        stiffness: stiffness?,
        damping,
        linear_density: p.linear_density?,
        diameter: p.diameter.unwrap_or(DIAMETER),
        drag_coefficient: p.drag_coefficient.unwrap_or(DRAG_COEFFICIENT),
        breaking_tension: p.breaking_tension.unwrap_or(0.0),
        law: law?,
    })
    .filter(|_| ok)
}

/// Check every material.
pub(super) fn check(
    report: &mut Report<'_, '_>,
    materials: &[syntax::Material],
) -> Vec<Option<Material>> {
    materials
        .iter()
        .enumerate()
        .map(|(i, m)| material(report, &Item::new("material", i, &m.name), m))
        .collect()
}

/// A product `per_length * length` (ke L, ka L) in `(lo, max]`, or a
/// problem naming both factors.
fn product(
    report: &mut Report<'_, '_>,
    item: &Item,
    (name, key): (&str, &str),
    per_length: f64,
    length: f64,
    (unit, range): (&str, Range),
) -> Option<f64> {
    let x = per_length * length;
    if range.contains(x) {
        return Some(x);
    }
    let message = format!(
        "{name} = {key} * length = {} * {} = {} {unit}; allowed: {range} {unit}",
        number(per_length),
        number(length),
        number(x)
    );
    report.key(item, key, message);
    None
}

/// The segment properties of `p` (merged, each set already checked) on
/// a line of unstretched `length` (m), or the problems of the line
/// `item`: stiffness or density missing, law and kappa disagreeing, ke L
/// or ka L out of range. `source` names where `p` came from.
pub(super) fn resolve(
    report: &mut Report<'_, '_>,
    item: &Item,
    p: &Properties,
    length: f64,
    source: &str,
) -> Option<Resolved> {
    let ea = match (p.ea, p.ke) {
        (Some(ea), _) => Some(ea),
        (None, Some(ke)) => {
            let range = ("N", Range::positive(MAX_EA));
            product(report, item, ("ea", "ke"), ke, length, range)
        }
        (None, None) => {
            let message = format!(
                "no stiffness: give ea (N) or ke (N/m) in the line or its material{source}"
            );
            report.item(item, message);
            None
        }
    };
    let damping = match (p.damping, p.ka) {
        (Some(c), _) => Some(c),
        (None, Some(ka)) => {
            let range = ("N.s", Range::non_negative(MAX_DAMPING));
            product(report, item, ("damping", "ka"), ka, length, range)
        }
        (None, None) => Some(0.0),
    };
    if p.linear_density.is_none() {
        let message =
            format!("no linear_density (kg/m): give it in the line or its material{source}");
        report.item(item, message);
    }
    let law = law(report, item, p);
    Some(Resolved {
        ea: ea?,
        damping: damping?,
        linear_density: p.linear_density?,
        diameter: p.diameter.unwrap_or(DIAMETER),
        drag_coefficient: p.drag_coefficient.unwrap_or(DRAG_COEFFICIENT),
        breaking_tension: p.breaking_tension.unwrap_or(0.0),
        law: law?,
    })
}
