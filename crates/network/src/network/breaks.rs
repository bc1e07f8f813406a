//! Breaks, line by line, as the Tether's (crates/model/src/model/events.rs):
//! a line breaks at its most loaded segment once that segment's tension
//! reaches its breaking tension. A step that carries a segment more than
//! 0.1 % past it is retried, shortened by regula falsi on the load, so the
//! break is found within 0.1 % of the breaking tension. A broken segment
//! carries no force from then on (its material is zeroed: no tension, no
//! stiffness, no damping), and its line breaks no more: the two pieces
//! fly free.

use super::{Network, Segment};
use tether_model::model::tether::Material;
use tether_model::solver::Vec3;
use topology::LineId;

/// The regula falsi's tolerance on the load at a break (1): a break is
/// found below `1 + OVERSHOOT` times the breaking tension.
pub const OVERSHOOT: f64 = 1e-3;

/// A line's break.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Break {
    pub line: LineId,
    /// The segment that broke, from end A.
    pub segment: usize,
    /// Time (s).
    pub t: f64,
    /// Its tension when it broke (N).
    pub tension: f64,
    /// Its breaking tension (N).
    pub breaking_tension: f64,
}

impl Segment {
    /// Break it: from now on it carries no force (no tension, stiffness or
    /// damping).
    pub(super) fn cut(&mut self) {
        self.broken = true;
        self.material = Material {
            ea: 0.0,
            damping: 0.0,
            kappa: 0.0,
        };
    }
}

impl Network {
    /// Whether some segment may still break: it has a breaking tension and
    /// its line has not broken.
    pub fn breakable(&self) -> bool {
        self.segments
            .iter()
            .any(|s| s.breaking_tension > 0.0 && !self.line_broken[s.line.index()])
    }

    /// Per line, whether it broke.
    pub fn broken_lines(&self) -> &[bool] {
        &self.line_broken
    }

    /// Per line, whether one of its segments broke (after a restore).
    pub(super) fn mark_broken_lines(&mut self) {
        self.line_broken.iter_mut().for_each(|b| *b = false);
        for s in self.segments.iter().filter(|s| s.broken) {
            self.line_broken[s.line.index()] = true;
        }
    }

    /// Each segment's load at `(t, q, p)`, its tension over its breaking
    /// tension (1), into `loads`; 0 for a segment that cannot break.
    pub fn loads(&self, t: f64, q: &[Vec3], p: &[Vec3], loads: &mut Vec<f64>) {
        loads.clear();
        loads.extend(self.segments.iter().map(|s| {
            if s.breaking_tension > 0.0 && !self.line_broken[s.line.index()] {
                self.segment_force_at(s, t, q, p).tension / s.breaking_tension
            } else {
                0.0
            }
        }));
    }

    /// The fraction (in [0.05, 0.9]) of a step to retry with when it took
    /// a segment from below its breaking tension (`before`, loads at its
    /// start) to more than [`OVERSHOOT`] past it (`after`): the smallest
    /// regula-falsi estimate among such segments. `None`: keep the step.
    pub fn break_retry(before: &[f64], after: &[f64]) -> Option<f64> {
        before
            .iter()
            .zip(after)
            .filter(|&(&b, &a)| b < 1.0 && a > 1.0 + OVERSHOOT)
            .map(|(&b, &a)| ((1.0 - b) / (a - b)).clamp(0.05, 0.9))
            .reduce(f64::min)
    }

    /// Raise each line's entry of `peaks` (N) to its largest segment
    /// tension at `(t, q, p)`.
    pub fn record_peaks(&self, t: f64, q: &[Vec3], p: &[Vec3], peaks: &mut [f64]) {
        for s in &self.segments {
            let peak = &mut peaks[s.line.index()];
            *peak = peak.max(self.segment_force_at(s, t, q, p).tension);
        }
    }

    /// At time `t` (s), break every line whose most loaded segment carries
    /// its breaking tension, by the segments' `loads` there (from
    /// [`Self::loads`]); returns the breaks.
    pub fn break_lines(&mut self, t: f64, loads: &[f64]) -> Vec<Break> {
        if !loads.iter().any(|&l| l >= 1.0) {
            return Vec::new();
        }
        // Per line: its most loaded segment (index into `segments`).
        let mut worst: Vec<Option<usize>> = vec![None; self.line_broken.len()];
        for (k, s) in self.segments.iter().enumerate() {
            let w = &mut worst[s.line.index()];
            if loads[k] >= 1.0 && w.is_none_or(|j| loads[k] > loads[j]) {
                *w = Some(k);
            }
        }
        let mut breaks = Vec::new();
        for k in worst.into_iter().flatten() {
            let s = &mut self.segments[k];
            breaks.push(Break {
                line: s.line,
                segment: s.index,
                t,
                tension: loads[k] * s.breaking_tension,
                breaking_tension: s.breaking_tension,
            });
            s.cut();
            self.line_broken[s.line.index()] = true;
        }
        breaks
    }
}
