#!/usr/bin/env bash
# The misuse suites on AddressSanitizer builds of the four FMU binaries:
# both faces (FMI 2.0 and 3.0) of both FMUs (Tether and ReelController),
# i.e. tests/python/test_misuse.py, test_misuse_controller.py and
# test_misuse_fmi3.py. Runs on the pinned stable toolchain (no nightly) and
# gcc's ASan runtime (libasan, which comes with gcc).
#
# - build: the project's own crates with -Zsanitizer=address, accepted by
#   the stable rustc under RUSTC_BOOTSTRAP=1 (tests/rustc-asan.sh, a
#   RUSTC_WRAPPER, adds both for those crates only), through
#   toolchain/linux64-cargo.sh in the main target dir: the dependencies
#   (faer, nalgebra, ...) are the plain release build that `cargo test`
#   and ./fmu-build.sh already compiled, so only the project's crates are
#   compiled again. Those get line tables (symbolized ASan reports), which
#   also gives them their own file names beside the normal build's. The
#   cdylibs' names have no hash: they are moved to target/asan, so that the
#   next ./fmu-build.sh links its own again.
# - run: the cdylibs need the runtime preloaded into the python workers
#   (LD_PRELOAD, through MISUSE_PRELOAD; the suites also set
#   PYTHONMALLOC=malloc there so that host buffers are real heap blocks),
#   and ASAN_OPTIONS=detect_leaks=0 because python itself leaks at exit
#   (leaks are valgrind's job: tests/python/test_memcheck.py). An ASan
#   report aborts the worker (abort_on_error=1), and the case is counted
#   and named as a crash: a failed test. The suites run on both cores
#   (pytest-xdist, a file per worker; the FMI 3.0 file's two FMUs are two
#   fixtures).
#
# Usage: tests/asan.sh [pytest arguments]   (after ./fmu-build.sh)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT="$PWD"

runtime="$(gcc -print-file-name=libasan.so 2>/dev/null || true)"
if [[ -z "$runtime" || ! -e "$runtime" ]]; then
    echo "asan: no ASan runtime: 'gcc -print-file-name=libasan.so' found none (Debian: libasan8, with gcc)" >&2
    exit 1
fi
runtime="$(realpath "$runtime")"
[[ -x .venv/bin/python ]] || tests/setup-venv.sh
[[ -f target/fmu/Tether.fmu && -f target/fmu/Tether-fmi3.fmu ]] || ./fmu-build.sh --linux64-only >/dev/null

# The project's crates (every workspace member), for the line-tables
# profile override.
members="$(cargo metadata --no-deps --format-version 1 --offline \
    | python3 -c 'import json, sys; print(" ".join(p["name"] for p in json.load(sys.stdin)["packages"]))')"
overrides=()
for m in $members; do
    [[ "$m" == packer ]] && continue   # not built here (cargo would warn)
    overrides+=(--config "profile.release.package.$m.debug=\"line-tables-only\"")
done

t0=$SECONDS
eval "$(toolchain/linux64-cargo.sh --env)"   # LINUX_TARGET
echo "asan: building the four cdylibs with -Zsanitizer=address ($(rustc --version), RUSTC_BOOTSTRAP=1)"
RUSTC_WRAPPER="$ROOT/tests/rustc-asan.sh" toolchain/linux64-cargo.sh zigbuild --release --lib \
    -p fmi2-tether -p fmi2-reel-controller -p fmi3-tether -p fmi3-reel-controller "${overrides[@]}"
out="target/$LINUX_TARGET/release"
mkdir -p target/asan
for lib in tether_fmi2 reel_controller_fmi2 tether_fmi3 reel_controller_fmi3; do
    so="$ROOT/target/asan/lib$lib.so"
    mv "$out/lib$lib.so" "$so"
    rm -f "$out/deps/lib$lib.so"
    # nm's output into a variable, not a pipe: `grep -q` exits at the first
    # match, and under pipefail the SIGPIPE it leaves nm with fails the
    # test once the listing outgrows the pipe's buffer.
    undefined="$(nm -D --undefined-only "$so")"
    if ! grep -q __asan_report <<< "$undefined"; then
        echo "asan: $so is not instrumented" >&2
        exit 1
    fi
done
echo "asan: built in $((SECONDS - t0)) s"

echo "asan: the misuse suites on target/asan/*.so with $runtime preloaded"
MISUSE_SO="$ROOT/target/asan/libtether_fmi2.so" \
    MISUSE_CONTROLLER_SO="$ROOT/target/asan/libreel_controller_fmi2.so" \
    MISUSE_FMI3_TETHER_SO="$ROOT/target/asan/libtether_fmi3.so" \
    MISUSE_FMI3_CONTROLLER_SO="$ROOT/target/asan/libreel_controller_fmi3.so" \
    MISUSE_PRELOAD="$runtime" ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" \
    MISUSE_TIMEOUT="${MISUSE_TIMEOUT:-90}" \
    .venv/bin/python -m pytest -q -n 2 --dist loadfile \
    tests/python/test_misuse.py tests/python/test_misuse_controller.py tests/python/test_misuse_fmi3.py "$@"
echo "asan: done in $((SECONDS - t0)) s"
