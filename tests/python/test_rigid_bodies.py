"""Rigid end bodies (endA.rigid, endB.rigid; seed 002 eq. 6-7): attitude
pendulum about the attachment (docs/physics.md section 5, case 10), gravity-gradient
libration of a rigid body about the local radial, and conservation of the
energy that couples attitude, tether and orbit."""

import math

import numpy as np

import helpers
from helpers import MU, RADIUS, ALTITUDE

OMEGA = math.sqrt(MU / (RADIUS + ALTITUDE) ** 3)


def subsatellite(segments, extra=None):
    """B as seed 001 Table 1's subsatellite: I = 125 kg m^2, tether attached
    0.75 m from its centre of mass, towards A (B is above A, so the
    attachment is along body -x, the downward radial)."""
    sv = {"endB.rigid": True, "endB.inertia.xx": 125.0, "endB.inertia.yy": 125.0,
          "endB.inertia.zz": 125.0, "endB.attachment.x": -0.75, "tether.segments": segments,
          "solver.relTol": 1e-8}
    sv.update(extra or {})
    return sv


def test_subsatellite_attitude_pendulum_has_the_period_of_case_10(record):
    """Case 10: a small in-plane swing of B about its attachment has the
    period 2 pi sqrt(I / (T d)) (T = tension.B, d = 0.75 m): 12.8 s for the
    seed-001 values (Table 1: 13 s)."""
    results = {}
    for segments in (20, 200):
        sv = subsatellite(segments, {"endB.initialRate.z": 0.01})
        res = helpers.simulate(sv, 130.0, 0.02, ["endB.rate.z", "tension.B"])
        t, rate = res["time"], res["endB.rate.z"]
        tension = float(np.mean(res["tension.B"]))
        period = helpers.dominant_period(t, rate, 8.0, 20.0)
        expected = 2 * math.pi * math.sqrt(125.0 / (tension * 0.75))
        # The lumped tether mass at the attachment node, m_t = rho l / 2,
        # rides with the body at d: the pair turns about its common centre,
        # with inertia I + m_b m_t / (m_b + m_t) d^2 (module rigid_body) and
        # lever arm d m_b / (m_b + m_t). A property of the bead model, not of
        # the physics, that shrinks with the segment.
        m_t = helpers.RHO_L * helpers.LENGTH / segments / 2
        share = 500 / (500 + m_t)
        lumped = 2 * math.pi * math.sqrt((125.0 + m_t * share * 0.75**2) / (tension * 0.75 * share))
        err = helpers.rel_err(period, expected)
        results[segments] = err
        record(f"{segments} segments: pendulum period [s] (2 pi sqrt(I/(T d)) = {expected:.4f}, "
               f"with the node's lumped mass {lumped:.4f})", f"{period:.4f}, rel err {err:.1e}, "
               f"vs lumped {helpers.rel_err(period, lumped):.1e}, T = {tension:.3f} N")
        # Against the formula with the lumped mass the remaining differences
        # are the node's lateral motion (the tether's lateral stiffness
        # T / l over the body's mass: (T/l) / (T d m_b / I) < 1e-3 for
        # l >= 100 m) and the orbit's rate (Omega^2 / w^2 ~ 5e-6): 1e-3.
        assert helpers.rel_err(period, lumped) < 1e-3, (segments, period, lumped)
    # The criterion against the formula itself: 2%.
    assert max(results.values()) < 0.02, results


def test_rigid_body_librates_about_the_local_radial_at_the_gravity_gradient_rate(record):
    """A rigid B with the tether at its centre of mass (no tether torque)
    and principal inertias I_x (radial), I_y (along-track), I_z (normal)
    librates in pitch at w = Omega sqrt(3 (I_y - I_x) / I_z) (the classical
    gravity-gradient libration, which only a torque about the local radial
    gives: 3 mu / r^3 u_r x I u_r).

    A short tether (100 m) keeps B at the CM's radius, and J2 is off: its
    twice-per-orbit variation of the orbital frame's rate forces the
    attitude near the libration frequency and shifts the fitted period by
    1% (measured), a real effect outside the formula."""
    ix, iy, iz = 100.0, 200.0, 250.0
    sv = {"endB.rigid": True, "endB.inertia.xx": ix, "endB.inertia.yy": iy, "endB.inertia.zz": iz,
          "endB.initialRate.z": 1e-5, "solver.relTol": 1e-9, "tether.length": 100.0,
          "planet.J2": 0.0}
    period_expected = 2 * math.pi / (OMEGA * math.sqrt(3 * (iy - ix) / iz))
    res = helpers.simulate(sv, 2.2 * period_expected, 10.0, ["endB.attitude.z", "libration.pitch"])
    t = res["time"]
    # Small angle: the quaternion's z component is half the pitch angle of
    # the body relative to the CM's orbital frame.
    angle = 2 * res["endB.attitude.z"]
    period = helpers.dominant_period(t, angle, 0.5 * period_expected, 2 * period_expected)
    err = helpers.rel_err(period, period_expected)
    record(f"pitch libration period [s] (Omega sqrt(3 (Iy - Ix)/Iz): {period_expected:.2f})",
           f"{period:.2f}, rel err {err:.1e}, amplitude {np.abs(angle).max():.2e} rad")
    # Corrections: B's radius differs from the CM's by 100 m (3 L / r =
    # 4.5e-5 on the stiffness), the amplitude of 8e-3 rad lengthens the
    # period by (2 th)^2 / 16 = 1.6e-5, and a sinusoid fit over 2.2 periods
    # of a 10 s sampling resolves the period to ~1e-6: 2e-4 bounds them.
    # A torque about the tether tangent instead of the local radial, or a
    # missing frame-rate term in the attitude kinematics, changes the
    # period by far more.
    assert err < 2e-4, (period, period_expected)


def test_energy_is_conserved_with_rigid_bodies_at_both_ends(record):
    """Case 13 with attitude: no damping, no drag, no reel, central gravity
    without J2. Both ends rigid, with full inertia tensors, offsets off the
    tether line and initial rates: tension torques, attachment motion and
    gravity-gradient torques exchange energy among the attitudes, the
    tether and the orbit, and energy.total (translational + rotational
    kinetic, gravitational with the bodies' gravity-gradient potential,
    elastic) stays constant to the solver's tolerance."""
    sv = {"tether.damping": 0.0, "planet.J2": 0.0, "solver.relTol": 1e-9,
          "endA.rigid": True, "endA.inertia.xx": 2e6, "endA.inertia.yy": 3e6, "endA.inertia.zz": 4e6,
          "endA.inertia.xy": 1e5, "endA.attachment.x": 10.0, "endA.attachment.y": 1.0,
          "endA.initialRate.x": 1e-3,
          "endB.rigid": True, "endB.inertia.xx": 100.0, "endB.inertia.yy": 125.0, "endB.inertia.zz": 150.0,
          "endB.inertia.yz": 5.0, "endB.attachment.x": -0.75, "endB.attachment.z": 0.1,
          "endB.initialRate.y": 0.02, "init.pitch": 0.1}
    res = helpers.simulate(sv, 3000.0, 5.0, ["energy.total", "endB.rate.y", "endA.rate.x"])
    e = res["energy.total"]
    # The energy that moves around: the orbital energy of the reduced mass
    # relative to the CM (libration) and the attitude energies, ~1e5 J; the
    # total (~3e12 J) carries the CM's orbit, which is constant by itself.
    drift = float(np.max(np.abs(e - e[0])))
    scale = 0.5 * 125.0 * 0.02**2 + 0.5 * 2e6 * 1e-3**2 + 40.0 * 20e3 * 0.1**2
    record("energy drift over 3000 s [J]", f"{drift:.3e} (exchanged energy scale {scale:.3e} J, "
           f"total {e[0]:.6e} J)")
    # At relTol 1e-9 the per-step error is ~1e-9 of the exchanged energies;
    # over ~1e4 steps of a conservative, non-dissipative integration of
    # order 4 the drift stays below 1e-5 of them. A missing torque term, a
    # wrong sign of the attachment acceleration or a gravity-gradient torque
    # about the wrong axis each change the energy by a fraction of the
    # exchanged scale within one libration.
    assert drift < 1e-5 * scale, (drift, scale)
