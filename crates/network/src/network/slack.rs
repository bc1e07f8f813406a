//! Slack switching, line by line, as the Tether does it
//! (crates/model/src/model/system/slack.rs): which segments are taut, the
//! accelerations with each held on its branch, and when the first one
//! left it within a step, so that the integrator resolves the switching
//! time instead of stepping across the kink.

use super::{Network, Segment};
use tether_model::model::tether::{SegmentForce, TautBranch};
use tether_model::solver::{Span, Vec3};

impl Network {
    /// Segment `s`'s force at `(q, p)`: on its own branch (`held` None) or
    /// held on the given one (true: taut), and whether that differs from
    /// its own.
    pub(super) fn segment_held(
        &self,
        s: &Segment,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        held: Option<bool>,
    ) -> (SegmentForce, bool) {
        let Some(taut) = held else {
            return (self.segment_force_at(s, t, q, p), false);
        };
        let (xa, va) = self.end_state(s.ends[0], t, q, p);
        let (xb, vb) = self.end_state(s.ends[1], t, q, p);
        let (force, branch) = s
            .material
            .segment_on(&(xb - xa), &(vb - va), s.length, 0.0, taut);
        (force, branch.own != taut)
    }

    /// Segment `s`'s taut branch at `(q, p)`.
    fn taut_branch(&self, s: &Segment, t: f64, q: &[Vec3], p: &[Vec3]) -> TautBranch {
        let (xa, va) = self.end_state(s.ends[0], t, q, p);
        let (xb, vb) = self.end_state(s.ends[1], t, q, p);
        s.material
            .segment_on(&(xb - xa), &(vb - va), s.length, 0.0, true)
            .1
    }

    /// The tension (N) that is round-off in segment `s` at `(q, p)`: that
    /// of 64 rounding units of its ends' positions and velocities in its
    /// strain and strain rate. Below it the taut and slack branches are
    /// the same force.
    fn roundoff_tension(&self, s: &Segment, t: f64, q: &[Vec3], p: &[Vec3]) -> f64 {
        let (xa, va) = self.end_state(s.ends[0], t, q, p);
        let (xb, vb) = self.end_state(s.ends[1], t, q, p);
        let units = 64.0 * f64::EPSILON / s.length;
        let strain = units * (xa.amax() + xb.amax());
        let rate = units * (va.amax() + vb.amax());
        s.material.ea * strain + s.material.damping * rate
    }

    /// The branch to hold each segment on from `(q, p)`, into `taut`: its
    /// own, except that a segment whose taut branch is within round-off of
    /// zero tension is held taut (the branches are then the same force).
    pub fn taut_segments(&self, t: f64, q: &[Vec3], p: &[Vec3], taut: &mut Vec<bool>) {
        taut.clear();
        taut.extend(self.segments.iter().map(|s| {
            let b = self.taut_branch(s, t, q, p);
            b.own || b.tension.abs() <= self.roundoff_tension(s, t, q, p)
        }));
    }

    /// Flags of one per segment as the held branches; anything else (a
    /// flag vector of another network) as none.
    pub(super) fn held<'a>(&self, b: &'a [bool]) -> Option<&'a [bool]> {
        (b.len() == self.segments.len()).then_some(b)
    }

    /// When the first segment left its branch in `taut` over `span`, as a
    /// fraction of it in [0, 1] (its switching function's zero,
    /// interpolated linearly; 0 for one already off at the start); `None`
    /// when every segment is on its held branch at the end, to round-off.
    pub fn first_switch(&self, span: &Span, taut: &[bool]) -> Option<f64> {
        if taut.len() != self.segments.len() {
            return None;
        }
        self.segments
            .iter()
            .zip(taut)
            .filter_map(|(s, &held)| {
                let end = self.taut_branch(s, span.t1, span.q1, span.p1);
                if end.own == held
                    || end.tension.abs() <= self.roundoff_tension(s, span.t1, span.q1, span.p1)
                {
                    return None;
                }
                let g0 = self.taut_branch(s, span.t0, span.q0, span.p0).switching;
                let g1 = end.switching;
                let on_held_side = (g0 > 0.0) == held;
                Some(if on_held_side && g0 != g1 {
                    (g0 / (g0 - g1)).clamp(0.0, 1.0)
                } else {
                    0.0
                })
            })
            .reduce(f64::min)
    }
}
