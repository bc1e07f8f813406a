"""examples/sweep.py on a dask.distributed LocalCluster (issue 6, item 3):
an 8-case sweep of deployment rate against stiffness gives the same numbers,
bit for bit, as the same cases run one after another in this process, and
each worker reuses its one FMU instance (fmi2Reset) across its cases."""

import importlib.util
import math
from collections import Counter
from pathlib import Path

import helpers

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "sweep.py"


def load_sweep():
    spec = importlib.util.spec_from_file_location("sweep_example", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_an_eight_case_sweep_on_a_local_cluster_matches_the_serial_run(record):
    sweep = load_sweep()
    fmu_bytes = helpers.require_fmu().read_bytes()
    cases = [(rate, ea) for ea in (1e4, 1e5) for rate in (1.0, 2.0, 5.0, 10.0)]
    distributed = sweep.sweep_dask(cases, fmu_bytes, workers=2, progress=False)
    serial = sweep.sweep_serial(cases, fmu_bytes)
    keys = ["rate_m_s", "EA_N", "peak_tension_N", "final_pitch_deg", "final_roll_deg", "final_length_m", "segments"]
    for d, s in zip(distributed, serial):
        assert [d[k] for k in keys] == [s[k] for k in keys], (d, s)
        assert all(math.isfinite(d[k]) for k in keys)
    per_worker = Counter(d["worker"] for d in distributed)
    record("8-case LocalCluster sweep", f"cases per worker {sorted(per_worker.values())}; "
           f"peak tensions {[round(d['peak_tension_N'], 1) for d in distributed]} N")
    assert max(per_worker.values()) > 1, "a worker reuses its instance for several cases"
    # The physics the sweep shows: the faster the payout, the further the
    # Coriolis force swings the tether back, and every case ends at its
    # deployed length.
    for ea in (1e4, 1e5):
        pitch = [d["final_pitch_deg"] for d in distributed if d["EA_N"] == ea]
        assert all(a > b for a, b in zip(pitch, pitch[1:])), pitch
    for d in distributed:
        assert abs(d["final_length_m"] - (1000.0 + d["rate_m_s"] * sweep.DEPLOY)) < 1e-6 * d["final_length_m"]
