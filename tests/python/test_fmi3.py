"""Tether-fmi3.fmu and ReelController-fmi3.fmu through fmpy (issue 15): the
FMI 3.0 face (crates/fmi3) over the same models as the FMI 2.0 FMUs. fmpy's
validator is the checker of the archives; the FMI 2.0 FMUs are the reference
for the numbers: the face only translates calls, so every output of the
default experiment, the seed-002 case, a reel deployment and the coupled
controller deployment must be bit-identical to the FMI 2.0 FMU's."""

import sys
import time
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

import helpers

sys.path.insert(0, str(helpers.REPO / "examples"))
import coupled_deployment  # noqa: E402

FMU_DIR = helpers.REPO / "target" / "fmu"
PAIRS = {
    "Tether": (FMU_DIR / "Tether.fmu", FMU_DIR / "Tether-fmi3.fmu"),
    "ReelController": (FMU_DIR / "ReelController.fmu", FMU_DIR / "ReelController-fmi3.fmu"),
}


def fmi3_path(name):
    path = PAIRS[name][1]
    assert path.is_file(), f"{path} does not exist: build it with ./fmu-build.sh"
    return path


def assert_bit_identical(a, b):
    """Every column of two fmpy results, to the bit (NaN where NaN)."""
    assert a.dtype.names == b.dtype.names
    assert a.shape == b.shape
    differ = [n for n in a.dtype.names if not np.array_equal(a[n], b[n], equal_nan=True)]
    assert differ == [], differ


@pytest.mark.parametrize("name", PAIRS)
def test_fmpy_validate_is_clean(name, record):
    problems = validate_fmu(str(fmi3_path(name)))
    record(f"{name}-fmi3.fmu fmpy validate problems", len(problems))
    assert problems == []
    md = fmpy.read_model_description(str(fmi3_path(name)))
    assert md.fmiVersion == "3.0"
    with zipfile.ZipFile(fmi3_path(name)) as zf:
        binaries = sorted(n for n in zf.namelist() if n.startswith("binaries/"))
    record(f"{name}-fmi3.fmu binaries", ", ".join(binaries))
    # FMI 3.0's platform tuples, no FMI 2.0 folder (fmpy.supported_platforms
    # reports x86_64-linux by its FMI 2.0 name, linux64).
    assert f"binaries/x86_64-linux/{name}.so" in binaries
    assert not any(b.startswith(("binaries/linux64/", "binaries/win64/")) for b in binaries)


@pytest.mark.parametrize("name", PAIRS)
def test_default_experiment_is_bit_identical_to_fmi2(name, record):
    fmi2, fmi3 = PAIRS[name]
    t0 = time.perf_counter()
    r3 = fmpy.simulate_fmu(str(fmi3_path(name)))
    wall3 = time.perf_counter() - t0
    t0 = time.perf_counter()
    r2 = fmpy.simulate_fmu(str(fmi2))
    wall2 = time.perf_counter() - t0
    record(f"{name} default experiment FMI 3.0 vs 2.0", f"{r3.shape[0]} rows x {len(r3.dtype.names)} columns identical; {wall3:.2f} s vs {wall2:.2f} s")
    assert_bit_identical(r2, r3)


# The seed-002 Kevlar case (test_seed002.py): a 200 km tether in 20 segments
# released unstretched, 5000 s, with its Enumeration and Boolean start values
# set through fmi3SetInt64 and fmi3SetBoolean by fmpy.
SEED002 = {
    "planet.J2": 0.0,
    "planet.mu": 3.98e14,
    "planet.radius": 6.371e6,
    "orbit.altitude": 450e3,
    "tether.length": 200e3,
    "tether.segments": 20,
    "endA.mass": 10000.0,
    "endB.mass": 10000.0,
    "init.equilibriumStretch": False,
    "tether.linearDensity": 1000.0 / 10e3,
    "tether.EA": 10e3 * 10e3,
    "tether.damping": 20.0 * 10e3,
    "solver.method": 1,
}
# A reel deployment (test_deployment.py): 1 km paid out at 1 m/s, nodes
# inserted at the reel.
DEPLOYMENT = {"planet.J2": 0.0, "tether.length": 1000.0, "reel.rate": 1.0, "tether.segments": 5}


@pytest.mark.parametrize("case,start_values,stop", [("seed-002 Kevlar", SEED002, 5000.0),
                                                     ("deployment 1 km at 1 m/s", DEPLOYMENT, 3000.0)])
def test_case_is_bit_identical_to_fmi2(case, start_values, stop, record):
    fmi2, fmi3 = PAIRS["Tether"]
    runs = [fmpy.simulate_fmu(str(f), start_values=start_values, stop_time=stop, output_interval=10.0)
            for f in (fmi2, fmi3_path("Tether"))]
    record(f"{case}: FMI 3.0 vs 2.0", f"{runs[1].shape[0]} rows x {len(runs[1].dtype.names)} columns identical")
    assert_bit_identical(*runs)
    # The case is the one it names: the tether stretched, or paid out.
    if "deployment" in case:
        assert runs[1]["length.unstretched"][-1] == pytest.approx(1000.0 + stop, rel=1e-6)
    else:
        assert np.max(runs[1]["strain.max"]) * 10e3 > 0.1


def test_controller_coupling_through_both_fmi3_fmus(record):
    """test_controller.py's coupled deployment (Tether in tension mode,
    ReelController's Rupp law, exchanging every 1 s), run through the two
    FMI 3.0 FMUs in a plain fmpy loop for one orbit: every exchanged signal
    at every communication point is the FMI 2.0 loop's, to the bit."""
    stop = helpers.orbit_period(helpers.RADIUS + helpers.ALTITUDE)
    t0 = time.perf_counter()
    rows3 = coupled_deployment.deploy(stop=stop, **coupled_deployment.fmu_paths(3))
    wall3 = time.perf_counter() - t0
    rows2 = coupled_deployment.deploy(stop=stop, **coupled_deployment.fmu_paths(2))
    length = rows3[:, 1]
    record("coupled deployment, one orbit, FMI 3.0 loop",
           f"{rows3.shape[0]} points identical to FMI 2.0; L = {length[-1]:.1f} m; {wall3:.1f} s wall")
    assert rows3.shape == rows2.shape
    assert np.array_equal(rows3, rows2, equal_nan=True)
    # The loop deploys: from 100 m to well past half the 20 km program.
    assert length[0] == 100.0 and length[-1] > 10e3
