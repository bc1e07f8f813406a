"""Write the default experiment's reference result in the FMI cross-check
layout: reference/Tether_ref.csv (time and the compared outputs) and
reference/Tether_ref.opt (the experiment it was run with).

Run it only on purpose, after a physics change that is meant to change the
result; tests/python/test_reference_result.py compares every fresh build
against the checked-in files with fmpy.util.validate_result.

Usage: .venv/bin/python examples/write_reference.py [path/to/Tether.fmu]
"""

import sys
from pathlib import Path

from fmpy import read_model_description, simulate_fmu
from fmpy.util import write_csv

REPO = Path(__file__).resolve().parents[1]
FMU = Path(sys.argv[1]) if len(sys.argv) > 1 else REPO / "target" / "fmu" / "Tether.fmu"
OUT = REPO / "reference"

# The outputs a physics regression would show in. energy.total is left out:
# its -3e12 J total would hide a change in the 1e5 J that moves.
OUTPUTS = [
    "tension.A", "tension.B", "tension.max", "elongation", "strain.max", "length.stretched", "distance",
    "libration.pitch", "libration.roll", "cm.altitude", "relative.radial", "relative.alongTrack",
    "relative.normal", "shape.alongTrack[6]", "shape.normal[6]",
]
DEFAULT_REL_TOL = 1e-6  # solver.relTol's default; the defaultExperiment gives none


def options(md):
    """The cross-check options: the model description's default experiment."""
    de = md.defaultExperiment
    return {"StartTime": float(de.startTime), "StopTime": float(de.stopTime), "StepSize": float(de.stepSize),
            "RelTol": float(de.tolerance) if de.tolerance else DEFAULT_REL_TOL}


def simulate(fmu, md, opts):
    return simulate_fmu(str(fmu), model_description=md, fmi_type="CoSimulation", start_time=opts["StartTime"],
                        stop_time=opts["StopTime"], output_interval=opts["StepSize"], relative_tolerance=opts["RelTol"],
                        output=OUTPUTS)


def main():
    md = read_model_description(str(FMU))
    opts = options(md)
    result = simulate(FMU, md, opts)
    OUT.mkdir(exist_ok=True)
    write_csv(str(OUT / "Tether_ref.csv"), result)
    (OUT / "Tether_ref.opt").write_text("".join(f"{k}, {v!r}\n" for k, v in opts.items()))
    print(f"wrote {OUT / 'Tether_ref.csv'} ({len(result)} rows, {len(OUTPUTS)} outputs) and {OUT / 'Tether_ref.opt'}")


if __name__ == "__main__":
    main()
