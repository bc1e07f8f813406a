"""Soak runs: long simulations stay finite, keep their energy and do not grow
in memory (issue 5, item 6)."""

import math
import resource

import numpy as np

import helpers
from helpers import MASS_A, MASS_B, MU, RADIUS, ALTITUDE


def rss_mb():
    """Current resident set of this process (MB), from /proc."""
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    return pages * resource.getpagesize() / 2**20


def test_hundred_orbits_of_the_default_scenario_stay_finite_and_conservative(record):
    """100 orbits without damping or J2: every output finite, the energy
    drift at the solver's tolerance, and the process's memory flat."""
    period = helpers.orbit_period(RADIUS + ALTITUDE)
    names = ["tension.A", "tension.B", "elongation", "libration.pitch", "energy.total"]
    with helpers.Slave() as s:
        s.initialize({"tether.damping": 0.0, "planet.J2": 0.0, "init.pitch": 0.05})
        # Communication points on a 10 s and then 50 s grid (the FMU checks
        # that each doStep starts where the last one ended).
        t_two = 10.0 * round(2 * period / 10.0)
        t_end = t_two + 50.0 * round((100 * period - t_two) / 50.0)
        rows = s.run(0.0, t_two, 10.0, names)
        rss_after_two = rss_mb()
        # The other 98 orbits keep only running extremes, so that the
        # memory measured is the FMU's, not this test's.
        e0 = rows[0, 4]
        finite, drift = bool(np.all(np.isfinite(rows))), float(np.max(np.abs(rows[:, 4] - e0)))
        t = t_two
        while t < t_end - 1e-9:
            s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=50.0)
            t += 50.0
            values = s.get(names)
            finite &= all(math.isfinite(v) for v in values)
            drift = max(drift, abs(values[4] - e0))
        rss_end = rss_mb()
    assert finite, "a non-finite output"
    omega = math.sqrt(MU / (RADIUS + ALTITUDE) ** 3)
    e_rel = MASS_A * MASS_B / (MASS_A + MASS_B) * (omega * helpers.LENGTH) ** 2
    record("100 orbits: energy drift [J]", f"{drift:.3e} (energy of the relative motion {e_rel:.2e} J)")
    record("100 orbits: resident set after 2 and after 100 orbits [MB]", f"{rss_after_two:.1f}, {rss_end:.1f}")
    # One-step methods accumulate per-step errors: at relTol 1e-6 over 100
    # orbits the drift stays below 100 relTol of the relative-motion energy
    # (case 13 allows 10 relTol over 2 orbits; 50x the orbits, 10x the bound,
    # as a linear drift would need).
    assert drift < 100 * helpers.REL_TOL * e_rel, drift
    # Nothing grows with time: 1 MB of slack for the allocator and the
    # interpreter.
    assert rss_end - rss_after_two < 1.0, (rss_after_two, rss_end)


# --------------------------------------------------------------------------
# Deploy / retrieve cycles
# --------------------------------------------------------------------------

OMEGA = math.sqrt(MU / (RADIUS + ALTITUDE) ** 3)
PERIOD = 2 * math.pi / OMEGA
SHORT, LONG = 100.0, 20e3  # m
K_MAX = 0.5 * OMEGA  # largest L'/L of the program (1/s)
RAMP = 0.5 * PERIOD  # raised-cosine ramps of L'/L at both ends of a phase (s)
PHASE = math.log(LONG / SHORT) / K_MAX + RAMP  # duration of a deployment or retrieval (s)
KP, KD = 3.0, 2.0  # libration control gains, in Omega^2 and Omega units
CYCLE_NAMES = ["length.unstretched", "libration.pitch", "libration.roll", "tension.A", "segments",
               "energy.total", "elongation"]


def log_ratio(tau):
    """The integral of the program's L'/L over [0, tau] (1): K_MAX with
    raised-cosine ramps of RAMP at both ends, so that PHASE takes the length
    from SHORT to LONG exactly."""
    def ramp(x):
        return K_MAX * 0.5 * (x - RAMP / math.pi * math.sin(math.pi * x / RAMP))
    if tau <= RAMP:
        return ramp(tau)
    if tau <= PHASE - RAMP:
        return ramp(RAMP) + K_MAX * (tau - RAMP)
    return ramp(RAMP) + K_MAX * (PHASE - 2 * RAMP) + ramp(RAMP) - ramp(PHASE - tau)


def program_length(deploying, tau):
    return SHORT * math.exp(log_ratio(tau)) if deploying else LONG * math.exp(-log_ratio(tau))


def deploy_retrieve(cycles, rel_tol):
    """`cycles` deployments from 100 m to 20 km and retrievals back, in rate
    mode, with 10 s communication steps. The reel follows an exponential
    length program (|L'/L| up to Omega/2, about 2.2 orbits per phase); the
    rate is set each step to land on the program at the next point.

    A retrieval at a commanded rate is unstable in libration (Coriolis
    pumps the pitch: uncontrolled, it spins up to 90 deg and beyond, see
    the issue-4 note), so B carries a thruster libration controller, the
    way retrieval concepts do: along-track and normal forces
    -m_B L (KP Omega^2 angle + KD Omega angle rate) on pitch and roll, the
    rates from the sampled angles. It keeps |pitch| near 12 deg.

    Returns (per-step outputs, per-phase summaries). The outputs go into an
    array allocated up front, so that the memory measured is the FMU's."""
    per_phase = math.ceil(PHASE / 10.0 - 1e-9)
    # Filled (not np.empty) so that its pages are resident from the start.
    rows = np.full((1 + 2 * cycles * per_phase, len(CYCLE_NAMES)), np.nan)
    phases = []
    k = 0
    with helpers.Slave() as s:
        s.initialize({"tether.length": SHORT, "tether.segments": 1, "reel.segmentLength": 1000.0,
                      "reel.minLength": 50.0, "solver.relTol": rel_tol})
        t = 0.0
        row = s.get(CYCLE_NAMES)
        rows[k] = row
        pitch, roll, pitch_rate, roll_rate = row[1], row[2], 0.0, 0.0
        for cycle in range(cycles):
            for deploying in (True, False):
                tau = 0.0
                while tau < PHASE - 1e-9:
                    length = row[0]
                    h = min(10.0, PHASE - tau)
                    lever = MASS_B * length
                    s.set({
                        "reel.rate": (program_length(deploying, tau + h) - length) / h,
                        "endB.thrust.alongTrack": -lever * (KP * OMEGA**2 * pitch + KD * OMEGA * pitch_rate),
                        "endB.thrust.normal": -lever * (KP * OMEGA**2 * roll + KD * OMEGA * roll_rate),
                    })
                    s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                    t += h
                    tau += h
                    row = s.get(CYCLE_NAMES)
                    k += 1
                    rows[k] = row
                    pitch_rate, roll_rate = (row[1] - pitch) / h, (row[2] - roll) / h
                    pitch, roll = row[1], row[2]
                phases.append({"cycle": cycle + 1, "deploying": deploying, "length": row[0],
                               "segments": row[4], "rss": rss_mb()})
    assert k == len(rows) - 1
    return rows, phases


def test_ten_deploy_retrieve_cycles_stay_finite_accurate_and_flat_in_memory(record):
    """Ten cycles of 100 m -> 20 km -> 100 m (44 orbits, 190 node
    insertions and as many removals): every output finite, each phase ends
    on its program length with the expected mesh, the libration bounded,
    the energy error bounded, and memory flat."""
    rows, phases = deploy_retrieve(10, helpers.REL_TOL)
    assert np.all(np.isfinite(rows)), "a non-finite output"
    for p in phases:
        # The reel lands on the program at each communication point; the
        # length is the reel's own state, so only rounding separates them.
        target = LONG if p["deploying"] else SHORT
        assert abs(p["length"] - target) < 1e-6 * target, p
        # 1000 m segments: 20 km is 19 full segments and the reel segment
        # (which keeps between 1x and 2x the nominal length); 100 m is one.
        assert p["segments"] == (19 if p["deploying"] else 1), p
    pitch = np.degrees(np.abs(rows[:, 1]))
    roll = np.degrees(np.abs(rows[:, 2]))
    # The controlled libration: the steady pitch of an exponential program
    # with this control is 2 (L'/L) / ((3 + KP) Omega) = 1/6 rad (9.5 deg)
    # at full rate; 15 deg leaves room for the transients of the ramps.
    assert pitch.max() < 15.0 and roll.max() < 1.0, (pitch.max(), roll.max())
    rss_first, rss_last = phases[1]["rss"], phases[-1]["rss"]
    record("10 deploy/retrieve cycles: max |pitch|, |roll| [deg]", f"{pitch.max():.2f}, {roll.max():.3f}")
    record("10 deploy/retrieve cycles: resident set after cycle 1 and after 10 [MB]", f"{rss_first:.1f}, {rss_last:.1f}")
    assert rss_last - rss_first < 1.0, (rss_first, rss_last)

    # Energy error. With a reel doing work and thrusters on B the energy is
    # not conserved, so its error is measured against the same two cycles
    # at relTol 1e-8: the difference is the default tolerance's error.
    reference, _ = deploy_retrieve(2, 1e-8)
    n = len(reference)
    error = float(np.max(np.abs(rows[:n, 5] - reference[:, 5])))
    exchanged = float(np.max(np.abs(reference[:, 5] - reference[0, 5])))
    record("2 deploy/retrieve cycles: energy error against relTol 1e-8 [J]",
           f"{error:.3e} (energy exchanged {exchanged:.3e} J, total {reference[0, 5]:.4e} J)")
    # As for the 100 orbits above: 100 relTol of the energy that moves.
    assert error < 100 * helpers.REL_TOL * exchanged, (error, exchanged)
