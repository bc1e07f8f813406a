//! The layout planner (docs/network-layout.md): every example network,
//! the Tether FMU's one line as a special case, rings, many junctions and
//! a few hundred random networks, each checked against the planner's
//! invariants.

use std::collections::HashSet;
use std::fmt::Write;
use std::path::PathBuf;
use topology::{Anchor, Block, BodyId, BodyKind, Layout, LineId, PointId, PointKind, ReelMode};
use topology::{LayoutError, Topology};

fn example(name: &str) -> Topology {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/networks")
        .join(name);
    topology::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn parse(text: &str) -> Topology {
    topology::parse(text, "test.toml").unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn plan(t: &Topology, counts: &[usize]) -> Layout {
    Layout::plan(t, counts).unwrap_or_else(|e| panic!("{e}"))
}

fn counts(t: &Topology) -> Vec<usize> {
    t.lines.iter().map(|l| l.segments.len()).collect()
}

/// Degree of every free point and body (line ends at it).
fn degrees(t: &Topology) -> (Vec<usize>, Vec<usize>) {
    let mut points = vec![0; t.points.len()];
    let mut bodies = vec![0; t.bodies.len()];
    for line in &t.lines {
        for anchor in [line.a, line.b] {
            match anchor {
                Anchor::Point(p) => points[p.index()] += 1,
                Anchor::Body { body, .. } => bodies[body.index()] += 1,
            }
        }
    }
    (points, bodies)
}

/// The blocks a layout of `t` with `counts` must hold, each once.
fn expected_blocks(t: &Topology, counts: &[usize]) -> HashSet<Block> {
    let mut all = HashSet::from([Block::Reference]);
    for (l, line) in t.lines.iter().enumerate() {
        let line_id = LineId::new(l);
        all.extend((1..counts[l]).map(|k| Block::LineNode { line: line_id, k }));
        if line.reel.is_some_and(|r| r.mode == ReelMode::Tension) {
            all.insert(Block::Reel(line_id));
        }
    }
    for (i, p) in t.points.iter().enumerate() {
        if p.kind == PointKind::Free {
            all.insert(Block::Point(PointId::new(i)));
        }
    }
    for (i, b) in t.bodies.iter().enumerate() {
        all.insert(Block::Body(BodyId::new(i)));
        if matches!(b.kind, BodyKind::Rigid(_)) {
            all.insert(Block::Attitude(BodyId::new(i)));
        }
    }
    all
}

/// Every invariant of a layout of `t` with segment counts `counts`.
fn check_invariants(t: &Topology, counts: &[usize], layout: &Layout) {
    let blocks = layout.blocks();
    // Every node exactly once, and nothing else.
    let expected = expected_blocks(t, counts);
    let found: HashSet<Block> = blocks.iter().copied().collect();
    assert_eq!(found.len(), blocks.len(), "a block appears twice");
    assert_eq!(found, expected);
    let free = t
        .points
        .iter()
        .filter(|p| p.kind == PointKind::Free)
        .count();
    let rigid = t
        .bodies
        .iter()
        .filter(|b| matches!(b.kind, BodyKind::Rigid(_)))
        .count();
    let reels = t
        .lines
        .iter()
        .filter(|l| l.reel.is_some_and(|r| r.mode == ReelMode::Tension))
        .count();
    let interior: usize = counts.iter().map(|n| n - 1).sum();
    assert_eq!(
        blocks.len(),
        1 + interior + free + t.bodies.len() + rigid + reels
    );
    assert_eq!(blocks[0], Block::Reference);
    // Reference, chains back to back, then the border to the end.
    let mut next = 1;
    for r in layout.chains() {
        assert_eq!(r.start, next, "chains back to back");
        assert!(!r.is_empty());
        next = r.end;
    }
    assert_eq!(layout.border(), next..blocks.len());
    check_lookups(t, counts, layout);
    check_border(t, layout);
    if let Err(v) = layout.check() {
        panic!("{v}");
    }
    check_couplings_from_lookups(t, counts, layout);
    assert_eq!(
        &Layout::plan(t, counts).expect("replan"),
        layout,
        "deterministic"
    );
}

/// The invariant again, from the topology and the public lookups rather
/// than `Layout::couplings`: each segment's end nodes, each rigid body's
/// attitude with the node next to each of its attachments, each reel with
/// segment 0's nodes are chain neighbours or touch the border.
fn check_couplings_from_lookups(t: &Topology, counts: &[usize], layout: &Layout) {
    let chain = |i: usize| layout.chains().iter().position(|r| r.contains(&i));
    let ok = |i: Option<usize>, j: Option<usize>| {
        let (Some(i), Some(j)) = (i, j) else { return };
        let neighbours = i.abs_diff(j) <= 1 && chain(i).is_some() && chain(i) == chain(j);
        assert!(
            neighbours || layout.in_border(i) || layout.in_border(j),
            "{:?} and {:?}",
            layout.blocks()[i],
            layout.blocks()[j]
        );
    };
    let attitude = |anchor: Anchor| match anchor {
        Anchor::Body { body, .. } => layout.attitude(body),
        Anchor::Point(_) => None,
    };
    for (l, line) in t.lines.iter().enumerate() {
        let (id, n) = (LineId::new(l), counts[l]);
        for s in 0..n {
            ok(layout.line_node(id, s), layout.line_node(id, s + 1));
        }
        ok(attitude(line.a), layout.line_node(id, 1));
        ok(attitude(line.b), layout.line_node(id, n - 1));
        ok(layout.reel(id), layout.line_node(id, 0));
        ok(layout.reel(id), layout.line_node(id, 1));
    }
}

/// Every lookup names the block it says.
fn check_lookups(t: &Topology, counts: &[usize], layout: &Layout) {
    let blocks = layout.blocks();
    for (l, line) in t.lines.iter().enumerate() {
        let id = LineId::new(l);
        let n = counts[l];
        assert_eq!(layout.segments(id), Some(n));
        for k in 1..n {
            let i = layout.line_node(id, k).expect("interior node");
            assert_eq!(blocks[i], Block::LineNode { line: id, k });
        }
        assert_eq!(layout.line_node(id, n + 1), None);
        for (k, anchor) in [(0, line.a), (n, line.b)] {
            let want = match anchor {
                Anchor::Point(p) => layout.point(p),
                Anchor::Body { body, .. } => layout.body(body),
            };
            assert_eq!(layout.line_node(id, k), want);
        }
        match layout.reel(id) {
            Some(i) => assert_eq!(blocks[i], Block::Reel(id)),
            None => assert!(line.reel.is_none_or(|r| r.mode == ReelMode::Rate)),
        }
    }
    for (i, p) in t.points.iter().enumerate() {
        let id = PointId::new(i);
        match layout.point(id) {
            Some(b) => assert_eq!(blocks[b], Block::Point(id)),
            None => assert_ne!(p.kind, PointKind::Free),
        }
    }
    for i in 0..t.bodies.len() {
        let id = BodyId::new(i);
        assert_eq!(layout.body(id).map(|b| blocks[b]), Some(Block::Body(id)));
        if let Some(b) = layout.attitude(id) {
            assert_eq!(blocks[b], Block::Attitude(id));
        }
    }
}

/// Junctions are in the border, chain ends have degree 1 or sit next to
/// the border, and the border is nodes, then reels, then attitudes, each
/// in file order.
fn check_border(t: &Topology, layout: &Layout) {
    let (pd, bd) = degrees(t);
    for (i, d) in pd.iter().enumerate() {
        if let Some(b) = layout.point(PointId::new(i)) {
            if *d >= 3 {
                assert!(layout.in_border(b));
            }
        }
    }
    for (i, d) in bd.iter().enumerate() {
        if *d >= 3 {
            assert!(layout.in_border(layout.body(BodyId::new(i)).expect("body")));
        }
    }
    let rank = |b: &Block| match b {
        Block::Point(p) => (0, p.index()),
        Block::Body(b) => (0, t.points.len() + b.index()),
        Block::Reel(l) => (1, l.index()),
        Block::Attitude(b) => (2, b.index()),
        other => panic!("{other:?} in the border"),
    };
    let border: Vec<_> = layout.blocks()[layout.border()].iter().map(rank).collect();
    assert!(border.windows(2).all(|w| w[0] < w[1]), "{border:?}");
}

/// The blocks other than line `line`'s nodes, in order.
fn without_line(layout: &Layout, line: LineId) -> Vec<Block> {
    layout
        .blocks()
        .iter()
        .copied()
        .filter(|b| !matches!(b, Block::LineNode { line: l, .. } if *l == line))
        .collect()
}

/// Changing line `line`'s segment count keeps every other block's order.
fn check_relayout(t: &Topology, line: usize, segments: usize) {
    let before = counts(t);
    let mut after = before.clone();
    after[line] = segments;
    let (a, b) = (plan(t, &before), plan(t, &after));
    check_invariants(t, &after, &b);
    let id = LineId::new(line);
    assert_eq!(without_line(&a, id), without_line(&b, id));
}

/// (chains, chain lengths, border, blocks) of an example.
fn shape(layout: &Layout) -> (usize, Vec<usize>, usize, usize) {
    let s = layout.summary();
    (s.chain_lengths.len(), s.chain_lengths, s.border, s.blocks)
}

#[test]
fn every_example_network() {
    let table: [(&str, usize, &[usize], usize, usize); 8] = [
        ("seed002_kevlar.toml", 1, &[21], 0, 22),
        ("seed002_steel.toml", 1, &[21], 0, 22),
        ("chain3.toml", 1, &[21], 1, 23),
        ("hub_spoke.toml", 4, &[5, 5, 5, 5], 2, 23),
        ("triangle.toml", 1, &[29], 1, 31),
        ("bridle.toml", 2, &[3, 20], 2, 26),
        ("tapered.toml", 1, &[9], 1, 11),
        ("star3_uniform.toml", 3, &[9, 9, 9], 1, 29),
    ];
    for (file, chains, lengths, border, blocks) in table {
        let t = example(file);
        let layout = Layout::initial(&t).expect("layout");
        check_invariants(&t, &counts(&t), &layout);
        assert_eq!(
            shape(&layout),
            (chains, lengths.to_vec(), border, blocks),
            "{file}: {}",
            layout.summary()
        );
        for line in 0..t.lines.len() {
            for n in [1, 2, 7] {
                check_relayout(&t, line, n);
            }
        }
    }
}

#[test]
fn hub_spoke_border_is_the_hub_then_its_attitude() {
    let t = example("hub_spoke.toml");
    let layout = Layout::initial(&t).expect("layout");
    let hub = BodyId::new(0);
    assert_eq!(
        &layout.blocks()[layout.border()],
        &[Block::Body(hub), Block::Attitude(hub)]
    );
    // Each spoke: its 4 interior nodes from the hub out, then its tip.
    let spoke = LineId::new(1);
    let chain = &layout.blocks()[layout.chains()[1].clone()];
    let mut want: Vec<Block> = (1..5).map(|k| Block::LineNode { line: spoke, k }).collect();
    want.push(Block::Point(PointId::new(1)));
    assert_eq!(chain, want.as_slice());
}

#[test]
fn triangle_breaks_at_its_first_body() {
    let t = example("triangle.toml");
    let layout = Layout::initial(&t).expect("layout");
    let border = &layout.blocks()[layout.border()];
    assert_eq!(border, &[Block::Body(BodyId::new(0))]);
    // The chain: side12's nodes, b2, side23's nodes, b3, side31's nodes.
    let chain = &layout.blocks()[layout.chains()[0].clone()];
    assert_eq!(chain[9], Block::Body(BodyId::new(1)));
    assert_eq!(chain[19], Block::Body(BodyId::new(2)));
    assert_eq!(
        layout.line_node(LineId::new(2), 10),
        layout.body(BodyId::new(0))
    );
}

/// A TOML network built in code.
#[derive(Default)]
struct Net {
    text: String,
    lines: usize,
}

impl Net {
    fn point(&mut self, name: &str, kind: &str) {
        let _ = writeln!(
            self.text,
            "[[point]]\nname = \"{name}\"\nkind = \"{kind}\"\nmass = 1\nposition = [0, 0, 0]\n"
        );
    }

    /// A body; rigid ones get attachments `p` and `q`.
    fn body(&mut self, name: &str, rigid: bool) {
        let _ = writeln!(
            self.text,
            "[[body]]\nname = \"{name}\"\nmass = 10\nposition = [0, 0, 0]"
        );
        if rigid {
            let _ = writeln!(
                self.text,
                "kind = \"rigid\"\ninertia = [1, 1, 1]\n\
                 [[body.attachment]]\nname = \"p\"\noffset = [1, 0, 0]\n\
                 [[body.attachment]]\nname = \"q\"\noffset = [-1, 0, 0]"
            );
        }
        self.text.push('\n');
    }

    /// A line of `segments` segments, with a reel at `a` in `reel` mode.
    fn line(&mut self, a: &str, b: &str, segments: usize, reel: Option<&str>) {
        let _ = writeln!(
            self.text,
            "[[line]]\nname = \"l{}\"\na = \"{a}\"\nb = \"{b}\"\nlength = 100\n\
             segments = {segments}\nea = 1e5\nlinear_density = 0.01\n",
            self.lines
        );
        if let Some(mode) = reel {
            let _ = writeln!(self.text, "[line.reel]\nmode = \"{mode}\"\n");
        }
        self.lines += 1;
    }

    fn topology(&self) -> Topology {
        parse(&format!(
            "{}[environment]\ngravity = \"uniform\"\n",
            self.text
        ))
    }
}

#[test]
fn todays_tether_in_all_four_combinations() {
    let n = 6;
    for rigid in [false, true] {
        for tension in [false, true] {
            let mut net = Net::default();
            net.body("a", rigid);
            net.body("b", rigid);
            let (a, b) = if rigid { ("a.p", "b.q") } else { ("a", "b") };
            net.line(a, b, n, Some(if tension { "tension" } else { "rate" }));
            let t = net.topology();
            let layout = Layout::initial(&t).expect("layout");
            check_invariants(&t, &counts(&t), &layout);
            let (body_a, body_b, line) = (BodyId::new(0), BodyId::new(1), LineId::new(0));
            let mut want = vec![Block::Reference, Block::Body(body_a)];
            want.extend((1..n).map(|k| Block::LineNode { line, k }));
            want.push(Block::Body(body_b));
            if tension {
                want.push(Block::Reel(line));
            }
            if rigid {
                want.extend([Block::Attitude(body_a), Block::Attitude(body_b)]);
            }
            assert_eq!(
                layout.blocks(),
                want.as_slice(),
                "rigid {rigid}, tension {tension}"
            );
            assert_eq!(layout.chains().len(), 1);
            assert_eq!(layout.chains()[0], 1..n + 2);
            assert_eq!(layout.border(), n + 2..want.len());
            // The reel couples the nodes of segment 0 (crates/model/src/model/system/
            // reel_jacobian: blocks 1 and 2).
            if tension {
                let r = n + 2;
                assert!(layout.couplings().contains(&(1, r)));
                assert!(layout.couplings().contains(&(2, r)));
            }
        }
    }
}

#[test]
fn a_ring_of_twenty_bodies_breaks_once() {
    let mut net = Net::default();
    for i in 0..20usize {
        net.body(&format!("s{i}"), i.is_multiple_of(3));
    }
    for i in 0..20 {
        let end = |j: usize, att: &str| {
            if j.is_multiple_of(3) {
                format!("s{j}.{att}")
            } else {
                format!("s{j}")
            }
        };
        net.line(&end(i, "p"), &end((i + 1) % 20, "q"), 3, None);
    }
    let t = net.topology();
    let layout = Layout::initial(&t).expect("layout");
    check_invariants(&t, &counts(&t), &layout);
    let s = layout.summary();
    assert_eq!(s.chain_lengths, vec![19 + 20 * 2]);
    assert_eq!(s.border_nodes, 1);
    assert_eq!(
        layout.blocks()[layout.border().start],
        Block::Body(BodyId::new(0))
    );
    assert_eq!(s.border, 1 + 7);
}

#[test]
fn two_hundred_junctions() {
    // A path of 200 free points, each with a hanging body (two at the path's
    // ends): every point has degree 3.
    let mut net = Net::default();
    for i in 0..200 {
        net.point(&format!("j{i}"), "free");
    }
    let mut leaves = 0;
    let mut leaf = |net: &mut Net, at: usize| {
        net.body(&format!("w{leaves}"), leaves % 2 == 0);
        let anchor = if leaves % 2 == 0 {
            format!("w{leaves}.p")
        } else {
            format!("w{leaves}")
        };
        net.line(&format!("j{at}"), &anchor, 2 + leaves % 3, None);
        leaves += 1;
    };
    for i in 0..199 {
        net.line(&format!("j{i}"), &format!("j{}", i + 1), 3, None);
    }
    for i in 0..200 {
        leaf(&mut net, i);
    }
    leaf(&mut net, 0);
    leaf(&mut net, 199);
    let t = net.topology();
    let layout = Layout::initial(&t).expect("layout");
    check_invariants(&t, &counts(&t), &layout);
    let s = layout.summary();
    assert_eq!(s.border_nodes, 200);
    assert_eq!(s.border, 200 + 101);
    assert_eq!(s.chain_lengths.len(), 199 + 202);
    check_relayout(&t, 5, 1);
    check_relayout(&t, 300, 9);
}

#[test]
fn a_line_between_two_attachments_of_one_body_is_a_loop() {
    let mut net = Net::default();
    net.body("sat", true);
    net.line("sat.p", "sat.q", 4, None);
    let t = net.topology();
    let layout = Layout::initial(&t).expect("layout");
    check_invariants(&t, &counts(&t), &layout);
    assert_eq!(layout.summary().chain_lengths, vec![3]);
    assert_eq!(
        &layout.blocks()[layout.border()],
        &[Block::Body(BodyId::new(0)), Block::Attitude(BodyId::new(0))]
    );
}

#[test]
fn prescribed_ends_and_one_segment_lines() {
    // fixed - free - fixed with one-segment lines: one chain of the free
    // point; and a one-segment line between two fixed points: no block.
    let mut net = Net::default();
    net.point("f0", "fixed");
    net.point("m", "free");
    net.point("f1", "coupled");
    net.line("f0", "m", 1, None);
    net.line("m", "f1", 1, None);
    net.line("f0", "f1", 1, None);
    let t = net.topology();
    let layout = Layout::initial(&t).expect("layout");
    check_invariants(&t, &counts(&t), &layout);
    assert_eq!(
        layout.blocks(),
        &[Block::Reference, Block::Point(PointId::new(1))]
    );
    assert_eq!(layout.line_node(LineId::new(2), 0), None);
}

#[test]
fn bad_counts_are_errors() {
    let t = example("chain3.toml");
    assert_eq!(
        Layout::plan(&t, &[10]),
        Err(LayoutError::Counts {
            lines: 2,
            counts: 1
        })
    );
    assert_eq!(
        Layout::plan(&t, &[10, 0]),
        Err(LayoutError::NoSegment(LineId::new(1)))
    );
}

/// A small linear congruential generator (Knuth's MMIX constants).
struct Lcg(u64);

impl Lcg {
    fn below(&mut self, n: usize) -> usize {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 33) % n as u64) as usize
    }
}

/// A connected random network: a random tree plus extra lines (loops,
/// parallel lines, junctions), of free, fixed and coupled points and point
/// and rigid bodies, with reels where an end A allows one.
fn random_network(rng: &mut Lcg) -> Topology {
    let nodes = 2 + rng.below(14);
    let mut net = Net::default();
    // Anchor name, and whether it may carry a reel (body or fixed point).
    let mut anchors: Vec<(String, bool)> = Vec::new();
    for i in 0..nodes {
        match rng.below(6) {
            0 | 1 => {
                net.point(&format!("n{i}"), "free");
                anchors.push((format!("n{i}"), false));
            }
            2 => {
                let kind = if rng.below(2) == 0 {
                    "fixed"
                } else {
                    "coupled"
                };
                net.point(&format!("n{i}"), kind);
                anchors.push((format!("n{i}"), kind == "fixed"));
            }
            3 | 4 => {
                net.body(&format!("n{i}"), false);
                anchors.push((format!("n{i}"), true));
            }
            _ => {
                net.body(&format!("n{i}"), true);
                anchors.push((format!("n{i}.p"), true));
            }
        }
    }
    // A third are rings (every node of degree 2 but for extra lines), the
    // rest random trees.
    let ring = rng.below(3) == 0;
    let mut pairs: Vec<(usize, usize)> = if ring {
        (0..nodes).map(|i| (i, (i + 1) % nodes)).collect()
    } else {
        (1..nodes).map(|i| (rng.below(i), i)).collect()
    };
    let extra = rng.below(nodes / 2 + 1);
    pairs.extend(
        (0..extra)
            .map(|_| (rng.below(nodes), rng.below(nodes)))
            .filter(|(a, b)| a != b),
    );
    for (a, b) in pairs {
        let (a, b) = if rng.below(2) == 0 { (a, b) } else { (b, a) };
        let reel = match rng.below(4) {
            0 if anchors[a].1 => Some("tension"),
            1 if anchors[a].1 => Some("rate"),
            _ => None,
        };
        net.line(&anchors[a].0, &anchors[b].0, 1 + rng.below(4), reel);
    }
    net.topology()
}

#[test]
fn random_networks() {
    let mut rng = Lcg(2024);
    let mut cycles = 0;
    for _ in 0..400 {
        let t = random_network(&mut rng);
        let layout = Layout::initial(&t).expect("layout");
        check_invariants(&t, &counts(&t), &layout);
        let line = rng.below(t.lines.len());
        check_relayout(&t, line, 1 + rng.below(6));
        let (pd, bd) = degrees(&t);
        let junctions = pd
            .iter()
            .zip(&t.points)
            .filter(|(d, p)| **d >= 3 && p.kind == PointKind::Free)
            .count()
            + bd.iter().filter(|d| **d >= 3).count();
        cycles += layout.summary().border_nodes - junctions;
    }
    assert!(cycles > 10, "the random networks break {cycles} loops");
}
