"""The default experiment against its checked-in reference result
(reference/Tether_ref.csv and Tether_ref.opt, the FMI cross-check layout,
written by examples/write_reference.py), compared with
fmpy.util.validate_result: the cross-check's band of 10% of each signal's
range around the reference, 20 of 1000 samples wide in time. A change of
the physics shows as a failed comparison; a refactoring or a speed change
that keeps the results to the tolerance does not."""

from pathlib import Path

import numpy as np
from fmpy.util import read_csv, validate_result

import helpers

REFERENCE = Path(__file__).resolve().parents[2] / "reference"


def options():
    opts = {}
    for line in (REFERENCE / "Tether_ref.opt").read_text().splitlines():
        key, value = line.split(",")
        opts[key.strip()] = float(value)
    return opts


def fresh_run(start_values=None):
    opts = options()
    reference = read_csv(str(REFERENCE / "Tether_ref.csv"))
    result = helpers.simulate(start_values or {}, opts["StopTime"], opts["StepSize"],
                              list(reference.dtype.names[1:]), relative_tolerance=opts["RelTol"])
    return result, reference, opts


def test_the_default_experiment_matches_its_reference_result(record):
    result, reference, opts = fresh_run()
    outliers = validate_result(result, reference, stop_time=opts["StopTime"])
    largest = max(float(np.max(np.abs(result[n] - reference[n]))) / max(float(np.ptp(reference[n])), 1e-300)
                  for n in reference.dtype.names[1:])
    record("default experiment against reference/Tether_ref.csv",
           f"outlier fraction {outliers:g} over {len(reference.dtype.names) - 1} signals; "
           f"largest difference {largest:.1e} of a signal's range")
    assert outliers == 0, outliers


def test_a_changed_physics_fails_the_comparison():
    """The comparison can fail: twice the stiffness halves the elongation
    (8.5 m -> 4.3 m, far outside a band of 10% of its range)."""
    result, reference, opts = fresh_run({"tether.EA": 2e5})
    assert validate_result(result, reference, stop_time=opts["StopTime"]) > 0
