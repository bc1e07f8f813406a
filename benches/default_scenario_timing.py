"""Wall time of the default experiment (one orbit, 10 s communication step)
through fmpy, for both integrators and two mesh sizes. Prints a table.

    .venv/bin/python benches/default_scenario_timing.py [--repeat N]

Times exclude interpreter start-up and imports; each case is the best of N
runs of fmpy.simulate_fmu (which includes unpacking and instantiation).
TETHER_FMU=/path/to/Tether.fmu times another build (default: target/fmu).
"""

import argparse
import os
import pathlib
import time

import fmpy

FMU = pathlib.Path(os.environ.get("TETHER_FMU") or pathlib.Path(__file__).resolve().parents[1] / "target" / "fmu" / "Tether.fmu")
OUTPUTS = ["tension.A", "tension.B", "elongation", "libration.pitch", "libration.roll"]


def run(start_values, repeat):
    """Best of `repeat` fmpy.simulate_fmu runs (unpacking included)."""
    best = float("inf")
    result = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        result = fmpy.simulate_fmu(str(FMU), fmi_type="CoSimulation", output_interval=10.0,
                                   start_values=start_values, output=OUTPUTS)
        best = min(best, time.perf_counter() - t0)
    return best, result


def loop(repeat):
    """Best of `repeat` in-process runs of the default scenario, one orbit
    (benches/fmu_loop.py: the issue's measure, with a getReal of the five
    outputs after every 10 s step)."""
    import sys

    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    import fmu_loop

    md = fmu_loop.helpers.model_description()
    stop = float(md.defaultExperiment.stopTime)
    wall, _, _ = fmu_loop.best_of(repeat, {}, stop, 10.0, OUTPUTS)
    return wall, stop


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--skip-slow", action="store_true", help="skip the explicit 200-segment case")
    args = ap.parse_args()
    cases = [
        ("implicit", 20, {}),
        ("explicit", 20, {"solver.method": 2}),
        ("implicit", 200, {"tether.segments": 200}),
        ("explicit", 200, {"solver.method": 2, "tether.segments": 200}),
    ]
    wall, stop = loop(max(args.repeat, 5))
    print(f"default scenario, one orbit ({stop:.0f} s), FMU2Slave loop instantiate..last doStep: "
          f"{wall * 1e3:.1f} ms (target <= 50 ms), {stop / wall:.0f}x real time")
    print(f"{'method':<9} {'segments':>8} {'wall [s]':>10} {'x real time':>12} {'tension.B end [N]':>18}   (fmpy.simulate_fmu, unpacking included)")
    for method, n, sv in cases:
        if args.skip_slow and method == "explicit" and n == 200:
            continue
        repeat = 1 if (method == "explicit" and n == 200) else args.repeat
        wall, r = run(sv, repeat)
        span = r["time"][-1] - r["time"][0]
        print(f"{method:<9} {n:>8} {wall:>10.4f} {span / wall:>12.0f} {r['tension.B'][-1]:>18.6f}")


if __name__ == "__main__":
    main()
