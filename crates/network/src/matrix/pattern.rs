//! Which blocks of a network's Newton matrix can be non-zero, and what that
//! makes of the Schur complement on the border.

use std::ops::Range;

/// A pattern that no network has: an empty chain, or a block index out of
/// range. The message names the block.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PatternError(pub String);

impl std::fmt::Display for PatternError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for PatternError {}

/// The structure of a network's Newton matrix, in 3x3 blocks:
///
/// ```text
/// [ A_1          B_1 ]     A_c: chain c, block tridiagonal
/// [      A_2     B_2 ]     B_c, C_c: the links between chain c and the
/// [          ... ... ]          border, a few blocks each
/// [ C_1  C_2 ... D   ]     D: border to border, sparse
/// ```
///
/// The chains are numbered first, one after the other (block `i` of the
/// state is in the chain whose range holds it); the border's blocks follow
/// them. Chains do not touch each other: whatever joins two chains (a
/// junction, a body with two lines) is a border block. A link `(i, e)`
/// declares both `B(i, e)` and `C(e, i)`; a corner entry `(e, f)` declares
/// `D(e, f)` and `D(f, e)`; every diagonal block of `D` is there.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Pattern {
    /// The first block of each chain, then the number of chain blocks.
    starts: Vec<usize>,
    /// Number of border blocks.
    n_border: usize,
    /// The links `(e, i)`: border block `e` (counted from the border's
    /// first), chain block `i`; sorted, without repeats.
    links: Vec<(usize, usize)>,
    /// The corner's blocks `(e, f)`, sorted, symmetric, with every diagonal.
    corner: Vec<(usize, usize)>,
    /// Per chain, the border blocks linked to it, with their links.
    touches: Vec<Vec<Touch>>,
    /// The Schur complement's blocks `(e, f)`, sorted: the corner's, and
    /// every pair of border blocks linked to one chain.
    schur: Vec<(usize, usize)>,
    /// Where each corner block sits in `schur`.
    corner_in_schur: Vec<usize>,
    /// Per chain with touches `t`: where `(t[k].border, t[l].border)` sits
    /// in `schur`, at `k * t.len() + l`.
    chain_schur: Vec<Vec<usize>>,
    /// Per chain: linked to the border at its last block only (an
    /// "arrow" chain, eliminated toward the border: no fill).
    arrow: Vec<bool>,
}

/// One border block linked to a chain: which, and through which links
/// (indices into the pattern's links, whose chain blocks lie in the chain).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Touch {
    pub border: usize,
    pub links: Vec<usize>,
}

impl Default for Pattern {
    /// No blocks.
    fn default() -> Pattern {
        Pattern {
            starts: vec![0],
            n_border: 0,
            links: Vec::new(),
            corner: Vec::new(),
            touches: Vec::new(),
            schur: Vec::new(),
            corner_in_schur: Vec::new(),
            chain_schur: Vec::new(),
            arrow: Vec::new(),
        }
    }
}

impl Pattern {
    /// The pattern of chains of `chain_lengths` blocks (each at least one)
    /// and `n_border` border blocks, with the chain-to-border `links`
    /// `(chain block, border block)` and the border-to-border `corner`
    /// blocks `(e, f)`; border blocks are counted from the border's first.
    pub fn new(
        chain_lengths: &[usize],
        n_border: usize,
        links: &[(usize, usize)],
        corner: &[(usize, usize)],
    ) -> Result<Pattern, PatternError> {
        if let Some(c) = chain_lengths.iter().position(|&n| n == 0) {
            return Err(PatternError(format!("chain {c} has no blocks")));
        }
        let mut starts = vec![0];
        for &n in chain_lengths {
            starts.push(starts[starts.len() - 1] + n);
        }
        let n_chain = starts[starts.len() - 1];
        let mut sorted_links = Vec::with_capacity(links.len());
        for &(i, e) in links {
            if i >= n_chain || e >= n_border {
                return Err(PatternError(format!(
                    "link between chain block {i} and border block {e}: there are \
                     {n_chain} chain blocks and {n_border} border blocks"
                )));
            }
            sorted_links.push((e, i));
        }
        sorted_links.sort_unstable();
        sorted_links.dedup();
        let mut sym_corner: Vec<(usize, usize)> = (0..n_border).map(|e| (e, e)).collect();
        for &(e, f) in corner {
            if e >= n_border || f >= n_border {
                return Err(PatternError(format!(
                    "border blocks {e} and {f}: there are {n_border}"
                )));
            }
            sym_corner.extend([(e, f), (f, e)]);
        }
        sym_corner.sort_unstable();
        sym_corner.dedup();
        let touches = touches_by_chain(&starts, &sorted_links);
        let mut schur = sym_corner.clone();
        for t in &touches {
            for a in t {
                schur.extend(t.iter().map(|b| (a.border, b.border)));
            }
        }
        schur.sort_unstable();
        schur.dedup();
        let find = |key: &(usize, usize)| schur.binary_search(key).unwrap_or(usize::MAX);
        let corner_in_schur = sym_corner.iter().map(find).collect();
        let chain_schur = touches
            .iter()
            .map(|t| {
                t.iter()
                    .flat_map(|a| t.iter().map(move |b| (a.border, b.border)))
                    .map(|key| find(&key))
                    .collect()
            })
            .collect();
        let arrow = touches
            .iter()
            .enumerate()
            .map(|(c, t)| {
                let last = starts[c + 1] - 1;
                !t.is_empty()
                    && t.iter()
                        .all(|t| t.links.iter().all(|&l| sorted_links[l].1 == last))
            })
            .collect();
        Ok(Pattern {
            arrow,
            starts,
            n_border,
            links: sorted_links,
            corner: sym_corner,
            touches,
            schur,
            corner_in_schur,
            chain_schur,
        })
    }

    /// Number of chains.
    pub fn chains(&self) -> usize {
        self.starts.len() - 1
    }

    /// The blocks of chain `c`.
    pub fn chain_range(&self, c: usize) -> Range<usize> {
        self.starts[c]..self.starts[c + 1]
    }

    /// The chain that holds chain block `i`.
    pub fn chain_of(&self, i: usize) -> usize {
        self.starts.partition_point(|&s| s <= i) - 1
    }

    /// Number of chain blocks, all chains together.
    pub fn n_chain(&self) -> usize {
        self.starts[self.starts.len() - 1]
    }

    /// Number of border blocks.
    pub fn n_border(&self) -> usize {
        self.n_border
    }

    /// Number of blocks.
    pub fn len(&self) -> usize {
        self.n_chain() + self.n_border
    }

    /// True when there is no block.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The links `(border block, chain block)`, in the order of the
    /// matrix's link blocks.
    pub fn links(&self) -> &[(usize, usize)] {
        &self.links
    }

    /// Where the link between border block `e` and chain block `i` is.
    pub fn link_index(&self, e: usize, i: usize) -> Option<usize> {
        self.links.binary_search(&(e, i)).ok()
    }

    /// The corner's blocks `(e, f)`, in the order of the matrix's corner
    /// blocks.
    pub fn corner(&self) -> &[(usize, usize)] {
        &self.corner
    }

    /// Where the corner block `(e, f)` is.
    pub fn corner_index(&self, e: usize, f: usize) -> Option<usize> {
        self.corner.binary_search(&(e, f)).ok()
    }

    /// Per chain, the border blocks linked to it.
    pub fn touches(&self, c: usize) -> &[Touch] {
        &self.touches[c]
    }

    /// Chain `c` is linked to the border at its last block only: block
    /// Thomas, eliminating toward that block, makes no fill, and the chain
    /// adds `C D'^-1 B` of its last pivot `D'` to the Schur complement.
    pub fn is_arrow(&self, c: usize) -> bool {
        self.arrow[c]
    }

    /// The Schur complement's blocks `(e, f)`, sorted.
    pub fn schur(&self) -> &[(usize, usize)] {
        &self.schur
    }

    /// Where each corner block sits among the Schur complement's.
    pub(crate) fn corner_in_schur(&self) -> &[usize] {
        &self.corner_in_schur
    }

    /// For chain `c` with touches `t`: where `(t[k].border, t[l].border)`
    /// sits among the Schur complement's blocks, at `k * t.len() + l`.
    pub(crate) fn chain_schur(&self, c: usize) -> &[usize] {
        &self.chain_schur[c]
    }
}

/// Group the sorted links `(e, i)` by the chain of `i`, then by `e`.
fn touches_by_chain(starts: &[usize], links: &[(usize, usize)]) -> Vec<Vec<Touch>> {
    let chains = starts.len() - 1;
    let mut touches: Vec<Vec<Touch>> = vec![Vec::new(); chains];
    for (k, &(e, i)) in links.iter().enumerate() {
        let c = starts.partition_point(|&s| s <= i) - 1;
        let t = &mut touches[c];
        match t.last_mut() {
            Some(last) if last.border == e => last.links.push(k),
            _ => t.push(Touch {
                border: e,
                links: vec![k],
            }),
        }
    }
    touches
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_star_couples_its_junction_to_each_chain() {
        // Three chains of 4 blocks; border 0 the junction (linked to the
        // first block of each chain), border 1 a reel on chain 1.
        let p = Pattern::new(&[4, 4, 4], 2, &[(0, 0), (4, 0), (8, 0), (5, 1)], &[]).unwrap();
        assert_eq!(p.chains(), 3);
        assert_eq!(p.chain_range(1), 4..8);
        assert_eq!(p.chain_of(7), 1);
        assert_eq!(p.chain_of(8), 2);
        assert_eq!(p.touches(1).len(), 2);
        assert_eq!(p.touches(0).len(), 1);
        // Chain 1's links are at its first and second-to-last blocks.
        assert!(!p.is_arrow(1));
        let toward = Pattern::new(&[4, 4], 1, &[(3, 0), (7, 0)], &[]).unwrap();
        assert!(toward.is_arrow(0) && toward.is_arrow(1));
        // The junction and the reel share chain 1: their Schur block is there.
        assert_eq!(p.schur(), &[(0, 0), (0, 1), (1, 0), (1, 1)]);
    }

    #[test]
    fn bad_patterns_name_the_block() {
        let e = Pattern::new(&[3, 0], 1, &[], &[]).unwrap_err();
        assert!(e.0.contains("chain 1"), "{e}");
        let e = Pattern::new(&[3], 1, &[(3, 0)], &[]).unwrap_err();
        assert!(e.0.contains("chain block 3"), "{e}");
        let e = Pattern::new(&[3], 1, &[], &[(0, 1)]).unwrap_err();
        assert!(e.0.contains("border blocks 0 and 1"), "{e}");
    }
}
