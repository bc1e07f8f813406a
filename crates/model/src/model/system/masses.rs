//! The node masses, the centre of mass and the recentring of the state.

use super::*;

/// The lumped masses of the nodes at one instant (kg), indexed like the
/// state (`at(1)` is A, `at(N + 1)` is B): each node carries half of each
/// neighbouring segment, A and B also their bodies. Computed on demand so
/// the right-hand side allocates nothing.
pub struct NodeMasses<'a> {
    seg_len: &'a [f64],
    half_density: f64,
    /// Length of segment 0 now (m).
    l0: f64,
    /// The bodies (kg); A with the tether on its reel now.
    body: Ends<f64>,
}

impl NodeMasses<'_> {
    fn length(&self, s: usize) -> f64 {
        if s == 0 {
            self.l0
        } else {
            self.seg_len[s]
        }
    }

    /// Mass of node `i` (kg), `1 <= i <= N + 1`.
    pub fn at(&self, i: usize) -> f64 {
        let n = self.seg_len.len();
        if i == 1 {
            self.body[End::A] + self.half_density * self.l0
        } else if i == n + 1 {
            self.body[End::B] + self.half_density * self.length(n - 1)
        } else {
            self.half_density * (self.length(i - 2) + self.length(i - 1))
        }
    }

    /// Mass of the body at `end` without any tether node share (kg).
    pub fn body(&self, end: End) -> f64 {
        self.body[end]
    }

    /// Total mass (kg).
    pub fn total(&self) -> f64 {
        (1..=self.seg_len.len() + 1).map(|i| self.at(i)).sum()
    }
}

impl TetherSystem {
    /// The lumped node masses at `(t, q, p)`, computed on demand.
    pub fn masses(&self, t: f64, q: &[Vec3], p: &[Vec3]) -> NodeMasses<'_> {
        let paid = self.payout(t, q, p).0;
        NodeMasses {
            seg_len: &self.seg_len,
            half_density: 0.5 * self.density,
            l0: self.segment_length(0, t, q, p),
            body: Ends::new(
                self.ends[End::A].mass - self.density * paid,
                self.ends[End::B].mass,
            ),
        }
    }

    /// Lumped node masses at `(t, q)` (kg), into `m` (length N + 2; `m[0]`
    /// unused).
    pub fn node_masses(&self, t: f64, q: &[Vec3], p: &[Vec3], m: &mut [f64]) {
        let masses = self.masses(t, q, p);
        m[0] = 0.0;
        for (i, mi) in m.iter_mut().enumerate().skip(1) {
            *mi = masses.at(i);
        }
    }

    /// Centre of mass of the system (m) and its velocity (m/s) relative to
    /// the reference point `q[0]`, frame components; rigid bodies count at
    /// their centres of mass.
    pub fn centre_of_mass(&self, t: f64, q: &[Vec3], p: &[Vec3]) -> (Vec3, Vec3) {
        let n = self.segments();
        let m = self.masses(t, q, p);
        let f = self.frame(t);
        let mut cq = Vec3::zeros();
        let mut cp = Vec3::zeros();
        for i in 1..=n + 1 {
            cq += q[i] * m.at(i);
            cp += p[i] * m.at(i);
        }
        for end in [End::A, End::B] {
            let (dx, dv) = self.body_offset(end, &f, q, p);
            cq += dx * m.body(end);
            cp += dv * m.body(end);
        }
        let total = m.total();
        (cq / total, cp / total)
    }

    /// Move the reference point onto the centre of mass (positions and
    /// velocities), without changing any absolute position. A free system only.
    pub fn recentre(&self, t: f64, q: &mut [Vec3], p: &mut [Vec3]) {
        if self.a_prescribed {
            return;
        }
        let (cq, cp) = self.centre_of_mass(t, q, p);
        q[0] += cq;
        p[0] += cp;
        for i in 1..=self.segments() + 1 {
            q[i] -= cq;
            p[i] -= cp;
        }
    }
}
