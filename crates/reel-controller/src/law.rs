//! The Rupp-type deployment/retrieval law of docs/physics.md section 8 and the
//! nominal length program it is built on: the in-plane two-body model of a
//! massless tether (the pendulum of varying length in the orbital frame,
//! A >> B), deployed by the nominal term of the law itself. Knows nothing of
//! FMI.

/// The constants of the law and of the program's model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Law {
    /// Gain a on L_p - L_k (1).
    pub a: f64,
    /// Gain b on L_p' / Omega (1).
    pub b: f64,
    /// Gain c on L_k (1); 3 makes the end state the gravity-gradient
    /// equilibrium T = 3 m Omega^2 L_k.
    pub c: f64,
    /// Length feedback gain K_L (N/m).
    pub k_l: f64,
    /// Speed feedback gain K_V (N.s/m).
    pub k_v: f64,
    /// Reduced mass m_A m_B / (m_A + m_B) (kg).
    pub m_red: f64,
    /// Tether linear density rho (kg/m): the command's nominal mass is
    /// m_red + rho L_p / 2.
    pub rho: f64,
    /// Orbit rate Omega (rad/s).
    pub omega: f64,
}

/// State of the nominal program: length L_p (m), speed L_p' (m/s), pitch
/// (rad, in-plane libration from the local vertical) and pitch rate (rad/s).
pub type ProgramState = [f64; 4];

impl Law {
    /// The nominal term m Omega^2 [a (L - L_k) + b L' / Omega + c L_k] (N)
    /// for mass `mass` (kg), length `length` (m), speed `speed` (m/s) and
    /// target length `target` L_k (m). Not clipped.
    pub fn nominal(&self, mass: f64, length: f64, speed: f64, target: f64) -> f64 {
        let w = self.omega;
        mass * w * w * (self.a * (length - target) + self.b * speed / w + self.c * target)
    }

    /// Right-hand side of the program's model towards target length
    /// `target` (m): d/dt (L, L', theta, theta'). The tension is the nominal
    /// term for m_red, clipped at 0.
    pub fn program_rhs(&self, y: &ProgramState, target: f64) -> ProgramState {
        let [length, speed, th, th_dot] = *y;
        let w0 = self.omega;
        let tension = self.nominal(self.m_red, length, speed, target).max(0.0);
        let w = th_dot + w0;
        let (s, c) = libm::sincos(th);
        let accel = length * (w * w - w0 * w0 + 3.0 * w0 * w0 * c * c) - tension / self.m_red;
        let th_acc = -2.0 * speed / length * w - 3.0 * w0 * w0 * s * c;
        [speed, accel, th_dot, th_acc]
    }

    /// One classical RK4 step of length `h` (s) of the program.
    pub fn rk4_step(&self, y: &ProgramState, h: f64, target: f64) -> ProgramState {
        let add = |y: &ProgramState, k: &ProgramState, f: f64| -> ProgramState {
            [
                y[0] + f * k[0],
                y[1] + f * k[1],
                y[2] + f * k[2],
                y[3] + f * k[3],
            ]
        };
        let k1 = self.program_rhs(y, target);
        let k2 = self.program_rhs(&add(y, &k1, h / 2.0), target);
        let k3 = self.program_rhs(&add(y, &k2, h / 2.0), target);
        let k4 = self.program_rhs(&add(y, &k3, h), target);
        let mut out = *y;
        for i in 0..4 {
            out[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        out
    }

    /// The tension command (N) for the measured length `length` (m) and
    /// payout speed `speed` (m/s) against the program state `program`:
    /// `nominal(m_red + rho L_p / 2, L_p, L_p', L_k) + K_L (L - L_p) +
    /// K_V (L' - L_p')`, before clipping. Returns (unclipped command,
    /// nominal term).
    pub fn tension_command(
        &self,
        program: &ProgramState,
        target: f64,
        length: f64,
        speed: f64,
    ) -> (f64, f64) {
        let (lp, vp) = (program[0], program[1]);
        let mass = self.m_red + self.rho * lp / 2.0;
        let nominal = self.nominal(mass, lp, vp, target);
        (
            nominal + self.k_l * (length - lp) + self.k_v * (speed - vp),
            nominal,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law() -> Law {
        let (ma, mb) = (1e5_f64, 500.0_f64);
        Law {
            a: 4.6,
            b: 3.5,
            c: 3.0,
            k_l: 1.0,
            k_v: 1.0,
            m_red: ma * mb / (ma + mb),
            rho: 5e-3,
            omega: (3.986004418e14_f64 / (6378137.0_f64 + 300e3).powi(3)).sqrt(),
        }
    }

    /// With c = 3 the gravity-gradient equilibrium on the vertical at the
    /// target length is a fixed point of the program.
    #[test]
    fn target_on_the_vertical_is_an_equilibrium() {
        let l = law();
        let d = l.program_rhs(&[20e3, 0.0, 0.0, 0.0], 20e3);
        assert!(d.iter().all(|x| x.abs() < 1e-12), "{d:?}");
    }

    /// RK4 converges: halving the step divides the error (against a 64x
    /// finer run) by more than 4. The kink of the clipped tension in the
    /// first minutes lowers the observed order from 4 (ratio 16) to about
    /// 2.5 (ratio 5.5); at the default 1 s step the error after 2000 s is
    /// below 1e-4 m.
    #[test]
    fn rk4_is_fourth_order() {
        let l = law();
        let run = |h: f64| {
            let mut y = [100.0, 2.0, 0.0, 0.0];
            let n = (2000.0 / h).round() as usize;
            for _ in 0..n {
                y = l.rk4_step(&y, h, 20e3);
            }
            y
        };
        let fine = run(0.25 / 16.0);
        let e1 = (run(4.0)[0] - fine[0]).abs();
        let e2 = (run(2.0)[0] - fine[0]).abs();
        let e_default = (run(1.0)[0] - fine[0]).abs();
        assert!(e1 / e2 > 4.0, "{e1} {e2}");
        assert!(e_default < 1e-4, "{e_default}");
    }

    /// The command is the nominal term exactly on the program, and clipping
    /// is left to the caller.
    #[test]
    fn feedback_vanishes_on_the_program() {
        let l = law();
        let p = [5e3, 3.0, 0.1, 0.0];
        let (cmd, nominal) = l.tension_command(&p, 20e3, 5e3, 3.0);
        assert_eq!(cmd, nominal);
        let (cmd2, _) = l.tension_command(&p, 20e3, 5e3 + 2.0, 3.5);
        assert!((cmd2 - cmd - 2.5).abs() < 1e-9);
    }
}
