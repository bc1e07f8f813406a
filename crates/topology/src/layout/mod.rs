//! The layout of a network's state: which 3-vector block of the state is
//! which node, ordered as block-tridiagonal chains plus a small border, so
//! that the implicit solver's Newton matrix is block tridiagonal per chain
//! with a dense border (a Schur complement, as crates/model/src/solver/bordered.rs
//! solves it). Pure graph code: no physics. The rules are in
//! docs/network-layout.md.
//!
//! The state is `[Reference] [chain 0] [chain 1] ... [border]`: block 0 is
//! the reference point, then each chain's blocks in path order, then the
//! border: junctions and cycle breaks (points, then bodies, by id), the
//! tension-mode reels (by line id), the rigid bodies' attitudes (by body
//! id). One line between two bodies with its reel at A gives exactly the
//! Tether FMU's order (crates/model/src/model/system/ `TetherSystem::extras`).
//!
//! ```
//! # let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"),
//! #     "/../../examples/networks/hub_spoke.toml")).unwrap();
//! let network = topology::parse(&text, "hub_spoke.toml").expect("valid");
//! let layout = topology::Layout::initial(&network).expect("a layout");
//! assert_eq!(layout.chains().len(), 4); // one per spoke
//! assert_eq!(layout.border().len(), 2); // the hub and its attitude
//! assert!(layout.check().is_ok()); // block tridiagonal plus the border
//! ```

mod plan;

use crate::ids::{BodyId, LineId, PointId};
use crate::topology::Topology;
use std::fmt;
use std::ops::Range;

/// What a 3-vector block of the state is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Block {
    /// The reference point's offset from the reference orbit (block 0).
    Reference,
    /// Interior node `k` (1..segments) of a line, counted from its end A.
    LineNode { line: LineId, k: usize },
    /// A free point.
    Point(PointId),
    /// A body's centre of mass.
    Body(BodyId),
    /// A rigid body's attitude (rotation vector).
    Attitude(BodyId),
    /// A tension-mode reel's payout.
    Reel(LineId),
}

/// Where one line's nodes are in the state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct LineSpan {
    /// Segments of the line in this layout.
    segments: usize,
    /// Block of the interior node met first along its chain (unused when
    /// the line has one segment).
    first: usize,
    /// The chain runs from end A to end B along this line.
    forward: bool,
    /// Blocks of the anchors at A and B; None for a prescribed point.
    ends: [Option<usize>; 2],
    /// Attitude blocks of rigid bodies at A and B.
    attitudes: [Option<usize>; 2],
    /// The tension-mode reel's block (always at end A).
    reel: Option<usize>,
}

/// The planned state layout of a network for given segment counts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Layout {
    blocks: Vec<Block>,
    chains: Vec<Range<usize>>,
    border: Range<usize>,
    lines: Vec<LineSpan>,
    points: Vec<Option<usize>>,
    bodies: Vec<Option<usize>>,
    attitudes: Vec<Option<usize>>,
}

/// Why no layout could be planned.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LayoutError {
    /// The segment counts are not one per line.
    Counts { lines: usize, counts: usize },
    /// A line has no segment.
    NoSegment(LineId),
    /// A line's anchor names a point, body or attachment that does not
    /// exist (only possible in a hand-built [`Topology`]).
    UnknownAnchor(LineId),
}

impl fmt::Display for LayoutError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LayoutError::Counts { lines, counts } => {
                write!(f, "{counts} segment counts for {lines} lines")
            }
            LayoutError::NoSegment(l) => write!(f, "{l}: no segment; allowed: at least 1"),
            LayoutError::UnknownAnchor(l) => write!(f, "{l}: an anchor that does not exist"),
        }
    }
}

impl std::error::Error for LayoutError {}

/// A coupling that breaks the block structure: blocks `i` and `j` couple,
/// neither is in the border, and they are not neighbours in one chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CouplingViolation {
    pub i: usize,
    pub j: usize,
    pub blocks: (Block, Block),
}

impl fmt::Display for CouplingViolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "blocks {} ({:?}) and {} ({:?}) couple but are not chain neighbours nor in the border",
            self.i, self.blocks.0, self.j, self.blocks.1
        )
    }
}

/// Sizes of a layout, for benches and logs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LayoutSummary {
    /// All blocks, the reference included.
    pub blocks: usize,
    /// Blocks of each chain, in state order.
    pub chain_lengths: Vec<usize>,
    /// Border blocks: junctions and cycle breaks, reels, attitudes.
    pub border: usize,
    /// Of the border: junction and cycle-break nodes.
    pub border_nodes: usize,
}

impl fmt::Display for LayoutSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let longest = self.chain_lengths.iter().max().copied().unwrap_or(0);
        write!(
            f,
            "{} blocks: {} chains (longest {}), border {} ({} nodes)",
            self.blocks,
            self.chain_lengths.len(),
            longest,
            self.border,
            self.border_nodes
        )
    }
}

impl Layout {
    /// The layout of `topology` with the segment counts of its file.
    pub fn initial(topology: &Topology) -> Result<Layout, LayoutError> {
        let counts: Vec<usize> = topology.lines.iter().map(|l| l.segments.len()).collect();
        Layout::plan(topology, &counts)
    }

    /// The layout of `topology` when line `i` has `segments[i]` segments
    /// (reels insert and remove segments; replan after each remesh). The
    /// chains, their order and the border depend on the graph only, so a
    /// new count changes the length of one chain and shifts the blocks
    /// after it, nothing else.
    pub fn plan(topology: &Topology, segments: &[usize]) -> Result<Layout, LayoutError> {
        plan::plan(topology, segments)
    }

    /// Every block, in state order; block 0 is [`Block::Reference`].
    pub fn blocks(&self) -> &[Block] {
        &self.blocks
    }

    /// Number of blocks.
    pub fn len(&self) -> usize {
        self.blocks.len()
    }

    /// Never true: there is always the reference block.
    pub fn is_empty(&self) -> bool {
        self.blocks.is_empty()
    }

    /// The chains' block ranges, in state order, none empty: within one,
    /// only neighbours couple. They lie between the reference and the
    /// border, back to back.
    pub fn chains(&self) -> &[Range<usize>] {
        &self.chains
    }

    /// The border's block range, the last blocks of the state.
    pub fn border(&self) -> Range<usize> {
        self.border.clone()
    }

    /// True when block `i` is in the border.
    pub fn in_border(&self, i: usize) -> bool {
        self.border.contains(&i)
    }

    /// The chain holding block `i`, by index into [`Layout::chains`].
    pub fn chain_of(&self, i: usize) -> Option<usize> {
        let c = self.chains.partition_point(|r| r.end <= i);
        self.chains.get(c).filter(|r| r.contains(&i)).map(|_| c)
    }

    /// The block of line `line`'s local node `k` (0 = end A, `segments` =
    /// end B): an interior node, or the anchor's block at the ends (None
    /// for a prescribed point, or `k` beyond the line).
    pub fn line_node(&self, line: LineId, k: usize) -> Option<usize> {
        let span = self.lines.get(line.index())?;
        let n = span.segments;
        match k {
            0 => span.ends[0],
            k if k == n => span.ends[1],
            k if k > n => None,
            k if span.forward => Some(span.first + (k - 1)),
            k => Some(span.first + (n - 1 - k)),
        }
    }

    /// Segments of line `line` in this layout.
    pub fn segments(&self, line: LineId) -> Option<usize> {
        self.lines.get(line.index()).map(|s| s.segments)
    }

    /// The block of a free point; None for a prescribed one.
    pub fn point(&self, point: PointId) -> Option<usize> {
        self.points.get(point.index()).copied().flatten()
    }

    /// The block of a body's centre of mass.
    pub fn body(&self, body: BodyId) -> Option<usize> {
        self.bodies.get(body.index()).copied().flatten()
    }

    /// The attitude block of a rigid body; None for a point body.
    pub fn attitude(&self, body: BodyId) -> Option<usize> {
        self.attitudes.get(body.index()).copied().flatten()
    }

    /// The payout block of a line's tension-mode reel; None without a reel
    /// or for a rate-mode one.
    pub fn reel(&self, line: LineId) -> Option<usize> {
        self.lines.get(line.index()).and_then(|s| s.reel)
    }

    /// Block sizes for benches and logs.
    pub fn summary(&self) -> LayoutSummary {
        let border_nodes = self.blocks[self.border.clone()]
            .iter()
            .filter(|b| matches!(b, Block::Point(_) | Block::Body(_)))
            .count();
        LayoutSummary {
            blocks: self.blocks.len(),
            chain_lengths: self.chains.iter().map(|r| r.len()).collect(),
            border: self.border.len(),
            border_nodes,
        }
    }

    /// The pairs of distinct blocks `(i, j)`, `i < j`, that the Newton
    /// matrix couples (both `(i, j)` and `(j, i)` are nonzero), sorted:
    /// - each segment, its two end nodes (anchors included when state);
    /// - a rigid body's attitude, its centre and the node at the other
    ///   end of each segment at one of its attachments (that node's
    ///   attitude too, for one segment between two rigid bodies);
    /// - a tension-mode reel, the two end nodes of its line's segment 0
    ///   and the attitudes there (crates/model/src/model/system/ `reel_jacobian`).
    ///
    /// The reference couples to itself only (its gravity gradient), as in
    /// crates/model/src/model/system/ `jacobian_with`.
    pub fn couplings(&self) -> Vec<(usize, usize)> {
        let mut pairs = Vec::new();
        let mut add = |i: Option<usize>, j: Option<usize>| {
            if let (Some(i), Some(j)) = (i, j) {
                if i != j {
                    pairs.push((i.min(j), i.max(j)));
                }
            }
        };
        for (l, span) in self.lines.iter().enumerate() {
            let line = LineId::new(l);
            let n = span.segments;
            for s in 0..n {
                add(self.line_node(line, s), self.line_node(line, s + 1));
            }
            for (end, adjacent) in [(0, 1), (1, n - 1)] {
                let at = span.attitudes[end];
                add(at, span.ends[end]);
                add(at, self.line_node(line, adjacent));
                if n == 1 {
                    add(at, span.attitudes[1 - end]);
                }
            }
            add(span.reel, self.line_node(line, 0));
            add(span.reel, self.line_node(line, 1));
            add(span.reel, span.attitudes[0]);
            if n == 1 {
                add(span.reel, span.attitudes[1]);
            }
        }
        pairs.sort_unstable();
        pairs.dedup();
        pairs
    }

    /// The planner's invariant: every coupling is between neighbours of
    /// one chain or involves the border. The first one that is not, if any.
    pub fn check(&self) -> Result<(), CouplingViolation> {
        for (i, j) in self.couplings() {
            let neighbours = j == i + 1
                && self
                    .chain_of(i)
                    .is_some_and(|c| self.chain_of(j) == Some(c));
            if !(neighbours || self.in_border(i) || self.in_border(j)) {
                return Err(CouplingViolation {
                    i,
                    j,
                    blocks: (self.blocks[i], self.blocks[j]),
                });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The check is not vacuous: a star's junction put into a chain
    /// breaks the invariant, and the check says where.
    #[test]
    fn a_junction_inside_a_chain_is_caught() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/networks/star3_uniform.toml"
        );
        let network = crate::load(std::path::Path::new(path)).expect("the example");
        let mut layout = Layout::initial(&network).expect("a layout");
        assert!(layout.check().is_ok());
        let n = layout.len();
        layout.chains = std::iter::once(1..n).collect();
        layout.border = n..n;
        let v = layout.check().expect_err("the ring has three neighbours");
        assert!(
            v.blocks.0 == Block::Point(PointId::new(3))
                || v.blocks.1 == Block::Point(PointId::new(3))
        );
    }
}
