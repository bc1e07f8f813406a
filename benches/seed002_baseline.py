"""Seed-002 baseline: Tether.fmu against scipy solve_ivp(method="BDF") on the
same lumped-mass equations (docs/physics.md sections 2, 3 and 6).

    .venv/bin/python benches/seed002_baseline.py                 # Kevlar, 5000 s, best of 3
    .venv/bin/python benches/seed002_baseline.py --smoke         # 150 s, one repeat (CI; no timing claims)
    .venv/bin/python benches/seed002_baseline.py --material steel

Runs (all sampled every 1 s from 0 to the horizon):

- reference: DOP853 at rtol 1e-12 in ECI (atol 1e-7 m, 1e-10 m/s). At
  rtol 1e-12 the error control allows rtol |r| ~ 7e-6 m per position
  component, against a peak elongation near 20 m, and float64 rounding of
  7e6 m positions is ~1e-9 m, so ECI digits do not limit it. The full run
  also integrates at rtol 1e-11 to show how converged the reference is.
- baseline: the seed's approach (ode15s), translated: absolute ECI positions
  and velocities, solve_ivp(method="BDF") with jac_sparsity (block structure
  of the chain) and a vectorized numpy right-hand side, so the sparse
  finite-difference Jacobian takes one call. atol 1e-3 m on positions and
  1e-6 m/s on velocities: inactive at both rtol (rtol |r| = 7 m or 0.07 m,
  rtol |v| = 7.6e-3 or 7.6e-5 m/s), so the error control is the relative
  one of a naive ECI code. The same runs with an analytic sparse Jacobian
  (jac=, same pattern) follow; they are faster, so they are the fairer
  baseline (--no-analytic-jac skips them).
- context: the same ECI equations by DOP853 (explicit) at rtol 1e-6 and
  1e-8, same atol (--no-explicit skips them).
- FMU: Tether.fmu in-process through fmpy's FMU2Slave at solver.relTol 1e-6
  (its default) and 1e-8; the timed span is instantiate .. the last doStep,
  including the getReal of `elongation` after every 1 s step.

Error = max over the samples of |elongation - reference| / peak reference
elongation. Speed ratio = baseline wall time / FMU wall time (same run).
The table is printed and written to target/results/seed002_baseline.json
(seed002_baseline_smoke.json with --smoke).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import sys
import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parent))
import lumped_mass_eci as lm  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
# TETHER_FMU=/path/to/Tether.fmu runs another build (benches/compare_builds.py)
FMU = Path(os.environ.get("TETHER_FMU") or REPO / "target" / "fmu" / "Tether.fmu")
RESULTS = REPO / "target" / "results"

REF_RTOL = 1e-12
REF_ATOL = (1e-7, 1e-10)  # m, m/s
BDF_ATOL = (1e-3, 1e-6)  # m, m/s


def atol_vector(p, atol_pos, atol_vel):
    n = p.n
    return np.concatenate([np.full(3 * n, atol_pos), np.full(3 * n, atol_vel)])


# ---------------------------------------------------------------------------
# scipy runs
# ---------------------------------------------------------------------------


def run_scipy(p, t_grid, method, rtol, atol, **options):
    """One solve_ivp run; returns (record, elongation history)."""
    rhs = lm.make_rhs(p)
    y0 = lm.initial_state(p)
    cls = lm.CountingBDF if method == "BDF" else lm.CountingDOP853
    t0 = time.perf_counter()
    sol = solve_ivp(rhs, (0.0, float(t_grid[-1])), y0, method=cls, t_eval=t_grid, rtol=rtol, atol=atol, vectorized=True, **options)
    wall = time.perf_counter() - t0
    if not sol.success:
        raise RuntimeError(f"{method} rtol {rtol:g} failed: {sol.message}")
    rec = {"wall": wall, "steps": cls.last.n_steps, "nfev": int(sol.nfev), "njev": int(sol.njev), "nlu": int(sol.nlu)}
    return rec, lm.outputs(sol.y, p)["elongation"]


# ---------------------------------------------------------------------------
# The FMU through fmpy
# ---------------------------------------------------------------------------


class FmuRunner:
    def __init__(self, fmu=None):
        from fmpy import read_model_description
        from fmpy.fmi2 import FMU2Slave

        fmu = Path(fmu) if fmu is not None else FMU
        if not fmu.is_file():
            raise SystemExit(f"{fmu} is missing: build it with ./fmu-build.sh")
        self.dir = tempfile.mkdtemp(prefix="seed002-fmu-")
        with zipfile.ZipFile(fmu) as zf:
            zf.extractall(self.dir)
        self.md = read_model_description(self.dir)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self._cls = FMU2Slave
        self.slave = None

    def close(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def _load(self):
        # fmpy's freeInstance also unloads the library: load it per run,
        # outside the timed span.
        self.slave = self._cls(guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="seed002")

    def vr(self, name):
        return self.vars[name].valueReference

    def _set(self, values):
        s = self.slave
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Real":
                s.setReal([v.valueReference], [float(value)])
            elif v.type in ("Integer", "Enumeration"):
                s.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                s.setBoolean([v.valueReference], [bool(value)])
            else:
                raise ValueError(name)

    def _start(self, start_values):
        s = self.slave
        s.instantiate(loggingOn=False)
        s.setupExperiment(startTime=0.0)
        self._set(start_values)
        s.enterInitializationMode()
        s.exitInitializationMode()

    def _stop(self):
        self.slave.terminate()
        self.slave.freeInstance()

    def initial_outputs(self, start_values, names):
        self._load()
        self._start(start_values)
        vals = self.slave.getReal([self.vr(n) for n in names])
        self._stop()
        return dict(zip(names, vals))

    def run(self, start_values, t_end, h=1.0):
        self._load()
        s = self.slave
        vr_e = [self.vr("elongation")]
        n = int(round(t_end / h))
        hist = np.empty(n + 1)
        t0 = time.perf_counter()
        self._start(start_values)
        hist[0] = s.getReal(vr_e)[0]
        for k in range(n):
            s.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            hist[k + 1] = s.getReal(vr_e)[0]
        wall = time.perf_counter() - t0
        steps = s.getInteger([self.vr("solver.steps"), self.vr("solver.rejectedSteps")])
        self._stop()
        return {"wall": wall, "steps": int(steps[0]), "rejected": int(steps[1])}, hist


# ---------------------------------------------------------------------------
# Initial value problem check
# ---------------------------------------------------------------------------


def check_initial_state(fmu, p, start_values):
    n = p.n
    y0 = lm.initial_state(p)
    r = y0[: 3 * n].reshape(n, 3)
    v = y0[3 * n :].reshape(n, 3)
    names = [f"end{e}.{q}.{c}" for e in "AB" for q in ("position", "velocity") for c in "xyz"]
    scal = ["elongation", "tension.A", "tension.B", "tension.max", "strain.max", "length.stretched", "distance", "mass.total", "energy.total", "cm.altitude", "libration.pitch", "libration.roll"]
    got = fmu.initial_outputs(start_values, names + scal)
    mine = {}
    for e, node in (("A", 0), ("B", n - 1)):
        for q, arr in (("position", r), ("velocity", v)):
            for i, c in enumerate("xyz"):
                mine[f"end{e}.{q}.{c}"] = float(arr[node, i])
    m = lm.node_masses(p)
    R = m @ r / m.sum()
    mine.update({
        "elongation": 0.0, "tension.A": 0.0, "tension.B": 0.0, "tension.max": 0.0, "strain.max": 0.0,
        "length.stretched": p.L, "distance": p.L, "mass.total": float(m.sum()),
        "energy.total": lm.energy(y0, p), "cm.altitude": float(np.linalg.norm(R) - p.radius),
        "libration.pitch": 0.0, "libration.roll": 0.0,
    })
    dpos = max(abs(got[k] - mine[k]) for k in names if "position" in k)
    dvel = max(abs(got[k] - mine[k]) for k in names if "velocity" in k)
    rows = {k: (got[k], mine[k], got[k] - mine[k]) for k in names + scal}
    # Scale of the energy check: the elastic energy at the peak stretch,
    # 0.5 EA e^2 L with e = 20 m / 200 km, is 5e5 J; the total is 1.2e12 J.
    return {"max_position_diff_m": dpos, "max_velocity_diff_m_s": dvel, "energy_diff_J": got["energy.total"] - mine["energy.total"], "rows": rows}


# ---------------------------------------------------------------------------


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--smoke", action="store_true", help="short horizon (150 s), one repeat: for CI, no timing claims")
    ap.add_argument("--material", choices=sorted(lm.MATERIALS), default="kevlar")
    ap.add_argument("--t-end", type=float, default=None, help="horizon [s] (default 5000, 150 with --smoke)")
    ap.add_argument("--repeat", type=int, default=None, help="timed repeats, best kept (default 3, 1 with --smoke)")
    ap.add_argument("--no-analytic-jac", action="store_true", help="skip the BDF runs with the analytic sparse Jacobian")
    ap.add_argument("--no-explicit", action="store_true", help="skip the DOP853 rtol 1e-6 / 1e-8 context runs")
    ap.add_argument("--no-ref-check", action="store_true", help="skip the rtol 1e-11 check of the reference")
    args = ap.parse_args()
    t_end = args.t_end if args.t_end is not None else (150.0 if args.smoke else 5000.0)
    repeat = args.repeat if args.repeat is not None else (1 if args.smoke else 3)
    ref_check = not (args.no_ref_check or args.smoke)

    p = lm.Case.seed002(args.material)
    sv = p.fmu_start_values()
    t_grid = np.arange(0.0, t_end + 0.5, 1.0)
    print(f"seed 002, {args.material}: {p.N} x {p.l / 1e3:g} km, EA {p.EA:g} N, c {p.c:g} N s, rho_L {p.rho:g} kg/m, "
          f"{t_end:g} s sampled every 1 s, best of {repeat}", flush=True)

    fmu = FmuRunner()
    try:
        ivp = check_initial_state(fmu, p, sv)
        print(f"initial state, FMU - this model: positions {ivp['max_position_diff_m']:.2e} m, velocities {ivp['max_velocity_diff_m_s']:.2e} m/s, "
              f"energy {ivp['energy_diff_J']:.3g} J; elongation {ivp['rows']['elongation'][0]:.3g} m, tension.max {ivp['rows']['tension.max'][0]:.3g} N, "
              f"mass {ivp['rows']['mass.total'][0]:.6g} kg, cm.altitude diff {ivp['rows']['cm.altitude'][2]:.2e} m", flush=True)

        ref_rec, ref = run_scipy(p, t_grid, "DOP853", REF_RTOL, atol_vector(p, *REF_ATOL))
        print(f"  reference DOP853 rtol {REF_RTOL:g}: {ref_rec['wall']:.1f} s, {ref_rec['steps']} steps", flush=True)
        peak = float(np.max(ref))
        ref_info = {"method": "DOP853", "rtol": REF_RTOL, "atol_m": REF_ATOL[0], "atol_m_s": REF_ATOL[1], "peak_elongation_m": peak,
                    "t_peak_s": float(t_grid[np.argmax(ref)]), **ref_rec}
        if ref_check:
            chk_rec, chk = run_scipy(p, t_grid, "DOP853", 1e-11, atol_vector(p, 1e-6, 1e-9))
            ref_info["check_rtol_1e-11_error"] = float(np.max(np.abs(chk - ref)) / peak)
            print(f"  reference check DOP853 rtol 1e-11: {chk_rec['wall']:.1f} s, error vs 1e-12 {ref_info['check_rtol_1e-11_error']:.1e}", flush=True)

        sparsity = lm.jac_sparsity(p)
        atol = atol_vector(p, *BDF_ATOL)
        specs = []  # (name, callable returning (record, history))
        for tol in (1e-6, 1e-8):
            specs.append((f"FMU relTol {tol:g}", lambda tol=tol: fmu.run({**sv, "solver.relTol": tol}, t_end)))
        # The FMU's own explicit integrator at its default tolerance: twenty
        # 10 km segments are not stiff (fastest mode 6.3 rad/s), which is
        # where docs/integrators.md says to choose it.
        specs.append(("FMU explicit relTol 1e-06", lambda: fmu.run({**sv, "solver.method": 2}, t_end)))
        for tol in (1e-6, 1e-8):
            specs.append((f"BDF rtol {tol:g}, jac_sparsity", lambda tol=tol: run_scipy(p, t_grid, "BDF", tol, atol, jac_sparsity=sparsity)))
            if not args.no_analytic_jac:
                specs.append((f"BDF rtol {tol:g}, analytic jac", lambda tol=tol: run_scipy(p, t_grid, "BDF", tol, atol, jac=lm.make_jac(p))))
        if not args.no_explicit:
            # Context, not the baseline: scipy's explicit DOP853 at the
            # same tolerances and atol. Its step is bounded by the fastest
            # axial mode (docs/physics.md section 3).
            for tol in (1e-6, 1e-8):
                specs.append((f"DOP853 rtol {tol:g} (context)", lambda tol=tol: run_scipy(p, t_grid, "DOP853", tol, atol)))

        # Rounds: every run once per round, so that load from other work on
        # the machine hits the FMU and the baselines alike; best of the rounds.
        runs = {}  # name -> (record, history)
        for k in range(repeat):
            for name, fn in specs:
                rec, hist = fn()
                walls = runs[name][0]["walls"] + [rec["wall"]] if name in runs else [rec["wall"]]
                rec["walls"] = walls
                rec["wall"] = min(walls)
                runs[name] = (rec, hist)
                print(f"  round {k + 1}: {name}: {walls[-1]:.3f} s", flush=True)
    finally:
        fmu.close()

    fmu_default = runs["FMU relTol 1e-06"][0]["wall"]
    fmu_tight = runs["FMU relTol 1e-08"][0]["wall"]
    table = []
    for name, (rec, hist) in runs.items():
        err = float(np.max(np.abs(hist - ref)) / peak)
        row = {"run": name, "wall_s": rec["wall"], "walls_s": rec["walls"], "steps": rec["steps"], "elongation_error": err,
               "peak_elongation_m": float(np.max(hist))}
        row.update({k: rec[k] for k in ("nfev", "njev", "nlu", "rejected") if k in rec})
        if not name.startswith("FMU"):
            row["ratio_vs_fmu_1e-6"] = rec["wall"] / fmu_default
            row["ratio_vs_fmu_1e-8"] = rec["wall"] / fmu_tight
        table.append(row)

    print()
    print(f"{'run':<32} {'wall [s]':>9} {'steps':>7} {'nfev/njev/nlu':>17} {'elong. err':>10} {'/FMU 1e-6':>9} {'/FMU 1e-8':>9}")
    for row in table:
        fev = f"{row['nfev']}/{row['njev']}/{row['nlu']}" if "nfev" in row else f"rej {row['rejected']}"
        ratios = f"{row['ratio_vs_fmu_1e-6']:>9.0f} {row['ratio_vs_fmu_1e-8']:>9.0f}" if "ratio_vs_fmu_1e-6" in row else f"{'':>9} {'':>9}"
        print(f"{row['run']:<32} {row['wall_s']:>9.3f} {row['steps']:>7} {fev:>17} {row['elongation_error']:>10.1e} {ratios}")
    print(f"{'reference DOP853 rtol 1e-12':<32} {ref_rec['wall']:>9.3f} {ref_rec['steps']:>7} {ref_rec['nfev']:>17} {'0':>10}   "
          f"peak elongation {peak:.4f} m at {ref_info['t_peak_s']:g} s")
    if "check_rtol_1e-11_error" in ref_info:
        print(f"reference rtol 1e-11 vs 1e-12: {ref_info['check_rtol_1e-11_error']:.1e} of the peak")

    out = {
        "case": {"material": args.material, "t_end_s": t_end, "sample_s": 1.0, "repeat": repeat, "smoke": args.smoke, "fmu_start_values": sv,
                 "bdf_atol_m": BDF_ATOL[0], "bdf_atol_m_s": BDF_ATOL[1]},
        "initial_state_check": {k: v for k, v in ivp.items() if k != "rows"} | {"rows": {k: list(v) for k, v in ivp["rows"].items()}},
        "reference": ref_info,
        "runs": table,
        "machine": {"cpus": os.cpu_count(), "python": sys.version.split()[0], "load_average": list(os.getloadavg())},
    }
    RESULTS.mkdir(parents=True, exist_ok=True)
    path = RESULTS / ("seed002_baseline_smoke.json" if args.smoke else "seed002_baseline.json")
    if args.material != "kevlar":
        path = path.with_name(path.stem + f"_{args.material}.json")
    path.write_text(json.dumps(out, indent=2) + "\n")
    print(f"wrote {path.relative_to(REPO)}")
    if not all(math.isfinite(r["elongation_error"]) for r in table):
        raise SystemExit("non-finite elongation error")


if __name__ == "__main__":
    main()
