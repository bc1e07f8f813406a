#!/usr/bin/env bash
# Run a cargo command for the FMUs' linux64 binaries: the machine's rustup
# toolchain, linked by zig through cargo-zigbuild against the glibc 2.17
# baseline (docs/platforms.md). Installs the zig tools pinned in
# toolchain/requirements.txt into the project's .venv when they are missing.
#
#   toolchain/linux64-cargo.sh zigbuild --release --lib -p fmi2-tether
#   toolchain/linux64-cargo.sh test --workspace --release
#   toolchain/linux64-cargo.sh --describe    # one line: which compiler and linker
#   toolchain/linux64-cargo.sh --env         # LINUX_TARGET=... GLIBC_BASELINE=... (for eval)
#
# tests/run-all.sh runs `cargo test` through it, so that ./fmu-build.sh then
# finds every crate of the shipped binaries compiled (the linker is part of
# cargo's fingerprint: a plain `cargo test` would leave fmu-build.sh to
# compile them all again). Output: target/x86_64-unknown-linux-gnu/release.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$ROOT/.venv"
RUSTC_LINUX=1.95.0
REQUIREMENTS="$ROOT/toolchain/requirements.txt"
pin() { sed -n "s/^$1==\(.*\)$/\1/p" "$REQUIREMENTS"; }
ZIGLANG="$(pin ziglang)"
CARGO_ZIGBUILD="$(pin cargo-zigbuild)"
LINUX_TARGET=x86_64-unknown-linux-gnu
GLIBC_BASELINE=2.17

say() { echo "linux64-cargo: $*" >&2; }

if [[ "${1:-}" == "--env" ]]; then
    echo "LINUX_TARGET=$LINUX_TARGET GLIBC_BASELINE=$GLIBC_BASELINE"
    exit 0
fi
if [[ "${1:-}" == "--describe" ]]; then
    echo "$(rustc --version) (rustup), cargo-zigbuild $CARGO_ZIGBUILD, zig $ZIGLANG (PyPI ziglang), --target $LINUX_TARGET.$GLIBC_BASELINE"
    exit 0
fi
(($# >= 1)) || { say "usage: $0 <cargo-zigbuild subcommand> [args] | --describe | --env"; exit 2; }

rustc_linux="$(rustc --version)"
[[ "$rustc_linux" == "rustc $RUSTC_LINUX "* ]] || [[ -n "${FMU_BUILD_ANY_RUSTC:-}" ]] || {
    say "the linux64 build is pinned to rustc $RUSTC_LINUX, found '$rustc_linux' (FMU_BUILD_ANY_RUSTC=1 builds anyway)"
    exit 1
}

zig_tools_ok() {
    "$VENV/bin/python" - "$ZIGLANG" "$CARGO_ZIGBUILD" 2>/dev/null <<'PY'
import sys, importlib.metadata as m
sys.exit(not (m.version("ziglang") == sys.argv[1] and m.version("cargo-zigbuild") == sys.argv[2]))
PY
}
if ! [[ -x "$VENV/bin/python" ]] || ! zig_tools_ok; then
    [[ -x "$VENV/bin/python" ]] || { say "creating $VENV"; python3 -m venv "$VENV"; }
    say "installing $REQUIREMENTS into $VENV"
    "$VENV/bin/python" -m pip install --disable-pip-version-check -q -r "$REQUIREMENTS"
fi
# cargo-zigbuild runs `python3 -m ziglang` when there is no zig: the venv's.
export PATH="$VENV/bin:$PATH"

sub="$1"
shift
exec cargo-zigbuild "$sub" --target "$LINUX_TARGET.$GLIBC_BASELINE" "$@"
