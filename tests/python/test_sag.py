"""docs/physics.md section 5, case 14: a uniform lateral force density f on a tether at
tension T bows it into a parabola of radius R = T / f, with mid-point sag
L^2 / (8 R) from the chord (seed 001). The load here is the electrodynamic
force of a current along a light tether in orbit."""

import numpy as np

import helpers

# The shape outputs: radial, along-track and normal positions of the points at
# 0, 10%, ..., 100% of the unstretched arc length, relative to A.
SHAPE = [f"shape.{axis}[{k}]" for axis in ("radial", "alongTrack", "normal") for k in range(1, 12)]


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
            rows.append([t] + list(fmu.get(["length.stretched", "distance", "electrodynamic.force", "tension.A", "tension.B", "length.unstretched"] + SHAPE)))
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

    # The same bow seen in the shape outputs: each point's distance from the
    # chord A-B, against the parabola 4 d x (1 - x) with the mid-point sag d
    # = f L^2 / (8 T) from the load (x the fraction of the arc; for a
    # shallow bow of uniform tension the unstretched and chord fractions
    # agree to the strain, 1e-4). The tolerance is the 5% of the sag above;
    # the polyline adds nothing at the nodes, and the 11 points of 40
    # segments are all nodes.
    pts = rows[late, 7:].reshape(-1, 3, 11).transpose(0, 2, 1)  # [sample, point, axis]
    assert np.allclose(pts[:, 0, :], 0.0), "the point at 0% is A itself"
    chord_vec = pts[:, -1, :]
    unit = chord_vec / np.linalg.norm(chord_vec, axis=1)[:, None]
    off_chord = pts - (pts @ unit[:, :, None]) * unit[:, None, :]
    deflection = np.linalg.norm(off_chord, axis=2)
    x = np.linspace(0.0, 1.0, 11)
    parabola = 4.0 * expected[:, None] * x * (1.0 - x)
    shape_err = float(np.max(np.abs(deflection[:, 1:-1] - parabola[:, 1:-1]) / expected[:, None]))
    record("shape: deflection from the chord at 10%..90% vs 4 d x (1 - x)",
           f"mid {np.mean(deflection[:, 5]):.3f} m vs {np.mean(expected):.3f} m, max err {shape_err:.1e} of d")
    assert shape_err < 0.05, shape_err
    # The distance of the last point is the chord (B relative to A).
    assert np.allclose(np.linalg.norm(chord_vec, axis=1), chord, rtol=1e-12)
