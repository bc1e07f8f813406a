//! Time integrators for second-order systems `q'' = a(t, q, q')` over
//! 3-vectors, with a block-tridiagonal Jacobian. Nothing here knows about
//! tethers: the physics supplies the right-hand side, the Jacobian blocks and
//! the error norm through [`SecondOrderSystem`], and its events between
//! steps through [`StepHooks`].
//!
//! - [`driver`]: the step loop to a communication point, the method choice
//!   and the step budget;
//! - [`sdirk4`]: Hairer-Wanner SDIRK4, L-stable, order 4 with an embedded
//!   order-3 estimate, simplified Newton with a block-Thomas solve (O(N));
//! - [`dopri5`]: Dormand-Prince 5(4), explicit, for comparison and for
//!   non-stiff cases;
//! - [`step_control`]: step-size selection shared by both;
//! - [`block_tridiagonal`], [`bordered`]: the structured linear solve.

pub mod block_tridiagonal;
pub mod bordered;
pub mod dopri5;
pub mod driver;
#[cfg(test)]
mod jump_tests;
pub mod sdirk4;
pub mod step_control;

pub use block_tridiagonal::{BlockThomas, BlockTridiagonal, SingularBlock};
pub use bordered::{BorderedLu, BorderedMatrix};
pub use driver::{
    automatic_max_steps, Driver, Failure, Method, Settings, SolverParams, State, StepHooks, Verdict,
};

/// A 3-vector of the state (position in m, velocity in m/s).
pub type Vec3 = nalgebra::Vector3<f64>;
/// A 3x3 Jacobian block.
pub type Mat3 = nalgebra::Matrix3<f64>;

use std::fmt::Debug;

/// The Jacobians `da/dq`, `da/dp` a [`SecondOrderSystem`] writes, and the
/// Newton matrix `I - s1 da/dp - s2 da/dq` of an implicit stage, with its
/// factorisation: all the implicit integrator needs of the system's
/// structure. A tether's chain is a [`BorderedMatrix`]; a network's is
/// another type with its own structure (crates/network).
pub trait NewtonMatrix: Clone + Debug + Default {
    /// The factorisation.
    type Lu: Clone + Debug + Default;

    /// `out = self * x`.
    fn mul_vec(&self, x: &[Vec3], out: &mut [Vec3]);

    /// `self = I - s1 * a1 - s2 * a2`.
    fn set_identity_minus(&mut self, s1: f64, a1: &Self, s2: f64, a2: &Self);

    /// Factor `self` into `lu`, reusing its storage; fails when the matrix
    /// is singular or not finite.
    fn factor_into(&self, lu: &mut Self::Lu) -> Result<(), SingularBlock>;

    /// Solve in place with a factorisation: `rhs <- M^{-1} rhs`.
    fn solve_with(lu: &Self::Lu, rhs: &mut [Vec3]);

    /// The matrix's size in a saved state: chain blocks and border blocks.
    fn flat_shape(&self) -> (usize, usize);

    /// Every entry, for a saved state.
    fn to_flat(&self) -> Vec<f64>;

    /// Set every entry from `data`, as [`Self::to_flat`] wrote it for a
    /// matrix of `shape` ([`Self::flat_shape`]); false when `data` does not
    /// fit (it comes from a host's bytes).
    fn load_flat(&mut self, shape: (usize, usize), data: &[f64]) -> bool;
}

/// A second-order ODE `q'' = a(t, q, q')` whose unknowns are 3-vectors
/// ("blocks"), with a structured Jacobian ([`NewtonMatrix`]): for a
/// tether, a chain of blocks coupled only to their neighbours, then a few
/// extra blocks coupled to anything, so that `da/dq` and `da/dp` are block
/// tridiagonal with a dense border.
pub trait SecondOrderSystem {
    /// The structure of its Jacobians.
    type Matrix: NewtonMatrix;

    /// Accelerations `a(t, q, p)` (m/s^2) into `a`.
    fn acceleration(&self, t: f64, q: &[Vec3], p: &[Vec3], a: &mut [Vec3]);

    /// `da/dq` (1/s^2) and `da/dp` (1/s) at `(t, q, p)`, each resized by the
    /// system to its structure (for a tether's chain
    /// [`BorderedMatrix::resize_zeroed`]).
    /// Approximations are allowed (the Newton iteration is a simplified
    /// one), but the closer the better.
    fn jacobian(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        da_dq: &mut Self::Matrix,
        da_dp: &mut Self::Matrix,
    );

    /// Piecewise-smooth systems (a tether's slack kink) have elements that
    /// switch between smooth branches. Which branch each is on at
    /// `(t, q, p)`, into `b`: empty, the default, for a smooth system.
    fn branches(&self, _t: f64, _q: &[Vec3], _p: &[Vec3], b: &mut Vec<bool>) {
        b.clear();
    }

    /// `a(t, q, p)` with every element held on its branch in `b` (as
    /// [`Self::branches`] gave them, each branch extended smoothly past its
    /// switching surface), into `a`. Returns how many elements are on
    /// another branch at `(t, q, p)`: where none is, this is
    /// [`Self::acceleration`] to the bit. The default, for a smooth system,
    /// is [`Self::acceleration`].
    fn acceleration_held(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        _b: &[bool],
        a: &mut [Vec3],
    ) -> usize {
        self.acceleration(t, q, p, a);
        0
    }

    /// When the first element left its branch in `b` over `span`, as a
    /// fraction of it in [0, 1] (0: off it at the start already); `None`
    /// when none did. The default, for a smooth system, is `None`.
    fn first_switch(&self, _span: &Span, _b: &[bool]) -> Option<f64> {
        None
    }

    /// The first switch predicted within `horizon` (s) from `(t, q, p)`,
    /// given the accelerations `a` there, where the accelerations jump
    /// ([`Jump`]); `None`, the default, for a smooth system or where none
    /// is predicted. A hint: a step that ends just past a jump is not
    /// refused for it. Asked only while some element is held on its
    /// `false` branch ([`Self::branches`]; a tether's slack one), the only
    /// ones whose jumps it predicts.
    fn predicted_jump(
        &self,
        _t: f64,
        _q: &[Vec3],
        _p: &[Vec3],
        _a: &[Vec3],
        _horizon: f64,
    ) -> Option<Jump> {
        None
    }

    /// The Jacobian of [`Self::acceleration_held`], as [`Self::jacobian`].
    fn jacobian_held(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        _b: &[bool],
        da_dq: &mut Self::Matrix,
        da_dp: &mut Self::Matrix,
    ) {
        self.jacobian(t, q, p, da_dq, da_dp)
    }

    /// The weights of the error norm at the state `(q, p)` for relative
    /// tolerance `rtol` (1), into `w`, for [`Self::weighted_norm`]: the part
    /// of the norm that depends on the state only, computed once per step
    /// (and per Newton iteration reused). `rtol` lets a system floor its
    /// scales at what round-off can resolve at that tolerance.
    fn error_weights(&self, q: &[Vec3], p: &[Vec3], rtol: f64, w: &mut Vec<f64>);

    /// Weighted RMS size of a perturbation `(eq, ep)` of the state whose
    /// weights are `w`, relative to the system's natural scales
    /// (dimensionless). The solver accepts a step when this norm of the
    /// local error is below the relative tolerance.
    fn weighted_norm(&self, w: &[f64], eq: &[Vec3], ep: &[Vec3]) -> f64;
}

/// Part of a step: the state `(q0, p0)` at its start `t0` (s) and `(q1,
/// p1)` at `t1` (s), a stage within it.
#[derive(Clone, Copy, Debug)]
pub struct Span<'a> {
    pub t0: f64,
    pub q0: &'a [Vec3],
    pub p0: &'a [Vec3],
    pub t1: f64,
    pub q1: &'a [Vec3],
    pub p1: &'a [Vec3],
}

/// A predicted jump of the accelerations ([`SecondOrderSystem::predicted_jump`]):
/// an element between two blocks switches branch `after` (s) from the
/// step's start, and the accelerations of its two blocks change by the
/// given amounts (m/s^2) there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jump {
    pub after: f64,
    pub change: [(usize, Vec3); 2],
}

/// Counters of one integration, cumulative.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SolverStats {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected steps (error too large or Newton failure).
    pub rejected: u64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
    /// Jacobian evaluations (implicit method only).
    pub jacobians: u64,
    /// Newton iterations (implicit method only).
    pub newton_iterations: u64,
    /// Newton failures that forced a smaller step.
    pub newton_failures: u64,
    /// Step attempts refused because an element of a piecewise-smooth
    /// system switched branch inside them and holding it on its old branch
    /// cost more than the tolerance (implicit method only).
    pub switch_rejections: u64,
}

impl SolverStats {
    /// The counters in the order FMU states save them.
    pub fn counters(&self) -> [u64; 7] {
        [
            self.steps,
            self.rejected,
            self.rhs_evaluations,
            self.jacobians,
            self.newton_iterations,
            self.newton_failures,
            self.switch_rejections,
        ]
    }

    /// The counters of [`Self::counters`]' order.
    pub fn from_counters(c: [u64; 7]) -> SolverStats {
        let [steps, rejected, rhs_evaluations, jacobians, newton_iterations, newton_failures, switch_rejections] =
            c;
        SolverStats {
            steps,
            rejected,
            rhs_evaluations,
            jacobians,
            newton_iterations,
            newton_failures,
            switch_rejections,
        }
    }

    /// Difference `self - earlier`, for per-communication-step reports.
    pub fn since(&self, earlier: &SolverStats) -> SolverStats {
        SolverStats {
            steps: self.steps - earlier.steps,
            rejected: self.rejected - earlier.rejected,
            rhs_evaluations: self.rhs_evaluations - earlier.rhs_evaluations,
            jacobians: self.jacobians - earlier.jacobians,
            newton_iterations: self.newton_iterations - earlier.newton_iterations,
            newton_failures: self.newton_failures - earlier.newton_failures,
            switch_rejections: self.switch_rejections - earlier.switch_rejections,
        }
    }
}

/// The outcome of one step attempt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Attempt {
    /// The step was taken; `q`, `p` now hold the state at `t + h`.
    Accepted {
        /// Error estimate relative to the tolerance (<= 1).
        error: f64,
    },
    /// The error estimate was too large; the state is unchanged.
    Rejected {
        /// Error estimate relative to the tolerance (> 1).
        error: f64,
    },
    /// The Newton iteration did not converge or the Newton matrix was
    /// singular; the state is unchanged. Retry with a smaller step.
    NewtonFailed,
    /// An element of a piecewise-smooth system switched branch inside the
    /// step, and holding it on the old one cost more than the tolerance;
    /// the state is unchanged. Retry with step `h` (s), which ends just
    /// past the estimated switching time.
    Switched { h: f64 },
    /// Nothing was computed but the Newton matrix: the system predicts a
    /// jump inside the step that would cost more than the tolerance
    /// (checked as a refused switch is). Retry at once with step `h` (s),
    /// which ends just past it.
    Shortened { h: f64 },
}

/// One step to try: from time `t` (s) over `h` (s) at relative tolerance
/// `rtol`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    pub t: f64,
    pub h: f64,
    pub rtol: f64,
}

/// A one-step method with an embedded error estimate, for systems whose
/// Jacobians are `M`s.
pub trait OneStepMethod<M: NewtonMatrix = BorderedMatrix> {
    /// Order of the propagated solution; the error estimate is of order
    /// `order() - 1`, so the step-size exponent is `1 / order()`.
    fn order(&self) -> u32;

    /// Try `step` from the state `(q, p)`. On acceptance `q` and `p` are
    /// overwritten.
    fn attempt<S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        sys: &S,
        step: Step,
        q: &mut [Vec3],
        p: &mut [Vec3],
        stats: &mut SolverStats,
    ) -> Attempt;

    /// Forget anything carried from the previous step (FSAL values).
    fn reset_history(&mut self);
}

/// `out[i] = x[i] + s * y[i]`.
pub(crate) fn axpy_into(out: &mut [Vec3], x: &[Vec3], s: f64, y: &[Vec3]) {
    for ((o, xi), yi) in out.iter_mut().zip(x).zip(y) {
        *o = xi + yi * s;
    }
}

/// `out[i] += s * y[i]`.
pub(crate) fn add_scaled(out: &mut [Vec3], s: f64, y: &[Vec3]) {
    for (o, yi) in out.iter_mut().zip(y) {
        *o += yi * s;
    }
}

/// Resize a work vector to `n` blocks, zero-filled.
pub(crate) fn fit(v: &mut Vec<Vec3>, n: usize) {
    v.resize(n, Vec3::zeros());
}

/// Test support shared by the solver's unit tests.
#[cfg(test)]
pub(crate) mod test_support {
    use super::{SecondOrderSystem, StepHooks, Vec3, Verdict};

    /// The hooks of a system with no events between steps: no step limit,
    /// nothing watched, every step kept.
    pub struct NoEvents<S>(pub S);

    impl<S: SecondOrderSystem> StepHooks for NoEvents<S> {
        type System = S;
        fn system(&self) -> &S {
            &self.0
        }
        fn begin_step(&mut self, _t: f64, _q: &[Vec3], _p: &mut [Vec3]) -> bool {
            false
        }
        fn step_limit(&self, _t: f64, _q: &[Vec3], _p: &[Vec3]) -> f64 {
            f64::INFINITY
        }
        fn watch_attempt(&mut self, _t: f64, _q: &[Vec3], _p: &[Vec3]) -> bool {
            false
        }
        fn check_accepted(&mut self, _t: f64, _h: f64, _q: &[Vec3], _p: &[Vec3]) -> Verdict {
            Verdict::Keep
        }
        fn after_accepted(
            &mut self,
            _t: f64,
            _h: f64,
            _q: &mut Vec<Vec3>,
            _p: &mut Vec<Vec3>,
        ) -> bool {
            false
        }
    }

    /// A reproducible pseudo-random number in [-1, 1) (a 64-bit LCG).
    pub fn lcg(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}
