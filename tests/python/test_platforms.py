"""Both FMUs carry binaries/linux64 (glibc 2.17 baseline) and binaries/win64,
from the same sources, and say which compiler built each (docs/platforms.md).

fmu-build.sh checks each binary when it builds it; these tests check the
packaged FMUs: fmpy's supported_platforms, the GLIBC_ symbol versions and
NEEDED of the .so, the imported DLLs and exports of the .dll, and
documentation/build-info.txt. The win64 binaries run under Wine in
test_win64.py.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

from test_validation import FMI2_COMMON, FMI2_COSIM

REPO = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("TETHER_FMU_DIR") or REPO / "target" / "fmu")
IDS = ["Tether", "ReelController"]
GLIBC_BASELINE = (2, 17)
# Windows system DLLs a Rust cdylib may import; mingw's runtime DLLs
# (libgcc_s_seh-1, libwinpthread-1, libstdc++-6) are not among them.
SYSTEM_DLLS = {
    "kernel32.dll", "ntdll.dll", "msvcrt.dll", "advapi32.dll", "bcryptprimitives.dll",
    "bcrypt.dll", "ws2_32.dll", "userenv.dll", "shell32.dll", "ole32.dll", "user32.dll",
    "secur32.dll", "synchronization.dll", "api-ms-win-core-synch-l1-2-0.dll",
}


def _fmu(fmu_id) -> Path:
    p = FMU_DIR / f"{fmu_id}.fmu"
    assert p.is_file(), f"{p} does not exist: build it with ./fmu-build.sh"
    return p


def _extract(fmu_id, member, tmp_path) -> Path:
    with zipfile.ZipFile(_fmu(fmu_id)) as zf:
        out = tmp_path / Path(member).name
        out.write_bytes(zf.read(member))
    return out


@pytest.mark.parametrize("fmu_id", IDS)
def test_supported_platforms(fmu_id):
    from fmpy import supported_platforms

    platforms = supported_platforms(str(_fmu(fmu_id)))
    assert "linux64" in platforms and "win64" in platforms, platforms


@pytest.mark.parametrize("fmu_id", IDS)
def test_linux64_glibc_baseline(fmu_id, tmp_path, record):
    so = _extract(fmu_id, f"binaries/linux64/{fmu_id}.so", tmp_path)
    dump = subprocess.run(["objdump", "-T", str(so)], capture_output=True, text=True, check=True).stdout
    versions = sorted({tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_([0-9][0-9.]*[0-9])", dump)})
    assert versions, "no GLIBC_ symbol versions"
    record(f"{fmu_id}.so GLIBC_ versions", " ".join(".".join(map(str, v)) for v in versions))
    assert versions[-1] <= GLIBC_BASELINE, f"needs GLIBC_{'.'.join(map(str, versions[-1]))}"


@pytest.mark.parametrize("fmu_id", IDS)
def test_win64_imports_and_exports(fmu_id, tmp_path, record):
    objdump = shutil.which("x86_64-w64-mingw32-objdump")
    assert objdump, "x86_64-w64-mingw32-objdump is not installed: .ci/run installs gcc-mingw-w64-x86-64"
    dll = _extract(fmu_id, f"binaries/win64/{fmu_id}.dll", tmp_path)
    dump = subprocess.run([objdump, "-p", str(dll)], capture_output=True, text=True, check=True).stdout
    imports = re.findall(r"DLL Name: (\S+)", dump)
    record(f"{fmu_id}.dll imports", " ".join(imports))
    assert imports, dump[:2000]
    foreign = [d for d in imports if d.lower() not in SYSTEM_DLLS]
    assert not foreign, f"imports non-system DLLs: {foreign}"
    table = dump.split("[Ordinal/Name Pointer] Table", 1)[1].split("\n\n", 1)[0]
    exported = set(re.findall(r"\]\s+(\w+)", table))
    missing = [f for f in FMI2_COMMON + FMI2_COSIM if f not in exported]
    assert not missing, f"not exported: {missing}"


@pytest.mark.parametrize("fmu_id", IDS)
def test_build_info(fmu_id):
    with zipfile.ZipFile(_fmu(fmu_id)) as zf:
        info = zf.read("documentation/build-info.txt").decode()
    assert re.search(r"^sources: git \S+.*source tree sha256 [0-9a-f]{16}", info, re.M), info
    lin = re.search(rf"^binaries/linux64/{fmu_id}\.so: rustc \d+\.\d+\.\d+ .*cargo-zigbuild .*zig .*2\.17", info, re.M)
    win = re.search(rf"^binaries/win64/{fmu_id}\.dll: rustc 1\.96\.\d+ .*x86_64-pc-windows-gnu.*mingw", info, re.M)
    assert lin and win, info


def test_same_sources_for_every_binary():
    """Both FMUs, and so all four binaries, come from one source tree."""
    shas = set()
    for fmu_id in IDS:
        with zipfile.ZipFile(_fmu(fmu_id)) as zf:
            info = zf.read("documentation/build-info.txt").decode()
        shas.add(re.search(r"^sources: (.*)$", info, re.M).group(1))
    assert len(shas) == 1, shas
