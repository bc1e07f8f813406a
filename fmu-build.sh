#!/usr/bin/env bash
# Build the FMUs of the workspace: Tether.fmu (the model in the root crate)
# and ReelController.fmu (crates/reel-controller) for FMI 2.0, and the same two
# models for FMI 3.0 as Tether-fmi3.fmu and ReelController-fmi3.fmu. Each has
# its binaries:
#
#   FMI 2.0                    FMI 3.0
#   binaries/linux64/<id>.so   binaries/x86_64-linux/<id>.so
#       cargo-zigbuild, --target x86_64-unknown-linux-gnu.2.17: loads on every
#       glibc since 2.17 (RHEL 7/8, Ubuntu 20.04, ...)
#   binaries/win64/<id>.dll    binaries/x86_64-windows/<id>.dll
#       Debian's rustc-web 1.96 with -Zbuild-std, linked by mingw-w64
#       (x86_64-pc-windows-gnu)
#   (none: FMI 2.0 has no      binaries/aarch64-linux/<id>.so
#    name for it)                  Debian's rustc-web 1.96 with -Zbuild-std,
#                                  linked by zig through cargo-zigbuild,
#                                  --target aarch64-unknown-linux-gnu.2.17
#
# It installs what it needs when missing: the zig tools (pinned, from PyPI) into
# the project's .venv, and the Debian packages of the Windows build (apt-get, as
# root or through sudo). Then it packages each FMU with its modelDescription.xml,
# documentation and documentation/build-info.txt (which compiler built which
# binary, from which sources), and checks each binary: linux64 and aarch64 need
# no GLIBC_ symbol newer than 2.17 and only libraries of the allow-list; win64 imports only
# Windows system DLLs; both export every function of their FMI version.
# docs/platforms.md has the details.
#
# Usage: ./fmu-build.sh                 linux64, win64 and aarch64 (works from any directory)
#        ./fmu-build.sh --linux64-only  (or FMU_PLATFORMS=linux64) all four FMUs, linux64 only
#        ./fmu-build.sh --quick         Tether.fmu (FMI 2.0) alone, linux64 only: what
#                                       examples/run-default.sh needs
# Output: target/fmu/Tether.fmu, target/fmu/ReelController.fmu,
# target/fmu/Tether-fmi3.fmu and target/fmu/ReelController-fmi3.fmu (paths
# printed on the last four lines)
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")"
ROOT="$PWD"
TARGET_DIR="${CARGO_TARGET_DIR:-$ROOT/target}"

PLATFORMS="${FMU_PLATFORMS:-linux64 win64 aarch64}"
quick=false
case "${1:-}" in
    --linux64-only) PLATFORMS=linux64 ;;
    --quick) PLATFORMS=linux64; quick=true ;;
    "") ;;
    *) echo "usage: $0 [--linux64-only | --quick]" >&2; exit 2 ;;
esac
win64=false
[[ " $PLATFORMS " == *" win64 "* ]] && win64=true
aarch64=false
[[ " $PLATFORMS " == *" aarch64 "* ]] && aarch64=true

# ---- pinned toolchains ------------------------------------------------------
# linux64: toolchain/linux64-cargo.sh (the machine's rustup toolchain, linked
# by zig through cargo-zigbuild; it holds those pins and installs the zig tools).
LINUX64_CARGO="$ROOT/toolchain/linux64-cargo.sh"
eval "$("$LINUX64_CARGO" --env)"   # LINUX_TARGET, GLIBC_BASELINE
# win64: Debian bookworm's rustc-web/cargo-web (security updates keep 1.96.x)
# with its std sources (rust-web-src), and mingw-w64's gcc as the linker.
RUSTC_WIN=1.96
WIN_RUSTC=/usr/bin/rustc
WIN_CARGO=/usr/bin/cargo
WIN_TARGET=x86_64-pc-windows-gnu
WIN_LINKER=x86_64-w64-mingw32-gcc
WIN_OBJDUMP=x86_64-w64-mingw32-objdump
WIN_STRIP=x86_64-w64-mingw32-strip
WIN_APT=(rustc-web cargo-web rust-web-src gcc-mingw-w64-x86-64)
# aarch64-linux (the FMI 3.0 FMUs only: FMI 2.0 has no platform name for it):
# the same Debian rustc and std sources, linked by zig through cargo-zigbuild
# (the linux64 build's pins) against glibc 2.17, the first with aarch64.
A64_TARGET=aarch64-unknown-linux-gnu
A64_APT=(rustc-web cargo-web rust-web-src)

say() { echo "fmu-build: $*" >&2; }
die() { say "$*"; exit 1; }

for tool in cargo rustc readelf nm objdump python3 git sha256sum; do
    command -v "$tool" >/dev/null 2>&1 || die "'$tool' not found"
done

# ---- install what is missing --------------------------------------------------
if $win64 || $aarch64; then
    missing=()
    [[ -x "$WIN_RUSTC" && "$("$WIN_RUSTC" --version)" == "rustc $RUSTC_WIN."* ]] || missing+=(rustc-web)
    [[ -x "$WIN_CARGO" ]] || missing+=(cargo-web)
    [[ -f /usr/lib/rustlib/src/rust/library/Cargo.lock ]] || missing+=(rust-web-src)
    if $win64; then
        for tool in "$WIN_LINKER" "$WIN_OBJDUMP" "$WIN_STRIP"; do
            command -v "$tool" >/dev/null 2>&1 || missing+=(gcc-mingw-w64-x86-64)
        done
    fi
    if ((${#missing[@]})); then
        sudo=""
        [[ "$(id -u)" == 0 ]] || sudo=sudo
        apt=("${A64_APT[@]}")
        $win64 && apt=("${WIN_APT[@]}")
        say "installing Debian packages for the win64/aarch64 builds: ${apt[*]}"
        $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
        $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${apt[@]}" >/dev/null
    fi
    [[ "$("$WIN_RUSTC" --version)" == "rustc $RUSTC_WIN."* ]] \
        || die "the win64 and aarch64 builds are pinned to Debian's rustc $RUSTC_WIN (rustc-web), found '$("$WIN_RUSTC" --version)'"
fi

# ---- the sources ---------------------------------------------------------------
# A hash of every tracked file that goes into a binary, taken before the first
# and after the last compilation: both binaries come from the same sources.
source_sha() {
    git ls-files -z -- Cargo.toml Cargo.lock src crates modelDescription assets \
        | LC_ALL=C sort -z | xargs -0 sha256sum | sha256sum | cut -c1-16
}
sources="$(source_sha)"

# ---- compile ---------------------------------------------------------------------
# linux64: the four cdylibs, the packer (which runs here) and the linear
# model's command-line tool (src/bin/tether-linear.rs), in one cargo run for
# the same target: one feature set for all of them, so that the model is
# compiled once (three runs with three feature sets of fmu-core, when the zip
# writing was one of its features, compiled it three times: 50 s each on two
# busy cores).
t0=$SECONDS
LIBS=(-p fmi2-tether -p fmi2-reel-controller -p fmi3-tether -p fmi3-reel-controller -p fmi2-network -p fmi3-network)
if $quick; then
    # Tether.fmu's cdylib and the packer only: three cdylibs and the
    # tether-linear binary fewer to compile and link.
    "$LINUX64_CARGO" zigbuild --release -p fmi2-tether -p packer --lib --bin packer
else
    # With the network FMUs' generic binaries and their generator
    # (tether-network); the network crate's "sparse" faer is then the one
    # `cargo test --workspace` builds too.
    "$LINUX64_CARGO" zigbuild --release "${LIBS[@]}" -p packer -p tether-fmu -p tether-network -p network-packer --lib --bin packer --bin tether-linear --bin tether-network
fi
say "linux64 compiled in $((SECONDS - t0)) s"
LINUX_OUT="$TARGET_DIR/$LINUX_TARGET/release"

WIN_TARGET_DIR="$TARGET_DIR/win64"
WIN_OUT="$WIN_TARGET_DIR/$WIN_TARGET/release"
A64_TARGET_DIR="$TARGET_DIR/aarch64"
A64_OUT="$A64_TARGET_DIR/$A64_TARGET/release"
A64_LOG="$TARGET_DIR/fmu-build-aarch64.log"
# aarch64 compiles in the background beside win64 (both compile std and
# every dependency with Debian's rustc: together 450 s from cold on two
# cores, one after the other 520 s); its output goes to $A64_LOG.
a64_pid=""
if $aarch64; then
    mkdir -p "$TARGET_DIR"
    # Its own target dir (a std built from source). cargo-zigbuild runs
    # $CARGO, and zig from the venv that linux64-cargo.sh provisioned.
    ( t0=$SECONDS
      PATH="$ROOT/.venv/bin:$PATH" RUSTC_BOOTSTRAP=1 RUSTC="$WIN_RUSTC" CARGO="$WIN_CARGO" \
          cargo-zigbuild zigbuild --locked --release --lib -p fmi3-tether -p fmi3-reel-controller -p fmi3-network \
          -Zbuild-std=std,panic_unwind --target "$A64_TARGET.$GLIBC_BASELINE" --target-dir "$A64_TARGET_DIR"
      echo "aarch64 compiled in $((SECONDS - t0)) s" ) >"$A64_LOG" 2>&1 &
    a64_pid=$!
fi
if $win64; then
    t0=$SECONDS
    # Its own target dir: a second compiler, and a std built from source.
    # --no-insert-timestamp: the PE header's link time would differ per build.
    # The single-precision gemm kernels optimised, as before: mingw's linker
    # keeps them in the DLLs, and unoptimised they doubled Tether.dll (the
    # workspace's Cargo.toml compiles them at opt-level 0 for the zig-linked
    # binaries, which drop them).
    f32_kernels=()
    for k in nano-gemm-f32 nano-gemm-c32 gemm-f32 gemm-c32; do
        f32_kernels+=(--config "profile.release.package.$k.opt-level=3")
    done
    RUSTC_BOOTSTRAP=1 RUSTC="$WIN_RUSTC" \
        CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER="$WIN_LINKER" \
        CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUSTFLAGS="-C link-arg=-Wl,--no-insert-timestamp" \
        "$WIN_CARGO" build --locked --release --lib "${LIBS[@]}" "${f32_kernels[@]}" \
        -Zbuild-std=std,panic_unwind --target "$WIN_TARGET" --target-dir "$WIN_TARGET_DIR" \
        || { [[ -z "$a64_pid" ]] || kill "$a64_pid" 2>/dev/null; die "the win64 build failed"; }
    say "win64 compiled in $((SECONDS - t0)) s"
    # The packaged DLLs have no COFF symbol table (a quarter smaller; its
    # mangled names hash the checkout's path, so an unstripped DLL differs
    # between checkouts). SOURCE_DATE_EPOCH=0: strip would stamp the PE
    # header with the current time.
    mkdir -p "$WIN_OUT/stripped"
    for lib in tether_fmi2 reel_controller_fmi2 tether_fmi3 reel_controller_fmi3 network_fmi2 network_fmi3; do
        SOURCE_DATE_EPOCH=0 "$WIN_STRIP" --strip-all -o "$WIN_OUT/stripped/$lib.dll" "$WIN_OUT/$lib.dll"
    done
fi
if [[ -n "$a64_pid" ]]; then
    if ! wait "$a64_pid"; then
        tail -n 40 "$A64_LOG" >&2
        die "the aarch64 build failed (log: $A64_LOG)"
    fi
    say "$(tail -n 1 "$A64_LOG")"
fi

[[ "$(source_sha)" == "$sources" ]] || die "the sources changed during the build: build again"

# ---- checks ------------------------------------------------------------------------
# What each binary must export: its face's function table
# (fmi2::EXPORTED_SYMBOLS, fmi3::exports::EXPORTED_SYMBOLS), as the packer
# prints it; the same table generates the exported functions.
FMI2_FUNCTIONS="$("$LINUX_OUT/packer" exports --fmi 2)" || die "packer exports --fmi 2 failed"
FMI3_FUNCTIONS="$("$LINUX_OUT/packer" exports --fmi 3)" || die "packer exports --fmi 3 failed"

# missing_exports <binary> <exported names, one a line>: fails naming what is
# missing of the functions of the binary's FMI version ($FMI_FUNCTIONS).
missing_exports() {
    local missing=""
    for sym in $FMI_FUNCTIONS; do
        grep -qx "$sym" <<< "$2" || missing="$missing $sym"
    done
    [[ -z "$missing" ]] || die "$1 does not export:$missing"
}

# check_so <lib.so>: NEEDED only libc, libm, libpthread, libdl, libgcc_s and
# the dynamic loader; no GLIBC_ symbol version newer than the baseline; every
# FMI 2.0 function exported. Prints one summary line.
check_so() {
    local so="$1" needed bad="" glibc
    needed="$(readelf -d "$so" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')"
    while IFS= read -r lib; do
        [[ -z "$lib" ]] && continue
        if ! [[ "$lib" =~ ^(libc|libm|libpthread|libdl|libgcc_s)\.so\.[0-9]+$ || "$lib" =~ ^ld-linux[-a-z0-9_]*\.so\.[0-9]+$ ]]; then
            bad="$bad $lib"
        fi
    done <<< "$needed"
    [[ -z "$bad" ]] || die "$so needs libraries besides libc/libm/libpthread/libdl/libgcc_s/ld-linux:$bad"
    glibc="$(objdump -T "$so" | grep -o 'GLIBC_[0-9][0-9.]*' | sed 's/GLIBC_//' | sort -uV | tail -1)"
    [[ -n "$glibc" ]] || die "$so has no GLIBC_ symbol versions: not a glibc build?"
    [[ "$(printf '%s\n%s\n' "$glibc" "$GLIBC_BASELINE" | sort -V | tail -1)" == "$GLIBC_BASELINE" ]] \
        || die "$so needs GLIBC_$glibc, newer than the baseline $GLIBC_BASELINE"
    # Every undefined symbol is weak or versioned (a glibc one): an
    # unversioned one (__sanitizer_cov_*, from a build of fuzz/smoke.sh,
    # which shares target/) would fail at dlopen.
    bad="$(nm -D --undefined-only "$so" | awk '$1 == "U" && $2 !~ /@/ {print $2}' | head -5 | tr '\n' ' ')"
    [[ -z "$bad" ]] || die "$so has undefined symbols no system library defines: $bad(an instrumented build?)"
    missing_exports "$so" "$(nm -D --defined-only "$so" | awk '{print $NF}')"
    echo "newest GLIBC_$glibc; NEEDED $(echo $needed)"
}

# check_dll <lib.dll>: imports only Windows system DLLs (none of mingw's
# runtime: libgcc_s_seh, libwinpthread, libstdc++), exports every FMI 2.0
# function. Prints one summary line.
WIN_SYSTEM_DLLS="kernel32.dll ntdll.dll msvcrt.dll advapi32.dll bcryptprimitives.dll
    bcrypt.dll ws2_32.dll userenv.dll shell32.dll ole32.dll user32.dll secur32.dll
    synchronization.dll api-ms-win-core-synch-l1-2-0.dll"
check_dll() {
    local dll="$1" dump imports bad=""
    dump="$("$WIN_OBJDUMP" -p "$dll")"
    imports="$(sed -n 's/^\s*DLL Name: //p' <<< "$dump")"
    while IFS= read -r lib; do
        [[ -z "$lib" ]] && continue
        [[ " $(echo $WIN_SYSTEM_DLLS) " == *" ${lib,,} "* ]] || bad="$bad $lib"
    done <<< "$imports"
    [[ -z "$bad" ]] || die "$dll imports DLLs that are not Windows system DLLs:$bad"
    missing_exports "$dll" "$(sed -n '/\[Ordinal\/Name Pointer\] Table/,/^$/s/^\s*\[ *[0-9]*\] //p' <<< "$dump")"
    echo "imports $(echo $imports)"
}

# ---- build information, package ----------------------------------------------------------
git_rev="$(git rev-parse HEAD 2>/dev/null || echo unknown)"
git diff --quiet HEAD -- Cargo.toml Cargo.lock src crates modelDescription assets 2>/dev/null \
    || git_rev="$git_rev with local changes"
linux_compiler="$("$LINUX64_CARGO" --describe)"
if $aarch64; then
    a64_compiler="$("$WIN_RUSTC" --version) (Debian rustc-web $(dpkg-query -W -f '${Version}' rustc-web 2>/dev/null || echo '?')), -Zbuild-std=std,panic_unwind --target $A64_TARGET.$GLIBC_BASELINE, linked by $("$LINUX64_CARGO" --describe | sed 's/.*(rustup), //; s/, --target.*//')"
fi
if $win64; then
    win_compiler="$("$WIN_RUSTC" --version) (Debian rustc-web $(dpkg-query -W -f '${Version}' rustc-web 2>/dev/null || echo '?')), -Zbuild-std=std,panic_unwind --target $WIN_TARGET, linker $("$WIN_LINKER" --version | sed -n 1p)"
fi

mkdir -p "$ROOT/target/fmu"
# The linear model's command-line tool, beside the FMUs (docs/linear-analysis.md).
$quick || cp "$LINUX_OUT/tether-linear" "$ROOT/target/fmu/tether-linear"
# package <lib name> <modelIdentifier> <FMI version 2|3>: target/fmu/<id>.fmu
# for FMI 2.0, target/fmu/<id>-fmi3.fmu for FMI 3.0.
package() {
    local so="$LINUX_OUT/lib$1.so" dll="$WIN_OUT/stripped/$1.dll" id="$2" fmi="$3"
    local name="$id" linux_dir=linux64 win_dir=win64
    if [[ "$fmi" == 3 ]]; then
        name="$id-fmi3" linux_dir=x86_64-linux win_dir=x86_64-windows
        FMI_FUNCTIONS="$FMI3_FUNCTIONS"
    else
        FMI_FUNCTIONS="$FMI2_FUNCTIONS"
    fi
    local out="$ROOT/target/fmu/$name.fmu" info="$TARGET_DIR/fmu-build-info-$name.txt"
    local dll_args=() so_check dll_check a64="$A64_OUT/lib$1.so"
    [[ -f "$so" ]] || die "$so was not built"
    so_check="$(check_so "$so")"
    {
        echo "$name.fmu (FMI $fmi.0): built by fmu-build.sh"
        echo "sources: git $git_rev, source tree sha256 $sources (the same for every binary)"
        echo "binaries/$linux_dir/$id.so: $linux_compiler; $so_check"
    } > "$info"
    if $win64; then
        [[ -f "$dll" ]] || die "$dll was not built"
        dll_check="$(check_dll "$dll")"
        echo "binaries/$win_dir/$id.dll: $win_compiler; $dll_check" >> "$info"
        dll_args=(--dll "$dll")
    fi
    if $aarch64 && [[ "$fmi" == 3 ]]; then
        [[ -f "$a64" ]] || die "$a64 was not built"
        echo "binaries/aarch64-linux/$id.so: $a64_compiler; $(check_so "$a64")" >> "$info"
        dll_args+=(--aarch64-so "$a64")
    fi
    sed 's/^/fmu-build: /' "$info" >&2
    "$LINUX_OUT/packer" package "$id" --fmi "$fmi" --so "$so" "${dll_args[@]}" --build-info "$info" --out "$out"
    [[ -f "$out" ]] || die "the packer did not write $out"
    echo "$out"
}

package tether_fmi2 Tether 2
$quick && exit 0
package reel_controller_fmi2 ReelController 2
package tether_fmi3 Tether 3
package reel_controller_fmi3 ReelController 3

# The network FMUs' generic binaries, checked as the FMUs' are, beside
# their generator: target/fmu/tether-network FILE.toml --name ID writes
# ID.fmu and ID-fmi3.fmu from them (docs/network-fmu.md).
NET="$ROOT/target/fmu/network-binaries"
rm -rf "$NET"
# stage <built binary> <platform folder> <extension> <FMI version>
stage() {
    [[ -f "$1" ]] || die "$1 was not built"
    mkdir -p "$NET/$2"
    FMI_FUNCTIONS="$FMI2_FUNCTIONS"
    [[ "$4" == 3 ]] && FMI_FUNCTIONS="$FMI3_FUNCTIONS"
    if [[ "$3" == so ]]; then
        say "network-binaries/$2/network.so: $(check_so "$1")"
    else
        say "network-binaries/$2/network.dll: $(check_dll "$1")"
    fi
    cp "$1" "$NET/$2/network.$3"
}
stage "$LINUX_OUT/libnetwork_fmi2.so" linux64 so 2
stage "$LINUX_OUT/libnetwork_fmi3.so" x86_64-linux so 3
if $win64; then
    stage "$WIN_OUT/stripped/network_fmi2.dll" win64 dll 2
    stage "$WIN_OUT/stripped/network_fmi3.dll" x86_64-windows dll 3
fi
$aarch64 && stage "$A64_OUT/libnetwork_fmi3.so" aarch64-linux so 3
cp "$LINUX_OUT/tether-network" "$ROOT/target/fmu/tether-network"
echo "$ROOT/target/fmu/tether-network"
