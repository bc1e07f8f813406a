//! The system's inputs as data: each one the linear analysis can read and
//! perturb (the FMU's input variables, in the model's units).

use super::end::End;
use super::system::TetherSystem;

/// One input of the system.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// Thrust on an end (N), component 0 radial, 1 along-track, 2 normal
    /// in the CM's orbital frame.
    Thrust(End, usize),
    /// Torque on a rigid end body (N m), body axis component.
    Torque(End, usize),
    /// The tension-mode reel's braking tension (N).
    TensionCommand,
    /// The rate-mode reel's payout rate during the step (m/s).
    ReelRate,
    /// The tether current (A).
    Current,
}

impl TetherSystem {
    /// The inputs that act on this system: thrusts (not on a prescribed
    /// A), torques on rigid bodies, the reel's command of its mode, the
    /// current.
    pub fn inputs(&self) -> Vec<Input> {
        let mut v = Vec::new();
        for end in End::BOTH {
            if !(end == End::A && self.a_prescribed) {
                v.extend((0..3).map(|k| Input::Thrust(end, k)));
            }
        }
        for end in End::BOTH {
            if self.ends[end].rigid.is_some() {
                v.extend((0..3).map(|k| Input::Torque(end, k)));
            }
        }
        v.push(if self.tension_reel.is_some() {
            Input::TensionCommand
        } else {
            Input::ReelRate
        });
        v.push(Input::Current);
        v
    }

    /// The value of input `i`.
    pub fn input(&self, i: Input) -> f64 {
        match i {
            Input::Thrust(end, k) => self.ends[end].thrust[k],
            Input::Torque(end, k) => self.ends[end].rigid.as_ref().map_or(0.0, |b| b.torque[k]),
            Input::TensionCommand => self.tension_reel.map_or(0.0, |r| r.command),
            Input::ReelRate => self.reel_rate,
            Input::Current => self.environment.current,
        }
    }

    /// Set input `i` to `value`.
    pub fn set_input(&mut self, i: Input, value: f64) {
        match i {
            Input::Thrust(end, k) => self.ends[end].thrust[k] = value,
            Input::Torque(end, k) => {
                if let Some(b) = self.ends[end].rigid.as_mut() {
                    b.torque[k] = value;
                }
            }
            Input::TensionCommand => {
                if let Some(r) = self.tension_reel.as_mut() {
                    r.command = value;
                }
            }
            Input::ReelRate => self.reel_rate = value,
            Input::Current => self.environment.current = value,
        }
    }
}

impl Input {
    /// The FMU variable's name and unit.
    pub fn name(self) -> (String, &'static str) {
        const ORBITAL: [&str; 3] = ["radial", "alongTrack", "normal"];
        const BODY: [&str; 3] = ["x", "y", "z"];
        match self {
            Input::Thrust(end, k) => (format!("{}.thrust.{}", end.prefix(), ORBITAL[k]), "N"),
            Input::Torque(end, k) => (format!("{}.torque.{}", end.prefix(), BODY[k]), "N.m"),
            Input::TensionCommand => ("reel.tensionCommand".into(), "N"),
            Input::ReelRate => ("reel.rate".into(), "m/s"),
            Input::Current => ("tether.current".into(), "A"),
        }
    }
}
