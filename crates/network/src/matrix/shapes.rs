//! Shapes of networks' Newton matrices for the matrix tests and the bench
//! (benches/network_matrix.rs), included by both: the patterns a layout
//! makes (rings, lattices of junctions) and random matrices of a pattern.
//! The includer provides `Arc`, `Mat3`, `Vec3`, `NetworkMatrix` and
//! `Pattern`.

// Each includer uses a part of it.
#![allow(dead_code)]

use super::*;

/// A uniform pseudo-random number in [-1, 1) (a linear congruential
/// generator: reproducible, no dependency).
pub fn lcg(s: &mut u64) -> f64 {
    *s = s
        .wrapping_mul(6_364_136_223_846_793_005)
        .wrapping_add(1_442_695_040_888_963_407);
    ((*s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

pub fn random_block(s: &mut u64, scale: f64) -> Mat3 {
    Mat3::from_fn(|_, _| lcg(s) * scale)
}

/// Every block of `pattern` random, the diagonal blocks dominant (as in a
/// Newton matrix `I - h g J - (h g)^2 J'` of a mass-spring network).
pub fn random_matrix(pattern: Arc<Pattern>, seed: u64) -> NetworkMatrix {
    let mut s = seed;
    let mut m = NetworkMatrix::zeros(Arc::clone(&pattern));
    let n = pattern.n_chain();
    for c in 0..pattern.chains() {
        let range = pattern.chain_range(c);
        for i in range.clone() {
            *m.block_mut(i, i) = random_block(&mut s, 0.3) + Mat3::identity() * 4.0;
            if i > range.start {
                *m.block_mut(i, i - 1) = random_block(&mut s, 0.3);
                *m.block_mut(i - 1, i) = random_block(&mut s, 0.3);
            }
        }
    }
    for &(e, i) in pattern.links() {
        *m.block_mut(i, n + e) = random_block(&mut s, 0.5);
        *m.block_mut(n + e, i) = random_block(&mut s, 0.5);
    }
    for &(e, f) in pattern.corner() {
        let dominant = if e == f {
            Mat3::identity() * 6.0
        } else {
            Mat3::zeros()
        };
        *m.block_mut(n + e, n + f) = random_block(&mut s, 0.3) + dominant;
    }
    m
}

/// `lines` chains of `len` blocks, each linked at its last block to one
/// junction: arrow chains (a line from a junction to a free end, ordered
/// toward the junction).
pub fn arrow_star(lines: usize, len: usize) -> Arc<Pattern> {
    let links: Vec<(usize, usize)> = (0..lines).map(|c| (c * len + len - 1, 0)).collect();
    Arc::new(Pattern::new(&vec![len; lines], 1, &links, &[]).expect("a star"))
}

/// A ring of `n` chains of `len` blocks between `n` junctions: chain `c`
/// runs from junction `c` to junction `c + 1 (mod n)`.
pub fn ring(n: usize, len: usize) -> Arc<Pattern> {
    let links: Vec<(usize, usize)> = (0..n)
        .flat_map(|c| [(c * len, c), (c * len + len - 1, (c + 1) % n)])
        .collect();
    Arc::new(Pattern::new(&vec![len; n], n, &links, &[]).expect("a ring"))
}

/// A square lattice of `k x k` junctions joined by chains of `len` blocks
/// along rows and columns: `2 k (k - 1)` chains, `k^2` border blocks.
pub fn lattice(k: usize, len: usize) -> Arc<Pattern> {
    let mut ends = Vec::new();
    for r in 0..k {
        for c in 0..k {
            if c + 1 < k {
                ends.push((r * k + c, r * k + c + 1));
            }
            if r + 1 < k {
                ends.push((r * k + c, (r + 1) * k + c));
            }
        }
    }
    let links: Vec<(usize, usize)> = ends
        .iter()
        .enumerate()
        .flat_map(|(c, &(a, b))| [(c * len, a), (c * len + len - 1, b)])
        .collect();
    Arc::new(Pattern::new(&vec![len; ends.len()], k * k, &links, &[]).expect("a lattice"))
}
