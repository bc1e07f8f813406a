"""The win64 binaries of both FMUs, run under Wine, against their linux64 twins.

tests/c/fmu_run.c is one small FMI 2.0 host, compiled twice: with cc for
Linux (dlopen) and with x86_64-w64-mingw32-gcc for Windows (LoadLibrary).
Each case runs the same call sequence on binaries/linux64/<id>.so natively
and on binaries/win64/<id>.dll under Debian's wine64, and compares the
printed bit patterns of every Real output:

- the API life cycle (version, instantiate with logging, setup, initialize,
  100 steps, terminate, reset, initialize again, one step, free);
- the default experiment (DefaultExperiment of modelDescription.xml), every
  Real output at every communication point: bit-identical, or within 1e-12
  of each output's largest magnitude (reported). Both binaries are the same
  Rust code on the same SSE2 arithmetic, and the model takes sin, exp, pow,
  atan2, ... from the libm crate, not from the platform's math library
  (glibc's libm and msvcrt.dll differ in the last bit, and the tether
  amplified one such bit to 3.3e-10 over an orbit when it did: Cargo.toml,
  docs/platforms.md);
- an FMU state round trip (serialize, deserialize into a new instance, set
  back after a detour: both continue bit-identically);
- a wrong GUID: refused, with the FMU's log message naming both GUIDs. The
  same GUID (modelDescription.xml's) is accepted by both binaries.

Wine 8.0 lacks bcryptprimitives.dll (ProcessPrng, which Rust's std
imports); tests/c/bcryptprimitives_stub.c is a test-only stand-in, put
next to the host, that forwards it to advapi32's SystemFunction036. It is
never in an FMU. wine64, mingw-w64 and cc are required, never skipped:
.ci/run installs them (Debian packages wine64, gcc-mingw-w64-x86-64, gcc).
"""

from __future__ import annotations

import os
import re
import shutil
import struct
import subprocess
import time
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
C_DIR = REPO / "tests" / "c"
FMU_DIR = Path(os.environ.get("TETHER_FMU_DIR") or REPO / "target" / "fmu")
# One Wine prefix for all runs (its first start takes a while); under target/.
WINEPREFIX = REPO / "target" / "wine-prefix"
IDS = ["Tether", "ReelController"]
REL_TOL = 1e-12


def _require(tool: str, package: str, *candidates: str) -> str:
    for c in (tool, *candidates):
        path = shutil.which(c) or (c if os.path.isfile(c) and os.access(c, os.X_OK) else None)
        if path:
            return path
    raise AssertionError(f"'{tool}' is not installed: .ci/run installs the Debian package {package}")


@pytest.fixture(scope="module")
def hosts(tmp_path_factory):
    """(linux host, windows host dir, wine64, env) with both FMUs' binaries
    extracted: linux/<id>.so, win/<id>.dll next to fmu_run.exe."""
    cc = _require("cc", "gcc")
    mingw = _require("x86_64-w64-mingw32-gcc", "gcc-mingw-w64-x86-64")
    wine = _require("wine64", "wine64", "/usr/lib/wine/wine64")
    d = tmp_path_factory.mktemp("win64")
    (d / "linux").mkdir()
    (d / "win").mkdir()
    for fmu_id in IDS:
        fmu = FMU_DIR / f"{fmu_id}.fmu"
        assert fmu.is_file(), f"{fmu} does not exist: build it with ./fmu-build.sh"
        with zipfile.ZipFile(fmu) as zf:
            names = zf.namelist()
            assert f"binaries/win64/{fmu_id}.dll" in names, (
                f"{fmu} has no binaries/win64/{fmu_id}.dll: build it with ./fmu-build.sh "
                "(not --linux64-only)"
            )
            (d / "linux" / f"{fmu_id}.so").write_bytes(zf.read(f"binaries/linux64/{fmu_id}.so"))
            (d / "win" / f"{fmu_id}.dll").write_bytes(zf.read(f"binaries/win64/{fmu_id}.dll"))
    flags = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror"]
    src = str(C_DIR / "fmu_run.c")
    subprocess.run([cc, *flags, "-D_POSIX_C_SOURCE=200809L", "-o", str(d / "linux" / "fmu_run"), src, "-ldl"], check=True)
    subprocess.run([mingw, *flags, "-o", str(d / "win" / "fmu_run.exe"), src], check=True)
    subprocess.run(
        [mingw, "-O2", "-Wall", "-Werror", "-shared", "-o", str(d / "win" / "bcryptprimitives.dll"),
         str(C_DIR / "bcryptprimitives_stub.c"), "-ladvapi32"],
        check=True,
    )
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    env.update(WINEPREFIX=str(WINEPREFIX), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
    WINEPREFIX.mkdir(parents=True, exist_ok=True)
    return d, wine, env


def _run(cmd, env=None, cwd=None):
    t = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=cwd, timeout=1200)
    return p, time.perf_counter() - t


def _both(hosts, fmu_id, mode, *args):
    """Run `fmu_run MODE LIB args...` on linux64 and on win64 (Wine); return
    (linux process, windows process, linux seconds, windows seconds)."""
    d, wine, env = hosts
    lin, t_lin = _run([str(d / "linux" / "fmu_run"), mode, str(d / "linux" / f"{fmu_id}.so"), *args])
    win, t_win = _run([wine, "fmu_run.exe", mode, f"{fmu_id}.dll", *args], env=env, cwd=d / "win")
    assert lin.returncode == 0, f"linux64 {mode}: exit {lin.returncode}\n{lin.stdout[-3000:]}{lin.stderr[-3000:]}"
    assert win.returncode == 0, f"win64 {mode} under Wine: exit {win.returncode}\n{win.stdout[-3000:]}{win.stderr[-3000:]}"
    return lin, win, t_lin, t_win


def _md(fmu_id):
    with zipfile.ZipFile(FMU_DIR / f"{fmu_id}.fmu") as zf:
        return ET.fromstring(zf.read("modelDescription.xml"))


def _real_outputs(root):
    return [
        (sv.get("name"), sv.get("valueReference"))
        for sv in root.iter("ScalarVariable")
        if sv.get("causality") == "output" and sv.find("Real") is not None
    ]


def _data_lines(text):
    return [line for line in text.splitlines() if re.fullmatch(r"[0-9a-f]{16}( [0-9a-f]{16})*", line)]


def _floats(line):
    return [struct.unpack("<d", bytes.fromhex(h)[::-1])[0] for h in line.split()]


@pytest.mark.parametrize("fmu_id", IDS)
def test_life_cycle(hosts, fmu_id, record):
    root = _md(fmu_id)
    vrs = [vr for _, vr in _real_outputs(root)][:8]
    lin, win, _, t_win = _both(hosts, fmu_id, "lifecycle", root.get("guid"), *vrs)
    assert win.stdout.rstrip().endswith("ok"), win.stdout
    assert "version 2.0, types platform default" in win.stdout, win.stdout
    assert _data_lines(win.stdout) == _data_lines(lin.stdout)
    record(f"{fmu_id} life cycle under Wine [s]", f"{t_win:.1f}")


def _largest_difference(a, b, names):
    """Per output, max |x - y| over the run divided by the output's largest
    magnitude in either run (so that a zero crossing is not flagged)."""
    fa, fb = [_floats(x) for x in a], [_floats(x) for x in b]
    worst = {}
    for i, name in enumerate(["time", *names]):
        scale = max(max(abs(r[i]) for r in fa), max(abs(r[i]) for r in fb))
        d = max(abs(x[i] - y[i]) for x, y in zip(fa, fb))
        if d:
            worst[name] = d / scale if scale else float("inf")
    return worst


@pytest.mark.parametrize("fmu_id", IDS)
def test_default_experiment_matches_linux64(hosts, fmu_id, record):
    root = _md(fmu_id)
    de = root.find("DefaultExperiment")
    stop, step = de.get("stopTime"), de.get("stepSize")
    outputs = _real_outputs(root)
    names, vrs = [n for n, _ in outputs], [vr for _, vr in outputs]
    lin, win, t_lin, t_win = _both(hosts, fmu_id, "run", root.get("guid"), stop, step, *vrs)
    a, b = _data_lines(lin.stdout), _data_lines(win.stdout)
    assert len(a) == len(b) > 2, (len(a), len(b))
    record(f"{fmu_id} default experiment, {len(a)} points x {len(outputs)} outputs: linux64 [s]", f"{t_lin:.1f}")
    record(f"{fmu_id} default experiment under Wine [s]", f"{t_win:.1f}")
    if a == b:
        record(f"{fmu_id} default experiment win64 vs linux64", "bit-identical")
        return
    first = next(k for k, (x, y) in enumerate(zip(a, b)) if x != y)
    worst = _largest_difference(a, b, names)
    largest = max(worst.values())
    record(f"{fmu_id} default experiment win64 vs linux64: bit-identical up to point", first)
    record(f"{fmu_id} default experiment win64 vs linux64: largest relative difference", f"{largest:.3g}")
    assert largest <= REL_TOL, (
        f"win64 differs from linux64 by more than {REL_TOL} of an output's largest magnitude "
        f"(from point {first} on): {worst}"
    )


def test_state_round_trip(hosts):
    root = _md("Tether")
    vrs = [vr for _, vr in _real_outputs(root)]
    lin, win, _, _ = _both(hosts, "Tether", "state", root.get("guid"), "10", "30", "30", *vrs)
    line = [x for x in win.stdout.splitlines() if x.startswith("state:")]
    assert line and "new instance bit-identical, same instance bit-identical" in line[0], win.stdout
    size = re.search(r"state: (\d+) bytes", line[0]).group(1)
    assert size == re.search(r"state: (\d+) bytes", lin.stdout).group(1), "state sizes differ"


@pytest.mark.parametrize("fmu_id", IDS)
def test_wrong_guid_refused(hosts, fmu_id):
    guid = _md(fmu_id).get("guid")
    lin, win, _, _ = _both(hosts, fmu_id, "wrongguid")
    for p in (lin, win):
        assert "refused" in p.stdout, p.stdout
        assert (
            f"fmi2Instantiate: wrong GUID: expected {guid}, received "
            "{00000000-0000-0000-0000-000000000000}" in p.stdout
        ), p.stdout
