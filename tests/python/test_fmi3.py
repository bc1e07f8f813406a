"""Tether-fmi3.fmu and ReelController-fmi3.fmu through fmpy (issue 15): the
FMI 3.0 face (crates/fmi3) over the same models as the FMI 2.0 FMUs. fmpy's
validator is the checker of the archives; the FMI 2.0 FMUs are the reference
for the numbers: the face only translates calls, so every output of the
default experiment, the seed-002 case, a reel deployment and the coupled
controller deployment must be bit-identical to the FMI 2.0 FMU's."""

import sys
import time
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

import helpers

sys.path.insert(0, str(helpers.REPO / "examples"))
import coupled_deployment  # noqa: E402

FMU_DIR = helpers.REPO / "target" / "fmu"
PAIRS = {
    "Tether": (FMU_DIR / "Tether.fmu", FMU_DIR / "Tether-fmi3.fmu"),
    "ReelController": (FMU_DIR / "ReelController.fmu", FMU_DIR / "ReelController-fmi3.fmu"),
}


def fmi3_path(name):
    path = PAIRS[name][1]
    assert path.is_file(), f"{path} does not exist: build it with ./fmu-build.sh"
    return path


def fmi2_columns(fmi3_result):
    """An FMI 3.0 result's columns under FMI 2.0's names: an array variable
    `x` of n elements becomes the numbered scalars `x[1]` .. `x[n]` that the
    FMI 2.0 FMU has in its place (docs/fmi3.md)."""
    columns = {}
    for name in fmi3_result.dtype.names:
        column = fmi3_result[name]
        if column.ndim == 1:
            columns[name] = column
        else:
            for k in range(column.shape[1]):
                columns[f"{name}[{k + 1}]"] = column[:, k]
    return columns


def assert_bit_identical(fmi2_result, fmi3_result):
    """Every column of an FMI 2.0 and an FMI 3.0 fmpy result, to the bit
    (NaN where NaN), the FMI 3.0 arrays element by element."""
    b = fmi2_columns(fmi3_result)
    a = fmi2_result
    assert sorted(a.dtype.names) == sorted(b)
    assert all(len(b[n]) == a.shape[0] for n in b)
    differ = [n for n in a.dtype.names if not np.array_equal(a[n], b[n], equal_nan=True)]
    assert differ == [], differ
    typed = [n for n in a.dtype.names if a[n].dtype.kind != b[n].dtype.kind]
    assert typed == [], typed


@pytest.mark.parametrize("name", PAIRS)
def test_fmpy_validate_is_clean(name, record):
    problems = validate_fmu(str(fmi3_path(name)))
    record(f"{name}-fmi3.fmu fmpy validate problems", len(problems))
    assert problems == []
    md = fmpy.read_model_description(str(fmi3_path(name)))
    assert md.fmiVersion == "3.0"
    with zipfile.ZipFile(fmi3_path(name)) as zf:
        binaries = sorted(n for n in zf.namelist() if n.startswith("binaries/"))
    record(f"{name}-fmi3.fmu binaries", ", ".join(binaries))
    # FMI 3.0's platform tuples, no FMI 2.0 folder (fmpy.supported_platforms
    # reports x86_64-linux by its FMI 2.0 name, linux64).
    assert f"binaries/x86_64-linux/{name}.so" in binaries
    assert not any(b.startswith(("binaries/linux64/", "binaries/win64/")) for b in binaries)


@pytest.mark.parametrize("name", PAIRS)
def test_default_experiment_is_bit_identical_to_fmi2(name, record):
    fmi2, fmi3 = PAIRS[name]
    t0 = time.perf_counter()
    r3 = fmpy.simulate_fmu(str(fmi3_path(name)))
    wall3 = time.perf_counter() - t0
    t0 = time.perf_counter()
    r2 = fmpy.simulate_fmu(str(fmi2))
    wall2 = time.perf_counter() - t0
    record(f"{name} default experiment FMI 3.0 vs 2.0", f"{r3.shape[0]} rows x {len(r3.dtype.names)} variables ({len(fmi2_columns(r3))} FMI 2.0 columns) identical; {wall3:.2f} s vs {wall2:.2f} s")
    assert_bit_identical(r2, r3)


# The seed-002 Kevlar case (test_seed002.py): a 200 km tether in 20 segments
# released unstretched, 5000 s, with its Enumeration and Boolean start values
# set through fmi3SetInt64 and fmi3SetBoolean by fmpy.
SEED002 = {
    "planet.J2": 0.0,
    "planet.mu": 3.98e14,
    "planet.radius": 6.371e6,
    "orbit.altitude": 450e3,
    "tether.length": 200e3,
    "tether.segments": 20,
    "endA.mass": 10000.0,
    "endB.mass": 10000.0,
    "init.equilibriumStretch": False,
    "tether.linearDensity": 1000.0 / 10e3,
    "tether.EA": 10e3 * 10e3,
    "tether.damping": 20.0 * 10e3,
    "solver.method": 1,
}
# A reel deployment (test_deployment.py): 1 km paid out at 1 m/s, nodes
# inserted at the reel.
DEPLOYMENT = {"planet.J2": 0.0, "tether.length": 1000.0, "reel.rate": 1.0, "tether.segments": 5}


@pytest.mark.parametrize("case,start_values,stop", [("seed-002 Kevlar", SEED002, 5000.0),
                                                     ("deployment 1 km at 1 m/s", DEPLOYMENT, 3000.0)])
def test_case_is_bit_identical_to_fmi2(case, start_values, stop, record):
    fmi2, fmi3 = PAIRS["Tether"]
    runs = [fmpy.simulate_fmu(str(f), start_values=start_values, stop_time=stop, output_interval=10.0)
            for f in (fmi2, fmi3_path("Tether"))]
    record(f"{case}: FMI 3.0 vs 2.0", f"{runs[1].shape[0]} rows x {len(runs[1].dtype.names)} variables ({len(fmi2_columns(runs[1]))} FMI 2.0 columns) identical")
    assert_bit_identical(*runs)
    # The case is the one it names: the tether stretched, or paid out.
    if "deployment" in case:
        assert runs[1]["length.unstretched"][-1] == pytest.approx(1000.0 + stop, rel=1e-6)
    else:
        assert np.max(runs[1]["strain.max"]) * 10e3 > 0.1


def test_controller_coupling_through_both_fmi3_fmus(record):
    """test_controller.py's coupled deployment (Tether in tension mode,
    ReelController's Rupp law, exchanging every 1 s), run through the two
    FMI 3.0 FMUs in a plain fmpy loop for one orbit: every exchanged signal
    at every communication point is the FMI 2.0 loop's, to the bit."""
    stop = helpers.orbit_period(helpers.RADIUS + helpers.ALTITUDE)
    t0 = time.perf_counter()
    rows3 = coupled_deployment.deploy(stop=stop, **coupled_deployment.fmu_paths(3))
    wall3 = time.perf_counter() - t0
    rows2 = coupled_deployment.deploy(stop=stop, **coupled_deployment.fmu_paths(2))
    length = rows3[:, 1]
    record("coupled deployment, one orbit, FMI 3.0 loop",
           f"{rows3.shape[0]} points identical to FMI 2.0; L = {length[-1]:.1f} m; {wall3:.1f} s wall")
    assert rows3.shape == rows2.shape
    assert np.array_equal(rows3, rows2, equal_nan=True)
    # The loop deploys: from 100 m to well past half the 20 km program.
    assert length[0] == 100.0 and length[-1] > 10e3


class Fmi3Unit:
    """Tether-fmi3.fmu driven by hand through fmpy's FMU3Slave, with its
    log messages captured and name-based get and set."""

    def __init__(self, early_return_allowed=False):
        from fmpy.fmi3 import FMU3Slave

        self.dir = fmpy.extract(str(fmi3_path("Tether")))
        self.md = fmpy.read_model_description(self.dir)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.logs = []
        self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier="Tether", instanceName="tether")

        def log(_env, status, category, message):
            self.logs.append((status, category.decode(), message.decode()))

        self.fmu.instantiate(loggingOn=True, earlyReturnAllowed=early_return_allowed, logMessage=log)

    def set(self, values):
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Float64":
                self.fmu.setFloat64([v.valueReference], [float(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            elif v.type == "Enumeration":
                self.fmu.setInt64([v.valueReference], [int(value)])
            else:
                self.fmu.setInt32([v.valueReference], [int(value)])

    def get(self, *names):
        return self.fmu.getFloat64([self.vars[n].valueReference for n in names])

    def start(self, values):
        self.set(values)
        self.fmu.enterInitializationMode(startTime=0.0)
        self.fmu.exitInitializationMode()

    def step(self, t, h):
        """fmi3DoStep: (earlyReturn, lastSuccessfulTime)."""
        _, terminate, early, last = self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        assert not terminate
        return early, last

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


# test_break.py's case: a 2 kN radial thrust pulse on B from 100 s to 102 s
# breaks the tether at B's segment (tether.breakingTension 100 N).
BREAK = {"planet.J2": 0.0, "tether.breakingTension": 100.0, "solver.relTol": 1e-9}


def first_crossing(t, y, level):
    """The first time y crosses `level` upwards, linearly interpolated."""
    k = int(np.argmax(y >= level))
    assert k > 0 and y[k] >= level > y[k - 1]
    return t[k - 1] + (level - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1])


def test_early_return_at_the_break(record):
    """With early return allowed, the 10 s communication step that holds
    the break ends at the break: fmi3DoStep reports earlyReturn and the
    break's time, which the importer continues from.

    The reference is the tension of the unbreakable tether
    (tether.breakingTension 0, FMI 2.0 FMU) sampled every 1 ms: the break
    must come where its largest tension first reaches 100 N. The FMU
    places the break within 0.1% of the breaking tension (test_break.py),
    i.e. within 0.1 N / (dT/dt) after the crossing; with the 1 ms sampling
    of the reference, the bound is that plus 1 ms."""
    unit = Fmi3Unit(early_return_allowed=True)
    unit.start(BREAK)
    t, early_at = 0.0, None
    while t < 200.0 - 1e-9:
        h = 10.0 - (t % 10.0) if early_at is not None and t % 10.0 else 10.0
        unit.set({"endB.thrust.radial": 2000.0 if 100.0 <= t < 102.0 else 0.0})
        early, last = unit.step(t, h)
        if early:
            assert early_at is None, "one early return: the tether breaks once"
            early_at = last
            assert t < last < t + h
            assert unit.fmu.getBoolean([unit.vars["broken"].valueReference]) == [True]
            assert unit.get("tension.B")[0] == 0.0
        t = last
    assert abs(t - 200.0) < 1e-9
    assert early_at is not None
    # After the early return the steps go on from the break's time, and B
    # flies free (tension.B stays 0) to the end.
    assert unit.get("tension.B")[0] == 0.0
    line = next(m for _, _, m in unit.logs if "tether broke" in m)
    unit.close()
    # The unbreakable tether's largest tension, every 1 ms around the pulse.
    sv = {**BREAK, "tether.breakingTension": 0.0}
    pulse = np.array([(0.0, 0.0), (100.0, 0.0), (100.0, 2000.0), (102.0, 2000.0), (102.0, 0.0), (200.0, 0.0)],
                     dtype=[("time", float), ("endB.thrust.radial", float)])
    ref = fmpy.simulate_fmu(str(PAIRS["Tether"][0]), start_values=sv, start_time=0.0, stop_time=102.0,
                            output_interval=1e-3, input=pulse, output=["tension.max"])
    window = ref["time"] >= 99.0
    tt, tension = ref["time"][window], ref["tension.max"][window]
    t_cross = first_crossing(tt, tension, 100.0)
    k = int(np.argmax(tt >= t_cross))
    rate = (tension[k] - tension[k - 1]) / (tt[k] - tt[k - 1])
    bound = 0.1 / rate + 1e-3
    record("early return at the break", f"t = {early_at:.6f} s; unbreakable tether reaches 100 N at {t_cross:.6f} s "
           f"(dT/dt {rate:.3g} N/s, bound {bound:.2e} s); log: {line[:100]}")
    assert t_cross - 1e-3 <= early_at <= t_cross + bound, (early_at, t_cross, bound)
    # The step ended at the break the log reports, to the bit.
    assert float(line.split("at t = ")[1].split(" s")[0]) == early_at, line


def test_early_return_at_the_reel_minimum_length(record):
    """A retrieval at 5 m/s from 1000 m to reel.minLength = 900 m reaches it
    at 20 s exactly (the reel is kinematic and the driver ends a step at
    the floor): the 50 s step returns early there, with the length at the
    floor, and the next steps go on at that length."""
    unit = Fmi3Unit(early_return_allowed=True)
    unit.start({"planet.J2": 0.0, "tether.length": 1000.0, "tether.segments": 5,
                "reel.minLength": 900.0, "reel.rate": -5.0})
    early, last = unit.step(0.0, 50.0)
    length = unit.get("length.unstretched")[0]
    record("early return at reel.minLength", f"t = {last!r} s (analytic 20 s), length {length!r} m")
    assert early and last == pytest.approx(20.0, rel=1e-12, abs=1e-9)
    assert length == pytest.approx(900.0, rel=1e-9)
    early, t = unit.step(last, 50.0 - last)
    assert not early and t == 50.0
    assert unit.get("length.unstretched")[0] == pytest.approx(900.0, rel=1e-9)
    unit.close()


def test_without_early_return_allowed_the_step_is_whole():
    """The same retrieval, early return not allowed: the 50 s step is
    whole, as in FMI 2.0."""
    unit = Fmi3Unit(early_return_allowed=False)
    unit.start({"planet.J2": 0.0, "tether.length": 1000.0, "tether.segments": 5,
                "reel.minLength": 900.0, "reel.rate": -5.0})
    assert unit.step(0.0, 50.0) == (False, 50.0)
    unit.close()


def configured_unit(structural, start_values):
    """Tether-fmi3.fmu with structural parameters set in Configuration
    Mode (fmi3SetUInt64), then initialized."""
    unit = Fmi3Unit()
    unit.fmu.enterConfigurationMode()
    unit.fmu.setUInt64([unit.vars[n].valueReference for n in structural], list(structural.values()))
    unit.fmu.exitConfigurationMode()
    assert unit.fmu.getUInt64([unit.vars[n].valueReference for n in structural]) == list(structural.values())
    unit.start(start_values)
    return unit


def arrays(unit, counts):
    """Each array variable of `counts` (name: length), read in one
    fmi3GetFloat64 / fmi3GetInt32 call per type."""
    out = {}
    for getter, kind in ((unit.fmu.getFloat64, "Float64"), (unit.fmu.getInt32, "Int32")):
        names = [n for n in counts if unit.vars[n].type == kind]
        values = getter([unit.vars[n].valueReference for n in names], nValues=sum(counts[n] for n in names))
        for n in names:
            out[n], values = np.array(values[:counts[n]]), values[counts[n]:]
    return out


@pytest.mark.parametrize("segments", [5, 20])
def test_structural_parameters_size_the_arrays(segments, record):
    """profile.points = 21 and modes.count = 4, set in Configuration Mode,
    against the default 11 and 8, over 300 s of the default orbit with the
    linear analysis on: the 21-point profile and shape hold the 11-point
    ones at every second point to the bit (the same arc positions:
    L k/20 and L (k/2)/10 round to the same double) and their ends are
    tension.A and tension.B; the 4 modes are the 8's first four. With 5
    segments the analysis is the dense eigen-decomposition, and the four
    are bit-identical; with 20 it is the Krylov-Schur iteration, asked for
    16 eigenvalues instead of 24, which converges each to a relative
    residual of 1e-10 (shift_invert.rs): the periods of these well-separated
    modes (the closest pair 3e-3 apart) agree to 1e-8."""
    start = {"tether.segments": segments, "analysis.modes": True}
    names = {"tension.profile": "profile.points", "shape.radial": "profile.points",
             "shape.alongTrack": "profile.points", "shape.normal": "profile.points",
             "modes.period": "modes.count", "modes.damping": "modes.count", "modes.kind": "modes.count",
             "modes.order": "modes.count"}
    runs = []
    for structural in ({"profile.points": 11, "modes.count": 8}, {"profile.points": 21, "modes.count": 4}):
        unit = configured_unit(structural, start)
        for t in range(0, 300, 100):
            unit.step(float(t), 100.0)
        runs.append((arrays(unit, {n: structural[s] for n, s in names.items()}), unit.get("tension.A", "tension.B")))
        unit.close()
    (coarse, _), (fine, ends) = runs
    for n in ("tension.profile", "shape.radial", "shape.alongTrack", "shape.normal"):
        assert len(fine[n]) == 21
        assert np.array_equal(fine[n][::2], coarse[n]), n
    assert list(fine["tension.profile"][[0, -1]]) == list(ends)
    assert np.all(fine["tension.profile"] > 0.0)
    for n in ("modes.kind", "modes.order"):
        assert list(fine[n]) == list(coarse[n][:4]), n
    if segments == 5:
        for n in ("modes.period", "modes.damping"):
            assert np.array_equal(fine[n], coarse[n][:4]), n
    else:
        np.testing.assert_allclose(fine["modes.period"], coarse["modes.period"][:4], rtol=1e-8, atol=0.0)
    record(f"structural parameters, {segments} segments",
           f"profile.points 21 vs 11, modes.count 4 vs 8; periods {np.round(fine['modes.period'], 3).tolist()} s")


@pytest.mark.parametrize("segments", [20, 100])
def test_forty_eight_modes_hold_the_eight(segments, record):
    """modes.count = 48 (the range's top, docs/linear-analysis.md) at
    initialization: 48 modes, slowest first, every one classified, and the
    first eight are the default 8-mode result: the same classes and orders
    and periods within 1e-8 (at 20 segments the 8 come from one
    Krylov-Schur run, the 48 from deflated runs and a Rayleigh-Ritz
    projection, each converged to a relative residual of 1e-10; at 100 the
    48 come from the dense decomposition; the analysis' tests put both
    within 1e-9 of the dense eigenvalues)."""
    start = {"tether.segments": segments, "analysis.modes": True}
    names = {"modes.period": "modes.count", "modes.kind": "modes.count", "modes.order": "modes.count"}
    runs = []
    for count in (8, 48):
        unit = configured_unit({"modes.count": count}, start)
        unit.step(0.0, 1.0)
        runs.append(arrays(unit, {n: count for n in names}))
        unit.close()
    eight, many = runs
    assert len(many["modes.period"]) == 48
    assert np.all(many["modes.period"] > 0.0) and np.all(np.diff(many["modes.period"]) <= 0.0)
    assert np.all(many["modes.kind"] > 0)
    for n in ("modes.kind", "modes.order"):
        assert list(many[n][:8]) == list(eight[n]), n
    np.testing.assert_allclose(many["modes.period"][:8], eight["modes.period"], rtol=1e-8, atol=0.0)
    record(f"modes.count 48, {segments} segments",
           f"48 modes, periods {many['modes.period'][0]:.1f} to {many['modes.period'][-1]:.3f} s; first 8 as the 8-mode run")


def test_reel_controller_has_no_configuration_mode():
    """ReelController has no structural parameter: EnterConfigurationMode
    is refused with a message that says so."""
    from fmpy.fmi3 import FMU3Slave

    path = fmi3_path("ReelController")
    unzipped = fmpy.extract(str(path))
    md = fmpy.read_model_description(unzipped)
    logs = []
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="ReelController", instanceName="reel")
    fmu.instantiate(loggingOn=True, logMessage=lambda _e, _s, _c, m: logs.append(m.decode()))
    with pytest.raises(fmpy.fmi1.FMICallException):
        fmu.enterConfigurationMode()
    assert any("no structural parameters" in m for m in logs), logs
    fmu.freeInstance()
