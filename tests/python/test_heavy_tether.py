"""A heavy tether hanging on the local vertical (docs/physics.md section 5, cases 3 and 4):
the tension profile against the exact quasi-static radial equilibrium of a
continuous string, and the Kevlar design exercise of seed 000, slide 32."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import helpers
from helpers import MU

# Seed 000 slide 32: Kevlar, rho_v = 1450 kg/m^3, sigma* = 2.8e9 Pa with a
# safety factor 4, Omega0 = 1.164e-3 1/s; a 500 kg mass 100 km below the CM;
# the answer: section 0.303 mm^2, rho_L = 0.44 kg/km, m_t1 = 43.9 kg.
RHO_V, SIGMA_MAX, OMEGA0 = 1450.0, 0.7e9, 1.164e-3
M1, L1, SECTION = 500.0, 100e3, 0.303e-6
RHO_L = RHO_V * SECTION
EA_KEVLAR = 1.12e11 * SECTION  # Kevlar 49 modulus ~112 GPa
R0 = (MU / OMEGA0**2) ** (1.0 / 3.0)  # the orbit radius with rate Omega0
RADIUS = 6378137.0
N = 50
SV = {
    "planet.J2": 0.0,
    "orbit.altitude": R0 - RADIUS,
    # A very heavy upper body keeps the CM at the top of the tether
    # (1e10 kg against 544 kg: the CM is 5 m below A).
    "endA.mass": 1e10,
    "endB.mass": M1,
    "init.deployUp": False,
    "tether.length": L1,
    "tether.linearDensity": RHO_L,
    "tether.EA": EA_KEVLAR,
    "tether.segments": N,
    "tether.damping": 0.0,
}
PROFILE = [f"tension.profile[{k}]" for k in range(1, 12)]


@pytest.fixture(scope="module")
def hanging():
    outs = PROFILE + ["endA.position.x", "endA.position.y", "endA.position.z",
                      "endB.position.x", "endB.position.y", "endB.position.z", "length.stretched"]
    return helpers.simulate(SV, 60.0, 10.0, outs)


def exact_profile(r_b, omega):
    """Quasi-static radial equilibrium of a continuous extensible string in the
    frame turning at omega: from B up, dT/ds = rho (mu/r^2 - omega^2 r) with
    dr/ds = 1 + T/EA (s the unstretched arc length from B), T(0) the force
    that holds B: m1 (mu/r_B^2 - omega^2 r_B)."""

    def rhs(_, y):
        t, r = y
        return [RHO_L * (MU / r**2 - omega**2 * r), 1.0 + t / EA_KEVLAR]

    t0 = M1 * (MU / r_b**2 - omega**2 * r_b)
    s_eval = np.linspace(0.0, L1, 11)
    sol = solve_ivp(rhs, (0.0, L1), [t0, r_b], method="DOP853", rtol=1e-12, atol=1e-9, t_eval=s_eval)
    return sol.y[0][::-1]  # from A (top) down to B, like tension.profile


def test_case3_profile_matches_exact_radial_equilibrium(record, hanging):
    row = hanging[-1]
    r_a = np.linalg.norm([row["endA.position.x"], row["endA.position.y"], row["endA.position.z"]])
    r_b = np.linalg.norm([row["endB.position.x"], row["endB.position.y"], row["endB.position.z"]])
    omega = np.sqrt(MU / R0**3)  # the orbital frame's rate (the CM is on the orbit)
    expected = exact_profile(r_b, omega)
    got = np.array([row[n] for n in PROFILE])
    # Interior points: the ends of tension.profile are the end segments'
    # midpoint tensions (docs/interface.md), half a segment (1 km) from the ends.
    err = float(np.max(np.abs(got[1:-1] - expected[1:-1]) / expected[1:-1]))
    record("heavy tether profile max rel err (interior points)", f"{err:.2e}")
    record("tension at A / at B [N]", f"{got[0]:.3f} / {got[-1]:.3f} (exact at the ends {expected[0]:.3f} / {expected[-1]:.3f})")
    # Linear interpolation between segment midpoints 2 km apart of a profile
    # whose curvature is rho Omega^2 (~6e-10 N/m^2) errs by < 1e-3 N; the
    # lumped masses represent the distributed load to O((l/L)^2). 1% is the
    # issue's bound; the measured error is orders below it.
    assert err < 0.01, (got, expected)
    assert r_a - r_b == pytest.approx(row["length.stretched"], rel=1e-6)


def test_case4_kevlar_design_exercise(record, hanging):
    row = hanging[-1]
    l_star = np.sqrt(2 * SIGMA_MAX / (3 * RHO_V)) / OMEGA0
    zeta1 = L1 / l_star
    ratio = 2 * zeta1**2 / (1 - zeta1**2)
    record("L* [km], zeta1, mt1/m1", f"{l_star / 1e3:.1f}, {zeta1:.3f}, {ratio:.4f} (seed: 488, 0.205, 0.0878)")
    assert l_star == pytest.approx(487.4e3, rel=2e-3)
    assert ratio == pytest.approx(0.0879, rel=2e-3)
    assert RHO_L * L1 == pytest.approx(43.9, rel=2e-3)
    t_cm = row["tension.profile[1]"]
    t_end = row["tension.profile[11]"]
    # The seed's numbers are the linear gravity-gradient theory: at the CM the
    # tether is at its working stress, sigma_max A = 212.1 N; at the 500 kg end
    # T1 = 3 m1 Omega^2 l1 = 203.2 N, for an inextensible tether. The exact
    # field pulls harder below the CM at first order in l1/r0 (+1.5%), the
    # Kevlar stretches 0.6% under ~210 N (the mass hangs 0.6% lower: +0.6%),
    # and the FMU's profile ends are half a segment in from the ends (0.1%).
    # Together +2.2%; 2.5% bounds it (case 3 above checks the exact profile
    # to 1e-7).
    record("tension at the CM / at the 500 kg end [N]", f"{t_cm:.2f} / {t_end:.2f} (seed: {SIGMA_MAX * SECTION:.1f} / {3 * M1 * OMEGA0**2 * L1:.1f})")
    assert t_cm == pytest.approx(SIGMA_MAX * SECTION, rel=0.025)
    assert t_end == pytest.approx(3 * M1 * OMEGA0**2 * L1, rel=0.025)
