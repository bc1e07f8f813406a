"""Simulate Tether.fmu's default experiment with fmpy and plot it.

The default experiment is the TSS-like system of docs/interface.md: a 20 km tether
(EA = 1e5 N, 5 g/m) between A = 1e5 kg and B = 500 kg, B above A, on a 300 km
circular orbit inclined 28.5 deg, simulated for one orbital period with a 10 s
communication step.

Writes target/results/default_scenario.csv and target/results/default_scenario.png.
Usage: examples/run-default.sh  (or .venv/bin/python examples/default_scenario.py [path/to/Tether.fmu])
"""

import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.util import write_csv  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
FMU = Path(sys.argv[1]) if len(sys.argv) > 1 else REPO / "target" / "fmu" / "Tether.fmu"
OUT = REPO / "target" / "results"

# Every output of docs/interface.md
OUTPUTS = (
    ["tension.A", "tension.B", "tension.max"]
    + [f"tension.profile[{k}]" for k in range(1, 12)]
    + [
        "elongation",
        "strain.max",
        "length.unstretched",
        "length.stretched",
        "distance",
        "libration.pitch",
        "libration.roll",
        "cm.altitude",
        "energy.total",
        "mass.total",
        "segments",
        "slack",
    ]
    + [f"end{e}.{q}.{c}" for e in "AB" for q in ("position", "velocity") for c in "xyz"]
    + ["relative.radial", "relative.alongTrack", "relative.normal"]
)


def main():
    if not FMU.is_file():
        sys.exit(f"{FMU} not found: build it with ./fmu-build.sh")
    md = read_model_description(str(FMU))
    de = md.defaultExperiment
    names = {v.name for v in md.modelVariables}
    missing = [n for n in OUTPUTS if n not in names]
    if missing:
        sys.exit(f"outputs missing from the FMU: {missing}")

    t0 = time.perf_counter()
    result = simulate_fmu(
        str(FMU),
        model_description=md,
        fmi_type="CoSimulation",
        start_time=de.startTime,
        stop_time=de.stopTime,
        output_interval=10.0,
        output=OUTPUTS,
    )
    wall = time.perf_counter() - t0
    print(f"simulate_fmu: {float(de.stopTime):.0f} s of simulated time (one orbit) in {wall:.2f} s wall time")

    OUT.mkdir(parents=True, exist_ok=True)
    csv = OUT / "default_scenario.csv"
    write_csv(str(csv), result)

    t = result["time"] / 60.0
    fig, axes = plt.subplots(3, 1, figsize=(10, 9), sharex=True, constrained_layout=True)
    ax = axes[0]
    ax.plot(t, result["tension.A"], label="tension.A (at A, orbiter)")
    ax.plot(t, result["tension.B"], label="tension.B (at B, subsatellite)", linestyle="--")
    ax.set_ylabel("tension [N]")
    ax.legend(loc="best")
    ax.grid(True, alpha=0.3)

    ax = axes[1]
    ax.plot(t, result["elongation"], color="tab:green")
    ax.set_ylabel("elongation [m]")
    ax.grid(True, alpha=0.3)

    ax = axes[2]
    ax.plot(t, np.degrees(result["libration.pitch"]), label="libration.pitch (in-plane)")
    ax.plot(t, np.degrees(result["libration.roll"]), label="libration.roll (out-of-plane)", linestyle="--")
    ax.set_ylabel("libration [deg]")
    ax.set_xlabel("time [min]")
    ax.legend(loc="best")
    ax.grid(True, alpha=0.3)

    fig.suptitle(
        "Tether.fmu default scenario (TSS-like): 20 km tether, A 1e5 kg / B 500 kg,\n"
        f"300 km circular orbit, 28.5 deg inclination, J2 on, one orbit ({float(de.stopTime):.0f} s)"
    )
    png = OUT / "default_scenario.png"
    fig.savefig(png, dpi=120)
    print(f"wrote {csv}")
    print(f"wrote {png}")
    print(
        f"tension.B: mean {np.mean(result['tension.B']):.3f} N, "
        f"elongation: mean {np.mean(result['elongation']):.3f} m, "
        f"pitch: {np.degrees(result['libration.pitch']).min():.3f} .. {np.degrees(result['libration.pitch']).max():.3f} deg"
    )


if __name__ == "__main__":
    main()
