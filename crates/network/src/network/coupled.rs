//! Coupled points: points a host moves (a fairlead on a vessel, a robot
//! arm's tip), MoorDyn's coupling. The host gives each one's position and
//! velocity at a communication point; between two, the point moves on at
//! that velocity, `x(t) = x_k + v_k (t - t_k)` (as MoorDyn extrapolates).
//! The lines' forces on it are the network's answer to the host.
//!
//! A coupled point carries no state: its lines end there as at a fixed
//! point, so the layout is unchanged, and it takes the Jacobian of neither.

use super::{End, Network, Run};
use tether_model::solver::Vec3;
use topology::{PointId, PointKind, Topology};

/// One coupled point's motion since the time it was last given at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coupled {
    pub point: PointId,
    /// Position (m) and velocity (m/s) in the frame at the network's
    /// `coupled_time`.
    pub x: Vec3,
    pub v: Vec3,
    /// That time (s, from the run's start).
    pub t0: f64,
}

impl Coupled {
    /// Position (m) and velocity (m/s) at `t` (s).
    pub fn at(&self, t: f64) -> (Vec3, Vec3) {
        (self.x + self.v * (t - self.t0), self.v)
    }
}

/// The coupled points of `t`, where the file puts them, moving as it says.
pub(super) fn coupled_points(t: &Topology) -> Vec<Coupled> {
    t.points
        .iter()
        .enumerate()
        .filter(|(_, p)| p.kind == PointKind::Coupled)
        .map(|(i, p)| Coupled {
            point: PointId::new(i),
            x: Vec3::from(p.position),
            v: Vec3::from(p.velocity),
            t0: 0.0,
        })
        .collect()
}

impl Network {
    /// The coupled points.
    pub fn coupled(&self) -> &[Coupled] {
        &self.coupled
    }

    /// The force of the lines on coupled point `c` (N, frame axes) at
    /// `(q, p)`, where the point was last given.
    pub fn coupled_force(&self, c: usize, q: &[Vec3], p: &[Vec3]) -> Vec3 {
        let mut total = Vec3::zeros();
        for s in &self.segments {
            for (side, sign) in [(0, 1.0), (1, -1.0)] {
                if s.ends[side] == End::Coupled(c) {
                    let f = self.segment_force(s, q, p);
                    total += f.direction * (f.tension * sign);
                }
            }
        }
        total
    }

    /// Move every coupled point on to `t` (s) at its velocity.
    pub(super) fn advance_coupled(&mut self, t: f64) {
        for c in &mut self.coupled {
            (c.x, c.v) = c.at(t);
            c.t0 = t;
        }
        self.coupled_time = t;
    }
}

impl Run {
    /// Give coupled point `c` (a [`Network::coupled`] index) the position
    /// `x` (m) and velocity `v` (m/s, frame) now; it moves on at `v` until
    /// given again. Ignored for an index beyond them.
    pub fn set_coupled(&mut self, c: usize, x: Vec3, v: Vec3) {
        let t = self.t;
        self.network.advance_coupled(t);
        if let Some(point) = self.network.coupled.get_mut(c) {
            point.x = x;
            point.v = v;
            // The state the integrators carried from the last step saw
            // another motion.
            self.driver.reset_history();
        }
    }
}
