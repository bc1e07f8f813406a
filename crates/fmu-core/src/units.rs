//! The unit catalogue: every unit any FMU of this project declares, once,
//! with its SI base-unit exponents and display units.
//!
//! A variable names its unit (`"m/s"`); a model description declares exactly
//! the units its variables use ([`definitions_for`]), so the exponents are
//! typed in one place only.

use crate::variables::Unit;

/// One catalogue entry: name, exponents `[kg, m, s, A, K, mol, cd, rad]`,
/// display units `(name, factor, offset)` and the display unit a variable
/// of this unit shows by default.
struct Entry {
    name: &'static str,
    exponents: [i32; 8],
    display_units: &'static [(&'static str, f64, f64)],
    default_display: Option<&'static str>,
}

/// Degrees per radian.
const DEG: f64 = 180.0 / std::f64::consts::PI;

const fn unit(name: &'static str, exponents: [i32; 8]) -> Entry {
    Entry {
        name,
        exponents,
        display_units: &[],
        default_display: None,
    }
}

/// Every unit, in the order model descriptions list them.
const CATALOGUE: &[Entry] = &[
    unit("1", [0; 8]),
    unit("1/s", [0, 0, -1, 0, 0, 0, 0, 0]),
    unit("s", [0, 0, 1, 0, 0, 0, 0, 0]),
    Entry {
        display_units: &[("km", 1e-3, 0.0)],
        ..unit("m", [0, 1, 0, 0, 0, 0, 0, 0])
    },
    unit("m3/s2", [0, 3, -2, 0, 0, 0, 0, 0]),
    unit("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
    unit("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]),
    Entry {
        display_units: &[("deg", DEG, 0.0)],
        default_display: Some("deg"),
        ..unit("rad", [0, 0, 0, 0, 0, 0, 0, 1])
    },
    Entry {
        display_units: &[("deg/s", DEG, 0.0)],
        default_display: Some("deg/s"),
        ..unit("rad/s", [0, 0, -1, 0, 0, 0, 0, 1])
    },
    unit("kg", [1, 0, 0, 0, 0, 0, 0, 0]),
    unit("kg/m", [1, -1, 0, 0, 0, 0, 0, 0]),
    unit("N", [1, 1, -2, 0, 0, 0, 0, 0]),
    unit("N/m", [1, 0, -2, 0, 0, 0, 0, 0]),
    unit("N.s", [1, 1, -1, 0, 0, 0, 0, 0]),
    unit("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0]),
    unit("J", [1, 2, -2, 0, 0, 0, 0, 0]),
    unit("m2", [0, 2, 0, 0, 0, 0, 0, 0]),
    unit("A", [0, 0, 0, 1, 0, 0, 0, 0]),
    unit("T", [1, 0, -2, -1, 0, 0, 0, 0]),
    unit("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0]),
    unit("N.m", [1, 2, -2, 0, 0, 0, 0, 0]),
];

fn entry(name: &str) -> Option<&'static Entry> {
    CATALOGUE.iter().find(|e| e.name == name)
}

/// Whether the catalogue knows `name`.
pub fn is_known(name: &str) -> bool {
    entry(name).is_some()
}

/// The display unit a variable of unit `name` shows by default (`deg` for
/// `rad`), if any.
pub fn default_display_unit(name: &str) -> Option<&'static str> {
    entry(name).and_then(|e| e.default_display)
}

/// The `<Unit>` definitions of exactly the units in `used`, in catalogue
/// order. `Err` names a unit the catalogue does not hold.
pub fn definitions_for<'a>(used: impl IntoIterator<Item = &'a str>) -> Result<Vec<Unit>, String> {
    let mut wanted: Vec<&str> = Vec::new();
    for name in used {
        if !is_known(name) {
            return Err(format!("unit {name:?} is not in the unit catalogue"));
        }
        if !wanted.contains(&name) {
            wanted.push(name);
        }
    }
    Ok(CATALOGUE
        .iter()
        .filter(|e| wanted.contains(&e.name))
        .map(|e| {
            e.display_units.iter().fold(
                Unit::si(e.name, e.exponents),
                |u, &(name, factor, offset)| u.with_display_unit(name, factor, offset),
            )
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_definitions_follow_the_catalogue_order() {
        for (i, e) in CATALOGUE.iter().enumerate() {
            assert!(
                CATALOGUE[..i].iter().all(|o| o.name != e.name),
                "{}",
                e.name
            );
        }
        let defs = definitions_for(["rad", "m", "rad", "N"]).unwrap();
        let names: Vec<&str> = defs.iter().map(|u| u.name.as_str()).collect();
        assert_eq!(names, ["m", "rad", "N"]);
        assert_eq!(defs[1].display_units[0].name, "deg");
        assert_eq!(defs[0].base_unit.m, 1);
        assert!(definitions_for(["furlong"])
            .unwrap_err()
            .contains("furlong"));
    }
}
