"""External forces on the end bodies (inputs endA.thrust.*, endB.thrust.*,
components in the CM's orbital frame), against analytic mechanics."""

import numpy as np
import pytest

import helpers
from helpers import G0, MU, RADIUS, ALTITUDE


def test_constant_side_force_swings_the_hanging_body_to_twice_its_equilibrium_angle(record):
    """A pendulum released from rest under a constant horizontal force F
    turns back where F L sin(th) = m g L (1 - cos(th)): th_max = 2 atan(F/(m g))
    (rigid, massless line; energy balance, exact)."""
    m, ratio = 50.0, 0.01
    sv = {"gravity.model": 2, "endA.fixed": True, "init.deployUp": False, "tether.length": 100.0,
          "tether.linearDensity": 1e-6, "tether.segments": 10, "endB.mass": m, "tether.EA": 1e7,
          "endB.thrust.alongTrack": ratio * m * G0, "solver.relTol": 1e-9}
    res = helpers.simulate(sv, 25.0, 0.02, ["libration.pitch"])
    expected = 2 * np.arctan(ratio)
    # B hangs below A and is pushed along +x; the upward tether line then
    # leans back, so the pitch is negative (docs/physics.md section 4).
    got = -float(np.min(res["libration.pitch"]))
    err = helpers.rel_err(got, expected)
    record("max swing [rad] (2 atan(F/mg) = %.9f)" % expected, f"{got:.9f}, rel err {err:.1e}")
    # The line stretches by m g L / EA = 5e-5 of its length and its mass is
    # 2e-6 of B's, each changing the turning angle at that order; sampling at
    # 0.02 s near a turning point (angular rate ~0) costs < 1e-7. 1e-4 has
    # margin and is 100x below a 1% error in the force's frame or size.
    assert err < 1e-4, (got, expected)


def test_along_track_thrust_raises_the_orbit_as_hill_equations_say(record):
    """A constant along-track acceleration f on a circular orbit, from rest
    in the orbital frame, moves the CM radially by x(t) = 2 f t / n -
    2 f / n^2 sin(n t) (Clohessy-Wiltshire/Hill): after one period 4 pi f / n^2."""
    force = 10.0
    # A short tether: a long one librates under the off-CM thrust, and the
    # tidal force on an extended body, 1.5 (m_red/M)(L/r0)^2 g ~ 6e-7 m/s^2
    # for 20 km, is 0.6% of f and moves the CM too (real physics, not Hill's).
    sv = {"planet.J2": 0.0, "endA.thrust.alongTrack": force, "tether.length": 100.0, "tether.segments": 2}
    r0 = RADIUS + ALTITUDE
    n = np.sqrt(MU / r0**3)
    period = 2 * np.pi / n
    res = helpers.simulate(sv, period, period / 8, ["cm.altitude", "mass.total"])
    f = force / res["mass.total"][0]
    t = res["time"]
    x = res["cm.altitude"] - res["cm.altitude"][0]
    expected = 2 * f * t / n - 2 * f / n**2 * np.sin(n * t)
    err = float(np.max(np.abs(x - expected))) / (4 * np.pi * f / n**2)
    record("CM radial rise after one orbit [m] (Hill %.3f)" % expected[-1], f"{x[-1]:.3f}, max rel err {err:.1e}")
    # Hill's equations are the first order in x/r0 (~1.4e-4 here) of the
    # exact dynamics, so they hold to a few x/r0 of the rise; the tidal
    # coupling of a 100 m tether is (L/r0)^2 ~ 2e-10 of g. 2e-3 has margin
    # and would catch a thrust applied in the wrong frame or to the wrong mass
    # (a radial or normal thrust gives no secular rise).
    assert err < 2e-3, (x[-1], expected[-1])


def test_thrust_on_a_prescribed_A_is_ignored():
    sv = {"planet.J2": 0.0, "endA.fixed": True}
    free = helpers.simulate(sv, 200.0, 10.0, ["endA.position.x", "tension.B"])
    pushed = helpers.simulate({**sv, "endA.thrust.alongTrack": 100.0}, 200.0, 10.0, ["endA.position.x", "tension.B"])
    assert np.array_equal(free["endA.position.x"], pushed["endA.position.x"])
    assert np.array_equal(free["tension.B"], pushed["tension.B"])
