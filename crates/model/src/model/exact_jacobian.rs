//! The Jacobian of the equations of motion without the simplifications
//! that the implicit integrator's simplified Newton iteration allows: the
//! linear analysis's Jacobian.
//!
//! It is the integrator's analytic Jacobian ([`TetherSystem::jacobian`])
//! with three completions:
//!
//! - the J2 part of the gravity gradient at every node (1e-3 of the
//!   point-mass gradient; it moves the libration periods by 0.1%);
//! - the environment forces (drag, electrodynamic), which the integrator's
//!   Jacobian leaves out. Each segment's force is a function of its two
//!   nodes' positions and velocities only; its 3x12 Jacobian is taken by
//!   central differences (steps 1e-7 of the segment's length and 1e-7 of
//!   its air speed, truncation ~1e-14 relative), an O(N) cost;
//! - the columns of the extra blocks: the rigid bodies' attitudes, whose
//!   small kinematic terms the integrator leaves out, and a tension-mode
//!   reel's payout, which moves the masses of the first two nodes (a term
//!   1e-7 of its column). Central differences of the accelerations over
//!   1e-6 rad and 1e-6 rad/s, or 1e-7 of segment 0's length (m and m/s):
//!   truncation ~1e-12 relative, fourteen right-hand sides at most.
//!
//! What remains out is the reference point's acceleration, the
//! mass-weighted mean that every node row carries: a uniform translation,
//! which the linear analysis projects out exactly (module
//! `tether_fmu::analysis::linear`). A body's own drag is mapped like a force at
//! its tether attachment (the torque of its rate about the centre of mass,
//! of order 1e-7 N s/m times the attachment offset, is left out).

use super::system::{AirFrame, Branches, End, TetherSystem};
use crate::solver::{BorderedMatrix, Mat3, Vec3};

/// A central difference of `f` in the direction `e` over step `h`.
fn central<F: FnMut(&Vec3) -> Vec3>(mut f: F, e: Vec3, h: f64) -> Vec3 {
    (f(&(e * h)) - f(&(-e * h))) / (2.0 * h)
}

impl TetherSystem {
    /// `da/dq` (1/s^2) and `da/dp` (1/s) at `(t, q, p)` with the completions
    /// of the module docs.
    pub fn exact_jacobian(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
    ) {
        let m = self.masses(t, q, p);
        self.jacobian_with(t, q, p, da_dq, da_dp, &m, true, Branches::Own);
        let x = self.extras();
        if let (Some(r), Some(reel)) = (x.reel, self.tension_reel()) {
            if !reel.locked {
                // Payout steps of 1e-7 of segment 0's length.
                let h = 1e-7 * self.segment_length(0, t, q, p);
                self.extra_columns(t, q, p, r, [h, h], da_dq, da_dp);
            }
        }
        for end in End::BOTH {
            if let Some((_, k)) = self.rigid(end) {
                self.extra_columns(t, q, p, k, [1e-6, 1e-6], da_dq, da_dp);
            }
        }
    }

    /// Add the environment forces' Jacobian (N/m, N s/m) to the node rows.
    pub(super) fn environment_jacobian(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
    ) {
        let f = self.frame(t);
        let air = AirFrame::new(&f, &q[0], &p[0]);
        let n = self.segments();
        let force = |xi: &Vec3, xj: &Vec3, vi: &Vec3, vj: &Vec3| {
            let (drag, lorentz) = self.segment_environment(t, &air, xi, xj, vi, vj);
            (drag + lorentz) * 0.5
        };
        for s in 0..n {
            let (i, j) = (s + 1, s + 2);
            let (xi, xj, vi, vj) = (q[i], q[j], p[i], p[j]);
            let hx = 1e-7 * (xj - xi).norm().max(1e-3);
            let hv = 1e-7 * air_speed(&air, self, &((xi + xj) * 0.5), &((vi + vj) * 0.5)).max(1e-3);
            for axis in 0..3 {
                let e = Vec3::ith(axis, 1.0);
                let columns = [
                    (
                        i,
                        false,
                        central(|d| force(&(xi + d), &xj, &vi, &vj), e, hx),
                    ),
                    (
                        j,
                        false,
                        central(|d| force(&xi, &(xj + d), &vi, &vj), e, hx),
                    ),
                    (i, true, central(|d| force(&xi, &xj, &(vi + d), &vj), e, hv)),
                    (j, true, central(|d| force(&xi, &xj, &vi, &(vj + d)), e, hv)),
                ];
                for (col, rate, df) in columns {
                    let jac = if rate { &mut *da_dp } else { &mut *da_dq };
                    for row in [i, j] {
                        add_column(jac.block_mut(row, col), axis, &df);
                    }
                }
            }
        }
        let bodies = [(End::A, 1), (End::B, n + 1)];
        for (end, i) in bodies {
            if end == End::A && self.a_prescribed() {
                continue;
            }
            let (x, v) = (q[i], p[i]);
            let hv = 1e-7 * air_speed(&air, self, &x, &v).max(1e-3);
            for axis in 0..3 {
                let e = Vec3::ith(axis, 1.0);
                let dq = central(|d| self.body_environment(end, &air, &(x + d), &v), e, 1e-3);
                let dp = central(|d| self.body_environment(end, &air, &x, &(v + d)), e, hv);
                add_column(da_dq.block_mut(i, i), axis, &dq);
                add_column(da_dp.block_mut(i, i), axis, &dp);
            }
        }
    }

    /// Replace the columns of the extra block `k` (an attitude or the
    /// reel) by central differences of the accelerations of every block,
    /// over steps `h` (position, rate).
    #[allow(clippy::too_many_arguments)]
    fn extra_columns(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        k: usize,
        h: [f64; 2],
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
    ) {
        let (mut qh, mut ph) = (q.to_vec(), p.to_vec());
        let (mut up, mut down) = (vec![Vec3::zeros(); q.len()], vec![Vec3::zeros(); q.len()]);
        for (rate, step) in [(false, h[0]), (true, h[1])] {
            for axis in 0..3 {
                let slot = |qh: &mut Vec<Vec3>, ph: &mut Vec<Vec3>, v: f64| {
                    if rate {
                        ph[k][axis] = v;
                    } else {
                        qh[k][axis] = v;
                    }
                };
                let base = if rate { p[k][axis] } else { q[k][axis] };
                slot(&mut qh, &mut ph, base + step);
                self.acceleration(t, &qh, &ph, &mut up);
                slot(&mut qh, &mut ph, base - step);
                self.acceleration(t, &qh, &ph, &mut down);
                slot(&mut qh, &mut ph, base);
                let jac = if rate { &mut *da_dp } else { &mut *da_dq };
                for row in 1..q.len() {
                    let col = (up[row] - down[row]) / (2.0 * step);
                    set_column(jac.block_mut(row, k), axis, &col);
                }
            }
        }
    }
}

/// The speed of a frame point relative to the atmosphere (m/s).
fn air_speed(air: &AirFrame, sys: &TetherSystem, x: &Vec3, v: &Vec3) -> f64 {
    air.of(&sys.environment, x, v).1.norm()
}

/// Add `c` to column `axis` of `block`.
fn add_column(block: &mut Mat3, axis: usize, c: &Vec3) {
    for r in 0..3 {
        block[(r, axis)] += c[r];
    }
}

/// Set column `axis` of `block` to `c`.
fn set_column(block: &mut Mat3, axis: usize, c: &Vec3) {
    for r in 0..3 {
        block[(r, axis)] = c[r];
    }
}
