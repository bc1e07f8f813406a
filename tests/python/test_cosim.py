"""Tether.fmu + ReelController.fmu as an SSP file, run in OSP libcosim
(issue 6, item 2), against the same system in a plain fmpy loop.

- The SSP (examples/coupled_cosim.py) reads back with pyssp-standard: two
  FMU resources, four connections, all of them valid.
- libcosim and the plain loop run the same Jacobi scheme (every FMU steps
  from t with the others' outputs at t), and agree bit for bit: the stated
  tolerance is zero, since the two engines call the same FMUs with the same
  values in the same order.
- In libcosim the deployment from 100 m to 20 km ends within 4 deg of the
  vertical with a payout speed below 0.1 m/s, as the plain Gauss-Seidel loop
  does (test_controller.py); the difference between the two schemes' end
  states is recorded.
"""

import math
import sys
from pathlib import Path

import numpy as np
import pytest

import helpers

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
sys.path.insert(0, str(EXAMPLES))

import coupled_cosim as cc  # noqa: E402

OUTPUTS = {"tether": cc.TETHER_OUT, "controller": cc.CONTROLLER_OUT}


@pytest.fixture(scope="module")
def ssp(tmp_path_factory):
    helpers.require_fmu()
    if not (cc.FMU_DIR / "ReelController.fmu").is_file():
        raise AssertionError("ReelController.fmu is missing: build it with ./fmu-build.sh")
    return cc.write_ssp(tmp_path_factory.mktemp("ssp") / "deployment.ssp", 2 * cc.PERIOD)


def test_the_ssp_file_describes_the_coupled_system(ssp):
    from pyssp_standard import SSP

    with SSP(str(ssp), mode="r") as archive:
        assert sorted(archive.resources) == ["ReelController.fmu", "Tether.fmu"]
        with archive.system_structure as ssd:
            connections = [c.as_dict() for c in ssd.connections()]
            assert ssd.check_connections() == []
    assert len(connections) == 4
    assert {"source": "controller", "signal": "reel.tensionCommand", "target": "tether",
            "receiver": "reel.tensionCommand"} in connections


def test_libcosim_and_the_plain_loop_agree_bit_for_bit(ssp, record):
    stop = 0.5 * cc.PERIOD  # the deployment's fastest part: 100 m to 7 km
    stop = round(stop / cc.STEP) * cc.STEP
    t_cosim, cosim, wall_cosim = cc.run_libcosim(ssp, stop, OUTPUTS)
    t_loop, loop, wall_loop = cc.run_fmpy_jacobi(stop, OUTPUTS)
    assert t_cosim == t_loop
    for name, names in OUTPUTS.items():
        for n in names:
            assert cosim[name][n] == loop[name][n], (name, n)
    record("libcosim vs plain fmpy loop, same Jacobi scheme, 0.25 s steps",
           f"{len(t_cosim)} steps to {stop:.0f} s: identical ({wall_cosim:.1f} s and {wall_loop:.1f} s wall); "
           f"L = {cosim['tether']['length.unstretched'][-1]:.1f} m")


def test_libcosim_deploys_to_20_km_and_settles_on_the_vertical(ssp, record):
    stop = round(2 * cc.PERIOD / cc.STEP) * cc.STEP
    _, series, wall = cc.run_libcosim(ssp, stop, OUTPUTS)
    tether = series["tether"]
    length, speed = tether["length.unstretched"][-1], tether["reel.speed"][-1]
    pitch, roll = (math.degrees(tether[n][-1]) for n in ("libration.pitch", "libration.roll"))
    assert all(np.isfinite(v).all() for v in tether.values())
    record("libcosim deployment after 2 orbits (0.25 s steps)",
           f"L = {length:.1f} m, L' = {speed:.4f} m/s, pitch {pitch:.2f} deg, roll {roll:.3f} deg, {wall:.1f} s wall")
    assert abs(pitch) < 4.0 and abs(roll) < 4.0
    assert abs(speed) < 0.1
    assert abs(length - 20e3) < 1e-3 * 20e3
