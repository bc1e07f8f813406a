//! Slack switching: which segments are taut, when the next one changes
//! branch, and the tension jump a slack segment going taut predicts.

use super::*;

impl TetherSystem {
    /// The branch to hold each segment on from `(t, q, p)`, into `taut`:
    /// its own, except that a segment whose taut branch is within
    /// round-off of zero tension ([`Self::roundoff_tension`]) is held taut,
    /// for the branches are then the same force. An unstretched line in
    /// free fall is all such segments: held taut, it carries the front of a
    /// release on smooth equations instead of switching one segment after
    /// another.
    pub fn taut_segments(&self, t: f64, q: &[Vec3], p: &[Vec3], taut: &mut Vec<bool>) {
        taut.clear();
        let branches = self.taut_branches(t, q, p);
        taut.extend(branches.map(|(s, b, l)| {
            // Round-off decides only where the law's own branch is slack.
            let within = || b.tension.abs() <= self.roundoff_tension(s, l, q, p);
            b.own || (self.broken_segment != Some(s) && within())
        }));
    }

    /// Each segment's taut branch at `(t, q, p)`, with its unstretched
    /// length (m); a broken segment's is that of a collapsed one (slack).
    fn taut_branches<'a>(
        &'a self,
        t: f64,
        q: &'a [Vec3],
        p: &'a [Vec3],
    ) -> impl Iterator<Item = (usize, TautBranch, f64)> + 'a {
        let lengths = self.lengths(t, q, p);
        (0..self.segments()).map(move |s| {
            let (l, l_dot) = lengths(s);
            (s, self.taut_branch(s, (l, l_dot), q, p), l)
        })
    }

    /// Segment `s`'s taut branch at `(q, p)` for its unstretched length and
    /// rate `(l, l_dot)` (m, m/s); a broken segment's is that of a
    /// collapsed one (slack).
    pub(super) fn taut_branch(
        &self,
        s: usize,
        (l, l_dot): (f64, f64),
        q: &[Vec3],
        p: &[Vec3],
    ) -> TautBranch {
        if self.broken_segment == Some(s) {
            return TautBranch::COLLAPSED;
        }
        let (i, j) = (s + 1, s + 2);
        let (d, d_dot) = (q[j] - q[i], p[j] - p[i]);
        self.material.segment_on(&d, &d_dot, l, l_dot, true).1
    }

    /// When the first segment left its branch in `taut` over `span`: the
    /// fraction of it, in [0, 1], at which its switching function
    /// ([`TautBranch::switching`]) crossed zero, interpolated linearly; 0
    /// for a segment already off its branch at the start. `None` when every
    /// segment is on its held branch at the end, to round-off.
    pub fn first_switch(&self, span: &Span, taut: &[bool]) -> Option<f64> {
        let Span {
            t0,
            q0,
            p0,
            t1,
            q1,
            p1,
        } = *span;
        if taut.len() != self.segments() {
            return None;
        }
        let start_lengths = self.lengths(t0, q0, p0);
        self.taut_branches(t1, q1, p1)
            .filter(|&(s, b, l)| {
                b.own != taut[s] && b.tension.abs() > self.roundoff_tension(s, l, q1, p1)
            })
            .map(|(s, b, _)| {
                let g0 = self.taut_branch(s, start_lengths(s), q0, p0).switching;
                let g1 = b.switching;
                let on_held_side = (g0 > 0.0) == taut[s];
                if on_held_side && g0 != g1 {
                    (g0 / (g0 - g1)).clamp(0.0, 1.0)
                } else {
                    0.0
                }
            })
            .reduce(f64::min)
    }

    /// The first slack segment predicted to go taut with a jump of its
    /// tension within `horizon` (s) from `(t, q, p)`, from the Taylor
    /// expansion of its strain with the accelerations `a`
    /// ([`Material::predicted_jump`]), and the jump of its nodes'
    /// accelerations there (the tension `c e_dot` then, over each node's
    /// mass).
    pub fn predicted_jump(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        a: &[Vec3],
        horizon: f64,
    ) -> Option<Jump> {
        let lengths = self.lengths(t, q, p);
        let (after, s, direction, tension) = (0..self.segments())
            .filter(|&s| self.broken_segment != Some(s))
            .filter_map(|s| {
                let (l, l_dot) = lengths(s);
                let (i, j) = (s + 1, s + 2);
                let d = q[j] - q[i];
                // A taut segment cannot jump: the cheap test first.
                if !self.material.may_jump(d.norm() / l - 1.0) {
                    return None;
                }
                let strain = strain_series(d, p[j] - p[i], a[j] - a[i], l, l_dot)?;
                let roundoff = self.roundoff_tension(s, l, q, p);
                let (after, tension) = self.material.predicted_jump(strain, roundoff, horizon)?;
                Some((after, s, d.normalize(), tension))
            })
            .min_by(|x, y| x.0.total_cmp(&y.0))?;
        let m = self.masses(t, q, p);
        let (i, j) = (s + 1, s + 2);
        let pull = direction * tension;
        Some(Jump {
            after,
            change: [(i, pull / m.at(i)), (j, -pull / m.at(j))],
        })
    }
}

/// The strain of a segment with end-to-end vector `d` (m) and its first two
/// rates `d_dot`, `d_ddot` (m/s, m/s^2), unstretched length `l` (m) changing
/// at the constant rate `l_dot` (m/s), with its first two rates: `[e,
/// e_dot, e_ddot]` (1, 1/s, 1/s^2); `None` for a segment collapsed to a
/// point.
fn strain_series(d: Vec3, d_dot: Vec3, d_ddot: Vec3, l: f64, l_dot: f64) -> Option<[f64; 3]> {
    let r = d.norm();
    if r <= 1e-12 * l {
        return None;
    }
    let u = d / r;
    let r_dot = u.dot(&d_dot);
    let r_ddot = u.dot(&d_ddot) + (d_dot.norm_squared() - r_dot * r_dot) / r;
    let rate = l_dot / l;
    Some([
        r / l - 1.0,
        (r_dot - r * rate) / l,
        (r_ddot - 2.0 * r_dot * rate + 2.0 * r * rate * rate) / l,
    ])
}
