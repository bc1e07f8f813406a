"""Animate the tether's shape in the CM orbital frame, from a run of Tether.fmu.

The FMU reports the shape as 11 points (0, 10%, ..., 100% of the unstretched
arc length from A) in the orbital frame of the centre of mass, relative to
the tether's end at A: `shape.radial[k]`, `shape.alongTrack[k]` and
`shape.normal[k]`. This script runs a scenario with fmpy, then writes

- target/results/tether_shape.gif: the tether in the orbital plane (radial up,
  along-track across) and seen along the track (radial up, normal across),
  one frame per sample, with libration and bow visible;
- target/results/tether_shape.png: a still of snapshots through the run,
  each drawn with its lateral deviation from the chord magnified, so that
  the sag of lateral waves or of drag is visible next to the libration.

Usage:
    .venv/bin/python examples/animate.py                 # a librating tether: init.pitch 0.3 rad, two orbits
    .venv/bin/python examples/animate.py --current 0.75  # an electrodynamic current bows it
    .venv/bin/python examples/animate.py --fmu path/to/Tether.fmu --stop 5431 --dt 20
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
OUT = REPO / "target" / "results"
AXES = ("radial", "alongTrack", "normal")
POINTS = 11
SHAPE = [f"shape.{a}[{k}]" for a in AXES for k in range(1, POINTS + 1)]


def run(fmu: Path, stop: float, dt: float, start_values: dict) -> tuple[np.ndarray, np.ndarray]:
    """Times (s) and shape points [sample, point, axis] (m)."""
    result = simulate_fmu(str(fmu), stop_time=stop, output_interval=dt, output=SHAPE + ["libration.pitch"],
                          start_values=start_values)
    pts = np.stack([np.stack([result[f"shape.{a}[{k}]"] for a in AXES], axis=1)
                    for k in range(1, POINTS + 1)], axis=1)
    return result["time"], pts


def magnified(points: np.ndarray, factor: float) -> np.ndarray:
    """The points with their deviation from the chord A-B scaled by `factor`."""
    chord = points[-1]
    unit = chord / max(np.linalg.norm(chord), 1e-12)
    along = points @ unit
    return along[:, None] * unit + factor * (points - along[:, None] * unit)


def lateral_magnification(pts: np.ndarray) -> float:
    """A factor that makes the largest deviation from the chord 10% of the length."""
    largest = 0.0
    for frame in pts:
        chord = frame[-1]
        unit = chord / max(np.linalg.norm(chord), 1e-12)
        off = frame - (frame @ unit)[:, None] * unit
        largest = max(largest, float(np.max(np.linalg.norm(off, axis=1))))
    length = float(np.max(np.linalg.norm(pts[:, -1], axis=1)))
    return 1.0 if largest <= 0.0 else max(1.0, 0.1 * length / largest)


def animate(t: np.ndarray, pts: np.ndarray, title: str, path: Path) -> None:
    km = pts / 1e3
    span = float(np.max(np.abs(km))) * 1.1
    normal_span = max(float(np.max(np.abs(km[:, :, 2]))) * 1.5, 1e-3 * span)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 5), gridspec_kw={"width_ratios": [3, 2]})
    (line1,) = ax1.plot([], [], "o-", color="tab:blue", ms=3)
    (line2,) = ax2.plot([], [], "o-", color="tab:green", ms=3)
    ax1.set(xlim=(-span, span), ylim=(-span, span), aspect="equal", xlabel="along-track [km]",
            ylabel="radial [km]", title="orbital plane")
    ax2.set(xlim=(-normal_span, normal_span), ylim=(-span, span), xlabel="orbit normal [km]",
            ylabel="radial [km]", title="seen along the track (normal axis stretched)")
    for ax in (ax1, ax2):
        ax.axhline(0.0, color="0.8", lw=0.5)
        ax.axvline(0.0, color="0.8", lw=0.5)
    label = fig.suptitle("")

    def draw(i):
        line1.set_data(km[i, :, 1], km[i, :, 0])
        line2.set_data(km[i, :, 2], km[i, :, 0])
        label.set_text(f"{title}: t = {t[i]:.0f} s")
        return line1, line2, label

    anim = FuncAnimation(fig, draw, frames=len(t), blit=False)
    anim.save(path, writer=PillowWriter(fps=20))
    plt.close(fig)


def snapshots(t: np.ndarray, pts: np.ndarray, title: str, path: Path, count: int = 9) -> None:
    factor = lateral_magnification(pts)
    fig, ax = plt.subplots(figsize=(7, 6))
    picks = np.linspace(0, len(t) - 1, count).astype(int)
    colours = plt.cm.viridis(np.linspace(0, 1, count))
    for c, i in zip(colours, picks):
        m = magnified(pts[i], factor) / 1e3
        ax.plot(m[:, 1], m[:, 0], "o-", color=c, ms=3, label=f"t = {t[i]:.0f} s")
    ax.set(aspect="equal", xlabel="along-track [km]", ylabel="radial [km]",
           title=f"{title}\nsnapshots in the CM orbital frame; deviation from the chord x{factor:.0f}")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", type=Path, default=REPO / "target" / "fmu" / "Tether.fmu")
    ap.add_argument("--stop", type=float, default=2 * 5431.0, help="simulated time [s] (default: two orbits)")
    ap.add_argument("--dt", type=float, default=60.0, help="sample interval [s], one GIF frame each")
    ap.add_argument("--pitch", type=float, default=0.3, help="initial libration angle init.pitch [rad]")
    ap.add_argument("--current", type=float, default=0.0, help="tether.current [A] (bows the tether)")
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args()
    start = {"init.pitch": args.pitch, "tether.segments": 40}
    if args.current:
        start["tether.current"] = args.current
    t, pts = run(args.fmu, args.stop, args.dt, start)
    title = f"Tether.fmu, init.pitch {args.pitch:g} rad" + (f", current {args.current:g} A" if args.current else "")
    args.out.mkdir(parents=True, exist_ok=True)
    gif, png = args.out / "tether_shape.gif", args.out / "tether_shape.png"
    animate(t, pts, title, gif)
    snapshots(t, pts, title, png)
    pitch = np.degrees(np.arctan2(pts[:, -1, 1], pts[:, -1, 0]))
    print(f"{len(t)} frames, pitch of B seen from A {pitch.min():.1f} to {pitch.max():.1f} deg")
    print(f"wrote {gif}\nwrote {png}")


if __name__ == "__main__":
    main()
