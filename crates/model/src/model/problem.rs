//! What the integrators see: the tether's equations of motion
//! ([`TetherSystem`]) together with the scales of their error norm
//! ([`ErrorScales`]), as one [`SecondOrderSystem`]. The system holds the
//! physics; how precisely it is to be integrated is the problem's.

use super::error_norm::{self, ErrorScales};
use super::system::{Evaluation, TetherSystem};
use crate::solver::{BorderedMatrix, Jump, SecondOrderSystem, Span, Vec3};
use std::cell::Cell;

/// The system to integrate, borrowed for one advance, and its error scales.
pub struct Problem<'a> {
    /// The equations (mutable between steps, for the step hooks).
    pub system: &'a mut TetherSystem,
    /// The natural scales the error norm measures against.
    pub scales: &'a ErrorScales,
    /// The largest segment tension (N) of the last evaluation of the
    /// accelerations, and its segment: after an accepted step, that of its
    /// end (the explicit method's last stage is the end state, the
    /// implicit method's last Newton iterate is within its tolerance of
    /// it), for the peak tension at no cost.
    pub last_largest: Cell<(f64, usize)>,
}

impl<'a> Problem<'a> {
    /// The problem of `system` with error scales `scales`.
    pub fn new(system: &'a mut TetherSystem, scales: &'a ErrorScales) -> Self {
        Self {
            system,
            scales,
            last_largest: Cell::new((0.0, 0)),
        }
    }

    fn note(&self, found: Evaluation) -> Evaluation {
        self.last_largest.set(found.largest);
        found
    }
}

impl SecondOrderSystem for Problem<'_> {
    type Matrix = BorderedMatrix;

    #[inline]
    fn acceleration(&self, t: f64, q: &[Vec3], p: &[Vec3], a: &mut [Vec3]) {
        self.note(self.system.acceleration(t, q, p, a));
    }

    #[inline]
    fn jacobian(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
    ) {
        self.system.jacobian(t, q, p, da_dq, da_dp)
    }

    /// Whether each segment is taut.
    #[inline]
    fn branches(&self, t: f64, q: &[Vec3], p: &[Vec3], b: &mut Vec<bool>) {
        self.system.taut_segments(t, q, p, b)
    }

    #[inline]
    fn acceleration_held(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        b: &[bool],
        a: &mut [Vec3],
    ) -> usize {
        self.note(self.system.acceleration_held(t, q, p, b, a))
            .switched
    }

    #[inline]
    fn first_switch(&self, span: &Span, b: &[bool]) -> Option<f64> {
        self.system.first_switch(span, b)
    }

    #[inline]
    fn predicted_jump(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        a: &[Vec3],
        horizon: f64,
    ) -> Option<Jump> {
        self.system.predicted_jump(t, q, p, a, horizon)
    }

    #[inline]
    fn jacobian_held(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        b: &[bool],
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
    ) {
        self.system.jacobian_held(t, q, p, b, da_dq, da_dp)
    }

    /// [`ErrorScales::weights`].
    #[inline]
    fn error_weights(&self, q: &[Vec3], p: &[Vec3], rtol: f64, w: &mut Vec<f64>) {
        self.scales.weights(self.system, q, p, rtol, w)
    }

    /// [`error_norm::weighted_norm`].
    #[inline]
    fn weighted_norm(&self, w: &[f64], eq: &[Vec3], ep: &[Vec3]) -> f64 {
        error_norm::weighted_norm(self.system, w, eq, ep)
    }
}
