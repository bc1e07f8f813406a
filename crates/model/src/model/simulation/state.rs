//! The simulation's part of an FMU state, in the one snapshot encoding of
//! `fmu_core::snapshot`: everything that does not follow from the
//! parameters (which the variable table saves before it), in a fixed order:
//! the inputs and counters, the system's time-varying description, then
//! the state vectors and the integrator's carried data.

use super::Simulation;
use crate::model::events::Peak;
use crate::model::frame::{Reference, Trajectory};
use crate::model::orbit::KeplerOrbit;
use crate::model::outputs::ModesOutputs;
use crate::model::params::Params;
use crate::model::system::TetherSystem;
use crate::model::End;
use crate::solver::step_control::StepControl;
use crate::solver::{SolverStats, Vec3};
use fmu_core::snapshot::{Reader, Writer};
use nalgebra::{Quaternion, UnitQuaternion};

fn write_vec3(w: &mut Writer, v: &Vec3) {
    for x in v.iter() {
        w.f64(*x);
    }
}

fn write_vec3s(w: &mut Writer, v: &[Vec3]) {
    w.u64(v.len() as u64);
    for x in v {
        write_vec3(w, x);
    }
}

fn read_vec3(r: &mut Reader) -> Result<Vec3, String> {
    Ok(Vec3::new(r.f64()?, r.f64()?, r.f64()?))
}

fn read_vec3s(r: &mut Reader) -> Result<Vec<Vec3>, String> {
    let n = r.len(24)?;
    (0..n).map(|_| read_vec3(r)).collect()
}

/// What a saved state holds besides the state vectors, the system and the
/// integrator.
struct Scalars {
    t: f64,
    reel_rate_input: f64,
    thrust: [Vec3; 2],
    current: f64,
    broken: Option<usize>,
    rel_tol: f64,
    min_length_warned: bool,
    control: StepControl,
    stats: SolverStats,
    peak: Peak,
    largest_now: Option<(f64, usize)>,
}

impl Scalars {
    fn of(sim: &Simulation) -> Self {
        Scalars {
            t: sim.t,
            reel_rate_input: sim.reel_rate_input,
            thrust: sim.system.ends.0.each_ref().map(|e| e.thrust),
            current: sim.system.environment.current,
            broken: sim.system.broken_segment,
            rel_tol: sim.rel_tol,
            min_length_warned: sim.min_length_warned,
            control: sim.driver.control,
            stats: sim.driver.stats,
            peak: sim.peak,
            largest_now: sim.largest_now,
        }
    }

    fn write(&self, w: &mut Writer) {
        w.f64(self.t);
        w.f64(self.reel_rate_input);
        write_vec3(w, &self.thrust[0]);
        write_vec3(w, &self.thrust[1]);
        w.f64(self.current);
        w.u64(self.broken.map_or(0, |s| s as u64 + 1));
        w.f64(self.rel_tol);
        w.bool(self.min_length_warned);
        w.f64(self.control.next.unwrap_or(-1.0));
        w.f64(self.control.last_error);
        for c in self.stats.counters() {
            w.u64(c);
        }
        w.f64(self.peak.tension);
        w.f64(self.peak.time);
        w.bool(self.largest_now.is_some());
        let (tension, segment) = self.largest_now.unwrap_or((0.0, 0));
        w.f64(tension);
        w.u64(segment as u64);
    }

    fn read(r: &mut Reader) -> Result<Self, String> {
        let (t, reel_rate_input) = (r.f64()?, r.f64()?);
        let thrust = [read_vec3(r)?, read_vec3(r)?];
        let current = r.f64()?;
        let broken = r.u64()?;
        let (rel_tol, min_length_warned) = (r.f64()?, r.bool()?);
        let (next, last_error) = (r.f64()?, r.f64()?);
        let mut c = [0u64; 7];
        for x in c.iter_mut() {
            *x = r.u64()?;
        }
        let [steps, rejected, rhs_evaluations, jacobians, newton_iterations, newton_failures, switch_rejections] =
            c;
        let peak = Peak {
            tension: r.f64()?,
            time: r.f64()?,
        };
        let (known, largest, segment) = (r.bool()?, r.f64()?, r.u64()?);
        let largest_now = known.then_some((largest, segment as usize));
        let finite = [
            t,
            reel_rate_input,
            current,
            rel_tol,
            last_error,
            peak.tension,
            peak.time,
            largest,
        ]
        .iter()
        .chain(thrust.iter().flat_map(|v| v.iter()))
        .all(|x| x.is_finite());
        if !finite || rel_tol <= 0.0 {
            return Err("saved state holds non-finite or non-positive values".to_string());
        }
        Ok(Scalars {
            t,
            reel_rate_input,
            thrust,
            current,
            broken: broken.checked_sub(1).map(|s| s as usize),
            rel_tol,
            min_length_warned,
            control: StepControl {
                next: if next > 0.0 { Some(next) } else { None },
                last_error,
            },
            stats: SolverStats {
                steps,
                rejected,
                rhs_evaluations,
                jacobians,
                newton_iterations,
                newton_failures,
                switch_rejections,
            },
            peak,
            largest_now,
        })
    }
}

/// The time-varying description of the system: A's body mass, the
/// segments, the reference orbit, the reel, the rigid bodies.
fn write_system(sys: &TetherSystem, w: &mut Writer) {
    w.f64(sys.ends[End::A].mass);
    w.f64(sys.t_ref);
    w.f64(sys.reel_rate);
    w.f64s(&sys.seg_len);
    match sys.trajectory.reference() {
        Reference::Kepler(k) => {
            w.bool(true);
            write_vec3(w, &k.r0);
            write_vec3(w, &k.v0);
            w.f64(k.epoch);
        }
        Reference::Fixed => w.bool(false),
    }
    if let Some(reel) = sys.tension_reel {
        w.f64(reel.command);
        w.bool(reel.locked);
    }
    for body in sys.ends.0.iter().filter_map(|e| e.rigid.as_ref()) {
        write_vec3(w, &body.torque);
        let c = body.reference.quaternion().coords;
        w.f64s(&[c.w, c.x, c.y, c.z]);
    }
}

/// Read what [`write_system`] wrote into `sys`, built from the same
/// parameters.
fn read_system(sys: &mut TetherSystem, params: &Params, r: &mut Reader) -> Result<(), String> {
    let (mass_a_body, t_ref, reel_rate) = (r.f64()?, r.f64()?, r.f64()?);
    let seg_len = r.f64s()?;
    let reference = if r.bool()? {
        let (r0, v0, epoch) = (read_vec3(r)?, read_vec3(r)?, r.f64()?);
        Reference::Kepler(KeplerOrbit {
            mu: params.physics.planet.mu,
            r0,
            v0,
            epoch,
        })
    } else {
        Reference::Fixed
    };
    if let Some(reel) = sys.tension_reel.as_mut() {
        reel.command = r.f64()?;
        reel.locked = r.bool()?;
        if !reel.command.is_finite() {
            return Err("saved state holds a non-finite reel command".to_string());
        }
    }
    for body in sys.ends.0.iter_mut().filter_map(|e| e.rigid.as_mut()) {
        let torque = read_vec3(r)?;
        let [w, x, y, z] = r.f64s()?[..] else {
            return Err("saved state holds a malformed attitude".to_string());
        };
        let quat = Quaternion::new(w, x, y, z);
        if !(quat.norm() > 0.5 && quat.norm() < 2.0 && torque.iter().all(|v| v.is_finite())) {
            return Err("saved state holds a non-finite attitude or torque".to_string());
        }
        body.torque = torque;
        body.reference = UnitQuaternion::from_quaternion(quat);
    }
    let finite = [mass_a_body, t_ref, reel_rate]
        .iter()
        .all(|x| x.is_finite());
    if !finite || seg_len.is_empty() || seg_len.iter().any(|&l| !(l > 0.0 && l.is_finite())) {
        return Err("saved state holds non-finite or non-positive values".to_string());
    }
    sys.ends[End::A].mass = mass_a_body;
    sys.seg_len = seg_len;
    sys.trajectory = Trajectory::new(reference);
    sys.t_ref = t_ref;
    sys.reel_rate = reel_rate;
    Ok(())
}

/// The last linear analysis, if any.
fn write_modes(w: &mut Writer, modes: Option<&ModesOutputs>) {
    w.bool(modes.is_some());
    if let Some(m) = modes {
        w.f64(m.time);
        w.f64s(&m.period);
        w.f64s(&m.damping);
        for (k, o) in m.kind.iter().zip(&m.order) {
            w.u64(*k as u64);
            w.u64(*o as u64);
        }
        w.f64(m.fastest_period);
        w.f64(m.explicit_step);
    }
}

/// Read what [`write_modes`] wrote.
fn read_modes(r: &mut Reader, count: usize) -> Result<Option<ModesOutputs>, String> {
    if !r.bool()? {
        return Ok(None);
    }
    let mut m = ModesOutputs::none(r.f64()?, count);
    let (period, damping) = (r.f64s()?, r.f64s()?);
    if period.len() != count || damping.len() != count {
        return Err("saved state holds a malformed modal analysis".to_string());
    }
    m.period.copy_from_slice(&period);
    m.damping.copy_from_slice(&damping);
    for k in 0..count {
        let (kind, order) = (r.u64()?, r.u64()?);
        m.kind[k] = i32::try_from(kind)
            .map_err(|_| "saved state holds a malformed mode kind".to_string())?;
        m.order[k] = i32::try_from(order)
            .map_err(|_| "saved state holds a malformed mode order".to_string())?;
    }
    m.fastest_period = r.f64()?;
    m.explicit_step = r.f64()?;
    let finite = [m.time, m.fastest_period, m.explicit_step]
        .iter()
        .chain(&m.period)
        .chain(&m.damping)
        .all(|x| x.is_finite());
    if !finite {
        return Err("saved state holds a non-finite modal analysis".to_string());
    }
    Ok(Some(m))
}

impl Simulation {
    /// Serialize everything that does not follow from the parameters.
    pub fn save(&self, w: &mut Writer) {
        Scalars::of(self).write(w);
        write_system(&self.system, w);
        write_vec3s(w, &self.q);
        write_vec3s(w, &self.p);
        w.f64s(&self.driver.carried());
        write_modes(w, self.modes.as_ref());
    }

    /// Restore a state written by [`Simulation::save`] of a simulation of
    /// `params`.
    pub fn load(params: &Params, r: &mut Reader) -> Result<Self, String> {
        let s = Scalars::read(r)?;
        let mut sim = Simulation::new(params, 0.0, 0.0, s.rel_tol)
            .map_err(|e| format!("saved state cannot be rebuilt: {e}"))?;
        read_system(&mut sim.system, params, r)?;
        let (q, p) = (read_vec3s(r)?, read_vec3s(r)?);
        let carried = r.f64s()?;
        let modes = read_modes(r, params.analysis.modes_count())?;
        let blocks = sim.system.segments() + 2 + sim.system.extras().count;
        let finite = q
            .iter()
            .chain(p.iter())
            .flat_map(|v| v.iter())
            .all(|x| x.is_finite());
        if q.len() != blocks || p.len() != blocks || !finite {
            return Err(format!(
                "saved state is inconsistent: {} segments but {} positions and {} velocities, or some not finite",
                sim.system.segments(),
                q.len(),
                p.len()
            ));
        }
        if s.broken.is_some_and(|b| b >= sim.system.segments()) {
            return Err(format!(
                "saved state is inconsistent: segment {} is broken, of {} segments",
                s.broken.map_or(0, |b| b + 1),
                sim.system.segments()
            ));
        }
        sim.driver.restore_carried(&carried, q.len())?;
        let sys = &mut sim.system;
        sys.environment.current = s.current;
        sys.broken_segment = s.broken;
        for (end, body) in sys.ends.iter_mut() {
            body.thrust = s.thrust[end.index()];
        }
        sim.t = s.t;
        sim.q = q;
        sim.p = p;
        sim.reel_rate_input = s.reel_rate_input;
        sim.min_length_warned = s.min_length_warned;
        sim.driver.control = s.control;
        sim.driver.stats = s.stats;
        sim.peak = s.peak;
        sim.largest_now = s.largest_now.filter(|&(_, s)| s < sim.system.segments());
        sim.modes = modes;
        sim.refresh_outputs();
        Ok(sim)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::End;

    fn saved(sim: &Simulation) -> Vec<u8> {
        let mut out = Vec::new();
        sim.save(&mut Writer::new(&mut out));
        out
    }

    /// Every part of the saved state, the optional ones included (a
    /// tension-mode reel, two rigid bodies, a break), survives a round
    /// trip: the restored run saves the same bytes and continues with the
    /// same steps.
    #[test]
    fn a_restored_run_saves_the_same_bytes_and_continues_identically() {
        let params = Params::default().with(|p| {
            p.reel.tension_mode = true;
            p.physics.tether.breaking_tension = 43.0;
            p.physics.ends[End::A].body.rigid = true;
            p.physics.ends[End::B].body.rigid = true;
        });
        let mut sim = Simulation::new(&params, 0.0, 0.5, params.solver.rel_tol).unwrap();
        sim.set_reel_tension(5.0);
        sim.set_thrust(End::B, Vec3::new(0.0, 0.1, 0.0));
        let report = sim.advance(20.0).unwrap();
        assert!(report.broke);
        let bytes = saved(&sim);
        let mut r = Reader::new(&bytes);
        let mut restored = Simulation::load(&params, &mut r).unwrap();
        r.finish().unwrap();
        assert_eq!(bytes, saved(&restored));
        sim.advance(40.0).unwrap();
        restored.advance(40.0).unwrap();
        assert_eq!(sim.outputs(), restored.outputs());
        assert_eq!(sim.stats(), restored.stats());
        for n in [0, 8, bytes.len() / 2, bytes.len() - 1] {
            assert!(
                Simulation::load(&params, &mut Reader::new(&bytes[..n])).is_err(),
                "{n} bytes"
            );
        }
    }

    /// A saved state with one bit flipped in any byte (bit 6, as the misuse
    /// suite's sealed-body case flips it behind a recomputed checksum) is
    /// rejected, or restores a run that steps on without a panic. The
    /// broken segment's index was not checked against the segment count,
    /// and a flip in it (0 -> 64, segment 63 of 4) panicked in the reel's
    /// length; every other byte already held.
    #[test]
    fn a_saved_state_with_a_flipped_bit_is_rejected_or_steps_on() {
        let params = Params::default().with(|p| {
            p.reel.tension_mode = true;
            p.physics.tether.breaking_tension = 43.0;
            p.physics.tether.segments = 4;
            p.physics.ends[End::B].body.rigid = true;
        });
        let mut sim = Simulation::new(&params, 0.0, 0.5, params.solver.rel_tol).unwrap();
        sim.set_reel_tension(5.0);
        sim.advance(20.0).unwrap();
        let bytes = saved(&sim);
        let mut panics = Vec::new();
        for i in 0..bytes.len() {
            let mut bad = bytes.clone();
            bad[i] ^= 0x40;
            let outcome = std::panic::catch_unwind(|| {
                if let Ok(mut restored) = Simulation::load(&params, &mut Reader::new(&bad)) {
                    let t = restored.t;
                    let _ = restored.advance(t + 1.0);
                }
            });
            if outcome.is_err() {
                panics.push(i);
            }
        }
        assert!(
            panics.is_empty(),
            "bytes whose flip panicked, of {}: {panics:?}",
            bytes.len()
        );
    }
}
