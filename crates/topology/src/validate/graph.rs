//! The network as a graph: points and bodies are its nodes, lines its
//! edges. It must be connected (one part), and every free point must
//! carry mass: its own, or half of the end segment of each line at it.
//! These checks run only when every anchor resolved; with an unknown
//! anchor their verdicts would follow from that one mistake.

use super::lines::{listing, Checked};
use super::{Item, Report};
use crate::ids::PointId;
use crate::source::KeyPath;
use crate::syntax::{File, PointKind};
use crate::topology::{Anchor, Point};

/// Disjoint sets over `0..n` (union by size, path halving).
struct Parts {
    parent: Vec<usize>,
    size: Vec<usize>,
}

impl Parts {
    fn new(n: usize) -> Parts {
        Parts {
            parent: (0..n).collect(),
            size: vec![1; n],
        }
    }

    fn find(&mut self, mut x: usize) -> usize {
        while self.parent[x] != x {
            self.parent[x] = self.parent[self.parent[x]];
            x = self.parent[x];
        }
        x
    }

    fn join(&mut self, x: usize, y: usize) {
        let (mut x, mut y) = (self.find(x), self.find(y));
        if x == y {
            return;
        }
        if self.size[x] < self.size[y] {
            std::mem::swap(&mut x, &mut y);
        }
        self.parent[y] = x;
        self.size[x] += self.size[y];
    }
}

/// The graph node of an anchor: points first, then bodies.
fn node(file: &File, anchor: Anchor) -> usize {
    match anchor {
        Anchor::Point(p) => p.index(),
        Anchor::Body { body, .. } => file.point.len() + body.index(),
    }
}

/// Every check of the graph.
pub(super) fn check(
    report: &mut Report<'_, '_>,
    file: &File,
    points: &[Option<Point>],
    lines: &[Checked],
) {
    let ends: Option<Vec<[Anchor; 2]>> = lines
        .iter()
        .map(|c| match c.anchors {
            [Some(a), Some(b)] => Some([a, b]),
            _ => None,
        })
        .collect();
    let Some(ends) = ends else { return };
    point_masses(report, file, points, lines, &ends);
    connected(report, file, &ends);
}

/// A free point must have a mass, its own or its lines'.
fn point_masses(
    report: &mut Report<'_, '_>,
    file: &File,
    points: &[Option<Point>],
    lines: &[Checked],
    ends: &[[Anchor; 2]],
) {
    let mut incident: Vec<Vec<usize>> = vec![Vec::new(); file.point.len()];
    for (l, pair) in ends.iter().enumerate() {
        for anchor in pair {
            if let Anchor::Point(p) = anchor {
                if let Some(list) = incident.get_mut(p.index()) {
                    list.push(l);
                }
            }
        }
    }
    for (i, (p, attached)) in file.point.iter().zip(&incident).enumerate() {
        let Some(Some(point)) = points.get(i) else {
            continue;
        };
        if p.kind != PointKind::Free || point.mass > 0.0 {
            continue;
        }
        let item = Item::new("point", i, &p.name);
        if attached.is_empty() {
            report.item(
                &item,
                "a free point with no mass and no line: nothing moves it and it moves nothing"
                    .into(),
            );
            continue;
        }
        let here = Anchor::Point(PointId::new(i));
        let mut mass = 0.0;
        for &l in attached {
            let Some(line) = &lines[l].line else {
                mass = f64::NAN; // a line that failed its checks: no verdict
                break;
            };
            if let (true, Some(s)) = (line.a == here, line.segments.first()) {
                mass += 0.5 * s.mass();
            }
            if let (true, Some(s)) = (line.b == here, line.segments.last()) {
                mass += 0.5 * s.mass();
            }
        }
        if mass == 0.0 {
            let names = listing(attached.iter().map(|&l| file.line[l].name.as_str()));
            let message = format!(
                "a free point with no mass of its own, where only massless segments end (lines {names}): its equation of motion is singular; give it a mass"
            );
            report.item(&item, message);
        }
    }
}

/// The items of each part: its nodes (points, then bodies), then its
/// lines, as `point "x"`.
fn part_items(file: &File, nodes: &[usize], lines: &[usize]) -> Vec<String> {
    let mut items = Vec::with_capacity(nodes.len() + lines.len());
    for &y in nodes {
        items.push(match file.point.get(y) {
            Some(p) => format!("point {:?}", p.name),
            None => format!("body {:?}", file.body[y - file.point.len()].name),
        });
    }
    items.extend(
        lines
            .iter()
            .map(|&l| format!("line {:?}", file.line[l].name)),
    );
    items
}

/// One part: every point and body reachable from every other through
/// lines. Each part but the largest is listed, at its first item.
fn connected(report: &mut Report<'_, '_>, file: &File, ends: &[[Anchor; 2]]) {
    let nodes = file.point.len() + file.body.len();
    let mut parts = Parts::new(nodes);
    for [a, b] in ends {
        parts.join(node(file, *a), node(file, *b));
    }
    let roots: Vec<usize> = (0..nodes).map(|x| parts.find(x)).collect();
    // The largest part; of equal ones, the first in the file.
    let Some(main) = (0..nodes).max_by_key(|&x| (parts.size[roots[x]], std::cmp::Reverse(x)))
    else {
        return;
    };
    let main = roots[main];
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); nodes];
    for (x, &root) in roots.iter().enumerate() {
        members[root].push(x);
    }
    let mut lines: Vec<Vec<usize>> = vec![Vec::new(); nodes];
    for (l, [a, _]) in ends.iter().enumerate() {
        lines[roots[node(file, *a)]].push(l);
    }
    for (x, &root) in roots.iter().enumerate() {
        if root == main || members[root].first() != Some(&x) {
            continue;
        }
        let items = part_items(file, &members[root], &lines[root]);
        let path = match file.point.get(x) {
            Some(_) => KeyPath::item("point", x),
            None => KeyPath::item("body", x - file.point.len()),
        };
        let message = format!(
            "a part not connected to the rest: {} (the largest part holds {} of the {nodes} points and bodies)",
            listing(items.iter().map(String::as_str)),
            parts.size[main]
        );
        report.at(&Item::network(), &path, message);
    }
}
