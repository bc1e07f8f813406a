#!/usr/bin/env python3
"""The project's benches for two builds side by side, in one run (issue 11:
"the benches are within 3% of before, measured in one run with both builds
side by side").

    .venv/bin/python benches/compare_builds.py [BEFORE_DIR [AFTER_DIR]] [options]
        BEFORE_DIR        FMUs of the "before" build (default /work/before-build)
        AFTER_DIR         FMUs of the "after" build (default target/fmu)
        --before-src DIR  source tree of the before build, for `cargo bench` (default /work/baseline)
        --after-src DIR   source tree of the after build (default: this checkout)
        --before-target / --after-target DIR
                          CARGO_TARGET_DIR of each side's bench build (default:
                          the before tree's own target/; for the after tree a
                          directory under $TMPDIR, so that the working build
                          directory of the checkout is not touched)
        --quick           a short run (about a minute and a half): fewer rounds,
                          no 3000-segment case, criterion with short
                          warm-up/measurement and without orbit/1000
        --slow            add the slow cases (explicit 200 segments, 10 000 segments)
        --rounds N        rounds of each Python bench (default 5, quick 3; the
                          fast default-scenario loop gets 3x as many)
        --criterion-rounds N, --warm-up-time S, --measurement-time S,
        --criterion-filter REGEX, --criterion-long S
                          (defaults 3, 0.5 s, 2 s, all ids, 20 s; quick: 2,
                          0.3 s, 0.5 s)
        --no-criterion, --no-python
        --markdown FILE, --json FILE
                          also write the table / every sample
        --limit 1.03      ratio above which a row is flagged (--strict: and
                          the exit status is 1)

How the builds are interleaved: each side's Python benches run in their own
long-lived worker process (TETHER_FMU points it at that build's Tether.fmu,
so the unchanged bench code of benches/ runs). For every bench the parent
asks A, then B, then B, then A, ... (ABBA order, so that a drift in machine
load hits both alike) and keeps the best (smallest) time of each side. The
criterion benches are built for both trees first (nothing is compiled while
timing), then each bench id is run alternately from A's and B's bench
executable with the same criterion settings (CRITERION_HOME in a temporary
directory per side, so that nothing is compared with earlier runs or
written to the trees). The table gives the median time per iteration of
criterion's samples (its estimates.json; less sensitive to a load spike than
the slope criterion prints, which is kept in --json), best of the rounds:
3 by default, 2 for a bench id whose single run takes over --criterion-long
seconds (orbit/1000: criterion runs it at least 55 times).

What is timed (all as the project's own benches time it):

- default scenario, fmpy FMU2Slave loop, instantiate .. last doStep with a
  getReal of 5 outputs after every 10 s step (benches/fmu_loop.py, the
  first line of benches/default_scenario_timing.py);
- default scenario through fmpy.simulate_fmu, unpacking included
  (default_scenario_timing.run): implicit and explicit, 20 and 200 segments;
- seed-002 Kevlar, 5000 s, 1 s steps: the FMU runs of benches/seed002_baseline.py
  (FmuRunner.run: relTol 1e-6 and 1e-8, explicit relTol 1e-6);
- the hanging line of benches/moordyn_baseline.py, FMU side (100 segments,
  100 s, relTol 3e-4, 0.1 s steps) when moordyn is importable;
- scaling (benches/scaling.py's run: one orbit at N segments, fmu_loop);
  here in the long-lived worker, not a fresh process per case, so no
  peak-memory column;
- `cargo bench --bench solver` (criterion): orbit/N, rhs/N, newton/N.

The last column flags a ratio above --limit, and "different results" when
the two builds did not compute the same thing in a Python bench (internal
steps and the last recorded value, bit for bit): then the times are not
comparable. A header line gives the CPU time other processes used during
the run; above 0.15 cores the ratios are not to be trusted.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
try:
    import fmpy  # noqa: F401
except ImportError:  # run by a Python without the project's packages: use the venv
    _venv = REPO / ".venv" / "bin" / "python"
    if _venv.exists() and sys.executable != str(_venv):
        os.execv(str(_venv), [str(_venv), *sys.argv])
    raise
BENCHES = REPO / "benches"
DEFAULT_BEFORE = Path("/work/before-build")
DEFAULT_AFTER = REPO / "target" / "fmu"
DEFAULT_BEFORE_SRC = Path("/work/baseline")

OUTPUTS5 = ["tension.A", "tension.B", "elongation", "libration.pitch", "libration.roll"]
SCALING_OUTPUTS = ["tension.A", "tension.B", "elongation"]


# ---------------------------------------------------------------------------
# The worker: one build, benches on request
# ---------------------------------------------------------------------------


def worker() -> None:
    """Serve bench requests (one JSON object a line on stdin, one answer a line).
    TETHER_FMU names the build. Anything the FMU, fmpy or a bench prints goes
    to stderr, so that stdout carries only the answers."""
    answers = os.fdopen(os.dup(1), "w", buffering=1)
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    sys.path.insert(0, str(BENCHES))
    sys.path.insert(0, str(REPO / "tests" / "python"))
    import numpy as np  # noqa: PLC0415

    import default_scenario_timing as dst  # noqa: PLC0415
    import fmu_loop  # noqa: PLC0415
    import seed002_baseline as sb  # noqa: PLC0415

    md = fmu_loop.helpers.model_description()
    default_stop = float(md.defaultExperiment.stopTime)
    seed_runner = None

    def bits(x):
        return np.float64(x).view(np.uint64).item()

    def run(req):
        nonlocal seed_runner
        kind = req["kind"]
        if kind == "loop":
            stop = req.get("stop") or default_stop
            wall, rows, steps = fmu_loop.run(req.get("sv", {}), stop, req.get("dt", 10.0), req["outputs"])
            return wall, [int(steps)] + [bits(x) for x in rows[-1]]
        if kind == "simulate":
            wall, r = dst.run(req.get("sv", {}), 1)
            return wall, [len(r), bits(r["tension.B"][-1])]
        if kind == "seed002":
            if seed_runner is None:
                seed_runner = sb.FmuRunner()
            sv = {**sb.lm.Case.seed002("kevlar").fmu_start_values(), **req.get("sv", {})}
            rec, hist = seed_runner.run(sv, req.get("t_end", 5000.0))
            return rec["wall"], [rec["steps"], rec["rejected"], bits(hist[-1])]
        if kind == "moordyn":
            import moordyn_baseline as mb  # noqa: PLC0415

            r = mb.fmu_run(req["segments"], req["t_end"], req["rel_tol"], req["h"])
            return r["wall"], [bits(r["tension"][-1])]
        raise ValueError(kind)

    try:
        for line in sys.stdin:
            req = json.loads(line)
            try:
                if req["kind"] == "probe":
                    answer = {"ok": True, "fmu": str(fmu_loop.helpers.FMU_PATH), "guid": md.guid}
                    if req.get("module"):
                        __import__(req["module"])
                else:
                    wall, check = run(req)
                    answer = {"ok": True, "wall": wall, "check": check}
            except Exception as exc:  # noqa: BLE001
                answer = {"ok": False, "error": f"{type(exc).__name__}: {exc}"}
            answers.write(json.dumps(answer) + "\n")
    finally:
        if seed_runner is not None:
            seed_runner.close()


class Worker:
    def __init__(self, label: str, fmu: Path):
        env = dict(os.environ, TETHER_FMU=str(fmu), PYTHONDONTWRITEBYTECODE="1")
        self.label = label
        self.proc = subprocess.Popen([sys.executable, str(Path(__file__).resolve()), "--worker"], env=env,
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)

    def ask(self, req: dict) -> dict:
        self.proc.stdin.write(json.dumps(req) + "\n")
        self.proc.stdin.flush()
        line = self.proc.stdout.readline()
        if not line:
            raise RuntimeError(f"the {self.label} worker died (exit {self.proc.wait()})")
        return json.loads(line)

    def close(self):
        try:
            self.proc.stdin.close()
            self.proc.wait(timeout=30)
        except Exception:  # noqa: BLE001
            self.proc.kill()


def python_benches(args) -> list[tuple[str, dict, int]]:
    """(label, request, rounds)"""
    r = args.rounds
    fast = 3 * r
    out = [
        ("default scenario, FMU2Slave loop (20 seg, one orbit, 10 s steps)", {"kind": "loop", "outputs": OUTPUTS5}, fast),
        ("default, simulate_fmu, implicit, 20 seg", {"kind": "simulate", "sv": {}}, r),
        ("default, simulate_fmu, explicit, 20 seg", {"kind": "simulate", "sv": {"solver.method": 2}}, r),
        ("default, simulate_fmu, implicit, 200 seg", {"kind": "simulate", "sv": {"tether.segments": 200}}, r),
    ]
    if args.slow:
        out.append(("default, simulate_fmu, explicit, 200 seg",
                    {"kind": "simulate", "sv": {"solver.method": 2, "tether.segments": 200}}, 2))
    out += [
        ("seed-002 Kevlar 5000 s, FMU relTol 1e-6", {"kind": "seed002", "sv": {"solver.relTol": 1e-6}}, r),
        ("seed-002 Kevlar 5000 s, FMU relTol 1e-8", {"kind": "seed002", "sv": {"solver.relTol": 1e-8}}, r),
        ("seed-002 Kevlar 5000 s, FMU explicit relTol 1e-6", {"kind": "seed002", "sv": {"solver.method": 2}}, r),
        ("hanging line (moordyn_baseline FMU side), 100 seg, 100 s, relTol 3e-4",
         {"kind": "moordyn", "segments": 100, "t_end": 100.0, "rel_tol": 3e-4, "h": 0.1, "needs": "moordyn_baseline"}, r),
    ]
    sizes = [100, 300, 1000] + ([] if args.quick else [3000]) + ([10000] if args.slow else [])
    for n in sizes:
        rounds = r if n <= 1000 else max(2, r // 2)
        out.append((f"scaling, one orbit, {n} seg", {"kind": "loop", "sv": {"tether.segments": n}, "stop": 5431.0,
                                                     "outputs": SCALING_OUTPUTS}, rounds))
    return out


def run_python(args, before_fmu: Path, after_fmu: Path, log) -> list[dict]:
    workers = [Worker("before", before_fmu), Worker("after", after_fmu)]
    rows = []
    try:
        for w in workers:
            p = w.ask({"kind": "probe"})
            if not p["ok"]:
                raise RuntimeError(f"{w.label} worker: {p['error']}")
            log(f"  {w.label}: {p['fmu']} ({p['guid']})")
            w.ask({"kind": "loop", "outputs": OUTPUTS5})  # warm-up, untimed
        for label, req, rounds in python_benches(args):
            needs = req.pop("needs", None)
            if needs:
                probe = [w.ask({"kind": "probe", "module": needs}) for w in workers]
                if not all(p["ok"] for p in probe):
                    log(f"  skipped {label}: {next(p['error'] for p in probe if not p['ok'])}")
                    continue
            samples = {"before": [], "after": []}
            checks = {"before": None, "after": None}
            error = None
            for k in range(rounds):
                order = workers if k % 2 == 0 else workers[::-1]
                for w in order:
                    a = w.ask(req)
                    if not a["ok"]:
                        error = f"{w.label}: {a['error']}"
                        break
                    samples[w.label].append(a["wall"])
                    checks[w.label] = a["check"]
                if error:
                    break
            row = {"bench": label, "kind": "python", "rounds": rounds, "samples": samples, "error": error,
                   "same": checks["before"] == checks["after"] if not error else None}
            if not error:
                row["before"], row["after"] = min(samples["before"]), min(samples["after"])
            rows.append(row)
            log(f"  {label}: " + (f"{fmt_time(row['before'])} / {fmt_time(row['after'])}" if not error else error))
    finally:
        for w in workers:
            w.close()
    return rows


# ---------------------------------------------------------------------------
# criterion
# ---------------------------------------------------------------------------

UNITS = {"ps": 1e-12, "ns": 1e-9, "µs": 1e-6, "us": 1e-6, "ms": 1e-3, "s": 1.0}
TIME_RE = re.compile(r"^(?:(\S+)\s+)?time:\s+\[([\d.]+)\s*(\S+)\s+([\d.]+)\s*(\S+)\s+([\d.]+)\s*(\S+)\]")


def build_bench(src: Path, target: Path | None, log) -> Path:
    """`cargo bench --bench solver --no-run` in src; the bench executable."""
    env = dict(os.environ)
    if target is not None:
        env["CARGO_TARGET_DIR"] = str(target)
    cmd = ["cargo", "bench", "--bench", "solver", "--no-run", "--message-format=json-render-diagnostics"]
    log(f"  building the criterion bench in {src}" + (f" (CARGO_TARGET_DIR={target})" if target else ""))
    t0 = time.perf_counter()
    p = subprocess.run(cmd, cwd=src, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"cargo bench --no-run failed in {src}:\n{p.stderr[-3000:]}")
    exe = None
    for line in p.stdout.splitlines():
        try:
            msg = json.loads(line)
        except json.JSONDecodeError:
            continue
        if msg.get("reason") == "compiler-artifact" and msg.get("executable") and \
                "bench" in msg.get("target", {}).get("kind", []) and msg["target"].get("name") == "solver":
            exe = Path(msg["executable"])
    if exe is None:
        raise RuntimeError(f"no bench executable named solver in the cargo output of {src}")
    log(f"    {exe} ({time.perf_counter() - t0:.0f} s)")
    return exe


def list_benches(exe: Path, src: Path) -> list[str]:
    p = subprocess.run([str(exe), "--bench", "--list"], cwd=src, capture_output=True, text=True, check=True)
    return [line.rsplit(":", 1)[0] for line in p.stdout.splitlines() if line.endswith(": benchmark")]


def run_criterion_one(exe: Path, src: Path, home: Path, bench: str, args) -> dict:
    """One criterion run of one bench id: {"printed": the time criterion prints
    (its slope or mean estimate), "median": the median time per iteration of
    its samples (from estimates.json; robust to short load spikes), "wall"}."""
    cmd = [str(exe), "--bench", "--noplot", "--warm-up-time", str(args.warm_up_time),
           "--measurement-time", str(args.measurement_time), "--exact", bench]
    env = dict(os.environ, CRITERION_HOME=str(home))
    shutil.rmtree(home / bench, ignore_errors=True)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, cwd=src, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        raise RuntimeError(f"{exe} {bench}: exit {p.returncode}\n{p.stderr[-2000:]}")
    printed, name = None, None
    for line in p.stdout.splitlines():
        m = TIME_RE.match(line.strip())
        if m:
            if (m.group(1) or name) == bench:
                printed = float(m.group(4)) * UNITS[m.group(5)]
        elif line.strip() and not line.startswith(" "):
            name = line.strip()
    if printed is None:
        raise RuntimeError(f"no criterion time for {bench} in:\n{p.stdout[-2000:]}")
    median = printed
    try:
        est = json.loads((home / bench / "new" / "estimates.json").read_text())
        median = est["median"]["point_estimate"] * 1e-9
    except (OSError, KeyError, ValueError):
        pass
    return {"printed": printed, "median": median, "wall": wall}


# ---------------------------------------------------------------------------
# Report
# ---------------------------------------------------------------------------


def fmt_time(s: float) -> str:
    if s >= 1.0:
        return f"{s:.3f} s"
    if s >= 1e-3:
        return f"{s * 1e3:.2f} ms"
    if s >= 1e-6:
        return f"{s * 1e6:.2f} µs"
    return f"{s * 1e9:.1f} ns"


def cpu_snapshot():
    """(busy CPU seconds of the whole machine, CPU seconds of this process and
    its waited-for children) now, to tell how much other work ran meanwhile."""
    try:
        with open("/proc/stat") as f:
            fields = [int(x) for x in f.readline().split()[1:]]
        idle = fields[3] + (fields[4] if len(fields) > 4 else 0)
        busy = (sum(fields[:8]) - idle) / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError):
        busy = float("nan")
    t = os.times()
    return busy, t.user + t.system + t.children_user + t.children_system


def git_head(src: Path) -> str:
    try:
        head = subprocess.run(["git", "-C", str(src), "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(src), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        return head + (" + uncommitted changes" if dirty else "")
    except Exception:  # noqa: BLE001
        return "?"


def table(rows, limit) -> str:
    lines = ["| bench | before | after | after/before | |", "|---|---|---|---|---|"]
    for r in rows:
        if r["error"]:
            lines.append(f"| {r['bench']} | | | | error: {r['error'][:120]} |")
            continue
        ratio = r["after"] / r["before"]
        flag = [] if ratio <= limit else [f"**> {limit:g}**"]
        if r["same"] is False:
            flag.append("different results")
        lines.append(f"| {r['bench']} | {fmt_time(r['before'])} | {fmt_time(r['after'])} | {ratio:.3f} | {' '.join(flag)} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("before", nargs="?", type=Path, default=DEFAULT_BEFORE)
    ap.add_argument("after", nargs="?", type=Path, default=DEFAULT_AFTER)
    ap.add_argument("--before-src", type=Path, default=DEFAULT_BEFORE_SRC)
    ap.add_argument("--after-src", type=Path, default=REPO)
    ap.add_argument("--before-target", type=Path, default=None)
    ap.add_argument("--after-target", type=Path, default=None)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--slow", action="store_true")
    ap.add_argument("--rounds", type=int, default=None)
    ap.add_argument("--criterion-rounds", type=int, default=None)
    ap.add_argument("--warm-up-time", type=float, default=None)
    ap.add_argument("--measurement-time", type=float, default=None)
    ap.add_argument("--criterion-filter", default=None)
    ap.add_argument("--criterion-long", type=float, default=20.0,
                    help="a bench id whose one run takes longer [s] gets at most 2 rounds")
    ap.add_argument("--no-criterion", action="store_true")
    ap.add_argument("--no-python", action="store_true")
    ap.add_argument("--markdown", type=Path, default=None)
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--limit", type=float, default=1.03)
    ap.add_argument("--strict", action="store_true")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        worker()
        return 0
    q = args.quick
    args.rounds = args.rounds or (3 if q else 5)
    args.criterion_rounds = args.criterion_rounds or (2 if q else 3)
    args.warm_up_time = args.warm_up_time if args.warm_up_time is not None else (0.3 if q else 0.5)
    args.measurement_time = args.measurement_time if args.measurement_time is not None else (0.5 if q else 2.0)

    def log(msg):
        print(msg, file=sys.stderr, flush=True)

    fmus = {label: d / "Tether.fmu" for label, d in (("before", args.before), ("after", args.after))}
    if not args.no_python:
        for label, f in fmus.items():
            if not f.is_file():
                print(f"{f} is missing ({label})", file=sys.stderr)
                return 2
    t0 = time.perf_counter()
    load0 = os.getloadavg()
    cpu0 = cpu_snapshot()
    rows, notes = [], []
    crit, crit_rows, crit_notes = None, [], []
    if not args.no_criterion:
        # built before any timing, timed after the Python benches
        log("criterion: building both benches first")
        try:
            crit = run_criterion_prepare(args, log)
        except Exception as exc:  # noqa: BLE001
            crit_notes = [f"criterion skipped: {str(exc).strip()[:1500]}"]
            log("  " + crit_notes[-1])
    if not args.no_python:
        log(f"Python benches, {args.rounds} rounds (ABBA)")
        rows += run_python(args, fmus["before"], fmus["after"], log)
    if not args.no_criterion:
        if crit is not None:
            log(f"criterion, {args.criterion_rounds} round(s), warm-up {args.warm_up_time} s, measurement {args.measurement_time} s")
            crit_rows, more = crit()
            crit_notes += more
        rows += crit_rows
        notes += crit_notes
    load1 = os.getloadavg()
    cpu1 = cpu_snapshot()
    # CPU used by other processes while this ran, in cores on average
    foreign = max(0.0, ((cpu1[0] - cpu0[0]) - (cpu1[1] - cpu0[1])) / (time.perf_counter() - t0))

    def side(label, fmu_dir, src):
        parts = [] if args.no_python else [f"{fmu_dir / 'Tether.fmu'}"]
        if not args.no_criterion:
            parts.append(f"criterion from {src} ({git_head(src)})")
        return f"{label}: " + ", ".join(parts)

    settings = [] if args.no_python else [f"best of {args.rounds} rounds (Python; 3x as many for the loop)"]
    if not args.no_criterion:
        settings.append(f"{args.criterion_rounds} criterion round(s) at {args.warm_up_time} s warm-up / "
                        f"{args.measurement_time} s measurement")
    header = [
        side("before", args.before, args.before_src),
        side("after ", args.after, args.after_src),
        f"{os.cpu_count()} CPUs, {platform.processor() or platform.machine()}, Python {platform.python_version()}; "
        f"load average {load0[0]:.2f} at the start, {load1[0]:.2f} at the end; {time.perf_counter() - t0:.0f} s in all; "
        f"{'quick; ' if q else ''}" + ", ".join(settings),
    ]
    header.append(f"other processes used {foreign:.2f} CPU cores on average during the run"
                  + (" -- the machine was busy: rerun on a quiet machine before trusting the ratios"
                     if foreign > 0.15 else ""))
    text = "\n".join(header) + "\n\n" + table(rows, args.limit) + "\n"
    if notes:
        text += "\n" + "\n".join(f"- {n}" for n in notes) + "\n"
    print(text)
    if args.markdown:
        args.markdown.write_text(text)
    if args.json:
        args.json.write_text(json.dumps({"header": header, "rows": rows, "notes": notes}, indent=1) + "\n")
    slow = [r for r in rows if not r["error"] and r["after"] / r["before"] > args.limit]
    broken = [r for r in rows if r["error"]]
    if slow:
        print(f"{len(slow)} bench(es) above {args.limit:g}x: {', '.join(r['bench'] for r in slow)}", file=sys.stderr)
    if broken:
        return 1
    return 1 if (args.strict and slow) else 0


def run_criterion_prepare(args, log):
    """Build both criterion benches now; return a callable that times them."""
    before_target = args.before_target
    after_target = args.after_target or Path(tempfile.gettempdir()) / "tether-fmu-bench-target" / \
        re.sub(r"[^A-Za-z0-9]+", "_", str(args.after_src.resolve())).strip("_")
    built = {}
    for label, src, target in (("before", args.before_src, before_target), ("after", args.after_src, after_target)):
        built[label] = (build_bench(src, target, log), src)

    def timed():
        return criterion_rows(args, built, log)

    return timed


def criterion_rows(args, exes, log):
    notes = []
    ids = {label: list_benches(exe, src) for label, (exe, src) in exes.items()}
    shared = [b for b in ids["before"] if b in ids["after"]]
    for a, b in (("before", "after"), ("after", "before")):
        only = [x for x in ids[a] if x not in ids[b]]
        if only:
            notes.append(f"criterion: only in {a}: {', '.join(only)}")
    if args.criterion_filter:
        shared = [b for b in shared if re.search(args.criterion_filter, b)]
    elif args.quick:
        shared = [b for b in shared if b != "orbit/1000"]
        notes.append("criterion --quick: orbit/1000 left out (criterion needs 55 runs of it at any setting)")
    homes = {label: Path(tempfile.mkdtemp(prefix=f"criterion-{label}-")) for label in exes}
    rows = []
    try:
        for bench in shared:
            samples = {"before": [], "after": []}
            error = None
            rounds, k = args.criterion_rounds, 0
            while k < rounds:
                order = ["before", "after"] if k % 2 == 0 else ["after", "before"]
                for label in order:
                    exe, src = exes[label]
                    try:
                        samples[label].append(run_criterion_one(exe, src, homes[label], bench, args))
                    except Exception as exc:  # noqa: BLE001
                        error = f"{label}: {exc}"
                        break
                if error:
                    break
                if k == 0 and samples["before"][0]["wall"] > args.criterion_long and rounds > 2:
                    rounds = 2  # criterion's minimum of 55 iterations makes one run long (orbit/1000)
                k += 1
            row = {"bench": f"criterion {bench} (median)", "kind": "criterion", "rounds": rounds,
                   "samples": samples, "error": error, "same": None}
            if not error:
                row["before"] = min(x["median"] for x in samples["before"])
                row["after"] = min(x["median"] for x in samples["after"])
                row["printed"] = {lb: min(x["printed"] for x in samples[lb]) for lb in samples}
            rows.append(row)
            log(f"  criterion {bench}: " + (f"{fmt_time(row['before'])} / {fmt_time(row['after'])}" if not error else error))
    finally:
        for h in homes.values():
            shutil.rmtree(h, ignore_errors=True)
    return rows, notes


if __name__ == "__main__":
    sys.exit(main())
