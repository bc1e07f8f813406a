//! SDIRK4: the L-stable, stiffly accurate singly diagonally implicit
//! Runge-Kutta method of order 4 with an embedded order-3 solution
//! (Hairer and Wanner, Solving ODEs II, section IV.6, table 6.5; gamma = 1/4).
//!
//! For the second-order system `q'' = a(t, q, p)` a stage with unknown
//! position `X` and velocity `V = (X - xt) / (h g)` satisfies
//!
//! ```text
//! X - xt - h g vt - (h g)^2 a(t_i, X, V) = 0
//! ```
//!
//! with `xt`, `vt` the explicit parts of the stage. The Newton matrix is
//! `I - h g da/dp - (h g)^2 da/dq`, block tridiagonal with 3x3 blocks, factored
//! once per step attempt (block Thomas, O(N)) and shared by all five stages
//! since the diagonal coefficient is the same.
//!
//! The local error estimate `h sum (b_i - bhat_i) k_i` is filtered through
//! `(I - h g J)^{-1}` (Shampine's device) so that stiff, fast-decaying
//! components do not force tiny steps.
//!
//! Switching. A piecewise-smooth system (a tether's segments going slack
//! and taut) has elements that switch between smooth branches
//! ([`SecondOrderSystem::branches`]). Within an attempt every element is
//! held on the branch it had where the Jacobian was taken, at the start of a
//! step, so that the stage equations are smooth, the Jacobian is that of
//! the equations solved, and Newton converges as it does without switches.
//! Where a stage finds an element on another branch, holding it there
//! changed the acceleration by `da` since the switching time `t_s`, which
//! the system interpolates ([`SecondOrderSystem::first_switch`]): a local
//! error of `da (t_i - t_s)^2 / 2` in position and `da (t_i - t_s)` in
//! velocity at the stage time `t_i`, filtered and measured like the
//! embedded estimate. An attempt whose switching error exceeds the
//! tolerance is refused and retried with a step that ends just past `t_s`
//! ([`Attempt::Switched`]); the next step starts on the new branches with
//! a new Jacobian. Before its stages, an attempt also asks the system for
//! a jump it predicts inside the step ([`SecondOrderSystem::predicted_jump`]);
//! where holding the branches past it would cost more than the tolerance,
//! by the same measure, the attempt is shortened to end just past it
//! ([`Attempt::Shortened`]) instead of being refused and located. Where
//! nothing switches, this is the plain method to the bit.
//!
//! Reuse. Until `reset_history` (which the caller issues whenever it changes
//! the system under the integrator), the Jacobian is kept while Newton
//! converges fast, for at most `MAX_AGE` attempts (refactored only when the
//! step size changes), and the last
//! stage's acceleration, which is that of the new state, predicts the next
//! step's first stage. [`Sdirk4::carried`] and [`Sdirk4::restore_carried`]
//! put both in a saved state, so that a restored run repeats the original
//! bit for bit.

use super::{
    add_scaled, fit, Attempt, BorderedMatrix, Jump, NewtonMatrix, OneStepMethod, SecondOrderSystem,
    SolverStats, Span, Step, Vec3,
};

/// Diagonal coefficient.
const GAMMA: f64 = 0.25;
/// Stage times.
const C: [f64; 5] = [0.25, 0.75, 11.0 / 20.0, 0.5, 1.0];
/// Strictly lower part of the Butcher matrix, row by row.
const A: [[f64; 4]; 5] = [
    [0.0, 0.0, 0.0, 0.0],
    [0.5, 0.0, 0.0, 0.0],
    [17.0 / 50.0, -1.0 / 25.0, 0.0, 0.0],
    [371.0 / 1360.0, -137.0 / 2720.0, 15.0 / 544.0, 0.0],
    [25.0 / 24.0, -49.0 / 48.0, 125.0 / 16.0, -85.0 / 12.0],
];
/// Order-4 weights (equal to the last row: stiffly accurate).
const B: [f64; 5] = [25.0 / 24.0, -49.0 / 48.0, 125.0 / 16.0, -85.0 / 12.0, 0.25];
/// Embedded order-3 weights.
const B_HAT: [f64; 5] = [59.0 / 48.0, -17.0 / 96.0, 225.0 / 32.0, -85.0 / 12.0, 0.0];

/// How far past a predicted jump a shortened step ends at most, as a
/// fraction of the time to the jump ([`Attempt::Shortened`]): margin for
/// the prediction's own error (a Taylor polynomial, good to a few per cent
/// over the step in the tether's snap case; there 1.05 took 40 000
/// attempts for 5 s, 1.01 37 200 and 1.002 37 800).
const PAST_JUMP: f64 = 0.01;

/// Newton stops when the predicted remaining error is below this fraction
/// of the tolerance.
const NEWTON_KAPPA: f64 = 1e-3;
/// Newton iterations per stage before giving up.
const NEWTON_MAX_ITER: usize = 8;

/// Workspace and settings of the SDIRK4 integrator, for systems whose
/// Jacobians are `M`s.
#[derive(Clone, Debug, Default)]
pub struct Sdirk4<M: NewtonMatrix = BorderedMatrix> {
    da_dq: M,
    da_dp: M,
    newton: M,
    lu: M::Lu,
    xt: Vec<Vec3>,
    vt: Vec<Vec3>,
    /// Stage position increment `X - xt` (m): the Newton unknown. Solving for
    /// the increment rather than the position keeps `V = z / (h g)` free of
    /// the round-off of positions much larger than their change over a
    /// step, which would otherwise dominate the error estimate at small
    /// steps and tight tolerances.
    z: Vec<Vec3>,
    x: Vec<Vec3>,
    v: Vec<Vec3>,
    acc: Vec<Vec3>,
    dx: Vec<Vec3>,
    dv: Vec<Vec3>,
    stage_v: [Vec<Vec3>; 5],
    stage_a: [Vec<Vec3>; 5],
    eq: Vec<Vec3>,
    ep: Vec<Vec3>,
    tmp: Vec<Vec3>,
    /// `da/dp e_q`, scratch of the filtered error norm.
    jp_e: Vec<Vec3>,
    /// Error-norm weights at the start of the step.
    weights: Vec<f64>,
    /// The acceleration of a stage on the elements' own branches, where
    /// they differ from the held ones.
    a_own: Vec<Vec3>,
    /// Elements on another branch than the held one at the last evaluation.
    switched: usize,
    /// What may be carried to the next attempt (module docs, "Reuse").
    carry: Carry,
}

/// State carried between attempts until [`OneStepMethod::reset_history`]:
/// the Jacobian while Newton converges fast, and the acceleration at the end
/// of an accepted step (stiffly accurate: the last stage), as the next
/// step's first predictor.
#[derive(Clone, Debug, Default)]
struct Carry {
    /// `da_dq`, `da_dp` may be used for the next attempt (of `blocks`
    /// blocks).
    jacobian: bool,
    blocks: usize,
    /// Step size of the current factorisation (s).
    factored_h: f64,
    /// Attempts since the Jacobian was evaluated.
    age: usize,
    /// Largest Newton contraction of the attempt in progress (reset at the
    /// start of each).
    theta_max: f64,
    /// `tmp` holds the acceleration at the start of the next step.
    start_acceleration: bool,
    /// The branches the Jacobian was taken on, which every stage holds
    /// (module docs, "Switching"); empty for a smooth system.
    branches: Vec<bool>,
}

/// The Jacobian is kept for the next attempt when every stage's Newton
/// iteration contracted at least this fast (Hairer and Wanner's RADAU5 uses
/// 1e-3 with its more expensive factorisation).
const THETA_REUSE: f64 = 0.02;

/// A kept Jacobian is re-evaluated after this many attempts even while
/// Newton converges (as CVODE does every 50 steps): fast contraction says
/// the Jacobian is good enough for Newton, not for the error estimate's
/// filter `(I - h g J)^-1`, and a Jacobian kept for hundreds of steps lets
/// the error estimate, hence conserved quantities, drift. Every 10 steps
/// is as accurate as a fresh Jacobian each step at a fraction of its cost.
const MAX_AGE: usize = 10;

impl<M: NewtonMatrix> Sdirk4<M> {
    fn fit_all(&mut self, n: usize) {
        for w in [
            &mut self.xt,
            &mut self.vt,
            &mut self.z,
            &mut self.x,
            &mut self.v,
            &mut self.acc,
            &mut self.dx,
            &mut self.dv,
            &mut self.eq,
            &mut self.ep,
            &mut self.tmp,
            &mut self.jp_e,
            &mut self.a_own,
        ] {
            fit(w, n);
        }
        for w in self.stage_v.iter_mut().chain(self.stage_a.iter_mut()) {
            fit(w, n);
        }
    }

    /// The Newton matrix for step `h` from the current Jacobian, factored.
    fn refactor(&mut self, h: f64) -> bool {
        let hg = h * GAMMA;
        self.newton
            .set_identity_minus(hg, &self.da_dp, hg * hg, &self.da_dq);
        self.carry.factored_h = h;
        self.newton.factor_into(&mut self.lu).is_ok()
    }

    /// Jacobian at `(t, q, p)` and the Newton matrix for step `h`. At the
    /// start of a step (`new_branches`) the held branches become those of
    /// `(t, q, p)`; within one (at a Newton iterate) they stay.
    #[allow(clippy::too_many_arguments)]
    fn factor_at<S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        sys: &S,
        t: f64,
        h: f64,
        q: &[Vec3],
        p: &[Vec3],
        new_branches: bool,
        stats: &mut SolverStats,
    ) -> bool {
        if new_branches {
            sys.branches(t, q, p, &mut self.carry.branches);
        }
        let b = &self.carry.branches;
        sys.jacobian_held(t, q, p, b, &mut self.da_dq, &mut self.da_dp);
        stats.jacobians += 1;
        self.carry.age = 0;
        self.carry.blocks = q.len();
        self.refactor(h)
    }

    /// Solve stage `i` by simplified Newton; on success `x`, `v` hold the
    /// stage position and velocity and `acc` its acceleration.
    fn solve_stage<S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        sys: &S,
        t_stage: f64,
        h: f64,
        n: usize,
        rtol: f64,
        stats: &mut SolverStats,
    ) -> bool {
        let hg = h * GAMMA;
        let mut refreshed = false;
        loop {
            if self.newton(sys, t_stage, hg, n, rtol, stats) {
                return true;
            }
            // Not converging: once per stage, take the Jacobian at the
            // current iterate (the iterate may have crossed a kink of the
            // right-hand side), then give up and let the caller shrink the
            // step.
            self.carry.theta_max = f64::INFINITY;
            if refreshed {
                return false;
            }
            refreshed = true;
            let (x, v) = (std::mem::take(&mut self.x), std::mem::take(&mut self.v));
            let ok = self.factor_at(sys, t_stage, h, &x, &v, false, stats);
            self.x = x;
            self.v = v;
            if !ok {
                return false;
            }
            // Restart from the explicit predictor.
            for k in 0..n {
                self.z[k] = self.vt[k] * hg;
            }
        }
    }

    /// Simplified Newton iterations on the stage at `t_stage` (s), with
    /// `hg = h gamma` (s), from the increment in `z`. True when they
    /// converged (the stage is then finished); false when they diverge,
    /// stall or go non-finite.
    #[allow(clippy::too_many_arguments)]
    fn newton<S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        sys: &S,
        t_stage: f64,
        hg: f64,
        n: usize,
        rtol: f64,
        stats: &mut SolverStats,
    ) -> bool {
        let hg2 = hg * hg;
        let mut eta_prev = f64::INFINITY;
        for iter in 0..NEWTON_MAX_ITER {
            // Iterators rather than indices: no bounds checks in the
            // loops every Newton iteration runs.
            let (x, v) = (&mut self.x[..n], &mut self.v[..n]);
            for (((x, v), xt), z) in x.iter_mut().zip(v.iter_mut()).zip(&self.xt).zip(&self.z) {
                *x = xt + z;
                *v = z / hg;
            }
            let b = &self.carry.branches;
            self.switched = sys.acceleration_held(t_stage, &self.x, &self.v, b, &mut self.acc);
            stats.rhs_evaluations += 1;
            stats.newton_iterations += 1;
            let mut finite = true;
            for (((d, vt), a), z) in self.dx[..n]
                .iter_mut()
                .zip(&self.vt)
                .zip(&self.acc)
                .zip(&self.z)
            {
                *d = vt * hg + a * hg2 - z;
                finite &= d.iter().all(|c| c.is_finite());
            }
            if !finite {
                return false;
            }
            M::solve_with(&self.lu, &mut self.dx);
            for ((z, dv), d) in self.z[..n].iter_mut().zip(self.dv.iter_mut()).zip(&self.dx) {
                *z += d;
                *dv = d / hg;
            }
            let eta = sys.weighted_norm(&self.weights, &self.dx, &self.dv) / rtol;
            if !eta.is_finite() {
                return false;
            }
            if eta < 1e-3 * NEWTON_KAPPA {
                return self.finish_stage(hg, n);
            }
            if iter > 0 {
                let theta = eta / eta_prev;
                self.carry.theta_max = self.carry.theta_max.max(theta);
                if theta >= 0.9 {
                    return false;
                }
                if theta / (1.0 - theta) * eta < NEWTON_KAPPA {
                    return self.finish_stage(hg, n);
                }
            }
            eta_prev = eta;
        }
        false
    }

    /// The embedded error estimate of the stages just solved, for a step of
    /// `h` (s) over `n` blocks, relative to `rtol`: `e = h sum (b - bhat) k`,
    /// filtered by `(I - h g J)^-1`.
    fn error_estimate<S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        sys: &S,
        h: f64,
        n: usize,
        rtol: f64,
    ) -> f64 {
        for k in 0..n {
            self.eq[k] = Vec3::zeros();
            self.ep[k] = Vec3::zeros();
        }
        for i in 0..5 {
            let w = h * (B[i] - B_HAT[i]);
            add_scaled(&mut self.eq, w, &self.stage_v[i]);
            add_scaled(&mut self.ep, w, &self.stage_a[i]);
        }
        self.filtered_norm(sys, h, n, rtol)
    }

    /// The error `(eq, ep)` of a step of `h` (s) over `n` blocks, filtered
    /// by `(I - h g J)^-1`, relative to `rtol`. Uses `jp_e`, `dx`, `dv`.
    fn filtered_norm<S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        sys: &S,
        h: f64,
        n: usize,
        rtol: f64,
    ) -> f64 {
        let hg = h * GAMMA;
        // z_q = N^-1 (e_q + h g (e_p - Jp e_q)), z_p = (z_q - e_q) / (h g).
        self.da_dp.mul_vec(&self.eq, &mut self.jp_e);
        for k in 0..n {
            self.dx[k] = self.eq[k] + (self.ep[k] - self.jp_e[k]) * hg;
        }
        M::solve_with(&self.lu, &mut self.dx);
        for k in 0..n {
            self.dv[k] = (self.dx[k] - self.eq[k]) / hg;
        }
        sys.weighted_norm(&self.weights, &self.dx, &self.dv) / rtol
    }

    /// What holding the branches cost at stage `i` of the attempt `step`
    /// from `(q, p)`, just solved (module docs, "Switching"), when some
    /// element was found on another branch than the held one: the
    /// switching error relative to the tolerance, and the step that would
    /// end just past the switch with about half the tolerance. The element
    /// switched at the interpolated time `t_s`; since then holding it
    /// changed the acceleration by `da` (from the stage's acceleration on
    /// its own branches, left in `a_own`), which is a local error of
    /// `da (t_i - t_s)^2 / 2` in position and `da (t_i - t_s)` in velocity.
    #[allow(clippy::too_many_arguments)]
    fn switch_cost<S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        sys: &S,
        step: Step,
        i: usize,
        q: &[Vec3],
        p: &[Vec3],
        n: usize,
        stats: &mut SolverStats,
    ) -> (f64, f64) {
        let Step { t, h, rtol } = step;
        let t_stage = t + C[i] * h;
        sys.acceleration(t_stage, &self.x, &self.v, &mut self.a_own);
        stats.rhs_evaluations += 1;
        let b = &self.carry.branches;
        let span = Span {
            t0: t,
            q0: q,
            p0: p,
            t1: t_stage,
            q1: &self.x,
            p1: &self.v,
        };
        let fraction = sys.first_switch(&span, b).unwrap_or(1.0);
        let since = C[i] * h * (1.0 - fraction);
        for k in 0..n {
            let da = self.a_own[k] - self.acc[k];
            self.eq[k] = da * (0.5 * since * since);
            self.ep[k] = da * since;
        }
        let error = self.filtered_norm(sys, h, n, rtol);
        // The error grows as (t_i - t_s)^2 past a jump of the acceleration.
        let retry = C[i] * h * fraction + since * 0.7 / error.sqrt();
        (error, retry.clamp(1e-4 * h, 0.9 * h))
    }

    /// The step that ends just past a jump that the system predicts inside
    /// `step` from `(q, p)` (with the start's acceleration in `tmp`), where
    /// holding the branches past it to the step's end would cost more than
    /// the tolerance: the test of a refused switch ([`Self::switch_cost`]),
    /// with the Newton matrix of this step. `None` otherwise, and for a
    /// step that already ends just past its jump. The step ends past the
    /// jump by [`PAST_JUMP`] of its time, or by less where that overshoot
    /// would cost more than half the tolerance (the cost grows at least as
    /// fast as the overshoot).
    fn shortened<S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        sys: &S,
        step: Step,
        q: &[Vec3],
        p: &[Vec3],
        n: usize,
    ) -> Option<f64> {
        let Step { t, h, rtol } = step;
        // Only an element held on its slack branch can jump taut (the
        // others' switches are the attempt's own to find); a smooth system,
        // and a taut tether, pay nothing here.
        if self.carry.branches.iter().all(|&taut| taut) {
            return None;
        }
        let jump = sys.predicted_jump(t, q, p, &self.tmp, h / (1.0 + PAST_JUMP))?;
        let after = jump.after;
        if after <= 1e-6 * h || after * (1.0 + PAST_JUMP) >= h * (1.0 - 1e-6) {
            return None;
        }
        if self.held_past(sys, &jump, h - after, h, n, rtol) <= 1.0 {
            return None;
        }
        let past = PAST_JUMP * after;
        let cost = self.held_past(sys, &jump, past, h, n, rtol);
        Some(after + if cost > 0.5 { past * 0.5 / cost } else { past })
    }

    /// The cost, relative to the tolerance, of holding the branches for
    /// `since` (s) past `jump` in a step of `h` (s) over `n` blocks: the
    /// local error `da since^2 / 2` in position and `da since` in
    /// velocity, filtered and measured like the embedded estimate.
    fn held_past<S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        sys: &S,
        jump: &Jump,
        since: f64,
        h: f64,
        n: usize,
        rtol: f64,
    ) -> f64 {
        self.eq.iter_mut().for_each(|e| *e = Vec3::zeros());
        self.ep.iter_mut().for_each(|e| *e = Vec3::zeros());
        for &(k, da) in jump.change.iter().filter(|&&(k, _)| k < n) {
            self.eq[k] += da * (0.5 * since * since);
            self.ep[k] += da * since;
        }
        self.filtered_norm(sys, h, n, rtol)
    }

    /// Solve the five stages of `step` from `(q, p)` (over `n` blocks),
    /// with the start's acceleration in `tmp`. Returns the largest
    /// switching error of the stages and the step to retry with when it
    /// exceeds the tolerance; `None` when a stage's Newton iteration
    /// failed.
    fn stages<S: SecondOrderSystem<Matrix = M>>(
        &mut self,
        sys: &S,
        step: Step,
        q: &[Vec3],
        p: &[Vec3],
        n: usize,
        stats: &mut SolverStats,
    ) -> Option<(f64, f64)> {
        let Step { t, h, rtol } = step;
        let hg = h * GAMMA;
        let (mut switching, mut retry) = (0.0f64, h);
        for i in 0..5 {
            self.xt.copy_from_slice(q);
            self.vt.copy_from_slice(p);
            for j in 0..i {
                add_scaled(&mut self.xt, h * A[i][j], &self.stage_v[j]);
                add_scaled(&mut self.vt, h * A[i][j], &self.stage_a[j]);
            }
            // Predictor: the stage keeps the previous stage's acceleration.
            let a_guess: &[Vec3] = if i == 0 {
                &self.tmp
            } else {
                &self.stage_a[i - 1]
            };
            for k in 0..n {
                self.z[k] = (self.vt[k] + a_guess[k] * hg) * hg;
            }
            if !self.solve_stage(sys, t + C[i] * h, h, n, rtol, stats) {
                return None;
            }
            self.stage_v[i].copy_from_slice(&self.v);
            self.stage_a[i].copy_from_slice(&self.acc);
            if self.switched > 0 {
                let (error, h_retry) = self.switch_cost(sys, step, i, q, p, n, stats);
                switching = switching.max(error);
                if error > 1.0 {
                    retry = retry.min(h_retry);
                }
            }
        }
        Some((switching, retry))
    }

    fn finish_stage(&mut self, hg: f64, n: usize) -> bool {
        for k in 0..n {
            self.x[k] = self.xt[k] + self.z[k];
            self.v[k] = self.z[k] / hg;
            // The acceleration consistent with the converged stage equation
            // (avoids amplifying Newton residuals in stiff components).
            self.acc[k] = (self.z[k] - self.vt[k] * hg) / (hg * hg);
        }
        true
    }
}

impl<M: NewtonMatrix> Sdirk4<M> {
    /// What this integrator carries to its next step, as numbers for a
    /// saved state (empty when nothing is carried).
    pub fn carried(&self) -> Vec<f64> {
        let c = &self.carry;
        if !c.jacobian && !c.start_acceleration {
            return Vec::new();
        }
        let branches = if c.jacobian { c.branches.len() } else { 0 };
        let mut v = vec![
            f64::from(u8::from(c.jacobian)),
            f64::from(u8::from(c.start_acceleration)),
            c.blocks as f64,
            c.factored_h,
            c.age as f64,
            self.da_dq.flat_shape().0 as f64,
            self.da_dq.flat_shape().1 as f64,
            branches as f64,
        ];
        if c.start_acceleration {
            v.extend(self.tmp.iter().flat_map(|x| x.iter().copied()));
        }
        if c.jacobian {
            v.extend(c.branches.iter().map(|&b| f64::from(u8::from(b))));
            v.extend(self.da_dq.to_flat());
            v.extend(self.da_dp.to_flat());
        }
        v
    }

    /// Restore what [`Self::carried`] wrote, for a state of `blocks` blocks.
    /// Anything inconsistent is an error (the bytes come from the host).
    /// Give the Jacobians `template`'s structure (before
    /// [`Self::restore_carried`] of a matrix whose structure is not
    /// saved).
    pub fn shape_jacobians(&mut self, template: &M) {
        self.da_dq = template.clone();
        self.da_dp = template.clone();
    }

    pub fn restore_carried(&mut self, data: &[f64], blocks: usize) -> Result<(), String> {
        self.carry = Carry::default();
        if data.is_empty() {
            return Ok(());
        }
        let bad = || "saved integrator state is inconsistent".to_string();
        if data.len() < 8 || !data.iter().all(|x| x.is_finite()) {
            return Err(bad());
        }
        let (jacobian, start) = (data[0] == 1.0, data[1] == 1.0);
        let age = data[4] as usize;
        let (n_chain, n_extra) = (data[5] as usize, data[6] as usize);
        let n_branches = data[7] as usize;
        // Checked: the counts come from the host's bytes, and `as usize`
        // saturates (found by fuzzing: 1e300 + 1 overflowed).
        if data[2] as usize != blocks
            || n_chain.checked_add(n_extra) != Some(blocks)
            || data[3] <= 0.0
            || (!jacobian && n_branches != 0)
        {
            return Err(bad());
        }
        let mut rest = &data[8..];
        self.fit_all(blocks);
        if start {
            let (acc, tail) = rest.split_at_checked(3 * blocks).ok_or_else(bad)?;
            for (t, a) in self.tmp.iter_mut().zip(acc.chunks_exact(3)) {
                *t = Vec3::new(a[0], a[1], a[2]);
            }
            rest = tail;
        }
        let mut branches = Vec::new();
        if jacobian {
            let (flags, tail) = rest.split_at_checked(n_branches).ok_or_else(bad)?;
            if !flags.iter().all(|&f| f == 0.0 || f == 1.0) {
                return Err(bad());
            }
            branches.extend(flags.iter().map(|&f| f == 1.0));
            rest = tail;
            let half = rest.len() / 2;
            let shape = (n_chain, n_extra);
            if !self.da_dq.load_flat(shape, &rest[..half])
                || !self.da_dp.load_flat(shape, &rest[half..])
            {
                return Err(bad());
            }
            rest = &[];
        }
        if !rest.is_empty() {
            return Err(bad());
        }
        self.carry = Carry {
            jacobian,
            blocks,
            factored_h: data[3],
            age,
            theta_max: 0.0,
            start_acceleration: start,
            branches,
        };
        if jacobian && !self.refactor(data[3]) {
            self.carry.jacobian = false;
        }
        Ok(())
    }
}

impl<M: NewtonMatrix> OneStepMethod<M> for Sdirk4<M> {
    fn order(&self) -> u32 {
        4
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
        self.fit_all(n);
        sys.error_weights(q, p, rtol, &mut self.weights);
        let keep = self.carry.jacobian && self.carry.blocks == n && self.carry.age < MAX_AGE;
        let factored = if !keep {
            self.factor_at(sys, t, h, q, p, true, stats)
        } else if (h - self.carry.factored_h).abs() > 1e-12 * h {
            // (Equal steps to a communication point differ in the last bits.)
            self.refactor(h)
        } else {
            true
        };
        self.carry.theta_max = 0.0;
        if !factored {
            self.carry.jacobian = false;
            stats.newton_failures += 1;
            return Attempt::NewtonFailed;
        }
        // Acceleration at the start, for the first stage's predictor.
        if !self.carry.start_acceleration {
            sys.acceleration(t, q, p, &mut self.tmp);
            stats.rhs_evaluations += 1;
        }
        self.carry.start_acceleration = false;
        if let Some(h) = self.shortened(sys, step, q, p, n) {
            // The retry starts from the same (t, q, p): the start
            // acceleration, and the Jacobian just used (on the same held
            // branches), are still its own; only the Newton matrix is
            // refactored for the shorter step.
            self.carry.start_acceleration = true;
            self.carry.jacobian = true;
            return Attempt::Shortened { h };
        }
        let Some((switching, retry)) = self.stages(sys, step, q, p, n, stats) else {
            stats.newton_failures += 1;
            return Attempt::NewtonFailed;
        };
        // Whether the end state is on other branches than the held ones.
        let end_switched = self.switched > 0;
        let error = self.error_estimate(sys, h, n, rtol);
        // A switch moves the next steps onto new branches: a new Jacobian.
        self.carry.jacobian = self.carry.theta_max <= THETA_REUSE && switching == 0.0;
        self.carry.age += 1;
        if !switching.is_finite() || switching > 1.0 {
            stats.switch_rejections += 1;
            let h = if retry.is_finite() { retry } else { 0.25 * h };
            return Attempt::Switched { h };
        }
        if !error.is_finite() || error > 1.0 {
            return Attempt::Rejected { error };
        }
        // The state at t + h is the last stage (stiffly accurate).
        q.copy_from_slice(&self.x);
        p.copy_from_slice(&self.v);
        let start = if end_switched {
            &self.a_own
        } else {
            &self.stage_a[4]
        };
        self.tmp.copy_from_slice(start);
        self.carry.start_acceleration = true;
        Attempt::Accepted {
            error: error.max(switching),
        }
    }

    fn reset_history(&mut self) {
        self.carry = Carry::default();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Order conditions up to order 4 for the main weights and up to 3 for
    /// the embedded ones, from the Butcher tableau (exact rationals, so the
    /// residuals are at rounding level).
    #[test]
    fn tableau_satisfies_the_order_conditions() {
        let full = |i: usize, j: usize| {
            if j == i {
                GAMMA
            } else if j < i {
                A[i][j]
            } else {
                0.0
            }
        };
        for i in 0..5 {
            let row: f64 = (0..5).map(|j| full(i, j)).sum();
            assert!((row - C[i]).abs() < 1e-14, "row sum {i}");
        }
        let ac: Vec<f64> = (0..5)
            .map(|i| (0..5).map(|j| full(i, j) * C[j]).sum())
            .collect();
        let ac2: Vec<f64> = (0..5)
            .map(|i| (0..5).map(|j| full(i, j) * C[j] * C[j]).sum())
            .collect();
        let aac: Vec<f64> = (0..5)
            .map(|i| (0..5).map(|j| full(i, j) * ac[j]).sum())
            .collect();
        let check = |b: &[f64; 5], order: usize| {
            let s = |f: &dyn Fn(usize) -> f64| (0..5).map(|i| b[i] * f(i)).sum::<f64>();
            let mut conds = vec![(s(&|_| 1.0), 1.0)];
            if order >= 2 {
                conds.push((s(&|i| C[i]), 0.5));
            }
            if order >= 3 {
                conds.push((s(&|i| C[i] * C[i]), 1.0 / 3.0));
                conds.push((s(&|i| ac[i]), 1.0 / 6.0));
            }
            if order >= 4 {
                conds.push((s(&|i| C[i].powi(3)), 0.25));
                conds.push((s(&|i| C[i] * ac[i]), 1.0 / 8.0));
                conds.push((s(&|i| ac2[i]), 1.0 / 12.0));
                conds.push((s(&|i| aac[i]), 1.0 / 24.0));
            }
            for (k, (got, want)) in conds.iter().enumerate() {
                assert!(
                    (got - want).abs() < 1e-13,
                    "order {order} condition {k}: {got} vs {want}"
                );
            }
        };
        check(&B, 4);
        check(&B_HAT, 3);
    }
}

#[cfg(test)]
// The measured orders of convergence: test arithmetic, not model code.
#[allow(clippy::disallowed_methods)]
mod convergence {
    use super::*;
    use crate::solver::Mat3;

    /// x'' = -w^2 x - 2 z w x' per component.
    struct Oscillator {
        w: f64,
        z: f64,
    }

    impl SecondOrderSystem for Oscillator {
        type Matrix = BorderedMatrix;

        fn acceleration(&self, _t: f64, q: &[Vec3], p: &[Vec3], a: &mut [Vec3]) {
            for i in 0..q.len() {
                a[i] = -q[i] * (self.w * self.w) - p[i] * (2.0 * self.z * self.w);
            }
        }
        fn jacobian(
            &self,
            _t: f64,
            q: &[Vec3],
            _p: &[Vec3],
            dq: &mut BorderedMatrix,
            dp: &mut BorderedMatrix,
        ) {
            dq.resize_zeroed(q.len(), 0);
            dp.resize_zeroed(q.len(), 0);
            for i in 0..q.len() {
                *dq.block_mut(i, i) = -Mat3::identity() * (self.w * self.w);
                *dp.block_mut(i, i) = -Mat3::identity() * (2.0 * self.z * self.w);
            }
        }
        fn error_weights(&self, _q: &[Vec3], _p: &[Vec3], _rtol: f64, _w: &mut Vec<f64>) {}
        fn weighted_norm(&self, _w: &[f64], eq: &[Vec3], ep: &[Vec3]) -> f64 {
            let s: f64 = eq.iter().chain(ep.iter()).map(|e| e.norm_squared()).sum();
            (s / (6.0 * eq.len() as f64)).sqrt()
        }
    }

    /// Fixed steps (tolerance huge so every step is accepted): the global
    /// error of x'' = -x over one period falls as h^4.
    #[test]
    fn global_error_is_fourth_order() {
        let sys = Oscillator { w: 1.0, z: 0.0 };
        let mut errors = Vec::new();
        for steps in [40usize, 80, 160] {
            let h = std::f64::consts::TAU / steps as f64;
            let mut q = vec![Vec3::new(1.0, 0.0, 0.0)];
            let mut p = vec![Vec3::new(0.0, 1.0, 0.0)];
            let mut m = Sdirk4::default();
            let mut stats = SolverStats::default();
            for k in 0..steps {
                let r = m.attempt(
                    &sys,
                    Step {
                        t: k as f64 * h,
                        h,
                        rtol: 1e12,
                    },
                    &mut q,
                    &mut p,
                    &mut stats,
                );
                assert!(matches!(r, Attempt::Accepted { .. }), "{r:?}");
            }
            errors.push(((q[0] - Vec3::new(1.0, 0.0, 0.0)).norm(), 0));
        }
        let p1 = (errors[0].0 / errors[1].0).log2();
        let p2 = (errors[1].0 / errors[2].0).log2();
        assert!(
            p1 > 3.7 && p2 > 3.7,
            "observed orders {p1} {p2}: {errors:?}"
        );
    }

    /// The local error estimate scales as h^4 (order of the embedded pair).
    #[test]
    fn error_estimate_scales_as_h4() {
        let sys = Oscillator { w: 1.0, z: 0.0 };
        let mut est = Vec::new();
        for h in [0.2, 0.1, 0.05] {
            let mut q = vec![Vec3::new(1.0, 0.0, 0.0)];
            let mut p = vec![Vec3::new(0.0, 1.0, 0.0)];
            let mut m = Sdirk4::default();
            let mut stats = SolverStats::default();
            match m.attempt(
                &sys,
                Step {
                    t: 0.0,
                    h,
                    rtol: 1.0,
                },
                &mut q,
                &mut p,
                &mut stats,
            ) {
                Attempt::Accepted { error } | Attempt::Rejected { error } => est.push(error),
                Attempt::NewtonFailed | Attempt::Switched { .. } | Attempt::Shortened { .. } => {
                    panic!("{:?}", m.carry.jacobian)
                }
            }
        }
        let p1 = (est[0] / est[1]).log2();
        let p2 = (est[1] / est[2]).log2();
        assert!(p1 > 3.5 && p2 > 3.5, "estimate orders {p1} {p2}: {est:?}");
    }
}

#[cfg(test)]
// The exact bounce: test arithmetic, not model code.
#[allow(clippy::disallowed_methods)]
mod switching {
    //! The switching machinery on the simplest piecewise-smooth system: a
    //! ball dropped from rest at height H onto a one-sided spring of
    //! stiffness K per unit mass (`x'' = -g` above the ground, `-g - K x`
    //! below it). The spring pushes only while compressed, the kink the
    //! tether's slack law has, with a closed-form solution: contact at
    //! `t1 = sqrt(2 H / g)` with speed `v1 = sqrt(2 g H)`, contact for
    //! `(2 pi - 2 atan(v1 w / g)) / w` with `w = sqrt(K)`, and back at rest
    //! at H after another `t1`.
    use super::*;
    use crate::solver::test_support::NoEvents;
    use crate::solver::{Driver, Mat3, Method, Settings, State};
    use std::f64::consts::PI;

    const G: f64 = 9.81;
    /// Spring stiffness per unit mass (1/s^2): w = 100 rad/s.
    const K: f64 = 1e4;
    /// Drop height (m).
    const H: f64 = 1.0;

    struct Bounce;

    fn in_contact(x: f64) -> bool {
        x < 0.0
    }

    fn accel(x: f64, contact: bool) -> Vec3 {
        Vec3::new(if contact { -G - K * x } else { -G }, 0.0, 0.0)
    }

    impl SecondOrderSystem for Bounce {
        type Matrix = BorderedMatrix;

        fn acceleration(&self, _t: f64, q: &[Vec3], _p: &[Vec3], a: &mut [Vec3]) {
            a[0] = accel(q[0].x, in_contact(q[0].x));
        }
        fn jacobian(
            &self,
            t: f64,
            q: &[Vec3],
            p: &[Vec3],
            dq: &mut BorderedMatrix,
            dp: &mut BorderedMatrix,
        ) {
            self.jacobian_held(t, q, p, &[in_contact(q[0].x)], dq, dp)
        }
        fn branches(&self, _t: f64, q: &[Vec3], _p: &[Vec3], b: &mut Vec<bool>) {
            b.clear();
            b.push(in_contact(q[0].x));
        }
        fn acceleration_held(
            &self,
            _t: f64,
            q: &[Vec3],
            _p: &[Vec3],
            b: &[bool],
            a: &mut [Vec3],
        ) -> usize {
            a[0] = accel(q[0].x, b[0]);
            usize::from(b[0] != in_contact(q[0].x) && q[0].x != 0.0)
        }
        fn jacobian_held(
            &self,
            _t: f64,
            _q: &[Vec3],
            _p: &[Vec3],
            b: &[bool],
            dq: &mut BorderedMatrix,
            dp: &mut BorderedMatrix,
        ) {
            dq.resize_zeroed(1, 0);
            dp.resize_zeroed(1, 0);
            let k = if b[0] { -K } else { 0.0 };
            *dq.block_mut(0, 0) = Mat3::new(k, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        }
        fn first_switch(&self, span: &Span, b: &[bool]) -> Option<f64> {
            // The switching function: positive in contact.
            let (g0, g1) = (-span.q0[0].x, -span.q1[0].x);
            if (g1 > 0.0) == b[0] {
                return None;
            }
            let from_held = (g0 > 0.0) == b[0] && g0 != g1;
            Some(if from_held {
                (g0 / (g0 - g1)).clamp(0.0, 1.0)
            } else {
                0.0
            })
        }
        fn error_weights(&self, _q: &[Vec3], _p: &[Vec3], _rtol: f64, _w: &mut Vec<f64>) {}
        fn weighted_norm(&self, _w: &[f64], eq: &[Vec3], ep: &[Vec3]) -> f64 {
            // Against the drop height and the impact speed.
            let (x, v) = (eq[0].x / H, ep[0].x / (2.0 * G * H).sqrt());
            ((x * x + v * v) / 2.0).sqrt()
        }
    }

    /// Integrated to the exact time of the next apex, the ball is back at
    /// rest at H: energy is conserved through both switches, which are
    /// located without Newton failures or a storm of refused steps. Each
    /// accepted step errs by at most relTol in the norm above, and this
    /// non-chaotic motion does not amplify the errors, so the bound on
    /// the height and speed is the number of steps times relTol.
    #[test]
    fn a_ball_on_a_one_sided_spring_bounces_back_to_its_height() {
        let v1 = (2.0 * G * H).sqrt();
        let t1 = (2.0 * H / G).sqrt();
        let w = K.sqrt();
        let contact = (2.0 * PI - 2.0 * (v1 * w / G).atan()) / w;
        let t_apex = 2.0 * t1 + contact;
        let rtol = 1e-8;
        let settings = Settings {
            method: Method::Implicit,
            rtol,
            max_attempts: 100_000,
            max_first_step: 0.01,
        };
        let mut driver = Driver::default();
        let mut hooks = NoEvents(Bounce);
        let (mut t, mut q, mut p) = (0.0, vec![Vec3::new(H, 0.0, 0.0)], vec![Vec3::zeros()]);
        let state = State {
            t: &mut t,
            q: &mut q,
            p: &mut p,
        };
        driver
            .advance(&mut hooks, state, t_apex, &settings)
            .unwrap();
        let s = driver.stats;
        let bound = s.steps as f64 * rtol;
        let (dx, dv) = ((q[0].x - H).abs() / H, p[0].x.abs() / v1);
        assert!(
            dx <= bound && dv <= bound,
            "height {dx:e}, speed {dv:e}, bound {bound:e}: {s:?}"
        );
        assert_eq!(s.newton_failures, 0, "{s:?}");
        assert!(s.switch_rejections <= 10, "{s:?}");
    }
}
