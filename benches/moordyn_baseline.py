"""Tether.fmu against MoorDyn on a hanging line in uniform gravity, at equal accuracy.

    .venv/bin/pip install -r benches/requirements.txt      # moordyn
    .venv/bin/python benches/moordyn_baseline.py            # full: 100 segments 100 s, 1000 segments 10 s
    .venv/bin/python benches/moordyn_baseline.py --smoke    # 20 segments, 2 s, a few seconds, asserts no timing
    .venv/bin/python benches/moordyn_baseline.py --cases 100:100   # one case only

The full run takes about 20-25 minutes on 2 cores, most of it MoorDyn at 1000
segments (an explicit code at a ~3 us step). It writes
target/results/moordyn_baseline.json (--smoke: moordyn_baseline_smoke.json).

The case (docs/physics.md section 5, case 11 with a tip mass, released instead of static)
-------------------------------------------------------------------------
1000 m of line, EA 6e5 N, 0.05 kg/m, hanging from a fixed point with a 50 kg
point mass at its lower end, g = 9.80665, no water. It starts straight,
vertical, unstretched and at rest, and falls into its bounce. Kelvin-Voigt
damping c (N s, damping tension = c * d(strain)/dt) puts the bounce mode (tip
mass on a massive bar: beta tan beta = m_line / m_tip, omega = beta/L
sqrt(EA/rho_L)) at 2% of critical: c = 2 * 0.02 * EA / omega = 8053 N s. Then
no segment goes slack after the release front has passed (checked below on the
exact solution), so the two codes' different slack laws never matter.

How the two models are made the same lumped system
--------------------------------------------------
* Nodes: both put rho_L * l0 on every interior node and rho_L * l0 / 2 on each
  end node. The FMU adds the end half-segment to endB.mass; MoorDyn gives the
  line's end node half a segment and adds it to the free point it is attached
  to (checked: MoorDyn's end-node weight is rho_L l0/2 g). So the tip is
  50 kg + rho_L l0 / 2 in both; A/the top point is fixed.
* Damping: MoorDyn's BA > 0 is in N s and its damping tension is BA * strain
  rate, the same as tether.damping. (A negative BA would be a damping ratio of
  each segment's own axial mode, which depends on the mesh; not used.)
* Water: rho = 0, Cd = CdAx = Ca = CaAx = 0, depth 1e4 m: no buoyancy, added
  mass, drag or seabed. MoorDyn's initial-condition solver is skipped
  (Init_NoIC) so it starts from the straight unstretched line of its input.
* Tension law: the FMU's is max(0, EA e + c de/dt) for e > 0 and 0 otherwise;
  MoorDyn's is EA max(e, 0) + c de/dt. They are the same while every segment
  is taut, which the exact solution shows for t > 0.5 s (before that the
  segments ahead of the release front carry ~1e-10 N).
* The tip tension of both is EA (l/l0 - 1) + c (dl/dt)/l0 of the last segment
  (FMU: tension.B; MoorDyn: from its last two nodes, which equals its
  GetLineFairTen).

Reference, errors, timing
-------------------------
* Converged reference: the FMU at solver.relTol 1e-11, every 10 ms. Checked
  against the exact solution of the same lumped equations: while taut the 1-D
  chain is linear with stiffness-proportional damping, so it decouples into
  modes, each solved in closed form (independent of either code).
* Error: RMS(tension.B - reference) / RMS(reference) at the run's own sample
  times (MoorDyn every 10 ms; the FMU at its communication points).
* MoorDyn (explicit, fixed step): its largest stable dtM is bisected (no NaN,
  tensions within 10x static), for RK2 (its default) and RK4. It then runs with
  the largest dtM <= that which divides 10 ms (the same number of steps as
  dtM = dt_max, whose last step per 10 ms would be a remainder). At 1000
  segments only the scheme predicted fastest (stages / dt_max) runs.
* The FMU: solver.relTol from 1e-3 down, at communication steps 0.1 s and
  0.01 s, until two tolerances give an error <= max(1e-4, MoorDyn's error);
  the fastest of those (best of --repeat) counts.
* Wall time: best of --repeat. The FMU: fmpy in-process loop from instantiation
  to the last doStep (extraction and imports excluded). MoorDyn: from Create to
  the last Step, stdout sent to /dev/null at the file-descriptor level and its
  own output files off. A MoorDyn run longer than 120 s is run once, and also
  timed best-of --repeat over its first tenth, times 10 (a fixed-step explicit
  code costs the same every step); the smaller of the two counts.
"""

from __future__ import annotations

import argparse
import contextlib
import ctypes
import hashlib
import json
import math
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests" / "python"))
import helpers  # noqa: E402  (tests/python/helpers.py: the packaged FMU through fmpy)

LENGTH = 1000.0  # m
EA = 6e5  # N
RHO_L = 0.05  # kg/m
M_TIP = 50.0  # kg
G = 9.80665  # m/s2
ZETA = 0.02  # bounce mode, fraction of critical
SAMPLE = 0.01  # s, MoorDyn and reference sampling
REF_TOL = 1e-11
TOL_TARGET = 1e-4
FMU_TOLS = [1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8]
FMU_STEPS = [0.1, 0.01]
SCHEMES = {"RK2": 2, "RK4": 4}  # MoorDyn tScheme -> derivative evaluations per step
RADIUS = {"RK2": 2.0, "RK4": 2.785}  # stability interval on the negative real axis
Z_TOP = -1.0  # m, fixed point (MoorDyn wants z <= 0)
DEPTH = 1e4  # m, far below the line
DIAM = 1e-3  # m, irrelevant without water


def bounce_damping():
    """(beta, omega, c) of the fixed-bar + tip-mass bounce mode at ZETA."""
    from scipy.optimize import brentq

    ratio = RHO_L * LENGTH / M_TIP
    beta = brentq(lambda b: b * math.tan(b) - ratio, 1e-12, math.pi / 2 - 1e-12, xtol=1e-15)
    omega = beta / LENGTH * math.sqrt(EA / RHO_L)
    return beta, omega, 2.0 * ZETA * EA / omega


BETA, OMEGA, DAMPING = bounce_damping()


def rms_err(x, ref):
    return float(np.sqrt(np.mean((np.asarray(x) - ref) ** 2)) / np.sqrt(np.mean(ref**2)))


def grid(t_end, h):
    n = int(round(t_end / h))
    return np.arange(1, n + 1) * h


# --------------------------------------------------------------------------
# Exact solution of the lumped chain while taut (independent check)
# --------------------------------------------------------------------------


def exact_solution(n_seg, times, strains=False):
    """Tip tension of the 1-D lumped chain (node 0 fixed, nodes 1..N, tip node
    M_TIP + rho l0/2), released unstretched from rest, with the taut law
    T = EA e + c de/dt. Modal: K phi = w^2 M phi, C = (c/EA) K. Optionally
    the smallest strain and segment tension over all segments at each time."""
    from scipy.linalg import eigh_tridiagonal, solve_banded

    l0 = LENGTH / n_seg
    k = EA / l0
    mass = np.full(n_seg, RHO_L * l0)
    mass[-1] = M_TIP + RHO_L * l0 / 2
    kd = np.full(n_seg, 2 * k)
    kd[-1] = k
    ke = np.full(n_seg - 1, -k)
    s = 1.0 / np.sqrt(mass)
    w2, psi = eigh_tridiagonal(kd * s * s, ke * s[:-1] * s[1:])
    phi = psi * s[:, None]  # mass-normalised
    ab = np.zeros((3, n_seg))
    ab[0, 1:] = ke
    ab[1] = kd
    ab[2, :-1] = ke
    u_static = solve_banded((1, 1), ab, mass * G)
    q0 = phi.T @ (mass * -u_static)
    om = np.sqrt(w2)
    zeta = DAMPING * om / (2 * EA)
    under = zeta < 1
    lam1 = np.where(under, -zeta * om + 1j * om * np.sqrt(np.abs(1 - zeta**2)),
                    -om * (zeta + np.sqrt(np.abs(zeta**2 - 1))) + 0j)
    lam2 = np.where(under, np.conj(lam1), om**2 / lam1)  # the slow overdamped root without cancellation
    sep = float(np.min(np.abs(lam1 - lam2) / om))
    dphi = np.vstack([phi[:1], np.diff(phi, axis=0)])  # segment j: node j - node j-1 (node 0 fixed)
    e_static = np.diff(np.concatenate([[0.0], u_static])) / l0
    tip = np.empty(len(times))
    e_min = np.empty(len(times)) if strains else None
    t_min = np.empty(len(times)) if strains else None
    for a in range(0, len(times), 500):
        t = np.asarray(times[a:a + 500])[None, :]
        e1, e2 = np.exp(lam1[:, None] * t), np.exp(lam2[:, None] * t)
        den = (lam2 - lam1)[:, None]
        q = (q0[:, None] * (lam2[:, None] * e1 - lam1[:, None] * e2) / den).real
        qd = (q0[:, None] * (lam1 * lam2)[:, None] * (e1 - e2) / den).real
        tip[a:a + 500] = mass[-1] * G + dphi[-1] @ (EA * q + DAMPING * qd) / l0
        if strains:
            e = e_static[:, None] + dphi @ q / l0
            ed = dphi @ qd / l0
            e_min[a:a + 500] = e.min(0)
            t_min[a:a + 500] = (EA * e + DAMPING * ed).min(0)
    info = {"modes": n_seg, "zeta_min": float(zeta.min()), "zeta_max": float(zeta.max()),
            "bounce_omega_discrete": float(om[0]), "min_root_separation_over_omega": sep}
    return tip, e_min, t_min, info


# --------------------------------------------------------------------------
# The FMU
# --------------------------------------------------------------------------


def fmu_start_values(n_seg, rel_tol):
    return {
        "gravity.model": 2,  # uniform
        "gravity.g": G,
        "endA.fixed": True,
        "init.deployUp": False,
        "init.equilibriumStretch": False,
        "tether.length": LENGTH,
        "tether.EA": EA,
        "tether.linearDensity": RHO_L,
        "endB.mass": M_TIP,
        "tether.segments": n_seg,
        "tether.damping": DAMPING,
        "solver.method": 1,
        "solver.relTol": rel_tol,
        # The unstretched release sends a slack front down the line; at 1000
        # segments its first 0.2 s need ~5000 step attempts per 0.1 s
        # communication step (half of them Newton failures at slack/taut
        # kinks), above the automatic budget of 1996.
        "solver.maxSteps": 100_000,
    }


def fmu_run(n_seg, t_end, rel_tol, h, slack=False):
    """tension.B at every communication point; wall from instantiation to the last doStep."""
    n = int(round(t_end / h))
    out = np.empty(n)
    slack_flags = np.zeros(n, bool) if slack else None
    t0 = time.perf_counter()
    s = helpers.Slave()
    try:
        s.initialize(fmu_start_values(n_seg, rel_tol))
        vr = [s.vr("tension.B")]
        wall_02 = None
        for i in range(n):
            s.fmu.doStep(currentCommunicationPoint=i * h, communicationStepSize=h)
            out[i] = s.fmu.getReal(vr)[0]
            if wall_02 is None and (i + 1) * h > 0.2 - 1e-9:
                wall_02 = time.perf_counter() - t0
            if slack:
                slack_flags[i] = s.get(["slack"])[0]
        wall = time.perf_counter() - t0
    finally:
        s.free()
    return {"wall": wall, "wall_first_0.2s": wall_02, "tension": out, "slack": slack_flags}


# --------------------------------------------------------------------------
# MoorDyn
# --------------------------------------------------------------------------


@contextlib.contextmanager
def silenced(stderr=False):
    """Send fds 1 (and 2) to /dev/null: MoorDyn prints from C++."""
    libc = ctypes.CDLL(None)
    sys.stdout.flush()
    sys.stderr.flush()
    fds = [1, 2] if stderr else [1]
    saved = [os.dup(fd) for fd in fds]
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        for fd in fds:
            os.dup2(null, fd)
        yield
    finally:
        libc.fflush(None)
        for fd, sv in zip(fds, saved):
            os.dup2(sv, fd)
            os.close(sv)
        os.close(null)


def moordyn_input(path, *, title, length, n_seg, ea, rho_l, damping, diam, z_top, z_tip, tip_mass,
                  tip_volume, dt, scheme, rho_w, depth):
    """A MoorDyn input file: one line from a fixed point (z_top, m) to a free
    point (z_tip, m; mass kg, volume m3), no drag or added mass."""
    path.write_text(f"""--------------------- MoorDyn Input File ------------------------------------
Tether.fmu bench: {title}
---------------------- LINE TYPES --------------------------------------------
TypeName  Diam     Mass/m     EA       BA/-zeta    EI   Cd   Ca   CdAx  CaAx
(name)    (m)      (kg/m)     (N)      (N-s/-)     (N-m^2) (-) (-) (-)  (-)
tether    {diam!r}  {rho_l!r}  {ea!r}  {damping!r}  0    0.0  0.0  0.0   0.0
---------------------- POINTS ------------------------------------------------
ID  Attachment  X    Y    Z          Mass      Volume  CdA  Ca
(#) (word/ID)   (m)  (m)  (m)        (kg)      (m^3)   (m^2) (-)
1   Fixed       0.0  0.0  {z_top!r}  0.0       0.0     0.0  0.0
2   Free        0.0  0.0  {z_tip!r}  {tip_mass!r}  {tip_volume!r}     0.0  0.0
---------------------- LINES -------------------------------------------------
ID  LineType  AttachA  AttachB  UnstrLen   NumSegs  LineOutputs
(#) (name)    (ID)     (ID)     (m)        (-)      (-)
1   tether    1        2        {length!r}  {n_seg}  -
---------------------- OPTIONS -----------------------------------------------
{dt!r}  dtM
{scheme}  tScheme
{G!r}  g
{rho_w!r}  rho
{depth!r}  WtrDpth
0  writeLog
1  disableOutput
1  disableOutTime
---------------------- OUTPUTS -----------------------------------------------
---------------------- need this line -----------------------------------------
""")


def md_input(path, n_seg, dt, scheme):
    moordyn_input(path, title=f"{LENGTH:g} m line from a fixed point, {M_TIP:g} kg free point at its lower end, no water",
                  length=LENGTH, n_seg=n_seg, ea=EA, rho_l=RHO_L, damping=DAMPING, diam=DIAM, z_top=Z_TOP,
                  z_tip=Z_TOP - LENGTH, tip_mass=M_TIP, tip_volume=0.0, dt=dt, scheme=scheme, rho_w=0.0,
                  depth=DEPTH)


def segment_tension(md, line, i, l0, ea, damping):
    """MoorDyn's tension law of segment i (nodes i-1, i), N:
    EA max(e, 0) + c de/dt, for an unstretched length l0 (m)."""
    ra = np.array(md.GetLineNodePos(line, i - 1))
    rb = np.array(md.GetLineNodePos(line, i))
    va = np.array(md.GetLineNodeVel(line, i - 1))
    vb = np.array(md.GetLineNodeVel(line, i))
    d = rb - ra
    ln = float(np.linalg.norm(d))
    ldot = float(d @ (vb - va)) / ln
    return ea * max(ln / l0 - 1.0, 0.0) + damping * ldot / l0


def alternating_rate(ea, damping, l0, m):
    """The fastest rate (1/s) of a damped chain of node mass m (kg) and
    segments l0 (m): its alternating mode, lam^2 + 2a lam + w^2 = 0 with
    a = 2 c / (l0 m), w = 2 sqrt(EA / (l0 m)). An explicit scheme is stable
    up to about its stability radius / lam."""
    a = 2.0 * damping / (l0 * m)
    w = 2.0 * math.sqrt(ea / (l0 * m))
    return a + math.sqrt(a * a - w * w) if a > w else w


class MoorDynCase:
    def __init__(self, workdir, n_seg):
        self.workdir = Path(workdir)
        self.n = n_seg
        self.l0 = LENGTH / n_seg
        self.static_tip = (M_TIP + RHO_L * self.l0 / 2) * G

    def _segment_tension(self, md, line, i):
        return segment_tension(md, line, i, self.l0, EA, DAMPING)

    def run(self, scheme, dt, t_end, h, quiet_errors=False, limit=None):
        """Steps of exactly dt (dt must divide h), tip tension every h.
        Returns dict(ok, wall, tension, ...). limit: stop after this many samples."""
        import moordyn as md

        n_out = int(round(t_end / h)) if limit is None else limit
        path = self.workdir / f"md_{self.n}_{scheme}.txt"
        # dtM a hair above h/m: MoorDyn steps dtM while t_target - t > dtM, then the
        # remainder, so this gives m steps per call and no round-off sliver step.
        md_input(path, self.n, dt * (1 + 1e-10), scheme)
        out = np.full(n_out, np.nan)
        ok, err = True, None
        extra = {}
        with silenced(stderr=quiet_errors):
            t0 = time.perf_counter()
            system = md.Create(str(path))
            try:
                md.Init_NoIC(system, [], [])
                line = md.GetLine(system, 1)
                for k in range(n_out):
                    md.Step(system, [], [], k * h, h)
                    out[k] = self._segment_tension(md, line, self.n)
                wall = time.perf_counter() - t0
                top = self._segment_tension(md, line, 1)
                zs = [md.GetLineNodePos(line, i)[2] for i in range(self.n + 1)]
                extra = {"fairten_minus_own": abs(md.GetLineFairTen(line) - out[-1]),
                         "end_node_weight": -md.GetLineNodeWeight(line, self.n)[2],
                         "interior_node_weight": -md.GetLineNodeWeight(line, max(1, self.n // 2))[2]
                         if self.n > 1 else None}
                if not (np.all(np.isfinite(out)) and np.all(np.isfinite(zs)) and math.isfinite(top)
                        and np.max(np.abs(out)) < 10 * self.static_tip
                        and abs(top) < 10 * (M_TIP + RHO_L * LENGTH) * G):
                    ok, err = False, "tension not sane"
            except RuntimeError as exc:
                wall = time.perf_counter() - t0
                ok, err = False, str(exc)
            finally:
                md.Close(system)
        return {"ok": ok, "error": err, "wall": wall, "tension": out, **extra}

    def stable(self, scheme, dt, n_steps):
        """n_steps of dt, checked at the end."""
        per_call = max(1, min(200, n_steps))
        calls = max(1, n_steps // per_call)
        r = self.run(scheme, dt, calls * per_call * dt, per_call * dt, quiet_errors=True)
        return r["ok"]

    def max_dt(self, scheme, n_steps, cap):
        """Largest stable dt (bisection to 0.3%); (dt_stable, dt_unstable, trials)."""
        lam = alternating_rate(EA, DAMPING, self.l0, RHO_L * self.l0)
        dt = min(cap, RADIUS[scheme] / lam)
        trials = []

        def test(x):
            ok = self.stable(scheme, x, n_steps)
            trials.append((x, ok))
            return ok

        lo = hi = None
        for _ in range(30):
            if test(dt):
                lo = dt
                if dt >= cap:
                    return cap, None, trials
                dt = min(cap, dt * 1.25)
            else:
                hi = dt
                dt /= 1.25
            if lo is not None and hi is not None:
                break
        while hi / lo > 1.003:
            mid = math.sqrt(lo * hi)
            if test(mid):
                lo = mid
            else:
                hi = mid
        return lo, hi, trials


# --------------------------------------------------------------------------
# The bench
# --------------------------------------------------------------------------


def fmu_search(n_seg, t_end, ref, target, cache, repeat, log, n_passing=2):
    """For each communication step: relTol from loose to tight until n_passing
    of them have error <= target (a tighter tolerance is not always slower);
    the two fastest of those are timed best of `repeat`, and the faster is the
    row for that step. Returns a list of rows."""
    rows = []
    for h in FMU_STEPS:
        stride = int(round(h / SAMPLE))
        ref_h = ref[stride - 1::stride]
        passing = []
        for tol in FMU_TOLS:
            key = (tol, h)
            if key not in cache:
                r = fmu_run(n_seg, t_end, tol, h)
                cache[key] = {"walls": [r["wall"]], "wall_first_0.2s": r["wall_first_0.2s"],
                              "err": rms_err(r["tension"], ref_h), "tension": r["tension"]}
                log(f"  FMU relTol {tol:g} h {h:g}: err {cache[key]['err']:.2e}, wall {r['wall']:.3f} s")
            if cache[key]["err"] <= target:
                passing.append(key)
                if len(passing) >= n_passing:
                    break
        if not passing:
            log(f"  FMU: no relTol down to {FMU_TOLS[-1]:g} reaches {target:.1e} at h {h:g}")
            continue
        timed = sorted(passing, key=lambda k: min(cache[k]["walls"]))[:2]
        for key in timed:
            while len(cache[key]["walls"]) < repeat:
                cache[key]["walls"].append(fmu_run(n_seg, t_end, key[0], h)["wall"])
        key = min(timed, key=lambda k: min(cache[k]["walls"]))
        c = cache[key]
        rows.append({"code": "FMU", "relTol": key[0], "h": h, "wall": min(c["walls"]), "walls": c["walls"],
                     "wall_first_0.2s": c["wall_first_0.2s"], "err": c["err"], "target": target,
                     "tension": c["tension"]})
    return rows


def run_case(n_seg, t_end, args, workdir, log):
    res = {"segments": n_seg, "t_end": t_end}
    times = grid(t_end, SAMPLE)

    # Reference and its independent check.
    t0 = time.perf_counter()
    r = fmu_run(n_seg, t_end, REF_TOL, SAMPLE, slack=True)
    ref = r["tension"]
    log(f"  reference: FMU relTol {REF_TOL:g} every {SAMPLE} s, {r['wall']:.1f} s")
    exact, e_min, tmin, info = exact_solution(n_seg, times, strains=True)
    late = times > 0.5
    slack_times = times[r["slack"]]
    res["reference"] = {
        "fmu_relTol": REF_TOL, "fmu_wall": r["wall"], "rms": float(np.sqrt(np.mean(ref**2))),
        "vs_exact_rms_rel": rms_err(ref, exact), "vs_exact_max_abs": float(np.max(np.abs(ref - exact))),
        "exact": info, "fmu_slack_last_time": float(slack_times.max()) if len(slack_times) else None,
        "exact_min_strain_t>0.5": float(e_min[late].min()) if late.any() else None,
        "exact_min_segment_tension_t>0.5": float(tmin[late].min()) if late.any() else None,
        "exact_min_segment_tension_all": float(tmin.min()),
        "static_tip_tension": (M_TIP + RHO_L * LENGTH / n_seg / 2) * G,
        "tip_tension_end": float(ref[-1]), "seconds_to_compute": time.perf_counter() - t0,
    }
    log(f"  reference vs exact modal solution: RMS {res['reference']['vs_exact_rms_rel']:.2e} of RMS, "
        f"max {res['reference']['vs_exact_max_abs']:.2e} N; min segment tension t>0.5 s "
        f"{res['reference']['exact_min_segment_tension_t>0.5']}")

    # MoorDyn: largest stable dt, then the run.
    mdc = MoorDynCase(workdir, n_seg)
    large = n_seg >= 1000
    n_trial = 200 if args.smoke else 20000
    md_rows = []
    dts = {}
    for scheme in args.schemes:
        t1 = time.perf_counter()
        lo, hi, trials = mdc.max_dt(scheme, min(n_trial, max(1, int(t_end / SAMPLE) * 10)), SAMPLE)
        dts[scheme] = {"dt_max": lo, "dt_unstable": hi, "trials": trials, "seconds": time.perf_counter() - t1}
        log(f"  MoorDyn {scheme}: largest stable dt {lo * 1e3:.4g} ms"
            + (f" (unstable at {hi * 1e3:.4g} ms)" if hi else " (capped at the sample interval)")
            + f", {len(trials)} trials, {dts[scheme]['seconds']:.0f} s")
    res["moordyn_dt"] = dts
    run_schemes = list(args.schemes)
    if large and not args.all_schemes and len(run_schemes) > 1:
        cost = {s: SCHEMES[s] * math.ceil(SAMPLE / dts[s]["dt_max"]) for s in run_schemes}
        run_schemes = [min(cost, key=cost.get)]
        log(f"  MoorDyn at {n_seg} segments: running only {run_schemes[0]} (predicted cheapest: "
            + ", ".join(f"{s} {c} evaluations per 10 ms" for s, c in cost.items()) + ")")
    for scheme in run_schemes:
        dt = SAMPLE / math.ceil(SAMPLE / dts[scheme]["dt_max"] * (1 - 1e-12))
        walls = []
        for attempt in range(4):
            m = mdc.run(scheme, dt, t_end, SAMPLE)
            if m["ok"]:
                break
            log(f"  MoorDyn {scheme} dt {dt * 1e3:.4g} ms failed over the full run ({m['error']}); 2% smaller")
            dt = SAMPLE / (round(SAMPLE / dt) + max(1, round(0.02 * SAMPLE / dt)))
        if not m["ok"]:
            raise SystemExit(f"MoorDyn {scheme} never stable over the full run")
        walls.append(m["wall"])
        slice_best = None
        if m["wall"] > 120.0:
            n10 = int(round(t_end / SAMPLE)) // 10
            sl = [mdc.run(scheme, dt, t_end, SAMPLE, limit=n10)["wall"] for _ in range(args.repeat)]
            slice_best = min(sl) * (int(round(t_end / SAMPLE)) / n10)
            log(f"  MoorDyn {scheme}: full run {m['wall']:.1f} s; first tenth best of {args.repeat} x 10 = "
                f"{slice_best:.1f} s")
        else:
            while len(walls) < args.repeat:
                walls.append(mdc.run(scheme, dt, t_end, SAMPLE)["wall"])
        wall = min(walls + ([slice_best] if slice_best else []))
        err = rms_err(m["tension"], ref)
        row = {"code": f"MoorDyn {scheme}", "scheme": scheme, "dt": dt, "dt_max": dts[scheme]["dt_max"],
               "wall": wall, "walls": walls, "wall_slice_x10": slice_best, "err": err,
               "err_vs_exact": rms_err(m["tension"], exact),
               "err_at_0.1s": rms_err(m["tension"][9::10], ref[9::10]) if len(ref) >= 10 else None,
               "fairten_minus_own": m.get("fairten_minus_own"), "end_node_weight": m.get("end_node_weight"),
               "interior_node_weight": m.get("interior_node_weight")}
        log(f"  MoorDyn {scheme} dt {dt * 1e3:.4g} ms: err {err:.2e}, wall {wall:.2f} s")
        md_rows.append(row)

    # Convergence check of MoorDyn itself (same model, a quarter of the step).
    if not large and not args.no_md_convergence and "RK4" in dts:
        dt = SAMPLE / (4 * math.ceil(SAMPLE / dts["RK4"]["dt_max"] * (1 - 1e-12)))
        m = mdc.run("RK4", dt, t_end, SAMPLE)
        res["moordyn_rk4_quarter_dt"] = {"dt": dt, "ok": m["ok"], "err": rms_err(m["tension"], ref),
                                         "err_vs_exact": rms_err(m["tension"], exact)}
        log(f"  MoorDyn RK4 at dt {dt * 1e3:.4g} ms: err vs reference {res['moordyn_rk4_quarter_dt']['err']:.2e}")

    # The FMU at equal accuracy, per MoorDyn scheme.
    cache = {}
    fmu_rows_by_target = {}
    for row in md_rows:
        target = max(TOL_TARGET, row["err"])
        if target not in fmu_rows_by_target:
            fmu_rows_by_target[target] = fmu_search(n_seg, t_end, ref, target, cache, args.repeat, log)
        cands = fmu_rows_by_target[target]
        if not cands:
            row["fmu"] = None
            continue
        best = min(cands, key=lambda x: x["wall"])
        row["fmu"] = {"relTol": best["relTol"], "h": best["h"], "wall": best["wall"]}
        row["ratio"] = row["wall"] / best["wall"]
        best["best_for"] = best.get("best_for", []) + [row["code"]]
    fmu_rows = []
    for target, cands in fmu_rows_by_target.items():
        for c in cands:
            key = (c["relTol"], c["h"])
            if all((f["relTol"], f["h"]) != key for f in fmu_rows):
                c["err_vs_exact"] = rms_err(c["tension"], exact[int(round(c["h"] / SAMPLE)) - 1::int(round(c["h"] / SAMPLE))])
                fmu_rows.append(c)
    res["fmu_tolerance_sweep"] = [{"relTol": k[0], "h": k[1], "err": v["err"], "walls": v["walls"],
                                   "wall_first_0.2s": v["wall_first_0.2s"]} for k, v in cache.items()]
    for c in fmu_rows:
        c.pop("tension", None)
    res["moordyn"] = md_rows
    res["fmu"] = fmu_rows
    ratios = [r["ratio"] for r in md_rows if r.get("ratio")]
    res["ratio_moordyn_over_fmu"] = min(ratios) if ratios else None
    return res


def print_table(results):
    print()
    print(f"{'segments':>8}  {'code':<12} {'dt or relTol':>22} {'wall [s]':>9} {'tip T RMS err':>13} "
          f"{'vs exact':>9} {'MoorDyn/FMU':>11}")
    for res in results:
        n = res["segments"]
        for r in res["moordyn"]:
            f = r.get("fmu")
            vs = f"{r['ratio']:.1f} (vs FMU {f['relTol']:g}, h {f['h']:g})" if f else "-"
            print(f"{n:>8}  {r['code']:<12} {'dt ' + format(r['dt'] * 1e3, '.4g') + ' ms':>22} {r['wall']:>9.3f} "
                  f"{r['err']:>13.2e} {r['err_vs_exact']:>9.2e} {vs:>11}")
        for r in res["fmu"]:
            label = f"relTol {r['relTol']:g}, h {r['h']:g} s"
            print(f"{n:>8}  {'FMU':<12} {label:>22} {r['wall']:>9.3f} {r['err']:>13.2e} "
                  f"{r['err_vs_exact']:>9.2e} {'':>11}   (target {r['target']:.1e}; first 0.2 s: "
                  f"{r['wall_first_0.2s']:.3f} s)")
        ref = res["reference"]
        print(f"{n:>8}  {'reference':<12} {'FMU relTol ' + format(REF_TOL, 'g'):>22} {ref['fmu_wall']:>9.3f} "
              f"{'-':>13} {ref['vs_exact_rms_rel']:>9.2e}")
    print()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--smoke", action="store_true", help="20 segments, 2 s, repeat 1: a few seconds, for CI")
    ap.add_argument("--cases", default=None, help="segments:seconds,... (default 100:100,1000:10)")
    ap.add_argument("--repeat", type=int, default=3, help="timings are the best of this many runs")
    ap.add_argument("--schemes", default="RK2,RK4", help="MoorDyn time schemes")
    ap.add_argument("--all-schemes", action="store_true", help="run every scheme at 1000 segments too")
    ap.add_argument("--no-md-convergence", action="store_true", help="skip MoorDyn RK4 at dt_max/4")
    ap.add_argument("--out", default=None, help="JSON output path")
    args = ap.parse_args()
    args.schemes = [s.strip() for s in args.schemes.split(",") if s.strip()]
    for s in args.schemes:
        if s not in SCHEMES:
            ap.error(f"unknown scheme {s}; known: {', '.join(SCHEMES)}")
    if args.smoke:
        cases = [(20, 2.0)]
        args.repeat = 1
    elif args.cases:
        cases = [(int(a), float(b)) for a, b in (c.split(":") for c in args.cases.split(","))]
    else:
        cases = [(100, 100.0), (1000, 10.0)]
    out = Path(args.out) if args.out else helpers.RESULTS / (
        "moordyn_baseline_smoke.json" if args.smoke else "moordyn_baseline.json")

    import moordyn  # noqa: F401  (fail early with a clear message)

    fmu = helpers.require_fmu()
    fmu_info = {"path": str(fmu), "sha256": hashlib.sha256(fmu.read_bytes()).hexdigest(),
                "mtime": time.strftime("%Y-%m-%dT%H:%M:%S", time.localtime(fmu.stat().st_mtime))}
    helpers.unzipdir()  # extracted once, outside every timing: all runs use this build

    def log(msg):
        print(msg, flush=True)

    log(f"bounce: beta {BETA:.6f}, omega {OMEGA:.6f} rad/s, period {2 * math.pi / OMEGA:.4f} s; "
        f"damping c = {DAMPING:.3f} N s (zeta {ZETA})")
    results = []
    t_all = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="moordyn-bench-") as wd:
        for n_seg, t_end in cases:
            log(f"case: {n_seg} segments, {t_end:g} s")
            results.append(run_case(n_seg, t_end, args, wd, log))
    print_table(results)
    for res in results:
        if res["ratio_moordyn_over_fmu"] is not None:
            print(f"{res['segments']} segments: MoorDyn / FMU at equal accuracy = {res['ratio_moordyn_over_fmu']:.1f}"
                  f" (target >= 10)")
    doc = {
        "case": {"length": LENGTH, "EA": EA, "linearDensity": RHO_L, "tipMass": M_TIP, "g": G,
                 "zeta_bounce": ZETA, "beta": BETA, "omega_bounce": OMEGA, "damping": DAMPING,
                 "released": "straight, vertical, unstretched, at rest", "water": "none (rho 0, Cd = Ca = 0)"},
        "sample_interval": SAMPLE, "error": "RMS(tip tension - reference) / RMS(reference)",
        "error_target_floor": TOL_TARGET, "smoke": args.smoke, "repeat": args.repeat,
        "fmu": fmu_info,
        "moordyn_version": _moordyn_version(), "cpu_count": os.cpu_count(),
        "total_seconds": time.perf_counter() - t_all, "results": results,
    }
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(doc, indent=2, default=_json_default))
    print(f"wrote {out}")


def _moordyn_version():
    try:
        from importlib.metadata import version

        return version("moordyn")
    except Exception:  # pragma: no cover
        return None


def _json_default(x):
    if isinstance(x, (np.floating, np.integer)):
        return x.item()
    if isinstance(x, np.bool_):
        return bool(x)
    if isinstance(x, np.ndarray):
        return x.tolist()
    raise TypeError(type(x))


if __name__ == "__main__":
    main()
