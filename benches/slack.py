"""Slack and snap (issue 14): two builds of Tether.fmu side by side on the
cases where the tether goes slack, in one run.

    .venv/bin/python benches/slack.py BEFORE.fmu [AFTER.fmu] [--rounds N] [--smoke]

AFTER defaults to target/fmu/Tether.fmu. Each build runs in its own Python
process (TETHER_FMU points helpers at it), in the order A B B A ... so that a
drift in machine load hits both alike; each case's time is the best of its
runs (fmpy in-process, from instantiation to the last doStep). Prints a
Markdown table and writes target/results/slack.json.

The cases:
- release: the MoorDyn bench's line (benches/moordyn_baseline.py: 1000 m,
  1000 segments, c = 8053 N s, 50 kg tip, uniform gravity, A fixed)
  released unstretched, 10 s in 0.1 s steps at relTol 1e-6: a slack front
  runs down it. solver.maxSteps is raised for both builds (the old one
  needs it; the new one does not, tests/python/test_slack.py);
- pre-stretched: the same line started at its static stretch (it hangs
  still);
- pre-stretched + step load: the release's taut twin, the same bounce
  without slack (the line at its static stretch, the tip pulled down by the
  weight the release puts on it);
- snap: the snap case of tests/python/test_slack.py (100 m, 100 segments,
  a 1 s thrust pulse, 3 s in 1 s steps, relTol 1e-4);
- snap through the rebound: the same for 12 s in 0.5 s steps, three more
  snaps and the slack line's flights between them (solver.maxSteps raised
  for both builds: the old one needs it);
- default, kappa: the default scenario for one orbit with the bilinear law
  and with tether.kappa = 0.1 N (issue 14's target: at most 2x);
- deployment: 100 m paid out at 2 m/s from an unstretched tether, 1000 s.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
RESULTS = REPO / "target" / "results"
G0 = 9.80665

RELEASE = {"gravity.model": 2, "gravity.g": G0, "endA.fixed": True, "init.deployUp": False,
           "init.equilibriumStretch": False, "tether.length": 1000.0, "tether.EA": 6e5,
           "tether.linearDensity": 0.05, "endB.mass": 50.0, "tether.segments": 1000,
           "tether.damping": 8052.92658417809, "solver.relTol": 1e-6, "solver.maxSteps": 100000}
SNAP_C = 2 * 0.2 * 6e5 / (3.141592653589793 * (6e5 / 1e-3) ** 0.5 / 100.0)
SNAP = {"gravity.model": 2, "gravity.g": G0, "endA.fixed": True, "init.deployUp": False,
        "init.equilibriumStretch": True, "tether.length": 100.0, "tether.EA": 6e5,
        "tether.linearDensity": 1e-3, "endB.mass": 50.0, "tether.segments": 100,
        "tether.damping": SNAP_C, "solver.relTol": 1e-4}

# The taut twin of the release: the line starts at its static stretch and the
# tip is pulled down from t = 0 by the weight the release puts on it (the tip
# and half the line, 75 kg): the same bounce (tip 1.22 m below its
# equilibrium, against 1.23 m for the release), started by a tension front
# from B, and no segment ever slack.
STEP_LOAD = -(50.0 + 0.05 * 1000.0 / 2) * G0  # N, endB.thrust.radial (up is positive)

# name: (start values, stop, communication step, inputs by time)
CASES = {
    "release, 1000 seg, 10 s": (RELEASE, 10.0, 0.1, None),
    "pre-stretched, 1000 seg, 10 s": ({**RELEASE, "init.equilibriumStretch": True}, 10.0, 0.1, None),
    "pre-stretched + step load, 1000 seg, 10 s": ({**RELEASE, "init.equilibriumStretch": True}, 10.0, 0.1, "step"),
    "snap, 100 seg, 3 s (1 s steps)": (SNAP, 3.0, 1.0, "pulse"),
    "snap through the rebound, 100 seg, 12 s (0.5 s steps)": ({**SNAP, "solver.maxSteps": 10**7}, 12.0, 0.5, "pulse"),
    "default, bilinear, one orbit": ({}, 5431.0, 10.0, None),
    "default, kappa 0.1 N, one orbit": ({"tether.kappa": 0.1}, 5431.0, 10.0, None),
    "slack-start deployment, 2 m/s, 1000 s": ({"tether.length": 100.0, "tether.segments": 10,
                                               "init.equilibriumStretch": False, "reel.rate": 2.0},
                                              1000.0, 10.0, None),
}

CHILD = r"""
import json, sys, time
sys.path.insert(0, {tests!r})
import helpers
cases = json.loads(sys.argv[1])
out = {{}}
# Warm-up (not timed): the first run of a process pays for loading the FMU's
# code and data pages, which would go to whichever case came first.
w = helpers.Slave()
w.initialize({{"tether.segments": 1000}})
for i in range(3):
    w.fmu.doStep(currentCommunicationPoint=10.0 * i, communicationStepSize=10.0)
w.free()
for name, (sv, stop, h, inputs) in cases.items():
    t0 = time.perf_counter()
    s = helpers.Slave()
    s.initialize(sv)
    n = int(round(stop / h))
    peak = 0.0
    names = [v for v in ("tension.peak",) if v in s.vars]
    for i in range(n):
        if inputs == "pulse":
            s.set({{"endB.thrust.radial": 1.5 * 50.0 * 9.80665 if i * h < 1.0 - 1e-9 else 0.0}})
        elif inputs == "step":
            s.set({{"endB.thrust.radial": {step_load!r}}})
        s.fmu.doStep(currentCommunicationPoint=i * h, communicationStepSize=h)
        vals = s.get(names + ["tension.max"])
        peak = max([peak] + vals)
    wall = time.perf_counter() - t0
    counters = ["solver.steps", "solver.rejectedSteps"] + [c for c in ("solver.newtonFailures",) if c in s.vars]
    c = s.get(counters)
    s.free()
    out[name] = {{"wall": wall, "steps": c[0], "rejected": c[1],
                 "newton_failures": c[2] if len(c) > 2 else None, "peak": peak}}
print(json.dumps(out))
"""


def run_build(fmu: Path, cases: dict) -> dict:
    env = dict(os.environ, TETHER_FMU=str(fmu))
    code = CHILD.format(tests=str(REPO / "tests" / "python"), step_load=STEP_LOAD)
    proc = subprocess.run([sys.executable, "-c", code, json.dumps(cases)], env=env,
                          capture_output=True, text=True, check=True)
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("before", type=Path)
    ap.add_argument("after", type=Path, nargs="?", default=REPO / "target" / "fmu" / "Tether.fmu")
    ap.add_argument("--rounds", type=int, default=2, help="runs of each build (ABBA order)")
    ap.add_argument("--smoke", action="store_true", help="the short cases only, one round (CI)")
    args = ap.parse_args()
    cases = CASES
    if args.smoke:
        cases = {k: v for k, v in CASES.items() if not k.startswith(("release", "pre-stretched", "snap through"))}
        args.rounds = 1
    best: dict = {"before": {}, "after": {}}
    order = ["before", "after", "after", "before"] * ((args.rounds + 1) // 2)
    for side in order[:2 * args.rounds]:
        result = run_build(args.before if side == "before" else args.after, cases)
        for name, r in result.items():
            kept = best[side].get(name)
            if kept is None or r["wall"] < kept["wall"]:
                best[side][name] = r
    print(f"before: {args.before}\nafter : {args.after}\n")
    print("| case | before: wall, steps, rejected (Newton failures) | after | after/before | peak tension before / after [N] |")
    print("|---|---|---|---|---|")
    for name in cases:
        b, a = best["before"][name], best["after"][name]

        def cell(r):
            nf = f" ({r['newton_failures']})" if r["newton_failures"] is not None else ""
            return f"{r['wall'] * 1e3:.1f} ms, {r['steps']}, {r['rejected']}{nf}"

        print(f"| {name} | {cell(b)} | {cell(a)} | {a['wall'] / b['wall']:.3f} | {b['peak']:.1f} / {a['peak']:.1f} |")
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "slack.json").write_text(json.dumps(best, indent=2))


if __name__ == "__main__":
    main()
