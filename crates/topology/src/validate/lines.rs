//! Lines: anchors, lengths and segments, per-segment properties (a
//! material, inline keys over it, or one material per segment), the reel,
//! and the normalisation that puts the reel at end A.

use super::materials::{self, Resolved};
use super::names::Names;
use super::{number, Item, Range, Report};
use crate::ids::{BodyId, MaterialId, PointId};
use crate::syntax::{self, File, Properties};
use crate::topology::{Anchor, Line, Material, Reel, ReelMode, Segment};
use std::collections::HashMap;

/// Most segments of one line, as the Tether FMU's `tether.segments`.
pub(crate) const MAX_SEGMENTS: i64 = 100_000;
/// Most segments of all lines together: bounds the memory a file can ask
/// for (about 100 bytes a segment).
pub(crate) const MAX_TOTAL_SEGMENTS: usize = 1_000_000;
/// Most unstretched length of a line (m), as `tether.length`.
pub(crate) const MAX_LENGTH: f64 = 1e8;
/// How closely `segment_lengths` must sum to `length` (relative).
pub(crate) const LENGTH_SUM_TOLERANCE: f64 = 1e-9;
/// Names listed in a message before "... (N more)".
const LISTED: usize = 8;

/// A line as checked: the line when every check passed, and its anchors
/// as the file gives them (`a`, `b`) whenever they resolved, for the
/// graph checks.
pub(super) struct Checked {
    pub line: Option<Line>,
    pub anchors: [Option<Anchor>; 2],
}

/// Up to [`LISTED`] names, then how many more; `none` for none.
pub(super) fn listing<'n>(names: impl ExactSizeIterator<Item = &'n str>) -> String {
    let total = names.len();
    if total == 0 {
        return "none".to_owned();
    }
    let text: Vec<&str> = names.take(LISTED).collect();
    let more = total - text.len();
    let more = if more > 0 {
        format!(", ... ({more} more)")
    } else {
        String::new()
    };
    format!("{}{more}", text.join(", "))
}

/// The anchor `text` of end `end` (`"a"`, `"b"`): a point, a body (its
/// only attachment) or `body.attachment`.
fn anchor(
    report: &mut Report<'_, '_>,
    item: &Item,
    end: &str,
    text: &str,
    (file, names): (&File, &Names<'_>),
) -> Option<Anchor> {
    let (body_name, attachment) = match text.split_once('.') {
        Some((b, a)) => (b, Some(a)),
        None => (text, None),
    };
    if let (Some(&p), None) = (names.points.get(text), attachment) {
        return Some(Anchor::Point(PointId::new(p)));
    }
    let message = match (names.bodies.get(body_name), attachment) {
        (Some(&b), attachment) => {
            let body = &file.body[b];
            let listed = || listing(body.attachment.iter().map(|a| a.name.as_str()));
            let index = match attachment {
                None if body.attachment.len() <= 1 => return Some(body_anchor(b, 0)),
                None => Err(format!(
                    "body {body_name:?} has {} attachments; name one, as \"{body_name}.{}\" (its attachments: {})",
                    body.attachment.len(),
                    body.attachment[0].name,
                    listed()
                )),
                Some(a) if body.attachment.is_empty() && a == super::bodies::CENTRE => Ok(0),
                Some(a) => body.attachment.iter().position(|x| x.name == a).ok_or_else(|| {
                    let listed = if body.attachment.is_empty() { super::bodies::CENTRE.to_owned() } else { listed() };
                    format!("body {body_name:?} has no attachment {a:?} (its attachments: {listed})")
                }),
            };
            match index {
                Ok(j) => return Some(body_anchor(b, j)),
                Err(message) => message,
            }
        }
        (None, Some(_)) if names.points.contains_key(body_name) => {
            format!("{text:?}: point {body_name:?} has no attachments; write {body_name:?}")
        }
        _ => format!(
            "unknown anchor {text:?} (known points: {}; bodies: {})",
            listing(file.point.iter().map(|p| p.name.as_str())),
            listing(file.body.iter().map(|b| b.name.as_str()))
        ),
    };
    report.key(item, end, format!("end {end}: {message}"));
    None
}

fn body_anchor(body: usize, attachment: usize) -> Anchor {
    Anchor::Body {
        body: BodyId::new(body),
        attachment,
    }
}

/// The segments' unstretched lengths (m): `segment_lengths`, checked, or
/// `length / n` each.
fn segment_lengths(
    report: &mut Report<'_, '_>,
    item: &Item,
    l: &syntax::Line,
    n: usize,
) -> Option<Vec<f64>> {
    let Some(given) = &l.segment_lengths else {
        return Some(vec![l.length / n as f64; n]);
    };
    if given.len() != n {
        let message = format!(
            "segment_lengths has {} entries; allowed: one per segment ({n})",
            given.len()
        );
        report.key(item, "segment_lengths", message);
        return None;
    }
    let mut ok = true;
    for (i, x) in given.iter().enumerate() {
        let path = item.path().key("segment_lengths").index(i);
        let name = format!("segment_lengths[{i}]");
        ok &= report.check_at(item, &path, &name, *x, "m", Range::positive(MAX_LENGTH));
    }
    let sum: f64 = given.iter().sum();
    if ok && (sum - l.length).abs() > LENGTH_SUM_TOLERANCE * l.length {
        let message = format!(
            "segment_lengths sum to {} m, not length = {} m; allowed: the length to {} (relative)",
            number(sum),
            number(l.length),
            number(LENGTH_SUM_TOLERANCE)
        );
        report.key(item, "segment_lengths", message);
        ok = false;
    }
    ok.then(|| given.clone())
}

/// The material named `name` at `path`: its id and its properties as
/// written, None (with a problem) when unknown, None silently when it
/// failed its own checks.
fn material(
    report: &mut Report<'_, '_>,
    item: &Item,
    key: &crate::source::KeyPath,
    name: &str,
    (file, names, checked): (&File, &Names<'_>, &[Option<Material>]),
) -> Option<(MaterialId, Properties)> {
    let Some(&m) = names.materials.get(name) else {
        let known = listing(file.material.iter().map(|m| m.name.as_str()));
        report.at(
            item,
            key,
            format!("unknown material {name:?} (known materials: {known})"),
        );
        return None;
    };
    checked.get(m)?.as_ref()?;
    Some((MaterialId::new(m), file.material[m].properties()))
}

/// Each segment's material and resolved properties, for a line of `n`
/// segments of total unstretched `length`.
fn properties(
    report: &mut Report<'_, '_>,
    item: &Item,
    l: &syntax::Line,
    n: usize,
    context: (&File, &Names<'_>, &[Option<Material>]),
) -> Option<Vec<(Option<MaterialId>, Resolved)>> {
    let inline = l.properties();
    let inline_ok = materials::check_set(report, item, &inline);
    let names: Vec<(&str, crate::source::KeyPath)> = match (&l.material, &l.segment_materials) {
        (Some(_), Some(_)) => {
            let message = "material and segment_materials both given: give one material for the line, or one per segment";
            report.key(item, "segment_materials", message.into());
            return None;
        }
        (Some(m), None) => vec![(m.as_str(), item.path().key("material"))],
        (None, Some(list)) if list.len() != n => {
            let message = format!(
                "segment_materials has {} entries; allowed: one per segment ({n})",
                list.len()
            );
            report.key(item, "segment_materials", message);
            return None;
        }
        (None, Some(list)) => {
            let path = item.path().key("segment_materials");
            list.iter()
                .enumerate()
                .map(|(i, m)| (m.as_str(), path.index(i)))
                .collect()
        }
        (None, None) => Vec::new(),
    };
    // One resolution per distinct material, not per segment.
    let mut resolved: HashMap<&str, Option<(Option<MaterialId>, Resolved)>> = HashMap::new();
    for (name, path) in &names {
        if !resolved.contains_key(name) {
            let found = material(report, item, path, name, context);
            let r = found.and_then(|(id, base)| {
                let source = format!(" ({name:?})");
                let p = materials::merge(&base, &inline);
                materials::resolve(report, item, &p, l.length, &source).map(|r| (Some(id), r))
            });
            resolved.insert(name, r);
        }
    }
    if !inline_ok {
        return None;
    }
    if names.is_empty() {
        let r = materials::resolve(report, item, &inline, l.length, "")?;
        return Some(vec![(None, r); n]);
    }
    let per_segment: Option<Vec<_>> = names
        .iter()
        .map(|(name, _)| resolved.get(name).copied().flatten())
        .collect();
    match per_segment?.as_slice() {
        [one] => Some(vec![*one; n]),
        all => Some(all.to_vec()),
    }
}

/// No interior node of the line may be massless: the nodes between
/// segments carry half of each neighbour's mass and nothing else.
fn interior_masses(report: &mut Report<'_, '_>, item: &Item, segments: &[Segment]) -> bool {
    let massless = segments
        .windows(2)
        .filter(|w| w[0].mass() + w[1].mass() == 0.0)
        .count();
    if massless == 0 {
        return true;
    }
    let message = format!(
        "{massless} of its {} interior nodes have no mass (massless segments on both sides): their equations of motion are singular; give a massless line one segment, or the line a linear_density",
        segments.len() - 1
    );
    report.key(item, "segments", message);
    false
}

/// Both anchors of line `l`, and whether they are two different ones.
fn ends(
    report: &mut Report<'_, '_>,
    item: &Item,
    l: &syntax::Line,
    context: (&File, &Names<'_>),
) -> ([Option<Anchor>; 2], bool) {
    let a = anchor(report, item, "a", &l.a, context);
    let b = anchor(report, item, "b", &l.b, context);
    if a.is_some() && a == b {
        let message = format!(
            "a and b are the same anchor {:?}: a line joins two different ends",
            l.a
        );
        report.item(item, message);
        return ([a, b], false);
    }
    ([a, b], a.is_some() && b.is_some())
}

/// The segment count of line `l`, in range and within what is left of
/// [`MAX_TOTAL_SEGMENTS`] (`budget`, which it takes from).
fn segment_count(
    report: &mut Report<'_, '_>,
    item: &Item,
    l: &syntax::Line,
    budget: &mut usize,
) -> Option<usize> {
    let n = usize::try_from(l.segments)
        .ok()
        .filter(|_| (1..=MAX_SEGMENTS).contains(&l.segments));
    let message = match n {
        Some(n) if n <= *budget => {
            *budget -= n;
            return Some(n);
        }
        Some(n) => format!(
            "segments = {n} brings the network past {MAX_TOTAL_SEGMENTS} segments; allowed: at most {MAX_TOTAL_SEGMENTS} in all lines together"
        ),
        None => format!("segments = {}; allowed: [1, {MAX_SEGMENTS}]", l.segments),
    };
    report.key(item, "segments", message);
    None
}

/// Line `l` of `n` segments, its length checked, `ends` its anchors
/// when both resolved: its segments and reel, normalised so that the
/// reel is at A.
fn build(
    report: &mut Report<'_, '_>,
    item: &Item,
    l: &syntax::Line,
    n: usize,
    ends: [Option<Anchor>; 2],
    context: (&File, &Names<'_>, &[Option<Material>]),
) -> Option<Line> {
    let lengths = segment_lengths(report, item, l, n);
    let properties = properties(report, item, l, n, context);
    let reel = reel(report, item, l, n, b_or_a(l, ends), context.0);
    let (Some(lengths), Some(properties), Some(reel), [Some(a), Some(b)]) =
        (lengths, properties, reel, ends)
    else {
        return None;
    };
    let segments: Vec<Segment> = lengths
        .iter()
        .zip(&properties)
        .map(|(&length, &(material, r))| segment(length, material, r))
        .collect();
    if !interior_masses(report, item, &segments) {
        return None;
    }
    let line = Line {
        name: l.name.clone(),
        a,
        b,
        length: l.length,
        segments,
        reel: reel.map(|(r, _)| r),
        reversed: false,
    };
    let reversed = reel.is_some_and(|(_, end)| end == syntax::End::B);
    Some(if reversed { reverse(line) } else { line })
}

/// Check the `index`-th line; `budget` is what is left of
/// [`MAX_TOTAL_SEGMENTS`].
fn line(
    report: &mut Report<'_, '_>,
    index: usize,
    budget: &mut usize,
    context: (&File, &Names<'_>, &[Option<Material>]),
) -> Checked {
    let (file, names, _) = context;
    let l = &file.line[index];
    let item = Item::new("line", index, &l.name);
    let (anchors, ends_ok) = ends(report, &item, l, (file, names));
    let length = item.path().key("length");
    let length_ok = report.check_at(
        &item,
        &length,
        "length",
        l.length,
        "m",
        Range::positive(MAX_LENGTH),
    );
    let n = segment_count(report, &item, l, budget);
    let line = match n {
        Some(n) if length_ok => build(report, &item, l, n, anchors, context).filter(|_| ends_ok),
        _ => None,
    };
    Checked { line, anchors }
}

/// The anchor at the reel's end, if the line has a reel and it resolved.
fn b_or_a(l: &syntax::Line, [a, b]: [Option<Anchor>; 2]) -> Option<Anchor> {
    match l.reel.as_ref()?.end {
        syntax::End::A => a,
        syntax::End::B => b,
    }
}

fn segment(length: f64, material: Option<MaterialId>, r: Resolved) -> Segment {
    Segment {
        length,
        material,
        ea: r.ea,
        damping: r.damping,
        linear_density: r.linear_density,
        diameter: r.diameter,
        drag_coefficient: r.drag_coefficient,
        breaking_tension: r.breaking_tension,
        law: r.law,
    }
}

/// The line seen from its other end: anchors swapped, segments reversed.
fn reverse(mut line: Line) -> Line {
    std::mem::swap(&mut line.a, &mut line.b);
    line.segments.reverse();
    line.reversed = !line.reversed;
    line
}

/// The reel of line `l` (None inside when it has none), or None when it
/// fails a check. `at` is the anchor at its end.
#[allow(clippy::type_complexity)]
fn reel(
    report: &mut Report<'_, '_>,
    item: &Item,
    l: &syntax::Line,
    n: usize,
    at: Option<Anchor>,
    file: &File,
) -> Option<Option<(Reel, syntax::End)>> {
    let Some(r) = &l.reel else { return Some(None) };
    let before = report.count();
    let mut real = |key: &str, value: Option<f64>, default: f64, unit: &str, range: Range| -> f64 {
        let Some(x) = value else { return default };
        let path = item.path().key("reel").key(key);
        report.check_at(item, &path, &format!("reel.{key}"), x, unit, range);
        x
    };
    let reel = Reel {
        mode: match r.mode {
            syntax::ReelMode::Rate => ReelMode::Rate,
            syntax::ReelMode::Tension => ReelMode::Tension,
        },
        rate: real("rate", r.rate, 0.0, "m/s", Range::symmetric(1e12)),
        tension: real("tension", r.tension, 0.0, "N", Range::non_negative(1e12)),
        min_length: real(
            "min_length",
            r.min_length,
            10.0,
            "m",
            Range::positive(MAX_LENGTH),
        ),
        segment_length: real(
            "segment_length",
            r.segment_length,
            0.0,
            "m",
            Range::non_negative(MAX_LENGTH),
        ),
        inertia: real("inertia", r.inertia, 10.0, "kg", Range::positive(1e9)),
        max_speed: real("max_speed", r.max_speed, 25.0, "m/s", Range::positive(1e6)),
        max_acceleration: real(
            "max_acceleration",
            r.max_acceleration,
            5.0,
            "m/s2",
            Range::positive(1e6),
        ),
    };
    reel_relations(report, item, l, n, &reel);
    if let Some(Anchor::Point(p)) = at {
        let point = &file.point[p.index()];
        if point.kind != syntax::PointKind::Fixed {
            let end = if r.end == syntax::End::A { "a" } else { "b" };
            let kind = format!("{:?}", point.kind).to_lowercase();
            let message = format!("reel at end {end}: point {:?} is {kind}; a reel sits on a deployer: a body or a fixed point", point.name);
            report.key(item, "reel", message);
        }
    }
    (report.count() == before).then_some(Some((reel, r.end)))
}

/// The reel's relations to its line, as the Tether FMU's
/// `Params::validate`: `min_length` below the length, `segment_length`
/// 0 or at least 1e-3 of the initial segment length.
fn reel_relations(
    report: &mut Report<'_, '_>,
    item: &Item,
    l: &syntax::Line,
    n: usize,
    reel: &Reel,
) {
    if reel.min_length >= l.length {
        let message = format!(
            "reel.min_length = {} m is not below length = {} m; allowed: (0, length) m",
            number(reel.min_length),
            number(l.length)
        );
        report.at(item, &item.path().key("reel").key("min_length"), message);
    }
    let initial = l.length / n as f64;
    if reel.segment_length > 0.0 && reel.segment_length < 1e-3 * initial {
        let message = format!(
            "reel.segment_length = {} m is below 1e-3 of the initial segment length {} m; allowed: 0 or [{}, 1e8] m",
            number(reel.segment_length),
            number(initial),
            number(1e-3 * initial)
        );
        report.at(
            item,
            &item.path().key("reel").key("segment_length"),
            message,
        );
    }
}

/// Check every line.
pub(super) fn check(
    report: &mut Report<'_, '_>,
    file: &File,
    names: &Names<'_>,
    materials: &[Option<Material>],
) -> Vec<Checked> {
    let mut budget = MAX_TOTAL_SEGMENTS;
    (0..file.line.len())
        .map(|i| line(report, i, &mut budget, (file, names, materials)))
        .collect()
}
