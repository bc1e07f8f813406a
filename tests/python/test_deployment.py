"""Deployment and retrieval through the input reel.rate (m/s, positive pays out)."""

import time

import numpy as np
import pytest

import helpers


def test_deployment_1km_to_10km(record):
    rate = 1.0  # m/s, constant: set as the input's start value
    L0 = 1000.0
    sv = {
        "planet.J2": 0.0,
        "tether.length": L0,
        "reel.rate": rate,
        # 200 m segments at the start; nodes are inserted as the tether pays out
        "tether.segments": 5,
    }
    outs = ["length.unstretched", "mass.total", "libration.pitch", "segments", "tension.A"]
    t0 = time.perf_counter()
    res = helpers.simulate(sv, 9000.0, 50.0, outs)
    record("wall time deployment 9000 s [s]", f"{time.perf_counter() - t0:.2f}")
    t = res["time"]
    L = res["length.unstretched"]

    # length.unstretched follows the integral of reel.rate. The reel is
    # kinematic, so this is exact up to the integration of dL/dt = rate
    # (round-off): 1e-6 relative is generous.
    expected = L0 + rate * t
    err = np.abs(L - expected) / expected
    record("max rel err length.unstretched", f"{err.max():.2e}")
    assert np.all(err < 1e-6), (L[-1], expected[-1])
    assert L[-1] == pytest.approx(10e3, rel=1e-6)

    # Mass conserved: paid-out tether leaves A (INTERFACE.md endA.mass). Node
    # insertion only redistributes mass: 1e-9 relative allows round-off.
    m = res["mass.total"]
    rel_m = np.abs(m - m[0]) / m[0]
    record("max rel mass drift", f"{rel_m.max():.2e}")
    assert np.all(rel_m < 1e-9)

    # Pitch lags during deployment (Coriolis; PHYSICS.md case 12:
    # sin 2 theta = -4 k / (3 Omega) < 0 for k = L'/L > 0). From t = 0 the
    # Coriolis term drives theta'' = -2 (L'/L) Omega < 0, so by 500 s the lag
    # is well established.
    p = res["libration.pitch"]
    late = t > 500.0
    record("pitch range t>500 s [deg]", f"{np.degrees(p[late].min()):.1f} .. {np.degrees(p[late].max()):.1f}")
    assert np.all(p[late] < 0.0), p[late]

    # Nodes are inserted as the tether gets longer.
    seg = res["segments"]
    record("segments start -> end", f"{seg[0]} -> {seg[-1]}")
    assert seg[-1] > seg[0]
    assert np.all(np.diff(seg) >= 0), "segments decreased during pure deployment"


def test_retrieval_stops_at_min_length(record):
    L0, rate, lmin = 2000.0, -2.0, 100.0
    sv = {
        "planet.J2": 0.0,
        "tether.length": L0,
        "tether.segments": 10,
        "reel.rate": rate,
        "reel.minLength": lmin,
    }
    names = ["length.unstretched", "mass.total", "segments"]
    t_stop = (L0 - lmin) / -rate  # 950 s
    h = 10.0
    t0 = time.perf_counter()
    with helpers.Slave(logging_on=True, categories=["logStatusWarning", "logStatusError", "logEvents"]) as s:
        s.initialize(sv)
        first = s.get(names)
        # The whole run completes without an error (doStep raises on error).
        rows = s.run(0.0, 1200.0, h, names)
        warnings = [m for (st, _, m) in s.logs if st == helpers.WARNING and "minlength" in m.lower()]
        log = s.log_text()
    record("wall time retrieval 1200 s [s]", f"{time.perf_counter() - t0:.2f}")
    t = np.arange(1, len(rows) + 1) * h
    L = rows[:, 0]
    before = t < t_stop
    # Before the stop: L = L0 + rate t (kinematic reel, 1e-6 relative as above)
    np.testing.assert_allclose(L[before], L0 + rate * t[before], rtol=1e-6)
    # From the stop on: held at reel.minLength (within 1e-6 m)
    after = t >= t_stop
    record("length after stop - minLength [m]", f"{np.max(np.abs(L[after] - lmin)):.2e}")
    assert np.all(np.abs(L[after] - lmin) <= 1e-6), L[after]
    m = np.concatenate([[first[1]], rows[:, 1]])
    assert np.all(np.abs(m - m[0]) <= 1e-9 * m[0])
    record("segments start -> end", f"{first[2]} -> {int(rows[-1, 2])}")
    # "retrieval stops here (a warning is logged once)": INTERFACE.md
    assert len(warnings) == 1, f"expected one reel.minLength warning, got {len(warnings)}:\n{log[-3000:]}"
