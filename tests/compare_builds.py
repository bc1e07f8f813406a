#!/usr/bin/env python3
"""Run two builds of Tether.fmu and ReelController.fmu through the same cases
and compare every output, bit for bit (issue 11, "What must not change").

    .venv/bin/python tests/compare_builds.py [BEFORE_DIR [AFTER_DIR]]
        BEFORE_DIR  default /work/before-build
        AFTER_DIR   default target/fmu (of this checkout)
    options: --cases default,seed002 (a subset; --list shows them)
             --tol 1e-13            (largest accepted relative difference)
             --pointwise            (gate on |a-b|/max(|a|,|b|) per sample
                                     instead of relative to the variable's
                                     largest magnitude in the case)
             --serial               (run the two builds one after the other
                                     instead of in two concurrent processes)
             --details N            (per-variable lines shown per case, 20)
             --json FILE            (write the full comparison as JSON)

Each directory holds Tether.fmu and ReelController.fmu. Both builds run in
their own Python process (fmpy's FMU2Slave, one FMU file each, nothing
shared), and each records EVERY variable of causality "output" (matched by
name between the builds) after initialization and after every
communication step. The call sequence is the one of the tests and benches
the case comes from: setupExperiment, start values, enter/exit
initialization, then per step the scheduled inputs and fmi2DoStep.

What is checked:

- the model descriptions: every variable of BEFORE exists in AFTER with the
  same valueReference, type and causality (variables only in AFTER are
  listed, not an error; variability, start and unit differences are listed
  as notes);
- every case: the same number of communication points, and for every
  shared output the float64 bit patterns (NaN equals NaN) or the integer
  values. A case is "bit-identical", "within TOL" (no output differs by more
  than TOL relative; the offending variables are listed) or "DIFFERS";
- FMU states (cases state-*), within each build: the state taken mid-run,
  serialized, deserialized and set, here after a detour and also in a fresh
  instance, continues bit-identically to the uninterrupted run. States are
  not exchanged between the builds: the layout version changes on purpose.

Relative difference of a variable: max over samples of |a - b| divided by
the largest |value| of that variable in the case (both builds), so that a
variable crossing zero is not flagged for round-off at the crossing;
--pointwise divides by max(|a|, |b|) of each sample instead. Both numbers
are printed for every variable that is not bit-identical.

Exit status: 0 if every case is bit-identical or within TOL and the model
descriptions agree, 1 otherwise, 2 on a usage error.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import pickle
import shutil
import subprocess
import sys
import tempfile
import time
import traceback
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

REPO = Path(__file__).resolve().parents[1]
try:
    import fmpy  # noqa: F401
    import numpy as np
except ImportError:  # run by a Python without the project's packages: use the venv
    _venv = REPO / ".venv" / "bin" / "python"
    if _venv.exists() and sys.executable != str(_venv):
        os.execv(str(_venv), [str(_venv), *sys.argv])
    raise
DEFAULT_BEFORE = Path("/work/before-build")
DEFAULT_AFTER = REPO / "target" / "fmu"
FMUS = ("Tether", "ReelController")

# ---------------------------------------------------------------------------
# Case definitions
# ---------------------------------------------------------------------------
# The seed-002 case, copied literally so that the comparison does not move
# when the tests are edited; check_case_sources() warns if the originals
# (tests/python/test_seed002.py, benches/lumped_mass_eci.py) drift from it.
SEED002_COMMON = {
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
SEED002_KEVLAR = {"tether.linearDensity": 1000.0 / 10e3, "tether.EA": 10e3 * 10e3, "tether.damping": 20.0 * 10e3}
# benches/seed002_baseline.py: lm.Case.seed002("kevlar").fmu_start_values()
# (the same order of setting as there; it adds an inclination the test leaves at its default)
SEED002_BENCH = {"planet.J2": 0.0, "planet.mu": 3.98e14, "planet.radius": 6.371e6, "orbit.altitude": 450e3,
                 "orbit.inclination": 0.497419, "tether.length": 200e3, "tether.segments": 20, "endA.mass": 10000.0,
                 "endB.mass": 10000.0, "init.equilibriumStretch": False, **SEED002_KEVLAR}

# tests/python/test_break.py
BREAK_BASE = {"planet.J2": 0.0, "tether.breakingTension": 100.0, "solver.relTol": 1e-9}

# Gravity-gradient tension of the default dumbbell (tests/python/test_reel_tension.py).
_MU, _R, _H, _MA, _MB, _L = 3.986004418e14, 6378137.0, 300e3, 1e5, 500.0, 20e3
T_GG = 3.0 * (_MA * _MB / (_MA + _MB)) * (_MU / (_R + _H) ** 3) * _L

# tests/python/test_rigid_bodies.py, energy case
RIGID = {"tether.damping": 0.0, "planet.J2": 0.0, "solver.relTol": 1e-9,
         "endA.rigid": True, "endA.inertia.xx": 2e6, "endA.inertia.yy": 3e6, "endA.inertia.zz": 4e6,
         "endA.inertia.xy": 1e5, "endA.attachment.x": 10.0, "endA.attachment.y": 1.0,
         "endA.initialRate.x": 1e-3,
         "endB.rigid": True, "endB.inertia.xx": 100.0, "endB.inertia.yy": 125.0, "endB.inertia.zz": 150.0,
         "endB.inertia.yz": 5.0, "endB.attachment.x": -0.75, "endB.attachment.z": 0.1,
         "endB.initialRate.y": 0.02, "init.pitch": 0.1}

# tests/python/test_fmi_behaviour.py, state round trip with rigid ends and a tension reel
RIGID_TENSION_REEL = {"solver.method": 2, "reel.mode": 2, "endA.rigid": True, "endA.attachment.x": 10.0,
                      "endB.rigid": True, "endB.attachment.x": -0.75, "endB.initialRate.y": 0.05,
                      "reel.tensionCommand": 35.0, "endB.torque.z": 0.01}

# tests/python/test_physics.py, case 11
HANGING = {"gravity.model": 2, "endA.fixed": True, "init.deployUp": False, "init.equilibriumStretch": True,
           "tether.length": 1000.0, "tether.EA": 6e5, "tether.linearDensity": 0.05, "endB.mass": 50.0,
           "tether.segments": 50}


@dataclass
class Case:
    name: str
    what: str
    fmu: str = "Tether"  # "Tether", "ReelController" or "coupled"
    start: dict = field(default_factory=dict)
    stop: float | None = None  # None: the FMU's default experiment
    step: float | None = None
    # inputs(t, outputs_so_far) -> {name: value}, set before each doStep(t)
    inputs: Callable[[float], dict] | None = None
    set_stop_time: bool = True  # fmpy.simulate_fmu passes stopTime; the benches' loops do not
    state_at: float | None = None  # FMU-state round trip at this communication point
    detour: Callable[[float], dict] | None = None  # inputs during the detour before the restore


def _reel_rate(t):
    # deployment, then retrieval, then hold: node insertion and removal
    return {"reel.rate": 1.0 if t < 2000.0 else (-0.5 if t < 3000.0 else 0.0)}


def _tension_command(t):
    return {"reel.tensionCommand": (0.7 if t < 300.0 else 1.3) * T_GG}


def _torques(t):
    return {"endA.torque.x": 5.0 if 100.0 <= t < 200.0 else 0.0,
            "endB.torque.z": 0.01 if t >= 50.0 else 0.0,
            "endB.torque.y": -0.002 if 300.0 <= t < 320.0 else 0.0}


def _thrust_pulse(t):
    return {"endB.thrust.radial": 2000.0 if 100.0 <= t < 102.0 else 0.0}


def _controller_drive(t):
    # a deterministic, smooth set of "measurements" around the program
    return {"length.unstretched": 100.0 + 2.0 * t + 50.0 * math.sin(t / 300.0),
            "reel.speed": 2.0 + 0.1 * math.cos(t / 300.0),
            "tension.A": 5.0 + 0.5 * math.sin(t / 50.0)}


def _state_detour_rigid(t):
    return {"reel.tensionCommand": 50.0, "endA.torque.x": 5.0}


def _rigid_tension_inputs(t):
    return {"reel.tensionCommand": 35.0 if t < 26.0 else 50.0, "endA.torque.x": 0.0 if t < 26.0 else 5.0}


CASES = [
    Case("default", "default experiment: one orbit, 10 s steps, all defaults"),
    Case("seed002", "seed-002 Kevlar as benches/seed002_baseline.py: relTol 1e-6, 5000 s, 1 s steps",
         start=SEED002_BENCH, stop=5000.0, step=1.0, set_stop_time=False),
    Case("seed002-implicit-1e-9", "seed-002 Kevlar as tests/python/test_seed002.py, implicit, relTol 1e-9",
         start={**SEED002_COMMON, **SEED002_KEVLAR, "solver.relTol": 1e-9, "solver.method": 1}, stop=5000.0, step=1.0),
    Case("seed002-explicit-1e-9", "seed-002 Kevlar as tests/python/test_seed002.py, explicit, relTol 1e-9",
         start={**SEED002_COMMON, **SEED002_KEVLAR, "solver.relTol": 1e-9, "solver.method": 2}, stop=5000.0, step=1.0),
    Case("reel-rate", "reel.rate input: 1 km paid out to 3 km, retrieved to 2.5 km, held (nodes inserted and removed)",
         start={"planet.J2": 0.0, "tether.length": 1000.0, "tether.segments": 5, "reel.rate": 1.0},
         stop=3500.0, step=10.0, inputs=_reel_rate),
    Case("reel-tension", "reel.mode = tension, reel.tensionCommand 0.7 then 1.3 of the gravity-gradient tension",
         start={"reel.mode": 2, "reel.inertia": 10.0, "reel.tensionCommand": 0.7 * T_GG},
         stop=600.0, step=5.0, inputs=_tension_command),
    Case("rigid-ends", "endA.rigid and endB.rigid (test_rigid_bodies energy case) with torque pulses on both",
         start=RIGID, stop=600.0, step=5.0, inputs=_torques),
    Case("break", "tether.breakingTension 100 N, 2 kN radial thrust pulse on B at 100-102 s (test_break.py)",
         start=BREAK_BASE, stop=300.0, step=0.5, inputs=_thrust_pulse),
    Case("explicit", "default experiment with solver.method = explicit",
         start={"solver.method": 2}),
    Case("uniform-gravity", "hanging line in uniform gravity from a fixed A (test_physics.py case 11)",
         start=HANGING, stop=20.0, step=0.5),
    Case("uniform-gravity-release", "the hanging line released unstretched, low-tension law (tether.kappa 20)",
         start={**HANGING, "init.equilibriumStretch": False, "tether.kappa": 20.0}, stop=60.0, step=0.5),
    Case("environment", "J2, drag (atmosphere on), electrodynamic current, eccentric inclined orbit, pitch/roll start",
         start={"atmosphere.model": 2, "endA.dragArea": 10.0, "endB.dragArea": 2.0, "magnetic.tilt": 0.2,
                "orbit.eccentricity": 0.01, "orbit.inclination": 0.9, "orbit.raan": 0.3, "orbit.argPerigee": 0.5,
                "init.pitch": 0.1, "init.roll": 0.05, "tether.current": 1.0},
         stop=5431.2, step=10.0, inputs=lambda t: {"tether.current": 1.0 if t < 2500.0 else -0.5}),
    Case("controller-default", "ReelController.fmu default experiment (10862 s, 1 s steps, inputs at their start values)",
         fmu="ReelController"),
    Case("controller-rate-driven", "ReelController.fmu, controller.mode = rate, inputs driven every step",
         fmu="ReelController", start={"controller.mode": 2}, stop=4000.0, step=1.0, inputs=_controller_drive),
    Case("coupled", "Tether (reel.mode = tension) + ReelController every 1 s, as examples/coupled_deployment.py, 2000 s",
         fmu="coupled", stop=2000.0, step=1.0),
    Case("state-default", "FMU state at 2710 s of the default experiment: serialize, detour, restore; and in a fresh instance",
         state_at=2710.0, detour=lambda t: {"reel.rate": 1.0}),
    Case("state-rigid-tension", "FMU state at 20 s with rigid ends and a tension reel, explicit (test_fmi_behaviour.py)",
         start=RIGID_TENSION_REEL, stop=60.0, step=2.0, inputs=_rigid_tension_inputs, state_at=20.0,
         detour=_state_detour_rigid),
]
CASE_BY_NAME = {c.name: c for c in CASES}


def check_case_sources() -> list[str]:
    """Warnings when the tests/benches this script copies from no longer match."""
    notes = []
    try:
        sys.path.insert(0, str(REPO / "tests" / "python"))
        import test_seed002  # noqa: PLC0415

        if test_seed002.COMMON != SEED002_COMMON or test_seed002.MATERIALS["kevlar"] != SEED002_KEVLAR:
            notes.append("tests/python/test_seed002.py no longer matches the seed-002 case here")
    except Exception as exc:  # noqa: BLE001
        notes.append(f"could not import tests/python/test_seed002.py to check the seed-002 case: {exc}")
    try:
        sys.path.insert(0, str(REPO / "benches"))
        import lumped_mass_eci as lm  # noqa: PLC0415

        if list(lm.Case.seed002("kevlar").fmu_start_values().items()) != list(SEED002_BENCH.items()):
            notes.append("benches/lumped_mass_eci.py seed002 start values no longer match the seed-002 case here")
    except Exception as exc:  # noqa: BLE001
        notes.append(f"could not import benches/lumped_mass_eci.py to check the seed-002 case: {exc}")
    return notes


# ---------------------------------------------------------------------------
# Worker: one build, all cases
# ---------------------------------------------------------------------------


def read_variables(md_xml: bytes) -> dict:
    """name -> {vr, type, causality, variability, initial, start, unit, declaredType}"""
    root = ET.fromstring(md_xml)
    out = {}
    for sv in root.iter("ScalarVariable"):
        typ = next(iter(sv))  # Real / Integer / Boolean / String / Enumeration
        out[sv.get("name")] = {
            "vr": int(sv.get("valueReference")),
            "type": typ.tag,
            "causality": sv.get("causality", "local"),
            "variability": sv.get("variability", "continuous"),
            "initial": sv.get("initial"),
            "start": typ.get("start"),
            "unit": typ.get("unit"),
            "declaredType": typ.get("declaredType"),
        }
    exp = root.find("DefaultExperiment")
    default = {k: float(v) for k, v in (exp.attrib.items() if exp is not None else [])}
    return {"variables": out, "default_experiment": default, "guid": root.get("guid")}


class Unit:
    """One unpacked FMU and one FMU2Slave instance, with name-based access and
    a getter of all its outputs."""

    def __init__(self, path: Path, workdir: Path, name: str):
        from fmpy.fmi2 import FMU2Slave

        self.dir = Path(tempfile.mkdtemp(prefix=f"{name}-", dir=workdir))
        with zipfile.ZipFile(path) as zf:
            zf.extractall(self.dir)
        info = read_variables((self.dir / "modelDescription.xml").read_bytes())
        self.info = info
        self.vars = info["variables"]
        root = ET.fromstring((self.dir / "modelDescription.xml").read_bytes())
        self.guid = root.get("guid")
        self.model_identifier = root.find("CoSimulation").get("modelIdentifier")
        self._cls = FMU2Slave
        self.outputs = [n for n, v in self.vars.items() if v["causality"] == "output"]
        self.groups = {}
        for n in self.outputs:
            t = self.vars[n]["type"]
            key = "Real" if t == "Real" else ("Boolean" if t == "Boolean" else ("String" if t == "String" else "Integer"))
            self.groups.setdefault(key, []).append(n)
        self.fmu = None

    def new_instance(self, name="compare"):
        fmu = self._cls(guid=self.guid, unzipDirectory=str(self.dir), modelIdentifier=self.model_identifier,
                        instanceName=name)
        fmu.instantiate(loggingOn=False)
        return fmu

    def set(self, fmu, values: dict):
        for name, value in values.items():
            v = self.vars[name]
            vr = [v["vr"]]
            if v["type"] == "Real":
                fmu.setReal(vr, [float(value)])
            elif v["type"] in ("Integer", "Enumeration"):
                fmu.setInteger(vr, [int(value)])
            elif v["type"] == "Boolean":
                fmu.setBoolean(vr, [bool(value)])
            else:
                fmu.setString(vr, [str(value)])

    def get_real(self, fmu, names):
        return fmu.getReal([self.vars[n]["vr"] for n in names])

    def sample(self, fmu) -> dict:
        """All outputs now: group -> list of values, in self.groups order."""
        row = {}
        for key, names in self.groups.items():
            vrs = [self.vars[n]["vr"] for n in names]
            if key == "Real":
                row[key] = list(fmu.getReal(vrs))
            elif key == "Integer":
                row[key] = list(fmu.getInteger(vrs))
            elif key == "Boolean":
                row[key] = [bool(x) for x in fmu.getBoolean(vrs)]
            else:
                row[key] = [x.decode() if isinstance(x, bytes) else x for x in fmu.getString(vrs)]
        return row

    def columns(self, rows: list[dict], prefix="") -> dict:
        """Rows of sample() -> {name: np.array}"""
        out = {}
        for key, names in self.groups.items():
            dtype = {"Real": np.float64, "Integer": np.int64, "Boolean": np.int8}.get(key, object)
            data = np.array([r[key] for r in rows], dtype=dtype).reshape(len(rows), len(names))
            for j, n in enumerate(names):
                out[prefix + n] = data[:, j]
        return out


def _grid(case: Case, unit: Unit):
    de = unit.info["default_experiment"]
    stop = case.stop if case.stop is not None else de["stopTime"]
    step = case.step if case.step is not None else de["stepSize"]
    return stop, step


def _start(unit: Unit, fmu, case: Case, stop: float):
    fmu.setupExperiment(startTime=0.0, stopTime=stop if case.set_stop_time else None)
    values = dict(case.start)
    if case.inputs is not None:
        values.update(case.inputs(0.0))
    unit.set(fmu, values)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()


def _steps(stop: float, step: float):
    """Communication points (t, h) from 0 to stop; the last step ends at stop
    (as fmpy.simulate_fmu and benches/fmu_loop.py do)."""
    t, k = 0.0, 0
    while True:
        t_next = (k + 1) * step
        if t_next > stop or math.isclose(t_next, stop, rel_tol=1e-12, abs_tol=1e-9):
            t_next = stop
        yield t, t_next - t
        if t_next >= stop:
            return
        t, k = t_next, k + 1


def run_single(unit: Unit, case: Case):
    stop, step = _grid(case, unit)
    fmu = unit.new_instance(case.name)
    _start(unit, fmu, case, stop)
    times, rows = [0.0], [unit.sample(fmu)]
    for t, h in _steps(stop, step):
        if case.inputs is not None:
            unit.set(fmu, case.inputs(t))
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        times.append(t + h)
        rows.append(unit.sample(fmu))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(times), unit.columns(rows)


def run_state(unit: Unit, case: Case, reference_times, reference):
    """The FMU-state round trip; returns a dict of findings (within this build)."""
    stop, step = _grid(case, unit)
    steps = list(_steps(stop, step))
    k_mid = next(i for i, (t, _) in enumerate(steps) if math.isclose(t, case.state_at) or t > case.state_at)
    t_mid = steps[k_mid][0]
    i_ref = int(np.searchsorted(reference_times, t_mid))
    findings = {"state_at": t_mid}

    def continue_from(fmu, k0, inputs):
        rows = [unit.sample(fmu)]
        for t, h in steps[k0:]:
            if inputs is not None:
                unit.set(fmu, inputs(t))
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            rows.append(unit.sample(fmu))
        return unit.columns(rows)

    def compare(cols):
        worst = []
        for n, ref in reference.items():
            got, want = cols[n], ref[i_ref:]
            if got.dtype == np.float64:
                same = (got.view(np.uint64) == want.view(np.uint64)) | (np.isnan(got) & np.isnan(want))
            else:
                same = got == want
            if not same.all():
                worst.append(f"{n} (first at sample {int(np.argmin(same))} after the restore)")
        return worst

    fmu = unit.new_instance(case.name + "-state")
    _start(unit, fmu, case, stop)
    for t, h in steps[:k_mid]:
        if case.inputs is not None:
            unit.set(fmu, case.inputs(t))
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    state = fmu.getFMUstate()
    blob = fmu.serializeFMUstate(state)
    fmu.freeFMUstate(state)
    findings["serialized_bytes"] = len(blob)
    # a detour: other inputs for a few steps, so that the restore must undo something
    for t, h in steps[k_mid:k_mid + 5]:
        unit.set(fmu, (case.detour or case.inputs or (lambda _t: {}))(t))
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    restored = fmu.deSerializeFMUstate(blob)
    fmu.setFMUstate(restored)
    fmu.freeFMUstate(restored)
    findings["restored_here_differs"] = compare(continue_from(fmu, k_mid, case.inputs))
    fmu.terminate()
    fmu.freeInstance()
    # a fresh instance, never initialized: the state carries everything
    fresh = unit.new_instance(case.name + "-fresh")
    restored = fresh.deSerializeFMUstate(blob)
    fresh.setFMUstate(restored)
    fresh.freeFMUstate(restored)
    findings["restored_fresh_differs"] = compare(continue_from(fresh, k_mid, case.inputs))
    fresh.terminate()
    fresh.freeInstance()
    findings["ok"] = not findings["restored_here_differs"] and not findings["restored_fresh_differs"]
    return findings


def run_coupled(tether: Unit, controller: Unit, case: Case):
    """examples/coupled_deployment.py's loop, recording every output of both."""
    stop, step = case.stop, case.step
    ft, fc = tether.new_instance("tether"), controller.new_instance("controller")
    ft.setupExperiment(startTime=0.0)
    tether.set(ft, {"reel.mode": 2, "tether.length": 100.0, "tether.segments": 5, "reel.rate": 2.0})
    ft.enterInitializationMode()
    ft.exitInitializationMode()
    fc.setupExperiment(startTime=0.0)
    fc.enterInitializationMode()
    fc.exitInitializationMode()
    times, rows_t, rows_c = [], [], []
    for t, h in _steps(stop, step):
        length, speed, tension = tether.get_real(ft, ["length.unstretched", "reel.speed", "tension.A"])
        controller.set(fc, {"length.unstretched": length, "reel.speed": speed, "tension.A": tension})
        (command,) = controller.get_real(fc, ["reel.tensionCommand"])
        tether.set(ft, {"reel.tensionCommand": command})
        times.append(t)
        rows_t.append(tether.sample(ft))
        rows_c.append(controller.sample(fc))
        ft.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        fc.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    times.append(stop)
    rows_t.append(tether.sample(ft))
    rows_c.append(controller.sample(fc))
    for f in (ft, fc):
        f.terminate()
        f.freeInstance()
    return np.array(times), {**tether.columns(rows_t, "Tether:"), **controller.columns(rows_c, "ReelController:")}


def worker(build_dir: Path, case_names: list[str], out: Path) -> None:
    workdir = Path(tempfile.mkdtemp(prefix="compare-builds-"))
    try:
        units = {name: Unit(build_dir / f"{name}.fmu", workdir, name) for name in FMUS}
        result = {"build": str(build_dir), "model": {n: u.info for n, u in units.items()}, "cases": {}}
        for name in case_names:
            case = CASE_BY_NAME[name]
            t0 = time.perf_counter()
            entry = {}
            try:
                if case.fmu == "coupled":
                    times, cols = run_coupled(units["Tether"], units["ReelController"], case)
                else:
                    times, cols = run_single(units[case.fmu], case)
                entry.update(times=times, columns=cols)
                if case.state_at is not None:
                    entry["state"] = run_state(units[case.fmu], case, times, cols)
            except Exception as exc:  # noqa: BLE001
                entry["error"] = f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=3)}"
            entry["wall"] = time.perf_counter() - t0
            result["cases"][name] = entry
        with open(out, "wb") as f:
            pickle.dump(result, f, protocol=pickle.HIGHEST_PROTOCOL)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)


# ---------------------------------------------------------------------------
# Comparison
# ---------------------------------------------------------------------------


def compare_models(before: dict, after: dict) -> tuple[list[str], list[str]]:
    """(errors, notes) about the variable tables of both builds."""
    errors, notes = [], []
    for fmu in FMUS:
        vb, va = before[fmu]["variables"], after[fmu]["variables"]
        only_b = [n for n in vb if n not in va]
        only_a = [n for n in va if n not in vb]
        if only_b:
            errors.append(f"{fmu}: {len(only_b)} variable(s) of BEFORE missing in AFTER: {', '.join(only_b)}")
        if only_a:
            notes.append(f"{fmu}: {len(only_a)} variable(s) only in AFTER: {', '.join(only_a)}")
        for n in vb:
            if n not in va:
                continue
            for key in ("vr", "type", "causality"):
                if vb[n][key] != va[n][key]:
                    errors.append(f"{fmu}: {n}: {key} {vb[n][key]!r} (BEFORE) != {va[n][key]!r} (AFTER)")
            for key in ("variability", "initial", "start", "unit", "declaredType"):
                if vb[n][key] != va[n][key]:
                    notes.append(f"{fmu}: {n}: {key} {vb[n][key]!r} (BEFORE) != {va[n][key]!r} (AFTER)")
        vrs = {}
        for n, v in va.items():
            vrs.setdefault((v["type"] if v["type"] != "Enumeration" else "Integer", v["vr"]), []).append(n)
        for (typ, vr), names in vrs.items():
            if len(names) > 1:
                notes.append(f"{fmu} AFTER: {typ} valueReference {vr} is shared by {', '.join(names)} (aliases?)")
        if before[fmu]["default_experiment"] != after[fmu]["default_experiment"]:
            errors.append(f"{fmu}: DefaultExperiment {before[fmu]['default_experiment']} (BEFORE) != "
                          f"{after[fmu]['default_experiment']} (AFTER)")
    return errors, notes


def compare_columns(a: np.ndarray, b: np.ndarray) -> dict:
    """Bit comparison of one variable's samples; relative differences."""
    if a.dtype == np.float64 and b.dtype == np.float64:
        same = (a.view(np.uint64) == b.view(np.uint64)) | (np.isnan(a) & np.isnan(b))
    else:
        same = a == b
    n_diff = int((~same).sum())
    res = {"identical": n_diff == 0, "n_diff": n_diff, "rel_scale": 0.0, "rel_point": 0.0, "abs": 0.0,
           "first": None, "at_worst": None}
    if n_diff == 0:
        return res
    af, bf = a.astype(np.float64), b.astype(np.float64)
    with np.errstate(invalid="ignore", over="ignore"):
        d = np.abs(af - bf)
        d[same] = 0.0
        d[np.isnan(d)] = np.inf  # NaN against a number, or inf - inf
        finite = np.concatenate([af[np.isfinite(af)], bf[np.isfinite(bf)]])
        scale = float(np.max(np.abs(finite))) if finite.size else 0.0
        denom = np.maximum(np.abs(af), np.abs(bf))
        point = np.where(d == 0.0, 0.0, d / np.where(denom > 0, denom, np.nan))
        point[np.isnan(point)] = np.inf
    i = int(np.argmax(d))
    res.update(
        abs=float(d[i]),
        rel_scale=float(d[i] / scale) if scale > 0 and math.isfinite(d[i]) else (math.inf if d[i] > 0 else 0.0),
        rel_point=float(np.max(point)),
        first=int(np.argmax(~same)),
        at_worst=i,
    )
    return res


def compare_case(name: str, eb: dict, ea: dict, tol: float, pointwise: bool) -> dict:
    row = {"case": name, "errors": [], "vars": 0, "samples": 0, "identical": False, "status": "ERROR",
           "max_rel": 0.0, "max_var": "", "details": []}
    for label, e in (("BEFORE", eb), ("AFTER", ea)):
        if "error" in e:
            row["errors"].append(f"{label} failed: {e['error'].strip()}")
        elif e.get("state") and not e["state"]["ok"]:
            s = e["state"]
            row["errors"].append(f"{label}: FMU state round trip not bit-identical: restored here "
                                 f"{s['restored_here_differs'][:3]}, in a fresh instance {s['restored_fresh_differs'][:3]}")
    if any("failed" in x for x in row["errors"]):
        return row
    tb, ta = eb["times"], ea["times"]
    row["samples"] = len(tb)
    if len(tb) != len(ta) or not np.array_equal(tb, ta):
        row["errors"].append(f"communication points differ: {len(tb)} (BEFORE) vs {len(ta)} (AFTER)")
        return row
    cb, ca = eb["columns"], ea["columns"]
    shared = [n for n in cb if n in ca]
    row["only_before"] = [n for n in cb if n not in ca]
    row["only_after"] = [n for n in ca if n not in cb]
    row["vars"] = len(shared)
    worst_key = "rel_point" if pointwise else "rel_scale"
    all_identical = True
    for n in shared:
        r = compare_columns(cb[n], ca[n])
        if r["identical"]:
            continue
        all_identical = False
        r["name"] = n
        r["t_first"] = float(tb[r["first"]])
        r["t_worst"] = float(tb[r["at_worst"]])
        row["details"].append(r)
        if r[worst_key] > row["max_rel"] or not row["max_var"]:
            row["max_rel"], row["max_var"] = r[worst_key], n
    row["details"].sort(key=lambda r: -r[worst_key])
    row["identical"] = all_identical
    if row["errors"]:
        row["status"] = "ERROR"
    elif all_identical:
        row["status"] = "bit-identical"
    elif row["max_rel"] <= tol:
        row["status"] = f"within {tol:g}"
    else:
        row["status"] = "DIFFERS"
    for label, e in (("BEFORE", eb), ("AFTER", ea)):
        if e.get("state"):
            row.setdefault("state", {})[label] = e["state"]
    return row


def fmt_rel(x: float) -> str:
    return "0" if x == 0 else f"{x:.2e}"


def print_report(rows, model_errors, model_notes, source_notes, walls, tol, pointwise, ndetails, before, after):
    print(f"BEFORE: {before}\nAFTER:  {after}")
    print(f"tolerance {tol:g} relative ({'per sample' if pointwise else 'to the variable’s largest |value| in the case'})\n")
    for n in source_notes:
        print(f"note: {n}")
    print("model descriptions:", "same valueReference, type and causality for every variable of BEFORE"
          if not model_errors else "DIFFER")
    for e in model_errors:
        print(f"  ERROR {e}")
    for n in model_notes:
        print(f"  note  {n}")
    print()
    print("| case | variables compared | samples | identical | result | max relative difference | at variable | wall BEFORE / AFTER [s] |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        wb, wa = walls[r["case"]]
        print(f"| {r['case']} | {r['vars']} | {r['samples']} | {'yes' if r['identical'] else 'no'} | {r['status']} | "
              f"{fmt_rel(r['max_rel']) if not r['identical'] and r['vars'] else ('0' if r['vars'] else '-')} | "
              f"{r['max_var'] or '-'} | {wb:.2f} / {wa:.2f} |")
    print()
    states = [r for r in rows if r.get("state")]
    if states:
        print("FMU states (within each build; restored after a detour, and in a fresh instance):")
        for r in states:
            for label in ("BEFORE", "AFTER"):
                s = r["state"].get(label)
                if s:
                    print(f"  {r['case']:<22} {label:<6} state at t = {s['state_at']:g} s, {s['serialized_bytes']} bytes: "
                          f"{'continues bit-identically' if s['ok'] else 'DIFFERS'}")
        print()
    for r in rows:
        for e in r["errors"]:
            print(f"{r['case']}: ERROR {e}")
        if r.get("only_before") or r.get("only_after"):
            print(f"{r['case']}: outputs only in BEFORE: {r.get('only_before') or '-'}; only in AFTER: {r.get('only_after') or '-'}")
        if r["details"]:
            print(f"{r['case']}: {len(r['details'])} of {r['vars']} outputs not bit-identical "
                  f"(rel. to scale / per sample / absolute / differing samples / first difference):")
            for d in r["details"][:ndetails]:
                print(f"    {d['name']:<28} {fmt_rel(d['rel_scale']):>9} {fmt_rel(d['rel_point']):>9} {d['abs']:>10.3e} "
                      f"{d['n_diff']:>6} of {r['samples']}  t = {d['t_first']:g} s (worst at {d['t_worst']:g} s)")
            if len(r["details"]) > ndetails:
                print(f"    ... {len(r['details']) - ndetails} more (--details N)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("before", nargs="?", type=Path, default=DEFAULT_BEFORE)
    ap.add_argument("after", nargs="?", type=Path, default=DEFAULT_AFTER)
    ap.add_argument("--cases", default=None, help="comma-separated subset of the cases")
    ap.add_argument("--list", action="store_true", help="list the cases and exit")
    ap.add_argument("--tol", type=float, default=1e-13)
    ap.add_argument("--pointwise", action="store_true")
    ap.add_argument("--serial", action="store_true")
    ap.add_argument("--details", type=int, default=20)
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--worker", nargs=2, metavar=("BUILD_DIR", "OUT"), help=argparse.SUPPRESS)
    args = ap.parse_args(argv)

    names = [c.name for c in CASES] if not args.cases else [s.strip() for s in args.cases.split(",") if s.strip()]
    unknown = [n for n in names if n not in CASE_BY_NAME]
    if unknown:
        print(f"unknown case(s): {', '.join(unknown)}; --list shows them", file=sys.stderr)
        return 2
    if args.worker:
        worker(Path(args.worker[0]), names, Path(args.worker[1]))
        return 0
    if args.list:
        for c in CASES:
            print(f"{c.name:<24} {c.fmu:<15} {c.what}")
        return 0
    for d in (args.before, args.after):
        missing = [f for f in FMUS if not (d / f"{f}.fmu").is_file()]
        if missing:
            print(f"{d}: missing {', '.join(m + '.fmu' for m in missing)}", file=sys.stderr)
            return 2

    t0 = time.perf_counter()
    tmp = Path(tempfile.mkdtemp(prefix="compare-builds-out-"))
    try:
        outs = [tmp / "before.pkl", tmp / "after.pkl"]
        cmds = [[sys.executable, str(Path(__file__).resolve()), "--cases", ",".join(names), "--worker", str(d.resolve()), str(o)]
                for d, o in zip((args.before, args.after), outs)]
        if args.serial:
            procs = [subprocess.run(c) for c in cmds]
            codes = [p.returncode for p in procs]
        else:
            running = [subprocess.Popen(c) for c in cmds]
            codes = [p.wait() for p in running]
        if any(codes):
            print(f"a worker failed (exit codes {codes})", file=sys.stderr)
            return 1
        before, after = (pickle.loads(o.read_bytes()) for o in outs)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    model_errors, model_notes = compare_models(before["model"], after["model"])
    rows = [compare_case(n, before["cases"][n], after["cases"][n], args.tol, args.pointwise) for n in names]
    walls = {n: (before["cases"][n]["wall"], after["cases"][n]["wall"]) for n in names}
    print_report(rows, model_errors, model_notes, check_case_sources(), walls, args.tol, args.pointwise, args.details,
                 args.before, args.after)

    bad = [r for r in rows if r["status"] in ("ERROR", "DIFFERS")]
    identical = sum(r["status"] == "bit-identical" for r in rows)
    within = len(rows) - identical - len(bad)
    print(f"\n{identical} case(s) bit-identical, {within} within {args.tol:g}, {len(bad)} failing"
          f"{' (' + ', '.join(r['case'] for r in bad) + ')' if bad else ''}; "
          f"model descriptions {'agree' if not model_errors else 'DIFFER'}; {time.perf_counter() - t0:.1f} s")
    if args.json:
        def clean(r):
            return {k: v for k, v in r.items()}
        args.json.write_text(json.dumps({"before": str(args.before), "after": str(args.after), "tol": args.tol,
                                         "pointwise": args.pointwise, "model_errors": model_errors,
                                         "model_notes": model_notes, "cases": [clean(r) for r in rows],
                                         "walls": walls}, indent=1, default=str) + "\n")
    return 1 if bad or model_errors else 0


if __name__ == "__main__":
    sys.exit(main())
