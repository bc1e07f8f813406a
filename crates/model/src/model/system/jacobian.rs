//! The Jacobian of the accelerations, into the solver's bordered
//! block-tridiagonal matrix.

use super::*;

impl TetherSystem {
    /// `da/dq` (1/s^2) and `da/dp` (1/s) at `(t, q, p)`, bordered block
    /// tridiagonal.
    #[inline]
    pub fn jacobian(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
    ) {
        self.jacobian_with(
            t,
            q,
            p,
            da_dq,
            da_dp,
            &self.masses(t, q, p),
            false,
            Branches::Own,
        )
    }

    /// [`Self::jacobian`] with each segment held on its branch in `taut`.
    #[inline]
    pub fn jacobian_held(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        taut: &[bool],
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
    ) {
        let m = self.masses(t, q, p);
        self.jacobian_with(t, q, p, da_dq, da_dp, &m, false, self.held(taut))
    }

    /// The Jacobian; `complete` adds what the Newton iteration may leave
    /// out (module `exact_jacobian`): the environment forces' part and the
    /// J2 part of the gravity gradient.
    #[allow(clippy::too_many_arguments)]
    pub(in crate::model) fn jacobian_with(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
        m: &NodeMasses,
        complete: bool,
        branches: Branches,
    ) {
        let n = self.segments();
        let nb = n + 2;
        let x = self.extras();
        da_dq.resize_zeroed(nb, x.count);
        da_dp.resize_zeroed(nb, x.count);
        // Force Jacobians (N/m, N s/m) of the node rows first.
        let (_, rate) = self.payout(t, q, p);
        for s in 0..n {
            let (i, j) = (s + 1, s + 2);
            let seg = self.segment_state_on(s, t, q, p, branches);
            let (k, c) = self
                .material
                .segment_jacobian(&seg, self.segment_length(s, t, q, p));
            for (jac, blk) in [(&mut *da_dq, k), (&mut *da_dp, c)] {
                *jac.block_mut(i, j) += blk;
                *jac.block_mut(i, i) -= blk;
                *jac.block_mut(j, i) += blk;
                *jac.block_mut(j, j) -= blk;
            }
        }
        if rate != 0.0 {
            let f = Mat3::identity() * (0.5 * self.density * rate);
            *da_dp.block_mut(2, 2) -= f;
            *da_dp.block_mut(2, 1) += f;
        }
        if complete && self.environment.active() {
            self.environment_jacobian(t, q, p, da_dq, da_dp);
        }
        let reel_row = self.reel_jacobian(t, q, p, da_dq, da_dp, branches);
        // Accelerations: divide by the node masses (the reel's by its
        // inertia), or map through the rigid bodies' mobility.
        let f = self.frame(t);
        let rows = (1..=n + 1).map(|i| (i, m.at(i))).chain(reel_row);
        for (i, mass) in rows {
            let scale = Mat3::identity() / mass;
            da_dq.left_multiply_row(i, &scale);
            da_dp.left_multiply_row(i, &scale);
        }
        for end in [End::A, End::B] {
            self.rigid_jacobian(end, t, &f, q, p, m, da_dq, da_dp);
        }
        let w = f.omega;
        let wd = f.omega_dot;
        // Fictitious terms: d/dq of -wd x x - w x (w x x), d/dp of -2 w x v.
        let centrifugal = Mat3::new(w * w, wd, 0.0, -wd, w * w, 0.0, 0.0, 0.0, 0.0);
        let coriolis = Mat3::new(0.0, 2.0 * w, 0.0, -2.0 * w, 0.0, 0.0, 0.0, 0.0, 0.0);
        for i in 0..=n + 1 {
            let rho = if i == 0 { q[0] } else { q[0] + q[i] };
            let gradient = if complete {
                self.gravity.full_gradient(&(f.k + rho), &f.axis)
            } else {
                self.gravity.gradient(&(f.k + rho))
            };
            *da_dq.block_mut(i, i) += gradient + centrifugal;
            *da_dp.block_mut(i, i) += coriolis;
        }
        if self.a_prescribed {
            for jac in [da_dq, da_dp] {
                for r in 0..2 {
                    let zero = Mat3::identity() * 0.0;
                    jac.left_multiply_row(r, &zero);
                }
            }
        }
    }

    /// The tension-mode reel's part of the Jacobian, as forces (N/m, N s/m):
    /// its column in the rows of nodes 1 and 2, and its own row, that of
    /// `m_r s'' = T_0 - T_cmd` (or of the drive's bound on `s''` where that
    /// holds: [`DriveLimits::govern`]). Returns the reel's row and inertia, by which
    /// that row is to be divided like the nodes' by their masses.
    fn reel_jacobian(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
        branches: Branches,
    ) -> Option<(usize, f64)> {
        let reel = self.tension_reel?;
        let r = self.extras().reel?;
        if reel.locked {
            return None;
        }
        let seg = self.segment_state_on(0, t, q, p, branches);
        let l0 = self.segment_length(0, t, q, p);
        let u = seg.direction;
        // The reel's payout s only enters through l0 = l_ref + s: dT/ds =
        // -(dT/de) |d| / l0^2, and the damping term through l0' = s'.
        let (dt_ds, dt_du) = if seg.taut {
            let de_ds = -seg.length / (l0 * l0);
            (seg.stiffness * de_ds, self.material.damping * de_ds)
        } else {
            (0.0, 0.0)
        };
        let e1 = Vec3::x();
        // Column: the force T u on node 1 and -T u on node 2; the payout
        // thrust on node 1 and momentum flux into node 2 change with s'.
        let rho = self.density;
        let rate = p[r].x;
        let thrust_1 = -u * (rho * rate);
        let flux_2 = (p[1] + u * (2.0 * rate) - p[2]) * (0.5 * rho);
        *da_dq.block_mut(1, r) += u * e1.transpose() * dt_ds;
        *da_dq.block_mut(2, r) -= u * e1.transpose() * dt_ds;
        *da_dp.block_mut(1, r) += (u * dt_du + thrust_1) * e1.transpose();
        *da_dp.block_mut(2, r) += (-u * dt_du + flux_2) * e1.transpose();
        let corner = e1 * e1.transpose();
        let governed = reel
            .limits
            .govern((seg.tension - reel.command) / reel.inertia, rate);
        if !governed.follows_command {
            // Row: the drive's bound, a function of the speed alone.
            *da_dp.block_mut(r, r) += corner * (reel.inertia * governed.d_speed);
            return Some((r, reel.inertia));
        }
        // Row: the tension T_0 at the reel; dT/dx_2 = u^T K (the axial part
        // of the segment's Jacobian).
        let (k, c) = self.material.segment_jacobian(&seg, l0);
        let dk = e1 * (u.transpose() * k);
        let dc = e1 * (u.transpose() * c);
        *da_dq.block_mut(r, 1) -= dk;
        *da_dq.block_mut(r, 2) += dk;
        *da_dq.block_mut(r, r) += corner * dt_ds;
        *da_dp.block_mut(r, 1) -= dc;
        *da_dp.block_mut(r, 2) += dc;
        *da_dp.block_mut(r, r) += corner * dt_du;
        Some((r, reel.inertia))
    }

    /// The rigid body's part of the Jacobian: its node row (which holds the
    /// force Jacobian divided by the node's mass on entry) is mapped
    /// through the body's mobility, and its attitude row and column are
    /// filled (module `rigid_body`; the small terms of the attitude
    /// kinematics are left out, as a simplified Newton iteration allows).
    #[allow(clippy::too_many_arguments)]
    fn rigid_jacobian(
        &self,
        end: End,
        t: f64,
        f: &FrameState,
        q: &[Vec3],
        p: &[Vec3],
        m: &NodeMasses,
        da_dq: &mut BorderedMatrix,
        da_dp: &mut BorderedMatrix,
    ) {
        let Some((body, k, kin)) = self.body_kinematics(end, f, q, p) else {
            return;
        };
        let i = self.node_of(end);
        let total = m.at(i);
        let mb = m.body(end);
        let mt = total - mb;
        let d = body.attachment;
        let dx = d.cross_matrix();
        let rt = kin.rot.transpose();
        let Some(ie_inv) = rigid_body::combined_inertia_inverse(body, mb, mt) else {
            return;
        };
        // Force on the node -> w' and a_k (the rows hold F / M now).
        let to_omega = ie_inv * dx * rt * mb; // per unit of F / M
        let mobility = Mat3::identity() - kin.rot * dx * to_omega * (mb / total);
        let to_phi = kin.jr_inv * to_omega;
        for jac in [&mut *da_dq, &mut *da_dp] {
            let row = jac.row_entries(i);
            for (c, blk) in row {
                *jac.block_mut(i, c) = mobility * blk;
                *jac.block_mut(k, c) += to_phi * blk;
            }
        }
        // Attitude: the tether's force turning with the body, the
        // gravity gradient and the gyroscopic terms.
        let seg_index = if end == End::A {
            0
        } else {
            self.segments() - 1
        };
        let seg = self.segment_state(seg_index, t, q, p);
        let sign = if end == End::A { 1.0 } else { -1.0 };
        let f_t = rt * seg.direction * (seg.tension * sign);
        let mut stiff = dx * f_t.cross_matrix() * (mb / total);
        if let Gravity::Central { mu, .. } = self.gravity {
            let r = f.k + q[0] + q[i] - kin.rot * d;
            let radial = rt * r.normalize();
            stiff += rigid_body::gravity_gradient_stiffness(body, mu, r.norm(), &radial);
        }
        let w = kin.omega;
        let gyro = (body.inertia * w).cross_matrix() - w.cross_matrix() * body.inertia;
        let d_omega_d_theta = ie_inv * stiff;
        let d_omega_d_w = ie_inv * gyro - (rt * f.omega_vec()).cross_matrix();
        *da_dq.block_mut(k, k) += kin.jr_inv * d_omega_d_theta * kin.jr;
        *da_dp.block_mut(k, k) += kin.jr_inv * d_omega_d_w * kin.jr;
        let lever = -(kin.rot * dx) * (mb / total);
        *da_dq.block_mut(i, k) += lever * d_omega_d_theta * kin.jr;
        *da_dp.block_mut(i, k) += lever * ie_inv * gyro * kin.jr;
    }
}
