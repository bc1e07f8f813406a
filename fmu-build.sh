#!/usr/bin/env bash
# Build the FMUs of the workspace: Tether.fmu (the model in the root crate)
# and ReelController.fmu (crates/reel-controller). Compile their FMI 2.0
# binaries (the cdylibs of crates/fmus/fmi2-*), package each with its
# modelDescription.xml and documentation (crates/packer, the same code for
# both), then check each binary's dynamic dependencies and exported FMI
# symbols.
#
# Usage: ./fmu-build.sh            (works from any directory)
# Output: target/fmu/Tether.fmu and target/fmu/ReelController.fmu (paths
# printed on the last two lines)
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")"
ROOT="$PWD"
TARGET_DIR="${CARGO_TARGET_DIR:-$ROOT/target}"

for tool in cargo readelf nm; do
    command -v "$tool" >/dev/null 2>&1 || { echo "fmu-build: '$tool' not found" >&2; exit 1; }
done

cargo build --release --lib -p fmi2-tether -p fmi2-reel-controller
cargo build --release -q -p packer
# The linear model's command-line tool (src/bin/tether-linear.rs).
cargo build --release -q -p tether-fmu --bin tether-linear

# check_so <lib.so>: only libc, libm, libgcc_s and the dynamic loader may be
# needed, and every FMI 2.0 common and co-simulation function is exported.
check_so() {
    local so="$1"
    # Only libc, libm, libgcc_s and the dynamic loader may be needed.
    needed="$(readelf -d "$so" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')"
    bad=""
    while IFS= read -r lib; do
        [ -z "$lib" ] && continue
        if ! [[ "$lib" =~ ^(libc|libm|libgcc_s)\.so\.[0-9]+$ || "$lib" =~ ^ld-linux[-a-z0-9_]*\.so\.[0-9]+$ ]]; then
            bad="$bad $lib"
        fi
    done <<< "$needed"
    if [ -n "$bad" ]; then
        echo "fmu-build: $so needs libraries besides libc/libm/libgcc_s/ld-linux:$bad" >&2
        exit 1
    fi

    # Every FMI 2.0 common and co-simulation function must be exported.
    defined="$(nm -D --defined-only "$so" | awk '{print $NF}')"
    missing=""
    for sym in fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate \
        fmi2FreeInstance fmi2SetupExperiment fmi2EnterInitializationMode \
        fmi2ExitInitializationMode fmi2Terminate fmi2Reset fmi2GetReal fmi2GetInteger \
        fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean fmi2SetString \
        fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize \
        fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative \
        fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep \
        fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus \
        fmi2GetStringStatus; do
        grep -qx "$sym" <<< "$defined" || missing="$missing $sym"
    done
    if [ -n "$missing" ]; then
        echo "fmu-build: $so does not export:$missing" >&2
        exit 1
    fi

}

# package <lib name> <FMU name>
package() {
    local so="$TARGET_DIR/release/lib$1.so" out="$ROOT/target/fmu/$2.fmu"
    [ -f "$so" ] || { echo "fmu-build: $so was not built" >&2; exit 1; }
    mkdir -p "$(dirname "$out")"
    "$TARGET_DIR/release/packer" package "$2" --so "$so" --out "$out"
    [ -f "$out" ] || { echo "fmu-build: the packer did not write $out" >&2; exit 1; }
    check_so "$so"
    echo "$out"
}

package tether_fmi2 Tether
package reel_controller_fmi2 ReelController
