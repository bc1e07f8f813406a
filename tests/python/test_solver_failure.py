"""Solver failure (issue 5, item 2): a communication step the integrator
cannot finish ends with fmi2Discard, Terminated set and LastSuccessfulTime
answered, and a message that says why and what to change. It never loops
without end: every fmi2DoStep has a budget of internal steps
(`solver.maxSteps`, automatic by default). A state saved before the
failing step restores and continues exactly as an instance that never
failed.

Each case here would, without its bound, run for hours (the explicit one)
or for minutes (a 1e7 s step of a librating tether): that they return at all
is the "no hang" half of the test; the other half is what they return.
"""

from __future__ import annotations

import math
import pytest

from test_fmi_behaviour import DISCARD, ERROR, LAST_SUCCESSFUL_TIME, OK, TERMINATED, Instance


def assert_discarded(s: Instance, t0: float, h: float, *words: str) -> float:
    """The step from t0 over h was discarded: Terminated, a last successful
    time inside the step, and a discard message containing `words`.
    Returns the last successful time."""
    assert s.bool_status(TERMINATED) == (OK, 1)
    status, last = s.real_status(LAST_SUCCESSFUL_TIME)
    assert status == OK and t0 <= last < t0 + h, (status, last)
    discards = s.messages(DISCARD)
    assert discards, "a discard must say why"
    for w in words:
        assert w in discards[-1], (w, discards[-1])
    # Only reset, free, state restore and the status getters are allowed now.
    assert s.step(h) == ERROR
    return last


def test_explicit_integrator_on_an_absurdly_stiff_tether_gives_up_within_the_automatic_budget():
    # EA = 1e13 N (the largest allowed) on 200 segments of 100 m: the fastest
    # axial mode is ~2 sqrt(EA / (l m)) ~ 1e6 rad/s, so the explicit
    # integrator needs microsecond steps: 6e8 of them for this 600 s step
    # (hours). The automatic budget (2e6 node-attempts: 9900 for 202
    # nodes) ends it with a discard that names the parameter and the remedy.
    values = {"solver.method": 2, "tether.EA": 1e13, "tether.segments": 200}
    with Instance() as s:
        s.initialize(values)
        st = s.get_state()
        assert s.step(600.0) == DISCARD
        last = assert_discarded(s, 0.0, 600.0, "solver.maxSteps", "9900", "implicit")
        assert 0.0 < last < 10.0
        # The state from before the failed step restores; short steps then
        # continue exactly as an instance that never failed.
        assert s.set_state(st) == OK
        assert s.bool_status(TERMINATED) == (OK, 0)
        s.t = 0.0
        after_restore = s.run(1e-3, 3)
    with Instance() as fresh:
        fresh.initialize(values)
        assert fresh.run(1e-3, 3) == after_restore
    assert all(math.isfinite(x) for row in after_restore for x in row)


def test_a_long_communication_step_is_discarded_at_the_step_budget_and_resumes_after_raising_it():
    # One fmi2DoStep of 1e7 s (the longest the FMU accepts: four months of
    # libration) at solver.maxSteps = 50.
    with Instance() as s:
        s.initialize({"solver.maxSteps": 50, "init.pitch": 0.3})
        s.run(10.0, 2, read=False)
        st = s.get_state()
        assert s.step(1e7) == DISCARD
        last = assert_discarded(s, 20.0, 1e7, "50 internal step attempts", "solver.maxSteps = 50", "shorter communication steps")
        assert 20.0 < last < 1e7
        # The tunable budget is raised on the restored state, then a
        # one-orbit step (several hundred internal steps) goes through and
        # matches an instance that had the larger budget all along.
        assert s.set_state(st) == OK
        assert s.set("solver.maxSteps", 100000) == OK
        s.t = 20.0
        assert s.step(5400.0) == OK, s.messages()
        resumed = s.reals(["tension.A", "libration.pitch", "elongation"]) + [s.get_integer("solver.steps")]
    with Instance() as fresh:
        fresh.initialize({"solver.maxSteps": 100000, "init.pitch": 0.3})
        fresh.run(10.0, 2, read=False)
        assert fresh.step(5400.0) == OK
        assert fresh.reals(["tension.A", "libration.pitch", "elongation"]) + [fresh.get_integer("solver.steps")] == resumed
    assert resumed[3] > 50 + 2, "the orbit needs more internal steps than the first budget"


def test_a_newton_failure_ends_the_step_with_a_discard_not_a_loop():
    # A payout rate of 1e12 m/s cannot be followed by any step: the step
    # shrinks to its floor, and the step ends with a message naming it.
    with Instance() as s:
        s.initialize()
        s.run(10.0, 1, read=False)
        assert s.set("reel.rate", 1e12) == OK
        assert s.step(10.0) == DISCARD
        assert_discarded(s, 10.0, 10.0, "step size")


@pytest.mark.parametrize("value", [-1, 2_000_000_000])
def test_a_bad_step_budget_is_refused_with_its_range(value):
    # solver.maxSteps is tunable, so it is checked when set.
    with Instance() as s:
        s.setup()
        assert s.set("solver.maxSteps", value) == ERROR
        msg = s.messages(ERROR)[-1]
        assert "solver.maxSteps" in msg and str(value) in msg and "[0, 1e9]" in msg, msg
        s.initialize()
        assert s.set("solver.maxSteps", value) == ERROR
