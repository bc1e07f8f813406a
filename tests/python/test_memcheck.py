"""valgrind memcheck over 1000 FMI life cycles of the packaged Tether.fmu.

tests/c/fmu_cycles.c is a plain C host (libc + libdl only) that dlopens
Tether.so and runs N cycles of instantiate, setupExperiment, initialization,
doStep, getReal, get/serialize/deserialize/set/free FMU state, terminate and
freeInstance; every 10th cycle also runs with logging on, makes a misuse call
that must return an error (doStep before initialization) and an fmi2Reset.

The host is compiled with the system C compiler and run under valgrind. Pass
criteria: exit code 0 (the host checks every status), 0 bytes definitely or
indirectly lost, 0 errors (invalid reads/writes, uninitialised values, bad
frees). valgrind and cc are required, never skipped: .ci/run installs them.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import time
from pathlib import Path

import helpers

REPO = Path(__file__).resolve().parents[2]
HOST_SOURCE = REPO / "tests" / "c" / "fmu_cycles.c"

CYCLES = 1000
# Few segments keep the physics cheap: under valgrind the run costs ~25 s.
SEGMENTS = 4
OUTPUTS = ["tension.A", "tension.B", "elongation"]


def _require(tool: str) -> str:
    path = shutil.which(tool)
    if path is None:
        raise AssertionError(
            f"'{tool}' is not installed: the memory check needs it "
            "(.ci/run installs the Debian packages valgrind and gcc)"
        )
    return path


def _lost(log: str, kind: str) -> int:
    """Bytes valgrind reports as `kind` lost; 0 when it says that all heap
    blocks were freed (it then prints no LEAK SUMMARY)."""
    m = re.search(rf"{kind} lost: ([\d,]+) bytes", log)
    if m:
        return int(m.group(1).replace(",", ""))
    if "All heap blocks were freed -- no leaks are possible" in log:
        return 0
    raise AssertionError(f"no '{kind} lost' line in the valgrind output:\n{log[-3000:]}")


def test_valgrind_memcheck_1000_cycles(tmp_path, record):
    cc = _require("cc")
    valgrind = _require("valgrind")
    so = helpers.shared_library()
    unzip = helpers.unzipdir()
    md = helpers.model_description()
    vars_ = helpers.variables()

    exe = tmp_path / "fmu_cycles"
    build = subprocess.run(
        [cc, "-std=c99", "-D_POSIX_C_SOURCE=200809L", "-g", "-O1", "-Wall", "-Wextra",
         "-o", str(exe), str(HOST_SOURCE), "-ldl"],
        capture_output=True, text=True,
    )
    assert build.returncode == 0, f"compiling {HOST_SOURCE} failed:\n{build.stderr}"

    log_file = tmp_path / "valgrind.log"
    args = [
        str(so),
        md.guid,
        (unzip / "resources").as_uri(),
        str(CYCLES),
        str(vars_["tether.segments"].valueReference),
        str(SEGMENTS),
        *[str(vars_[name].valueReference) for name in OUTPUTS],
    ]
    t0 = time.perf_counter()
    run = subprocess.run(
        [valgrind, "--leak-check=full", "--errors-for-leak-kinds=definite,indirect",
         "--error-exitcode=99", "--num-callers=40", f"--log-file={log_file}", str(exe), *args],
        capture_output=True, text=True, timeout=900,
    )
    seconds = time.perf_counter() - t0
    log = log_file.read_text(errors="replace") if log_file.exists() else ""
    print(run.stdout.strip())
    print(f"valgrind run: {seconds:.1f} s")
    print("\n".join(line for line in log.splitlines() if "SUMMARY" in line or "lost:" in line
                    or "in use at exit" in line or "total heap usage" in line
                    or "All heap blocks" in line))

    assert run.returncode == 0, (
        f"fmu_cycles under valgrind exited with {run.returncode} (99 = valgrind found errors)\n"
        f"stdout: {run.stdout}\nstderr: {run.stderr}\nvalgrind log (tail):\n{log[-8000:]}"
    )
    m = re.search(r"cycles=(\d+) steps=(\d+) resets=(\d+) misuse_calls=(\d+) messages=(\d+)",
                  run.stdout)
    assert m, f"unexpected host output: {run.stdout!r}"
    cycles, steps, resets, misuse, messages = map(int, m.groups())
    assert cycles == CYCLES

    definitely = _lost(log, "definitely")
    indirectly = _lost(log, "indirectly")
    errors = re.search(r"ERROR SUMMARY: ([\d,]+) errors", log)
    assert errors, f"no ERROR SUMMARY in the valgrind output:\n{log[-3000:]}"
    n_errors = int(errors.group(1).replace(",", ""))
    heap = re.search(r"total heap usage: ([\d,]+) allocs, ([\d,]+) frees", log)

    record("cycles", cycles)
    record("doSteps", steps)
    record("resets", resets)
    record("misuse calls (error status expected)", misuse)
    record("log messages formatted", messages)
    record("valgrind seconds", f"{seconds:.1f}")
    record("definitely lost bytes", definitely)
    record("indirectly lost bytes", indirectly)
    record("valgrind errors", n_errors)
    if heap:
        record("heap allocs", heap.group(1))
        record("heap frees", heap.group(2))

    assert definitely == 0, f"definitely lost: {definitely} bytes\n{log[-8000:]}"
    assert indirectly == 0, f"indirectly lost: {indirectly} bytes\n{log[-8000:]}"
    assert n_errors == 0, f"ERROR SUMMARY: {n_errors} errors\n{log[-8000:]}"
