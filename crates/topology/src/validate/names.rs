//! Names: their spelling, duplicates within a kind, and the one namespace
//! that points and bodies share (an anchor `"x"` may be either). Names
//! become parts of FMI variable names in later slices, so they are
//! identifiers.

use super::{Item, Report};
use crate::syntax::File;
use std::collections::HashMap;

/// Longest name (characters).
pub(crate) const MAX_NAME: usize = 64;

/// The name of each item, first occurrence, by kind.
pub(super) struct Names<'f> {
    pub materials: HashMap<&'f str, usize>,
    pub points: HashMap<&'f str, usize>,
    pub bodies: HashMap<&'f str, usize>,
}

/// Why `name` is not a valid name, if it is not.
pub(crate) fn spelling(name: &str) -> Option<String> {
    let mut chars = name.chars();
    let first_ok = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
    let rest_ok = chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if first_ok && rest_ok && name.len() <= MAX_NAME {
        None
    } else {
        Some(format!(
            "name {name:?}; allowed: letters, digits and _, not starting with a digit, 1 to {MAX_NAME} characters"
        ))
    }
}

/// Record `name` of the `index`-th item of `kind` in `seen`, or report it
/// as spelt wrong or already taken (by an item of `kind`, or of `other`).
fn enter<'f>(
    report: &mut Report<'_, '_>,
    seen: &mut HashMap<&'f str, usize>,
    other: Option<(&str, &HashMap<&'f str, usize>)>,
    kind: &str,
    index: usize,
    name: &'f str,
) {
    let item = Item::new(kind, index, name);
    if let Some(why) = spelling(name) {
        report.key(&item, "name", why);
        return;
    }
    if let Some(first) = seen.get(name) {
        report.key(
            &item,
            "name",
            format!("duplicate name: {kind}[{first}] has it too"),
        );
        return;
    }
    if let Some((other_kind, other_seen)) = other {
        if let Some(first) = other_seen.get(name) {
            report.key(
                &item,
                "name",
                format!("duplicate name: {other_kind}[{first}] has it too (points and bodies share names: an anchor may be either)"),
            );
            // Still entered: "name.attachment" can only mean the body, so
            // the lines that say so are not reported as well.
        }
    }
    seen.insert(name, index);
}

/// Check every name of `file` and map names to indices.
pub(super) fn check<'f>(report: &mut Report<'_, '_>, file: &'f File) -> Names<'f> {
    let mut names = Names {
        materials: HashMap::new(),
        points: HashMap::new(),
        bodies: HashMap::new(),
    };
    for (i, m) in file.material.iter().enumerate() {
        enter(report, &mut names.materials, None, "material", i, &m.name);
    }
    for (i, p) in file.point.iter().enumerate() {
        enter(report, &mut names.points, None, "point", i, &p.name);
    }
    for (i, b) in file.body.iter().enumerate() {
        let points = Some(("point", &names.points));
        enter(report, &mut names.bodies, points, "body", i, &b.name);
        let mut attachments = HashMap::new();
        let item = Item::new("body", i, &b.name);
        for (j, a) in b.attachment.iter().enumerate() {
            let path = item.path().key("attachment").index(j).key("name");
            let problem = match (spelling(&a.name), attachments.get(a.name.as_str())) {
                (Some(why), _) => format!("attachment {j}: {why}"),
                (None, Some(first)) => {
                    format!(
                        "attachment {:?}: duplicate name: attachment {first} has it too",
                        a.name
                    )
                }
                (None, None) => {
                    attachments.insert(a.name.as_str(), j);
                    continue;
                }
            };
            report.at(&item, &path, problem);
        }
    }
    let mut lines = HashMap::new();
    for (i, l) in file.line.iter().enumerate() {
        enter(report, &mut lines, None, "line", i, &l.name);
    }
    names
}
