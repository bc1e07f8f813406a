#!/usr/bin/env bash
# Build Tether.fmu: compile the cdylib, package it with modelDescription.xml
# (src/bin/package.rs -> fmi2::package::write_fmu), then check the binary's
# dynamic dependencies and exported FMI symbols.
#
# Usage: ./fmu-build.sh            (works from any directory)
# Output: target/fmu/Tether.fmu (path printed on the last line)
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")"
ROOT="$PWD"
TARGET_DIR="${CARGO_TARGET_DIR:-$ROOT/target}"
SO="$TARGET_DIR/release/libtether_fmu.so"
OUT="$ROOT/target/fmu/Tether.fmu"

for tool in cargo readelf nm; do
    command -v "$tool" >/dev/null 2>&1 || { echo "fmu-build: '$tool' not found" >&2; exit 1; }
done

cargo build --release --lib -p tether-fmu
[ -f "$SO" ] || { echo "fmu-build: $SO was not built" >&2; exit 1; }

mkdir -p "$(dirname "$OUT")"
cargo run --release -p tether-fmu --bin package -- --so "$SO" --out "$OUT"
[ -f "$OUT" ] || { echo "fmu-build: the packer did not write $OUT" >&2; exit 1; }

# Only libc, libm, libgcc_s and the dynamic loader may be needed.
needed="$(readelf -d "$SO" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')"
bad=""
while IFS= read -r lib; do
    [ -z "$lib" ] && continue
    if ! [[ "$lib" =~ ^(libc|libm|libgcc_s)\.so\.[0-9]+$ || "$lib" =~ ^ld-linux[-a-z0-9_]*\.so\.[0-9]+$ ]]; then
        bad="$bad $lib"
    fi
done <<< "$needed"
if [ -n "$bad" ]; then
    echo "fmu-build: $SO needs libraries besides libc/libm/libgcc_s/ld-linux:$bad" >&2
    exit 1
fi

# Every FMI 2.0 common and co-simulation function must be exported.
defined="$(nm -D --defined-only "$SO" | awk '{print $NF}')"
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
    echo "fmu-build: $SO does not export:$missing" >&2
    exit 1
fi

echo "$OUT"
