"""The coupled deployment (Tether.fmu + ReelController.fmu) as an SSP file,
run in OSP libcosim (PyPI libcosimpy), an independent C++ co-simulation
engine.

The SSP (System Structure and Parameterization 1.0) archive holds both FMUs,
their connections and the parameter values that make the scenario:

    Tether.length.unstretched -> ReelController.length.unstretched
    Tether.reel.speed         -> ReelController.reel.speed
    Tether.tension.A          -> ReelController.tension.A
    ReelController.reel.tensionCommand -> Tether.reel.tensionCommand

with Tether in tension mode, deploying from 100 m at 2 m/s (5 segments), and
the controller's default program: 100 m at 2 m/s to 20 km (Rupp-type law,
docs/physics.md section 8). libcosim loads the SSP as it is and steps both FMUs
with a fixed 0.25 s step (STEP below; its times are integer nanoseconds).

    .venv/bin/python examples/coupled_cosim.py            # writes target/results/deployment.ssp, runs two orbits
    .venv/bin/python examples/coupled_cosim.py --orbits 0.2

prints the end state and writes target/results/coupled_cosim.csv.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "examples"))
FMU_DIR = REPO / "target" / "fmu"
OUT = REPO / "target" / "results"

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"

MU, RADIUS, ALTITUDE = 3.986004418e14, 6378137.0, 300e3  # Tether.fmu's default orbit
PERIOD = 2 * math.pi * math.sqrt((RADIUS + ALTITUDE) ** 3 / MU)
# libcosim's fixed-step algorithm is a Jacobi scheme: every FMU steps from t
# with the others' outputs at t, so the controller's command lags the tether
# by one step. At 1 s that lag undamps the reel on its elastic tether (the
# payout speed swings by +-10 m/s after two orbits, measured); at 0.25 s the
# deployment settles as with the plain loop's 1 s Gauss-Seidel order
# (examples/coupled_deployment.py).
STEP = 0.25  # s

# (from element, from connector, to element, to connector), all Real.
CONNECTIONS = [
    ("tether", "length.unstretched", "controller", "length.unstretched"),
    ("tether", "reel.speed", "controller", "reel.speed"),
    ("tether", "tension.A", "controller", "tension.A"),
    ("controller", "reel.tensionCommand", "tether", "reel.tensionCommand"),
]
# The scenario: parameters of each element (name -> (SSV type, value)).
PARAMETERS = {
    "tether": {
        "reel.mode": ("Integer", 2),  # tension mode (an FMI enumeration, set as its integer)
        "tether.length": ("Real", 100.0),
        "tether.segments": ("Integer", 5),
        "reel.rate": ("Real", 2.0),  # initial payout speed in tension mode
    },
    "controller": {},
}
COMPONENTS = {"tether": "Tether.fmu", "controller": "ReelController.fmu"}


def q(ns, tag):
    return f"{{{ns}}}{tag}"


def system_structure(stop_time: float) -> bytes:
    """The SystemStructure.ssd document."""
    ET.register_namespace("ssd", SSD)
    ET.register_namespace("ssc", SSC)
    ET.register_namespace("ssv", SSV)
    root = ET.Element(q(SSD, "SystemStructureDescription"), {"version": "1.0", "name": "TetherDeployment"})
    system = ET.SubElement(root, q(SSD, "System"), {"name": "deployment"})
    elements = ET.SubElement(system, q(SSD, "Elements"))
    for name, fmu in COMPONENTS.items():
        comp = ET.SubElement(elements, q(SSD, "Component"), {
            "name": name, "type": "application/x-fmu-sharedlibrary", "source": f"resources/{fmu}"})
        connectors = ET.SubElement(comp, q(SSD, "Connectors"))
        for a, ca, b, cb in CONNECTIONS:
            for element, connector, kind in ((a, ca, "output"), (b, cb, "input")):
                if element == name:
                    c = ET.SubElement(connectors, q(SSD, "Connector"), {"name": connector, "kind": kind})
                    ET.SubElement(c, q(SSC, "Real"))
        if PARAMETERS[name]:
            bindings = ET.SubElement(comp, q(SSD, "ParameterBindings"))
            binding = ET.SubElement(bindings, q(SSD, "ParameterBinding"))
            values = ET.SubElement(binding, q(SSD, "ParameterValues"))
            pset = ET.SubElement(values, q(SSV, "ParameterSet"), {"version": "1.0", "name": f"{name}-scenario"})
            params = ET.SubElement(pset, q(SSV, "Parameters"))
            for pname, (kind, value) in PARAMETERS[name].items():
                p = ET.SubElement(params, q(SSV, "Parameter"), {"name": pname})
                ET.SubElement(p, q(SSV, kind), {"value": repr(value)})
    conns = ET.SubElement(system, q(SSD, "Connections"))
    for a, ca, b, cb in CONNECTIONS:
        ET.SubElement(conns, q(SSD, "Connection"),
                      {"startElement": a, "startConnector": ca, "endElement": b, "endConnector": cb})
    ET.SubElement(root, q(SSD, "DefaultExperiment"), {"startTime": "0", "stopTime": repr(stop_time)})
    ET.indent(root)
    return ET.tostring(root, xml_declaration=True, encoding="UTF-8")


def write_ssp(path: Path, stop_time: float) -> Path:
    """The .ssp archive: SystemStructure.ssd and the two FMUs in resources/."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", system_structure(stop_time))
        for fmu in COMPONENTS.values():
            z.write(FMU_DIR / fmu, f"resources/{fmu}")
    return path


def run_libcosim(ssp: Path, stop_time: float, outputs: dict[str, list[str]]):
    """Run the SSP in libcosim; returns (times [s], {element: {name: values}}),
    sampled at every step by a time-series observer, and the wall time."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=int(round(STEP * 1e9)))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    index = {name: execution.slave_index_from_instance_name(name) for name in COMPONENTS}
    refs = {}
    for name, names in outputs.items():
        by_name = {v.name.decode(): v.reference for v in execution.slave_variables(index[name])}
        refs[name] = [by_name[n] for n in names]
    steps = int(round(stop_time / STEP))
    times, series = [], {name: {n: [] for n in names} for name, names in outputs.items()}
    t0 = time.perf_counter()
    for k in range(steps):
        execution.step()
        times.append((k + 1) * STEP)
        for name, names in outputs.items():
            values = observer.last_real_values(slave_index=index[name], variable_references=refs[name])
            for n, v in zip(names, values):
                series[name][n].append(v)
    wall = time.perf_counter() - t0
    execution.stop()
    return times, series, wall


TETHER_OUT = ["length.unstretched", "reel.speed", "libration.pitch", "libration.roll", "tension.A"]
CONTROLLER_OUT = ["reel.tensionCommand"]


def run_fmpy_jacobi(stop_time: float, outputs: dict[str, list[str]]):
    """The same system and scheme as libcosim's, in a plain fmpy loop: both
    FMUs step from t with the connected values of t (the initial exchange
    included), then their outputs are read. Returns what run_libcosim does."""
    from coupled_deployment import Unit

    units = {name: Unit(FMU_DIR / fmu, name) for name, fmu in COMPONENTS.items()}
    for name, unit in units.items():
        unit.start(**{k.replace(".", "__"): v for k, (_, v) in PARAMETERS[name].items()})

    def exchange():
        values = {(a, ca): units[a].get(ca)[0] for a, ca, _, _ in CONNECTIONS}
        for a, ca, b, cb in CONNECTIONS:
            units[b].set(**{cb.replace(".", "__"): values[(a, ca)]})

    exchange()  # the initial exchange, as libcosim's initialization does
    steps = int(round(stop_time / STEP))
    times, series = [], {name: {n: [] for n in names} for name, names in outputs.items()}
    t0 = time.perf_counter()
    for k in range(steps):
        for unit in units.values():
            unit.fmu.doStep(currentCommunicationPoint=k * STEP, communicationStepSize=STEP)
        times.append((k + 1) * STEP)
        for name, names in outputs.items():
            for n, v in zip(names, units[name].get(*names)):
                series[name][n].append(v)
        exchange()
    wall = time.perf_counter() - t0
    for unit in units.values():
        unit.close()
    return times, series, wall


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--orbits", type=float, default=2.0)
    args = ap.parse_args()
    stop = round(args.orbits * PERIOD / STEP) * STEP
    ssp = write_ssp(OUT / "deployment.ssp", stop)
    times, series, wall = run_libcosim(ssp, stop, {"tether": TETHER_OUT, "controller": CONTROLLER_OUT})
    tether = series["tether"]
    print(f"libcosim: {stop:.0f} s in {wall:.1f} s wall, {len(times)} steps of {STEP:g} s")
    print(f"end: L = {tether['length.unstretched'][-1]:.1f} m, L' = {tether['reel.speed'][-1]:.4f} m/s, "
          f"pitch {math.degrees(tether['libration.pitch'][-1]):.2f} deg, roll {math.degrees(tether['libration.roll'][-1]):.3f} deg")
    OUT.mkdir(parents=True, exist_ok=True)
    with open(OUT / "coupled_cosim.csv", "w") as f:
        names = TETHER_OUT + CONTROLLER_OUT
        f.write("time," + ",".join(names) + "\n")
        for k, t in enumerate(times):
            row = [tether[n][k] for n in TETHER_OUT] + [series["controller"][n][k] for n in CONTROLLER_OUT]
            f.write(f"{t:g}," + ",".join(f"{v:.12g}" for v in row) + "\n")
    print(f"wrote {ssp} and {OUT / 'coupled_cosim.csv'}")


if __name__ == "__main__":
    main()
