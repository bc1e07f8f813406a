#!/usr/bin/env bash
# The main-job command (see README): set up the Python environment, build and
# package the FMU, then simulate the default experiment (one orbit of the
# TSS-like system) with fmpy, writing target/results/default_scenario.csv and
# target/results/default_scenario.png. Works on a fresh machine.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

tests/setup-venv.sh
# linux64 only: the win64 binaries (./fmu-build.sh without the flag) would
# about triple the first build's time, and fmpy here loads linux64.
./fmu-build.sh --linux64-only
exec .venv/bin/python examples/default_scenario.py "$@"
