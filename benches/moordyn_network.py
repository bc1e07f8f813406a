"""A network FMU against MoorDyn on a three-line star under uniform gravity, at equal accuracy.

    .venv/bin/pip install -r benches/requirements.txt      # moordyn
    .venv/bin/python benches/moordyn_network.py            # 10 segments per line, 10 s
    .venv/bin/python benches/moordyn_network.py --segments 30

Needs target/fmu/tether-network (./fmu-build.sh). Writes
target/results/moordyn_network.json and prints a table.

The case
--------
Three steel wires (EA 4e6 N, 0.22 kg/m) from fixed points 100 m up on a
circle of 30 m radius meet at a free 200 kg ring below the circle's centre,
g = 9.80665, no water. The wires are 104.40 m long (the span). Both codes
start at rest from MoorDyn's initial line shape (its elastic catenary of
each wire under its own weight, which it computes even without its
initial-condition solver), and the ring's weight then loads the wires.
Kelvin-Voigt damping c = 8e3 N s (damping tension c de/dt) damps the
bounce. The wires are steep (17 degrees from the vertical) and the ring
heavy, so no segment goes slack, and the two codes' slack laws (ours: no
force in compression at all; MoorDyn's: EA max(e, 0) + c de/dt) never
differ.

The same lumped system
----------------------
MoorDyn puts rho_L l0 on every interior node and rho_L l0 / 2 on each end
node, the end half segment on the free point it is attached to. The
network file is that lumped system written out: a point at each of
MoorDyn's interior nodes with its mass, at its initial position, the ring
with its own and three half segments, and a massless cable of EA and c
between each two neighbours (the layout makes each wire one chain, as
MoorDyn's line). MoorDyn's water is switched
off (rho 0, no drag or added mass, depth 1e4 m) and its initial-condition
solver skipped (Init_NoIC).

Reference, error, timing
------------------------
* Reference: the network FMU at rel_tol 1e-12, every 10 ms.
* Error: RMS(T - reference) / RMS(reference) of the tension at the ring of
  each line, over the run's samples.
* Ours: the network FMU through fmpy at rel_tol 1e-6 (the default) to
  1e-10.
* MoorDyn: RK2 (its default) and RK4 at their largest stable step (by
  bisection), the fastest each can go; their error at that step.
* The ratio: MoorDyn's wall time at its largest stable step (it cannot go
  cheaper, whatever accuracy is asked for) over the cheapest of our runs
  whose error is at most MoorDyn's there. Both in this one process, one
  after the other.
"""

from __future__ import annotations

import argparse
import contextlib
import ctypes
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
GENERATOR = REPO / "target" / "fmu" / "tether-network"

G = 9.80665
EA, RHO_L, DAMPING, DIAM = 4e6, 0.22, 8e3, 6e-3
RADIUS, HEIGHT, RING = 30.0, 100.0, 200.0
LENGTH = math.hypot(RADIUS, HEIGHT)
POSTS = [(RADIUS * math.cos(a), RADIUS * math.sin(a), HEIGHT)
         for a in (math.pi / 2, math.pi / 2 + 2 * math.pi / 3, math.pi / 2 + 4 * math.pi / 3)]
T_END, H = 10.0, 0.01


@contextlib.contextmanager
def silenced():
    """Send fds 1 and 2 to /dev/null: MoorDyn prints from C++."""
    libc = ctypes.CDLL(None)
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(fd) for fd in (1, 2)]
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        for fd in (1, 2):
            os.dup2(null, fd)
        yield
    finally:
        libc.fflush(None)
        for fd, sv in zip((1, 2), saved):
            os.dup2(sv, fd)
            os.close(sv)
        os.close(null)


def network_file(nodes, rel_tol: float) -> str:
    """The lumped system of MoorDyn's wires at the node positions `nodes`
    (per wire, its n + 1 nodes from the post to the ring)."""
    n_seg = len(nodes[0]) - 1
    l0 = LENGTH / n_seg
    text = (f"version = 1\n[environment]\ngravity = \"uniform\"\ng = {G!r}\n"
            f"[solver]\nrel_tol = {rel_tol!r}\n"
            f"[[material]]\nname = \"wire\"\nea = {EA!r}\ndamping = {DAMPING!r}\nlinear_density = 0.0\n"
            f"[[point]]\nname = \"ring\"\nmass = {RING + 3 * RHO_L * l0 / 2!r}\n"
            f"position = [{nodes[0][-1][0]!r}, {nodes[0][-1][1]!r}, {nodes[0][-1][2]!r}]\n")
    for i, wire in enumerate(nodes, 1):
        names = [f"post{i}"] + [f"w{i}n{k}" for k in range(1, n_seg)] + ["ring"]
        x, y, z = wire[0]
        text += f"[[point]]\nname = \"post{i}\"\nkind = \"fixed\"\nposition = [{x!r}, {y!r}, {z!r}]\n"
        for k in range(1, n_seg):
            x, y, z = wire[k]
            text += (f"[[point]]\nname = \"{names[k]}\"\nmass = {RHO_L * l0!r}\n"
                     f"position = [{x!r}, {y!r}, {z!r}]\n")
        for k in range(1, n_seg + 1):
            text += (f"[[line]]\nname = \"w{i}s{k}\"\nmaterial = \"wire\"\na = \"{names[k - 1]}\"\n"
                     f"b = \"{names[k]}\"\nlength = {l0!r}\nsegments = 1\n")
    return text


def ours(workdir: Path, nodes, rel_tol: float):
    """Ring tensions (3, n) and wall time (s) of the network FMU through fmpy."""
    import fmpy

    n_seg = len(nodes[0]) - 1
    file = workdir / f"star_{n_seg}_{rel_tol:g}.toml"
    file.write_text(network_file(nodes, rel_tol))
    name = f"Star{n_seg}"
    subprocess.run([str(GENERATOR), str(file), "--name", name, "--out", str(workdir)],
                   check=True, capture_output=True)
    fmu = workdir / f"{name}.fmu"
    unzipped = fmpy.extract(str(fmu))
    md = fmpy.read_model_description(str(fmu))
    outputs = [f"line.w{i}s{n_seg}.tension.B" for i in (1, 2, 3)]
    t0 = time.perf_counter()
    res = fmpy.simulate_fmu(unzipped, model_description=md, stop_time=T_END, output_interval=H, output=outputs)
    wall = time.perf_counter() - t0
    return np.array([res[o][1:] for o in outputs]), wall


def moordyn_file(path: Path, n_seg: int, dt: float, scheme: str):
    points = "\n".join(f"{i}   Fixed  {x!r}  {y!r}  {z!r}  0.0  0.0  0.0  0.0" for i, (x, y, z) in enumerate(POSTS, 1))
    lines = "\n".join(f"{i}   wire   {i}   4   {LENGTH!r}  {n_seg}  -" for i in (1, 2, 3))
    path.write_text(f"""--------------------- MoorDyn Input File ------------------------------------
tether network bench: a three-line star under uniform gravity
---------------------- LINE TYPES --------------------------------------------
TypeName  Diam     Mass/m     EA       BA/-zeta    EI   Cd   Ca   CdAx  CaAx
(name)    (m)      (kg/m)     (N)      (N-s/-)     (N-m^2) (-) (-) (-)  (-)
wire    {DIAM!r}  {RHO_L!r}  {EA!r}  {DAMPING!r}  0    0.0  0.0  0.0   0.0
---------------------- POINTS ------------------------------------------------
ID  Attachment  X    Y    Z          Mass      Volume  CdA  Ca
(#) (word/ID)   (m)  (m)  (m)        (kg)      (m^3)   (m^2) (-)
{points}
4   Free        0.0  0.0  0.0  {RING!r}  0.0     0.0  0.0
---------------------- LINES -------------------------------------------------
ID  LineType  AttachA  AttachB  UnstrLen   NumSegs  LineOutputs
(#) (name)    (ID)     (ID)     (m)        (-)      (-)
{lines}
---------------------- OPTIONS -----------------------------------------------
{dt!r}  dtM
{scheme}  tScheme
{G!r}  g
0.0  rho
10000.0  WtrDpth
0  writeLog
1  disableOutput
1  disableOutTime
---------------------- OUTPUTS -----------------------------------------------
---------------------- need this line -----------------------------------------
""")


def ring_tension(md, line, n_seg: int) -> float:
    """MoorDyn's tension law of the line's last segment (at the ring), N."""
    l0 = LENGTH / n_seg
    ra, rb = np.array(md.GetLineNodePos(line, n_seg - 1)), np.array(md.GetLineNodePos(line, n_seg))
    va, vb = np.array(md.GetLineNodeVel(line, n_seg - 1)), np.array(md.GetLineNodeVel(line, n_seg))
    d = rb - ra
    ln = float(np.linalg.norm(d))
    return EA * max(ln / l0 - 1.0, 0.0) + DAMPING * float(d @ (vb - va)) / ln / l0


def moordyn(workdir: Path, n_seg: int, dt: float, scheme: str, t_end: float = T_END):
    """Ring tensions (3, n), wall time (s) and whether it stayed sane."""
    import moordyn as md

    n_out = int(round(t_end / H))
    path = workdir / f"md_{n_seg}_{scheme}.txt"
    # dtM a hair above H/m: m steps per call, no sliver step.
    moordyn_file(path, n_seg, dt * (1 + 1e-10), scheme)
    out = np.full((3, n_out), np.nan)
    ok = True
    with silenced():
        t0 = time.perf_counter()
        system = md.Create(str(path))
        try:
            md.Init_NoIC(system, [], [])
            lines = [md.GetLine(system, i) for i in (1, 2, 3)]
            for k in range(n_out):
                md.Step(system, [], [], k * H, H)
                for j, line in enumerate(lines):
                    out[j, k] = ring_tension(md, line, n_seg)
            wall = time.perf_counter() - t0
        except RuntimeError:
            wall, ok = time.perf_counter() - t0, False
        finally:
            md.Close(system)
    static = (RING + 3 * RHO_L * LENGTH) * G
    ok = ok and bool(np.all(np.isfinite(out))) and float(np.max(np.abs(out))) < 10 * static
    return out, wall, ok


def max_stable_dt(workdir: Path, n_seg: int, scheme: str) -> float:
    """MoorDyn's largest stable step for 1 s of the run (bisection to 1%)."""
    lo, hi = None, None
    dt = H / 8
    for _ in range(40):
        if moordyn(workdir, n_seg, dt, scheme, t_end=1.0)[2]:
            lo = dt
            dt *= 1.5
        else:
            hi = dt
            dt /= 1.5
        if lo is not None and hi is not None:
            break
    while hi / lo > 1.01:
        mid = math.sqrt(lo * hi)
        if moordyn(workdir, n_seg, mid, scheme, t_end=1.0)[2]:
            lo = mid
        else:
            hi = mid
    # A step that divides H, at most the stable one.
    return H / math.ceil(H / lo)


def initial_nodes(workdir: Path, n_seg: int):
    """MoorDyn's initial node positions (m): per wire, post to ring."""
    import moordyn as md

    path = workdir / "md_initial.txt"
    moordyn_file(path, n_seg, 1e-4, "RK2")
    with silenced():
        system = md.Create(str(path))
        md.Init_NoIC(system, [], [])
        nodes = [[md.GetLineNodePos(md.GetLine(system, i), k) for k in range(n_seg + 1)] for i in (1, 2, 3)]
        md.Close(system)
    return nodes


def error(x, ref) -> float:
    return float(np.sqrt(np.mean((x - ref) ** 2)) / np.sqrt(np.mean(ref ** 2)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--segments", type=int, default=10)
    args = ap.parse_args()
    n = args.segments
    with tempfile.TemporaryDirectory(prefix="moordyn-network-") as d:
        work = Path(d)
        nodes = initial_nodes(work, n)
        ref, _ = ours(work, nodes, 1e-12)
        rows = {}
        for scheme in ("RK2", "RK4"):
            dt = max_stable_dt(work, n, scheme)
            out, wall, ok = moordyn(work, n, dt, scheme)
            assert ok, f"MoorDyn {scheme} at its stable step {dt} went wrong"
            rows[f"MoorDyn {scheme}"] = {"dt": dt, "wall": wall, "error": error(out, ref), "steps": T_END / dt}
        for tol in (1e-6, 1e-7, 1e-8, 1e-9, 1e-10):
            out, wall = ours(work, nodes, tol)
            rows[f"network FMU rel_tol {tol:g}"] = {"wall": wall, "error": error(out, ref)}
    print(f"three-line star, {n} segments per line, {T_END:g} s, tensions at the ring every {H:g} s")
    print(f"{'run':<28} {'step (s)':>10} {'wall (s)':>9} {'error':>9}")
    for name, r in rows.items():
        print(f"{name:<28} {r.get('dt', float('nan')):>10.3g} {r['wall']:>9.3f} {r['error']:>9.2e}")
    ratios = {}
    for scheme in ("RK2", "RK4"):
        r = rows[f"MoorDyn {scheme}"]
        fit = [(v["wall"], k) for k, v in rows.items() if k.startswith("network") and v["error"] <= r["error"]]
        if fit:
            wall, name = min(fit)
            ratios[scheme] = r["wall"] / wall
            print(f"MoorDyn {scheme} at its largest stable step / the cheapest network run at least as "
                  f"accurate ({name}): {ratios[scheme]:.1f}x")
        else:
            print(f"MoorDyn {scheme}: no network run is as accurate ({r['error']:.1e})")
    out = REPO / "target" / "results" / "moordyn_network.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"segments": n, "t_end": T_END, "rows": rows, "ratios": ratios}, indent=1))


if __name__ == "__main__":
    main()
