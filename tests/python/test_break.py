"""Tether break (tether.breakingTension): a thrust pulse on B spikes the
tension at B's segment past the breaking tension; the tether severs there,
the event is logged, and B then flies a Kepler orbit on its own."""

import numpy as np
from scipy.integrate import solve_ivp

import helpers
from helpers import MU

PULSE = np.array(
    [(0.0, 0.0), (100.0, 0.0), (100.0, 2000.0), (102.0, 2000.0), (102.0, 0.0), (2000.0, 0.0)],
    dtype=[("time", float), ("endB.thrust.radial", float)],
)
BASE = {"planet.J2": 0.0, "tether.breakingTension": 100.0, "solver.relTol": 1e-9}


def test_pulse_breaks_the_tether_at_b_and_the_event_is_logged(record):
    with helpers.Slave(logging_on=True) as fmu:
        fmu.set(BASE)
        fmu.initialize()
        t, broke_at = 0.0, None
        vr_thrust = fmu.vr("endB.thrust.radial")
        while t < 200.0:
            fmu.set({"endB.thrust.radial": 2000.0 if 100.0 <= t < 102.0 else 0.0})
            fmu.run(t, t + 0.5, 0.5, ["broken"])
            t += 0.5
            broken, tension_b, tension_max = fmu.get(["broken", "tension.B", "tension.max"])
            if broken and broke_at is None:
                broke_at = t
                assert tension_b == 0.0
        logs = fmu.log_text()
    assert vr_thrust is not None
    assert broke_at is not None and 100.0 < broke_at <= 102.5, broke_at
    line = next((l for l in logs.splitlines() if "tether broke" in l), "")
    record("break event", line.strip()[:160])
    assert "segment 20 of 20" in line, logs[-2000:]
    event_time = float(line.split("at t = ")[1].split(" s")[0])
    assert 100.0 < event_time < 102.0
    # The break is located to 0.1% of the breaking tension.
    reported = float(line.split("tension ")[1].split(" N")[0])
    assert 100.0 <= reported <= 100.1, reported


def test_after_the_break_b_flies_a_kepler_orbit(record):
    """Once severed at its own segment, B (with its half segment of tether) is
    a free point mass in point-mass gravity (J2 = 0): its orbit from any state
    after the break must match a two-body propagation of that state."""
    names = [f"endB.position.{c}" for c in "xyz"] + [f"endB.velocity.{c}" for c in "xyz"] + ["broken"]
    res = helpers.simulate(BASE, 1200.0, 50.0, names, input=PULSE)
    t = res["time"]
    i0 = int(np.searchsorted(t, 150.0))
    assert res["broken"][i0]
    y0 = np.array([res[n][i0] for n in names[:6]])

    def two_body(_, y):
        r = y[:3]
        return np.concatenate([y[3:], -MU * r / np.linalg.norm(r) ** 3])

    ref = solve_ivp(two_body, (t[i0], t[-1]), y0, method="DOP853", rtol=1e-12, atol=1e-6, t_eval=t[i0:])
    fmu_pos = np.array([res[n][i0:] for n in names[:3]])
    err = float(np.max(np.linalg.norm(fmu_pos - ref.y[:3], axis=0)))
    record("B after the break vs two-body propagation over 1050 s [m]", f"{err:.3e}")
    # The FMU controls B's position relative to the CM to relTol (1e-9) times
    # (distance + tether length) ~ 4e-5 m per step, over ~100 steps; the
    # two-body reference is converged to < 1e-6 m. 0.05 m is well above
    # both and far below the ~km a remaining tether force would cause.
    assert err < 0.05, err
