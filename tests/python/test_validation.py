"""Static checks of the packaged FMU: validators, exported symbols, dynamic
dependencies, capability flags, the docs/interface.md contract, the default
experiment, and packaging details."""

import math
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import pytest

import helpers

# All FMI 2.0 functions of the common and the co-simulation interface (34).
FMI2_COMMON = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
]
FMI2_COSIM = [
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
]
assert len(FMI2_COMMON) + len(FMI2_COSIM) == 34

# --------------------------------------------------------------------------
# The docs/interface.md contract: name -> (causality, type, unit, default/start)
# unit None = no unit (Boolean, Enumeration, Integer: FMI 2.0 declares units
# only on Reals). default None = not checked (developer's choice, or output).
# --------------------------------------------------------------------------
P, I, O = "parameter", "input", "output"
CONTRACT = {
    "planet.mu": (P, "Real", "m3/s2", 3.986004418e14),
    "planet.radius": (P, "Real", "m", 6378137.0),
    "planet.J2": (P, "Real", "1", 1.08262668e-3),
    "planet.rotationRate": (P, "Real", "rad/s", 7.2921159e-5),
    "gravity.model": (P, "Enumeration", None, 1),
    "gravity.g": (P, "Real", "m/s2", 9.80665),
    "orbit.altitude": (P, "Real", "m", 300e3),
    "orbit.eccentricity": (P, "Real", "1", 0.0),
    "orbit.inclination": (P, "Real", "rad", math.radians(28.5)),
    "orbit.raan": (P, "Real", "rad", 0.0),
    "orbit.argPerigee": (P, "Real", "rad", 0.0),
    "orbit.trueAnomaly": (P, "Real", "rad", 0.0),
    "endA.mass": (P, "Real", "kg", 1e5),
    "endB.mass": (P, "Real", "kg", 500.0),
    "endA.fixed": (P, "Boolean", None, False),
    "tether.length": (P, "Real", "m", 20e3),
    "tether.EA": (P, "Real", "N", 1e5),
    "tether.linearDensity": (P, "Real", "kg/m", 5e-3),
    "tether.damping": (P, "Real", "N.s", None),
    "tether.segments": (P, "Integer", None, 20),
    "init.pitch": (P, "Real", "rad", 0.0),
    "init.roll": (P, "Real", "rad", 0.0),
    "init.pitchRate": (P, "Real", "rad/s", 0.0),
    "init.rollRate": (P, "Real", "rad/s", 0.0),
    "init.deployUp": (P, "Boolean", None, True),
    "init.equilibriumStretch": (P, "Boolean", None, True),
    "solver.method": (P, "Enumeration", None, 1),
    "solver.relTol": (P, "Real", "1", 1e-6),
    "reel.minLength": (P, "Real", "m", 10.0),
    "reel.rate": (I, "Real", "m/s", 0.0),
    "tension.A": (O, "Real", "N", None),
    "tension.B": (O, "Real", "N", None),
    "tension.max": (O, "Real", "N", None),
    **{name: (O, "Real", "N", None) for name in helpers.PROFILE},
    "elongation": (O, "Real", "m", None),
    "strain.max": (O, "Real", "1", None),
    "length.unstretched": (O, "Real", "m", None),
    "length.stretched": (O, "Real", "m", None),
    "distance": (O, "Real", "m", None),
    "libration.pitch": (O, "Real", "rad", None),
    "libration.roll": (O, "Real", "rad", None),
    "cm.altitude": (O, "Real", "m", None),
    "energy.total": (O, "Real", "J", None),
    "mass.total": (O, "Real", "kg", None),
    "segments": (O, "Integer", None, None),
    "slack": (O, "Boolean", None, None),
    **{f"end{e}.position.{c}": (O, "Real", "m", None) for e in "AB" for c in "xyz"},
    **{f"end{e}.velocity.{c}": (O, "Real", "m/s", None) for e in "AB" for c in "xyz"},
    "relative.radial": (O, "Real", "m", None),
    "relative.alongTrack": (O, "Real", "m", None),
    "relative.normal": (O, "Real", "m", None),
}
ENUM_ITEMS = {
    "gravity.model": {"central": 1, "uniform": 2},
    "solver.method": {"implicit": 1, "explicit": 2},
}


def _xml_root(fmu_path):
    with zipfile.ZipFile(fmu_path) as zf:
        return ET.fromstring(zf.read("modelDescription.xml"))


def test_fmpy_validate_fmu(fmu_path):
    from fmpy.validation import validate_fmu

    problems = validate_fmu(str(fmu_path))
    assert problems == [], "\n".join(problems)


def test_fmutool_check(fmu_path):
    # fmu-manipulation-toolbox's CLI: `fmutool -input FILE -check` (single dash,
    # see `fmutool --help`); it exits non-zero when a checker logs an error.
    exe = Path(sys.executable).parent / "fmutool"
    if not exe.exists():
        exe = shutil.which("fmutool")
    assert exe, "fmutool not found: run tests/setup-venv.sh"
    p = subprocess.run(
        [str(exe), "-input", str(fmu_path), "-check"], capture_output=True, text=True, timeout=300
    )
    out = p.stdout + p.stderr
    assert p.returncode == 0, out


def test_exported_symbols(unzipped):
    so = helpers.shared_library()
    assert so.is_file(), f"{so} missing from the FMU"
    p = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True)
    exported = {line.split()[-1] for line in p.stdout.splitlines() if line.strip()}
    missing = [f for f in FMI2_COMMON + FMI2_COSIM if f not in exported]
    assert not missing, f"not exported: {missing}"


def test_dynamic_dependencies(unzipped):
    so = helpers.shared_library()
    p = subprocess.run(["readelf", "-d", str(so)], capture_output=True, text=True, check=True)
    needed = re.findall(r"\(NEEDED\).*\[(.+?)\]", p.stdout)
    assert needed, p.stdout
    # libpthread and libdl: the glibc 2.17 baseline build (cargo-zigbuild), where
    # they are still separate libraries; both exist on every glibc system.
    allowed = re.compile(
        r"^(libc\.so\.6|libm\.so\.6|libpthread\.so\.0|libdl\.so\.2|libgcc_s\.so\.1|ld-linux(-x86-64)?\.so\.2)$"
    )
    extra = [n for n in needed if not allowed.match(n)]
    assert not extra, f"unexpected NEEDED entries: {extra} (all: {needed})"


def test_capability_flags(fmu_path):
    root = _xml_root(fmu_path)
    cs = root.find("CoSimulation")
    assert cs is not None, "no CoSimulation element"
    assert cs.get("modelIdentifier") == "Tether"
    for flag in (
        "canHandleVariableCommunicationStepSize",
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
        "canNotUseMemoryManagementFunctions",
    ):
        assert cs.get(flag) == "true", f"{flag}={cs.get(flag)!r}"
    # default of the attribute is false; absent or "false" are both fine
    assert cs.get("canBeInstantiatedOnlyOncePerProcess", "false") == "false"
    assert root.get("fmiVersion") == "2.0"
    assert root.get("variableNamingConvention") == "structured"


def _unit_of(v):
    if v.unit is not None:
        return v.unit
    if v.declaredType is not None:
        return getattr(v.declaredType, "unit", None)
    return None


@pytest.mark.parametrize("name", sorted(CONTRACT))
def test_interface_variable(md, name):
    causality, typ, unit, default = CONTRACT[name]
    vars_ = helpers.variables()
    assert name in vars_, f"{name} (docs/interface.md) is not in modelDescription.xml"
    v = vars_[name]
    assert v.causality == causality, f"{name}: causality {v.causality}, contract {causality}"
    assert v.type == typ, f"{name}: type {v.type}, contract {typ}"
    if unit is not None:
        assert _unit_of(v) == unit, f"{name}: unit {_unit_of(v)!r}, contract {unit!r}"
    if causality == P:
        want_var = "tunable" if name == "solver.relTol" else "fixed"
        assert v.variability == want_var, f"{name}: variability {v.variability}"
    if typ == "Enumeration":
        items = {it.name: int(it.value) for it in v.declaredType.items}
        for item, value in ENUM_ITEMS[name].items():
            assert items.get(item) == value, f"{name}: items {items}"
    if default is not None:
        got = helpers.start_value(v)
        if isinstance(default, float):
            # docs/interface.md prints inclination rounded (0.497419 = 28.5 deg);
            # 1e-6 relative accepts either the rounded or the exact value.
            assert got == pytest.approx(default, rel=1e-6, abs=0.0), f"{name}: start {got}"
        else:
            assert got == default, f"{name}: start {got}"
    if name == "tether.damping":
        assert helpers.start_value(v) >= 0.0


def test_interface_md_names_covered():
    """Every full variable name in the tables of docs/interface.md (the
    contract) is in CONTRACT, so the hard-coded contract above cannot
    silently fall behind the document."""
    doc = helpers.REPO / "docs" / "interface.md"
    text = "\n".join(line for line in doc.read_text().splitlines() if line.startswith("|"))
    names = set()
    for tok in re.findall(r"`([^`]+)`", text):
        if re.fullmatch(r"[A-Za-z][A-Za-z0-9]*(\.[A-Za-z][A-Za-z0-9]*)+(\[\d+\])?", tok) or tok in (
            "elongation",
            "distance",
            "segments",
            "slack",
        ):
            names.add(tok)
    names = {n for n in names if not n.endswith(".md") and not n.endswith(".fmu")}
    assert len(names) > 50, f"only {len(names)} names found in {doc}'s tables"
    missing = sorted(n for n in names if n not in CONTRACT)
    assert not missing, f"docs/interface.md names not in the test contract: {missing}"


def test_default_experiment(fmu_path):
    de = _xml_root(fmu_path).find("DefaultExperiment")
    assert de is not None
    assert float(de.get("startTime")) == 0.0
    assert float(de.get("stepSize")) == 10.0
    period = helpers.orbit_period(helpers.RADIUS + helpers.ALTITUDE)
    # "about one orbital period" of the default 300 km circular orbit: within 1 s
    assert abs(float(de.get("stopTime")) - period) <= 1.0, (de.get("stopTime"), period)
    assert de.get("tolerance") is None, "DefaultExperiment must declare no tolerance"


def test_checked_in_model_description_matches(fmu_path):
    with zipfile.ZipFile(fmu_path) as zf:
        inside = zf.read("modelDescription.xml")
    assert helpers.CHECKED_IN_MD.is_file(), f"{helpers.CHECKED_IN_MD} missing"
    assert helpers.CHECKED_IN_MD.read_bytes() == inside, (
        "modelDescription/modelDescription.xml differs from the one in Tether.fmu"
    )


def test_documentation_present(fmu_path):
    with zipfile.ZipFile(fmu_path) as zf:
        names = zf.namelist()
        assert "documentation/index.html" in names, names
        html = zf.read("documentation/index.html").decode("utf-8", "replace")
        assert "binaries/linux64/Tether.so" in names, names
    assert "tether.EA" in html, "documentation lacks the parameter table"
