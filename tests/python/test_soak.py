"""Soak runs: long simulations stay finite, keep their energy and do not grow
in memory (issue 5, item 6)."""

import math
import resource

import numpy as np

import helpers
from helpers import MASS_A, MASS_B, MU, RADIUS, ALTITUDE


def rss_mb():
    """Current resident set of this process (MB), from /proc."""
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    return pages * resource.getpagesize() / 2**20


def test_hundred_orbits_of_the_default_scenario_stay_finite_and_conservative(record):
    """100 orbits without damping or J2: every output finite, the energy
    drift at the solver's tolerance, and the process's memory flat."""
    period = helpers.orbit_period(RADIUS + ALTITUDE)
    names = ["tension.A", "tension.B", "elongation", "libration.pitch", "energy.total"]
    with helpers.Slave() as s:
        s.initialize({"tether.damping": 0.0, "planet.J2": 0.0, "init.pitch": 0.05})
        # Communication points on a 10 s and then 50 s grid (the FMU checks
        # that each doStep starts where the last one ended).
        t_two = 10.0 * round(2 * period / 10.0)
        t_end = t_two + 50.0 * round((100 * period - t_two) / 50.0)
        rows = s.run(0.0, t_two, 10.0, names)
        rss_after_two = rss_mb()
        # The other 98 orbits keep only running extremes, so that the
        # memory measured is the FMU's, not this test's.
        e0 = rows[0, 4]
        finite, drift = bool(np.all(np.isfinite(rows))), float(np.max(np.abs(rows[:, 4] - e0)))
        t = t_two
        while t < t_end - 1e-9:
            s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=50.0)
            t += 50.0
            values = s.get(names)
            finite &= all(math.isfinite(v) for v in values)
            drift = max(drift, abs(values[4] - e0))
        rss_end = rss_mb()
    assert finite, "a non-finite output"
    omega = math.sqrt(MU / (RADIUS + ALTITUDE) ** 3)
    e_rel = MASS_A * MASS_B / (MASS_A + MASS_B) * (omega * helpers.LENGTH) ** 2
    record("100 orbits: energy drift [J]", f"{drift:.3e} (energy of the relative motion {e_rel:.2e} J)")
    record("100 orbits: resident set after 2 and after 100 orbits [MB]", f"{rss_after_two:.1f}, {rss_end:.1f}")
    # One-step methods accumulate per-step errors: at relTol 1e-6 over 100
    # orbits the drift stays below 100 relTol of the relative-motion energy
    # (case 13 allows 10 relTol over 2 orbits; 50x the orbits, 10x the bound,
    # as a linear drift would need).
    assert drift < 100 * helpers.REL_TOL * e_rel, drift
    # Nothing grows with time: 1 MB of slack for the allocator and the
    # interpreter.
    assert rss_end - rss_after_two < 1.0, (rss_after_two, rss_end)
