"""The in-process FMU run the benchmarks time: fmpy's FMU2Slave on the
unpacked Tether.fmu, from fmi2Instantiate to the last fmi2DoStep, with a
fmi2GetReal of the named outputs after every communication step (no
interpreter start-up, imports or unpacking in the timed span)."""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "python"))
import helpers  # noqa: E402


def run(start_values: dict, stop: float, dt: float, outputs: list[str]):
    """One run: (wall time in s, outputs after every step as an array,
    internal solver steps)."""
    from fmpy.fmi2 import FMU2Slave

    md = helpers.model_description()
    variables = helpers.variables()
    vrs = [variables[n].valueReference for n in outputs]
    t0 = time.perf_counter()
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=str(helpers.unzipdir()),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    for name, value in start_values.items():
        v = variables[name]
        if v.type == "Real":
            fmu.setReal([v.valueReference], [float(value)])
        elif v.type == "Boolean":
            fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            fmu.setInteger([v.valueReference], [int(value)])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    rows = []
    t = 0.0
    while t < stop - 1e-9:
        h = min(dt, stop - t)
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        rows.append(fmu.getReal(vrs))
    wall = time.perf_counter() - t0
    steps = fmu.getInteger([variables["solver.steps"].valueReference])[0]
    fmu.terminate()
    fmu.freeInstance()
    fmu.freeLibrary()
    return wall, np.array(rows), steps


def best_of(repeat: int, start_values: dict, stop: float, dt: float, outputs: list[str]):
    """The fastest of `repeat` runs (all give the same outputs)."""
    runs = [run(start_values, stop, dt, outputs) for _ in range(repeat)]
    return min(runs, key=lambda r: r[0])
