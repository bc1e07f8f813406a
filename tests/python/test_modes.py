"""The linear analysis (analysis.modes) through the packaged FMU: its modes
outputs against docs/physics.md sections 5 and 9 and against the nonlinear FMU's
own free response.

Every expected value comes from a formula (seed 001 Table 1 cases, the bar
with end masses, Kelvin-Voigt damping) or from the nonlinear simulation, never
from the analysis itself. J2 is off (planet.J2 = 0): it shifts the libration
periods by about 0.1%, which the formulas do not have.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import helpers
from helpers import ALTITUDE, EA, G0, LENGTH, MASS_A, MASS_B, RADIUS, RHO_L

K = 8
KIND = {"pitch": 1, "roll": 2, "longitudinal": 3, "in-plane": 4, "out-of-plane": 5, "attitude A": 6, "attitude B": 7, "reel": 8}
MODE_OUTPUTS = (
    [f"modes.period[{k}]" for k in range(1, K + 1)]
    + [f"modes.damping[{k}]" for k in range(1, K + 1)]
    + [f"modes.kind[{k}]" for k in range(1, K + 1)]
    + [f"modes.order[{k}]" for k in range(1, K + 1)]
    + ["modes.fastestPeriod", "modes.explicitStep", "modes.time", "tension.A", "tension.B"]
)
OMEGA = helpers.orbit_rate(RADIUS + ALTITUDE)


def analyse(start_values, stop=1.0, extra=()):
    """The modes outputs at initialization (the first output row)."""
    sv = {"analysis.modes": True, "planet.J2": 0.0, **start_values}
    res = helpers.simulate(sv, stop, stop, MODE_OUTPUTS + list(extra))
    row = res[0]
    modes = [
        {
            "period": float(row[f"modes.period[{k}]"]),
            "damping": float(row[f"modes.damping[{k}]"]),
            "kind": int(row[f"modes.kind[{k}]"]),
            "order": int(row[f"modes.order[{k}]"]),
        }
        for k in range(1, K + 1)
    ]
    return modes, row


def mode(modes, kind, order=1):
    found = [m for m in modes if m["kind"] == KIND[kind] and m["order"] == order]
    assert found, f"no {kind} mode of order {order} among the lowest {K}: {modes}"
    return found[0]


def bar_frequencies(ea, rho, length, m_a, m_b, count):
    """The first `count` axial frequencies (rad/s) of a free bar (EA, rho,
    L) with end masses m_A and m_B (docs/physics.md section 9):
    tan(kL) = (p + q) / (p q - 1), p = m_A k / rho, q = m_B k / rho, omega = k sqrt(EA/rho).
    Written as f(k) = (p q - 1) sin(kL) - (p + q) cos(kL) = 0, which has no poles."""
    c = math.sqrt(ea / rho)

    def f(k):
        p, q = m_a * k / rho, m_b * k / rho
        return (p * q - 1.0) * math.sin(k * length) - (p + q) * math.cos(k * length)

    ks = np.linspace(1e-9, (count + 1) * math.pi / length, 200000)
    vals = [f(k) for k in ks]
    roots = []
    for a, b, fa, fb in zip(ks[:-1], ks[1:], vals[:-1], vals[1:]):
        if fa * fb < 0:
            roots.append(brentq(f, a, b, xtol=1e-15))
    return [k * c for k in roots[:count]]


@pytest.mark.parametrize("length", [20e3, 2e3])
def test_libration_periods_table1(length, record):
    """Cases 5 and 6: pitch 2 pi / (sqrt 3 Omega), roll pi / Omega, within 0.5%
    (issue). Both hold for a straight line of any mass distribution to
    first order in L / r: the gravity gradient varies along the line, and
    the exact equilibrium tension is lower than 3 m_red Omega^2 L by a term
    in L / r. That term is what remains: 3.2e-3 (pitch) and 2.2e-3 (roll)
    at 20 km (L / r = 3e-3), ten times less at 2 km, whatever the tether's
    mass (measured: the same to 1e-5 at 1e-6 kg/m). So the bound is 0.5%
    at 20 km and 0.05% at 2 km."""
    modes, _ = analyse({"tether.length": length})
    pitch, roll = mode(modes, "pitch"), mode(modes, "roll")
    exp_pitch, exp_roll = 2 * math.pi / (math.sqrt(3) * OMEGA), math.pi / OMEGA
    e_p, e_r = helpers.rel_err(pitch["period"], exp_pitch), helpers.rel_err(roll["period"], exp_roll)
    km = f"{length / 1e3:.0f} km"
    record(f"modes: pitch period, {km} [s] (formula {exp_pitch:.1f})", f"{pitch['period']:.2f}, rel err {e_p:.2e}")
    record(f"modes: roll period, {km} [s] (formula {exp_roll:.1f})", f"{roll['period']:.2f}, rel err {e_r:.2e}")
    bound = 5e-3 * length / 20e3
    assert e_p < bound and e_r < bound
    # No dissipation acts on a libration (the damper acts on strain rates).
    assert abs(pitch["damping"]) < 1e-6 and abs(roll["damping"]) < 1e-6
    assert modes[0]["kind"] == KIND["pitch"] and modes[1]["kind"] == KIND["roll"]


def test_first_lateral_string_mode_with_a_heavy_subsatellite(record):
    """Case 8: 2 L sqrt(rho / T) within 2% (issue). With B at 10 t the
    tether's 100 kg changes the tension along it by 1% (the formula wants it
    uniform: T is taken as the mean of the two ends); the gravity gradient
    and Coriolis terms shift the string mode by (Omega / omega)^2 ~ 1e-3."""
    modes, row = analyse({"endB.mass": 1e4})
    tension = 0.5 * (row["tension.A"] + row["tension.B"])
    expected = 2 * LENGTH * math.sqrt(RHO_L / tension)
    for kind in ("in-plane", "out-of-plane"):
        m = mode(modes, kind)
        err = helpers.rel_err(m["period"], expected)
        record(f"modes: first lateral {kind} period [s] (formula {expected:.2f})", f"{m['period']:.2f}, rel err {err:.2e}")
        assert err < 2e-2


def test_bounce_of_a_hanging_tip_mass_and_its_damping(record):
    """Case 7 and the Kelvin-Voigt damping ratio, in uniform gravity (no
    gravity-gradient stiffness): A fixed, a 500 kg tip on 100 m of tether.
    The first longitudinal mode is the bar with a fixed end and a tip mass,
    beta tan(beta) = rho L / m_tip, within 1% (issue); the lumped mesh of 20
    segments errs by (beta / 20)^2 / 24, far less. Its damping ratio is
    zeta = c omega / (2 EA) within 2% (issue): Kelvin-Voigt damping is
    proportional to the axial stiffness, so the formula is exact for an
    axial mode; the prestress's lateral stiffness, which the damping does not
    follow, is not in an axial mode."""
    c = 2000.0
    sv = {
        "gravity.model": 2,
        "endA.fixed": True,
        "init.deployUp": False,
        "tether.length": 100.0,
        "tether.damping": c,
    }
    modes, _ = analyse(sv)
    m = mode(modes, "longitudinal")
    expected = helpers.bar_tip_mass_period(EA, RHO_L, 100.0, MASS_B)
    err = helpers.rel_err(m["period"], expected)
    record(f"modes: hanging bounce period [s] (formula {expected:.4f})", f"{m['period']:.4f}, rel err {err:.2e}")
    assert err < 1e-2
    zeta = c * (2 * math.pi / expected) / (2 * EA)
    e_z = helpers.rel_err(m["damping"], zeta)
    record(f"modes: hanging bounce damping ratio (formula {zeta:.3e})", f"{m['damping']:.3e}, rel err {e_z:.2e}")
    assert e_z < 2e-2
    # The swings of the hanging line come first: a pendulum of the stretched
    # length, 2 pi sqrt((L + m g L / EA) / g) = 20.5 s, in both lateral
    # planes (the line's 0.5 kg against the tip's 500 kg: 1e-3).
    swing = 2 * math.pi * math.sqrt((100.0 + MASS_B * G0 * 100.0 / EA) / G0)
    for m in modes[:2]:
        assert m["period"] == pytest.approx(swing, rel=2e-3)


def test_bounce_in_orbit_against_the_bar_with_end_masses(record):
    """Case 7 in orbit with the tether's mass: the bar with end masses m_A
    and m_B, tan(kL) = (p + q)/(p q - 1) (docs/physics.md section 9), within 1%
    (issue). A soft tether (EA 1e3 N, 4% strain) brings the bounce among the
    lowest eight modes, and there the orbit matters (Omega^2 is 1.4% of
    omega^2): in Hill's equations the separation's radial motion feels the
    bar's stiffness and the tidal -3 Omega^2, its along-track motion the
    libration's 3 Omega^2, and Coriolis couples them:
    (s^2 + w_bar^2 - 3 Omega^2)(s^2 + 3 Omega^2) + 4 Omega^2 s^2 = 0, whose
    fast root is the bounce (omega^2 = w_bar^2 + Omega^2 to first order)."""
    ea = 1e3
    modes, _ = analyse({"tether.EA": ea, "tether.damping": 0.0})
    m = mode(modes, "longitudinal")
    w_bar = bar_frequencies(ea, RHO_L, LENGTH, MASS_A, MASS_B, 1)[0]
    # x = s^2: x^2 + (w_bar^2 + 4 W^2) x + 3 W^2 (w_bar^2 - 3 W^2) = 0.
    b, c = w_bar**2 + 4 * OMEGA**2, 3 * OMEGA**2 * (w_bar**2 - 3 * OMEGA**2)
    x_fast = (-b - math.sqrt(b * b - 4 * c)) / 2
    expected = 2 * math.pi / math.sqrt(-x_fast)
    err = helpers.rel_err(m["period"], expected)
    record(f"modes: orbit bounce period, EA 1e3 N [s] (formula {expected:.2f})", f"{m['period']:.2f}, rel err {err:.2e}")
    assert err < 1e-2


def test_orbiter_attitude_pendulum(record):
    """Case 10 for the orbiter of Table 1 (I = 1e7 kg m^2 about every axis,
    attachment 10 m up), within 1% (issue), with T the tension at A: its
    in-plane attitude mode is the pendulum 2 pi sqrt(I / (T d)) (the frame
    turns about the same axis, the isotropic body has no gravity-gradient
    torque); its out-of-plane one is stiffened by the frame's rotation:
    for an isotropic body the roll about the line (no stiffness) and the
    out-of-plane swing are coupled gyroscopically, omega^2 = T d / I +
    Omega^2. The lumped tether mass at A's node (2.5 kg) adds m d^2 =
    250 kg m^2 to I (2.5e-5)."""
    sv = {"endA.rigid": True, "endA.attachment.x": 10.0}
    modes, row = analyse(sv)
    att = sorted((m["period"] for m in modes if m["kind"] == KIND["attitude A"]), reverse=True)
    assert len(att) == 2, modes
    stiffness = row["tension.A"] * 10.0 / 1e7
    in_plane = 2 * math.pi / math.sqrt(stiffness)
    out_of_plane = 2 * math.pi / math.sqrt(stiffness + OMEGA**2)
    for measured, expected, label in [(att[0], in_plane, "in-plane"), (att[1], out_of_plane, "out-of-plane")]:
        err = helpers.rel_err(measured, expected)
        record(f"modes: orbiter {label} attitude period [s] (formula {expected:.1f})", f"{measured:.1f}, rel err {err:.2e}")
        assert err < 1e-2


def test_mesh_convergence_of_the_lowest_modes(record):
    """The lowest modes converge as the mesh is refined from 20 to 200
    segments. The lumped-mass string's k-th mode is low by the factor
    sin(x) / x, x = k pi / (2 N), so a 20-segment period is longer than the
    converged one by (k pi / N)^2 / 24 (4.1e-3 for k = 2); each is checked
    within 1.25 times that (the tension varies along the heavy tether), and
    the librations, which hardly bend the line, within 1e-4."""
    coarse, _ = analyse({"tether.segments": 20})
    fine, _ = analyse({"tether.segments": 200})
    worst = 0.0
    for kind, order in [("pitch", 1), ("roll", 1), ("in-plane", 1), ("out-of-plane", 1), ("in-plane", 2), ("out-of-plane", 2)]:
        a, b = mode(coarse, kind, order)["period"], mode(fine, kind, order)["period"]
        err = (a - b) / b
        lead = (order * math.pi / 20) ** 2 / 24 - (order * math.pi / 200) ** 2 / 24
        bound = 1e-4 if kind in ("pitch", "roll") else 1.25 * lead
        worst = max(worst, abs(err))
        record(f"modes: {kind} {order}, 20 vs 200 segments (leading term {lead:.2e})", f"{err:.2e}")
        assert abs(err) < bound, (kind, order, a, b)


@pytest.mark.parametrize("axis", ["pitch", "roll"])
def test_linear_periods_match_the_nonlinear_free_response(axis, record):
    """The FMU's own nonlinear libration, released at 0.01 rad, rings at the
    analysed period within 0.5% (issue): a least-squares sinusoid fit over 3
    periods sampled every 10 s; the amplitude lengthens the period by
    (2 theta0)^2 / 16 = 2.5e-5."""
    modes, _ = analyse({})
    predicted = mode(modes, axis)["period"]
    sv = {"planet.J2": 0.0, f"init.{axis}": 0.01}
    res = helpers.simulate(sv, 3.0 * predicted, 10.0, [f"libration.{axis}"])
    measured = helpers.dominant_period(res["time"], res[f"libration.{axis}"], 0.5 * predicted, 2.0 * predicted)
    err = helpers.rel_err(measured, predicted)
    record(f"modes: nonlinear {axis} period [s] (analysis {predicted:.1f})", f"{measured:.1f}, rel err {err:.2e}")
    assert err < 5e-3


def test_fastest_mode_and_the_explicit_step(record):
    """The fastest mode is the mesh's highest axial wave: for a chain of
    masses rho l between heavy ends, omega_max = 2 (c / l) cos(pi / (2 N)),
    c = sqrt(EA / rho) (within 1%: B's 500 kg and the librations' stiffness
    are not quite a fixed end). Seed 002 eq. 8 bounds an explicit step by
    l / c = 2 / omega_max for the central-difference method; for
    Dormand-Prince 5(4) the bound depends on the mode's damping (its
    stability region touches the imaginary axis only up to 1.0): with the
    default damping (zeta 0.009 on that mode) it is 1.85 / omega_max. The
    explicit integrator then confirms it: at a tolerance that asks far more
    steps than the slow motion needs, its step size controller settles at
    the stability bound, so its mean step is within 10% below it."""
    n = 20
    _, row = analyse({})
    c = math.sqrt(EA / RHO_L)
    l = LENGTH / n
    w_max = 2 * (c / l) * math.cos(math.pi / (2 * n))
    err = helpers.rel_err(row["modes.fastestPeriod"], 2 * math.pi / w_max)
    record(f"modes: fastest period [s] (chain formula {2 * math.pi / w_max:.4f})", f"{row['modes.fastestPeriod']:.4f}, rel err {err:.2e}")
    assert err < 1e-2
    step = row["modes.explicitStep"]
    record("modes: explicit step [s] (seed 002 eq. 8 l/c = %.4f)" % (l / c), f"{step:.4f}")
    assert 0.8 * (l / c) < step < 1.0 * (l / c)
    stop = 2000.0
    res = helpers.simulate({"planet.J2": 0.0, "solver.method": 2, "solver.relTol": 1e-3}, stop, stop, ["solver.steps"])
    mean = stop / float(res["solver.steps"][-1])
    record(f"modes: explicit integrator's mean step [s] (bound {step:.4f})", f"{mean:.4f}")
    assert 0.9 * step < mean <= 1.0 * step


def test_the_modes_follow_a_deployment(record):
    """With analysis.interval the modes follow the state: during a
    deployment from 2 to 6 km (reel.rate 2 m/s), each analysis's first
    lateral mode is the string of that moment, 2 L sqrt(rho / T), within 3%:
    T is the mean of the two ends' tensions, which differ by up to 6% along
    the heavy tether (the formula wants it uniform), and the operating point
    is frozen in time (the payout speed against the wave speed sqrt(T / rho),
    60 m/s, is a 1e-3 correction). modes.time says when each analysis was
    made."""
    sv = {"analysis.modes": True, "analysis.interval": 500.0, "planet.J2": 0.0, "tether.length": 2000.0, "reel.rate": 2.0}
    res = helpers.simulate(sv, 2000.0, 100.0, MODE_OUTPUTS + ["length.unstretched"])
    times = sorted(set(float(t) for t in res["modes.time"]))
    assert times == [0.0, 500.0, 1000.0, 1500.0, 2000.0], times
    worst = 0.0
    for t in times:
        row = res[np.argmax(res["time"] >= t)]
        ks = [k for k in range(1, K + 1) if row[f"modes.kind[{k}]"] == KIND["in-plane"] and row[f"modes.order[{k}]"] == 1]
        assert ks, row
        period = float(row[f"modes.period[{ks[0]}]"])
        tension = 0.5 * (row["tension.A"] + row["tension.B"])
        expected = 2 * row["length.unstretched"] * math.sqrt(RHO_L / tension)
        err = helpers.rel_err(period, expected)
        worst = max(worst, err)
        assert err < 3e-2, (t, period, expected)
    record("modes: first lateral mode over a 2 -> 6 km deployment, worst rel err against the string", f"{worst:.2e}")


def test_trim_gives_the_curved_equilibrium_of_seed_001(record):
    """init.trim: under the electrodynamic force of a 5 A current on a nearly
    massless tether (0.2 kg against B's 500 kg: uniform tension) the
    relative equilibrium is a parabola of midpoint sag L^2 f / (8 T) off the
    chord (docs/physics.md section 5, case 14, with f the force per metre, from
    electrodynamic.force / L, and T the tension), within 2%: the sag is 1%
    of L (the parabola's own error is of order (sag / L)^2) and the dipole
    field varies by 3 L / r = 1% along the line. In an equatorial orbit
    (the untilted dipole's field is then the same all around it) the
    trimmed state stays put: over 2000 s its pitch moves by less than 1e-4
    of the swing of the same line started straight (measured 5.4e-6 rad
    against 0.067 rad). What moves it is the orbit: the net electrodynamic
    force, 2.7 N, changes the CM's orbit and with it the equilibrium
    (inclined, the load also changes around the orbit: a frozen-time
    trim)."""
    sv = {"planet.J2": 0.0, "tether.linearDensity": 1e-5, "tether.current": 5.0, "init.trim": True,
          "orbit.inclination": 0.0}
    shape = [f"shape.{a}[{k}]" for a in ("radial", "alongTrack", "normal") for k in (1, 6, 11)]
    res = helpers.simulate(sv, 2000.0, 100.0, shape + ["tension.B", "tension.A", "electrodynamic.force", "libration.pitch", "length.stretched"])
    row = res[0]
    pt = lambda k: np.array([row[f"shape.{a}[{k}]"] for a in ("radial", "alongTrack", "normal")])
    a, mid, b = pt(1), pt(6), pt(11)
    chord = (b - a) / np.linalg.norm(b - a)
    sag = np.linalg.norm((mid - a) - chord * np.dot(mid - a, chord))
    length = float(row["length.stretched"])
    tension = 0.5 * (row["tension.A"] + row["tension.B"])
    f = row["electrodynamic.force"] / length
    expected = length**2 * f / (8 * tension)
    err = helpers.rel_err(sag, expected)
    record(f"trim: electrodynamic sag [m] (L^2 f / (8 T) = {expected:.2f})", f"{sag:.2f}, rel err {err:.2e}")
    assert err < 2e-2, (sag, expected)
    drift = float(np.max(np.abs(res["libration.pitch"] - res["libration.pitch"][0])))
    straight = helpers.simulate({**sv, "init.trim": False}, 2000.0, 100.0, ["libration.pitch"])
    swing = float(np.max(np.abs(straight["libration.pitch"] - straight["libration.pitch"][0])))
    record("trim: pitch drift over 2000 s, trimmed against straight start [rad]", f"{drift:.2e} against {swing:.2e}")
    assert drift < 1e-4 * swing


def test_trim_of_a_tension_reel_finds_its_length(record):
    """A tension-mode reel braking at 45 N holds the tether where the
    gravity gradient pulls 45 N: init.trim finds that deployed length.
    With A at the CM (100 t) the heavy tether's tension at A is
    3 Omega^2 (m_B L + rho L^2 / 2) (docs/physics.md section 5, case 3), which gives L
    within 1% (the CM is 100 m above A; the line stretches by 4e-4), and
    the tether then stays: its length moves by less than 1 mm over 500 s."""
    sv = {"planet.J2": 0.0, "reel.mode": 2, "reel.tensionCommand": 45.0, "init.trim": True}
    res = helpers.simulate(sv, 500.0, 50.0, ["length.unstretched", "tension.A"])
    length = float(res["length.unstretched"][0])
    mb, rho, w2 = helpers.MASS_B, helpers.RHO_L, OMEGA**2
    estimate = (-3 * mb * w2 + math.sqrt(9 * mb**2 * w2**2 + 6 * rho * w2 * 45.0)) / (3 * rho * w2)
    err = helpers.rel_err(length, estimate)
    record(f"trim: tension-reel length [m] (heavy-tether formula {estimate:.0f})", f"{length:.1f}, rel err {err:.2e}")
    assert err < 1e-2
    assert float(res["tension.A"][0]) == pytest.approx(45.0, rel=1e-9)
    assert float(np.max(np.abs(res["length.unstretched"] - length))) < 1e-3
