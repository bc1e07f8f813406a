#!/usr/bin/env bash
# THE test command (see README): sets everything up on a fresh machine, then runs
# formatting, lints, the Rust tests, builds and packages the FMU, and runs the
# Python tests that drive the packaged FMU through fmpy.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

step() { printf '\n==> %s\n' "$*"; }

step "Python environment (.venv)"
tests/setup-venv.sh

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy"
cargo clippy --workspace --all-targets -- -D warnings

step "cargo test (release: the physics tests are heavy)"
cargo test --workspace --release

step "build and package the FMU"
./fmu-build.sh

step "reproducible packaging: a rebuild from the same sources gives a byte-identical FMU"
first="$(sha256sum target/fmu/Tether.fmu | cut -d' ' -f1)"
touch src/lib.rs            # force the crate (cdylib and packer) to recompile
./fmu-build.sh >/dev/null
second="$(sha256sum target/fmu/Tether.fmu | cut -d' ' -f1)"
if [[ "$first" != "$second" ]]; then
    echo "run-all: two builds of Tether.fmu differ ($first vs $second)" >&2
    exit 1
fi
echo "Tether.fmu sha256 $first (identical after a rebuild)"

step "pytest: the packaged FMU through fmpy"
.venv/bin/python -m pytest -q tests/python

step "benchmark smoke run (keeps the bench scripts working; asserts nothing about time)"
benches/run-all.sh --smoke

step "fuzz smoke: each cargo-fuzz target for 20 s on its committed corpus (fuzz/smoke.sh)"
fuzz/smoke.sh
