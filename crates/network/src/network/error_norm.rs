//! The error norm of a network's state, after the Tether's
//! (crates/model/src/model/error_norm.rs): node positions and velocities
//! against the network's size and characteristic rate; along each segment
//! the error changes the strain, hence the tension, and is measured
//! against the strain (so that tensions come out accurate to about the
//! relative tolerance of their size); across it the error turns the
//! segment and is measured against its length.

use super::{End, Network};
use tether_model::model::error_norm::{roundoff_floor, SegmentScales};
use tether_model::model::gravity::Gravity;
use tether_model::solver::{Mat3, Vec3};

/// The characteristic scales of one network, fixed when it is built.
#[derive(Clone, Debug, PartialEq)]
pub struct ErrorScales {
    /// Length scale of node positions (m): the longest line.
    pub length_scale: f64,
    /// Characteristic rate of the whole network's motion (rad/s): the
    /// fastest of its initial speeds over its size, the pendulum rate
    /// `sqrt(g / L)` (in orbit, the libration rate `sqrt(3) n` of mean
    /// motion `n`), and 1e-3 rad/s.
    pub omega_ref: f64,
    /// Per line: the rate of its elastic bounce `sqrt(EA / (L m))` (rad/s,
    /// `m` the heaviest block at its ends), for the velocity scales of
    /// its segments' length changes.
    pub omega_wave: Vec<f64>,
    /// Per line: its characteristic strain (1), the floor of the scale of
    /// its strain errors: its largest initial strain, or the strain of the
    /// weight it may carry (in orbit, the gravity-gradient tension
    /// `3 (M/4) n^2 L` of the whole mass M split in two halves L apart, as
    /// the Tether's of its reduced mass), at least 1e-9.
    pub strain_scale: Vec<f64>,
}

impl ErrorScales {
    /// The scales of `net` at its initial state `(q, p)`.
    pub fn new(net: &Network, q: &[Vec3], p: &[Vec3]) -> ErrorScales {
        let lines = net
            .segments
            .iter()
            .map(|s| s.line.index() + 1)
            .max()
            .unwrap_or(0);
        let mut length = vec![0.0; lines];
        let mut ea = vec![0.0f64; lines];
        let mut end_mass = vec![0.0f64; lines];
        let mut strain = vec![1e-9f64; lines];
        for s in &net.segments {
            let l = s.line.index();
            length[l] += s.length;
            ea[l] = ea[l].max(s.material.ea);
            for e in s.ends {
                let block = match e {
                    End::Node(b) => b,
                    End::Attached { rigid, .. } => net.rigid[rigid].block,
                    End::Fixed(_) | End::Coupled(_) => continue,
                };
                end_mass[l] = end_mass[l].max(net.masses[block]);
            }
            strain[l] = strain[l].max(net.segment_force(s, q, p).strain);
        }
        let length_scale = length.iter().copied().fold(1e-3, f64::max);
        // The speeds of the blocks, not the reference block's drift.
        let speed = p.iter().skip(1).map(|v| v.norm()).fold(0.0, f64::max);
        let total_mass: f64 = net.masses.iter().sum();
        // Acceleration (m/s^2) of the characteristic load: the weight, or
        // the tidal pull on half the mass.
        let (g, mass) = match net.field.gravity {
            Gravity::Uniform { g } => (g, total_mass),
            Gravity::Central { .. } => {
                let n = net.field.orbit_rate;
                (3.0 * n * n * length_scale, 0.25 * total_mass)
            }
        };
        let omega_ref = (speed / length_scale)
            .max((g / length_scale).sqrt())
            .max(1e-3);
        let omega_wave = (0..lines)
            .map(|l| (ea[l] / (length[l].max(1e-9) * end_mass[l].max(1e-9))).sqrt())
            .collect();
        for l in 0..lines {
            strain[l] = strain[l].max(mass * g / ea[l].max(1e-9));
        }
        ErrorScales {
            length_scale,
            omega_ref,
            omega_wave,
            strain_scale: strain,
        }
    }

    /// The weights of the error norm at `(q, p)` for relative tolerance
    /// `rtol`, into `w`: two per block (position, velocity; zero for a
    /// reference block that does not move; an attitude's in radians and
    /// against the characteristic rate), then six per segment (its unit
    /// direction times the axial weight, the axial correction
    /// `1 - (w_t/w_a)^2`, and the squared transverse and velocity
    /// weights), then eighteen per rigid body: its attitude matrix `R` and
    /// `J_r(phi)`, by which an attitude error moves its attachments.
    pub fn weights(&self, net: &Network, q: &[Vec3], p: &[Vec3], rtol: f64, w: &mut Vec<f64>) {
        let (l, om) = (self.length_scale, self.omega_ref);
        let floor = roundoff_floor(rtol);
        w.clear();
        for (b, (x, v)) in q.iter().zip(p).enumerate() {
            if net.is_attitude(b) {
                w.extend([1.0, 1.0 / (v.norm() + om)]);
            } else if net.moves(b) {
                w.extend([1.0 / (x.norm() + l), 1.0 / (v.norm() + om * l)]);
            } else {
                w.extend([0.0, 0.0]);
            }
        }
        for s in &net.segments {
            let line = s.line.index();
            // The coupled points where they were last given: weights only.
            let (xa, va) = net.end_state(s.ends[0], net.coupled_time, q, p);
            let (xb, vb) = net.end_state(s.ends[1], net.coupled_time, q, p);
            let seg = SegmentScales {
                length: s.length,
                strain: self.strain_scale[line],
                roundoff: floor * (xa.norm() + xb.norm() + s.length),
                rate: self.omega_wave[line].max(om),
            };
            w.extend(seg.weights(&(xb - xa), &(vb - va)));
        }
        for r in &net.rigid {
            w.extend(r.rotation(q).iter());
            w.extend(tether_model::model::rigid_body::right_jacobian(&q[r.attitude]).iter());
        }
    }
}

/// Weighted RMS size (1) of a perturbation `(eq, ep)` of the state of
/// `net` whose weights, from [`ErrorScales::weights`], are `w`.
pub fn weighted_norm(net: &Network, w: &[f64], eq: &[Vec3], ep: &[Vec3]) -> f64 {
    let blocks = eq.len();
    let (block_w, rest) = w.split_at(2 * blocks);
    let (segment_w, rigid_w) = rest.split_at(6 * net.segments.len());
    let mut sum = 0.0;
    for ((wb, e), f) in block_w.chunks_exact(2).zip(eq).zip(ep) {
        sum += e.norm_squared() * (wb[0] * wb[0]) + f.norm_squared() * (wb[1] * wb[1]);
    }
    // An attachment's error: its body's centre's, and the attitude's
    // error e_phi turning its offset d, R (J_r e_phi) x d.
    let error = |end: End, x: &[Vec3]| match end {
        End::Node(b) => x[b],
        End::Fixed(_) | End::Coupled(_) => Vec3::zeros(),
        End::Attached { rigid, offset } => {
            let m = &rigid_w[18 * rigid..18 * rigid + 18];
            let rot = Mat3::from_column_slice(&m[..9]);
            let jr = Mat3::from_column_slice(&m[9..]);
            let r = &net.rigid[rigid];
            x[r.block] + rot * (jr * x[r.attitude]).cross(&offset)
        }
    };
    // Per segment, as the Tether's: (w_a e_a)^2 + w_t^2 (|e|^2 - e_a^2) +
    // w_v^2 |f|^2 of the relative error e, its axial part e_a and the
    // relative velocity error f.
    for (ws, s) in segment_w.chunks_exact(6).zip(&net.segments) {
        let ua = Vec3::new(ws[0], ws[1], ws[2]);
        let de = error(s.ends[1], eq) - error(s.ends[0], eq);
        let df = error(s.ends[1], ep) - error(s.ends[0], ep);
        let axial = ua.dot(&de);
        sum += ws[3] * axial * axial + ws[4] * de.norm_squared();
        sum += ws[5] * df.norm_squared();
    }
    let moving = (0..blocks).filter(|&b| net.moves(b)).count();
    let count = 6 * moving + 6 * net.segments.len();
    (sum / count.max(1) as f64).sqrt()
}
