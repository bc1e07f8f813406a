"""The snap case of issue 14 in Tether.fmu and in MoorDyn: peak tension and
cost at equal accuracy.

    .venv/bin/python benches/snap_moordyn.py            # 100 segments (a few minutes, MoorDyn most of it)
    .venv/bin/python benches/snap_moordyn.py --smoke    # 10 segments, asserts no timing
    .venv/bin/python benches/snap_moordyn.py --segments 25

Writes target/results/snap_moordyn.json (--smoke: snap_moordyn_smoke.json).

The case (tests/python/test_slack.py)
-------------------------------------
100 m of line, EA 6e5 N, 0.001 kg/m, hanging from a fixed point A with a
50 kg tip, uniform gravity g = 9.80665, starting at its static stretch. An
upward force of 1.5 m g on the tip for the first second lifts it and lets
the line go slack; the tip coasts up, falls back and snaps the line taut.
Kelvin-Voigt damping c = 311.9 N s (0.2 of critical on the line's first
fixed-fixed mode, 0.29% on the snap mode). The peak segment tension,
about 5720 N, is checked against the energy balance of a massless spring,
T = m g (1 + sqrt(1 + 2 k h / (m g))), with h the fall past the unstretched
length read from the FMU's trajectory.

MoorDyn (the same lumped system)
--------------------------------
* Lumped masses, end halves and damping law as in benches/moordyn_baseline.py
  (BA = c in N s; tension EA max(e, 0) + c de/dt, so MoorDyn also damps a
  slack segment's closing rate, where the FMU's segment carries nothing; the
  two laws agree whenever the line is taut, as at the peak).
* MoorDyn has no force input on a free point. The thrust is buoyancy: the
  system is under water of density 1000 kg/m3 and, for the first second,
  the tip has the volume 1.5 m / rho_w; then the state (Serialize) moves to
  a copy of the system whose tip has no volume. The line's diameter is 1e-7
  m, so its buoyancy (1e-11 of its weight) and everything else the water
  could do (drag, added mass: coefficients 0) is nil.
* It starts from the straight line at the tip's static stretch
  (Init_NoIC); the FMU from the exact static equilibrium
  (init.equilibriumStretch). The difference is the line's own weight
  (0.1 kg against the 50 kg tip), spread unevenly: a 2e-3 effect on the
  starting strain, none on the peak (the line goes slack within 10 ms).
* Explicit RK2 (MoorDyn's default) at its largest stable step, bisected on
  the taut start (the line's damped alternating mode sets it: ~1.5 us at
  100 segments), and run at the largest step that divides the 0.1 ms
  sampling interval.
* Its peak: the top and bottom segments' tensions every 0.1 ms, and every
  segment's near the peak.

Timing and accuracy
-------------------
* Reference: the FMU at relTol 1e-6 (relTol 1e-4, 1e-5 and 1e-6 agree to
  2e-5).
* The FMU: relTol 1e-3, 3e-4, 1e-4 in 1 s communication steps (the thrust is
  switched off at a communication point), tension.peak over them; the
  fastest whose peak is within 1% of the reference counts. Wall time: fmpy
  in-process loop from instantiation to the last doStep, best of --repeat.
* MoorDyn: wall time from Create to the last Step, without sampling (steps
  of 10 ms), stdout silenced; best of --repeat (once when over 60 s).
* Both run to --stop (3 s: past the peak at 2.7 s).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests" / "python"))
sys.path.insert(0, str(REPO / "benches"))

import helpers  # noqa: E402
from moordyn_baseline import alternating_rate, moordyn_input, segment_tension, silenced  # noqa: E402

LENGTH, EA, RHO_L, M_TIP = 100.0, 6e5, 1e-3, 50.0  # m, N, kg/m, kg
G = 9.80665  # m/s2
OMEGA_LINE = math.pi * math.sqrt(EA / RHO_L) / LENGTH  # rad/s
DAMPING = 2 * 0.2 * EA / OMEGA_LINE  # N s
THRUST = 1.5 * M_TIP * G  # N
PULSE = 1.0  # s
RHO_W = 1000.0  # kg/m3, MoorDyn's water: only for the thrust (buoyancy)
DIAM = 1e-7  # m
Z_TOP = -1.0  # m
DEPTH = 1e4  # m, far below the line
SAMPLE = 1e-4  # s, MoorDyn's tension sampling
CHUNK = 1e-2  # s, MoorDyn's Step calls when timed
CHECK = 0.15  # s, the stability trials' length: the taut start and the line going slack
REF_TOL = 1e-6
FMU_TOLS = [1e-3, 3e-4, 1e-4]
TARGET = 0.01  # peak accuracy, fraction
# Agreement of the codes with each other's energy balance and with the massless
# line, fraction: the line's mass is 0.2% of the tip's.
AGREEMENT = 0.005


# --------------------------------------------------------------------------
# The FMU
# --------------------------------------------------------------------------


def fmu_start_values(n_seg: int, rel_tol: float) -> dict:
    return {"gravity.model": 2, "gravity.g": G, "endA.fixed": True, "init.deployUp": False,
            "init.equilibriumStretch": True, "tether.length": LENGTH, "tether.EA": EA,
            "tether.linearDensity": RHO_L, "endB.mass": M_TIP, "tether.segments": n_seg,
            "tether.damping": DAMPING, "solver.relTol": rel_tol}


def fmu_run(n_seg: int, rel_tol: float, stop: float, h: float) -> dict:
    """The pulse, then the fall and the snap, in communication steps of h
    (PULSE must be a communication point). Returns the peak (N), its time,
    the wall time, the counters and the fall past the unstretched length (m)."""
    s = helpers.Slave()
    t0 = time.perf_counter()
    s.initialize(fmu_start_values(n_seg, rel_tol))
    peak, when, apex = 0.0, 0.0, math.nan
    for i in range(int(round(stop / h))):
        t = i * h
        s.set({"endB.thrust.radial": THRUST if t < PULSE - 1e-9 else 0.0})
        s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        p, pt, z, vz = s.get(["tension.peak", "tension.peakTime", "endB.position.z", "endB.velocity.z"])
        if p > peak:
            peak, when = p, pt
        if abs(t + h - PULSE) < 1e-9:
            # The line is slack and carries nothing: the tip coasts to
            # z + vz^2 / 2g (the fall h of test_slack.py, there read off
            # a trajectory sampled every millisecond).
            apex = z + vz * vz / (2 * G)
    wall = time.perf_counter() - t0
    steps, rejected, failures = s.get(["solver.steps", "solver.rejectedSteps", "solver.newtonFailures"])
    z_a = s.get(["endA.position.z"])[0]
    s.free()
    return {"peak": peak, "time": when, "wall": wall, "steps": steps, "rejected": rejected,
            "newton_failures": failures, "fall": apex - (z_a - LENGTH)}


def massless_line(moordyn_law: bool, stop: float) -> dict:
    """The tip on a massless line (stiffness k = EA/L, dashpot c/L), by
    scipy's solve_ivp to 1e-10: the apex above the unstretched length (m),
    the peak tension (N) and its time (s). Tension k s + (c/L) ds/dt of the
    stretch s where that is positive and s > 0, else nothing (the FMU's
    law); or k max(s, 0) + (c/L) ds/dt at any s (MoorDyn's: its slack line
    still acts as a dashpot)."""
    from scipy.integrate import solve_ivp

    k, d = EA / LENGTH, DAMPING / LENGTH

    def tension(z, v):
        s, rate = -np.asarray(z), -np.asarray(v)  # z: height above the unstretched position
        if moordyn_law:
            return k * np.maximum(s, 0.0) + d * rate
        return np.where(s > 0, np.maximum(0.0, k * s + d * rate), 0.0)

    def rhs(t, y):
        thrust = THRUST if t < PULSE else 0.0
        return [y[1], (thrust + float(tension(y[0], y[1])) - M_TIP * G) / M_TIP]

    # Two pieces, so that no step straddles the end of the pulse.
    y0 = [-M_TIP * G / k, 0.0]
    t, z, v = [], [], []
    for a, b in ((0.0, PULSE), (PULSE, stop)):
        sol = solve_ivp(rhs, (a, b), y0, max_step=1e-3, rtol=1e-10, atol=1e-12, dense_output=True)
        ts = np.linspace(a, b, int(round((b - a) * 1e5)) + 1)
        zs, vs = sol.sol(ts)
        t, z, v = np.r_[t, ts], np.r_[z, zs], np.r_[v, vs]
        y0 = list(sol.y[:, -1])
    tens = tension(z, v)
    i = int(np.argmax(tens))
    return {"apex": float(z.max()), "peak": float(tens[i]), "time": float(t[i])}


def energy_balance(fall: float) -> float:
    k = EA / LENGTH
    return M_TIP * G * (1 + math.sqrt(1 + 2 * k * fall / (M_TIP * G)))


# --------------------------------------------------------------------------
# MoorDyn
# --------------------------------------------------------------------------


def md_input(path: Path, n_seg: int, dt: float, tip_volume: float) -> None:
    """The snap case as MoorDyn input: the tip at its static stretch, under
    water only for its buoyancy (the line's diameter makes its own nil)."""
    l0 = LENGTH / n_seg
    moordyn_input(path, title=f"the snap case, {LENGTH:g} m line, {M_TIP:g} kg tip, thrust as buoyancy",
                  length=LENGTH, n_seg=n_seg, ea=EA, rho_l=RHO_L, damping=DAMPING, diam=DIAM, z_top=Z_TOP,
                  z_tip=Z_TOP - LENGTH * (1 + (M_TIP + RHO_L * l0 / 2) * G / EA), tip_mass=M_TIP,
                  tip_volume=tip_volume, dt=dt, scheme="RK2", rho_w=RHO_W, depth=DEPTH)


class MoorDynSnap:
    def __init__(self, workdir: Path, n_seg: int):
        self.dir = workdir
        self.n = n_seg
        self.l0 = LENGTH / n_seg

    def _systems(self, md, dt: float):
        """The thrust system (tip volume 1.5 m / rho_w) and the coasting one."""
        thrust, coast = self.dir / f"thrust_{self.n}.txt", self.dir / f"coast_{self.n}.txt"
        # dtM a hair above the step: MoorDyn steps dtM while t_target - t > dtM,
        # then the remainder, so this gives exactly chunk / dt steps per call.
        md_input(thrust, self.n, dt * (1 + 1e-10), THRUST / (G * RHO_W))
        md_input(coast, self.n, dt * (1 + 1e-10), 0.0)
        return md.Create(str(thrust)), md.Create(str(coast))

    def _tension(self, md, line, i: int) -> float:
        return segment_tension(md, line, i, self.l0, EA, DAMPING)

    def run(self, dt: float, stop: float, sample: bool, steps_check: int | None = None) -> dict:
        """The pulse and the snap at the step dt. sample: track the peak
        (every SAMPLE); else in CHUNK calls, for the time. steps_check: only
        that many steps from the start, for the stability bisection."""
        import moordyn as md

        if steps_check is not None:
            h, n_out = 200 * dt, max(1, steps_check // 200)
        else:
            h = SAMPLE if sample else CHUNK
            n_out = int(round(stop / h))
        peak, when, ok, err = 0.0, 0.0, True, None
        apex, impact, z_prev, v_prev = -math.inf, math.nan, math.inf, 0.0
        z_taut = Z_TOP - LENGTH  # the tip's height where the line is straight and unstretched
        with silenced(stderr=steps_check is not None):
            t0 = time.perf_counter()
            thrust, coast = self._systems(md, dt)
            system = thrust
            try:
                md.Init_NoIC(thrust, [], [])
                md.Init_NoIC(coast, [], [])
                line = md.GetLine(system, 1)
                for k in range(n_out):
                    t = k * h
                    if system is thrust and t >= PULSE - 1e-12:
                        md.Deserialize(coast, md.Serialize(thrust))
                        system, line = coast, md.GetLine(coast, 1)
                    md.Step(system, [], [], t, h)
                    if sample:
                        tip = md.GetPoint(system, 2)
                        z, vz = md.GetPointPos(tip)[2], md.GetPointVel(tip)[2]
                        apex = max(apex, z)
                        if t > PULSE and math.isnan(impact) and z_prev > z_taut >= z:
                            # the fall's speed where a massless line would go taut
                            f = (z_prev - z_taut) / (z_prev - z)
                            impact = -(v_prev + f * (vz - v_prev))
                        z_prev, v_prev = z, vz
                        ends = max(self._tension(md, line, 1), self._tension(md, line, self.n))
                        if ends > 0.95 * peak:
                            ends = max(self._tension(md, line, i) for i in range(1, self.n + 1))
                        if ends > peak:
                            peak, when = ends, t + h
                wall = time.perf_counter() - t0
                z = [md.GetLineNodePos(line, i)[2] for i in range(self.n + 1)]
                top = self._tension(md, line, 1)
                if not (np.all(np.isfinite(z)) and math.isfinite(top) and abs(top) < 100 * M_TIP * G):
                    ok, err = False, "not sane"
            except RuntimeError as exc:
                wall = time.perf_counter() - t0
                ok, err = False, str(exc)
            finally:
                md.Close(thrust)
                md.Close(coast)
        return {"ok": ok, "error": err, "wall": wall, "peak": peak, "time": when,
                "fall": apex - z_taut, "impact_speed": impact}

    def max_dt(self) -> tuple[float, list]:
        """Largest stable RK2 step (bisection to 0.5%) over the first CHECK s,
        from 2 / lam of the damped chain's alternating mode."""
        lam = alternating_rate(EA, DAMPING, self.l0, RHO_L * self.l0)
        trials = []

        def stable(x):
            ok = self.run(x, 0.0, sample=False, steps_check=int(CHECK / x))["ok"]
            trials.append((x, ok))
            return ok

        lo, hi = None, None
        dt = 2.0 / lam
        while lo is None or hi is None:
            if stable(dt):
                lo, dt = dt, dt * 1.25
            else:
                hi, dt = dt, dt / 1.25
            if len(trials) > 30:
                raise RuntimeError(f"no stable MoorDyn step found: {trials}")
        while hi / lo > 1.005:
            mid = math.sqrt(lo * hi)
            if stable(mid):
                lo = mid
            else:
                hi = mid
        return lo, trials


# --------------------------------------------------------------------------
# The bench
# --------------------------------------------------------------------------


def best_of(fn, repeat: int) -> dict:
    runs = [fn() for _ in range(repeat)]
    return min(runs, key=lambda r: r["wall"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--segments", type=int, default=100)
    ap.add_argument("--stop", type=float, default=3.0, help="s, past the peak (2.7 s)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--smoke", action="store_true", help="10 segments, one repeat (CI)")
    args = ap.parse_args()
    if args.smoke:
        args.segments, args.repeat = 10, 1
    n = args.segments

    ref = fmu_run(n, REF_TOL, args.stop, 1.0)
    formula = energy_balance(ref["fall"])
    print(f"snap, {n} segments, to {args.stop} s. Reference (FMU relTol {REF_TOL:g}): peak {ref['peak']:.2f} N "
          f"at {ref['time']:.4f} s; fall past the unstretched length {ref['fall']:.4f} m; "
          f"massless-spring energy balance {formula:.2f} N ({ref['peak'] / formula - 1:+.3%})")

    fmu = {}
    for tol in FMU_TOLS:
        r = best_of(lambda: fmu_run(n, tol, args.stop, 1.0), args.repeat)
        r["error"] = abs(r["peak"] / ref["peak"] - 1)
        fmu[tol] = r
    passing = {tol: r for tol, r in fmu.items() if r["error"] <= TARGET}
    fmu_best = min(passing.values(), key=lambda r: r["wall"]) if passing else None

    with tempfile.TemporaryDirectory() as tmp:
        case = MoorDynSnap(Path(tmp), n)
        dt_max, trials = case.max_dt()
        dt = SAMPLE / math.ceil(SAMPLE / dt_max - 1e-9)
        md_peak = case.run(dt, args.stop, sample=True)
        md_half = case.run(dt / 2, args.stop, sample=True)
        md_timed = case.run(dt, args.stop, sample=False)
        if md_timed["wall"] < 60 and args.repeat > 1:
            md_timed = best_of(lambda: case.run(dt, args.stop, sample=False), args.repeat)
    # MoorDyn damps a slack segment's closing rate too: its slack line is a
    # chain of dashpots (c / L = 3.1 N s/m end to end) that slows the tip on
    # the way up and down. Its own energy balance therefore takes the speed
    # at which the tip passes the unstretched length: h = v^2 / 2g.
    md_h = md_peak["impact_speed"] ** 2 / (2 * G)
    md_formula = energy_balance(md_h)
    md_dev = md_peak["peak"] / md_formula - 1
    fmu_dev = ref["peak"] / formula - 1
    md_converged = abs(md_peak["peak"] / md_half["peak"] - 1)
    # The same snap on a massless line, with each code's tension law.
    model_fmu, model_md = massless_line(False, args.stop), massless_line(True, args.stop)
    fmu_vs_model = ref["peak"] / model_fmu["peak"] - 1
    md_vs_model = md_peak["peak"] / model_md["peak"] - 1

    ratio = md_timed["wall"] / fmu_best["wall"] if fmu_best and md_timed["ok"] else math.nan
    results = {"segments": n, "stop": args.stop, "reference": ref, "energy_balance": formula,
               "fmu": {str(k): v for k, v in fmu.items()},
               "moordyn": {"dt": dt, "dt_max": dt_max, "bisection": trials, "peak": md_peak,
                           "half_step": md_half, "timed": md_timed, "fall_equivalent": md_h,
                           "energy_balance": md_formula},
               "massless_line": {"fmu_law": model_fmu, "moordyn_law": model_md},
               "speedup": ratio}
    print_report(results)
    helpers.RESULTS.mkdir(parents=True, exist_ok=True)
    name = "snap_moordyn_smoke.json" if args.smoke else "snap_moordyn.json"
    (helpers.RESULTS / name).write_text(json.dumps(results, indent=2, default=float))
    # Agreement, not time: the two codes see the same snap.
    agree = (abs(md_dev - fmu_dev) <= AGREEMENT and abs(fmu_vs_model) <= AGREEMENT
             and abs(md_vs_model) <= AGREEMENT and md_converged <= TARGET)
    if not (md_peak["ok"] and md_timed["ok"] and agree and fmu_best is not None):
        raise SystemExit(f"snap_moordyn: the codes disagree or failed: MoorDyn {md_peak}, FMU {fmu}")


def print_report(r: dict) -> None:
    """The table and the comparisons of main()'s results."""
    ref, formula, md = r["reference"], r["energy_balance"], r["moordyn"]
    md_peak, model_fmu, model_md = md["peak"], r["massless_line"]["fmu_law"], r["massless_line"]["moordyn_law"]
    fmu_dev = ref["peak"] / formula - 1
    md_dev = md_peak["peak"] / md["energy_balance"] - 1
    print("\n| code | setting | peak [N] | vs FMU reference | vs own energy balance | wall [s] | steps (rejected, Newton failures) |")
    print("|---|---|---|---|---|---|---|")
    for tol, f in r["fmu"].items():
        print(f"| FMU | relTol {float(tol):g}, 1 s steps | {f['peak']:.2f} | {f['peak'] / ref['peak'] - 1:+.2e} | "
              f"{f['peak'] / formula - 1:+.3%} | {f['wall']:.3f} | {f['steps']} ({f['rejected']}, {f['newton_failures']}) |")
    print(f"| MoorDyn 2.7 | RK2, dt {md['dt']:.4g} s (stable <= {md['dt_max']:.4g}) | {md_peak['peak']:.2f} | "
          f"{md_peak['peak'] / ref['peak'] - 1:+.2e} | {md_dev:+.3%} | {md['timed']['wall']:.3f} | "
          f"{int(round(r['stop'] / md['dt']))} |")
    print(f"\nFMU: fall {ref['fall']:.4f} m (free), energy balance {formula:.2f} N, peak at {ref['time']:.4f} s.")
    print(f"MoorDyn: apex {md_peak['fall']:.4f} m above the unstretched length, speed there on the way down "
          f"{md_peak['impact_speed']:.4f} m/s = a free fall of {md['fall_equivalent']:.4f} m; energy balance "
          f"{md['energy_balance']:.2f} N; peak at {md_peak['time']:.4f} s; at dt/2 the peak moves by "
          f"{abs(md_peak['peak'] / md['half_step']['peak'] - 1):.1e}.")
    print(f"Both against their own energy balance: FMU {fmu_dev:+.3%}, MoorDyn {md_dev:+.3%} "
          f"(damping alone: {-zeta_snap() * math.pi / 2:+.3%}); difference {md_dev - fmu_dev:+.3%}.")
    print(f"A massless line with the FMU's law: apex {model_fmu['apex']:.4f} m, peak {model_fmu['peak']:.2f} N at "
          f"{model_fmu['time']:.4f} s (FMU {ref['peak'] / model_fmu['peak'] - 1:+.3%}); with MoorDyn's: apex "
          f"{model_md['apex']:.4f} m, peak {model_md['peak']:.2f} N at {model_md['time']:.4f} s "
          f"(MoorDyn {md_peak['peak'] / model_md['peak'] - 1:+.3%}).")
    print(f"At equal accuracy (peak within {TARGET:.0%}): the FMU is {r['speedup']:.1f}x faster than MoorDyn "
          f"(target >= 10x).")


def zeta_snap() -> float:
    """Damping ratio of the snap mode: c/L of dashpot on sqrt(k/m)."""
    k = EA / LENGTH
    return DAMPING / LENGTH / (2 * math.sqrt(k * M_TIP))


if __name__ == "__main__":
    main()
