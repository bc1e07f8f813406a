#!/usr/bin/env bash
# CI smoke run of the fuzz targets (see docs/fuzzing.md):
# builds the targets, and runs each one
# for FUZZ_SMOKE_SECONDS (default 20) on a scratch copy of its committed
# corpus (fuzz/corpus/<target>, left untouched). Fails on any crash, panic,
# sanitizer report, leak or out-of-memory, and on a corpus input that fails
# or takes over 60 s. New slow inputs found while mutating are reported,
# not failures: some in-range parameter sets legitimately cost minutes.
#
#   fuzz/smoke.sh                       # all targets, 20 s each
#   FUZZ_SMOKE_SECONDS=5 fuzz/smoke.sh parameters
#
# Toolchain: `cargo +nightly fuzz` (cargo-fuzz, installed if missing) when
# rustup has a nightly toolchain, with AddressSanitizer. Without one (this
# project's CI machines have a single stable toolchain and cannot download
# another), it makes cargo-fuzz's `-s none` build with the stable toolchain and
# plain cargo, and no sanitizer: the coverage-guided search and every Rust
# check (panics, overflow checks, bounds) stay; only ASan's checks of the
# unsafe FFI code are lost.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

seconds="${FUZZ_SMOKE_SECONDS:-20}"
targets=("$@")
if ((${#targets[@]} == 0)); then
    targets=(fmi_calls fmi3_calls state_bytes parameters topology)
fi

now() { date +%s; }
t0="$(now)"

toolchains="$(rustup toolchain list 2>/dev/null || true)"
if grep -q '^nightly' <<< "$toolchains"; then
    nightly=true
else
    nightly=false
    echo "fuzz/smoke.sh: no nightly toolchain; stable toolchain, no sanitizer" >&2
fi

if $nightly; then
    # cargo-fuzz, with AddressSanitizer.
    if ! cargo fuzz --version >/dev/null 2>&1; then
        echo "fuzz/smoke.sh: installing cargo-fuzz" >&2
        cargo install --locked cargo-fuzz --version 0.13.2
    fi
    t_install="$(now)"
    fuzz_build=(cargo +nightly fuzz build --target-dir target/smoke-asan)
    # fuzz_run <target> <libFuzzer arguments...>
    fuzz_run() { local t="$1"; shift; cargo +nightly fuzz run --target-dir target/smoke-asan "$t" -- "$@"; }
else
    # The build `cargo fuzz build -s none --codegen-units 4` makes (cargo-fuzz
    # 0.13.2, src/project.rs: its RUSTFLAGS, --release with line tables, the
    # explicit --target), without installing cargo-fuzz (a 50 s compile on CI's
    # fresh machine); the targets' main is libfuzzer-sys's, so they run as
    # plain executables with libFuzzer's arguments, as cargo fuzz run does.
    # Differences, all for the build time on CI's 2 cores (issue 13):
    # - the instrumentation (and --cfg fuzzing) goes on the project's own
    #   crates only (rustc-sancov.sh, a RUSTC_WRAPPER), debug assertions and
    #   line tables too (fuzz/Cargo.toml's per-package profile); the coverage
    #   the search follows is the project's;
    # - the dependencies (faer, nalgebra, ...) are plain release code, built
    #   with the main workspace's profile and linux64 toolchain
    #   (toolchain/linux64-cargo.sh) in its target dir, so that after
    #   `cargo test` (tests/run-all.sh) only the project's crates and
    #   libFuzzer are compiled: about 40 s instead of 160 s;
    # - four codegen units instead of cargo-fuzz's one.
    # The dependencies are therefore compiled as for the shipped binaries;
    # libFuzzer is compiled by the host's g++ and the targets linked by the
    # host's cc (rustc-sancov.sh adds -Clinker for them), so that zig does not
    # have to build its libc++ first (60 s on a fresh machine).
    t_install="$(now)"
    sancov="-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4"
    sancov+=" -Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table"
    sancov+=" -Cllvm-args=-sanitizer-coverage-trace-compares --cfg fuzzing"
    sancov+=" -Cllvm-args=-simplifycfg-branch-fold-threshold=0 -Cllvm-args=-sanitizer-coverage-stack-depth"
    host="$(../toolchain/linux64-cargo.sh --env | sed -n 's/^LINUX_TARGET=\([^ ]*\).*/\1/p')"
    fuzz_build=(env RUSTC_WRAPPER="$PWD/rustc-sancov.sh" SANCOV_FLAGS="$sancov" "CXX_${host//-/_}=g++"
        ../toolchain/linux64-cargo.sh build --release --manifest-path Cargo.toml --target-dir ../target --bins)
    fuzz_run() { local t="$1"; shift; "../target/$host/release/$t" "$@"; }
fi

if (($# == 0)); then
    # Every target in one cargo invocation.
    "${fuzz_build[@]}"
else
    for t in "${targets[@]}"; do
        "${fuzz_build[@]}" --bin "$t"
    done
fi
if ! $nightly; then
    # The FMU crates are cdylibs too, and a cdylib's file name has no hash:
    # this build wrote its instrumented libtether_fmi2.so and
    # libtether_fmi3.so over the main workspace's in ../target. Removing
    # them makes the next ./fmu-build.sh link its own again (which would
    # otherwise package these, and fail its undefined-symbol check).
    for lib in tether_fmi2 tether_fmi3; do
        rm -f "../target/$host/release/lib$lib.so" "../target/$host/release/deps/lib$lib.so"
    done
fi
t_build="$(now)"

scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

# smoke_one <target>: replays the target's corpus, then fuzzes it; its output
# goes to $scratch/<target>.out, its verdict is its exit status.
smoke_one() {
    local t="$1"
    mkdir -p "$scratch/$t" "$scratch/artifacts/$t"
    if [[ -d "corpus/$t" ]]; then
        cp -r "corpus/$t/." "$scratch/$t/"
    fi
    # Structured targets: long inputs at once (a full parameter set is a few
    # hundred bytes); state_bytes keeps libFuzzer's default (its inputs are
    # whole states of up to 8 kB); topology's are network files, whose seeds
    # are up to 5 kB, grown from them at libFuzzer's pace.
    local len_opts=()
    case "$t" in
        state_bytes) ;;
        topology) len_opts=(-max_len=8192) ;;
        *) len_opts=(-len_control=0 -max_len=2048) ;;
    esac
    echo "==> $t: replay the $(ls "$scratch/$t" | wc -l) corpus inputs, then fuzz for ${seconds} s"
    # 1. The committed corpus, strictly: every input must pass, and fast
    #    (the corpus holds no input slower than 0.3 s).
    if ! fuzz_run "$t" "$scratch/$t" \
        -runs=0 -timeout=60 -rss_limit_mb=4096 "${len_opts[@]}" \
        -artifact_prefix="$scratch/artifacts/$t/" >"$scratch/$t.replay.log" 2>&1; then
        tail -n 60 "$scratch/$t.replay.log"
        return 1
    fi
    # 2. Mutations, in fork mode so that a slow-but-bounded input (a stiff
    #    corner of the parameter space can cost minutes per step, see
    #    docs/fuzzing.md) is reported, not a failure: any crash, panic, sanitizer
    #    report, leak or out-of-memory fails.
    fuzz_run "$t" "$scratch/$t" \
        -fork=1 -ignore_timeouts=1 -max_total_time="$seconds" -timeout=60 -rss_limit_mb=4096 \
        "${len_opts[@]}" -artifact_prefix="$scratch/artifacts/$t/" >"$scratch/$t.log" 2>&1 || true
    local totals
    totals="$(grep -oE 'oom/timeout/crash: [0-9]+/[0-9]+/[0-9]+' "$scratch/$t.log" | tail -n 1)"
    if [[ -z "$totals" ]] || grep -qE 'panicked at|Sanitizer|deadly signal|out-of-memory|crash-[0-9a-f]{40}' "$scratch/$t.log" \
        || ! [[ "$totals" =~ ^oom/timeout/crash:\ 0/[0-9]+/0$ ]]; then
        tail -n 60 "$scratch/$t.log"
        return 1
    fi
    grep -E '^#[0-9]+: cov' "$scratch/$t.log" | tail -n 1
    echo "$t: $totals (timeouts are slow inputs, reported, not failures)"
}

# The targets run side by side: a fork-mode libFuzzer keeps one core busy,
# so one after another they would leave the second core idle.
pids=()
for t in "${targets[@]}"; do
    smoke_one "$t" >"$scratch/$t.out" 2>&1 &
    pids+=($!)
done
failed=()
for i in "${!targets[@]}"; do
    t="${targets[$i]}"
    if wait "${pids[$i]}"; then
        cat "$scratch/$t.out"
    else
        cat "$scratch/$t.out" >&2
        mkdir -p "artifacts/$t"
        cp "$scratch/artifacts/$t/"* "artifacts/$t/" 2>/dev/null || true
        echo "fuzz/smoke.sh: $t FAILED; the input is in fuzz/artifacts/$t/" >&2
        failed+=("$t")
    fi
done
t_run="$(now)"
echo "fuzz smoke: install $((t_install - t0)) s, build $((t_build - t_install)) s, run $((t_run - t_build)) s"
((${#failed[@]} == 0))
