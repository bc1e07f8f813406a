# Sourced by the RUSTC_WRAPPERs that instrument only the project's own
# crates (tests/rustc-asan.sh: AddressSanitizer; fuzz/rustc-sancov.sh:
# libFuzzer's coverage), so that every dependency (faer, nalgebra, ...) is
# the plain release build the tests and the FMUs already compiled.

# is_own_crate <rustc arguments...>: true when rustc is compiling one of
# this repository's crates (its source lies here; the registry's are under
# $CARGO_HOME), and not a build script (those run on the build machine,
# plain).
is_own_crate() {
    local root crate="" source="" prev="" arg
    root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
    for arg in "$@"; do
        [[ "$prev" == "--crate-name" ]] && crate="$arg"
        [[ -z "$source" && "$arg" == *.rs ]] && source="$arg"
        prev="$arg"
    done
    [[ -n "$source" && "$crate" != build_script_* ]] || return 1
    [[ "$(realpath -m "$source")" == "$root"/* ]]
}
