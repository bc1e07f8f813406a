"""A parameter sweep of Tether.fmu on Dask: deployment rate against tether
stiffness, reporting the peak tension and the final libration of each case.

Each case deploys the default system (B = 500 kg above A = 1e5 kg, 300 km
orbit) from 1 km at a constant reel rate for 1000 s, then lets it swing for
another 1000 s, in 10 s communication steps. The Coriolis force on the
paying-out tether swings it back from the vertical, the faster the rate the
more; the stiffness sets how hard the tether snaps when the reel stops.

The reel rate is set after initialization, at the first communication
step: B starts at rest while the reel pays out at once, so every case
starts with a slackening tether that snaps taut when B is pulled along
(setting reel.rate before initialization instead puts the payout into the
initial state, a quiet start). The peak tension is the largest
tension.peak, the largest segment tension over each communication step's
internal steps: a snap lasts far less than the 10 s between samples, and
tension.max at the communication points misses it (the case at 5 m/s and
EA 1e7 N read 0 N there: slack at every sample, between snaps; tension.peak
gives 1.4e4 N).

The cases run on a dask.distributed cluster: a LocalCluster by default, or an
existing one with --scheduler tcp://host:port. The FMU's bytes are sent to
every worker once; each worker unpacks them and keeps one FMU instance,
which it reuses for all its cases via fmi2Reset (as fmpy's efficient-loop
examples do) instead of loading the library again per case.

Writes target/results/sweep.csv and target/results/sweep.png (heat maps).

Usage:
    .venv/bin/python examples/sweep.py                        # 5 rates x 4 stiffnesses on a LocalCluster
    .venv/bin/python examples/sweep.py --rates 1 5 --ea 1e4 1e5 --workers 2
    .venv/bin/python examples/sweep.py --scheduler tcp://10.0.0.5:8786
    .venv/bin/python examples/sweep.py --serial               # the same cases in this process, no Dask
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import io
import math
import tempfile
import zipfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
FMU = REPO / "target" / "fmu" / "Tether.fmu"
OUT = REPO / "target" / "results"

DEPLOY = 1000.0  # s of payout at the case's rate
COAST = 1000.0  # s after the reel stops
STEP = 10.0  # s, communication step
OUTPUTS = ["tension.peak", "libration.pitch", "libration.roll", "length.unstretched"]


class TetherRunner:
    """One unpacked FMU and one instance of it, reused across cases."""

    def __init__(self, fmu_bytes: bytes):
        from fmpy import read_model_description
        from fmpy.fmi2 import FMU2Slave

        self.dir = tempfile.mkdtemp(prefix="tether-sweep-")
        with zipfile.ZipFile(io.BytesIO(fmu_bytes)) as zf:
            zf.extractall(self.dir)
        md = read_model_description(self.dir)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self.dir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName="sweep")
        self.fmu.instantiate()
        self.fresh = True
        self.cases_run = 0

    def run(self, rate: float, ea: float) -> dict:
        """One case: the peak tension (N) over the run, the largest
        tension.peak, and the pitch and roll (deg) and deployed length (m)
        at the end."""
        fmu = self.fmu
        if not self.fresh:
            fmu.reset()
        self.fresh = False
        fmu.setupExperiment(startTime=0.0)
        fmu.setReal([self.vr["tether.length"], self.vr["tether.EA"]], [1000.0, float(ea)])
        fmu.setInteger([self.vr["tether.segments"]], [2])
        fmu.setReal([self.vr["reel.segmentLength"]], [500.0])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        vrs = [self.vr[n] for n in OUTPUTS]
        peak = 0.0
        t = 0.0
        steps = int(round((DEPLOY + COAST) / STEP))
        for k in range(steps):
            fmu.setReal([self.vr["reel.rate"]], [float(rate) if t < DEPLOY - 1e-9 else 0.0])
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)  # raises unless fmi2OK
            t += STEP
            values = fmu.getReal(vrs)
            peak = max(peak, values[0])
        self.cases_run += 1
        return {"rate_m_s": rate, "EA_N": ea, "peak_tension_N": peak,
                "final_pitch_deg": math.degrees(values[1]), "final_roll_deg": math.degrees(values[2]),
                "final_length_m": values[3], "segments": fmu.getInteger([self.vr["segments"]])[0]}


def run_case(fmu_bytes: bytes, rate: float, ea: float) -> dict:
    """A Dask task: the case on this worker's runner, made on first use."""
    from distributed import get_worker

    worker = get_worker()
    key = hashlib.sha256(fmu_bytes).hexdigest()
    runners = worker.__dict__.setdefault("_tether_runners", {})
    if key not in runners:
        runners[key] = TetherRunner(fmu_bytes)
    result = runners[key].run(rate, ea)
    result["worker"] = worker.address
    return result


def sweep_dask(cases, fmu_bytes: bytes, scheduler: str | None = None, workers: int = 2, progress=True):
    """Run `cases` [(rate, EA)] on a cluster; results in case order."""
    from distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        blob = client.scatter(fmu_bytes, broadcast=True)
        futures = [client.submit(run_case, blob, rate, ea, pure=False) for rate, ea in cases]
        index = {f.key: i for i, f in enumerate(futures)}
        results = [None] * len(cases)
        bar = None
        if progress:
            from tqdm import tqdm
            bar = tqdm(total=len(cases), desc="cases", unit="case")
        for future in as_completed(futures):
            results[index[future.key]] = future.result()
            if bar:
                bar.update(1)
        if bar:
            bar.close()
        return results
    finally:
        client.close()
        if cluster:
            cluster.close()


def sweep_serial(cases, fmu_bytes: bytes):
    """The same cases in this process, one runner reused."""
    runner = TetherRunner(fmu_bytes)
    return [runner.run(rate, ea) for rate, ea in cases]


def write_outputs(results, out: Path, rates, eas):
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "sweep.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(results[0].keys()))
        w.writeheader()
        w.writerows(results)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    grid = {(r["rate_m_s"], r["EA_N"]): r for r in results}
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    for ax, key, label, cmap in [
        (axes[0], "peak_tension_N", "peak tension (tension.peak) [N]", "viridis"),
        (axes[1], "final_pitch_deg", "libration.pitch at the end [deg]", "coolwarm"),
    ]:
        z = np.array([[grid[(r, e)][key] for r in rates] for e in eas])
        im = ax.imshow(z, origin="lower", aspect="auto", cmap=cmap)
        ax.set_xticks(range(len(rates)), [f"{r:g}" for r in rates])
        ax.set_yticks(range(len(eas)), [f"{e:.0e}" for e in eas])
        ax.set(xlabel="reel rate [m/s]", ylabel="tether.EA [N]", title=label)
        for i in range(len(eas)):
            for j in range(len(rates)):
                ax.text(j, i, f"{z[i, j]:.3g}", ha="center", va="center", fontsize=8, color="w")
        fig.colorbar(im, ax=ax)
    fig.suptitle(f"Tether.fmu sweep: deployment from 1 km for {DEPLOY:g} s, then {COAST:g} s coasting")
    fig.savefig(out / "sweep.png", dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", type=Path, default=FMU)
    ap.add_argument("--rates", type=float, nargs="+", default=[1.0, 2.0, 5.0, 10.0, 20.0], help="reel rates [m/s]")
    ap.add_argument("--ea", type=float, nargs="+", default=[1e4, 1e5, 1e6, 1e7], help="tether.EA values [N]")
    ap.add_argument("--scheduler", help="address of an existing Dask scheduler (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    ap.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args()
    fmu_bytes = args.fmu.read_bytes()
    cases = [(r, e) for e in args.ea for r in args.rates]
    if args.serial:
        results = sweep_serial(cases, fmu_bytes)
    else:
        results = sweep_dask(cases, fmu_bytes, args.scheduler, args.workers)
    write_outputs(results, args.out, args.rates, args.ea)
    print(f"{'rate [m/s]':>10} {'EA [N]':>8} {'peak T [N]':>11} {'pitch [deg]':>11} {'L [m]':>9}")
    for r in results:
        print(f"{r['rate_m_s']:>10g} {r['EA_N']:>8.0e} {r['peak_tension_N']:>11.4g} {r['final_pitch_deg']:>11.3f} "
              f"{r['final_length_m']:>9.1f}")
    print(f"wrote {args.out / 'sweep.csv'} and {args.out / 'sweep.png'}")


if __name__ == "__main__":
    main()
