//! The error norm of the tether's state: the scales against which the
//! integrator measures its local error, chosen so that tensions come out
//! accurate to about `solver.relTol` of their size.
//!
//! Node positions and velocities are measured against the tether's length
//! and the system's characteristic rate; along each segment the error
//! changes the strain, hence the tension, and is measured against the
//! strain; across it the error turns the segment and is measured against
//! its length (details at [`ErrorScales::weights`]).

use super::end::End;
use super::params::{GravityModel, PhysicsParams};
use super::system::TetherSystem;
use crate::solver::Vec3;

/// The characteristic scales of one system, fixed at initialisation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorScales {
    /// Characteristic angular rate of the whole system's motion, for the
    /// velocity error scales of the nodes (rad/s): the orbit rate, or the
    /// pendulum rate under uniform gravity.
    pub omega_ref: f64,
    /// Characteristic angular rate of the tether's own vibration, for the
    /// velocity error scales of segment length changes (rad/s): the elastic
    /// bounce rate `sqrt(EA / (L m_red))` (docs/physics.md section 5, case 7).
    pub omega_wave: f64,
    /// Length scale for position error scales (m).
    pub length_scale: f64,
    /// Characteristic strain of the system (1): that of the gravity-gradient
    /// tension `3 m_red Omega^2 L` (of the weight under uniform gravity), the
    /// floor of the scale against which strain errors are measured.
    pub strain_scale: f64,
}

impl ErrorScales {
    /// The scales of the physical system `phys` whose characteristic rate
    /// is `omega_ref` (rad/s).
    pub fn new(phys: &PhysicsParams, omega_ref: f64) -> Self {
        Self {
            omega_ref,
            omega_wave: bounce_rate(phys),
            length_scale: phys.tether.length,
            strain_scale: characteristic_strain(phys, omega_ref),
        }
    }

    /// Upper bound of the integrator's starting step (s): a tenth of the
    /// characteristic time `1 / omega_ref`.
    pub fn max_first_step(&self) -> f64 {
        0.1 / self.omega_ref
    }

    /// The weights of the error norm of `sys` at the state `(q, p)` for
    /// relative tolerance `rtol`, into `w`. In order: two per block
    /// (position, velocity; zero for a prescribed block), then six per
    /// segment (its unit direction times the axial weight, the axial
    /// correction `1 - (w_t/w_a)^2`, and the squared transverse and velocity
    /// weights; the weights are the inverse scales of the axial, transverse
    /// and velocity errors).
    pub fn weights(&self, sys: &TetherSystem, q: &[Vec3], p: &[Vec3], rtol: f64, w: &mut Vec<f64>) {
        let l = self.length_scale;
        let om = self.omega_ref;
        let w_seg = self.omega_wave.max(om);
        let floor = roundoff_floor(rtol);
        let n = sys.segments();
        w.clear();
        let first = if sys.a_prescribed { 2 } else { 0 };
        for i in 0..=n + 1 {
            if i < first {
                w.extend([0.0, 0.0]);
            } else {
                w.extend([1.0 / (q[i].norm() + l), 1.0 / (p[i].norm() + om * l)]);
            }
        }
        let x = sys.extras();
        for b in n + 2..q.len() {
            if Some(b) == x.reel {
                // The reel payout changes segment 0's strain: measured like
                // the segments' axial errors below.
                let l0 = sys.seg_len[0];
                let roundoff = floor * (q[0].norm() + q[1].norm() + q[2].norm() + l0);
                let v_scale = p[b].norm() + w_seg * l0 * self.strain_scale.sqrt();
                w.extend([1.0 / (l0 * self.strain_scale + roundoff), 1.0 / v_scale]);
            } else {
                // Attitudes: radians, and rates against the orbit rate.
                w.extend([1.0, 1.0 / (p[b].norm() + om)]);
            }
        }
        for s in 0..n {
            let (i, j) = (s + 1, s + 2);
            let l_s = sys.seg_len[s];
            // Never ask for the length to better than ~64 rounding units of
            // the positions it is computed from (a very stiff tether has
            // strains of 1e-11, below what doubles can resolve at 1e4 m).
            let roundoff = floor * (q[0].norm() + q[i].norm() + q[j].norm() + l_s);
            let seg = SegmentScales {
                length: l_s,
                strain: self.strain_scale,
                roundoff,
                rate: w_seg,
            };
            w.extend(seg.weights(&(q[j] - q[i]), &(p[j] - p[i])));
        }
    }
}

/// What one segment's error weights are measured against.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentScales {
    /// Unstretched length (m).
    pub length: f64,
    /// Characteristic strain (1), the floor of the strain scale.
    pub strain: f64,
    /// The smallest length error worth asking for (m), from the rounding
    /// of the positions the length is computed from.
    pub roundoff: f64,
    /// Rate of the segment's length changes (rad/s): the bounce rate, at
    /// least the system's characteristic rate.
    pub rate: f64,
}

impl SegmentScales {
    /// The six weights of a segment whose ends are `d` apart (m) and
    /// separate at `d_dot` (m/s): its unit direction times the axial
    /// weight, the axial correction `1 - (w_t/w_a)^2`, the squared
    /// transverse weight and the squared velocity weight (the weights are
    /// the inverse scales of the axial, transverse and velocity errors).
    ///
    /// Along the segment the error changes the strain, hence the tension:
    /// it is measured against the strain itself (plus the characteristic
    /// strain), so that tensions are accurate to about the relative
    /// tolerance of their size. Across it, the error turns the segment and
    /// is measured against its length. The velocity error is measured
    /// against the segment's length rate at the bounce rate: a
    /// strain-relative velocity scale would ask for the segment's own
    /// fastest axial vibrations (hundreds of rad/s for short segments) to
    /// be resolved at round-off amplitudes, while their effect on the
    /// strain is already held by the position term.
    #[inline]
    pub fn weights(&self, d: &Vec3, d_dot: &Vec3) -> [f64; 6] {
        let length = d.norm();
        let scale = length.max(self.length);
        let u = if length > 0.0 {
            d / length
        } else {
            Vec3::zeros()
        };
        let strain = (length / self.length - 1.0).abs() + self.strain;
        let v_scale = d_dot.norm() + self.rate * scale;
        let w_axial = 1.0 / (self.length * strain + self.roundoff);
        let w_transverse = 1.0 / scale;
        let ua = u * w_axial;
        [
            ua.x,
            ua.y,
            ua.z,
            1.0 - (w_transverse / w_axial).powi(2),
            w_transverse * w_transverse,
            1.0 / (v_scale * v_scale),
        ]
    }
}

/// `64 eps / rtol` (1): scales position magnitudes into the smallest length
/// error worth asking for at relative tolerance `rtol`.
pub fn roundoff_floor(rtol: f64) -> f64 {
    64.0 * f64::EPSILON / rtol
}

/// Weighted RMS size (1) of a perturbation `(eq, ep)` of the state of `sys`
/// whose weights, from [`ErrorScales::weights`], are `w`.
pub fn weighted_norm(sys: &TetherSystem, w: &[f64], eq: &[Vec3], ep: &[Vec3]) -> f64 {
    let n = sys.segments();
    let blocks = eq.len();
    let mut sum = 0.0;
    let (block_w, segment_w) = w.split_at(2 * blocks);
    for ((wb, e), f) in block_w.chunks_exact(2).zip(eq).zip(ep) {
        sum += e.norm_squared() * (wb[0] * wb[0]) + f.norm_squared() * (wb[1] * wb[1]);
    }
    let pairs = eq[1..]
        .iter()
        .zip(&eq[2..])
        .zip(ep[1..].iter().zip(&ep[2..]));
    // Per segment: the axial part of the relative error weighted by w_a,
    // the transverse part by w_t, the relative velocity error by w_v:
    // (w_a e_a)^2 + w_t^2 (|e|^2 - e_a^2) + w_v^2 |f|^2, with the first
    // two written as (1 - (w_t/w_a)^2) (w_a e_a)^2 + w_t^2 |e|^2 so that
    // neither a projection nor a division is needed here.
    for (ws, ((ei, ej), (fi, fj))) in segment_w.chunks_exact(6).zip(pairs).take(n) {
        let ua = Vec3::new(ws[0], ws[1], ws[2]);
        let de = ej - ei;
        let axial = ua.dot(&de);
        sum += ws[3] * axial * axial + ws[4] * de.norm_squared();
        sum += ws[5] * (fj - fi).norm_squared();
    }
    let prescribed = if sys.a_prescribed { 2 } else { 0 };
    let count = 6 * (blocks - prescribed) + 6 * n;
    (sum / count.max(1) as f64).sqrt()
}

/// Strain of the characteristic tension (1): the gravity-gradient tension
/// `3 m_red Omega^2 L` of the end bodies in central gravity (docs/physics.md
/// section 5, case 2), the weight of B and the tether under uniform gravity;
/// at least 1e-9.
pub fn characteristic_strain(phys: &PhysicsParams, orbit_rate: f64) -> f64 {
    let (ma, mb) = (phys.ends[End::A].mass, phys.ends[End::B].mass);
    let m = if phys.a_fixed {
        mb
    } else {
        ma * mb / (ma + mb)
    };
    let line = &phys.tether;
    let tension = match phys.gravity.model {
        GravityModel::Central => 3.0 * m * orbit_rate * orbit_rate * line.length,
        GravityModel::Uniform => (mb + line.linear_density * line.length) * phys.gravity.g,
    };
    (tension / line.material.ea).max(1e-9)
}

/// Elastic bounce rate of the end bodies on the tether (rad/s), with the
/// reduced mass of the end bodies (B's mass alone when A is prescribed).
pub fn bounce_rate(phys: &PhysicsParams) -> f64 {
    let (ma, mb) = (phys.ends[End::A].mass, phys.ends[End::B].mass);
    let m = if phys.a_fixed {
        mb
    } else {
        ma * mb / (ma + mb)
    };
    (phys.tether.material.ea / (phys.tether.length * m)).sqrt()
}
