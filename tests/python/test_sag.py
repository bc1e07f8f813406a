"""PHYSICS.md case 14: a uniform lateral force density f on a tether at
tension T bows it into a parabola of radius R = T / f, with mid-point sag
L^2 / (8 R) from the chord (seed 001). The load here is the electrodynamic
force of a current along a light tether in orbit."""

import numpy as np

import helpers


def test_electrodynamic_load_bows_the_tether_by_l2_over_8r(record):
    current = 0.75
    dt = 5.0
    with helpers.Slave() as fmu:
        # A near-massless tether (0.02 kg): its tension is the same all along
        # (the gravity gradient on B), its lateral modes are fast (first one
        # ~6.5 s), and the inertial loads of its own mass are negligible.
        fmu.set({"planet.J2": 0.0, "tether.linearDensity": 1e-6, "tether.segments": 40, "tether.damping": 0.0})
        fmu.initialize()
        t, rows = 0.0, []
        while t < 1200.0 - 1e-9:
            # Ramp the current over 600 s, a hundred times the first lateral
            # period, so the bow builds quasi-statically (no ringing).
            fmu.set({"tether.current": current * min(1.0, t / 600.0)})
            fmu.run(t, t + dt, dt, ["tension.B"])
            t += dt
            rows.append([t] + list(fmu.get(["length.stretched", "distance", "electrodynamic.force", "tension.A", "tension.B", "length.unstretched"])))
    rows = np.array(rows)
    late = rows[:, 0] > 900.0
    arc, chord, force, ta, tb, length = (rows[late, k] for k in range(1, 7))
    # Sag of a shallow parabola from its arc and chord: arc - chord = 8 d^2 / (3 L).
    sag = np.sqrt(3.0 * chord * (arc - chord) / 8.0)
    f = force / arc
    tension = 0.5 * (ta + tb)
    expected = f * chord**2 / (8.0 * tension)
    err = float(np.max(np.abs(sag - expected) / expected))
    record("mid-point sag [m] (L^2/(8R) with R = T/f)", f"{np.mean(sag):.3f} vs {np.mean(expected):.3f}, max rel err {err:.1e}; f = {np.mean(f):.2e} N/m, T = {np.mean(tension):.2f} N")
    # The dipole field falls as r^-3 over the 20 km (f varies ~1% along the
    # tether), the 40-segment polyline's arc-chord is (1 - 1/N^2) of the
    # curve's (0.06% in the sag), and the slow libration the load excites adds
    # Coriolis loads ~1e-9 N/m. 5% is the bound.
    assert err < 0.05, (np.mean(sag), np.mean(expected))
    assert np.all(np.abs(ta - tb) < 1e-3 * tb)  # uniform tension (light tether)
