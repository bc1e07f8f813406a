"""FMUs generated from network files (target/fmu/tether-network, built by
fmu-build.sh; docs/network-fmu.md): they pass fmpy's validation and the FMI
schemas, run through fmpy in FMI 2.0 and 3.0, refuse a network file that
is not the one they were generated from, and on seed 002's Kevlar case
lumped as the Tether lumps it, run as Tether.fmu does."""

import shutil
import subprocess
import tempfile
import zipfile
from pathlib import Path

import fmpy
import lxml.etree as ET
import numpy as np
import pytest
from fmpy.model_description import read_model_description
from fmpy.validation import validate_fmu, validate_model_description

import helpers

GENERATOR = helpers.REPO / "target" / "fmu" / "tether-network"
EXAMPLES = helpers.REPO / "examples" / "networks"
SCHEMAS = Path(fmpy.__file__).parent / "schema"
# Examples the network model runs today (tapered.toml has a reel).
RUNNABLE = ["chain3", "triangle", "seed002_kevlar", "bridle", "hub_spoke", "star3_uniform"]


def generate(file: Path, name: str, out: Path) -> tuple[Path, Path]:
    assert GENERATOR.is_file(), f"{GENERATOR} missing: build it with ./fmu-build.sh"
    done = subprocess.run([str(GENERATOR), str(file), "--name", name, "--out", str(out)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return out / f"{name}.fmu", out / f"{name}-fmi3.fmu"


@pytest.fixture(scope="module")
def generated():
    with tempfile.TemporaryDirectory(prefix="network-fmus-") as d:
        out = Path(d)
        yield {ex: generate(EXAMPLES / f"{ex}.toml", ex.title().replace("_", ""), out) for ex in RUNNABLE}


@pytest.mark.parametrize("example", RUNNABLE)
def test_generated_fmus_pass_fmpy_validation_and_the_schemas(generated, example, record):
    for fmu, version in zip(generated[example], ["fmi2", "fmi3"]):
        assert validate_fmu(str(fmu)) == [], fmu.name
        with zipfile.ZipFile(fmu) as zf:
            xml = zf.read("modelDescription.xml")
            names = zf.namelist()
        schema = ET.XMLSchema(file=str(SCHEMAS / version / f"{version}ModelDescription.xsd"))
        assert schema.validate(ET.fromstring(xml)), [f"{e.line}: {e.message}" for e in schema.error_log]
        md = read_model_description(str(fmu), validate=True)
        problems = validate_model_description(md, validate_variable_names=True, validate_model_structure=True)
        assert problems == [], problems
        assert "resources/network.toml" in names and "documentation/index.html" in names
        record(f"{fmu.name}: variables, outputs", f"{len(md.modelVariables)}, {len(md.outputs)}")


@pytest.mark.parametrize("example", ["chain3", "triangle"])
def test_both_versions_run_through_fmpy_alike(generated, example):
    fmi2, fmi3 = generated[example]
    md = read_model_description(str(fmi2))
    lines = [v.name for v in md.modelVariables if v.name.endswith(".tension.A")]
    results = [fmpy.simulate_fmu(str(f), stop_time=200.0, output_interval=10.0, output=lines) for f in (fmi2, fmi3)]
    for name in lines:
        # One binary model behind two faces: the same numbers.
        assert np.array_equal(results[0][name], results[1][name]), name
        assert np.all(np.isfinite(results[0][name]))


def test_a_changed_network_file_is_refused_by_its_guid(generated, tmp_path):
    fmi2, _ = generated["chain3"]
    unzipped = tmp_path / "chain3"
    with zipfile.ZipFile(fmi2) as zf:
        zf.extractall(unzipped)
    network = unzipped / "resources" / "network.toml"
    network.write_text(network.read_text().replace("mass = 500.0", "mass = 501.0", 1))
    with pytest.raises(Exception, match="instantiate"):
        fmpy.simulate_fmu(str(unzipped), stop_time=10.0)


# Seed 002's Kevlar case (docs/physics.md section 6) lumped as the Tether
# lumps it: 21 points, the ends an end body of 10 000 kg plus half a
# segment, 1000 kg inside, joined by massless cables of Ke = 10 kN/m and
# Ka = 20 N s/m; the same as Tether.fmu with linear density 0.1 kg/m.
TETHER = {
    "planet.J2": 0.0, "planet.mu": 3.98e14, "planet.radius": 6.371e6, "orbit.altitude": 450e3,
    "tether.length": 200e3, "tether.segments": 20, "endA.mass": 10000.0, "endB.mass": 10000.0,
    "init.equilibriumStretch": False, "tether.linearDensity": 0.1, "tether.EA": 1e8,
    "tether.damping": 2e5, "solver.relTol": 1e-9,
}


def seed002_as_points() -> str:
    text = ("version = 1\n[orbit]\naltitude = 450e3\n[environment]\nmu = 3.98e14\n"
            "planet_radius = 6.371e6\nj2 = 0.0\n[solver]\nrel_tol = 1e-9\n"
            "[[material]]\nname = \"kevlar49\"\nke = 1e4\nka = 20.0\nlinear_density = 0.0\n")
    for i in range(21):
        mass = 10500.0 if i in (0, 20) else 1000.0
        text += f"[[point]]\nname = \"p{i}\"\nmass = {mass}\nposition = [{(i - 10) * 1e4}, 0.0, 0.0]\n"
    for i in range(1, 21):
        text += (f"[[line]]\nname = \"s{i}\"\nmaterial = \"kevlar49\"\na = \"p{i - 1}\"\nb = \"p{i}\"\n"
                 "length = 1e4\nsegments = 1\n")
    return text


def test_seed002_as_a_network_fmu_runs_as_tether_fmu(tmp_path, record):
    file = tmp_path / "seed002_points.toml"
    file.write_text(seed002_as_points())
    fmi2, _ = generate(file, "Seed002Points", tmp_path)
    lines = [f"line.s{i}.elongation" for i in range(1, 21)]
    net = fmpy.simulate_fmu(str(fmi2), stop_time=5000.0, output_interval=10.0, output=lines)
    tether = helpers.simulate(TETHER, 5000.0, 10.0, ["elongation"])
    total = sum(net[name] for name in lines)
    worst = float(np.max(np.abs(total - tether["elongation"])))
    largest = float(np.max(np.abs(tether["elongation"])))
    record("seed 002 Kevlar: network FMU against Tether.fmu, total elongation over 5000 s",
           f"{worst:.2e} m of {largest:.3f} m")
    # As crates/network/tests/tether_case.rs: the same equations integrated
    # at 1e-9 with different step sequences agree to a few 1e-6 of the
    # elongation over the run; bound 1e-5.
    assert worst < 1e-5 * largest, (worst, largest)
