#!/usr/bin/env bash
# The misuse suite (tests/python/test_misuse.py) on an AddressSanitizer build
# of the cdylib. Needs the nightly toolchain (-Zsanitizer is unstable) and
# gcc's ASan runtime (libasan, which comes with gcc); without nightly it says
# so and exits 0, since a machine of this project's kind has only the stable
# toolchain and cannot fetch another.
#
# - build: RUSTFLAGS=-Zsanitizer=address, cargo +nightly, --target given so
#   that build scripts and proc-macros stay uninstrumented, in target/asan.
#   No -Zbuild-std (no rust-src needed): the crate's own code and every
#   dependency are instrumented, the precompiled std is not; its heap
#   allocations and memcpy/memmove still go through the ASan runtime.
# - run: the cdylib needs the runtime preloaded into the python workers
#   (LD_PRELOAD, exported through MISUSE_PRELOAD; test_misuse.py also sets
#   PYTHONMALLOC=malloc there so that host buffers are real heap blocks), and
#   ASAN_OPTIONS=detect_leaks=0 because python itself leaks at exit (leaks
#   are valgrind's job: tests/python/test_memcheck.py). An ASan report kills
#   the worker, and the case is counted and named as a crash.
#
# Usage: tests/asan.sh [pytest arguments]   (after ./fmu-build.sh)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# Ask rustup what is installed first, so that `cargo +nightly` never tries to
# fetch a toolchain.
toolchains="$(rustup toolchain list 2>/dev/null || true)"
if ! grep -q '^nightly-' <<< "$toolchains" || ! cargo +nightly --version >/dev/null 2>&1; then
    echo "asan: SKIPPED: no nightly Rust toolchain installed (rustup toolchain list); -Zsanitizer=address needs one" >&2
    exit 0
fi
runtime="$(gcc -print-file-name=libasan.so 2>/dev/null || true)"
if [[ -z "$runtime" || ! -e "$runtime" ]]; then
    echo "asan: no ASan runtime: 'gcc -print-file-name=libasan.so' found none (Debian: libasan8, with gcc)" >&2
    exit 1
fi
runtime="$(realpath "$runtime")"
[[ -x .venv/bin/python ]] || tests/setup-venv.sh
[[ -f target/fmu/Tether.fmu ]] || ./fmu-build.sh >/dev/null

target=x86_64-unknown-linux-gnu
echo "asan: building the cdylib with -Zsanitizer=address ($(cargo +nightly --version))"
CARGO_TARGET_DIR=target/asan RUSTFLAGS="-Zsanitizer=address" \
    cargo +nightly build --release --lib -p fmi2-tether --target "$target"
so="$PWD/target/asan/$target/release/libtether_fmi2.so"
# nm's output into a variable, not a pipe: `grep -q` exits at the first
# match, and under pipefail the SIGPIPE it leaves nm with fails the test once
# the listing outgrows the pipe's buffer (it did, at 4.5 MB of library).
undefined="$(nm -D --undefined-only "$so")"
if ! grep -q __asan_report <<< "$undefined"; then
    echo "asan: $so is not instrumented" >&2
    exit 1
fi

echo "asan: misuse suite on $so with $runtime preloaded"
MISUSE_SO="$so" MISUSE_PRELOAD="$runtime" ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" \
    MISUSE_TIMEOUT="${MISUSE_TIMEOUT:-90}" \
    .venv/bin/python -m pytest -q tests/python/test_misuse.py "$@"
