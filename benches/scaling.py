"""Scaling with the number of segments: wall time of one orbit of the
default scenario (10 s communication steps, implicit integrator) through
fmpy, from 100 to 10 000 segments, the log-log slope of the cost, and the
peak memory of each run.

Each case runs in its own Python process, so that its peak resident set
(getrusage of the child) is its own: FMU, fmpy and interpreter together.
The time is measured inside that process by benches/fmu_loop.py, from
instantiate to the last doStep (imports and unpacking excluded).

    .venv/bin/python benches/scaling.py [--smoke]

Writes target/results/scaling.json and prints a table.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
RESULTS = REPO / "target" / "results"

CHILD = r"""
import sys, json
sys.path.insert(0, {benches!r})
import fmu_loop
segments, stop = int(sys.argv[1]), float(sys.argv[2])
wall, rows, steps = fmu_loop.run({{"tether.segments": segments}}, stop, 10.0,
                                 ["tension.A", "tension.B", "elongation"])
print(json.dumps({{"wall": wall, "steps": steps, "tension_b": rows[-1][1]}}))
"""

def run_case(segments: int, stop: float) -> dict:
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    code = CHILD.format(benches=str(REPO / "benches"))
    proc = subprocess.run([sys.executable, "-c", code, str(segments), str(stop)],
                          capture_output=True, text=True, check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    # ru_maxrss of the children is the largest of any child so far (KiB on
    # Linux); cases run in increasing size, so it is this child's.
    result["peak_rss_mb"] = max(after, before) / 1024.0
    result["segments"] = segments
    return result


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--smoke", action="store_true", help="100 and 300 segments, 100 s (CI)")
    args = ap.parse_args()
    sizes = [100, 300] if args.smoke else [100, 300, 1000, 3000, 10000]
    stop = 100.0 if args.smoke else 5431.0
    rows = [run_case(n, stop) for n in sizes]
    slope = float(np.polyfit(np.log([r["segments"] for r in rows]), np.log([r["wall"] for r in rows]), 1)[0])
    print(f"{'segments':>8} {'wall [s]':>9} {'per segment-step [us]':>22} {'steps':>6} {'peak RSS [MB]':>14}")
    for r in rows:
        per = r["wall"] / (r["segments"] * r["steps"]) * 1e6
        print(f"{r['segments']:>8} {r['wall']:>9.3f} {per:>22.3f} {r['steps']:>6} {r['peak_rss_mb']:>14.1f}")
    print(f"log-log slope of wall time against segments: {slope:.3f} (target <= 1.15)")
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "scaling.json").write_text(json.dumps({"stop": stop, "rows": rows, "slope": slope}, indent=1))


if __name__ == "__main__":
    main()
