#!/usr/bin/env bash
# RUSTC_WRAPPER of fuzz/smoke.sh's stable build: compiles the project's own
# crates (the model, the generic FMU core, the FMI 2.0 face and the fuzz
# targets) with libFuzzer's coverage instrumentation and `--cfg fuzzing`
# (their debug assertions and line tables come from fuzz/Cargo.toml's
# per-package profile), and every dependency (faer, nalgebra, ...) as a
# plain release build. The coverage the search follows is the project's code; the
# dependencies' counters only added noise, and instrumenting them doubled
# the build (faer is most of it).
#
#   RUSTC_WRAPPER=fuzz/rustc-sancov.sh SANCOV_FLAGS="..." cargo build ...
#
# Cargo calls it as `rustc-sancov.sh <rustc> <arguments...>`.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../toolchain/own-crates.sh"
rustc="$1"
shift
if is_own_crate "$@"; then
    link=()
    # The fuzz targets link with the host's C compiler (libFuzzer is C++
    # built by the host's g++, against libstdc++), not with the zig linker
    # the dependencies were built for.
    [[ " $* " == *" --crate-type bin "* ]] && link=("-Clinker=${FUZZ_LINKER:-cc}")
    # shellcheck disable=SC2086 # SANCOV_FLAGS is a list of flags
    exec "$rustc" "$@" ${SANCOV_FLAGS:?rustc-sancov.sh: SANCOV_FLAGS is not set} "${link[@]}"
fi
exec "$rustc" "$@"
