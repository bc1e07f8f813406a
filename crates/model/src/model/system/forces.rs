//! The accelerations: tether tensions, gravity, the environment's forces,
//! the reel's thrust and the rigid bodies' response.

use super::*;

/// Environment forces summed over the system (N, frame components).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnvironmentForces {
    pub drag_tether: Vec3,
    /// The drag on each end body.
    pub drag: Ends<Vec3>,
    pub electrodynamic: Vec3,
}

impl EnvironmentForces {
    /// The sum of all of them (N).
    pub fn total(&self) -> Vec3 {
        self.drag_tether + self.drag[End::A] + self.drag[End::B] + self.electrodynamic
    }
}

/// The frame quantities the environment forces need at one instant.
pub(in crate::model) struct AirFrame<'a> {
    frame: &'a FrameState,
    /// The reference point's offset (m) and rate (m/s), `q[0]`, `p[0]`.
    q0: Vec3,
    p0: Vec3,
    /// The reference velocity (m/s), the frame's angular velocity (rad/s)
    /// and the inertial x and y axes, frame components.
    v_ref: Vec3,
    w: Vec3,
    ex: Vec3,
    ey: Vec3,
}

impl<'a> AirFrame<'a> {
    pub(in crate::model) fn new(f: &'a FrameState, q0: &Vec3, p0: &Vec3) -> Self {
        AirFrame {
            frame: f,
            q0: *q0,
            p0: *p0,
            v_ref: f.rot.transpose() * f.vel,
            w: f.omega_vec(),
            ex: f.rot.transpose() * Vec3::x(),
            ey: f.rot.transpose() * Vec3::y(),
        }
    }

    /// Absolute position (m) and velocity relative to the atmosphere (m/s),
    /// frame components, of a frame point `(x, v)`.
    #[inline]
    pub(in crate::model) fn of(&self, env: &Environment, x: &Vec3, v: &Vec3) -> (Vec3, Vec3) {
        let r = self.frame.k + self.q0 + x;
        let vel = self.v_ref + self.p0 + v + self.w.cross(&(self.q0 + x));
        (r, vel - env.wind(&self.frame.axis, &r))
    }
}

impl TetherSystem {
    #[inline]
    pub fn acceleration(&self, t: f64, q: &[Vec3], p: &[Vec3], a: &mut [Vec3]) -> Evaluation {
        self.acceleration_with(t, q, p, a, &self.masses(t, q, p), Branches::Own)
    }

    /// Accelerations with each segment held on its branch in `taut`
    /// ([`Branches::Held`]), into `a`.
    #[inline]
    pub fn acceleration_held(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        taut: &[bool],
        a: &mut [Vec3],
    ) -> Evaluation {
        let m = self.masses(t, q, p);
        self.acceleration_with(t, q, p, a, &m, self.held(taut))
    }

    /// `taut` as the branches of an evaluation: held where it has one flag
    /// per segment, each segment's own otherwise (a flag vector of another
    /// mesh, which a restored state from a host could hold).
    pub(super) fn held<'a>(&self, taut: &'a [bool]) -> Branches<'a> {
        if taut.len() == self.segments() {
            Branches::Held(taut)
        } else {
            Branches::Own
        }
    }

    /// Gravity difference at node position `x` (frame components).
    fn gravity_difference(&self, f: &FrameState, q0: &Vec3, x: &Vec3) -> Vec3 {
        self.gravity.difference(&f.k, &(q0 + x), &f.axis)
    }

    /// frame components; a segment's force is shared equally by its end
    /// nodes) and return their sums. A prescribed A takes no force.
    pub fn environment_forces(
        &self,
        t: f64,
        f: &FrameState,
        q: &[Vec3],
        p: &[Vec3],
        forces: &mut [Vec3],
    ) -> EnvironmentForces {
        let n = self.segments();
        let mut sums = EnvironmentForces::default();
        let air = AirFrame::new(f, &q[0], &p[0]);
        for s in 0..n {
            let (i, j) = (s + 1, s + 2);
            let (drag, lorentz) = self.segment_environment(t, &air, &q[i], &q[j], &p[i], &p[j]);
            let share = (drag + lorentz) * 0.5;
            if !(self.a_prescribed && i == 1) {
                forces[i] += share;
                sums.drag_tether += drag * 0.5;
                sums.electrodynamic += lorentz * 0.5;
            }
            forces[j] += share;
            sums.drag_tether += drag * 0.5;
            sums.electrodynamic += lorentz * 0.5;
        }
        if !self.a_prescribed {
            sums.drag[End::A] = self.body_environment(End::A, &air, &q[1], &p[1]);
            forces[1] += sums.drag[End::A];
        }
        sums.drag[End::B] = self.body_environment(End::B, &air, &q[n + 1], &p[n + 1]);
        forces[n + 1] += sums.drag[End::B];
        sums
    }

    /// The drag and the electrodynamic force (N, frame components) on the
    /// segment from the node at `(xi, vi)` to the node at `(xj, vj)`.
    #[inline]
    pub(in crate::model) fn segment_environment(
        &self,
        t: f64,
        air: &AirFrame,
        xi: &Vec3,
        xj: &Vec3,
        vi: &Vec3,
        vj: &Vec3,
    ) -> (Vec3, Vec3) {
        let env = &self.environment;
        let d = xj - xi;
        let (r_mid, v_rel) = air.of(env, &((xi + xj) * 0.5), &((vi + vj) * 0.5));
        let drag = env.segment_drag(&d, &r_mid, &v_rel);
        let lorentz = if env.current != 0.0 {
            let b = if air.frame.ground {
                Vec3::zeros()
            } else {
                env.magnetic_field(t, &r_mid, &air.frame.axis, &air.ex, &air.ey)
            };
            env.segment_lorentz(&d, &b)
        } else {
            Vec3::zeros()
        };
        (drag, lorentz)
    }

    /// The drag (N, frame components) on the body at `end`, whose node is
    /// at `(x, v)`.
    #[inline]
    pub(in crate::model) fn body_environment(
        &self,
        end: End,
        air: &AirFrame,
        x: &Vec3,
        v: &Vec3,
    ) -> Vec3 {
        let env = &self.environment;
        let (r, v_rel) = air.of(env, x, v);
        env.body_drag(self.ends[end].drag_area, &r, &v_rel)
    }

    /// The accelerations with the segments on `branches`, into `a`, and
    /// what the evaluation found on the way.
    fn acceleration_with(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        a: &mut [Vec3],
        m: &NodeMasses,
        branches: Branches,
    ) -> Evaluation {
        let n = self.segments();
        for ai in a.iter_mut() {
            *ai = Vec3::zeros();
        }
        // Forces on the nodes (N), then accelerations.
        let (t0, found) = self.tether_forces(t, q, p, a, branches);
        let f = self.frame(t);
        let (external, at_centre) = self.external_forces(t, &f, q, p, a);
        // Accelerations in the non-rotating frame of the reference point,
        // and the mass-weighted mean gravity difference. `a` holds forces
        // (N) until here; rigid ends turn theirs into accelerations first.
        let mut mean = external;
        let mut rigid_node = [None; 2];
        for (slot, (end, centre_force)) in [(End::A, at_centre[0]), (End::B, at_centre[1])]
            .into_iter()
            .enumerate()
        {
            if let Some(gravity) = self.rigid_response(end, &f, q, p, a, m, &centre_force) {
                mean += gravity;
                rigid_node[slot] = Some(self.node_of(end));
            }
        }
        for i in 1..=n + 1 {
            if rigid_node.contains(&Some(i)) {
                continue;
            }
            let g = self.gravity_difference(&f, &q[0], &q[i]);
            let mass = m.at(i);
            mean += g * mass;
            a[i] = a[i] * (1.0 / mass) + g;
        }
        let x = self.extras();
        if let (Some(reel), Some(r)) = (self.tension_reel, x.reel) {
            a[r] = if reel.locked {
                Vec3::zeros()
            } else {
                let commanded = (t0 - reel.command) / reel.inertia;
                Vec3::new(reel.limits.govern(commanded, p[r].x).acceleration, 0.0, 0.0)
            };
        }
        if self.a_prescribed {
            a[0] = Vec3::zeros();
            a[1] = Vec3::zeros();
            for i in 2..=n + 1 {
                a[i] += f.fictitious(&q[i], &p[i]);
            }
        } else {
            // The reference point moves with the centre of mass: its
            // acceleration is the mass-weighted mean gravity difference plus
            // the external forces over the total mass.
            mean /= m.total();
            for i in 1..=n + 1 {
                a[i] += f.fictitious(&q[i], &p[i]) - mean;
            }
            a[0] = mean + f.fictitious(&q[0], &p[0]);
        }
        found
    }

    /// Add the segments' tensions on `branches` and the payout's thrust and
    /// momentum flux to the node forces `a` (N). Returns the tension of
    /// segment 0 at the reel (N) and what the evaluation found.
    #[inline]
    fn tether_forces(
        &self,
        t: f64,
        q: &[Vec3],
        p: &[Vec3],
        a: &mut [Vec3],
        branches: Branches,
    ) -> (f64, Evaluation) {
        let n = self.segments();
        let (_, rate) = self.payout(t, q, p);
        let l0 = self.segment_length(0, t, q, p);
        let rho = self.density;
        let mut u0 = Vec3::zeros();
        let mut t0 = 0.0;
        let mut found = Evaluation {
            switched: 0,
            largest: (f64::NEG_INFINITY, 0),
        };
        for s in 0..n {
            let (i, j) = (s + 1, s + 2);
            let (seg, other) = if s == 0 {
                self.segment_with(0, l0, rate, q, p, branches)
            } else {
                self.segment_with(s, self.seg_len[s], 0.0, q, p, branches)
            };
            found.switched += usize::from(other);
            if seg.tension > found.largest.0 {
                found.largest = (seg.tension, s);
            }
            let f = seg.direction * seg.tension;
            a[i] += f;
            a[j] -= f;
            if s == 0 {
                u0 = seg.direction;
                t0 = seg.tension;
            }
        }
        if rate != 0.0 {
            a[1] -= u0 * (0.5 * rho * rate * rate);
            a[2] += (p[1] + u0 * rate - p[2]) * (0.5 * rho * rate);
        }
        (t0, found)
    }

    /// Add the thrusts, drag and electrodynamic forces to the node forces
    /// `a` (N) in frame `f`. Returns their sum (N) and the parts that act at
    /// the bodies' centres of mass, A and B (N).
    #[inline]
    fn external_forces(
        &self,
        t: f64,
        f: &FrameState,
        q: &[Vec3],
        p: &[Vec3],
        a: &mut [Vec3],
    ) -> (Vec3, [Vec3; 2]) {
        let n = self.segments();
        // External forces on the bodies, from the CM's orbital frame (the
        // reference point follows the CM) to this frame's components. They
        // act at the bodies' centres of mass.
        let mut external = Vec3::zeros();
        let mut at_centre = [Vec3::zeros(); 2];
        let thrust = |end: End| self.ends[end].thrust;
        if thrust(End::A) != Vec3::zeros() || thrust(End::B) != Vec3::zeros() {
            let basis = f.orbital_basis(&q[0], &p[0]);
            let (fa, fb) = (basis * thrust(End::A), basis * thrust(End::B));
            a[n + 1] += fb;
            at_centre[1] += fb;
            external += fb;
            if !self.a_prescribed {
                a[1] += fa;
                at_centre[0] += fa;
                external += fa;
            }
        }
        if self.environment.active() {
            let sums = self.environment_forces(t, f, q, p, a);
            at_centre[0] += sums.drag[End::A];
            at_centre[1] += sums.drag[End::B];
            external += sums.total();
        }
        (external, at_centre)
    }

    /// Replace the force on the rigid body's node at `end` (in `a`, N) by
    /// the rigid-body response (its acceleration), and set its attitude
    /// acceleration. `centre_force` (N) is the part of the node's force that
    /// acts at the centre of mass. Returns the gravity forces on body and
    /// node for the reference point's mean (the body's mass sits at its
    /// centre, and its inertia adds the gravity-gradient force); `None` for a
    /// point mass.
    #[allow(clippy::too_many_arguments)]
    fn rigid_response(
        &self,
        end: End,
        f: &FrameState,
        q: &[Vec3],
        p: &[Vec3],
        a: &mut [Vec3],
        m: &NodeMasses,
        centre_force: &Vec3,
    ) -> Option<Vec3> {
        let (body, k, kin) = self.body_kinematics(end, f, q, p)?;
        let i = self.node_of(end);
        let body_mass = m.body(end);
        let node_mass = m.at(i) - body_mass;
        let g_node = self.gravity_difference(f, &q[0], &q[i]);
        let centre = q[i] - kin.rot * body.attachment;
        let g_centre = self.gravity_difference(f, &q[0], &centre);
        let force = a[i];
        let mut torque = body.torque;
        let mut inertia_force = Vec3::zeros();
        if let Gravity::Central { mu, .. } = self.gravity {
            let r = f.k + q[0] + centre;
            let radial = kin.rot.transpose() * r.normalize();
            torque += rigid_body::gravity_gradient_torque(body, mu, r.norm(), &radial);
            inertia_force = rigid_body::gravity_gradient_force(body, &kin.rot, mu, &r);
        }
        let loads = Loads {
            at_attachment: force - centre_force + g_node * node_mass,
            at_centre: centre_force + g_centre * body_mass + inertia_force,
            torque,
            body_mass,
            node_mass,
        };
        let Some(resp) = rigid_body::respond(body, &kin, &loads) else {
            a[i] = Vec3::repeat(f64::NAN);
            a[k] = Vec3::repeat(f64::NAN);
            return Some(Vec3::zeros());
        };
        let gravity = g_node * node_mass + g_centre * body_mass + inertia_force;
        a[i] = resp.attachment;
        a[k] = rigid_body::phi_acceleration(
            &kin,
            &q[k],
            &p[k],
            &resp.omega_dot,
            &f.omega_vec(),
            &Vec3::new(0.0, 0.0, f.omega_dot),
        );
        Some(gravity)
    }
}
