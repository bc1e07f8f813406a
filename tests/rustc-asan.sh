#!/usr/bin/env bash
# RUSTC_WRAPPER of tests/asan.sh: compiles the project's own crates (the
# model, the FMU core, fmi-abi, both FMI faces, the controller and the four
# cdylibs) with AddressSanitizer, on the pinned stable rustc
# (RUSTC_BOOTSTRAP=1 lets it take -Zsanitizer, as fmu-build.sh's win64 and
# aarch64 builds take -Zbuild-std), and every dependency (faer, nalgebra,
# ...) as the plain release build the tests and the FMUs already compiled.
# RUSTC_BOOTSTRAP is set here, for the instrumented crates only, so that
# cargo sees the same environment as in the normal build and reuses its
# dependencies.
#
#   RUSTC_WRAPPER=tests/rustc-asan.sh cargo build ...
#
# Cargo calls it as `rustc-asan.sh <rustc> <arguments...>`. Mixing
# instrumented and plain code is sound for ASan (the precompiled std is
# plain too): every heap block still comes from the ASan runtime's
# allocator, and the checks cover the code that handles the host's
# pointers (fmi-abi and the faces).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../toolchain/own-crates.sh"
rustc="$1"
shift
if is_own_crate "$@"; then
    link=()
    # The cdylibs link with the host's cc: the ASan runtime's symbols stay
    # undefined in them (the host preloads libasan).
    [[ " $* " == *" --crate-type cdylib "* ]] && link=(-Clinker=cc)
    RUSTC_BOOTSTRAP=1 exec "$rustc" "$@" -Zsanitizer=address "${link[@]}"
fi
exec "$rustc" "$@"
