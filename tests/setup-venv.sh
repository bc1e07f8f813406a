#!/usr/bin/env bash
# Create the project's Python virtual environment (.venv at the repository root)
# and install tests/requirements.txt, benches/requirements.txt and
# toolchain/requirements.txt (the zig linker of the linux64 build) into it.
# Idempotent: when .venv exists and was set up from the current requirements file,
# it only checks that the interpreter works and returns.
#
#   tests/setup-venv.sh               everything (tests/run-all.sh)
#   tests/setup-venv.sh --toolchain   only toolchain/requirements.txt (the build's zig tools)
#   tests/setup-venv.sh --first-run   what examples/run-default.sh needs: the zig
#                                     tools, fmpy, numpy and matplotlib (their pins
#                                     from tests/requirements.txt); a later call
#                                     without a flag installs the rest
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

VENV=.venv
REQ=tests/requirements.txt
BENCH_REQ=benches/requirements.txt
ZIG_REQ=toolchain/requirements.txt
mode="${1:-all}"
case "$mode" in
    all) files=("$REQ" "$BENCH_REQ" "$ZIG_REQ") ;;
    --toolchain) files=("$ZIG_REQ") ;;
    --first-run) files=("$ZIG_REQ") ;;
    *) echo "usage: $0 [--toolchain | --first-run]" >&2; exit 2 ;;
esac
# The first run's packages, with the pins of tests/requirements.txt.
first_run=()
if [[ "$mode" == --first-run ]]; then
    mapfile -t first_run < <(grep -E '^(fmpy|numpy|matplotlib)[~=<>!]' "$REQ")
    ((${#first_run[@]} == 3)) || { echo "setup-venv: fmpy, numpy and matplotlib not all pinned in $REQ" >&2; exit 1; }
fi
# One stamp per mode; the full installation satisfies every mode.
STAMP="$VENV/.requirements.sha256"
FULL_STAMP="$STAMP"
[[ "$mode" == all ]] || STAMP="$VENV/.requirements${mode#-}.sha256"
full_want="$(cat "$REQ" "$BENCH_REQ" "$ZIG_REQ" | sha256sum | cut -d' ' -f1)"
want="$( (cat "${files[@]}"; printf '%s\n' "${first_run[@]}") | sha256sum | cut -d' ' -f1)"
[[ "$mode" == all ]] && want="$full_want"

if [[ -x "$VENV/bin/python" ]] && "$VENV/bin/python" -c 'import sys' 2>/dev/null; then
    for stamp_want in "$FULL_STAMP:$full_want" "$STAMP:$want"; do
        if [[ -f "${stamp_want%%:*}" ]] && [[ "$(cat "${stamp_want%%:*}")" == "${stamp_want#*:}" ]]; then
            exit 0
        fi
    done
fi

# The interpreter's own pip can install into the venv (pip >= 22.3:
# --python), which spares a first run the venv's ensurepip (5 s, before
# cargo can start): the venv is then made without pip, and the full
# installation adds it.
system_pip=false
python3 -c 'import sys, pip; sys.exit(tuple(map(int, pip.__version__.split(".")[:2])) < (22, 3))' 2>/dev/null \
    && system_pip=true
if ! [[ -x "$VENV/bin/python" ]] || ! "$VENV/bin/python" -c 'import sys' 2>/dev/null; then
    echo "setup-venv: creating $VENV" >&2
    rm -rf "$VENV"
    if $system_pip && [[ "$mode" != all ]]; then
        python3 -m venv --without-pip "$VENV"
    else
        python3 -m venv "$VENV"
    fi
fi
if [[ "$mode" == all ]] && ! "$VENV/bin/python" -m pip --version >/dev/null 2>&1; then
    "$VENV/bin/python" -m ensurepip >/dev/null
fi
# pip_install <pip install arguments>: with the venv's pip, or the
# interpreter's for a venv made without one.
pip_install() {
    if "$VENV/bin/python" -m pip --version >/dev/null 2>&1; then
        "$VENV/bin/python" -m pip install --disable-pip-version-check -q "$@"
    else
        python3 -m pip --python "$VENV/bin/python" install --disable-pip-version-check -q "$@"
    fi
}

reqs=()
for f in "${files[@]}"; do reqs+=(-r "$f"); done
# The first run's packages without their byte-code (9 s of CPU less while
# cargo compiles; Python compiles what it imports, once).
no_compile=()
[[ "$mode" == --first-run ]] && no_compile=(--no-compile)
echo "setup-venv: installing ${files[*]}${first_run[*]:+ and ${first_run[*]}}" >&2
pip_install "${no_compile[@]}" "${reqs[@]}" "${first_run[@]}"
echo "$want" > "$STAMP"
