"""The exported linear model (src/analysis/state_space.rs) through the
command-line tool target/fmu/tether-linear (built by fmu-build.sh): the
MAT-file loads in scipy, its matrices are the analysis' (eigenvalues against
the FMU's modes outputs), python-control builds a state-space system from
it, and its response to a small thrust step is the nonlinear FMU's.
"""

import math
import subprocess

import numpy as np
import pytest
import scipy.io
import scipy.signal

import helpers

TOOL = helpers.REPO / "target" / "fmu" / "tether-linear"


def export(tmp_path, settings, time=None, name="model.mat"):
    out = tmp_path / name
    args = [str(TOOL), "--out", str(out)] + [f"{k}={v}" for k, v in settings.items()]
    if time is not None:
        args += ["--time", str(time)]
    res = subprocess.run(args, capture_output=True, text=True, timeout=300)
    return res, out


def same_spectrum(a, b, tol):
    """Every eigenvalue of a has one of b within tol, and the reverse
    (sorting complex numbers with round-off-close real parts is not a
    matching)."""
    a, b = np.asarray(a), np.asarray(b)
    d = np.abs(a[:, None] - b[None, :])
    return len(a) == len(b) and d.min(axis=1).max() < tol and d.min(axis=0).max() < tol


def load(path):
    m = scipy.io.loadmat(str(path))
    names = {k: [str(x[0]) for x in m[k].ravel()] for k in ("states", "inputs", "outputs")}
    return m, names


def test_the_export_loads_and_matches_the_modes_outputs(tmp_path, record):
    """scipy reads the MAT-file; A's eigenvalues (numpy's) equal the stored
    ones and, for the lowest eight modes, the FMU's modes.period outputs
    (to 1e-9: two dense decompositions of the same matrix, against
    eigenvalues 1e5 times smaller than the largest)."""
    settings = {"planet.J2": 0.0}
    res, out = export(tmp_path, settings)
    assert res.returncode == 0, res.stderr
    m, names = load(out)
    n = m["A"].shape[0]
    assert m["A"].shape == (n, n) and m["B"].shape == (n, len(names["inputs"]))
    assert m["C"].shape == (len(names["outputs"]), n) and m["D"].shape == (len(names["outputs"]), len(names["inputs"]))
    assert len(names["states"]) == n and names["states"][n // 2] == f"der({names['states'][0]})"
    assert names["inputs"] == [f"end{e}.thrust.{c}" for e in "AB" for c in ("radial", "alongTrack", "normal")] + ["reel.rate", "tether.current"]
    assert names["outputs"][:3] == ["tension.A", "tension.B", "elongation"]
    ev = np.linalg.eigvals(m["A"])
    stored = m["eigenvalues"].ravel()
    assert same_spectrum(ev, stored, 1e-9 * np.abs(ev).max())
    sv = {"analysis.modes": True, **settings}
    fmu = helpers.simulate(sv, 1.0, 1.0, [f"modes.period[{k}]" for k in range(1, 9)])
    periods = np.sort(2 * math.pi / np.abs(ev[np.abs(ev) > 1e-7 * np.abs(ev).max()]))[::-1]
    # Each conjugate pair twice: take every other.
    lowest = periods[::2][:8]
    for k in range(8):
        expected = float(fmu[f"modes.period[{k + 1}]"][0])
        assert helpers.rel_err(lowest[k], expected) < 1e-9, (k, lowest[k], expected)
    record("linear model: states, inputs, outputs", f"{n}, {len(names['inputs'])}, {len(names['outputs'])}")
    # The outputs at the operating point are the FMU's.
    y0 = m["y0"].ravel()
    init = helpers.simulate(settings, 1.0, 1.0, ["tension.A", "elongation"])
    assert y0[0] == pytest.approx(float(init["tension.A"][0]), rel=1e-12)
    assert y0[2] == pytest.approx(float(init["elongation"][0]), rel=1e-12)


def test_python_control_builds_the_system(tmp_path, record):
    """python-control's ss(A, B, C, D) from the file: its poles are A's
    eigenvalues, and its DC gain from B's along-track thrust to the pitch
    is the static deflection of the line as a rigid gravity-gradient
    pendulum, F a_B / (3 Omega^2 I), with I the line's moment of inertia
    about the CM (A, B and the uniform tether on the stretched length) and
    a_B B's distance from the CM. Within 1%: the tether, 100 kg against
    B's 500, bows under the load it carries (measured 0.7%)."""
    import control

    res, out = export(tmp_path, {"planet.J2": 0.0})
    assert res.returncode == 0, res.stderr
    m, names = load(out)
    sys = control.ss(m["A"], m["B"], m["C"], m["D"])
    ev = m["eigenvalues"].ravel()
    assert same_spectrum(control.poles(sys), ev, 1e-9 * np.abs(ev).max())
    u = names["inputs"].index("endB.thrust.alongTrack")
    z = names["outputs"].index("libration.pitch")
    gain = control.dcgain(sys[z, u])
    omega = helpers.orbit_rate(helpers.RADIUS + helpers.ALTITUDE)
    length = helpers.LENGTH + float(m["y0"].ravel()[names["outputs"].index("elongation")])
    rho = helpers.RHO_L * helpers.LENGTH / length  # per stretched metre
    ma, mb, mt = helpers.MASS_A, helpers.MASS_B, helpers.RHO_L * helpers.LENGTH
    x_cm = (mb * length + mt * length / 2) / (ma + mb + mt)
    inertia = ma * x_cm**2 + mb * (length - x_cm) ** 2 + rho * ((length - x_cm) ** 3 + x_cm**3) / 3
    expected = (length - x_cm) / (3 * omega**2 * inertia)
    err = helpers.rel_err(gain, expected)
    record(f"linear model: DC gain thrust B along-track -> pitch [rad/N] (rigid line {expected:.5f})", f"{gain:.5f}, rel err {err:.2e}")
    assert err < 1e-2, (gain, expected)


def test_linear_step_response_matches_the_nonlinear_fmu(tmp_path, record):
    """A 0.01 N along-track thrust on B from t = 0: the exported model's
    pitch and tension-B responses (scipy lsim, exact for a step) against
    the nonlinear FMU's (its response with the thrust minus without, which
    removes any residual motion of the initial state), over 3000 s, within
    1% of the response's largest value (issue). The pitch reaches 2.5e-4
    rad: nonlinear terms are of that relative order; the FMU runs at
    relTol 1e-9."""
    settings = {"planet.J2": 0.0}
    res, out = export(tmp_path, settings)
    assert res.returncode == 0, res.stderr
    m, names = load(out)
    u = names["inputs"].index("endB.thrust.alongTrack")
    force = 0.01
    t = np.arange(0.0, 3000.0 + 1e-9, 10.0)
    _, z, _ = scipy.signal.lsim((m["A"], m["B"][:, [u]], m["C"], m["D"][:, [u]]), force * np.ones_like(t), t)
    outs = ["libration.pitch", "tension.B"]
    sv = {"planet.J2": 0.0, "solver.relTol": 1e-9}
    base = helpers.simulate(sv, 3000.0, 10.0, outs)
    pushed = helpers.simulate({**sv, "endB.thrust.alongTrack": force}, 3000.0, 10.0, outs)
    for name in outs:
        k = names["outputs"].index(name)
        nonlinear = pushed[name] - base[name]
        linear = z[:, k]
        scale = np.max(np.abs(nonlinear))
        err = np.max(np.abs(linear - nonlinear)) / scale
        record(f"linear model: {name} step response vs nonlinear (peak {scale:.3e})", f"max diff {err:.2e} of the peak")
        assert err < 1e-2, (name, err)


def test_export_errors_name_the_path_and_leave_nothing(tmp_path):
    """A path that cannot be written is refused with a message naming it,
    and no file (nor temporary file) is left; a slack tether has no
    linear model, and says so."""
    missing = tmp_path / "no-such-dir" / "model.mat"
    res, _ = export(tmp_path, {}, name="unused.mat")
    assert res.returncode == 0, res.stderr
    res = subprocess.run([str(TOOL), "--out", str(missing)], capture_output=True, text=True, timeout=300)
    assert res.returncode != 0
    assert str(missing) in res.stderr and "cannot write the linear model" in res.stderr, res.stderr
    assert not missing.parent.exists()
    res, out = export(tmp_path, {"init.equilibriumStretch": "false"}, name="slack.mat")
    assert res.returncode != 0 and "slack" in res.stderr, res.stderr
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["unused.mat"]
    res, _ = export(tmp_path, {"tether.EA": "-1"}, name="bad.mat")
    assert res.returncode != 0 and "tether.EA = -1 N is outside the allowed range" in res.stderr, res.stderr


def test_export_after_a_deployment_step(tmp_path):
    """--time T takes the model at T s: after 500 s of a 2 m/s deployment
    of a 2 km tether the model has the segments inserted since and its
    operating time is 500 s."""
    res, out = export(tmp_path, {"tether.length": 2000.0, "reel.rate": 2.0}, time=500.0)
    assert res.returncode == 0, res.stderr
    m, names = load(out)
    assert float(m["t"][0, 0]) == 500.0
    nodes = {s.split("]")[0] for s in names["states"] if s.startswith("node[")}
    assert len(nodes) >= 20


def test_the_importer_export_is_the_tools(tmp_path):
    """From inside an importer (fmpy), analysis.exportFile writes at
    initialization the same bytes as the command-line tool for the same
    settings: one implementation behind both."""
    path = tmp_path / "in-fmpy.mat"
    settings = {"planet.J2": 0.0, "tether.segments": 12}
    helpers.simulate({**settings, "analysis.exportFile": str(path)}, 10.0, 10.0, ["tension.A"])
    res, out = export(tmp_path, settings, name="tool.mat")
    assert res.returncode == 0, res.stderr
    assert path.read_bytes() == out.read_bytes()


def test_the_export_time_and_its_rearming(tmp_path):
    """analysis.exportTime picks the first communication point at or after
    it; setting the file (or time) again re-arms the export, so one run can
    write several models; a file that cannot be written gives fmi2Error
    with a message naming it, and nothing is left behind."""
    first, second = tmp_path / "t500.mat", tmp_path / "t800.mat"
    with helpers.Slave(logging_on=True) as s:
        s.initialize({"tether.length": 2000.0, "reel.rate": 2.0, "analysis.exportFile": str(first), "analysis.exportTime": 450.0})
        for k in range(5):
            s.fmu.doStep(currentCommunicationPoint=100.0 * k, communicationStepSize=100.0)
        assert float(scipy.io.loadmat(str(first))["t"][0, 0]) == 500.0
        s.set({"analysis.exportFile": str(second), "analysis.exportTime": 800.0})
        for k in range(5, 9):
            s.fmu.doStep(currentCommunicationPoint=100.0 * k, communicationStepSize=100.0)
        assert float(scipy.io.loadmat(str(second))["t"][0, 0]) == 800.0
        bad = tmp_path / "missing" / "model.mat"
        s.set({"analysis.exportFile": str(bad), "analysis.exportTime": 0.0})
        with pytest.raises(Exception):
            s.fmu.doStep(currentCommunicationPoint=900.0, communicationStepSize=100.0)
        assert f'cannot write the linear model to "{bad}"' in s.log_text(), s.log_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t500.mat", "t800.mat"]


def test_a_slack_tether_warns_and_writes_nothing(tmp_path):
    """An export when the tether is slack is a warning, not an error: the
    run goes on and no file appears."""
    path = tmp_path / "slack.mat"
    with helpers.Slave(logging_on=True) as s:
        s.initialize({"init.equilibriumStretch": False, "analysis.exportFile": str(path)})
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=10.0)
        assert "no linear model" in s.log_text() and "slack" in s.log_text(), s.log_text()
    assert not path.exists()


def test_the_examples_run(tmp_path):
    """examples/libration_control.py (Bode and root locus from the exported
    model: the uncontrolled tension-mode reel diverges, K_L = K_V = 1
    stabilises it) and examples/modes_deployment.py (short: 1 to 1.5 km)
    run and write their plots."""
    import sys

    for script, args, png in (("libration_control.py", [], "libration_control.png"),
                              ("modes_deployment.py", ["--to", "1500"], "modes_deployment.png")):
        res = subprocess.run([sys.executable, str(helpers.REPO / "examples" / script), *args],
                             capture_output=True, text=True, timeout=600)
        assert res.returncode == 0, res.stderr[-2000:]
        assert (helpers.REPO / "target" / "results" / png).is_file()
        if script == "libration_control.py":
            assert "closed loop stable: True" in res.stdout, res.stdout
