"""Deploy a tether from 100 m to 20 km with two FMUs in one plain fmpy loop.

Tether.fmu (reel.mode = tension) and ReelController.fmu (its Rupp-type law)
exchange their signals every second: the tether's measured length and
payout speed go to the controller, the controller's tension command goes to
the tether's reel. Build both with ./fmu-build.sh, then

    .venv/bin/python examples/coupled_deployment.py [--fmi3]

(`--fmi3`: the same loop through Tether-fmi3.fmu and ReelController-fmi3.fmu)

prints the end state after two orbits and writes
target/results/coupled_deployment.csv.
"""

from pathlib import Path
import shutil
import tempfile
import time

import sys

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

ROOT = Path(__file__).resolve().parents[1]


class Unit:
    """One co-simulation FMU (FMI 2.0 or 3.0), with name-based get (Real) and
    set (Real, Integer, Enumeration, Boolean). A keyword argument names a
    variable with "__" for "." (reel__mode is reel.mode)."""

    def __init__(self, path, name):
        self.dir = extract(str(path))
        self.md = read_model_description(self.dir)
        self.fmi3 = self.md.fmiVersion.startswith("3.")
        self.vars = {v.name: v for v in self.md.modelVariables}
        common = dict(unzipDirectory=self.dir, modelIdentifier=self.md.coSimulation.modelIdentifier,
                      instanceName=name)
        if self.fmi3:
            self.fmu = FMU3Slave(guid=self.md.guid, **common)  # fmpy: the token as "guid"
        else:
            self.fmu = FMU2Slave(guid=self.md.guid, **common)
        self.fmu.instantiate()

    def set(self, **values):
        for name, value in values.items():
            v = self.vars[name.replace("__", ".")]
            vr = [v.valueReference]
            if v.type in ("Real", "Float64"):
                (self.fmu.setFloat64 if self.fmi3 else self.fmu.setReal)(vr, [float(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean(vr, [bool(value)])
            elif self.fmi3 and v.type == "Enumeration":
                self.fmu.setInt64(vr, [int(value)])
            elif self.fmi3:
                self.fmu.setInt32(vr, [int(value)])
            else:
                self.fmu.setInteger(vr, [int(value)])

    def get(self, *names):
        vrs = [self.vars[n].valueReference for n in names]
        return self.fmu.getFloat64(vrs) if self.fmi3 else self.fmu.getReal(vrs)

    def start(self, **values):
        if self.fmi3:
            self.set(**values)
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.setupExperiment(startTime=0.0)
            self.set(**values)
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def deploy(stop=10862.0, dt=1.0, tether_fmu=ROOT / "target/fmu/Tether.fmu",
           controller_fmu=ROOT / "target/fmu/ReelController.fmu"):
    """Run the coupled deployment for `stop` seconds in communication steps of
    `dt`; returns one row per communication point: t, the controller's inputs
    (length, speed), its command and program, and the tether's state. The
    FMUs may be FMI 2.0 or FMI 3.0 ones (fmu_paths)."""
    tether = Unit(tether_fmu, "tether")
    controller = Unit(controller_fmu, "controller")
    # The tether: 100 m deployed, paying out at 2 m/s, reel braked by the command.
    tether.start(reel__mode=2, tether__length=100.0, tether__segments=5, reel__rate=2.0)
    # The controller: its defaults are this deployment (100 m at 2 m/s to 20 km).
    controller.start()
    rows = []
    t = 0.0
    while t < stop - 1e-9:
        length, speed, tension = tether.get("length.unstretched", "reel.speed", "tension.A")
        controller.set(length__unstretched=length, reel__speed=speed, tension__A=tension)
        command, lp, vp = controller.get("reel.tensionCommand", "program.length", "program.speed")
        tether.set(reel__tensionCommand=command)
        pitch, roll = tether.get("libration.pitch", "libration.roll")
        rows.append([t, length, speed, tension, command, lp, vp, pitch, roll])
        tether.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
        controller.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
        t += dt
    length, speed, tension, pitch, roll = tether.get("length.unstretched", "reel.speed", "tension.A",
                                                      "libration.pitch", "libration.roll")
    lp, vp = controller.get("program.length", "program.speed")
    rows.append([t, length, speed, tension, float("nan"), lp, vp, pitch, roll])
    tether.close()
    controller.close()
    return np.array(rows)


COLUMNS = "t,length,speed,tension.A,reel.tensionCommand,program.length,program.speed,pitch,roll"


def fmu_paths(fmi=2):
    """The packaged Tether and ReelController FMUs of FMI version `fmi`."""
    suffix = "-fmi3" if fmi == 3 else ""
    return {"tether_fmu": ROOT / f"target/fmu/Tether{suffix}.fmu",
            "controller_fmu": ROOT / f"target/fmu/ReelController{suffix}.fmu"}


if __name__ == "__main__":
    t0 = time.perf_counter()
    rows = deploy(**fmu_paths(3 if "--fmi3" in sys.argv[1:] else 2))
    seconds = time.perf_counter() - t0
    t, length, speed, _, _, lp, _, pitch, roll = rows[-1]
    print(f"after {t:.0f} s ({seconds:.1f} s wall): L = {length:.1f} m (program {lp:.1f} m), "
          f"L' = {speed:.4f} m/s, pitch {np.degrees(pitch):.2f} deg, roll {np.degrees(roll):.3f} deg")
    out = ROOT / "target/results/coupled_deployment.csv"
    out.parent.mkdir(parents=True, exist_ok=True)
    np.savetxt(out, rows, delimiter=",", header=COLUMNS, comments="")
    print(out)
