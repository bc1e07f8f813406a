//! The checks between the file as written ([`crate::syntax`]) and the
//! validated [`Topology`]: ranges, defaults, names, references, the
//! graph. Every problem is collected; a check whose input already failed
//! is skipped rather than reported twice (a line with an unknown anchor is
//! not also reported as leaving its other end disconnected).

mod bodies;
mod graph;
mod inertia;
mod lines;
mod materials;
mod names;
mod range;
mod settings;

use crate::error::Problem;
use crate::source::{Document, KeyPath};
use crate::syntax::File;
use crate::topology::Topology;
pub(crate) use range::{number, Range};

/// What a problem is about: an item of a kind (`line "spoke2"`), or a
/// section (`[orbit]`), with its key path in the file.
#[derive(Clone, Debug)]
pub(crate) struct Item {
    subject: String,
    path: KeyPath,
}

impl Item {
    /// The `index`-th `[[kind]]`, named `name`.
    pub fn new(kind: &str, index: usize, name: &str) -> Item {
        Item {
            subject: format!("{kind} {name:?}"),
            path: KeyPath::item(kind, index),
        }
    }

    /// The section `[name]`.
    pub fn section(name: &str) -> Item {
        Item {
            subject: format!("[{name}]"),
            path: KeyPath::table(name),
        }
    }

    /// The file as a whole.
    pub fn network() -> Item {
        Item {
            subject: "network".to_owned(),
            path: KeyPath::default(),
        }
    }

    pub fn path(&self) -> &KeyPath {
        &self.path
    }
}

/// The problems found so far, placed in the file.
pub(crate) struct Report<'d, 'a> {
    doc: &'d Document<'a>,
    problems: Vec<Problem>,
}

impl<'d, 'a> Report<'d, 'a> {
    fn new(doc: &'d Document<'a>) -> Self {
        Report {
            doc,
            problems: Vec::new(),
        }
    }

    /// A problem of `item`, at `path` (or the nearest place the file has).
    pub fn at(&mut self, item: &Item, path: &KeyPath, message: String) {
        let location = self.doc.locate(path);
        self.problems
            .push(Problem::new(location, item.subject.clone(), message));
    }

    /// A problem of `item`'s key `key`.
    pub fn key(&mut self, item: &Item, key: &str, message: String) {
        self.at(item, &item.path.key(key), message);
    }

    /// A problem of `item` as a whole.
    pub fn item(&mut self, item: &Item, message: String) {
        self.at(item, &item.path, message);
    }

    /// Problems so far.
    pub fn count(&self) -> usize {
        self.problems.len()
    }

    /// `value` (unit `unit`) of `item`'s key at `path` is in `range`, or a
    /// problem naming it and the range, as the Tether FMU's messages do.
    pub fn check_at(
        &mut self,
        item: &Item,
        path: &KeyPath,
        name: &str,
        value: f64,
        unit: &str,
        range: Range,
    ) -> bool {
        if range.contains(value) {
            return true;
        }
        let unit = match unit {
            "" | "1" => String::new(),
            u => format!(" {u}"),
        };
        let message = format!("{name} = {}{unit}; allowed: {range}{unit}", number(value));
        self.at(item, path, message);
        false
    }

    /// `item.key`'s value, or `default` when the file leaves it out,
    /// checked against `range` (the default when out of range).
    pub fn real(
        &mut self,
        item: &Item,
        key: &str,
        value: Option<f64>,
        default: f64,
        unit: &str,
        range: Range,
    ) -> f64 {
        match value {
            Some(x) if self.check_at(item, &item.path.key(key), key, x, unit, range) => x,
            Some(_) => default,
            None => default,
        }
    }

    /// Each component of the vector `item.key` in `range`.
    pub fn vector<const N: usize>(
        &mut self,
        item: &Item,
        key: &str,
        value: &[f64; N],
        unit: &str,
        range: Range,
    ) -> bool {
        let mut ok = true;
        for (i, x) in value.iter().enumerate() {
            let path = item.path.key(key).index(i);
            ok &= self.check_at(item, &path, &format!("{key}[{i}]"), *x, unit, range);
        }
        ok
    }
}

/// Check `file` (parsed from `doc`) and build its topology, or every
/// problem found.
pub(crate) fn validate(doc: &Document<'_>, file: &File) -> Result<Topology, Vec<Problem>> {
    let mut report = Report::new(doc);
    let version = settings::version(&mut report, file.version);
    let orbit = settings::orbit(&mut report, file.orbit.as_ref());
    let environment = settings::environment(&mut report, file.environment.as_ref());
    let solver = settings::solver(&mut report, file.solver.as_ref());
    let outputs = settings::outputs(&mut report, file.outputs.as_ref());
    let names = names::check(&mut report, file);
    let materials = materials::check(&mut report, &file.material);
    let points = bodies::points(&mut report, &file.point);
    let bodies = bodies::bodies(&mut report, &file.body);
    let lines = lines::check(&mut report, file, &names, &materials);
    graph::check(&mut report, file, &points, &lines);
    if file.line.is_empty() {
        report.item(
            &Item::network(),
            "no [[line]]: a network needs at least one line".into(),
        );
    }
    if file.point.is_empty() && file.body.is_empty() {
        report.item(
            &Item::network(),
            "no [[point]] and no [[body]]: lines need something to join".into(),
        );
    }
    if report.count() > 0 {
        return Err(report.problems);
    }
    // Every item passed its checks, so every entry is Some.
    let all = (
        materials.into_iter().collect::<Option<Vec<_>>>(),
        points.into_iter().collect::<Option<Vec<_>>>(),
        bodies.into_iter().collect::<Option<Vec<_>>>(),
        lines
            .into_iter()
            .map(|c| c.line)
            .collect::<Option<Vec<_>>>(),
    );
    let (Some(materials), Some(points), Some(bodies), Some(lines)) = all else {
        report.item(
            &Item::network(),
            "invalid network (an item failed its checks)".into(),
        );
        return Err(report.problems);
    };
    Ok(Topology {
        version,
        orbit,
        environment,
        solver,
        outputs,
        materials,
        points,
        bodies,
        lines,
    })
}
