"""The reel in tension mode (reel.mode = tension, input reel.tensionCommand,
output reel.speed): the payout speed is a state obeying the reel's momentum
balance m_r du/dt = T_A - T_cmd (docs/physics.md section 8)."""

import math

import numpy as np

import helpers
from helpers import MASS_A, MASS_B, MU, RADIUS, ALTITUDE

TENSION = 2  # reel.mode enumeration value
M_RED = MASS_A * MASS_B / (MASS_A + MASS_B)
OMEGA = math.sqrt(MU / (RADIUS + ALTITUDE) ** 3)


def gravity_gradient_tension(length):
    """3 m_red Omega^2 L (docs/physics.md section 5, case 2, massless tether), N."""
    return 3.0 * M_RED * OMEGA**2 * length


def test_initial_reel_acceleration_is_the_tension_difference_over_its_inertia(record):
    """Just after the command changes, the reel speeds up at
    (T_A - T_cmd) / m_r: its momentum balance, before the tether has had
    time to respond (the reel-tether mode has a period of ~2 s)."""
    inertia = 10.0
    with helpers.Slave() as s:
        s.initialize({"reel.mode": TENSION, "reel.inertia": inertia, "solver.relTol": 1e-9})
        t0_tension, = s.get(["tension.A"])
        command = 30.0
        s.set({"reel.tensionCommand": command})
        dt = 0.01
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=dt)
        speed, t_after = s.get(["reel.speed", "tension.A"])
    expected = (t0_tension - command) / inertia * dt
    err = helpers.rel_err(speed, expected)
    record("reel.speed after 10 ms [m/s]", f"{speed:.6e} vs (T_A - T_cmd) dt / m_r = {expected:.6e}, rel err {err:.1e}")
    # The tension drops as the reel pays out, by (EA / l0) * s ~ 100 N/m *
    # 7e-5 m = 7e-3 N at the end of the step, 5e-4 of the 13.9 N difference
    # (half of that on average); 2e-3 bounds it with margin.
    assert err < 2e-3, (speed, expected, t_after)


def test_braking_below_the_gravity_gradient_tension_pays_out_and_above_reels_in(record):
    """A constant brake at 70% of the gravity-gradient tension lets the
    tether run out; at 130% the reel pulls it in. The sign of the payout
    speed, averaged over the reel's own oscillation, follows the sign of
    T_gg - T_cmd over the whole run, and the length changes accordingly."""
    t_gg = gravity_gradient_tension(helpers.LENGTH)
    for factor, sign in [(0.7, 1.0), (1.3, -1.0)]:
        command = factor * t_gg
        with helpers.Slave() as s:
            s.initialize({"reel.mode": TENSION, "reel.tensionCommand": command})
            rows = s.run(0.0, 600.0, 5.0, ["reel.speed", "length.unstretched", "tension.A"])
        speed, length = rows[:, 0], rows[:, 1]
        # Mean speed over each 60 s window (30 reel periods).
        windows = speed.reshape(-1, 12).mean(axis=1)
        record(
            f"T_cmd = {factor} T_gg = {command:.2f} N",
            f"length {helpers.LENGTH:.0f} -> {length[-1]:.1f} m, window-mean speeds {np.round(windows, 3).tolist()} m/s",
        )
        assert np.all(np.sign(windows) == sign), windows
        assert sign * (length[-1] - helpers.LENGTH) > 500.0, length[-1]


def rupp_feedforward(length, speed, final_length, a=4.6, b=3.5, c=3.0, mass=M_RED):
    """The nominal term of the Rupp law of docs/physics.md section 8,
    m Omega^2 [a (L_p - L_k) + b L_p' / Omega + c L_k] (N), with L_k the final
    length, so that the end state is the gravity-gradient equilibrium
    T = 3 m Omega^2 L_k (c = 3). Gains a, b, c of
    SButterfly/space-tether-simulation."""
    return mass * OMEGA**2 * (a * (length - final_length) + b * speed / OMEGA + c * final_length)


def nominal_program(l0, v0, final_length, stop):
    """The nominal length program L_p(t): the in-plane two-body model of a
    massless tether (Lagrange's equations of the pendulum of varying length
    in the orbital frame, A >> B) deployed by the nominal law itself,
    integrated by scipy's DOP853. Returns a dense solution of
    (L, L', pitch, pitch')."""
    from scipy.integrate import solve_ivp

    def rhs(_t, y):
        length, speed, th, th_dot = y
        tension = max(0.0, rupp_feedforward(length, speed, final_length))
        w = th_dot + OMEGA
        accel = length * (w * w - OMEGA**2 + 3 * OMEGA**2 * math.cos(th) ** 2) - tension / M_RED
        th_acc = -2 * speed / length * w - 3 * OMEGA**2 * math.sin(th) * math.cos(th)
        return [speed, accel, th_dot, th_acc]

    return solve_ivp(rhs, [0.0, stop], [l0, v0, 0.0, 0.0], method="DOP853", rtol=1e-10,
                     atol=1e-10, dense_output=True, max_step=10.0).sol


def rupp_command(t, length, speed, program, final_length, k_l=1.0, k_v=1.0):
    """The Rupp-type law of docs/physics.md section 8: the nominal term along the
    program plus feedback on the measured length and payout speed,
    T = T_nom(L_p, L_p') + K_L (L - L_p) + K_V (L' - L_p'), with K_L = 1 N/m and
    K_V = 1 N s/m (SButterfly). The nominal term's mass is m_red + rho L_p / 2:
    the tension at the reel of a heavy tether with A >> B is
    3 Omega^2 L (m_B + rho L / 2), and with m_red alone the 100 kg tether would
    leave the feedforward 10% short. A reel cannot push: negative commands
    are clipped to zero."""
    lp, vp = program(t)[:2]
    mass = M_RED + helpers.RHO_L * lp / 2
    nominal = rupp_feedforward(lp, vp, final_length, mass=mass)
    return max(0.0, nominal + k_l * (length - lp) + k_v * (speed - vp))


def test_rupp_law_deploys_to_20_km_and_settles_on_the_vertical(record):
    """A Rupp-type controller in the test script, sampled every second and
    held (zero-order hold) through reel.tensionCommand, deploys B from 100 m
    at 2 m/s to 20 km in two orbits along its nominal program: at the end the libration
    is within 4 deg of the local vertical and the payout speed below
    0.1 m/s (SEDS-2 reached < 4 deg and < 0.02 m/s).

    Without the feedback terms the law alone (K_L = K_V = 0) cannot hold
    the length against the J2-driven orbital variations of the
    gravity-gradient tension: its stiffness (a - 3) m Omega^2 is 1e-3 N/m,
    and the length then wanders by +-70 m at up to 0.15 m/s. The sampling
    matters too: the reel (10 kg) on the elastic tether is a lightly damped
    oscillator of 0.3 to 3 s period, which a 5 s sampling of the speed
    feedback pumps up instead of damping."""
    final = 20e3
    dt = 1.0
    stop = 2 * helpers.orbit_period(RADIUS + ALTITUDE)
    program = nominal_program(100.0, 2.0, final, stop)
    names = ["length.unstretched", "reel.speed", "libration.pitch", "libration.roll", "tension.A", "segments",
             "solver.steps"]
    with helpers.Slave() as s:
        s.initialize(
            {"reel.mode": TENSION, "tether.length": 100.0, "tether.segments": 5, "reel.rate": 2.0}
        )
        t = 0.0
        rows = []
        length, speed = s.get(["length.unstretched", "reel.speed"])
        while t < stop - 1e-9:
            s.set({"reel.tensionCommand": rupp_command(t, length, speed, program, final)})
            s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
            t += dt
            row = s.get(names)
            rows.append([t] + row)
            length, speed = row[0], row[1]
    rows = np.array(rows)
    pitch = np.degrees(rows[:, 3])
    end = rows[-1]
    record(
        "Rupp deployment after 2 orbits",
        f"L = {end[1]:.1f} m, L' = {end[2]:.4f} m/s, pitch {pitch[-1]:.2f} deg, roll {np.degrees(end[4]):.3f} deg, "
        f"max |pitch| {np.abs(pitch).max():.1f} deg, peak speed {rows[:, 2].max():.2f} m/s, {int(end[6])} segments, "
        f"{int(end[7])} steps",
    )
    helpers.RESULTS.mkdir(parents=True, exist_ok=True)
    np.savetxt(helpers.RESULTS / "rupp_deployment.csv", rows, delimiter=",",
               header="t," + ",".join(names), comments="")
    assert abs(pitch[-1]) < 4.0 and abs(np.degrees(end[4])) < 4.0
    assert abs(end[2]) < 0.1
    # The program ends at L_k; the feedback holds the length to it within
    # (tension mismatch) / K_L ~ 1 m, and to 10 m along the way.
    lp = program(rows[:, 0])[0]
    record("largest |L - L_p| over the deployment [m]", f"{np.abs(rows[:, 1] - lp).max():.2f}")
    assert abs(end[1] - final) < 1e-3 * final
