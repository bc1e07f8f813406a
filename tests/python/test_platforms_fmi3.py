"""The other platforms' binaries of the FMI 3.0 FMUs against their
x86_64-linux twins (issue 15).

tests/c/fmi3_run.c is one small FMI 3.0 host, compiled for each platform:
with cc for x86_64-linux (dlopen), with x86_64-w64-mingw32-gcc for
x86_64-windows (run under Debian's wine64), with zig cc (the venv's
ziglang, the linker of the aarch64 binaries) for aarch64-linux (run under
qemu-aarch64 with Debian's arm64 glibc, libc6-arm64-cross). Each case runs the same call
sequence on binaries/x86_64-linux/<id>.so natively and on the other
platform's binary, and compares the printed bit patterns of every Float64
output, the arrays element by element:

- the API life cycle (version, instantiate with logging, initialize, 100
  steps, terminate, reset, initialize again, one step, free);
- the default experiment (DefaultExperiment of modelDescription.xml), every
  Float64 output at every communication point: bit-identical, or within
  1e-12 of each output's largest magnitude (reported), as
  test_win64.py allows the FMI 2.0 binaries;
- an FMU state round trip (serialize, deserialize into a new instance, set
  back after a detour: both continue bit-identically), and the same state
  size on both;
- a wrong instantiation token: refused with the FMU's message.

Wine needs tests/c/bcryptprimitives_stub.c next to the host
(test_win64.py says why). The tools are required, never skipped: .ci/run
installs them.
"""

from __future__ import annotations

import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

import pytest

from test_win64 import C_DIR, FMU_DIR, REL_TOL, WINEPREFIX, _data_lines, _largest_difference, _require, _run

IDS = ["Tether", "ReelController"]
PLATFORMS = ["x86_64-windows", "aarch64-linux"]
QEMU_SYSROOT = "/usr/aarch64-linux-gnu"


def _md(fmu_id):
    with zipfile.ZipFile(FMU_DIR / f"{fmu_id}-fmi3.fmu") as zf:
        return ET.fromstring(zf.read("modelDescription.xml"))


def _outputs(root):
    """(name, what fmi3_run reads) for every value of every Float64 output:
    a scalar is read as 'VR'; an array of n elements (at its structural
    parameter's start value) as 'VRxn' with its first element, and its
    other elements carry None."""
    starts = {v.get("valueReference"): v.get("start") for v in root.find("ModelVariables")}
    out = []
    for v in root.find("ModelVariables"):
        if v.tag != "Float64" or v.get("causality") != "output":
            continue
        name, vr, dims = v.get("name"), v.get("valueReference"), v.findall("Dimension")
        if not dims:
            out.append((name, vr))
            continue
        n = math.prod(int(starts[d.get("valueReference")]) for d in dims)
        out.extend((f"{name}[{k + 1}]", f"{vr}x{n}" if k == 0 else None) for k in range(n))
    return out


@pytest.fixture(scope="module")
def hosts(tmp_path_factory):
    """{platform: (command prefix, directory, env)} with both FMUs' binaries
    extracted next to each platform's build of fmi3_run."""
    cc = _require("cc", "gcc")
    mingw = _require("x86_64-w64-mingw32-gcc", "gcc-mingw-w64-x86-64")
    wine = _require("wine64", "wine64", "/usr/lib/wine/wine64")
    d = tmp_path_factory.mktemp("fmi3-platforms")
    dirs = {p: d / p for p in ("x86_64-linux", *PLATFORMS)}
    for p in dirs.values():
        p.mkdir()
    suffix = {"x86_64-linux": "so", "x86_64-windows": "dll", "aarch64-linux": "so"}
    for fmu_id in IDS:
        fmu = FMU_DIR / f"{fmu_id}-fmi3.fmu"
        assert fmu.is_file(), f"{fmu} does not exist: build it with ./fmu-build.sh"
        with zipfile.ZipFile(fmu) as zf:
            for platform, where in dirs.items():
                name = f"binaries/{platform}/{fmu_id}.{suffix[platform]}"
                assert name in zf.namelist(), f"{fmu} has no {name}: build it with ./fmu-build.sh (all platforms)"
                (where / f"{fmu_id}.{suffix[platform]}").write_bytes(zf.read(name))
    flags = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror"]
    src = str(C_DIR / "fmi3_run.c")
    subprocess.run([cc, *flags, "-D_POSIX_C_SOURCE=200809L", "-o", str(dirs["x86_64-linux"] / "fmi3_run"), src, "-ldl"],
                   check=True)
    win = dirs["x86_64-windows"]
    subprocess.run([mingw, *flags, "-o", str(win / "fmi3_run.exe"), src], check=True)
    subprocess.run([mingw, "-O2", "-Wall", "-Werror", "-shared", "-o", str(win / "bcryptprimitives.dll"),
                    str(C_DIR / "bcryptprimitives_stub.c"), "-ladvapi32"], check=True)
    qemu = _require("qemu-aarch64", "qemu-user")
    assert os.path.isfile(f"{QEMU_SYSROOT}/lib/ld-linux-aarch64.so.1"), \
        "no arm64 glibc: .ci/run installs the Debian package libc6-arm64-cross"
    a64 = dirs["aarch64-linux"]
    subprocess.run([sys.executable, "-m", "ziglang", "cc", "-target", "aarch64-linux-gnu.2.17", *flags,
                    "-D_POSIX_C_SOURCE=200809L", "-o", str(a64 / "fmi3_run"), src, "-ldl"], check=True)
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    env.update(WINEPREFIX=str(WINEPREFIX), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
    WINEPREFIX.mkdir(parents=True, exist_ok=True)
    return {
        "x86_64-linux": ([str(dirs["x86_64-linux"] / "fmi3_run")], dirs["x86_64-linux"], None, "so"),
        "x86_64-windows": ([wine, "fmi3_run.exe"], win, env, "dll"),
        "aarch64-linux": ([qemu, "-L", QEMU_SYSROOT, str(a64 / "fmi3_run")], a64, None, "so"),
    }


def _pair(hosts, platform, fmu_id, mode, *args):
    """`fmi3_run MODE LIB args...` on x86_64-linux and on `platform`: the
    two processes and the other platform's seconds."""
    runs = []
    for p in ("x86_64-linux", platform):
        cmd, where, env, ext = hosts[p]
        lib = f"{fmu_id}.{ext}" if p == "x86_64-windows" else str(where / f"{fmu_id}.{ext}")
        proc, seconds = _run([*cmd, mode, lib, *args], env=env, cwd=where)
        assert proc.returncode == 0, f"{p} {mode}: exit {proc.returncode}\n{proc.stdout[-3000:]}{proc.stderr[-3000:]}"
        runs.append((proc, seconds))
    return runs[0][0], runs[1][0], runs[1][1]


@pytest.mark.parametrize("platform", PLATFORMS)
@pytest.mark.parametrize("fmu_id", IDS)
def test_life_cycle(hosts, platform, fmu_id, record):
    root = _md(fmu_id)
    reads = [vr for _, vr in _outputs(root) if vr][:8]
    lin, other, seconds = _pair(hosts, platform, fmu_id, "lifecycle", root.get("instantiationToken"), *reads)
    assert other.stdout.rstrip().endswith("ok") and "version 3.0" in other.stdout, other.stdout
    assert _data_lines(other.stdout) == _data_lines(lin.stdout)
    record(f"{fmu_id}-fmi3 life cycle on {platform} [s]", f"{seconds:.1f}")


@pytest.mark.parametrize("platform", PLATFORMS)
@pytest.mark.parametrize("fmu_id", IDS)
def test_default_experiment_matches_x86_64_linux(hosts, platform, fmu_id, record):
    root = _md(fmu_id)
    de = root.find("DefaultExperiment")
    outputs = _outputs(root)
    names, reads = [n for n, _ in outputs], [vr for _, vr in outputs if vr]
    lin, other, seconds = _pair(hosts, platform, fmu_id, "run", root.get("instantiationToken"),
                                de.get("stopTime"), de.get("stepSize"), *reads)
    a, b = _data_lines(lin.stdout), _data_lines(other.stdout)
    assert len(a) == len(b) > 2, (len(a), len(b))
    assert len(a[0].split()) == 1 + len(names)
    label = f"{fmu_id}-fmi3 default experiment, {len(a)} points x {len(names)} values, {platform} vs x86_64-linux"
    record(f"{fmu_id}-fmi3 default experiment on {platform} [s]", f"{seconds:.1f}")
    if a == b:
        record(label, "bit-identical")
        return
    worst = _largest_difference(a, b, names)
    largest = max(worst.values())
    record(label, f"largest relative difference {largest:.3g}")
    assert largest <= REL_TOL, f"{platform} differs from x86_64-linux by more than {REL_TOL}: {worst}"


@pytest.mark.parametrize("platform", PLATFORMS)
def test_state_round_trip(hosts, platform):
    root = _md("Tether")
    reads = [vr for _, vr in _outputs(root) if vr]
    lin, other, _ = _pair(hosts, platform, "Tether", "state", root.get("instantiationToken"), "10", "30", "30", *reads)
    line = [x for x in other.stdout.splitlines() if x.startswith("state:")]
    assert line and "new instance bit-identical, same instance bit-identical" in line[0], other.stdout
    sizes = [re.search(r"state: (\d+) bytes", p.stdout).group(1) for p in (lin, other)]
    assert sizes[0] == sizes[1], f"FMU-state sizes differ: {sizes}"


@pytest.mark.parametrize("platform", PLATFORMS)
@pytest.mark.parametrize("fmu_id", IDS)
def test_wrong_token_refused(hosts, platform, fmu_id):
    token = _md(fmu_id).get("instantiationToken")
    for p in _pair(hosts, platform, fmu_id, "wrongtoken")[:2]:
        assert "refused" in p.stdout, p.stdout
        assert token in p.stdout and "{00000000-0000-0000-0000-000000000000}" in p.stdout, p.stdout
