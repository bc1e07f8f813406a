//! The controller's parameters and inputs, in SI units. Their names,
//! defaults and supported ranges are rows of the variable table
//! ([`crate::interface`]); this module only holds the values.

use crate::law::Law;

/// Which command the controller drives (`controller.mode`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Mode {
    /// The Rupp law on `reel.tensionCommand` (Tether `reel.mode` = tension).
    #[default]
    Tension = 1,
    /// `reel.rate` = L_p' - rate.gain (L - L_p) (Tether `reel.mode` = rate).
    Rate = 2,
}

/// The parameters. [`Params::default`] holds the defaults of the FMU.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Which command is driven.
    pub mode: Mode,
    /// Rupp gain a on L_p - L_k (1).
    pub a: f64,
    /// Rupp gain b on L_p' / Omega (1).
    pub b: f64,
    /// Rupp gain c on L_k (1).
    pub c: f64,
    /// Length feedback gain K_L (N/m); tunable.
    pub k_l: f64,
    /// Speed feedback gain K_V (N.s/m); tunable.
    pub k_v: f64,
    /// Rate mode: gain on L - L_p (1/s); tunable.
    pub rate_gain: f64,
    /// Program length L_p at the start time (m).
    pub initial_length: f64,
    /// Program speed L_p' at the start time (m/s), positive paying out.
    pub initial_speed: f64,
    /// Target length L_k of the deployment (m).
    pub target_length: f64,
    /// Retrieve after station-keeping.
    pub retrieve: bool,
    /// Time at which retrieval starts (s).
    pub retrieve_time: f64,
    /// Target length of the retrieval (m).
    pub final_length: f64,
    /// Fixed RK4 step of the program integration (s).
    pub step: f64,
    /// Mass of the deployer A (kg).
    pub mass_a: f64,
    /// Mass of the deployed body B (kg).
    pub mass_b: f64,
    /// Tether linear density rho (kg/m).
    pub linear_density: f64,
    /// Gravitational parameter (m^3/s^2).
    pub mu: f64,
    /// Planet radius (m).
    pub radius: f64,
    /// Altitude of the circular orbit (m).
    pub altitude: f64,
}

/// The measured inputs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// Deployed length L (m).
    pub length: f64,
    /// Payout speed L' (m/s), positive paying out.
    pub speed: f64,
    /// Tension at the reel (N), monitored only.
    pub tension_a: f64,
}

/// Everything the host sets: parameters and inputs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Settings {
    /// The parameters.
    pub params: Params,
    /// The inputs.
    pub inputs: Inputs,
}

impl Default for Params {
    /// A SEDS-like deployment: 100 m at 2 m/s to 20 km from a 100 t
    /// deployer with a 500 kg end body, in a 300 km circular orbit.
    fn default() -> Self {
        Params {
            mode: Mode::Tension,
            a: 4.6,
            b: 3.5,
            c: 3.0,
            k_l: 1.0,
            k_v: 1.0,
            rate_gain: 0.01,
            initial_length: 100.0,
            initial_speed: 2.0,
            target_length: 20e3,
            retrieve: false,
            retrieve_time: 21724.0,
            final_length: 1000.0,
            step: 1.0,
            mass_a: 1e5,
            mass_b: 500.0,
            linear_density: 5e-3,
            mu: 3.986004418e14,
            radius: 6378137.0,
            altitude: 300e3,
        }
    }
}

impl Params {
    /// The law these parameters describe.
    pub fn law(&self) -> Law {
        let (ma, mb) = (self.mass_a, self.mass_b);
        Law {
            a: self.a,
            b: self.b,
            c: self.c,
            k_l: self.k_l,
            k_v: self.k_v,
            m_red: ma * mb / (ma + mb),
            rho: self.linear_density,
            omega: (self.mu / (self.radius + self.altitude).powi(3)).sqrt(),
        }
    }

    /// Retrieving (L_k = final length) at time `t` (s).
    pub fn retrieving(&self, t: f64) -> bool {
        self.retrieve && t >= self.retrieve_time
    }

    /// The target length L_k at time `t` (s).
    pub fn target(&self, t: f64) -> f64 {
        if self.retrieving(t) {
            self.final_length
        } else {
            self.target_length
        }
    }
}
