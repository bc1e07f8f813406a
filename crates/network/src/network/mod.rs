//! A network of lines, points and bodies as a second-order system for the
//! integrators of tether-model, its Jacobians in a [`NetworkMatrix`].
//!
//! Lumped masses: each line node carries half of each neighbouring
//! segment; a point or a body adds its own mass to its node. Every segment
//! follows the tension law of its material (tether-model's
//! [`Material`]: bilinear or low-tension, Kelvin-Voigt damping, slack
//! above zero strain), pulling its two nodes toward each other.
//!
//! This version covers free and fixed points, point-mass and rigid bodies
//! (module `bodies`), uniform gravity (zero for free space) in a ground
//! frame, and central gravity in the rotating frame of a reference orbit
//! (module `orbit`), and coupled points, which a host moves (module
//! `coupled`). A network that needs more (a reel, drag) is refused by
//! [`Network::new`] with a message naming the item.

use crate::matrix::{NetworkMatrix, Pattern};
use std::sync::Arc;
use tether_model::model::tether::{Material, SegmentForce};
use tether_model::solver::{Mat3, SecondOrderSystem, Span, Vec3};
use topology::{Anchor, Block, Law, Layout, LineId, Topology};

pub mod bodies;
#[cfg(test)]
mod bodies_tests;
pub mod breaks;
#[cfg(test)]
mod breaks_tests;
pub mod coupled;
#[cfg(test)]
mod coupled_tests;
mod error_norm;
pub mod orbit;
#[cfg(test)]
mod orbit_tests;
#[cfg(test)]
mod ring_tests;
mod run;
mod saved;
mod slack;
pub mod statics;
#[cfg(test)]
mod tests;

pub use breaks::Break;
pub use error_norm::ErrorScales;
pub use orbit::Field;
pub use run::Run;

/// One end of a segment: a node of the state, or a fixed point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum End {
    /// Block of the state.
    Node(usize),
    /// A fixed point, at this position (m).
    Fixed(Vec3),
    /// An attachment of a rigid body ([`Network::rigid`]'s index) at this
    /// offset from its centre of mass (m, body axes).
    Attached { rigid: usize, offset: Vec3 },
    /// A coupled point ([`Network::coupled`]'s index), moved by the host.
    Coupled(usize),
}

/// One segment of a line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    pub line: LineId,
    /// Its index along the line, from end A.
    pub index: usize,
    pub ends: [End; 2],
    /// Unstretched length (m).
    pub length: f64,
    pub material: Material,
    /// Tension at which it breaks (N); 0: unbreakable.
    pub breaking_tension: f64,
    /// Whether it broke (it then carries no force: module `breaks`).
    pub broken: bool,
}

/// A network ready to integrate: its layout, the pattern of its Jacobian,
/// the masses of its blocks and its segments.
#[derive(Clone, Debug)]
pub struct Network {
    layout: Layout,
    pattern: Arc<Pattern>,
    /// Mass of each block (kg); 0 for the reference block, which carries
    /// no mass of its own (module `orbit`), and for the rigid bodies'
    /// attitude blocks (whose inertia is the body's).
    masses: Vec<f64>,
    /// The rigid bodies.
    rigid: Vec<bodies::Rigid>,
    /// Per line, whether it broke (module `breaks`).
    line_broken: Vec<bool>,
    /// Forces applied at each block (N, frame components): the inputs.
    external: Vec<Vec3>,
    /// The coupled points' motions, and the time they were last given at
    /// (s, from the run's start).
    coupled: Vec<coupled::Coupled>,
    coupled_time: f64,
    segments: Vec<Segment>,
    /// The frame of the positions and the gravity.
    field: Field,
    /// The scales of the error norm.
    scales: ErrorScales,
}

/// Why a topology cannot be built into a network (yet): the item and
/// what it needs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Unsupported(pub String);

impl std::fmt::Display for Unsupported {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Unsupported {}

impl Network {
    /// The network of `topology` with its file's segment counts.
    pub fn new(topology: &Topology) -> Result<Network, Unsupported> {
        supported(topology)?;
        let layout = Layout::initial(topology).map_err(|e| Unsupported(e.to_string()))?;
        let pattern = Arc::new(pattern_of(&layout)?);
        let rigid = bodies::rigid_bodies(topology, &layout).map_err(Unsupported)?;
        let coupled = coupled::coupled_points(topology);
        let segments = segments_of(topology, &layout, &rigid, &coupled);
        let masses = masses_of(topology, &layout, &rigid, &segments);
        let attitude = |b: usize| matches!(layout.blocks()[b], Block::Attitude(_));
        if let Some(b) = (1..masses.len()).find(|&b| masses[b] <= 0.0 && !attitude(b)) {
            return Err(Unsupported(format!(
                "block {b} ({:?}) has no mass: give its point, body or line a mass",
                layout.blocks()[b]
            )));
        }
        let mut network = Network {
            layout,
            pattern,
            external: vec![Vec3::zeros(); masses.len()],
            line_broken: vec![false; topology.lines.len()],
            coupled,
            coupled_time: 0.0,
            masses,
            rigid,
            segments,
            field: Field::of(topology),
            scales: ErrorScales {
                length_scale: 1.0,
                omega_ref: 1.0,
                omega_wave: Vec::new(),
                strain_scale: Vec::new(),
            },
        };
        let (q, p) = network.initial_state(topology);
        network.scales = ErrorScales::new(&network, &q, &p);
        Ok(network)
    }

    /// The layout of the state.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// The structure of the Jacobians.
    pub fn pattern(&self) -> &Arc<Pattern> {
        &self.pattern
    }

    /// Mass of each block (kg).
    pub fn masses(&self) -> &[f64] {
        &self.masses
    }

    /// The segments, line by line from end A.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// The state at t = 0 (positions m, velocities m/s): points and bodies
    /// where the file puts them, each line's interior nodes evenly along
    /// the straight line between its ends, moving as they do in between;
    /// in orbit, measured from the reference block where it follows the
    /// centre of mass (module `orbit`).
    pub fn initial_state(&self, topology: &Topology) -> (Vec<Vec3>, Vec<Vec3>) {
        let n = self.layout.len();
        let (mut q, mut p) = (vec![Vec3::zeros(); n], vec![Vec3::zeros(); n]);
        for (b, block) in self.layout.blocks().iter().enumerate() {
            let (x, v) = match *block {
                Block::Point(id) => {
                    let point = &topology.points[id.index()];
                    (point.position, point.velocity)
                }
                Block::Body(id) => {
                    let body = &topology.bodies[id.index()];
                    (body.position, body.velocity)
                }
                // phi = 0 at the file's attitude, phi' = J_r(0)^-1 w_rel =
                // the file's angular velocity.
                Block::Attitude(id) => match topology.bodies[id.index()].kind {
                    topology::BodyKind::Rigid(r) => ([0.0; 3], r.angular_velocity),
                    topology::BodyKind::Point => continue,
                },
                _ => continue,
            };
            q[b] = Vec3::from(x);
            p[b] = Vec3::from(v);
        }
        for (l, line) in topology.lines.iter().enumerate() {
            let id = LineId::new(l);
            let n_seg = line.segments.len();
            let at = |anchor| anchor_state(topology, anchor);
            let ((xa, va), (xb, vb)) = (at(line.a), at(line.b));
            for k in 1..n_seg {
                if let Some(b) = self.layout.line_node(id, k) {
                    let f = k as f64 / n_seg as f64;
                    q[b] = xa + (xb - xa) * f;
                    p[b] = va + (vb - va) * f;
                }
            }
        }
        self.state_from_frame(q, p)
    }

    /// Position and velocity of a segment end at time `t` (s).
    fn end_state(&self, end: End, t: f64, q: &[Vec3], p: &[Vec3]) -> (Vec3, Vec3) {
        match end {
            End::Node(b) => (q[b], p[b]),
            End::Fixed(x) => (x, Vec3::zeros()),
            End::Attached { rigid, offset } => self.rigid[rigid].point(q, p, &offset),
            End::Coupled(c) => self.coupled[c].at(t),
        }
    }

    /// The force state of segment `s` at `(q, p)`, at the time the coupled
    /// points were last given at (a run keeps it at its own time between
    /// advances).
    pub fn segment_force(&self, s: &Segment, q: &[Vec3], p: &[Vec3]) -> SegmentForce {
        self.segment_force_at(s, self.coupled_time, q, p)
    }

    /// The force state of segment `s` at `(t, q, p)`.
    pub fn segment_force_at(&self, s: &Segment, t: f64, q: &[Vec3], p: &[Vec3]) -> SegmentForce {
        let (xa, va) = self.end_state(s.ends[0], t, q, p);
        let (xb, vb) = self.end_state(s.ends[1], t, q, p);
        s.material.segment(&(xb - xa), &(vb - va), s.length, 0.0)
    }

    /// Kinetic energy (J) in a frame that does not rotate (uniform
    /// gravity): of the blocks' masses, and of the rigid bodies' rotation.
    pub fn kinetic_energy(&self, q: &[Vec3], p: &[Vec3]) -> f64 {
        let translation: f64 = self
            .masses
            .iter()
            .zip(p)
            .map(|(m, v)| 0.5 * m * v.norm_squared())
            .sum();
        let rotation: f64 = self
            .rigid
            .iter()
            .map(|r| {
                let w = r.kinematics(q, p, &Vec3::zeros()).omega;
                tether_model::model::rigid_body::rotational_energy(&r.body, &w)
            })
            .sum();
        translation + rotation
    }

    /// Strain energy of the segments (J) plus the potential of uniform
    /// gravity (J, zero at z = 0; in orbit, the strain energy alone).
    pub fn potential_energy(&self, q: &[Vec3], p: &[Vec3]) -> f64 {
        let strain: f64 = self
            .segments
            .iter()
            .map(|s| {
                let f = self.segment_force(s, q, p);
                s.material.strain_energy(f.strain.max(0.0), s.length)
            })
            .sum();
        let weight: f64 = self
            .masses
            .iter()
            .zip(q)
            .map(|(m, x)| -m * self.uniform_gravity().dot(x))
            .sum();
        strain + weight
    }
}

impl Network {
    /// Uniform gravity's acceleration (m/s^2, along -z); zero in orbit.
    fn uniform_gravity(&self) -> Vec3 {
        match self.field.gravity {
            tether_model::model::gravity::Gravity::Uniform { g } => Vec3::new(0.0, 0.0, -g),
            _ => Vec3::zeros(),
        }
    }

    /// The accelerations at `(t, q, p)` with the segments on their own
    /// branches (`held` None) or held on the given ones, into `a`; returns
    /// how many segments are on another branch than their own.
    fn acceleration_with(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        held: Option<&[bool]>,
        a: &mut [Vec3],
    ) -> usize {
        // The forces (N) first, into `a`.
        a.iter_mut().for_each(|x| *x = Vec3::zeros());
        let mut switched = 0;
        for (k, s) in self.segments.iter().enumerate() {
            let (f, other) = self.segment_held(s, t, q, p, held.map(|h| h[k]));
            switched += usize::from(other);
            let pull = f.direction * f.tension;
            for (end, force) in [(s.ends[0], pull), (s.ends[1], -pull)] {
                match end {
                    End::Node(b) => a[b] += force,
                    End::Fixed(_) | End::Coupled(_) => {}
                    End::Attached { rigid, offset } => {
                        // The force at the centre, its torque (N m, body
                        // axes) in the attitude's entry.
                        let r = &self.rigid[rigid];
                        a[r.block] += force;
                        a[r.attitude] += offset.cross(&(r.rotation(q).transpose() * force));
                    }
                }
            }
        }
        if self.external.iter().any(|f| *f != Vec3::zeros()) {
            a.iter_mut().zip(&self.external).for_each(|(a, f)| *a += f);
        }
        if !self.rigid.is_empty() {
            let f = self.field.frame(t);
            self.attitude_accelerations(&f, q, p, a);
        }
        if self.field.in_orbit() {
            self.orbit_accelerations(t, q, p, a);
            return switched;
        }
        let gravity = self.uniform_gravity();
        for (ab, &m) in a.iter_mut().zip(&self.masses) {
            if m > 0.0 {
                *ab = *ab / m + gravity;
            }
        }
        a[0] = Vec3::zeros();
        switched
    }

    /// `da/dq` and `da/dp` at `(t, q, p)`, the segments on their own
    /// branches or held as in [`Self::acceleration_with`].
    fn jacobian_with(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        held: Option<&[bool]>,
        dq: &mut NetworkMatrix,
        dp: &mut NetworkMatrix,
    ) {
        dq.reset(&self.pattern);
        dp.reset(&self.pattern);
        for (n, s) in self.segments.iter().enumerate() {
            let (f, _) = self.segment_held(s, t, q, p, held.map(|h| h[n]));
            // The force on end A is T u(d), d = x_B - x_A: its derivative
            // with respect to d is (k, c); on end B the force is opposite.
            let (k, c) = s.material.segment_jacobian(&f, s.length);
            if s.ends.iter().any(|e| matches!(e, End::Attached { .. })) {
                self.attached_segment_jacobian(s, q, (&k, &c), dq, dp);
                continue;
            }
            let nodes = s.ends.map(|e| match e {
                End::Node(b) => Some(b),
                _ => None,
            });
            for (side, sign) in [(0, 1.0), (1, -1.0)] {
                let Some(r) = nodes[side] else { continue };
                let inv_m = sign / self.masses[r];
                for (other, d_sign) in [(0, -1.0), (1, 1.0)] {
                    let Some(col) = nodes[other] else { continue };
                    *dq.block_mut(r, col) += k * (inv_m * d_sign);
                    *dp.block_mut(r, col) += c * (inv_m * d_sign);
                }
            }
        }
        if !self.rigid.is_empty() {
            let f = self.field.frame(t);
            self.attitude_jacobian(t, &f, q, p, held, dq, dp);
        }
        if self.field.in_orbit() {
            self.orbit_jacobian(t, q, dq, dp);
        }
    }

    /// The part of the Jacobian of a segment with an end at a rigid body,
    /// its force Jacobians `(k, c)` (N/m, N s/m, with respect to `x_B -
    /// x_A`): each end's rows ([`Self::end_rows`]) times the force's
    /// change with each end's columns ([`Self::end_columns`]).
    fn attached_segment_jacobian(
        &self,
        s: &Segment,
        q: &[Vec3],
        (k, c): (&Mat3, &Mat3),
        dq: &mut NetworkMatrix,
        dp: &mut NetworkMatrix,
    ) {
        for (side, sign) in [(0, 1.0), (1, -1.0)] {
            for (row, to_row) in self.end_rows(s.ends[side], q).into_iter().flatten() {
                for (other, d_sign) in [(0, -1.0), (1, 1.0)] {
                    for (col, from_col) in self.end_columns(s.ends[other], q).into_iter().flatten()
                    {
                        let scale = sign * d_sign;
                        *dq.block_mut(row, col) += to_row * (k * scale) * from_col;
                        *dp.block_mut(row, col) += to_row * (c * scale) * from_col;
                    }
                }
            }
        }
    }
}

impl SecondOrderSystem for Network {
    type Matrix = NetworkMatrix;

    fn acceleration(&self, t: f64, q: &[Vec3], p: &[Vec3], a: &mut [Vec3]) {
        self.acceleration_with(t, q, p, None, a);
    }

    fn jacobian(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        dq: &mut NetworkMatrix,
        dp: &mut NetworkMatrix,
    ) {
        self.jacobian_with(t, q, p, None, dq, dp);
    }

    fn branches(&self, t: f64, q: &[Vec3], p: &[Vec3], b: &mut Vec<bool>) {
        self.taut_segments(t, q, p, b);
    }

    fn acceleration_held(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        b: &[bool],
        a: &mut [Vec3],
    ) -> usize {
        self.acceleration_with(t, q, p, self.held(b), a)
    }

    fn first_switch(&self, span: &Span, b: &[bool]) -> Option<f64> {
        Network::first_switch(self, span, b)
    }

    fn jacobian_held(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        b: &[bool],
        dq: &mut NetworkMatrix,
        dp: &mut NetworkMatrix,
    ) {
        self.jacobian_with(t, q, p, self.held(b), dq, dp);
    }

    fn error_weights(&self, q: &[Vec3], p: &[Vec3], rtol: f64, w: &mut Vec<f64>) {
        self.scales.weights(self, q, p, rtol, w);
    }

    fn weighted_norm(&self, w: &[f64], eq: &[Vec3], ep: &[Vec3]) -> f64 {
        error_norm::weighted_norm(self, w, eq, ep)
    }
}

/// The segments of `t`'s lines, line by line from end A, each end a block
/// of `layout`, a rigid body's attachment, a coupled point or a fixed one.
fn segments_of(
    t: &Topology,
    layout: &Layout,
    rigid: &[bodies::Rigid],
    coupled: &[coupled::Coupled],
) -> Vec<Segment> {
    let mut segments = Vec::new();
    for (l, line) in t.lines.iter().enumerate() {
        let id = LineId::new(l);
        let n = line.segments.len();
        for (k, s) in line.segments.iter().enumerate() {
            let end = |node| segment_end(t, layout, rigid, coupled, id, node, n);
            segments.push(Segment {
                line: id,
                index: k,
                ends: [end(k), end(k + 1)],
                length: s.length,
                material: Material {
                    ea: s.ea,
                    damping: s.damping,
                    kappa: match s.law {
                        Law::Bilinear => 0.0,
                        Law::LowTension { kappa } => kappa,
                    },
                },
                breaking_tension: s.breaking_tension,
                broken: false,
            });
        }
    }
    segments
}

/// Node `node` (0 to `n`) of line `id` as a segment end.
fn segment_end(
    t: &Topology,
    layout: &Layout,
    rigid: &[bodies::Rigid],
    coupled: &[coupled::Coupled],
    id: LineId,
    node: usize,
    n: usize,
) -> End {
    let line = &t.lines[id.index()];
    let anchor = if node == 0 { line.a } else { line.b };
    match (layout.line_node(id, node), anchor) {
        (Some(b), Anchor::Body { body, attachment }) if node == 0 || node == n => {
            match rigid.iter().position(|r| r.id == body) {
                Some(r) => End::Attached {
                    rigid: r,
                    offset: Vec3::from(t.bodies[body.index()].attachments[attachment].offset),
                },
                None => End::Node(b),
            }
        }
        (Some(b), _) => End::Node(b),
        (None, Anchor::Point(p)) => match coupled.iter().position(|c| c.point == p) {
            Some(c) => End::Coupled(c),
            None => End::Fixed(anchor_position(t, anchor)),
        },
        (None, _) => End::Fixed(anchor_position(t, anchor)),
    }
}

/// The lumped mass of each block of `layout` (kg): its point's or body's
/// own, and half of each segment next to it (at a rigid body's centre).
fn masses_of(
    t: &Topology,
    layout: &Layout,
    rigid: &[bodies::Rigid],
    segments: &[Segment],
) -> Vec<f64> {
    let mut masses = vec![0.0; layout.len()];
    for (i, p) in t.points.iter().enumerate() {
        if let Some(b) = layout.point(topology::PointId::new(i)) {
            masses[b] += p.mass;
        }
    }
    for (i, body) in t.bodies.iter().enumerate() {
        if let Some(b) = layout.body(topology::BodyId::new(i)) {
            masses[b] += body.mass;
        }
    }
    for s in segments {
        let half = 0.5 * t.lines[s.line.index()].segments[s.index].mass();
        for e in s.ends {
            match e {
                End::Node(b) => masses[b] += half,
                End::Attached { rigid: r, .. } => masses[rigid[r].block] += half,
                End::Fixed(_) | End::Coupled(_) => {}
            }
        }
    }
    masses
}

/// Refuse what this version does not model, naming the item.
fn supported(t: &Topology) -> Result<(), Unsupported> {
    if t.environment.atmosphere {
        return Err(Unsupported(
            "environment.atmosphere = true: drag on networks is not modelled yet; use false".into(),
        ));
    }
    for l in &t.lines {
        if l.reel.is_some() {
            return Err(Unsupported(format!(
                "line {}: reels are not modelled yet",
                l.name
            )));
        }
    }
    Ok(())
}

/// The pattern of a layout: the reference block as a chain of its own,
/// then the layout's chains, then its border; the layout's couplings
/// between a chain and the border as links, within the border as the
/// corner.
fn pattern_of(layout: &Layout) -> Result<Pattern, Unsupported> {
    let border = layout.border();
    let mut lengths = vec![1];
    lengths.extend(layout.chains().iter().map(|c| c.len()));
    let (mut links, mut corner) = (Vec::new(), Vec::new());
    for (i, j) in layout.couplings() {
        match (layout.in_border(i), layout.in_border(j)) {
            (false, false) => {}
            (false, true) => links.push((i, j - border.start)),
            (true, false) => links.push((j, i - border.start)),
            (true, true) => corner.push((i - border.start, j - border.start)),
        }
    }
    Pattern::new(&lengths, border.len(), &links, &corner).map_err(|e| Unsupported(e.0))
}

/// Where a point or a body attachment is at t = 0 (m), and how it moves
/// (m/s): a point body's attachments are at its centre, a rigid body's at
/// their offsets turned by its attitude, moving with its rate.
fn anchor_state(t: &Topology, anchor: Anchor) -> (Vec3, Vec3) {
    match anchor {
        Anchor::Point(id) => {
            let p = &t.points[id.index()];
            (Vec3::from(p.position), Vec3::from(p.velocity))
        }
        Anchor::Body { body, attachment } => {
            let b = &t.bodies[body.index()];
            let (x, v) = (Vec3::from(b.position), Vec3::from(b.velocity));
            let topology::BodyKind::Rigid(r) = b.kind else {
                return (x, v);
            };
            let [w, i, j, k] = r.attitude;
            let rot =
                nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, i, j, k))
                    .to_rotation_matrix()
                    .into_inner();
            let d = Vec3::from(b.attachments[attachment].offset);
            let w_rel = Vec3::from(r.angular_velocity);
            (x + rot * d, v + rot * w_rel.cross(&d))
        }
    }
}

/// Where a point or a body attachment is at t = 0 (m).
fn anchor_position(t: &Topology, anchor: Anchor) -> Vec3 {
    anchor_state(t, anchor).0
}
