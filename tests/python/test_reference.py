"""The FMU against an independent reference integration of the same equations.

reference_model.py implements the lumped-mass model (docs/physics.md sections 2-4) in plain
numpy, in absolute ECI coordinates, integrated with scipy's DOP853 at
rtol = 1e-13 (atol 1e-7 m on positions, 1e-10 m/s on velocities). Here the FMU
is run on the same case and every compared output's time history (every 5 s)
must match the reference.

The case (the brief's "default-like case with something moving"): N = 8
segments, L = 20 km, default masses, EA, density and orbit, J2 on, A free, no
reel, init.pitch = 0.1 rad, init.rollRate = 1e-4 rad/s, unstretched start
(init.equilibriumStretch = false), so the tether bounces (period ~62.7 s).

Finding (measured while writing this test, see the report): with an
unstretched start the axial bounce returns to zero stretch once per period
(the massless bounce is x(t) = e_eq (1 - cos wt)); the tether grazes slack at
t ~ 62, 125, 190, 255 s, ... Grazing a non-smooth force law (tension kinks, or
with damping jumps, at zero strain) is a square-root singularity of the flow:
each episode multiplies the sensitivity to the state by ~5-10. A 1 nm change
of one initial ECI coordinate (its float64 rounding level) changes the tension
at 600 s by 0.1-0.5 N, a 1e-12 m/s change of one node velocity by up to 7 N.
No two correct integrations (not even the reference at two tolerances) agree
over 600 s to the brief's tolerances for this case, so

- the grazing cases (damping 200 and 0) are compared at the brief's
  tolerances over the first bounce period, before the first slack episode
  (t <= 60 s); beyond it the deviations are recorded, not asserted, together
  with the reference's own spread between two tolerances, which is of the
  same size;
- the same case with strong Kelvin-Voigt damping (1e5 N s, damping ratio of
  the bounce ~0.05) never grazes after the start and is compared over the full
  600 s at the same tolerances.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

import helpers
import reference_model as rm

STOP = 600.0  # s
DT = 5.0  # s, FMU output interval (= communication step)
WINDOW = 60.0  # s, predictable window of the grazing cases (first bounce period)
TIMES = np.arange(0.0, STOP + 0.5 * DT, DT)
FINE = 20  # reference samples per output interval
FINE_TIMES = np.arange(0.0, STOP + 0.5 * DT / FINE, DT / FINE)  # 0.25 s, exact in binary

CASE = rm.Params(N=8, L=20e3, pitch=0.1, roll_rate=1e-4)  # defaults otherwise; J2 on

# damping 200 N s: the FMU default (damping/EA = 2e-3 s). 0: no damping.
# 1e5 N s: the bounce's damping ratio is zeta = c w / (2 EA) = 1e5 * 0.1002 /
# 2e5 = 0.050, so after the first overshoot each later minimum of the
# stretch is >= e_eq (1 - exp(-2 pi zeta)) = 0.27 e_eq > 0: never slack again.
GRAZING = (200.0, 0.0)
TAUT = 1e5

# Reference integration: the main run and the convergence check run.
REF_RTOL, REF_ATOL_POS, REF_ATOL_VEL = 1e-13, 1e-7, 1e-10
CHECK_RTOL, CHECK_ATOL_POS, CHECK_ATOL_VEL = 1e-12, 1e-6, 1e-9

ANGLES = ("libration.pitch", "libration.roll")
ENDB = ("endB.position.x", "endB.position.y", "endB.position.z")

_REF: dict = {}


def reference(damping: float) -> dict:
    """Reference results for CASE with the given damping, computed once."""
    if damping not in _REF:
        p = CASE.with_(damping=damping)
        t0 = time.perf_counter()
        # The main run is sampled every 0.25 s (to look for slack between the
        # 5 s output samples), and its outputs are taken every 20th sample.
        fine, sol = rm.simulate(p, FINE_TIMES, REF_RTOL, REF_ATOL_POS, REF_ATOL_VEL)
        wall_main = time.perf_counter() - t0
        main = {k: v[::FINE] for k, v in fine.items()}
        np.testing.assert_array_equal(main["time"], TIMES)
        t0 = time.perf_counter()
        check, _ = rm.simulate(p, TIMES, CHECK_RTOL, CHECK_ATOL_POS, CHECK_ATOL_VEL)
        wall_check = time.perf_counter() - t0
        # Smallest segment strain on the 0.25 s grid.
        tf = sol.t
        n = p.N + 1
        r = sol.y[: 3 * n].T.reshape(len(tf), n, 3)
        d = np.diff(r, axis=1)
        strain_min = (np.linalg.norm(d, axis=2) / (p.L / p.N) - 1.0).min(axis=1)
        _REF[damping] = {
            "params": p,
            "main": main,
            "check": check,
            "wall_main": wall_main,
            "wall_check": wall_check,
            "nfev": sol.nfev,
            "fine_t": tf,
            "strain_min": strain_min,
        }
    return _REF[damping]


def tolerances(ref: dict) -> dict:
    """The brief's tolerances, absolute, per output.

    - tension.A/B: 1e-6 of that tension's maximum over the run (~8e-5 N). The
      tension is EA times a strain that is a small difference of ECI positions,
      so it is the most sensitive output.
    - elongation: 1e-6 of its maximum (~1.6e-5 m).
    - pitch, roll: 1e-8 rad.
    - endB.position.*: 1e-3 m.

    Margins. The reference is converged far below these (its 1e-12 vs 1e-13
    spread is asserted below to be < tol/5; measured <= 0.1 tol for the
    tension, <= 2e-3 tol for the rest). The FMU at relTol = 1e-10 controls
    each step's position error to ~relTol l = 2.5e-7 m (l = 2.5 km): a strain
    error ~1e-10, i.e. EA 1e-10 = 1e-5 N = 1.2e-7 of the tension scale, an
    elongation error ~N 2.5e-7 m = 1.3e-7 of its scale, an angle error
    ~2.5e-7 m / 20 km ~ 1e-11 rad and a position error ~2.5e-7 m per step.
    The tolerances are 8x (tension) to 1000x (angles) above one step's error,
    which leaves room for the accumulation over the steps.
    """
    main = ref["main"]
    tol = {}
    for name in rm.OUTPUTS:
        if name.startswith("tension") or name == "elongation":
            tol[name] = 1e-6 * float(np.max(np.abs(main[name])))
        elif name in ANGLES:
            tol[name] = 1e-8
        else:
            tol[name] = 1e-3
    return tol


def scale(ref: dict, name: str) -> float:
    """Scale of an output for relative error reports: its max |value| for
    tensions and elongation, 1 rad for the angles, L for the positions."""
    if name in ANGLES:
        return 1.0
    if name in ENDB:
        return ref["params"].L
    return float(np.max(np.abs(ref["main"][name])))


def run_fmu(record, damping, method, rel_tol):
    sv = CASE.with_(damping=damping).fmu_start_values()
    sv.update({"solver.method": method, "solver.relTol": rel_tol})
    t0 = time.perf_counter()
    res = helpers.simulate(sv, STOP, DT, rm.OUTPUTS)
    record(f"wall time FMU method {method}, relTol {rel_tol:g}, 600 s [s]", f"{time.perf_counter() - t0:.2f}")
    # fmpy records the initial state and the state after every doStep.
    np.testing.assert_allclose(res["time"], TIMES, rtol=0, atol=1e-9)
    return res


def record_reference(record, ref, mask):
    record("wall time reference rtol 1e-13 / 1e-12, 600 s [s]", f"{ref['wall_main']:.2f} / {ref['wall_check']:.2f}")
    record("reference rhs evaluations (rtol 1e-13)", ref["nfev"])
    tol = tolerances(ref)
    for name in rm.OUTPUTS:
        spread = np.abs(ref["check"][name] - ref["main"][name])
        record(
            f"reference rtol 1e-12 vs 1e-13 max |diff| {name} (compared part; full 600 s)",
            f"{spread[mask].max():.2e} ({spread[mask].max() / tol[name]:.2e} tol); {spread.max():.2e}",
        )


def check_against_reference(record, ref, res, mask, tol_of, label):
    """Assert |FMU - reference| <= tol_of[name] on the masked samples; record
    the errors. Returns the failures (name, err, tol)."""
    failures = []
    for name in rm.OUTPUTS:
        err = np.abs(res[name] - ref["main"][name])
        e = float(err[mask].max())
        record(
            f"{label} max |FMU - ref| {name}",
            f"{e:.3e} (rel. to scale {e / scale(ref, name):.2e}, {e / tol_of[name]:.2e} of tol {tol_of[name]:.2e})",
        )
        if not e <= tol_of[name]:
            k = int(np.flatnonzero(mask)[np.argmax(err[mask])])
            failures.append((name, e, tol_of[name], float(TIMES[k])))
    return failures


# --------------------------------------------------------------------------
# 1. relTol = 1e-10, both integrators
# --------------------------------------------------------------------------


@pytest.mark.parametrize("method", [1, 2], ids=["implicit", "explicit"])
@pytest.mark.parametrize("damping", GRAZING, ids=["damping200", "damping0"])
def test_grazing_case_first_bounce(record, fmu_path, damping, method):
    """Unstretched start: compared over the first bounce period (t <= 60 s),
    before the first slack episode; beyond it recorded only (module doc)."""
    ref = reference(damping)
    mask = TIMES <= WINDOW + 1e-9
    record_reference(record, ref, mask)
    tol = tolerances(ref)

    # The window really lies before the first slack episode (after the
    # unstretched start itself, where the strain is ~0 by construction).
    ft, smin = ref["fine_t"], ref["strain_min"]
    first_slack = float(ft[(ft > 5.0) & (smin <= 0.0)][0])
    record("reference first slack after the start [s]", f"{first_slack:.2f}")
    assert first_slack > WINDOW, first_slack
    # The bounce is exercised: the tension rises from 0 to its peak (~86 N)
    # and falls back to a few N within the window.
    ta = ref["main"]["tension.A"][mask]
    assert ta.max() > 50.0 and ta[-1] < 0.2 * ta.max(), (ta.max(), ta[-1])

    # The reference is good enough to judge the FMU with on the window.
    for name in rm.OUTPUTS:
        spread = np.abs(ref["check"][name] - ref["main"][name])[mask].max()
        assert spread < tol[name] / 5, (name, spread, tol[name])

    res = run_fmu(record, damping, method, 1e-10)
    failures = check_against_reference(record, ref, res, mask, tol, f"t <= {WINDOW:g} s")

    # Beyond the window: recorded, not asserted. The reference's own spread
    # between rtol 1e-12 and 1e-13 is shown next to the FMU's deviation; both
    # grow by ~5-10x at every slack episode.
    late = ~mask
    for name in rm.OUTPUTS:
        dev = np.abs(res[name] - ref["main"][name])[late].max()
        spread = np.abs(ref["check"][name] - ref["main"][name])[late].max()
        record(
            f"60-600 s (unpredictable) max |FMU - ref| {name} vs reference self-spread",
            f"{dev:.2e} ({dev / tol[name]:.1e} tol) vs {spread:.2e}",
        )
    assert not failures, failures


@pytest.mark.parametrize("method", [1, 2], ids=["implicit", "explicit"])
def test_taut_case_600s(record, fmu_path, method):
    """The same case with damping 1e5 N s: never slack after the start, so the
    solution is well conditioned and the whole 600 s is compared."""
    ref = reference(TAUT)
    mask = np.ones_like(TIMES, dtype=bool)
    record_reference(record, ref, mask)
    tol = tolerances(ref)

    # Well conditioned: no slack after the first 5 s (the start is at zero
    # strain by construction) and the tension stays well away from zero after
    # the first rise; measured min ~10 N.
    ft, smin = ref["fine_t"], ref["strain_min"]
    assert smin[ft > 5.0].min() > 0.0, smin[ft > 5.0].min()
    late = TIMES >= 20.0
    tmin = min(ref["main"]["tension.A"][late].min(), ref["main"]["tension.B"][late].min())
    record("reference min tension after 20 s [N]", f"{tmin:.3f}")
    assert tmin > 1.0, tmin
    for name in rm.OUTPUTS:
        spread = np.abs(ref["check"][name] - ref["main"][name]).max()
        assert spread < tol[name] / 5, (name, spread, tol[name])

    res = run_fmu(record, TAUT, method, 1e-10)
    failures = check_against_reference(record, ref, res, mask, tol, "0-600 s")
    assert not failures, failures


# --------------------------------------------------------------------------
# 2. The FMU's default tolerance: relTol = 1e-6, implicit
# --------------------------------------------------------------------------


def default_tolerance_bounds(ref: dict) -> dict:
    """Bounds at relTol = 1e-6 (the FMU's default).

    The FMU controls each step's node-position error to ~relTol times the
    segment length l. So, per step:
    - strain error ~relTol, tension error ~EA relTol = 0.1 N (1.2e-3 of the
      ~80 N scale): the bound for tension.A/B;
    - segment-length errors of ~relTol l over N segments: elongation error
      ~relTol L = 0.02 m (1.3e-3 of the ~16 m scale);
    - node (and so B's absolute) position error ~relTol l = 2.5e-3 m per step;
      bound relTol L = 0.02 m, which allows the accumulation over the steps;
    - an angle is a lateral offset over L: error ~relTol l / L; bound
      relTol = 1e-6 rad, a factor N = 8 above.
    These are a step's worth of error in each output's own scale, an upper
    bound: an error control that weighs a segment's axial error against its
    strain rather than its length does better (measured: 2e-2 of the tension
    bound, < 1e-2 of the others). A formulation that lost the relative digits
    at 7e6 m, or error control scaled to the orbit radius (7e6 relTol = 7 m),
    exceeds them by orders of magnitude.
    """
    p = ref["params"]
    rt = 1e-6
    b = {}
    for name in rm.OUTPUTS:
        if name.startswith("tension"):
            b[name] = p.EA * rt
        elif name == "elongation":
            b[name] = rt * p.L
        elif name in ANGLES:
            b[name] = rt
        else:
            b[name] = rt * p.L
    return b


@pytest.mark.parametrize("damping", GRAZING + (TAUT,), ids=["damping200", "damping0", "damping1e5"])
def test_default_tolerance_accuracy(record, fmu_path, damping):
    ref = reference(damping)
    # Grazing cases: the first bounce period only (module doc); taut: 600 s.
    mask = TIMES <= WINDOW + 1e-9 if damping in GRAZING else np.ones_like(TIMES, dtype=bool)
    res = run_fmu(record, damping, 1, 1e-6)
    span = f"t <= {WINDOW:g} s" if damping in GRAZING else "0-600 s"
    failures = check_against_reference(record, ref, res, mask, default_tolerance_bounds(ref), f"relTol 1e-6 {span}")
    assert not failures, failures
