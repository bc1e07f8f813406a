"""Deploy a tether from 100 m to 20 km with two FMUs in one plain fmpy loop.

Tether.fmu (reel.mode = tension) and ReelController.fmu (its Rupp-type law)
exchange their signals every second: the tether's measured length and
payout speed go to the controller, the controller's tension command goes to
the tether's reel. Build both with ./fmu-build.sh, then

    .venv/bin/python examples/coupled_deployment.py

prints the end state after two orbits and writes
target/results/coupled_deployment.csv.
"""

from pathlib import Path
import shutil
import tempfile
import time

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[1]


class Unit:
    """One co-simulation FMU, with name-based get (Real) and set (Real, Integer, Boolean).
    A keyword argument names a variable with "__" for "." (reel__mode is reel.mode)."""

    def __init__(self, path, name):
        self.dir = extract(str(path))
        self.md = read_model_description(self.dir)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()

    def set(self, **values):
        for name, value in values.items():
            v = self.vars[name.replace("__", ".")]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                self.fmu.setInteger([v.valueReference], [int(value)])

    def get(self, *names):
        return self.fmu.getReal([self.vars[n].valueReference for n in names])

    def start(self, **values):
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
    (length, speed), its command and program, and the tether's state."""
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

if __name__ == "__main__":
    t0 = time.perf_counter()
    rows = deploy()
    seconds = time.perf_counter() - t0
    t, length, speed, _, _, lp, _, pitch, roll = rows[-1]
    print(f"after {t:.0f} s ({seconds:.1f} s wall): L = {length:.1f} m (program {lp:.1f} m), "
          f"L' = {speed:.4f} m/s, pitch {np.degrees(pitch):.2f} deg, roll {np.degrees(roll):.3f} deg")
    out = ROOT / "target/results/coupled_deployment.csv"
    out.parent.mkdir(parents=True, exist_ok=True)
    np.savetxt(out, rows, delimiter=",", header=COLUMNS, comments="")
    print(out)
