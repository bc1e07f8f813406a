"""The misuse suite (issue 5, "never crash the host"): about 2500 cases of
wrong calls of Tether.so's FMI 2.0 C ABI, generated systematically from the
call table of the co-simulation state machine, the functions' pointer
arguments, the model description's variable list and the supported ranges
of docs/variables.md. The cases live in misuse_host.py (see its docstrings
for what each category checks and expects).

The cases run in worker processes (misuse_host.py as a script), one case
after another; the worker prints a line before and after each. A worker
that dies (segfault, abort, an AddressSanitizer report) or goes silent for
MISUSE_TIMEOUT seconds in a case is killed, that case is counted as a crash
or a hang, and a new worker carries on after it. So a crash is a failed
test with the case's name, never a dead pytest.

Environment (tests/asan.sh sets them to run the suites on ASan builds):
  MISUSE_SO       the shared library to drive (default: the packaged FMU's);
                  test_misuse_controller.py and test_misuse_fmi3.py read
                  MISUSE_CONTROLLER_SO, MISUSE_FMI3_TETHER_SO and
                  MISUSE_FMI3_CONTROLLER_SO (library_or)
  MISUSE_PRELOAD  LD_PRELOAD for the workers (the ASan runtime), in every
                  suite (worker_env)
  MISUSE_TIMEOUT  seconds a case may take (default 30)
The counts by category are printed and written to
target/results/misuse_summary.json.
"""

from __future__ import annotations

import collections
import json
import os
import select
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

import helpers
import misuse_host

REPO = Path(__file__).resolve().parents[2]
WORKER = Path(misuse_host.__file__)
VARIABLES_MD = REPO / "docs" / "variables.md"
TIMEOUT = float(os.environ.get("MISUSE_TIMEOUT", "30"))

# The case names, from the checked-in model description (identical to the
# packaged one: test_validation.py checks it) so they exist at collection.
CASE_NAMES = list(misuse_host.Cases(misuse_host.Model(helpers.CHECKED_IN_MD, VARIABLES_MD)).cases)


def _category(name):
    return name.split("/", 1)[0]


def library_or(variable, packaged):
    """The shared library a suite drives: the environment's `variable` when
    set (tests/asan.sh: an ASan build), else `packaged` (the FMU's)."""
    return os.environ.get(variable) or str(packaged)


def worker_env():
    """The workers' environment: with MISUSE_PRELOAD, that library (the ASan
    runtime) preloaded, and Python's allocator on malloc so that ASan sees
    every host buffer."""
    env = dict(os.environ)
    if os.environ.get("MISUSE_PRELOAD"):
        env["LD_PRELOAD"] = os.environ["MISUSE_PRELOAD"]
        env["PYTHONMALLOC"] = "malloc"  # so that ASan sees every buffer
    return env


def run_cases(names, so, md, variables_md, env, timeout=TIMEOUT, worker=WORKER):
    """Run `names` in worker processes (`worker`: misuse_host.py, or
    misuse_host3.py for the FMI 3.0 binaries); returns {name: {"outcome":
    "ok" | "failed" | "crash" | "hang", "detail": str}}."""
    results: dict[str, dict] = {}
    with tempfile.TemporaryDirectory(prefix="misuse-") as tmp:
        case_file = Path(tmp, "cases.txt")
        case_file.write_text("\n".join(names) + "\n")
        start = 0
        while start < len(names):
            err_path = Path(tmp, f"stderr-{start}.txt")
            with open(err_path, "wb") as err:
                proc = subprocess.Popen(
                    [sys.executable, str(worker), str(so), str(md), str(variables_md), str(case_file), str(start)],
                    stdout=subprocess.PIPE, stderr=err, env=env,
                )
                current, pending, done = None, b"", False
                deadline = time.monotonic() + timeout + 30  # start-up
                fd = proc.stdout.fileno()
                while True:
                    *lines, pending = pending.split(b"\n")
                    for line in lines:
                        rec = json.loads(line)
                        if "begin" in rec:
                            current = rec["begin"]
                            deadline = time.monotonic() + timeout
                        elif "case" in rec:
                            results[rec["case"]] = {"outcome": "ok" if rec["ok"] else "failed", "detail": rec["detail"],
                                                    "seconds": rec["seconds"]}
                            current = None
                            start = names.index(rec["case"]) + 1
                        elif rec.get("done"):
                            done = True
                    if done:
                        break
                    ready, _, _ = select.select([fd], [], [], max(0.0, deadline - time.monotonic()))
                    if not ready:
                        proc.kill()
                        proc.wait()
                        outcome = "hang"
                        break
                    chunk = os.read(fd, 1 << 16)
                    if not chunk:
                        proc.wait()
                        outcome = "crash"
                        break
                    pending += chunk
                if done:
                    proc.wait()
                    break
            stderr = err_path.read_bytes().decode("utf-8", "replace")[-6000:]
            name = current if current is not None else names[start]
            detail = (f"worker {'timed out after ' + str(timeout) + ' s' if outcome == 'hang' else 'died'} "
                      f"(exit {proc.returncode}) in this case; stderr:\n{stderr}")
            results[name] = {"outcome": outcome, "detail": detail, "seconds": None}
            start = names.index(name) + 1
    return results


@pytest.fixture(scope="module")
def outcomes(unzipped):
    so = library_or("MISUSE_SO", helpers.shared_library())
    env = worker_env()
    t0 = time.perf_counter()
    results = run_cases(CASE_NAMES, so, unzipped / "modelDescription.xml", VARIABLES_MD, env)
    seconds = time.perf_counter() - t0

    by_cat: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
    for name in CASE_NAMES:
        by_cat[_category(name)][results.get(name, {"outcome": "not run"})["outcome"]] += 1
    summary = {
        "library": so,
        "seconds": round(seconds, 1),
        "cases": len(CASE_NAMES),
        "by_category": {c: dict(n, total=sum(n.values())) for c, n in sorted(by_cat.items())},
        "crashes": sorted(n for n, r in results.items() if r["outcome"] == "crash"),
        "hangs": sorted(n for n, r in results.items() if r["outcome"] == "hang"),
        "failed": sorted(n for n, r in results.items() if r["outcome"] == "failed"),
        "slowest": sorted(((r["seconds"], n) for n, r in results.items() if r["seconds"] is not None),
                          reverse=True)[:5],
    }
    lines = [f"misuse suite: {len(CASE_NAMES)} cases in {seconds:.1f} s on {so}"]
    for c, n in sorted(by_cat.items()):
        lines.append(f"  {c:<18} {sum(n.values()):>5}  " + ", ".join(f"{k} {v}" for k, v in sorted(n.items())))
    lines.append(f"  crashes {len(summary['crashes'])}, hangs {len(summary['hangs'])}, failed {len(summary['failed'])}")
    lines.append("  slowest: " + ", ".join(f"{n} {t:.2f} s" for t, n in summary["slowest"]))
    print("\n".join(lines))
    helpers.RESULTS.mkdir(parents=True, exist_ok=True)
    (helpers.RESULTS / "misuse_summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    problems = {n: r for n, r in results.items() if r["outcome"] != "ok"}
    (helpers.RESULTS / "misuse_problems.json").write_text(json.dumps(problems, indent=1) + "\n")
    return results, summary


def test_no_crash_no_hang_and_enough_cases(outcomes, record):
    results, summary = outcomes
    record("cases", summary["cases"])
    record("by category", ", ".join(f"{c} {n['total']}" for c, n in summary["by_category"].items()))
    record("crashes", len(summary["crashes"]))
    record("hangs", len(summary["hangs"]))
    record("failed", len(summary["failed"]))
    record("seconds", summary["seconds"])
    record("slowest case", f"{summary['slowest'][0][1]} {summary['slowest'][0][0]:.2f} s")
    assert len(CASE_NAMES) >= 200, f"only {len(CASE_NAMES)} cases"
    assert set(results) == set(CASE_NAMES), f"cases not run: {sorted(set(CASE_NAMES) - set(results))[:20]}"
    assert not summary["crashes"], f"{len(summary['crashes'])} cases crashed the host: {summary['crashes'][:20]}"
    assert not summary["hangs"], f"{len(summary['hangs'])} cases hung: {summary['hangs'][:20]}"


@pytest.mark.parametrize("case", CASE_NAMES)
def test_misuse(outcomes, case):
    results, _ = outcomes
    r = results.get(case)
    assert r is not None, f"{case} did not run"
    assert r["outcome"] == "ok", f"{case}: {r['outcome']}\n{r['detail']}"


def test_the_runner_counts_crashes_hangs_and_failures_and_goes_on(unzipped):
    """The worker protocol itself: a segfault and a hang are counted against
    their case, and the cases after them still run."""
    names = ["self-test/segfault", "state/fmi2DoStep@StepComplete", "self-test/hang",
             "self-test/failed", "nvr0/fmi2GetReal@StepComplete"]
    env = dict(os.environ, MISUSE_SELFTEST="1")
    env.pop("LD_PRELOAD", None)
    so = str(helpers.shared_library())
    results = run_cases(names, so, unzipped / "modelDescription.xml", VARIABLES_MD, env, timeout=3)
    got = {n: r["outcome"] for n, r in results.items()}
    assert got == {"self-test/segfault": "crash", "state/fmi2DoStep@StepComplete": "ok", "self-test/hang": "hang",
                   "self-test/failed": "failed", "nvr0/fmi2GetReal@StepComplete": "ok"}, results
    assert "Segmentation fault" in results["self-test/segfault"]["detail"], results["self-test/segfault"]
