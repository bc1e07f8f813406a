//! The planner: walks the network's paths of nodes of degree 1 or 2 into
//! chains, breaks closed loops at their first node in file order, and puts
//! junctions, reels and attitudes in the border.

use super::{Block, Layout, LayoutError, LineSpan};
use crate::ids::{BodyId, LineId, PointId};
use crate::topology::{Anchor, BodyKind, PointKind, ReelMode, Topology};

/// A line end: 0 = A, 1 = B.
type End = usize;

/// The graph of anchor nodes: free points are nodes `0..points` (by
/// point id, prescribed ones are not nodes), bodies `points..` (by id).
struct Graph {
    points: usize,
    /// Node at each end of each line; None for a prescribed point.
    ends: Vec<[Option<usize>; 2]>,
    /// Line ends at each node, by line id then end.
    incidences: Vec<Vec<(usize, End)>>,
    /// The node is a state node (not a prescribed point).
    state: Vec<bool>,
    /// The node is in the border (a junction or a cycle break).
    border: Vec<bool>,
}

/// One line along a chain: traversed from A to B when `forward`.
#[derive(Clone, Copy)]
struct Step {
    line: usize,
    forward: bool,
}

/// Where a walk from a line's end stopped.
enum Walk {
    /// At a chain end: the lines met, each with the end it was entered by.
    Path(Vec<(usize, End)>),
    /// Back at the starting line: the loop's nodes.
    Cycle(Vec<usize>),
}

impl Graph {
    fn new(topology: &Topology) -> Result<Graph, LayoutError> {
        let points = topology.points.len();
        let nodes = points + topology.bodies.len();
        let mut state = vec![true; nodes];
        for (i, p) in topology.points.iter().enumerate() {
            state[i] = p.kind == PointKind::Free;
        }
        let mut ends = Vec::with_capacity(topology.lines.len());
        let mut incidences = vec![Vec::new(); nodes];
        for (l, line) in topology.lines.iter().enumerate() {
            let mut pair = [None; 2];
            for (end, anchor) in [line.a, line.b].into_iter().enumerate() {
                let node =
                    node_of(topology, anchor).ok_or(LayoutError::UnknownAnchor(LineId::new(l)))?;
                if state[node] {
                    pair[end] = Some(node);
                    incidences[node].push((l, end));
                }
            }
            ends.push(pair);
        }
        let border = incidences.iter().map(|i| i.len() >= 3).collect();
        Ok(Graph {
            points,
            ends,
            incidences,
            state,
            border,
        })
    }

    /// A node inside a chain: degree 2 and not in the border.
    fn through(&self, node: usize) -> bool {
        self.incidences[node].len() == 2 && !self.border[node]
    }

    /// Walk from line `start` out of its end `exit` through nodes of
    /// degree 2 until a chain end, or back to `start`.
    fn walk(&self, start: usize, exit: End) -> Walk {
        let (mut line, mut exit) = (start, exit);
        let mut met = Vec::new();
        let mut nodes = Vec::new();
        // Each line is met at most once before the walk ends.
        for _ in 0..self.ends.len() {
            let Some(node) = self.ends[line][exit].filter(|&n| self.through(n)) else {
                break;
            };
            nodes.push(node);
            let Some(&(next, entry)) = self.incidences[node].iter().find(|&&i| i != (line, exit))
            else {
                break;
            };
            if next == start {
                return Walk::Cycle(nodes);
            }
            met.push((next, entry));
            (line, exit) = (next, 1 - entry);
        }
        Walk::Path(met)
    }

    /// The chain through line `start`, which it traverses from A to B;
    /// breaks the loop it is in, if any, at the loop's first node.
    fn chain(&mut self, start: usize) -> Vec<Step> {
        loop {
            let after = match self.walk(start, 1) {
                Walk::Path(met) => met,
                Walk::Cycle(nodes) => {
                    self.break_cycle(&nodes);
                    continue;
                }
            };
            let before = match self.walk(start, 0) {
                Walk::Path(met) => met,
                Walk::Cycle(nodes) => {
                    self.break_cycle(&nodes);
                    continue;
                }
            };
            // Walking back out of A, a line entered by its end B is
            // traversed from A to B along the chain.
            let mut steps: Vec<Step> = before
                .iter()
                .rev()
                .map(|&(line, entry)| Step {
                    line,
                    forward: entry == 1,
                })
                .collect();
            steps.push(Step {
                line: start,
                forward: true,
            });
            steps.extend(after.iter().map(|&(line, entry)| Step {
                line,
                forward: entry == 0,
            }));
            return steps;
        }
    }

    /// Put a loop's first node in file order (points, then bodies, by id)
    /// in the border.
    fn break_cycle(&mut self, nodes: &[usize]) {
        if let Some(&first) = nodes.iter().min() {
            self.border[first] = true;
        }
    }

    /// The block of node `node`.
    fn block(&self, node: usize) -> Block {
        match node.checked_sub(self.points) {
            None => Block::Point(PointId::new(node)),
            Some(b) => Block::Body(BodyId::new(b)),
        }
    }

    /// The node at the end of line `step.line` that the chain enters it by
    /// (`out` false) or leaves it by (`out` true).
    fn anchor(&self, step: Step, out: bool) -> Option<usize> {
        self.ends[step.line][usize::from(step.forward == out)]
    }
}

/// The node of an anchor, whether or not it is a state node; None when it
/// does not exist.
fn node_of(topology: &Topology, anchor: Anchor) -> Option<usize> {
    match anchor {
        Anchor::Point(p) => topology.point(p).map(|_| p.index()),
        Anchor::Body { body, attachment } => {
            let b = topology.body(body)?;
            b.attachments.get(attachment)?;
            Some(topology.points.len() + body.index())
        }
    }
}

/// The layout being built.
struct Builder {
    blocks: Vec<Block>,
    /// Block of each node.
    node_block: Vec<Option<usize>>,
    /// (first interior block, forward) of each line.
    spans: Vec<(usize, bool)>,
}

impl Builder {
    fn push_node(&mut self, graph: &Graph, node: usize) {
        self.node_block[node] = Some(self.blocks.len());
        self.blocks.push(graph.block(node));
    }

    /// Append the chain of `steps`: its end anchors when they are chain
    /// ends (not in the border), the interior nodes and the nodes between.
    fn push_chain(&mut self, graph: &Graph, steps: &[Step], segments: &[usize]) {
        let member = |node: Option<usize>| node.filter(|&n| !graph.border[n]);
        if let Some(node) = steps.first().and_then(|&s| member(graph.anchor(s, false))) {
            self.push_node(graph, node);
        }
        for (i, &step) in steps.iter().enumerate() {
            let n = segments[step.line];
            self.spans[step.line] = (self.blocks.len(), step.forward);
            let line = LineId::new(step.line);
            let node = |k| Block::LineNode { line, k };
            if step.forward {
                self.blocks.extend((1..n).map(node));
            } else {
                self.blocks.extend((1..n).rev().map(node));
            }
            let exit = graph.anchor(step, true);
            let exit = if i + 1 < steps.len() {
                exit
            } else {
                member(exit)
            };
            if let Some(node) = exit {
                self.push_node(graph, node);
            }
        }
    }
}

/// See [`Layout::plan`].
pub(super) fn plan(topology: &Topology, segments: &[usize]) -> Result<Layout, LayoutError> {
    if segments.len() != topology.lines.len() {
        return Err(LayoutError::Counts {
            lines: topology.lines.len(),
            counts: segments.len(),
        });
    }
    if let Some(l) = segments.iter().position(|&n| n == 0) {
        return Err(LayoutError::NoSegment(LineId::new(l)));
    }
    let mut graph = Graph::new(topology)?;
    let nodes = graph.state.len();
    let mut b = Builder {
        blocks: vec![Block::Reference],
        node_block: vec![None; nodes],
        spans: vec![(0, true); segments.len()],
    };
    let mut chains = Vec::new();
    let mut visited = vec![false; segments.len()];
    for start in 0..segments.len() {
        if visited[start] {
            continue;
        }
        let steps = graph.chain(start);
        let first = b.blocks.len();
        b.push_chain(&graph, &steps, segments);
        for s in &steps {
            visited[s.line] = true;
        }
        chains.push(first..b.blocks.len());
    }
    // Nodes without lines (a validated network has none) are chains of
    // their own.
    for node in 0..nodes {
        if graph.state[node] && graph.incidences[node].is_empty() {
            chains.push(b.blocks.len()..b.blocks.len() + 1);
            b.push_node(&graph, node);
        }
    }
    chains.retain(|r| !r.is_empty());
    let border_start = b.blocks.len();
    for node in (0..nodes).filter(|&n| graph.state[n] && graph.border[n]) {
        b.push_node(&graph, node);
    }
    finish(topology, segments, &graph, b, chains, border_start)
}

/// Append the reels and attitudes to the border and resolve every lookup.
fn finish(
    topology: &Topology,
    segments: &[usize],
    graph: &Graph,
    mut b: Builder,
    chains: Vec<std::ops::Range<usize>>,
    border_start: usize,
) -> Result<Layout, LayoutError> {
    let mut reels = vec![None; segments.len()];
    for (l, line) in topology.lines.iter().enumerate() {
        if line.reel.is_some_and(|r| r.mode == ReelMode::Tension) {
            reels[l] = Some(b.blocks.len());
            b.blocks.push(Block::Reel(LineId::new(l)));
        }
    }
    let mut attitudes = vec![None; topology.bodies.len()];
    for (i, body) in topology.bodies.iter().enumerate() {
        if matches!(body.kind, BodyKind::Rigid(_)) {
            attitudes[i] = Some(b.blocks.len());
            b.blocks.push(Block::Attitude(BodyId::new(i)));
        }
    }
    let attitude_at = |anchor: Anchor| match anchor {
        Anchor::Body { body, .. } => attitudes.get(body.index()).copied().flatten(),
        Anchor::Point(_) => None,
    };
    let lines = topology
        .lines
        .iter()
        .enumerate()
        .map(|(l, line)| LineSpan {
            segments: segments[l],
            first: b.spans[l].0,
            forward: b.spans[l].1,
            ends: graph.ends[l].map(|n| n.and_then(|n| b.node_block[n])),
            attitudes: [attitude_at(line.a), attitude_at(line.b)],
            reel: reels[l],
        })
        .collect();
    let points = graph.points;
    Ok(Layout {
        border: border_start..b.blocks.len(),
        points: b.node_block[..points].to_vec(),
        bodies: b.node_block[points..].to_vec(),
        blocks: b.blocks,
        chains,
        lines,
        attitudes,
    })
}
