"""Aerodynamic drag and the electrodynamic force, against analytic decay
rates and the force densities seed 001 quotes."""

import numpy as np
import pytest

import helpers
from helpers import MU, RADIUS, ALTITUDE

# Vallado table 8-4 layer containing 300 km: base 300 km, 2.418e-11 kg/m^3,
# scale height 53.628 km (the FMU's table is checked for continuity in Rust).
RHO_300 = 2.418e-11


def test_drag_decays_a_single_body_at_the_analytic_rate(record):
    """A compact body (tether 10 m, 1 segment, negligible mass) in a
    circular orbit under drag from a non-rotating atmosphere: da/dt = -rho
    sqrt(mu a) Cd A / m."""
    m, cd, area = 1000.0, 2.2, 10.0
    sv = {"planet.J2": 0.0, "planet.rotationRate": 0.0, "atmosphere.model": 2,
          "endA.mass": m, "endA.dragArea": area, "endA.dragCoefficient": cd,
          "endB.mass": 1e-3, "tether.length": 10.0, "tether.segments": 1,
          "tether.linearDensity": 1e-6, "tether.diameter": 0.0, "tether.EA": 1e3}
    a = RADIUS + ALTITUDE
    period = 2 * np.pi * np.sqrt(a**3 / MU)
    res = helpers.simulate(sv, period, period / 100, ["cm.altitude", "drag.endA"])
    t, h = res["time"], res["cm.altitude"]
    # Under a constant along-track deceleration the radius follows Hill's
    # x(t) = 2 f t / n - 2 f / n^2 sin(n t): after one whole period the
    # oscillating part is back to zero and x = (da/dt) T exactly.
    rate = (h[-1] - h[0]) / (t[-1] - t[0])
    expected = -RHO_300 * np.sqrt(MU * a) * cd * area / m
    err = helpers.rel_err(rate, expected)
    record("decay rate over one orbit [m/s] (analytic %.5e)" % expected, f"{rate:.5e}, rel err {err:.1e}")
    # The formula is first order in the decay; over one orbit the radius
    # drops ~150 m, so the density rises by 150/53628 = 0.3% on average over
    # the orbit (+0.15%), and Hill's equations hold to ~x/r0. 2% is the
    # issue's bound and holds with margin; a co-rotating atmosphere would be
    # ~6% slower here, so the test also sees the wind model.
    assert err < 0.02, (rate, expected)
    drag = res["drag.endA"][0]
    v = np.sqrt(MU / a)
    assert drag == pytest.approx(0.5 * RHO_300 * v**2 * cd * area, rel=1e-3)


def test_drag_on_a_20_km_tether_at_300_km_is_in_seed_001s_range(record):
    res = helpers.simulate({"atmosphere.model": 2}, 100.0, 10.0, ["drag.tether", "length.stretched"])
    per_metre = res["drag.tether"][0] / res["length.stretched"][0]
    record("tether drag per metre [N/m] (seed 001: 1e-6 to 1e-5)", f"{per_metre:.3e}")
    assert 1e-6 <= per_metre <= 1e-5


def test_electrodynamic_force_density_and_direction(record):
    """The force per metre per ampere is of order the local field, ~2e-5 N/m/A
    (seed 001), and a current flowing up the tether (A below, B above) on an
    eastward orbit brakes the system: the CM descends; the opposite current
    raises it."""
    base = {"planet.J2": 0.0}
    a = RADIUS + ALTITUDE
    period = 2 * np.pi * np.sqrt(a**3 / MU)
    outs = ["cm.altitude", "electrodynamic.force", "length.stretched"]
    up = helpers.simulate({**base, "tether.current": 10.0}, period, 30.0, outs)
    down = helpers.simulate({**base, "tether.current": -10.0}, period, 30.0, outs)
    none = helpers.simulate(base, period, 30.0, outs)
    density = up["electrodynamic.force"] / (10.0 * up["length.stretched"])
    record("electrodynamic force per metre per ampere [N/m/A] (seed 001: ~2e-5)", f"{density.min():.3e} .. {density.max():.3e}")
    # A dipole of 3.12e-5 T at the surface gives 2.7e-5 T at 300 km on the
    # magnetic equator, 5.4e-5 T at its poles; the part normal to the tether
    # and the 28.5 deg inclination keep the force per metre per ampere within
    # [1e-5, 5e-5], seed 001's "2e-5 N/m per ampere" to a factor 2.5.
    assert np.all(density > 1e-5) and np.all(density < 5e-5)
    drop_up = up["cm.altitude"][-1] - none["cm.altitude"][-1]
    drop_down = down["cm.altitude"][-1] - none["cm.altitude"][-1]
    record("CM altitude change after one orbit vs no current [m] (I=+10 A, I=-10 A)", f"{drop_up:.2f}, {drop_down:.2f}")
    assert drop_up < -10.0 and drop_down > 10.0
    # The force is linear in I: the two changes are equal and opposite to
    # first order (the orbit change is 1e-4 of the radius).
    assert abs(drop_up + drop_down) < 0.02 * abs(drop_up)
