#!/usr/bin/env bash
# Run a network file of examples/networks and plot it: one command.
#
#   examples/networks/run.sh NAME [runner args...]
#
# Builds tether-network-run, runs it on examples/networks/NAME.toml (extra
# arguments go to it: --duration S, --samples N, --rtol R; not --out), writing
# target/networks/NAME.csv and NAME_start.csv, then plots them with
# examples/networks/plot.py into target/networks/NAME_start.png,
# NAME_elongation.png and NAME_trajectory.png. The Python environment
# (numpy, matplotlib) is made by tests/setup-venv.sh --first-run when
# .venv lacks them. docs/network-model.md lists the examples that run.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."

if (($# < 1)); then
    echo "usage: examples/networks/run.sh NAME [--duration S] [--samples N] [--rtol R]" >&2
    echo "NAME: one of $(cd examples/networks && ls ./*.toml | sed 's|^\./||; s|\.toml$||' | tr '\n' ' ')" >&2
    exit 2
fi
name="$1"
shift
file="examples/networks/$name.toml"
[[ -f "$file" ]] || { echo "run.sh: $file: no such network file" >&2; exit 2; }
out=target/networks

cargo build --release -p tether-network --bin tether-network-run
"${CARGO_TARGET_DIR:-target}/release/tether-network-run" "$file" --out "$out" "$@"

if ! [[ -x .venv/bin/python ]] || ! .venv/bin/python -c 'import numpy, matplotlib' 2>/dev/null; then
    tests/setup-venv.sh --first-run
fi
.venv/bin/python examples/networks/plot.py "$out" "$name"
