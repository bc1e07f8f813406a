"""The seed-002 lumped-mass tether in absolute Earth-centred inertial (ECI)
coordinates: the naive formulation of the seed (MATLAB ode15s), in numpy.

Written from docs/physics.md sections 2, 3 and 6 and the FMU's documented
parameters, not from the FMU's source.

- N segments of unstretched length l = L/N, N+1 nodes. Node 0 is body A,
  node N is body B (B above A). Node masses: interior rho_L l, ends
  m_body + rho_L l / 2.
- Segment k (nodes k, k+1): d = r_{k+1} - r_k, u = d/|d|, e = |d|/l - 1,
  de/dt = u.(v_{k+1} - v_k)/l, T = max(0, EA e + c de/dt) if e > 0 else 0.
  Force +T u on node k, -T u on node k+1.
- Gravity: point mass, -mu r/|r|^3 (no J2).
- Start (FMU quiet start, init.equilibriumStretch = false): the CM on the
  circular Kepler orbit at radius R + h of the FMU's orbit elements (default
  inclination 0.497419 rad, raan = argPerigee = trueAnomaly = 0), the straight
  unstretched tether on the local vertical, turning rigidly with the orbit
  rate w = R x V / |R|^2 about the CM.

The state is y = [r (n, 3), v (n, 3)] flattened, n = N + 1. The right-hand
side is vectorized (y may be (6n, k)), so scipy's sparse finite-difference
Jacobian evaluates all column groups in one call.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import scipy.sparse as sp
from scipy.integrate import BDF, DOP853

SEGMENT = 10e3  # m, seed 002

# Seed-002 table (docs/physics.md section 6), mapped: rho_L = node mass / l,
# EA = Ke l, c = Ka l.
MATERIALS = {
    "kevlar": {"rho": 1000.0 / SEGMENT, "EA": 10e3 * SEGMENT, "c": 20.0 * SEGMENT},
    "steel": {"rho": 400.0 / SEGMENT, "EA": 20e3 * SEGMENT, "c": 2.0 * SEGMENT},
}


@dataclass(frozen=True)
class Case:
    mu: float = 3.98e14
    radius: float = 6.371e6
    altitude: float = 450e3
    inclination: float = 0.497419  # the FMU's default orbit.inclination
    L: float = 200e3
    N: int = 20
    mA: float = 10000.0
    mB: float = 10000.0
    rho: float = MATERIALS["kevlar"]["rho"]
    EA: float = MATERIALS["kevlar"]["EA"]
    c: float = MATERIALS["kevlar"]["c"]

    @classmethod
    def seed002(cls, material: str = "kevlar") -> "Case":
        return cls(**MATERIALS[material])

    def with_(self, **kw) -> "Case":
        return replace(self, **kw)

    @property
    def n(self) -> int:
        return self.N + 1

    @property
    def l(self) -> float:
        return self.L / self.N

    def fmu_start_values(self) -> dict:
        """The same case as start values of Tether.fmu (as tests/python/test_seed002.py)."""
        return {
            "planet.J2": 0.0,
            "planet.mu": self.mu,
            "planet.radius": self.radius,
            "orbit.altitude": self.altitude,
            "orbit.inclination": self.inclination,
            "tether.length": self.L,
            "tether.segments": self.N,
            "endA.mass": self.mA,
            "endB.mass": self.mB,
            "init.equilibriumStretch": False,
            "tether.linearDensity": self.rho,
            "tether.EA": self.EA,
            "tether.damping": self.c,
        }


def node_masses(p: Case) -> np.ndarray:
    m = np.full(p.n, p.rho * p.l)
    m[0] = p.mA + 0.5 * p.rho * p.l
    m[-1] = p.mB + 0.5 * p.rho * p.l
    return m


def cm_orbit(p: Case):
    """CM position and velocity at t = 0: circular orbit at the perigee
    (raan = argPerigee = trueAnomaly = 0, so the CM is on the x axis)."""
    r0 = p.radius + p.altitude
    v0 = math.sqrt(p.mu / r0)
    ci, si = math.cos(p.inclination), math.sin(p.inclination)
    return np.array([r0, 0.0, 0.0]), v0 * np.array([0.0, ci, si])


def initial_state(p: Case) -> np.ndarray:
    R, V = cm_orbit(p)
    w = np.cross(R, V) / np.dot(R, R)
    u0 = R / np.linalg.norm(R)  # local vertical, B (node N) above A (node 0)
    m = node_masses(p)
    s = p.l * np.arange(p.n)
    sigma = s - np.dot(m, s) / m.sum()
    rel = sigma[:, None] * u0[None, :]
    r = R[None, :] + rel
    v = V[None, :] + np.cross(w[None, :], rel)
    return np.concatenate([r.ravel(), v.ravel()])


def _segments(r, v, p: Case):
    """r, v: (n, 3, k). Returns u (N, 3, k), dist, e, edot, T (N, k)."""
    d = r[1:] - r[:-1]
    dist = np.sqrt(np.einsum("ijk,ijk->ik", d, d))
    u = d / dist[:, None, :]
    e = dist * (1.0 / p.l) - 1.0
    edot = np.einsum("ijk,ijk->ik", u, v[1:] - v[:-1]) * (1.0 / p.l)
    T = np.where(e > 0.0, np.maximum(0.0, p.EA * e + p.c * edot), 0.0)
    return u, dist, e, edot, T


def make_rhs(p: Case):
    n = p.n
    inv_m = (1.0 / node_masses(p))[:, None, None]
    mu = p.mu

    def rhs(t, y):
        y2 = y.reshape(6 * n, -1)
        k = y2.shape[1]
        r = y2[: 3 * n].reshape(n, 3, k)
        v = y2[3 * n :].reshape(n, 3, k)
        u, _, _, _, T = _segments(r, v, p)
        Tu = T[:, None, :] * u
        F = np.zeros((n, 3, k))
        F[:-1] += Tu
        F[1:] -= Tu
        rn2 = np.einsum("ijk,ijk->ik", r, r)
        a = F * inv_m - (mu / (rn2 * np.sqrt(rn2)))[:, None, :] * r
        out = np.concatenate([y2[3 * n :], a.reshape(3 * n, k)])
        return out if y.ndim == 2 else out.ravel()

    return rhs


def _block_pattern(n):
    """(rows, cols) of the 3x3 blocks: diagonal, upper (a_k on node k+1),
    lower (a_{k+1} on node k), in that order, for one (n x n) block matrix."""
    ii, jj = np.meshgrid(np.arange(3), np.arange(3), indexing="ij")
    blocks = [(k, k) for k in range(n)] + [(k, k + 1) for k in range(n - 1)] + [(k + 1, k) for k in range(n - 1)]
    rows = np.concatenate([3 * bi + ii.ravel() for bi, _ in blocks])
    cols = np.concatenate([3 * bj + jj.ravel() for _, bj in blocks])
    return rows, cols


def jac_sparsity(p: Case) -> sp.csc_matrix:
    """Structure of d(rhs)/dy: dr/dt = v (identity), dv/dt block tridiagonal
    in r (tension and gravity) and in v (damping)."""
    n = p.n
    br, bc = _block_pattern(n)
    eye = np.arange(3 * n)
    rows = np.concatenate([eye, 3 * n + br, 3 * n + br])
    cols = np.concatenate([3 * n + eye, bc, 3 * n + bc])
    return sp.csc_matrix((np.ones(rows.size), (rows, cols)), shape=(6 * n, 6 * n))


def make_jac(p: Case):
    """Analytic sparse Jacobian (same pattern as jac_sparsity)."""
    n, N, l = p.n, p.N, p.l
    m = node_masses(p)
    br, bc = _block_pattern(n)
    eye = np.arange(3 * n)
    rows = np.concatenate([eye, 3 * n + br, 3 * n + br])
    cols = np.concatenate([3 * n + eye, bc, 3 * n + bc])
    I3 = np.eye(3)

    def jac(t, y):
        r = y[: 3 * n].reshape(n, 3, 1)
        v = y[3 * n :].reshape(n, 3, 1)
        u, dist, e, _, T = _segments(r, v, p)
        u, dist, e, T = u[..., 0], dist[:, 0], e[:, 0], T[:, 0]
        dv = (v[1:] - v[:-1])[..., 0]
        active = (e > 0.0) & (T > 0.0)
        P = I3[None] - u[:, :, None] * u[:, None, :]  # (N, 3, 3)
        dT_dd = (p.EA / l) * u + (p.c / l) * np.einsum("kij,kj->ki", P, dv) / dist[:, None]
        Kd = u[:, :, None] * dT_dd[:, None, :] + (T / dist)[:, None, None] * P  # d(T u)/dd
        Kv = (p.c / l) * u[:, :, None] * u[:, None, :]  # d(T u)/d(dv)
        Kd[~active] = 0.0
        Kv[~active] = 0.0
        rr = r[..., 0]
        rn = np.linalg.norm(rr, axis=1)
        rh = rr / rn[:, None]
        G = -(p.mu / rn**3)[:, None, None] * (I3[None] - 3.0 * rh[:, :, None] * rh[:, None, :])

        def blocks(K, grav):
            # a_k += K d / m_k, a_{k+1} -= K d / m_{k+1}, d = x_{k+1} - x_k
            D = np.zeros((n, 3, 3))
            D[:-1] -= K / m[:-1, None, None]
            D[1:] -= K / m[1:, None, None]
            if grav is not None:
                D += grav
            U = K / m[:-1, None, None]
            Lo = K / m[1:, None, None]
            return np.concatenate([D.ravel(), U.ravel(), Lo.ravel()])

        data = np.concatenate([np.ones(3 * n), blocks(Kd, G), blocks(Kv, None)])
        return sp.csc_matrix((data, (rows, cols)), shape=(6 * n, 6 * n))

    return jac


# ---------------------------------------------------------------------------
# Outputs
# ---------------------------------------------------------------------------


def outputs(Y: np.ndarray, p: Case) -> dict:
    """Outputs of states Y (6n, k): elongation, tension.A/B, strain.max."""
    n = p.n
    Y = Y.reshape(6 * n, -1)
    k = Y.shape[1]
    r = Y[: 3 * n].reshape(n, 3, k)
    v = Y[3 * n :].reshape(n, 3, k)
    _, dist, e, _, T = _segments(r, v, p)
    return {
        "elongation": dist.sum(axis=0) - p.L,
        "tension.A": T[0],
        "tension.B": T[-1],
        "strain.max": e.max(axis=0),
    }


def energy(y: np.ndarray, p: Case) -> float:
    """Kinetic + gravitational + elastic energy of one state."""
    n = p.n
    r = y[: 3 * n].reshape(n, 3)
    v = y[3 * n :].reshape(n, 3)
    m = node_masses(p)
    d = np.linalg.norm(r[1:] - r[:-1], axis=1)
    e = np.maximum(d / p.l - 1.0, 0.0)
    return float(0.5 * np.sum(m * np.sum(v * v, axis=1)) - p.mu * np.sum(m / np.linalg.norm(r, axis=1)) + np.sum(0.5 * p.EA * e**2 * p.l))


# ---------------------------------------------------------------------------
# solve_ivp methods that count their accepted steps (each _step_impl call of
# scipy's BDF and DOP853 returns one accepted step; rejections loop inside).
# ---------------------------------------------------------------------------


class CountingBDF(BDF):
    def __init__(self, *a, **kw):
        super().__init__(*a, **kw)
        self.n_steps = 0
        type(self).last = self  # solve_ivp does not return its solver

    def _step_impl(self):
        ok, msg = super()._step_impl()
        if ok:
            self.n_steps += 1
        return ok, msg


class CountingDOP853(DOP853):
    def __init__(self, *a, **kw):
        super().__init__(*a, **kw)
        self.n_steps = 0
        type(self).last = self  # solve_ivp does not return its solver

    def _step_impl(self):
        ok, msg = super()._step_impl()
        if ok:
            self.n_steps += 1
        return ok, msg
