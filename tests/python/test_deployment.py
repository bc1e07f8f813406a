"""Deployment and retrieval through the input reel.rate (m/s, positive pays out)."""

import time

import numpy as np
import pytest

import helpers


def _deployment_pitch_reference(L0, rate, t):
    """docs/physics.md section 5, case 12 equation with L = L0 + rate t, from theta = theta' = 0."""
    from scipy.integrate import solve_ivp

    omega = helpers.orbit_rate(helpers.RADIUS + helpers.ALTITUDE)

    def rhs(_t, y):
        k = rate / (L0 + rate * _t)
        return [y[1], -2.0 * k * (y[1] + omega) - 1.5 * omega**2 * np.sin(2.0 * y[0])]

    sol = solve_ivp(rhs, (0.0, float(t[-1])), [0.0, 0.0], t_eval=t, rtol=1e-10, atol=1e-13)
    assert sol.success
    return sol.y[0]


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

    # Mass conserved: paid-out tether leaves A (docs/interface.md endA.mass). Node
    # insertion only redistributes mass: 1e-9 relative allows round-off.
    m = res["mass.total"]
    rel_m = np.abs(m - m[0]) / m[0]
    record("max rel mass drift", f"{rel_m.max():.2e}")
    assert np.all(rel_m < 1e-9)

    # Pitch lags during deployment (Coriolis). Reference: docs/physics.md section 5, case 12's
    # in-plane equation of a dumbbell with a changing length,
    #     theta'' + 2 (L'/L) (theta' + Omega) + 1.5 Omega^2 sin(2 theta) = 0,
    # integrated here with L = L0 + rate t, released at theta = theta' = 0.
    # Note: it does NOT stay negative: the libration excited by starting from
    # the vertical swings about the drifting equilibrium sin(2 theta) =
    # -4 k/(3 Omega) and touches +0.9 deg near t = 3300 s and 6600 s. So the
    # test checks the lag against this reference instead of a sign.
    p = res["libration.pitch"]
    ref = _deployment_pitch_reference(L0, rate, t)
    dev = np.degrees(np.abs(p - ref))
    record("max |pitch - case-12 reference| [deg]", f"{dev.max():.3f}")
    record("pitch range [deg]", f"{np.degrees(p.min()):.1f} .. {np.degrees(p.max()):.1f}")
    # 1 deg (3.5% of the 28.6 deg peak lag): the reference neglects the
    # tether's own mass (rho_L L <= 50 kg against m_red ~ 500 kg; its share of
    # the libration inertia, m_t/(3 m_red) <= 3%) and the tether's bowing.
    assert dev.max() < 1.0, dev
    # The lag: negative on average, and negative wherever the reference lags
    # by more than the 1 deg tolerance.
    late = t > 500.0
    assert np.mean(p[late]) < np.radians(-5.0)
    clear = ref < np.radians(-1.0)
    assert np.all(p[clear] < 0.0)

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
    # "retrieval stops here (a warning is logged once)": docs/interface.md
    assert len(warnings) == 1, f"expected one reel.minLength warning, got {len(warnings)}:\n{log[-3000:]}"


def test_varying_reel_rate_input_through_fmpy(record):
    """reel.rate driven by an fmpy input signal: steps at 300 s and 600 s
    (repeated time rows make fmpy step the input exactly there)."""
    L0 = 2000.0
    sig = np.array(
        [(0.0, 0.5), (300.0, 0.5), (300.0, -0.25), (600.0, -0.25), (600.0, 0.0), (800.0, 0.0)],
        dtype=[("time", np.float64), ("reel.rate", np.float64)],
    )
    sv = {"planet.J2": 0.0, "tether.length": L0, "tether.segments": 10, "reel.rate": 0.5}
    res = helpers.simulate(sv, 800.0, 50.0, ["length.unstretched", "mass.total"], input=sig)
    t = res["time"]
    # the integral of the piecewise-constant rate
    expected = L0 + 0.5 * np.minimum(t, 300.0) - 0.25 * np.clip(t - 300.0, 0.0, 300.0)
    # kinematic reel: exact up to round-off; 1e-9 relative
    np.testing.assert_allclose(res["length.unstretched"], expected, rtol=1e-9)
    m = res["mass.total"]
    assert np.all(np.abs(m - m[0]) <= 1e-9 * m[0])
