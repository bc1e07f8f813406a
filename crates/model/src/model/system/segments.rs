//! The segments: their lengths, the tension each carries, and the ends of a
//! segment over a step.

use super::*;

impl TetherSystem {
    /// Unstretched length of segment `s` at `(t, q, p)` (m). Segment 0,
    /// at the reel, never shrinks below a millionth of its length at
    /// `t_ref`, so a step that overshoots a retrieval cannot divide by zero.
    pub fn segment_length(&self, s: usize, t: f64, q: &[Vec3], p: &[Vec3]) -> f64 {
        if s == 0 {
            let l0 = self.seg_len[0];
            (l0 + self.payout(t, q, p).0).max(1e-6 * l0)
        } else {
            self.seg_len[s]
        }
    }

    /// The shortest unstretched segment at `(t, q, p)` (m).
    pub fn shortest_segment(&self, t: f64, q: &[Vec3], p: &[Vec3]) -> f64 {
        (0..self.segments())
            .map(|s| self.segment_length(s, t, q, p))
            .fold(f64::INFINITY, f64::min)
    }

    /// The force state of segment `s` at `t`: its tension law, or no force at
    /// all once the tether has broken there.
    pub fn segment_state(&self, s: usize, t: f64, q: &[Vec3], p: &[Vec3]) -> SegmentForce {
        self.segment_state_on(s, t, q, p, Branches::Own)
    }

    /// [`Self::segment_state`] with the law on `branches`.
    pub(super) fn segment_state_on(
        &self,
        s: usize,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        branches: Branches,
    ) -> SegmentForce {
        let l_dot = if s == 0 { self.payout(t, q, p).1 } else { 0.0 };
        let l = self.segment_length(s, t, q, p);
        self.segment_with(s, l, l_dot, q, p, branches).0
    }

    /// The largest segment tension at `(t, q, p)` (N), and its segment.
    pub fn largest_tension(&self, t: f64, q: &[Vec3], p: &[Vec3]) -> (f64, usize) {
        let lengths = self.lengths(t, q, p);
        let mut best = (f64::NEG_INFINITY, 0);
        for s in 0..self.segments() {
            let (l, l_dot) = lengths(s);
            let tension = self
                .segment_with(s, l, l_dot, q, p, Branches::Own)
                .0
                .tension;
            if tension > best.0 {
                best = (tension, s);
            }
        }
        best
    }

    /// The blocks segment `s` moves with at `(q, p)`, for
    /// [`Self::tension_within`]: its two nodes and, for segment 0, a
    /// tension-mode reel's payout.
    pub fn segment_ends(&self, s: usize, q: &[Vec3], p: &[Vec3]) -> SegmentEnds {
        let at = |k: usize| (q[k], p[k]);
        let reel = self.extras().reel.filter(|_| s == 0).map(at);
        SegmentEnds {
            first: at(s + 1),
            second: at(s + 2),
            reel,
        }
    }

    /// The tension (N) of segment `s` at the fraction `theta` of a step of
    /// `h` (s) from `t0` (s), between its blocks `start` and `end`
    /// ([`Self::segment_ends`]), within which the system did not change:
    /// the blocks interpolated by cubic Hermite polynomials from their
    /// positions and velocities at both ends, which is as accurate as the
    /// integration for the smooth motion of a step.
    pub fn tension_within(
        &self,
        s: usize,
        (t0, h): (f64, f64),
        start: &SegmentEnds,
        end: &SegmentEnds,
        theta: f64,
    ) -> f64 {
        if self.broken_segment == Some(s) {
            return 0.0;
        }
        let between =
            |a: &(Vec3, Vec3), b: &(Vec3, Vec3)| hermite(theta, h, (&a.0, &a.1), (&b.0, &b.1));
        let ((xi, vi), (xj, vj)) = (
            between(&start.first, &end.first),
            between(&start.second, &end.second),
        );
        let (l, l_dot) = if s == 0 {
            let payout = match (self.tension_reel, start.reel.zip(end.reel)) {
                (Some(reel), Some((a, b))) if !reel.locked => {
                    let (x, v) = between(&a, &b);
                    (x.x, v.x)
                }
                (Some(_), _) => (0.0, 0.0),
                (None, _) => {
                    let t = t0 + theta * h;
                    (self.reel_rate * (t - self.t_ref), self.reel_rate)
                }
            };
            let l0 = self.seg_len[0];
            ((l0 + payout.0).max(1e-6 * l0), payout.1)
        } else {
            (self.seg_len[s], 0.0)
        };
        self.material
            .segment(&(xj - xi), &(vj - vi), l, l_dot)
            .tension
    }

    /// The unstretched length (m) and its rate (m/s) of each segment at
    /// `(t, q, p)`, by index: segment 0 changes with the reel.
    pub(super) fn lengths(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
    ) -> impl Fn(usize) -> (f64, f64) + '_ {
        let (l0, rate) = (self.segment_length(0, t, q, p), self.payout(t, q, p).1);
        move |s| {
            if s == 0 {
                (l0, rate)
            } else {
                (self.seg_len[s], 0.0)
            }
        }
    }

    /// The tension (N) that is round-off in segment `s` of unstretched
    /// length `l` (m) at `(q, p)`: that of 64 rounding units of its nodes'
    /// positions and velocities in its strain and strain rate. Below it,
    /// the taut and slack branches are the same force.
    pub(super) fn roundoff_tension(&self, s: usize, l: f64, q: &[Vec3], p: &[Vec3]) -> f64 {
        let (i, j) = (s + 1, s + 2);
        let units = 64.0 * f64::EPSILON / l;
        let strain = units * (q[i].amax() + q[j].amax());
        let rate = units * (p[i].amax() + p[j].amax());
        self.material.ea * strain + self.material.damping * rate
    }

    /// [`Self::segment_state_on`] for a known unstretched length `l` (m)
    /// and its rate `l_dot` (m/s), and whether the branch used differs from
    /// the segment's own.
    #[inline(always)]
    pub(super) fn segment_with(
        &self,
        s: usize,
        l: f64,
        l_dot: f64,
        q: &[Vec3],
        p: &[Vec3],
        branches: Branches,
    ) -> (SegmentForce, bool) {
        let (i, j) = (s + 1, s + 2);
        let (d, d_dot) = (q[j] - q[i], p[j] - p[i]);
        let (mut seg, switched) = match branches {
            Branches::Own => (self.material.segment(&d, &d_dot, l, l_dot), false),
            Branches::Held(taut) => {
                let (seg, branch) = self.material.segment_on(&d, &d_dot, l, l_dot, taut[s]);
                let other = branch.own != taut[s]
                    && branch.tension.abs() > self.roundoff_tension(s, l, q, p);
                (seg, other)
            }
        };
        if self.broken_segment == Some(s) {
            seg.tension = 0.0;
            seg.stiffness = 0.0;
            seg.taut = false;
            return (seg, false);
        }
        (seg, switched)
    }
}

/// The cubic Hermite interpolant at the fraction `theta` of a step of `h`
/// (s) between the positions (m) and velocities (m/s) `(x0, v0)` and
/// `(x1, v1)`: position and velocity.
fn hermite(theta: f64, h: f64, (x0, v0): (&Vec3, &Vec3), (x1, v1): (&Vec3, &Vec3)) -> (Vec3, Vec3) {
    let (s, s2) = (theta, theta * theta);
    let s3 = s2 * s;
    let x = x0 * (2.0 * s3 - 3.0 * s2 + 1.0)
        + v0 * (h * (s3 - 2.0 * s2 + s))
        + x1 * (-2.0 * s3 + 3.0 * s2)
        + v1 * (h * (s3 - s2));
    let v = (x0 - x1) * ((6.0 * s2 - 6.0 * s) / h)
        + v0 * (3.0 * s2 - 4.0 * s + 1.0)
        + v1 * (3.0 * s2 - 2.0 * s);
    (x, v)
}
