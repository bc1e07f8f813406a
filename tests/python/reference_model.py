"""An independent reference for the FMU's lumped-mass tether (docs/physics.md sections 2-4).

Plain numpy + scipy, written from the model's definition only (not from the
FMU's source), deliberately naive: the state is the absolute Earth-centred
inertial (ECI) position and velocity of every node, integrated by
scipy.integrate.solve_ivp(method="DOP853") at a very tight tolerance.

Model (central gravity with J2, no reel, A free, no kappa law, no drag):

- N segments, N+1 nodes; node 0 is body A, node N is body B. Unstretched
  segment length l = L/N. Node masses: A: mA + rho l/2, interior: rho l,
  B: mB + rho l/2.
- Segment i (nodes i, i+1): d = r_{i+1} - r_i, u = d/|d|, e = |d|/l - 1,
  edot = u.(v_{i+1} - v_i)/l, T = max(0, EA e + c edot) if e > 0 else 0.
  Force +T u on node i, -T u on node i+1.
- Gravity: -mu r/|r|^3 - 1.5 J2 mu R^2/|r|^5 [(1 - 5 z^2/|r|^2) r + 2 z e_z].
- Initial state: the CM is on the Kepler orbit of the orbit elements; the
  straight, unstretched tether (init.equilibriumStretch = false) points along
  u0 = cos(roll)cos(pitch) r^ + cos(roll)sin(pitch) t^ + sin(roll) h^ with B
  above A, and turns rigidly with the orbital frame (w_f = R x V / |R|^2)
  plus the initial pitch/roll rates.

Float64 resolution: positions ~7e6 m carry ~1e-9 m of rounding, i.e. a strain
resolution of ~1e-9/l (4e-13 for l = 2.5 km) and a tension resolution of
EA * 4e-13 = 4e-8 N, far below what the tests resolve.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.integrate import solve_ivp


@dataclass(frozen=True)
class Params:
    # docs/interface.md defaults
    mu: float = 3.986004418e14
    radius: float = 6378137.0
    J2: float = 1.08262668e-3
    altitude: float = 300e3
    eccentricity: float = 0.0
    inclination: float = 0.497419
    raan: float = 0.0
    arg_perigee: float = 0.0
    true_anomaly: float = 0.0
    mA: float = 1e5
    mB: float = 500.0
    L: float = 20e3
    EA: float = 1e5
    rho: float = 5e-3
    damping: float = 200.0
    N: int = 20
    pitch: float = 0.0
    roll: float = 0.0
    pitch_rate: float = 0.0
    roll_rate: float = 0.0

    def fmu_start_values(self) -> dict:
        """The same case as FMU start values (unstretched start, B up, A free)."""
        return {
            "planet.mu": self.mu,
            "planet.radius": self.radius,
            "planet.J2": self.J2,
            "gravity.model": 1,
            "orbit.altitude": self.altitude,
            "orbit.eccentricity": self.eccentricity,
            "orbit.inclination": self.inclination,
            "orbit.raan": self.raan,
            "orbit.argPerigee": self.arg_perigee,
            "orbit.trueAnomaly": self.true_anomaly,
            "endA.mass": self.mA,
            "endB.mass": self.mB,
            "endA.fixed": False,
            "tether.length": self.L,
            "tether.EA": self.EA,
            "tether.linearDensity": self.rho,
            "tether.damping": self.damping,
            "tether.segments": self.N,
            "init.pitch": self.pitch,
            "init.roll": self.roll,
            "init.pitchRate": self.pitch_rate,
            "init.rollRate": self.roll_rate,
            "init.deployUp": True,
            "init.equilibriumStretch": False,
        }

    def with_(self, **kw) -> "Params":
        return replace(self, **kw)


# --------------------------------------------------------------------------
# Geometry
# --------------------------------------------------------------------------


def _rot1(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _rot3(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def kepler_state(p: Params):
    """ECI position and velocity on the Kepler orbit (mu only) of the orbit
    elements at true anomaly p.true_anomaly. Perigee radius = radius + altitude."""
    e = p.eccentricity
    rp = p.radius + p.altitude
    semi_latus = rp * (1.0 + e)
    nu = p.true_anomaly
    r = semi_latus / (1.0 + e * math.cos(nu))
    r_pf = np.array([r * math.cos(nu), r * math.sin(nu), 0.0])
    v_pf = math.sqrt(p.mu / semi_latus) * np.array([-math.sin(nu), e + math.cos(nu), 0.0])
    Q = _rot3(p.raan) @ _rot1(p.inclination) @ _rot3(p.arg_perigee)
    return Q @ r_pf, Q @ v_pf


def orbital_frame(R, V):
    """(r^, t^, h^) of position R, velocity V (docs/physics.md section 4)."""
    r_hat = R / np.linalg.norm(R)
    h = np.cross(R, V)
    h_hat = h / np.linalg.norm(h)
    t_hat = np.cross(h_hat, r_hat)
    return r_hat, t_hat, h_hat


def node_masses(p: Params) -> np.ndarray:
    l = p.L / p.N
    m = np.full(p.N + 1, p.rho * l)
    m[0] = p.mA + 0.5 * p.rho * l
    m[-1] = p.mB + 0.5 * p.rho * l
    return m


def initial_state(p: Params) -> np.ndarray:
    """y0 = [r (N+1, 3), v (N+1, 3)] flattened, absolute ECI."""
    R, V = kepler_state(p)
    r_hat, t_hat, h_hat = orbital_frame(R, V)
    w_f = np.cross(R, V) / np.dot(R, R)
    cp, sp = math.cos(p.pitch), math.sin(p.pitch)
    cr, sr = math.cos(p.roll), math.sin(p.roll)
    u0 = cr * cp * r_hat + cr * sp * t_hat + sr * h_hat
    du_dpitch = cr * (-sp * r_hat + cp * t_hat)
    du_droll = -sr * (cp * r_hat + sp * t_hat) + cr * h_hat

    m = node_masses(p)
    l = p.L / p.N
    s = l * np.arange(p.N + 1)  # arc position from A (B above A: along +u0)
    sigma = s - np.dot(m, s) / m.sum()  # signed distance from the CM along u0
    rel = sigma[:, None] * u0[None, :]
    r = R[None, :] + rel
    v = (
        V[None, :]
        + np.cross(w_f[None, :], rel)
        + sigma[:, None] * (p.pitch_rate * du_dpitch + p.roll_rate * du_droll)[None, :]
    )
    return np.concatenate([r.ravel(), v.ravel()])


# --------------------------------------------------------------------------
# Dynamics
# --------------------------------------------------------------------------


def gravity(r: np.ndarray, p: Params) -> np.ndarray:
    """Point mass + J2 acceleration at positions r (n, 3)."""
    r2 = np.einsum("ij,ij->i", r, r)
    rn = np.sqrt(r2)
    a = -p.mu * r / (rn**3)[:, None]
    if p.J2 != 0.0:
        z = r[:, 2]
        k = -1.5 * p.J2 * p.mu * p.radius**2 / rn**5
        aj = (1.0 - 5.0 * z * z / r2)[:, None] * r
        aj[:, 2] += 2.0 * z
        a += k[:, None] * aj
    return a


def segment_state(r: np.ndarray, v: np.ndarray, p: Params):
    """Per segment: unit vector u, length |d|, strain e, tension T."""
    l = p.L / p.N
    d = r[1:] - r[:-1]
    dist = np.sqrt(np.einsum("ij,ij->i", d, d))
    u = d / dist[:, None]
    e = dist / l - 1.0
    edot = np.einsum("ij,ij->i", u, v[1:] - v[:-1]) / l
    T = np.where(e > 0.0, np.maximum(0.0, p.EA * e + p.damping * edot), 0.0)
    return u, dist, e, T


def make_rhs(p: Params):
    m = node_masses(p)
    n = p.N + 1

    def rhs(t, y):
        r = y[: 3 * n].reshape(n, 3)
        v = y[3 * n :].reshape(n, 3)
        u, _, _, T = segment_state(r, v, p)
        F = np.zeros((n, 3))
        Tu = T[:, None] * u
        F[:-1] += Tu
        F[1:] -= Tu
        a = F / m[:, None] + gravity(r, p)
        return np.concatenate([v.ravel(), a.ravel()])

    return rhs


# --------------------------------------------------------------------------
# Outputs (docs/interface.md names)
# --------------------------------------------------------------------------

OUTPUTS = [
    "tension.A",
    "tension.B",
    "elongation",
    "libration.pitch",
    "libration.roll",
    "endB.position.x",
    "endB.position.y",
    "endB.position.z",
]


def outputs(y: np.ndarray, p: Params) -> dict:
    """The compared outputs of one state vector."""
    n = p.N + 1
    r = y[: 3 * n].reshape(n, 3)
    v = y[3 * n :].reshape(n, 3)
    _, dist, _, T = segment_state(r, v, p)
    m = node_masses(p)
    M = m.sum()
    R = (m[:, None] * r).sum(axis=0) / M
    V = (m[:, None] * v).sum(axis=0) / M
    r_hat, t_hat, h_hat = orbital_frame(R, V)
    u = r[-1] - r[0]
    u = u / np.linalg.norm(u)
    if np.dot(u, r_hat) < 0.0:
        u = -u
    return {
        "tension.A": T[0],
        "tension.B": T[-1],
        "elongation": dist.sum() - p.L,
        "libration.pitch": math.atan2(np.dot(u, t_hat), np.dot(u, r_hat)),
        "libration.roll": math.asin(max(-1.0, min(1.0, np.dot(u, h_hat)))),
        "endB.position.x": r[-1, 0],
        "endB.position.y": r[-1, 1],
        "endB.position.z": r[-1, 2],
    }


def simulate(p: Params, t_eval, rtol=1e-13, atol_pos=1e-7, atol_vel=1e-10, **kw):
    """Integrate from 0 to t_eval[-1]; return (dict name -> array at t_eval,
    solve_ivp result). atol is per component: atol_pos on positions [m],
    atol_vel on velocities [m/s]."""
    t_eval = np.asarray(t_eval, float)
    n = p.N + 1
    y0 = initial_state(p)
    atol = np.concatenate([np.full(3 * n, atol_pos), np.full(3 * n, atol_vel)])
    sol = solve_ivp(
        make_rhs(p),
        (0.0, float(t_eval[-1])),
        y0,
        method="DOP853",
        t_eval=t_eval,
        rtol=rtol,
        atol=atol,
        **kw,
    )
    if not sol.success:
        raise RuntimeError(f"reference integration failed: {sol.message}")
    rows = [outputs(sol.y[:, k], p) for k in range(sol.y.shape[1])]
    res = {name: np.array([row[name] for row in rows]) for name in OUTPUTS}
    res["time"] = sol.t
    return res, sol
