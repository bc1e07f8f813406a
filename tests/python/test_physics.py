"""Physics checks against docs/physics.md section 5, through the packaged FMU.

Every expected value is computed here from the docs/physics.md formulas and the
docs/interface.md defaults; every tolerance is stated and justified where it is used.
J2 is switched off (planet.J2 = 0) unless a case needs it.
"""

import math
import time

import numpy as np
import pytest

import helpers
from helpers import EA, G0, LENGTH, MASS_A, MASS_B, MU, RADIUS, ALTITUDE, RHO_L, REL_TOL

POS = [f"end{e}.position.{c}" for e in "AB" for c in "xyz"]


def _timed(record, label, *args, **kwargs):
    t0 = time.perf_counter()
    res = helpers.simulate(*args, **kwargs)
    record(f"wall time {label} [s]", f"{time.perf_counter() - t0:.2f}")
    return res


def _radii(res):
    rA = np.sqrt(res["endA.position.x"] ** 2 + res["endA.position.y"] ** 2 + res["endA.position.z"] ** 2)
    rB = np.sqrt(res["endB.position.x"] ** 2 + res["endB.position.y"] ** 2 + res["endB.position.z"] ** 2)
    return rA, rB


# --------------------------------------------------------------------------
# Case 1: TSS-1 equilibrium tension (massless tether on the local vertical)
# --------------------------------------------------------------------------


def test_case1_tss_equilibrium_tension(record):
    mA, mB, L = MASS_A, MASS_B, LENGTH
    # Seed numbers: A at r1 = 6804 km, B 20 km above. The CM is mB L/(mA+mB)
    # above A, and orbit.altitude is the CM's altitude.
    r1_seed = 6804e3
    altitude = r1_seed + L * mB / (mA + mB) - RADIUS
    sv = {
        "planet.J2": 0.0,
        "orbit.altitude": altitude,
        "tether.linearDensity": 1e-6,  # near-massless: 0.02 kg of tether vs 500 kg at B
        "init.equilibriumStretch": True,
    }
    res = _timed(record, "case 1 (600 s)", sv, 600.0, 10.0, ["tension.A", "tension.B"] + POS)
    rA, rB = _radii(res)
    t_formula = helpers.tss_tension(rA, rB, mA, mB)  # evaluated at the simulated radii
    expected = float(np.mean(t_formula))
    for end in ("A", "B"):
        measured = float(np.mean(res[f"tension.{end}"]))
        err = helpers.rel_err(measured, expected)
        record(f"tension.{end} mean [N] (formula {expected:.4f})", f"{measured:.4f}, rel err {err:.2e}")
        # Issue: within 0.5%. The formula is exact for a massless tether; the
        # 0.02 kg tether changes it by < 1e-4, and any residual bounce of the
        # quiet start averages out over ~10 bounce periods (62 s) in 600 s.
        assert err < 5e-3, (end, measured, expected)

    # The seed's number: T = 37.66 N (docs/physics.md section 5, case 1; seed 000: "about 38 N").
    seed_t = helpers.tss_tension(r1_seed, r1_seed + L, mA, mB)
    assert seed_t == pytest.approx(37.66, abs=0.01)
    # The measured tension is the seed's 37.66 N within 1%: 0.5% of model
    # tolerance plus the 0.04% the 7.5 m equilibrium stretch adds to r2 - r1.
    assert float(np.mean(res["tension.B"])) == pytest.approx(seed_t, rel=1e-2)


# --------------------------------------------------------------------------
# Elongation = sum T_i l_i / EA (massive tether, quiet start)
# --------------------------------------------------------------------------


def test_elongation_equals_integrated_tension(record):
    sv = {"planet.J2": 0.0}
    outs = ["elongation", "length.unstretched", "length.stretched"] + helpers.PROFILE
    res = _timed(record, "elongation (600 s)", sv, 600.0, 10.0, outs)
    prof = np.column_stack([res[p] for p in helpers.PROFILE])
    seg = res["length.unstretched"] / 10.0
    # Trapezoid rule over the 11 profile points (10 intervals of L/10). The
    # profile is piecewise linear through the 20 segment-midpoint tensions,
    # and the true tension is nearly parabolic (docs/physics.md section 5, case 3, curvature
    # 3 rho_L Omega^2 ~ 2e-8 N/m^2), so quadrature error is < 1e-6 relative;
    # damping tension in a quiet start is also far below 1%. Hence 1%.
    reference = np.sum((prof[:, 1:] + prof[:, :-1]) / 2.0, axis=1) * seg / EA
    err = np.abs(res["elongation"] - reference) / reference
    record("max rel err elongation vs sum(T l)/EA", f"{err.max():.2e}")
    record("elongation [m]", f"{float(np.mean(res['elongation'])):.4f}")
    assert np.all(err < 1e-2), (res["elongation"], reference)
    # elongation is defined as stretched - unstretched (docs/interface.md)
    np.testing.assert_allclose(
        res["elongation"], res["length.stretched"] - res["length.unstretched"], rtol=1e-9, atol=1e-9
    )


# --------------------------------------------------------------------------
# Cases 5 and 6: small pitch and roll libration periods
# --------------------------------------------------------------------------


@pytest.mark.parametrize("axis", ["pitch", "roll"])
def test_cases5_6_libration_period(axis, record):
    omega = helpers.orbit_rate(RADIUS + ALTITUDE)  # r_G = CM radius, circular orbit
    expected = 2 * math.pi / (math.sqrt(3) * omega) if axis == "pitch" else math.pi / omega
    sv = {"planet.J2": 0.0, f"init.{axis}": 0.05, "tether.segments": 10}
    # Released at rest in the orbital frame, theta = theta0 cos(w t): zero
    # crossings at T/4 + k T/2; 2.4 T gives 5 crossings = 2 full periods.
    stop = 2.4 * expected
    res = _timed(record, f"{axis} libration ({stop:.0f} s)", sv, stop, 10.0, [f"libration.{axis}"])
    period, n = helpers.period_from_crossings(res["time"], res[f"libration.{axis}"])
    err = helpers.rel_err(period, expected)
    record(f"{axis} period [s] (expected {expected:.1f})", f"{period:.1f}, rel err {err:.2e} over {n} periods")
    # 1% (issue). The finite amplitude 0.05 rad lengthens the period by
    # (2 theta0)^2/16 = 6e-4 (pendulum in 2 theta); linear interpolation of
    # the crossings with 10 s samples errs by < 1e-5 of the period.
    assert n >= 2
    assert err < 1e-2, (period, expected)
    amp = float(np.max(np.abs(res[f"libration.{axis}"])))
    assert amp == pytest.approx(0.05, rel=0.05)  # energy is (nearly) conserved in the swing


# --------------------------------------------------------------------------
# Case 7: elastic bounce
# --------------------------------------------------------------------------


@pytest.mark.parametrize("tether", ["massive", "near-massless"])
def test_case7_bounce_period(tether, record):
    sv = {
        "planet.J2": 0.0,
        "endA.fixed": True,  # A infinitely massive
        "init.equilibriumStretch": False,  # released unstretched: it bounces
        "tether.damping": 0.0,
    }
    if tether == "massive":
        expected = helpers.bar_tip_mass_period(EA, RHO_L, LENGTH, MASS_B)  # 64.9 s
    else:
        sv["tether.linearDensity"] = 1e-6
        expected = helpers.spring_period(LENGTH, MASS_B, EA)  # 62.8 s
    stop = 5.5 * expected
    res = _timed(record, f"bounce {tether} ({stop:.0f} s)", sv, stop, 0.5, ["tension.B"])
    # Least-squares sinusoid fit over ~5.5 periods sampled every 0.5 s; higher
    # axial modes (period < 9 s) are nearly orthogonal to the fundamental.
    period = helpers.dominant_period(res["time"], res["tension.B"], pmin=5.0, pmax=300.0)
    err = helpers.rel_err(period, expected)
    record(f"bounce period {tether} [s] (expected {expected:.2f})", f"{period:.2f}, rel err {err:.2e}")
    # 3% (issue): the orbital effects (gravity-gradient stiffness 3 mB Omega^2
    # against EA/L, Coriolis) shift the frequency by < 1e-3, and the clipping
    # at zero tension at the bottom of each bounce is brief.
    assert err < 3e-2, (period, expected)


# --------------------------------------------------------------------------
# Case 11: hanging cable in uniform gravity
# --------------------------------------------------------------------------


def test_case11_hanging_cable(record):
    L0, ea, rho, mtip = 1000.0, 6e5, 0.05, 50.0
    sv = {
        "gravity.model": 2,  # uniform
        "endA.fixed": True,
        "init.deployUp": False,
        "init.equilibriumStretch": True,
        "tether.length": L0,
        "tether.EA": ea,
        "tether.linearDensity": rho,
        "endB.mass": mtip,
        "tether.segments": 50,
    }
    outs = helpers.PROFILE + ["elongation"] + POS
    res = _timed(record, "hanging cable (20 s)", sv, 20.0, 0.5, outs)
    g = G0
    worst = 0.0
    for k in range(2, 11):
        s_k = (k - 1) * L0 / 10.0
        expected = rho * g * (L0 - s_k) + mtip * g
        err = np.abs(res[f"tension.profile[{k}]"] - expected) / expected
        worst = max(worst, float(err.max()))
        # 1% (issue). With the end half-masses lumped at the attachment nodes,
        # the lumped-mass static tension equals the continuum one at every
        # segment midpoint, and the profile interpolates linearly between
        # midpoints, so an exact static start is exact to round-off.
        assert np.all(err < 1e-2), (k, res[f"tension.profile[{k}]"], expected)
    elong = rho * g * L0**2 / (2 * ea) + mtip * g * L0 / ea  # 1.226 m
    err_e = np.abs(res["elongation"] - elong) / elong
    record("hanging cable max rel err profile", f"{worst:.2e}")
    record(f"hanging cable elongation [m] (expected {elong:.4f})", f"{float(res['elongation'][-1]):.4f}, max rel err {err_e.max():.2e}")
    assert np.all(err_e < 1e-2)
    # Geometry: A held at the origin, B straight below at -(L0 + elongation).
    for c in "xyz":
        assert np.all(np.abs(res[f"endA.position.{c}"]) < 1e-9)
    assert np.all(np.abs(res["endB.position.x"]) < 1e-6)
    assert np.all(np.abs(res["endB.position.y"]) < 1e-6)
    assert np.all(np.abs(res["endB.position.z"] + (L0 + elong)) < 1e-2 * elong)


# --------------------------------------------------------------------------
# Case 13: energy conservation
# --------------------------------------------------------------------------


def test_case13_energy_conservation(record):
    sv = {"planet.J2": 0.0, "tether.damping": 0.0, "reel.rate": 0.0, "init.pitch": 0.1}
    t_orbit = helpers.orbit_period(RADIUS + ALTITUDE)
    res = _timed(record, "energy (2 orbits)", sv, 2 * t_orbit, 10.0, ["energy.total", "mass.total"])
    t = res["time"]
    e = res["energy.total"]
    e0 = e[0]
    drift = np.abs(e - e0) / abs(e0)
    first = drift[t <= t_orbit].max()
    second = drift[t > t_orbit].max()
    slope_per_orbit = abs(np.polyfit(t, (e - e0) / abs(e0), 1)[0]) * t_orbit
    record("energy max rel drift", f"{drift.max():.2e} (orbit 1: {first:.2e}, orbit 2: {second:.2e})")
    record("energy linear drift per orbit (rel)", f"{slope_per_orbit:.2e}")
    # Default solver.relTol = 1e-6: the relative energy drift stays below
    # 10 relTol = 1e-5 over two orbits (error control keeps each step's error
    # at relTol; a formulation that loses digits would exceed this).
    assert drift.max() < 10 * REL_TOL, drift.max()
    # Not secular. A bounded error gives orbit-2/orbit-1 ~ 1; the accumulation
    # of per-step errors of a one-step method gives a linear drift (ratio 2);
    # any accelerating growth (instability, energy pumping) gives >= 4
    # (quadratic) or more. 2.5 separates the two; the 1e-12 floor covers
    # round-off of a sum of ~6e12 J terms when the drift is tiny.
    assert second <= 2.5 * first + 1e-12, (first, second)
    # and the fitted trend over two orbits is itself at the tolerance level
    # (less than relTol per orbit).
    assert slope_per_orbit < REL_TOL, slope_per_orbit
    # The relative drift above is dominated by the orbital energy of the CM
    # (~3e12 J), which hides the tether. The energy of the motion relative to
    # the orbit is of order E_rel = m_red (Omega L)^2 (~2.7e5 J here; the
    # libration at 0.1 rad exchanges ~4e3 J with the orbit). The absolute drift
    # must be at the tolerance level of that scale, 10 relTol E_rel (~2.7 J),
    # which a formulation that lost the stretch digits (an error of ~1 m in a
    # segment length is ~50 J of strain energy) or a secular integrator drift
    # would exceed. Round-off of the 3e12 J sum is ~1e-3 J.
    omega = np.sqrt(MU / (RADIUS + ALTITUDE) ** 3)
    m_red = MASS_A * MASS_B / (MASS_A + MASS_B)
    e_rel = m_red * (omega * LENGTH) ** 2
    abs_drift = float(np.max(np.abs(e - e0)))
    record("energy max |drift| [J] vs 10 relTol m_red (Omega L)^2", f"{abs_drift:.3e} vs {10 * REL_TOL * e_rel:.3e}")
    assert abs_drift < 10 * REL_TOL * e_rel, (abs_drift, e_rel)
    m = res["mass.total"]
    assert np.all(np.abs(m - m[0]) <= 1e-12 * m[0]), "mass.total not constant"
    # mass.total = end bodies + deployed tether
    assert m[0] == pytest.approx(MASS_A + MASS_B + RHO_L * LENGTH, rel=1e-12)
    assert e0 < 0  # bound orbit: -mu m / (2a)
    assert e0 == pytest.approx(-MU * m[0] / (2 * (RADIUS + ALTITUDE)), rel=1e-4)


# --------------------------------------------------------------------------
# Implicit vs explicit integrator
# --------------------------------------------------------------------------


def test_implicit_and_explicit_agree(record):
    base = {"init.pitch": 0.05, "tether.segments": 10, "solver.relTol": 1e-8}
    outs = ["tension.A", "libration.pitch", "elongation"]
    imp = _timed(record, "implicit (1000 s, relTol 1e-8)", {**base, "solver.method": 1}, 1000.0, 10.0, outs)
    exp = _timed(record, "explicit (1000 s, relTol 1e-8)", {**base, "solver.method": 2}, 1000.0, 10.0, outs)
    np.testing.assert_array_equal(imp["time"], exp["time"])
    for name in outs:
        scale = float(np.max(np.abs(imp[name])))
        diff = float(np.max(np.abs(imp[name] - exp[name])))
        record(f"implicit-explicit max |diff| {name} / scale", f"{diff / scale:.2e}")
        # At relTol = 1e-8 each method's global error over ~16 bounce periods
        # and a third of a libration period is ~1e-6 of each signal's scale;
        # 1e-4 of the scale leaves two orders of margin, while a physics
        # difference between the two paths, or a formulation that loses the
        # relative digits at 7e6 m (~1% tension error), would show.
        assert diff <= 1e-4 * scale, (name, diff, scale)
