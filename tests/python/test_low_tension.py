"""The low-tension nonlinear law (seed 001 eq. 1), through the packaged FMU:
strain e = -(kappa/T)^2 + T/EA, stiffness dT/de = 1/(2 kappa^2/T^3 + 1/EA)."""

import numpy as np
import pytest

import helpers
from helpers import G0

# A line hanging in uniform gravity from a fixed A, B below (docs/physics.md
# section 5, case 11 with a tip mass), so each segment's tension is known exactly: the weight
# of everything below its midpoint.
L, EA, RHO, N = 1000.0, 6e5, 0.05, 50
HANGING = {
    "gravity.model": 2,
    "endA.fixed": True,
    "init.deployUp": False,
    "init.equilibriumStretch": True,
    "tether.length": L,
    "tether.EA": EA,
    "tether.linearDensity": RHO,
    "tether.segments": N,
}


def eq1_strain(t, kappa):
    """Seed 001 eq. 1."""
    return t / EA - (kappa / t) ** 2


@pytest.mark.parametrize("m_tip", [5.0, 50.0, 500.0])
def test_static_strain_matches_equation_1(record, m_tip):
    kappa = 20.0
    res = helpers.simulate({**HANGING, "endB.mass": m_tip, "tether.kappa": kappa}, 20.0, 1.0, ["elongation", "tension.A", "tension.B"])
    l = L / N
    s_mid = (np.arange(N) + 0.5) * l
    tensions = RHO * G0 * (L - s_mid) + m_tip * G0
    expected = float(np.sum(eq1_strain(tensions, kappa) * l))
    bilinear = float(np.sum(tensions / EA * l))
    got = res["elongation"]
    err = float(np.max(np.abs(got - expected))) / abs(expected)
    record(f"m_tip {m_tip} kg: elongation [m] (eq. 1 {expected:.6f}, bilinear {bilinear:.6f})", f"{got[-1]:.6f}, rel err {err:.1e}")
    # The elongation is a sum of 50 segment strains, each the inverse of eq. 1
    # at the exact segment tension; the static state must hold it to the
    # integrator's tolerance (1e-6 of the stretch) for 20 s. 1e-5 leaves
    # margin; the bilinear law differs by 0.18% (500 kg) to 30x (5 kg), at
    # least 100 times the tolerance, so the law is seen.
    assert err < 1e-5, (expected, got)
    assert abs(expected - bilinear) > 1e-3 * abs(bilinear)
    assert res["tension.A"][-1] == pytest.approx(tensions[0], rel=1e-6)


def test_bounce_period_follows_the_effective_stiffness(record):
    """A tip mass on a near-massless line, pulsed by the reel, bounces at
    2 pi sqrt(m L / (dT/de)) with dT/de taken at the static tension."""
    kappa, m_tip, length, ea = 20.0, 5.0, 100.0, 1e5
    sv = {**HANGING, "tether.length": length, "tether.EA": ea, "tether.linearDensity": 1e-4,
          "tether.segments": 4, "endB.mass": m_tip, "tether.kappa": kappa, "tether.damping": 0.0,
          "solver.relTol": 1e-8}
    # A 0.2 s reel pulse of 1 mm/s pays out 0.2 mm: a small excitation.
    pulse = np.array([(0.0, 0.0), (1.0, 0.0), (1.0, 1e-3), (1.2, 1e-3), (1.2, 0.0), (60.0, 0.0)],
                     dtype=[("time", float), ("reel.rate", float)])
    res = helpers.simulate(sv, 60.0, 0.02, ["tension.B"], input=pulse)
    t, tb = res["time"], res["tension.B"]
    mask = t > 2.0
    # The dominant sinusoid over a window that holds both the bilinear
    # (0.44 s) and the low-tension (11.6 s) candidates; zero crossings would
    # also count the jitter of the fast internal modes of the light line.
    period = helpers.dominant_period(t[mask], tb[mask], 0.3, 40.0)
    spanned = (t[mask][-1] - t[mask][0]) / period
    tension = m_tip * G0
    stiffness = 1.0 / (2 * kappa**2 / tension**3 + 1.0 / ea)
    expected = 2 * np.pi * np.sqrt(m_tip * length / stiffness)
    bilinear = 2 * np.pi * np.sqrt(m_tip * length / ea)
    err = helpers.rel_err(period, expected)
    record("bounce period [s] (dT/de: %.4f, bilinear EA: %.4f)" % (expected, bilinear), f"{period:.4f} over {spanned:.1f} periods, rel err {err:.1e}")
    # The line's 0.01 kg against 5 kg lengthens the period by ~m_t/(6 m) = 3e-4,
    # but its weight raises the tension along the line by up to 0.2%, and
    # dT/de grows as T^3 there, so the line is ~0.3% stiffer than at the tip
    # tension: the period comes out ~0.1% short. The 0.2 mm amplitude against
    # a static length change of centimetres adds ~1e-4. 0.5% covers these with
    # margin, and the bilinear period is 26x shorter.
    assert err < 5e-3, (period, expected)
