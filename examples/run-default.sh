#!/usr/bin/env bash
# The main-job command (see README): set up the Python environment, build and
# package the FMU, then simulate the default experiment (one orbit of the
# TSS-like system) with fmpy, writing target/results/default_scenario.csv and
# target/results/default_scenario.png. Works on a fresh machine.
#
# A first run installs only what it needs (tests/setup-venv.sh --first-run:
# the zig linker, fmpy, numpy, matplotlib; tests/setup-venv.sh without a
# flag adds the test suite's), and downloads them while cargo compiles: the
# zig tools first (the build links with them), the rest in the background.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

step() { printf 'run-default: [%3d s] %s\n' "$SECONDS" "$*" >&2; }

step "Python environment: the zig tools"
tests/setup-venv.sh --toolchain
mkdir -p target
step "Python environment: fmpy, numpy, matplotlib in the background (log: target/setup-venv.log)"
nice -n 19 tests/setup-venv.sh --first-run >target/setup-venv.log 2>&1 &
venv_pid=$!
# Tether.fmu, linux64 only (--quick): the win64 binaries (./fmu-build.sh
# without the flag) would about triple the first build's time, fmpy here
# loads linux64, and the default experiment needs neither ReelController
# nor the FMI 3.0 twins.
step "build and package Tether.fmu (linux64)"
if ! ./fmu-build.sh --quick; then
    wait "$venv_pid" || true
    exit 1
fi
step "waiting for the Python environment"
if ! wait "$venv_pid"; then
    cat target/setup-venv.log >&2
    echo "run-default: tests/setup-venv.sh --first-run failed" >&2
    exit 1
fi
step "simulate the default experiment"
.venv/bin/python examples/default_scenario.py "$@"
step "done"
