"""Work-precision diagrams: error in tension and elongation against wall time,
for both integrators over a range of tolerances, on three cases:

- the default scenario (docs/interface.md defaults, 20 segments), one orbit;
- the same tether with 100 segments (stiffer: its fastest axial mode is
  5x faster), started at 0.1 rad of pitch so that it librates, 1000 s;
- the seed-002 Kevlar case (docs/physics.md section 6), 5000 s.

Each run drives the packaged FMU in-process through fmpy (instantiate to the
last doStep; imports and unpacking excluded), best of --repeat runs. The
reference of each case is the implicit integrator at relTol 1e-11, checked
against the explicit one at the same tolerance (the agreement is printed).
Errors are max |x - x_ref| / max |x_ref| over the sampled history.

    .venv/bin/python benches/work_precision.py [--repeat N] [--smoke]

Writes target/results/work_precision.{json,png} and prints a table.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "benches"))
import fmu_loop  # noqa: E402
from fmu_loop import helpers  # noqa: E402

RESULTS = REPO / "target" / "results"
OUTPUTS = ["tension.A", "tension.B", "elongation"]
SEED002 = {
    "planet.J2": 0.0, "planet.mu": 3.98e14, "planet.radius": 6.371e6, "orbit.altitude": 450e3,
    "tether.length": 200e3, "tether.segments": 20, "endA.mass": 10000.0, "endB.mass": 10000.0,
    "init.equilibriumStretch": False, "tether.linearDensity": 0.1, "tether.EA": 1e8,
    "tether.damping": 2e5,
}
CASES = {
    "default, 20 segments, 1 orbit": ({}, 5431.0, 10.0),
    "100 segments, pitch 0.1 rad, 1000 s": ({"tether.segments": 100, "init.pitch": 0.1}, 1000.0, 10.0),
    "seed-002 Kevlar, 5000 s": (SEED002, 5000.0, 1.0),
}


def run(start_values: dict, stop: float, dt: float, repeat: int):
    """The best of `repeat` in-process runs (benches/fmu_loop.py): wall
    time, outputs array, internal steps."""
    return fmu_loop.best_of(repeat, start_values, stop, dt, OUTPUTS)


def errors(rows: np.ndarray, ref: np.ndarray) -> tuple[float, float]:
    """(tension error, elongation error): max deviation over max magnitude."""
    tension = max(np.max(np.abs(rows[:, k] - ref[:, k])) / np.max(np.abs(ref[:, k])) for k in (0, 1))
    elong = np.max(np.abs(rows[:, 2] - ref[:, 2])) / np.max(np.abs(ref[:, 2]))
    return float(tension), float(elong)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--smoke", action="store_true", help="short horizons, two tolerances (CI)")
    args = ap.parse_args()
    helpers.require_fmu()
    tolerances = [1e-5, 1e-7] if args.smoke else [1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9]
    ref_tol = 1e-9 if args.smoke else 1e-11
    repeat = 1 if args.smoke else args.repeat
    results = {}
    print(f"{'case':<32} {'method':<9} {'relTol':>7} {'wall [s]':>9} {'steps':>8} {'tension err':>12} {'elong. err':>11}")
    for case, (sv, stop, dt) in CASES.items():
        if args.smoke:
            stop = min(stop, 50.0)
        _, ref, _ = run({**sv, "solver.relTol": ref_tol}, stop, dt, 1)
        _, ref_explicit, _ = run({**sv, "solver.relTol": ref_tol, "solver.method": 2}, stop, dt, 1)
        agreement = errors(ref_explicit, ref)
        print(f"{case:<32} reference: implicit vs explicit at {ref_tol:g}: tension {agreement[0]:.1e}, elongation {agreement[1]:.1e}")
        entries = []
        for method, label in [(1, "implicit"), (2, "explicit")]:
            for tol in tolerances:
                wall, rows, steps = run({**sv, "solver.relTol": tol, "solver.method": method}, stop, dt, repeat)
                e_t, e_l = errors(rows, ref)
                entries.append({"method": label, "relTol": tol, "wall": wall, "steps": steps,
                                "tension_error": e_t, "elongation_error": e_l})
                print(f"{case:<32} {label:<9} {tol:>7.0e} {wall:>9.4f} {steps:>8} {e_t:>12.2e} {e_l:>11.2e}")
        results[case] = {"reference_agreement": agreement, "runs": entries}
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "work_precision.json").write_text(json.dumps(results, indent=1))
    plot(results, RESULTS / "work_precision.png")
    print(f"wrote {RESULTS / 'work_precision.png'} and work_precision.json")


def plot(results: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    fig, axes = plt.subplots(2, len(results), figsize=(5 * len(results), 8), squeeze=False)
    for col, (case, data) in enumerate(results.items()):
        for row, (key, label) in enumerate([("tension_error", "tension"), ("elongation_error", "elongation")]):
            ax = axes[row][col]
            for method, style in [("implicit", "o-"), ("explicit", "s--")]:
                pts = [e for e in data["runs"] if e["method"] == method]
                ax.loglog([e["wall"] for e in pts], [max(e[key], 1e-16) for e in pts], style, label=method)
                for e in pts:
                    ax.annotate(f"{e['relTol']:.0e}", (e["wall"], max(e[key], 1e-16)), fontsize=7,
                                textcoords="offset points", xytext=(3, 3))
            ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
            ax.set_xlabel("wall time [s] (in-process fmpy run)")
            ax.set_ylabel(f"max {label} error / max {label}")
            ax.set_title(f"{case}: {label}", fontsize=10)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend()
    fig.suptitle("Tether.fmu work-precision (labels: solver.relTol)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
