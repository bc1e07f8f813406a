"""Slack and snap (docs/physics.md section 10): a line that goes slack and jerks
taut again, the peak tension between communication points, and the
integrator's work through slack-taut transitions."""

import math

import numpy as np

import helpers
from helpers import G0

# The snap case of issue 14: a light line under a heavy tip, uniform gravity,
# A fixed. Damping puts the line's first fixed-fixed mode at 0.2 of critical.
SNAP_L, SNAP_EA, SNAP_RHO, SNAP_M, SNAP_N = 100.0, 6e5, 1e-3, 50.0, 100
OMEGA_LINE = math.pi * math.sqrt(SNAP_EA / SNAP_RHO) / SNAP_L  # rad/s
SNAP_C = 2 * 0.2 * SNAP_EA / OMEGA_LINE  # N s
K_SNAP = SNAP_EA / SNAP_L  # N/m
# Kelvin-Voigt damping c de/dt on the tip-mass mode sqrt(k/m): c/L of
# dashpot on the tip, 0.29% of critical.
ZETA_SNAP = SNAP_C / SNAP_L / (2 * math.sqrt(K_SNAP * SNAP_M))
# The pulse: 1.5 m g up for the first second, from the hanging equilibrium;
# the line goes slack, the tip coasts up and falls back.
THRUST = 1.5 * SNAP_M * G0
PULSE = 1.0  # s


def massless_spring_peak(h_fall):
    """The peak tension (N) of the tip mass on a massless line after a free
    fall of h_fall (m) past the unstretched length: T = m g (1 + sqrt(1 +
    2 k h / (m g))), energy balance (docs/physics.md section 10)."""
    return SNAP_M * G0 * (1 + math.sqrt(1 + 2 * K_SNAP * h_fall / (SNAP_M * G0)))


def assert_snap_peak(peak, formula):
    """Issue 14's tolerance is 1%. The massless-spring balance is off by the
    damping's zeta pi / 2 = 0.45% (docs/physics.md section 10) and by about the
    line's mass ratio, 0.2%, either way: within 0.25% of the damping loss
    says the peak is located to better than the physics it is checked on.
    Returns the deviation and the damping loss."""
    dev = peak / formula - 1
    expected = -ZETA_SNAP * math.pi / 2
    assert abs(dev) < 0.01, (peak, formula)
    assert abs(dev - expected) < 2.5e-3, (dev, expected)
    return dev, expected


def snap_start_values(rel_tol=1e-6):
    return {"gravity.model": 2, "gravity.g": G0, "endA.fixed": True, "init.deployUp": False,
            "init.equilibriumStretch": True, "tether.length": SNAP_L, "tether.EA": SNAP_EA,
            "tether.linearDensity": SNAP_RHO, "endB.mass": SNAP_M, "tether.segments": SNAP_N,
            "tether.damping": SNAP_C, "solver.relTol": rel_tol}


# relTol 1e-4: the snap's peak is converged there (1e-4, 1e-5 and 1e-6 give
# 4682.33, 4682.38 and 4682.40 N), and the slack line's own motion, which is
# most of the work, is cheap enough for a test. Most runs stop at 3 s, after
# the first snap; the rebound flings the light line about like a whip, which
# one test runs through (6 s) to the second snap.
SNAP_TOL = 1e-4
SNAP_STOP = 3.0


def snap_run(h, stop, names, rel_tol=SNAP_TOL):
    """The snap case in communication steps of h (s); the thrust is on for
    the first PULSE seconds. Rows of `names` after every step, and the
    integrator's counters at the end."""
    with helpers.Slave() as s:
        s.initialize(snap_start_values(rel_tol))
        rows = []
        for i in range(int(round(stop / h))):
            t = i * h
            s.set({"endB.thrust.radial": THRUST if t < PULSE - 1e-9 else 0.0})
            s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            rows.append([float(x) for x in s.get(names)])
        counters = s.get(["solver.steps", "solver.rejectedSteps", "solver.newtonFailures"])
        z_a = s.get(["endA.position.z"])[0]
    return np.array(rows), counters, z_a


def test_snap_peak_against_the_energy_balance_of_a_massless_spring(record):
    """After a free fall of h past the unstretched length, a tip mass m on a
    line of stiffness k = EA/L peaks at T = m g (1 + sqrt(1 + 2 k h / (m g))).
    h comes from the trajectory (a run sampled every millisecond); the peak
    from tension.peak of a run with 1 s communication steps, longer than the
    snap (a quarter period of sqrt(k/m) is 0.14 s), so only the internal
    steps can see it."""
    fine, _, z_a = snap_run(1e-3, SNAP_STOP, ["endB.position.z", "tension.max"])
    h_fall = float(fine[:, 0].max()) - (z_a - SNAP_L)
    formula = massless_spring_peak(h_fall)
    coarse, counters, _ = snap_run(1.0, SNAP_STOP, ["tension.peak", "tension.peakTime", "tension.max"])
    k = int(np.argmax(coarse[:, 0]))
    peak, when = coarse[k, 0], coarse[k, 1]
    dev, expected = assert_snap_peak(peak, formula)
    steps, rejected, failures = counters
    record("free fall past the unstretched length h [m]", f"{h_fall:.6f}")
    record("snap peak, tension.peak at 1 s steps [N] (energy balance %.2f)" % formula,
           f"{peak:.2f} at t = {when:.4f} s: {dev:+.3%} (damping alone: {expected:+.3%})")
    record("snap run's internal steps (accepted, rejected, Newton failures)",
           f"{steps}, {rejected}, {failures}")
    # The communication points themselves miss the snap.
    assert coarse[:, 2].max() < 0.9 * peak
    # The peak's time lies in the snap: the tip stopped, the line at its
    # longest (the fine run's largest sampled tension is within 1 ms of it).
    k_fine = int(np.argmax(fine[:, 1]))
    assert abs((k_fine + 1) * 1e-3 - when) < 2e-3, (k_fine, when)
    assert failures <= 0.1 * (steps + rejected)


def test_second_snap_after_the_rebound_flight_within_the_automatic_step_budget(record):
    """The snap case through the rebound: the first snap throws the tip up
    again, the light line flies slack (its nodes jerk taut one after another,
    thousands of switches per second), and the tip falls into a second snap.
    In 0.5 s communication steps that runs within the automatic step budget
    (solver.maxSteps 0: 19 607 attempts for 102 nodes), which it did not
    before switches were predicted (it stopped at 4.5 s). The second peak
    obeys the same energy balance as the first, with h from the rebound's
    apex: the tip is in free flight at the communication points of its
    flight (tension.B = 0 at both, and z + v^2 / 2 g the same at both), so
    the apex is z + v^2 / (2 g) there."""
    names = ["tension.peak", "tension.peakTime", "endB.position.z", "endB.velocity.z", "tension.B"]
    rows, counters, z_a = snap_run(0.5, 6.0, names)
    times = 0.5 * np.arange(1, len(rows) + 1)
    flight = [i for i, t in enumerate(times) if 3.4 < t < 4.6 and rows[i, 4] == 0.0]
    apexes = [rows[i, 2] + rows[i, 3] ** 2 / (2 * G0) for i in flight]
    assert len(flight) >= 2 and max(apexes) - min(apexes) < 1e-6, (flight, apexes)
    h_fall = apexes[0] - (z_a - SNAP_L)
    formula = massless_spring_peak(h_fall)
    later = times > 4.6
    k = int(np.argmax(np.where(later, rows[:, 0], 0.0)))
    peak, when = rows[k, 0], rows[k, 1]
    dev, expected = assert_snap_peak(peak, formula)
    steps, rejected, failures = counters
    record("second snap: fall h from the rebound's apex [m]", f"{h_fall:.6f}")
    record("second snap peak at 0.5 s steps [N] (energy balance %.2f)" % formula,
           f"{peak:.2f} at t = {when:.4f} s: {dev:+.3%} (damping alone: {expected:+.3%})")
    record("6 s snap run's internal steps (accepted, rejected, Newton failures)",
           f"{steps}, {rejected}, {failures}")
    assert failures <= 0.1 * (steps + rejected)


def test_tension_peak_between_communication_points_is_the_largest_internal_tension():
    """tension.peak is never below the tension at either end of its
    communication step, and a run in steps ten times shorter sees the same
    peaks: the largest of its ten steps' peaks, to the integration's
    accuracy (relTol 1e-4 on the strains; the two runs take different
    internal steps)."""
    coarse, _, _ = snap_run(0.5, SNAP_STOP, ["tension.peak", "tension.max"])
    fine, _, _ = snap_run(0.05, SNAP_STOP, ["tension.peak", "tension.max"])
    for i in range(len(coarse)):
        start = coarse[i - 1, 1] if i > 0 else 0.0
        assert coarse[i, 0] >= max(start, coarse[i, 1]) - 1e-9
        sub = fine[10 * i:10 * i + 10, 0].max()
        assert abs(coarse[i, 0] - sub) <= 1e-3 * max(sub, 1.0), (i, coarse[i, 0], sub)


def test_unstretched_release_of_a_1000_segment_line_needs_no_step_budget_override(record):
    """The MoorDyn bench's case (benches/moordyn_baseline.py): 1000 m, 1000
    segments, heavily damped (c = 8053 N s), released unstretched so that a
    slack front runs down the line. It used to need ~5000 step attempts per
    0.1 s, half of them Newton failures, and a raised solver.maxSteps."""
    sv = {"gravity.model": 2, "gravity.g": G0, "endA.fixed": True, "init.deployUp": False,
          "init.equilibriumStretch": False, "tether.length": 1000.0, "tether.EA": 6e5,
          "tether.linearDensity": 0.05, "endB.mass": 50.0, "tether.segments": 1000,
          "tether.damping": 8052.92658417809, "solver.relTol": 1e-6}
    with helpers.Slave() as s:
        s.initialize(sv)
        tip = 0.0
        for i in range(20):
            s.fmu.doStep(currentCommunicationPoint=0.1 * i, communicationStepSize=0.1)
            tip = max(tip, s.get(["tension.peak"])[0])
        steps, rejected, failures = s.get(["solver.steps", "solver.rejectedSteps", "solver.newtonFailures"])
    record("1000-segment release, 2 s: steps, rejected, Newton failures", f"{steps}, {rejected}, {failures}")
    assert failures <= 0.1 * (steps + rejected)
    # The line's weight and the tip's (50 kg each) have come onto A: the
    # front reached B at 1000 m / 3464 m/s = 0.29 s.
    assert tip > 100.0 * G0


def test_slack_start_deployment_has_no_newton_failure_storm(record):
    """100 m deployed at 2 m/s from an unstretched tether (the reel pays out
    from the first instant): the tether starts slack and goes taut as the
    gravity gradient pulls it out."""
    sv = {"tether.length": 100.0, "tether.segments": 10, "init.equilibriumStretch": False,
          "reel.rate": 2.0}
    with helpers.Slave() as s:
        s.initialize(sv)
        slack_seen = False
        for i in range(100):
            s.fmu.doStep(currentCommunicationPoint=10.0 * i, communicationStepSize=10.0)
            slack_seen |= s.get(["slack"])[0]
        steps, rejected, failures = s.get(["solver.steps", "solver.rejectedSteps", "solver.newtonFailures"])
        length = s.get(["length.unstretched"])[0]
    fraction = failures / (steps + rejected)
    record("slack-start deployment, 1000 s: steps, rejected, Newton failures (fraction)",
           f"{steps}, {rejected}, {failures} ({fraction:.1%})")
    assert abs(length - 2100.0) < 1e-6 * 2100.0
    assert fraction <= 0.1, (steps, rejected, failures)


def test_newton_failures_are_counted_among_the_rejected_steps():
    """solver.newtonFailures is part of solver.rejectedSteps and only grows."""
    with helpers.Slave() as s:
        s.initialize(snap_start_values())
        last = 0
        for i in range(int(SNAP_STOP)):
            s.set({"endB.thrust.radial": THRUST if i == 0 else 0.0})
            s.fmu.doStep(currentCommunicationPoint=float(i), communicationStepSize=1.0)
            steps, rejected, failures = s.get(["solver.steps", "solver.rejectedSteps", "solver.newtonFailures"])
            assert 0 <= last <= failures <= rejected
            last = failures
