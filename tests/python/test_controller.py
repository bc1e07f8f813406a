"""ReelController.fmu (crates/reel-controller): the same static checks as
Tether.fmu (validators, symbols, dependencies, checked-in model
description, documentation), its program against scipy, and the coupled
deployment of test_reel_tension.py with the law inside the controller FMU
(examples/coupled_deployment.py)."""

import math
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest

import helpers
import test_reel_tension as rt

CONTROLLER = helpers.REPO / "target" / "fmu" / "ReelController.fmu"
CHECKED_IN = helpers.REPO / "crates" / "reel-controller" / "modelDescription" / "modelDescription.xml"
sys.path.insert(0, str(helpers.REPO / "examples"))
import coupled_deployment  # noqa: E402

from test_validation import FMI2_COMMON, FMI2_COSIM  # noqa: E402


@pytest.fixture(scope="module")
def unit():
    assert CONTROLLER.is_file(), f"{CONTROLLER} missing: build it with ./fmu-build.sh"
    u = coupled_deployment.Unit(CONTROLLER, "controller")
    yield u
    u.fmu.freeInstance()


def so_path(tmp_path):
    with zipfile.ZipFile(CONTROLLER) as zf:
        zf.extract("binaries/linux64/ReelController.so", tmp_path)
    return tmp_path / "binaries" / "linux64" / "ReelController.so"


def test_fmpy_validate_fmu():
    from fmpy.validation import validate_fmu

    problems = validate_fmu(str(CONTROLLER))
    assert problems == [], "\n".join(problems)


def test_fmutool_check():
    exe = Path(sys.executable).parent / "fmutool"
    p = subprocess.run([str(exe), "-input", str(CONTROLLER), "-check"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr


def test_exported_symbols_and_dependencies(tmp_path):
    so = so_path(tmp_path)
    p = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True)
    exported = {line.split()[-1] for line in p.stdout.splitlines() if line.strip()}
    assert not [f for f in FMI2_COMMON + FMI2_COSIM if f not in exported]
    p = subprocess.run(["readelf", "-d", str(so)], capture_output=True, text=True, check=True)
    needed = [line.split("[")[1].rstrip("]") for line in p.stdout.splitlines() if "(NEEDED)" in line]
    # libpthread and libdl: the glibc 2.17 baseline build (docs/platforms.md).
    allowed = ("libc", "libm", "libpthread", "libdl", "libgcc_s")
    bad = [n for n in needed if not (n.split(".so")[0] in allowed or n.startswith("ld-linux"))]
    assert not bad, needed


def test_checked_in_model_description_and_documentation():
    with zipfile.ZipFile(CONTROLLER) as zf:
        assert zf.read("modelDescription.xml") == CHECKED_IN.read_bytes()
        names = zf.namelist()
        assert "documentation/index.html" in names and "binaries/linux64/ReelController.so" in names, names
    from fmpy import read_model_description

    md = read_model_description(str(CONTROLLER))
    assert md.coSimulation.modelIdentifier == "ReelController"
    tether = read_model_description(str(helpers.require_fmu()))
    assert md.guid != tether.guid


def test_wrong_guid_gives_no_instance():
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    d = extract(str(CONTROLLER))
    fmu = FMU2Slave(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=d,
                    modelIdentifier="ReelController", instanceName="x")
    with pytest.raises(Exception):
        fmu.instantiate()


def program_outputs(u, times, extra=None):
    """Program length and speed after each time of `times` (s)."""
    u.fmu.reset()
    u.start(**(extra or {}))
    rows, t = [], 0.0
    for t_next in times:
        u.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
        t = t_next
        rows.append(u.get("program.length", "program.speed", "program.pitch"))
    return np.array(rows)


def test_program_matches_scipy(unit, record):
    """The program integrated in the FMU (RK4, 1 s) against
    test_reel_tension.nominal_program (scipy DOP853, rtol 1e-10) over two
    orbits, read at irregular communication points."""
    stop = 2 * helpers.orbit_period(helpers.RADIUS + helpers.ALTITUDE)
    times = np.concatenate([[0.5, 1.0, 7.25], np.arange(60.0, stop, 333.3), [stop]])
    got = program_outputs(unit, times)
    ref = rt.nominal_program(100.0, 2.0, 20e3, stop)(times)
    err_l = np.abs(got[:, 0] - ref[0]).max()
    err_v = np.abs(got[:, 1] - ref[1]).max()
    err_th = np.abs(got[:, 2] - ref[2]).max()
    record("program vs scipy, 2 orbits", f"max |dL_p| {err_l:.2e} m, |dL_p'| {err_v:.2e} m/s, |dpitch| {err_th:.2e} rad")
    assert err_l < 1e-3 and err_v < 1e-5 and err_th < 1e-6


def test_command_is_the_python_law(unit):
    """For measurements off the program the command is test_reel_tension's
    rupp_command, and rate mode gives L_p' - rate.gain (L - L_p)."""
    unit.fmu.reset()
    unit.start()
    unit.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=600.0)
    program = rt.nominal_program(100.0, 2.0, 20e3, 601.0)
    for length, speed in [(1500.0, 3.0), (1600.0, 2.0), (100.0, 0.0)]:
        unit.set(length__unstretched=length, reel__speed=speed)
        cmd, = unit.get("reel.tensionCommand")
        want = rt.rupp_command(600.0, length, speed, program, 20e3)
        assert abs(cmd - want) <= 1e-6 * abs(want) + 1e-6, (length, speed, cmd, want)
    unit.fmu.reset()
    unit.start(controller__mode=2)
    unit.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=600.0)
    unit.set(length__unstretched=1500.0)
    rate, lp, vp, tension = unit.get("reel.rate", "program.length", "program.speed", "reel.tensionCommand")
    assert tension == 0.0 and abs(rate - (vp - 0.01 * (1500.0 - lp))) < 1e-12


def test_retrieval_follows_the_law_to_the_final_length(unit):
    """With program.retrieve the target becomes program.finalLength at
    program.retrieveTime: the phase switches and the program reels in."""
    times = [1000.0, 1500.0, 2000.0]
    got = program_outputs(unit, times, {"program__retrieve": 1, "program__retrieveTime": 1500.0,
                                        "program__finalLength": 500.0})
    phase = unit.fmu.getInteger([unit.vars["program.phase"].valueReference])[0]
    assert phase == 2
    assert got[2, 1] < 0.0 and got[2, 0] < got[1, 0]


def test_state_round_trip_continues_bit_for_bit(unit):
    unit.fmu.reset()
    unit.start()
    unit.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=100.0)
    blob = unit.fmu.serializeFMUstate(unit.fmu.getFMUstate())
    unit.fmu.doStep(currentCommunicationPoint=100.0, communicationStepSize=50.0)
    a = unit.get("program.length", "program.speed")
    state = unit.fmu.deSerializeFMUstate(blob)
    unit.fmu.setFMUstate(state)
    unit.fmu.doStep(currentCommunicationPoint=100.0, communicationStepSize=50.0)
    assert unit.get("program.length", "program.speed") == a


def test_coupled_deployment_to_20_km(record):
    """Tether.fmu and ReelController.fmu in one plain fmpy loop, exchanging
    every 1 s, deploy 100 m -> 20 km in two orbits as
    test_rupp_law_deploys_to_20_km_and_settles_on_the_vertical does with the
    law in Python: the same end conditions, and at every communication point
    the controller's command is the Python rupp_command for the same
    measurements within 1e-3 N + 1e-6 of the command (the programs differ by
    RK4 at 1 s against DOP853 at rtol 1e-10)."""
    stop = 2 * helpers.orbit_period(helpers.RADIUS + helpers.ALTITUDE)
    t0 = time.perf_counter()
    rows = coupled_deployment.deploy(stop=stop)
    seconds = time.perf_counter() - t0
    t, length, speed, _, cmd, lp, vp, pitch, roll = rows.T
    program = rt.nominal_program(100.0, 2.0, 20e3, stop + 1)
    py = np.array([rt.rupp_command(tk, lk, vk, program, 20e3) for tk, lk, vk in zip(t[:-1], length[:-1], speed[:-1])])
    err = np.abs(cmd[:-1] - py)
    rel = err / np.maximum(np.abs(py), 1.0)
    record("coupled deployment after 2 orbits",
           f"L = {length[-1]:.1f} m, L' = {speed[-1]:.4f} m/s, pitch {math.degrees(pitch[-1]):.2f} deg, "
           f"roll {math.degrees(roll[-1]):.3f} deg, max |pitch| {np.degrees(np.abs(pitch)).max():.1f} deg, {seconds:.1f} s wall")
    record("controller command vs Python rupp_command", f"max |dT| {err.max():.2e} N, max rel {rel.max():.2e}, "
           f"max |L - L_p| {np.abs(length - lp).max():.2f} m")
    assert abs(math.degrees(pitch[-1])) < 4.0 and abs(math.degrees(roll[-1])) < 4.0
    assert abs(speed[-1]) < 0.1
    assert abs(length[-1] - 20e3) < 1e-3 * 20e3
    assert np.all(err <= 1e-3 + 1e-6 * np.abs(py)), err.max()
