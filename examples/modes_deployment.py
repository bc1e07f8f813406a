"""The mode periods of a tether over its deployment, from 1 km to 20 km.

The reel pays out exponentially, L'/L = 0.1 Omega (docs/physics.md section 5, case 12: the
tether trails at -3.8 deg), and the FMU's linear analysis (analysis.modes,
analysis.interval) gives the lowest eight modes every 500 s of simulated
time. The plot shows each mode's period against the deployed length,
marked by its class: the librations stay at the orbit's time scale while
the lateral string modes lengthen with L (2 L sqrt(rho / T), T growing
with L) and, near 20 km, approach Table 1's 440 s.

Writes target/results/modes_deployment.csv and target/results/modes_deployment.png.
Usage: .venv/bin/python examples/modes_deployment.py [path/to/Tether.fmu] [--to METRES]
"""

import argparse
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
OUT = REPO / "target" / "results"
MU, RADIUS, ALTITUDE = 3.986004418e14, 6378137.0, 300e3
KINDS = {1: "pitch", 2: "roll", 3: "longitudinal", 4: "lateral in-plane", 5: "lateral out-of-plane",
         6: "attitude A", 7: "attitude B", 8: "reel"}
MARKERS = {1: "o", 2: "s", 3: "^", 4: "v", 5: "<", 6: ">", 7: "D", 8: "x"}


def run(fmu, start, end, interval=500.0):
    omega = math.sqrt(MU / (RADIUS + ALTITUDE) ** 3)
    k = 0.1 * omega
    stop = math.log(end / start) / k
    t = np.arange(0.0, stop + 100.0, 100.0)
    signal = np.array(list(zip(t, k * start * np.exp(k * t))), dtype=[("time", np.float64), ("reel.rate", np.float64)])
    outputs = ["length.unstretched", "modes.time", "segments"]
    outputs += [f"modes.{q}[{i}]" for q in ("period", "kind", "order") for i in range(1, 9)]
    res = simulate_fmu(
        str(fmu),
        stop_time=stop,
        output_interval=interval,
        # Start on the deployment's equilibrium pitch, sin(2 theta) =
        # -4 k / (3 Omega) (case 12), so that the tether trails instead of
        # swinging about it.
        start_values={"tether.length": start, "planet.J2": 0.0, "analysis.modes": True,
                      "analysis.interval": interval, "reel.rate": k * start,
                      "init.pitch": -0.5 * math.asin(4 * k / (3 * omega))},
        input=signal,
        output=outputs,
    )
    return res


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("fmu", nargs="?", default=str(REPO / "target" / "fmu" / "Tether.fmu"))
    p.add_argument("--to", type=float, default=20e3, help="deployed length at the end (m)")
    a = p.parse_args()
    if not Path(a.fmu).is_file():
        sys.exit(f"{a.fmu} not found: build it with ./fmu-build.sh")
    res = run(a.fmu, 1000.0, a.to)
    OUT.mkdir(parents=True, exist_ok=True)
    names = res.dtype.names
    np.savetxt(OUT / "modes_deployment.csv", np.column_stack([res[n] for n in names]), delimiter=",",
               header=",".join(names), comments="")
    fig, ax = plt.subplots(figsize=(8, 5.5))
    length = res["length.unstretched"] / 1e3
    for kind, label in KINDS.items():
        xs, ys = [], []
        for i in range(1, 9):
            sel = (res[f"modes.kind[{i}]"] == kind) & (res[f"modes.period[{i}]"] > 0)
            xs.extend(length[sel])
            ys.extend(res[f"modes.period[{i}]"][sel])
        if xs:
            ax.loglog(xs, ys, MARKERS[kind], ms=4, label=label)
    ax.set_xlabel("deployed length [km]")
    ax.set_ylabel("period [s]")
    ax.set_title("Lowest eight modes over an exponential deployment (L'/L = 0.1 Omega)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(OUT / "modes_deployment.png", dpi=120)
    print(OUT / "modes_deployment.png")


if __name__ == "__main__":
    main()
