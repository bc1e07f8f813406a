#!/usr/bin/env bash
# Create the project's Python virtual environment (.venv at the repository root)
# and install tests/requirements.txt, benches/requirements.txt and
# toolchain/requirements.txt (the zig linker of the linux64 build) into it.
# Idempotent: when .venv exists and was set up from the current requirements file,
# it only checks that the interpreter works and returns.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

VENV=.venv
REQ=tests/requirements.txt
BENCH_REQ=benches/requirements.txt
ZIG_REQ=toolchain/requirements.txt
STAMP="$VENV/.requirements.sha256"
want="$(cat "$REQ" "$BENCH_REQ" "$ZIG_REQ" | sha256sum | cut -d' ' -f1)"

if [[ -x "$VENV/bin/python" ]] && "$VENV/bin/python" -c 'import sys' 2>/dev/null \
    && [[ -f "$STAMP" ]] && [[ "$(cat "$STAMP")" == "$want" ]]; then
    exit 0
fi

if ! [[ -x "$VENV/bin/python" ]] || ! "$VENV/bin/python" -c 'import sys' 2>/dev/null; then
    echo "setup-venv: creating $VENV" >&2
    rm -rf "$VENV"
    python3 -m venv "$VENV"
fi

echo "setup-venv: installing $REQ, $BENCH_REQ and $ZIG_REQ" >&2
"$VENV/bin/python" -m pip install --disable-pip-version-check -q -r "$REQ" -r "$BENCH_REQ" -r "$ZIG_REQ"
echo "$want" > "$STAMP"
