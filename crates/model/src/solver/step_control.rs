//! Step-size selection: Hairer's starting-step heuristic and a PI controller
//! on the weighted error norm.

use super::{axpy_into, SecondOrderSystem, Vec3};

/// Controller memory. It is part of the simulation state (saved in FMU
/// states), so a restored run continues with exactly the same steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepControl {
    /// Next step size to try (s); `None` before the first step.
    pub next: Option<f64>,
    /// Error of the last accepted step (for the PI term); 1e-4 initially.
    pub last_error: f64,
}

impl Default for StepControl {
    fn default() -> Self {
        Self {
            next: None,
            last_error: 1e-4,
        }
    }
}

/// Safety factor on the optimal step.
const SAFETY: f64 = 0.9;
/// Largest growth of the step after an accepted step.
const MAX_GROWTH: f64 = 5.0;
/// Largest reduction after a rejected step.
const MIN_SHRINK: f64 = 0.2;
/// PI-controller weight on the previous error (Gustafsson; Hairer uses 0.04
/// for DOPRI5).
const BETA: f64 = 0.04;

impl StepControl {
    /// Step after an accepted step of size `h` with error `err` (<= 1) for a
    /// method whose error estimate is `O(h^order)`.
    pub fn accepted(&mut self, h: f64, err: f64, order: u32) -> f64 {
        let alpha = 1.0 / order as f64 - 0.75 * BETA;
        let err = err.max(1e-10);
        let fac = SAFETY * libm::pow(err, -alpha) * libm::pow(self.last_error, BETA);
        self.last_error = err.max(1e-4);
        let h_new = h * fac.clamp(MIN_SHRINK, MAX_GROWTH);
        self.next = Some(h_new);
        h_new
    }

    /// Step after a rejected step (no growth allowed).
    pub fn rejected(&mut self, h: f64, err: f64, order: u32) -> f64 {
        let fac = if err.is_finite() {
            (SAFETY * libm::pow(err, -1.0 / order as f64)).clamp(MIN_SHRINK, 0.9)
        } else {
            MIN_SHRINK
        };
        let h_new = h * fac;
        self.next = Some(h_new);
        h_new
    }

    /// Step after a Newton failure: a quarter of the tried step.
    pub fn newton_failed(&mut self, h: f64) -> f64 {
        let h_new = 0.25 * h;
        self.next = Some(h_new);
        h_new
    }
}

/// Hairer's starting step (Hairer, Norsett and Wanner, vol. I, II.4), in the
/// system's own error norm: `h0 = 0.01 |y| / |f|`, then refined from a
/// difference quotient of `f` after one explicit Euler step. `work` needs 6
/// vectors of the state's length. Bounded by `h_max` (s).
#[allow(clippy::too_many_arguments)]
pub fn starting_step<S: SecondOrderSystem>(
    sys: &S,
    t: f64,
    q: &[Vec3],
    p: &[Vec3],
    order: u32,
    rtol: f64,
    h_max: f64,
    work: &mut [Vec<Vec3>; 6],
) -> f64 {
    let n = q.len();
    for w in work.iter_mut() {
        super::fit(w, n);
    }
    let [a0, q1, p1, a1, dq, dp] = work;
    sys.acceleration(t, q, p, a0);
    let mut w = Vec::new();
    sys.error_weights(q, p, rtol, &mut w);
    let d0 = sys.weighted_norm(&w, q, p) / rtol;
    let d1 = sys.weighted_norm(&w, p, a0) / rtol;
    let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    h0 = h0.min(h_max);
    axpy_into(q1, q, h0, p);
    axpy_into(p1, p, h0, a0);
    sys.acceleration(t + h0, q1, p1, a1);
    for i in 0..n {
        dq[i] = (p1[i] - p[i]) / h0;
        dp[i] = (a1[i] - a0[i]) / h0;
    }
    let d2 = sys.weighted_norm(&w, dq, dp) / rtol;
    let h1 = if d1.max(d2) <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        libm::pow(0.01 / d1.max(d2), 1.0 / (order as f64 + 1.0))
    };
    (100.0 * h0).min(h1).min(h_max)
}
