#!/usr/bin/env bash
# THE test command (see README): sets everything up on a fresh machine, then runs
# formatting, lints, the Rust tests, builds and packages the FMU, and runs the
# Python tests that drive the packaged FMU through fmpy.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# Each step's header says how long the run has taken so far (s), so that a
# CI log shows where its time goes.
step() { printf '\n==> [%4d s] %s\n' "$SECONDS" "$*"; }

# Downloads and installs overlap the first compile: the Python environment
# here, and (from .ci/run) the Debian packages that fmu-build.sh and pytest
# need, whose exit status .ci/run writes to $TETHER_APT_STATUS.
mkdir -p target
step "Python environment (.venv): in the background, beside fmt and clippy (log: target/setup-venv.log)"
tests/setup-venv.sh >target/setup-venv.log 2>&1 &
venv_pid=$!

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy"
cargo clippy --workspace --all-targets -- -D warnings

step "waiting for the Python environment"
if ! wait "$venv_pid"; then
    cat target/setup-venv.log >&2
    echo "run-all: tests/setup-venv.sh failed" >&2
    exit 1
fi
cat target/setup-venv.log

# Release (the physics tests are heavy), and built as the FMUs' linux64 binaries
# are (zig linker, glibc 2.17 target), so that fmu-build.sh reuses every crate.
step "cargo test (release; the linux64 toolchain: toolchain/linux64-cargo.sh)"
toolchain/linux64-cargo.sh test --workspace --release

if [[ -n "${TETHER_APT_STATUS:-}" ]]; then
    step "waiting for .ci/run's Debian packages"
    while [[ ! -s "$TETHER_APT_STATUS" ]]; do sleep 2; done
    if [[ "$(cat "$TETHER_APT_STATUS")" != 0 ]]; then
        cat "$TETHER_APT_STATUS.log" >&2
        echo "run-all: installing the Debian packages failed" >&2
        exit 1
    fi
fi

step "build and package the FMUs: linux64 (glibc 2.17 baseline), win64 and (FMI 3.0) aarch64"
./fmu-build.sh

step "reproducible packaging: a rebuild from the same sources gives byte-identical FMUs and binaries, per platform"
fmus=(target/fmu/Tether.fmu target/fmu/ReelController.fmu target/fmu/Tether-fmi3.fmu target/fmu/ReelController-fmi3.fmu)
first="$(tests/fmu-hashes.sh "${fmus[@]}")"
touch src/lib.rs crates/model/src/lib.rs crates/reel-controller/src/lib.rs crates/fmus/*/src/lib.rs crates/packer/src/main.rs   # force the models, binaries and packer to recompile
./fmu-build.sh >/dev/null
second="$(tests/fmu-hashes.sh "${fmus[@]}")"
if [[ "$first" != "$second" ]]; then
    echo "run-all: two builds differ:" >&2
    diff <(echo "$first") <(echo "$second") >&2 || true
    exit 1
fi
echo "$first" | sed 's/^/sha256 (identical after a rebuild): /'

step "pytest: the packaged FMU through fmpy (both cores: pytest-xdist, one test file per worker)"
.venv/bin/python -m pytest -q -n 2 --dist loadfile --durations=15 tests/python

step "AddressSanitizer: the misuse suites of both faces and both FMUs on ASan builds (stable rustc, RUSTC_BOOTSTRAP=1)"
tests/asan.sh

step "benchmark smoke run (keeps the bench scripts working; asserts nothing about time)"
benches/run-all.sh --smoke

step "fuzz smoke: each cargo-fuzz target for 20 s on its committed corpus (fuzz/smoke.sh)"
fuzz/smoke.sh

step "done"
