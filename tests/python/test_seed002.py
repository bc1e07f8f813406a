"""The seed-002 configurations (docs/physics.md section 6): a 200 km tether in 20
segments of 10 km at 450 km, released unstretched, 5000 s. Both integrators
at a tight tolerance must agree on the maximum segment elongation; the steps
and wall time each needs are recorded (the seed found its explicit run
"unstable")."""

import time

import numpy as np
import pytest

import helpers

COMMON = {
    "planet.J2": 0.0,
    "planet.mu": 3.98e14,
    "planet.radius": 6.371e6,
    "orbit.altitude": 450e3,
    "tether.length": 200e3,
    "tether.segments": 20,
    "endA.mass": 10000.0,
    "endB.mass": 10000.0,
    "init.equilibriumStretch": False,
}
SEGMENT = 10e3
# Node mass / l, spring Ke * l, damper Ka * l (section 6 mapping).
MATERIALS = {
    "kevlar": {"tether.linearDensity": 1000.0 / SEGMENT, "tether.EA": 10e3 * SEGMENT, "tether.damping": 20.0 * SEGMENT},
    "steel": {"tether.linearDensity": 400.0 / SEGMENT, "tether.EA": 20e3 * SEGMENT, "tether.damping": 2.0 * SEGMENT},
}


@pytest.mark.parametrize("material", ["kevlar", "steel"])
def test_both_integrators_agree_on_the_peak_segment_elongation(record, material):
    sv = {**COMMON, **MATERIALS[material], "solver.relTol": 1e-9}
    runs = {}
    for method, name in [(1, "implicit"), (2, "explicit")]:
        t0 = time.perf_counter()
        res = helpers.simulate({**sv, "solver.method": method}, 5000.0, 1.0, ["strain.max", "slack", "solver.steps", "solver.rejectedSteps"])
        wall = time.perf_counter() - t0
        runs[name] = res
        record(f"{material} {name} (relTol 1e-9)", f"peak segment elongation over 5000 s {np.max(res['strain.max']) * SEGMENT:.4f} m, {res['solver.steps'][-1]} steps, {res['solver.rejectedSteps'][-1]} rejected, {wall:.2f} s")
    t = runs["explicit"]["time"]
    # The release starts slack (unstretched); the comparison window ends where
    # a segment goes slack again. At each slack touch the tension law has a
    # kink (a jump of its derivative, with damping of the tension itself), and
    # each touch multiplies any difference, even round-off, by ~5-10: after a
    # few touches two correct integrations no longer agree (the independent
    # reference test shows the same for its own rtol 1e-12 and 1e-13 runs).
    # That, with the explicit method's stiffness bound, is what the seed saw
    # as an "unstable" ODE45 run. The lightly damped steel line touches slack
    # again and again; the heavily damped Kevlar one never does after t = 0.
    slack = np.logical_or(runs["explicit"]["slack"], runs["implicit"]["slack"]) & (t > 1.0)
    t_window = float(t[np.argmax(slack)]) if slack.any() else float(t[-1])
    window = t <= t_window
    peaks = {name: float(np.max(r["strain.max"][window])) * SEGMENT for name, r in runs.items()}
    diff = abs(peaks["implicit"] - peaks["explicit"]) / peaks["explicit"]
    record(f"{material} implicit vs explicit peak elongation up to {t_window:.0f} s (first re-slack or the end)", f"{peaks['implicit']:.5f} vs {peaks['explicit']:.5f} m, {diff:.1e}")
    # Each run is converged to ~1e-6 of the stretch at relTol 1e-9 within the
    # window; 1% is the bound.
    assert diff < 0.01, peaks
    assert peaks["explicit"] > 0.1  # the release really stretches the tether
    if material == "kevlar":
        # Heavily damped (Ka l / (Ke l) = 2e-3 s), the Kevlar line's slack
        # touches die out and the whole run stays well conditioned: the peak
        # over all 5000 s agrees too. The steel line's (1e-4 s) do not.
        whole = {name: float(np.max(r["strain.max"])) * SEGMENT for name, r in runs.items()}
        assert abs(whole["implicit"] - whole["explicit"]) < 0.01 * whole["explicit"], whole
