"""docs/physics.md section 5, case 12: deployment with L'/L = k constant gives the
equilibrium pitch sin(2 theta) = -4 k / (3 Omega)."""

import numpy as np

import helpers
from helpers import MU, RADIUS, ALTITUDE


def test_exponential_deployment_equilibrium_pitch(record):
    omega = np.sqrt(MU / (RADIUS + ALTITUDE) ** 3)
    k = 0.1 * omega
    theta_eq = 0.5 * np.arcsin(-4 * k / (3 * omega))
    length0 = 5e3
    dt = 10.0
    with helpers.Slave() as fmu:
        # Start on the equilibrium (pitch, and the payout already running),
        # so the libration about it is small; d/dt(theta) terms of the case-12
        # equation then damp what is left at the rate k.
        fmu.set({"planet.J2": 0.0, "tether.length": length0, "init.pitch": float(theta_eq), "reel.rate": k * length0})
        fmu.initialize()
        t, times, pitch, lengths = 0.0, [], [], []
        t_end = 2 * 2 * np.pi / omega
        while t < t_end - 1e-9:
            length = fmu.get(["length.unstretched"])[0]
            # The reel command closes the loop L' = k L once per communication step.
            fmu.set({"reel.rate": k * length})
            fmu.run(t, t + dt, dt, ["libration.pitch"])
            t += dt
            p, length = fmu.get(["libration.pitch", "length.unstretched"])
            times.append(t)
            pitch.append(p)
            lengths.append(length)
    times, pitch, lengths = map(np.array, (times, pitch, lengths))
    # The deployed length grows as exp(k t) (to the sample-and-hold of the
    # command: k dt / 2 = 6e-4 per step).
    growth = lengths[-1] / length0
    assert abs(growth / np.exp(k * times[-1]) - 1) < 1e-2, growth
    late = times > times[-1] / 2
    mean_pitch = float(np.mean(pitch[late]))
    err_deg = abs(np.degrees(mean_pitch - theta_eq))
    record("equilibrium pitch [deg] (sin 2 theta = -4k/(3 Omega): %.3f)" % np.degrees(theta_eq),
           f"{np.degrees(mean_pitch):.3f} over the second orbit (swing {np.degrees(np.ptp(pitch[late])):.3f}), error {err_deg:.3f} deg; length x{growth:.2f}")
    # The case-12 equation is that of a rigid rod; the flexible, massive
    # tether bows under the Coriolis load of its own payout, and the mean is
    # taken over the second orbit of a libration damped at rate k. 0.5 deg
    # is the bound.
    assert err_deg < 0.5, (np.degrees(mean_pitch), np.degrees(theta_eq))
