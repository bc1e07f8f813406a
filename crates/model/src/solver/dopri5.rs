//! Dormand-Prince 5(4): explicit Runge-Kutta with an embedded order-4
//! estimate and first-same-as-last (Dormand and Prince 1980; coefficients as
//! in Hairer's DOPRI5). Its stability region bounds its step by the
//! system's fastest mode, however little that mode moves; it is here for
//! comparison and for non-stiff systems.

use nalgebra::Complex;

use super::{
    add_scaled, fit, Attempt, NewtonMatrix, OneStepMethod, SecondOrderSystem, SolverStats, Step,
    Vec3,
};

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// `b - bhat`: the error weights.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Workspace of the Dormand-Prince integrator.
#[derive(Clone, Debug, Default)]
pub struct Dopri5 {
    kq: [Vec<Vec3>; 7],
    kp: [Vec<Vec3>; 7],
    qs: Vec<Vec3>,
    ps: Vec<Vec3>,
    eq: Vec<Vec3>,
    ep: Vec<Vec3>,
    /// Error-norm weights at the start of the step.
    weights: Vec<f64>,
    /// `Some(t)` when `kp[0]` holds the acceleration at the start state of
    /// time `t` (first same as last).
    fsal_at: Option<f64>,
}

impl<M: NewtonMatrix> OneStepMethod<M> for Dopri5 {
    fn order(&self) -> u32 {
        5
    }

    fn attempt<S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        sys: &S,
        step: Step,
        q: &mut [Vec3],
        p: &mut [Vec3],
        stats: &mut SolverStats,
    ) -> Attempt {
        let Step { t, h, rtol } = step;
        let n = q.len();
        for w in self.kq.iter_mut().chain(self.kp.iter_mut()) {
            fit(w, n);
        }
        for w in [&mut self.qs, &mut self.ps, &mut self.eq, &mut self.ep] {
            fit(w, n);
        }
        if self.fsal_at != Some(t) || self.kp[0].len() != n {
            sys.acceleration(t, q, p, &mut self.kp[0]);
            stats.rhs_evaluations += 1;
        }
        self.kq[0].copy_from_slice(p);
        for i in 1..7 {
            self.qs.copy_from_slice(q);
            self.ps.copy_from_slice(p);
            for j in 0..i {
                if A[i][j] != 0.0 {
                    add_scaled(&mut self.qs, h * A[i][j], &self.kq[j]);
                    add_scaled(&mut self.ps, h * A[i][j], &self.kp[j]);
                }
            }
            self.kq[i].copy_from_slice(&self.ps);
            let (head, tail) = self.kp.split_at_mut(i);
            let _ = head;
            sys.acceleration(t + C[i] * h, &self.qs, &self.ps, &mut tail[0]);
            stats.rhs_evaluations += 1;
        }
        for k in 0..n {
            self.eq[k] = Vec3::zeros();
            self.ep[k] = Vec3::zeros();
        }
        for i in 0..7 {
            if E[i] != 0.0 {
                add_scaled(&mut self.eq, h * E[i], &self.kq[i]);
                add_scaled(&mut self.ep, h * E[i], &self.kp[i]);
            }
        }
        sys.error_weights(q, p, rtol, &mut self.weights);
        let error = sys.weighted_norm(&self.weights, &self.eq, &self.ep) / rtol;
        if !error.is_finite() || error > 1.0 {
            return Attempt::Rejected { error };
        }
        // Stage 7 is the new state (its acceleration is the next k1).
        q.copy_from_slice(&self.qs);
        p.copy_from_slice(&self.ps);
        let last = std::mem::take(&mut self.kp[6]);
        self.kp[6] = std::mem::replace(&mut self.kp[0], last);
        self.fsal_at = Some(t + h);
        Attempt::Accepted { error }
    }

    fn reset_history(&mut self) {
        self.fsal_at = None;
    }
}

/// The stability function `R(z)` of the propagated (order-5) solution:
/// one step of `y' = lambda y` from `y = 1` gives `R(h lambda)`. Computed
/// from the tableau (the seventh stage is the solution, first-same-as-last).
pub fn stability_function(z: Complex<f64>) -> Complex<f64> {
    let one = Complex::new(1.0, 0.0);
    let mut y = [one; 7];
    for i in 1..7 {
        let sum: Complex<f64> = (0..i).map(|j| y[j] * A[i][j]).sum();
        y[i] = one + z * sum;
    }
    y[6]
}

/// The largest step `h` (s) for which `h lambda` and everything between it
/// and 0 lies in the stability region (`|R| <= 1`), for an eigenvalue
/// `lambda` (1/s) of the linearised system; infinite for `lambda = 0`.
/// Along the imaginary axis this is `3.3 / |lambda|`. Found by marching
/// out in steps of 0.01 / |lambda|, then bisecting to 1e-12 relative.
pub fn stable_step(lambda: Complex<f64>) -> f64 {
    let scale = lambda.norm();
    if scale == 0.0 || !scale.is_finite() {
        return f64::INFINITY;
    }
    let unstable = |h: f64| stability_function(lambda * h).norm() > 1.0 + 1e-12;
    let dh = 0.01 / scale;
    let mut h = dh;
    while !unstable(h) {
        h += dh;
        if h > 10.0 / scale {
            return f64::INFINITY;
        }
    }
    let (mut lo, mut hi) = (h - dh, h);
    while hi - lo > 1e-12 * hi {
        let mid = 0.5 * (lo + hi);
        if unstable(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    lo
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tableau_rows_sum_to_c_and_weights_are_consistent() {
        for i in 0..7 {
            let s: f64 = A[i].iter().sum();
            assert!((s - C[i]).abs() < 1e-14, "row {i}");
        }
        let e_sum: f64 = E.iter().sum();
        assert!(e_sum.abs() < 1e-15);
        let b: f64 = A[6].iter().sum();
        assert!((b - 1.0).abs() < 1e-15);
    }
}
