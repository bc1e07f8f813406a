//! A run's saved state, in the one snapshot encoding of
//! `fmu_core::snapshot`: everything that changes during a run and does
//! not follow from the network file, in a fixed order. Restoring it into
//! a run of the same file and continuing reproduces the original
//! continuation bit for bit.
//!
//! Order: time; the reference trajectory (a Kepler orbit re-based past
//! 1 km, or the fixed ground origin); per segment its broken flag; per
//! rigid body its reference attitude; the applied forces and torques; the
//! breaks; the peaks; the state vectors; the step-size controller, the
//! counters and the implicit method's carried data.

use super::{Break, Network, Run};
use crate::matrix::NetworkMatrix;
use fmu_core::snapshot::{Reader, Writer};
use nalgebra::{Quaternion, UnitQuaternion};
use tether_model::model::frame::{Reference, Trajectory};
use tether_model::model::orbit::KeplerOrbit;
use tether_model::solver::{SolverStats, Vec3};
use topology::LineId;

fn write_vec3(w: &mut Writer, v: &Vec3) {
    v.iter().for_each(|x| w.f64(*x));
}

fn read_vec3(r: &mut Reader) -> Result<Vec3, String> {
    Ok(Vec3::new(r.f64()?, r.f64()?, r.f64()?))
}

fn write_vec3s(w: &mut Writer, v: &[Vec3]) {
    w.u64(v.len() as u64);
    v.iter().for_each(|x| write_vec3(w, x));
}

fn read_vec3s(r: &mut Reader, expected: usize, what: &str) -> Result<Vec<Vec3>, String> {
    let n = r.len(24)?;
    if n != expected {
        return Err(format!(
            "saved state holds {n} {what}, the network has {expected}"
        ));
    }
    (0..n).map(|_| read_vec3(r)).collect()
}

impl Run {
    /// Serialize everything of the run that does not follow from its
    /// network file.
    pub fn save(&self, w: &mut Writer) {
        w.f64(self.t);
        let net = &self.network;
        match net.field.trajectory.reference() {
            Reference::Kepler(k) => {
                w.bool(true);
                w.f64(k.mu);
                write_vec3(w, &k.r0);
                write_vec3(w, &k.v0);
                w.f64(k.epoch);
            }
            Reference::Fixed => w.bool(false),
        }
        w.u64(net.segments.len() as u64);
        net.segments.iter().for_each(|s| w.bool(s.broken));
        w.u64(net.rigid.len() as u64);
        for r in &net.rigid {
            r.body
                .reference
                .quaternion()
                .coords
                .iter()
                .for_each(|x| w.f64(*x));
            write_vec3(w, &r.body.torque);
        }
        write_vec3s(w, &net.external);
        w.f64(net.coupled_time);
        w.u64(net.coupled.len() as u64);
        for c in &net.coupled {
            write_vec3(w, &c.x);
            write_vec3(w, &c.v);
            w.f64(c.t0);
        }
        w.u64(self.breaks.len() as u64);
        for b in &self.breaks {
            w.u64(b.line.index() as u64);
            w.u64(b.segment as u64);
            w.f64(b.t);
            w.f64(b.tension);
            w.f64(b.breaking_tension);
        }
        w.f64s(&self.peaks);
        write_vec3s(w, &self.q);
        write_vec3s(w, &self.p);
        w.opt_f64(self.driver.control.next);
        w.f64(self.driver.control.last_error);
        self.driver.stats.counters().iter().for_each(|c| w.u64(*c));
        w.f64s(&self.driver.carried());
    }

    /// Restore into this run (of the same network file) what
    /// [`Run::save`] wrote. Refuses anything that does not fit the
    /// network, never panics; on an error the run is as it was.
    pub fn load(&mut self, r: &mut Reader) -> Result<(), String> {
        let mut run = self.clone();
        run.load_into(r)?;
        *self = run;
        Ok(())
    }

    /// [`Run::load`] in the order of [`Run::save`].
    fn load_into(&mut self, r: &mut Reader) -> Result<(), String> {
        self.t = finite(r.f64()?, "time")?;
        self.network.load_reference(r)?;
        self.network.load_segments(r)?;
        self.network.load_bodies(r)?;
        self.network.load_inputs(r, self.q.len())?;
        self.load_breaks(r)?;
        self.load_vectors(r)?;
        self.load_driver(r)
    }

    /// The breaks and the peaks.
    fn load_breaks(&mut self, r: &mut Reader) -> Result<(), String> {
        let lines = self.peaks.len();
        let n = r.len(40)?;
        self.breaks = (0..n)
            .map(|_| {
                let line = r.u64()? as usize;
                let segment = r.u64()? as usize;
                if line >= lines {
                    return Err(format!(
                        "saved state holds a break of line {line} of {lines}"
                    ));
                }
                Ok(Break {
                    line: LineId::new(line),
                    segment,
                    t: r.f64()?,
                    tension: r.f64()?,
                    breaking_tension: r.f64()?,
                })
            })
            .collect::<Result<_, String>>()?;
        let peaks = r.f64s()?;
        if peaks.len() != lines {
            return Err(format!(
                "saved state holds {} peaks for {lines} lines",
                peaks.len()
            ));
        }
        self.peaks = peaks;
        Ok(())
    }

    /// The positions and velocities.
    fn load_vectors(&mut self, r: &mut Reader) -> Result<(), String> {
        let blocks = self.q.len();
        self.q = read_vec3s(r, blocks, "positions")?;
        self.p = read_vec3s(r, blocks, "velocities")?;
        if !self
            .q
            .iter()
            .chain(&self.p)
            .all(|v| v.iter().all(|x| x.is_finite()))
        {
            return Err("saved state holds a position or velocity that is not finite".into());
        }
        Ok(())
    }

    /// The step-size controller, the counters and the carried Jacobians.
    fn load_driver(&mut self, r: &mut Reader) -> Result<(), String> {
        self.driver.control.next = r.opt_f64()?;
        self.driver.control.last_error = r.f64()?;
        let mut c = [0u64; 7];
        for x in &mut c {
            *x = r.u64()?;
        }
        self.driver.stats = SolverStats::from_counters(c);
        let carried = r.f64s()?;
        let template = NetworkMatrix::zeros(std::sync::Arc::clone(self.network.pattern()));
        self.driver
            .restore_carried_like(&carried, self.q.len(), &template)
    }
}

impl Network {
    /// The reference trajectory, which must be of this network's gravity.
    fn load_reference(&mut self, r: &mut Reader) -> Result<(), String> {
        let reference = if r.bool()? {
            let (mu, r0, v0, epoch) = (r.f64()?, read_vec3(r)?, read_vec3(r)?, r.f64()?);
            KeplerOrbit::from_state(mu, r0, v0, epoch)
                .map_err(|e| format!("saved state holds an unusable reference orbit: {e}"))?;
            Reference::Kepler(KeplerOrbit { mu, r0, v0, epoch })
        } else {
            Reference::Fixed
        };
        if self.field.in_orbit() != matches!(reference, Reference::Kepler(_)) {
            return Err("saved state holds the reference of another gravity model".into());
        }
        self.field.trajectory = Trajectory::new(reference);
        Ok(())
    }

    /// Which segments broke.
    fn load_segments(&mut self, r: &mut Reader) -> Result<(), String> {
        let n = r.len(1)?;
        if n != self.segments.len() {
            return Err(format!(
                "saved state holds {n} segments, the network has {}",
                self.segments.len()
            ));
        }
        for s in &mut self.segments {
            if r.bool()? {
                s.cut();
            }
        }
        self.mark_broken_lines();
        Ok(())
    }

    /// The rigid bodies' reference attitudes and torques.
    fn load_bodies(&mut self, r: &mut Reader) -> Result<(), String> {
        let n = r.len(56)?;
        if n != self.rigid.len() {
            return Err(format!(
                "saved state holds {n} rigid bodies, the network has {}",
                self.rigid.len()
            ));
        }
        for body in &mut self.rigid {
            let c = [r.f64()?, r.f64()?, r.f64()?, r.f64()?];
            let q = Quaternion::new(c[3], c[0], c[1], c[2]);
            if !c.iter().all(|x| x.is_finite()) || (q.norm() - 1.0).abs() > 1e-6 {
                return Err("saved state holds an attitude that is not a unit quaternion".into());
            }
            body.body.reference = UnitQuaternion::from_quaternion(q);
            body.body.torque = read_vec3(r)?;
        }
        Ok(())
    }

    /// The applied forces on the `blocks` blocks and the coupled points'
    /// motions.
    fn load_inputs(&mut self, r: &mut Reader, blocks: usize) -> Result<(), String> {
        self.external = read_vec3s(r, blocks, "applied forces")?;
        self.coupled_time = finite(r.f64()?, "coupled points' time")?;
        let n = r.len(56)?;
        if n != self.coupled.len() {
            return Err(format!(
                "saved state holds {n} coupled points, the network has {}",
                self.coupled.len()
            ));
        }
        for c in &mut self.coupled {
            c.x = read_vec3(r)?;
            c.v = read_vec3(r)?;
            c.t0 = finite(r.f64()?, "coupled point's time")?;
            if !c.x.iter().chain(c.v.iter()).all(|x| x.is_finite()) {
                return Err("saved state holds a coupled point's motion that is not finite".into());
            }
        }
        Ok(())
    }
}

/// `x` when finite, else a message naming `what`.
fn finite(x: f64, what: &str) -> Result<f64, String> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("saved state holds a {what} that is not finite"))
    }
}

impl Network {
    /// Apply the force `f` (N, frame components) at block `b`'s centre
    /// (a point's or a body's), replacing the one applied before.
    pub fn set_force(&mut self, b: usize, f: Vec3) {
        if let Some(x) = self.external.get_mut(b) {
            *x = f;
        }
    }

    /// Apply the torque `m` (N m, body axes) to rigid body `r`
    /// ([`Network::rigid`]'s index), replacing the one applied before.
    pub fn set_torque(&mut self, r: usize, m: Vec3) {
        if let Some(body) = self.rigid.get_mut(r) {
            body.body.torque = m;
        }
    }
}
