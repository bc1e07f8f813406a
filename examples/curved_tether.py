"""Seed 001's slightly curved tether, two ways: the continuum model of its
eq. 19-20 (uniform tension T, radius of curvature R, one end pinned, a point
mass m at the other), solved here in a few lines of numpy, and the FMU's own
linear model of the same system.

**The FMU's system** (`fmu_settings`) realises the seed's assumptions
exactly: uniform tension and a uniform lateral load that keeps its direction
(a dead load). Under uniform gravity a line of L = 100 m and 0.005 kg/m runs
horizontally from A, held at the origin (`endA.fixed`: the "effectively
infinite" end), to B of 2.5 kg (m / (rho L) = 5). B's thrust input pulls it
out with T and carries its weight and half the line's. The line's own
weight rho g is then the lateral load: R = T / (rho g), so T sets R / L and
EA sets epsilon = T / EA. `init.trim` finds the sagged equilibrium; the
tension is uniform to (L / 2R)^2 / 2 (0.1% at R / L = 10).

**The seed's boundary condition at the point mass** (eq. 20c) takes the
tension change there as EA dxi/ds (Gamma_2), while its own field equations
(eq. 19) carry the tension change EA (dxi/ds + eta / R): the normal
displacement of a curved line stretches it too. At lambda^2 = (L/R)^2 EA/T
of order 10 that missing EA eta / R term is a large spurious stiffness on a
rigid swing of the arc, which lifts the pendular mode and makes it coalesce
with the first lateral mode (the seed's "instability, suspected to be of
mathematical rather than physical origin"). `point_mass_rows(...,
consistent=True)` uses the tension change of eq. 19, and the tip's lateral
force T (deta/ds - xi / R); with it the continuum agrees with the FMU.
"""

import math

import numpy as np
from scipy.linalg import expm
from scipy.optimize import brentq

G = 9.80665  # m/s^2
LENGTH, DENSITY = 100.0, 0.005  # m, kg/m
MASS_RATIO = 5.0  # m / (rho L)
TIP = MASS_RATIO * DENSITY * LENGTH  # kg
SEGMENTS = 40


# --- Seed 001 eq. 19-20 --------------------------------------------------------


def field_matrix(wbar, eps, rbar):
    """The matrix of seed 001 eq. 19: Gamma' = M Gamma, Gamma = (xi / L,
    (EA / T) dxi/ds, eta / L, deta/ds), for omega_bar = wbar, epsilon = eps,
    R / L = rbar."""
    w2 = wbar * wbar
    return np.array([
        [0.0, eps, 0.0, 0.0],
        [-w2 + 1.0 / rbar**2, 0.0, 0.0, -1.0 / (rbar * eps)],
        [0.0, 0.0, 0.0, 1.0],
        [0.0, 1.0 / rbar, -w2 + 1.0 / (rbar**2 * eps), 0.0],
    ])


def point_mass_rows(wbar, eps, rbar, mass_ratio, consistent):
    """The boundary rows of a point mass m (m / (rho L) = mass_ratio) at
    s = L, B Gamma = (f_xi, f_eta) / T: eq. 20c as printed, or (consistent)
    with the tension change Gamma_2 + Gamma_3 / (R eps) of eq. 19 and the
    lateral force of the tip's rotation deta/ds - xi / R."""
    k = -mass_ratio * wbar * wbar
    if consistent:
        return np.array([[k, 1.0, 1.0 / (rbar * eps), 0.0], [-1.0 / rbar, 0.0, k, 1.0]])
    return np.array([[k, 1.0, 0.0, 0.0], [0.0, 0.0, k, 1.0]])


def _far_end(wbar, eps, rbar, mass_ratio, consistent):
    """The point mass's rows times exp(M), split into the columns of the
    free values at a pinned s = 0 (Gamma_2, Gamma_4) and of the enforced
    ones (Gamma_1 = xi / L, Gamma_3 = eta / L)."""
    bm = point_mass_rows(wbar, eps, rbar, mass_ratio, consistent) @ expm(field_matrix(wbar, eps, rbar))
    return bm[:, [1, 3]], bm[:, [0, 2]]


def characteristic(wbar, eps, rbar, mass_ratio, consistent):
    """det of the homogeneous boundary problem, pinned at s = 0 and a free
    point mass at s = L: zero at the natural frequencies (eq. 20)."""
    free, _ = _far_end(wbar, eps, rbar, mass_ratio, consistent)
    return np.linalg.det(free)


def _characteristic_on(grid, eps, rbar, mass_ratio, consistent):
    """characteristic() on a whole grid at once: exp(M) from the
    eigen-decomposition of the stacked 4 x 4 matrices (exact but at the
    isolated frequencies where M is defective, which Brent's refinement,
    on scipy's expm, never relies on)."""
    ms = np.array([field_matrix(w, eps, rbar) for w in grid])
    gam, vec = np.linalg.eig(ms)
    exp_m = np.real(vec @ (np.exp(gam)[:, :, None] * np.linalg.inv(vec)))
    rows = np.array([point_mass_rows(w, eps, rbar, mass_ratio, consistent) for w in grid])
    bm = rows @ exp_m
    return np.linalg.det(bm[:, :, [1, 3]])


def natural_frequencies(eps, rbar, mass_ratio=MASS_RATIO, consistent=True, wmax=12.0, points=2400):
    """The in-plane natural frequencies omega_bar below wmax: sign changes of
    the characteristic determinant on a grid, refined by Brent's method. A
    pair that has coalesced (complex) has no sign change and is missing."""
    args = (eps, rbar, mass_ratio, consistent)
    grid = np.linspace(1e-3, wmax, points)
    values = _characteristic_on(grid, *args)
    roots = [brentq(characteristic, a, b, args=args, xtol=1e-13)
             for a, b, fa, fb in zip(grid[:-1], grid[1:], values[:-1], values[1:]) if fa * fb < 0.0]
    return np.array(roots)


def tangential_response(wbar, eps, rbar, mass_ratio=MASS_RATIO, consistent=True):
    """H_{1,2}(L, omega_bar) of eq. 22: xi(L) / eta(0), the tangential motion
    of the free point mass per unit lateral motion enforced at the pinned end
    (accelerations or displacements: the same ratio at one frequency)."""
    free, enforced = _far_end(wbar, eps, rbar, mass_ratio, consistent)
    # Gamma(0) = (0, a, 1, b): B exp(M) Gamma(0) = 0 for the free mass.
    a, b = np.linalg.solve(free, -enforced[:, 1])
    return (expm(field_matrix(wbar, eps, rbar)) @ np.array([0.0, a, 1.0, b]))[0]


# --- The FMU's system ----------------------------------------------------------


def tension(rbar):
    """T = rho g R (N): the tension at which the line's weight curves it to
    R = rbar L."""
    return rbar * DENSITY * G * LENGTH


def fmu_settings(eps, rbar, segments=SEGMENTS, free_a_mass=None):
    """Start values of the horizontal line with epsilon = T / EA and
    R / L = rbar. B lies at x = -L (init.pitch = pi/2 with B below A puts it
    there); its thrust pulls it along -x with T and holds up its weight and
    half the line's. With free_a_mass (kg) A is a free body of that mass
    instead of held, its thrust balancing its weight, the other half of the
    line's and the pull T (for a lateral input at A)."""
    t = tension(rbar)
    half_line = 0.5 * DENSITY * LENGTH * G
    settings = {
        "gravity.model": 2,
        "gravity.g": G,
        "endA.fixed": free_a_mass is None,
        "endB.mass": TIP,
        "tether.length": LENGTH,
        "tether.linearDensity": DENSITY,
        "tether.EA": t / eps,
        "tether.damping": 0.0,
        "tether.segments": segments,
        "init.deployUp": False,
        "init.pitch": 0.5 * math.pi,
        "init.trim": True,
        "endB.thrust.alongTrack": -t,
        "endB.thrust.radial": TIP * G + half_line,
    }
    if free_a_mass is not None:
        settings.update({"endA.mass": free_a_mass, "endA.thrust.alongTrack": t,
                         "endA.thrust.radial": free_a_mass * G + half_line})
    return settings


def nondimensional(period, t):
    """omega_bar = omega L sqrt(rho / T) of a mode of this period (s) at
    tension t (N)."""
    return 2.0 * math.pi / period * LENGTH * math.sqrt(DENSITY / t)


IN_PLANE_KINDS = (1, 3, 4)  # pitch, longitudinal, lateral in-plane (modes.kind)


def linear_model(fmu, settings, path):
    """The FMU's linear model of `settings` at initialization, written by the
    FMU itself to the MAT-file `path` (analysis.exportFile) during an fmpy
    run, and read back with scipy: the dict of its variables."""
    import scipy.io
    from fmpy import simulate_fmu

    simulate_fmu(str(fmu), stop_time=1e-3, output_interval=1e-3, output=["tension.A"],
                 start_values={**settings, "analysis.exportFile": str(path)})
    return scipy.io.loadmat(str(path))


def in_plane_frequencies(model):
    """The in-plane natural frequencies omega_bar of an exported model,
    ascending, at its mean end tension, and that tension (N)."""
    y0 = model["y0"].ravel()
    t = 0.5 * (y0[0] + y0[1])
    modes = zip(model["period"].ravel(), model["kind"].ravel())
    w = sorted(nondimensional(p, t) for p, k in modes if p > 0 and int(k) in IN_PLANE_KINDS)
    return np.array(w), t
