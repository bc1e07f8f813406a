#!/usr/bin/env bash
# All benchmarks of issue 4, in one go (BENCHMARKS.md has the latest table).
#
#   benches/run-all.sh           # full: minutes; prints every table
#   benches/run-all.sh --smoke   # CI: seconds each; asserts nothing about time
#
# Needs the venv (tests/setup-venv.sh, plus benches/requirements.txt) and the
# packaged FMU (./fmu-build.sh). `cargo bench` (criterion: one orbit, the RHS
# and the Newton solve) is separate: it takes minutes and is not part of the
# smoke run.
set -euo pipefail
cd "$(dirname "$0")/.."
py=.venv/bin/python
mode=()
if [[ "${1:-}" == "--smoke" ]]; then
    mode=(--smoke)
fi

section() { printf '\n==> %s\n' "$*"; }

section "default scenario through fmpy (target: one orbit <= 50 ms)"
if [[ ${#mode[@]} -eq 0 ]]; then
    "$py" benches/default_scenario_timing.py
else
    "$py" benches/default_scenario_timing.py --repeat 1 --skip-slow
fi

section "seed-002 Kevlar against scipy BDF (target: >= 100x the converged BDF)"
"$py" benches/seed002_baseline.py "${mode[@]}"

section "hanging line against MoorDyn (target: >= 10x at equal accuracy)"
"$py" benches/moordyn_baseline.py "${mode[@]}"

section "snap load against MoorDyn (targets: peaks agree, >= 10x at equal accuracy)"
"$py" benches/snap_moordyn.py "${mode[@]}"

section "scaling 100 to 10 000 segments (targets: slope <= 1.15, 5 s, 60 s, 100 MB)"
"$py" benches/scaling.py "${mode[@]}"

section "work-precision (writes target/results/work_precision.png)"
"$py" benches/work_precision.py "${mode[@]}"
