"""Plot a network run of tether-network-run (examples/networks/run.sh).

Usage: plot.py CSV_DIR NAME

Reads CSV_DIR/NAME.csv and CSV_DIR/NAME_start.csv and writes, in CSV_DIR:
  NAME_start.png       the lines and points at t = 0, in the frame;
  NAME_elongation.png  each segment's elongation over time (each line's
                       largest when there are more than 40 segments);
  NAME_trajectory.png  the centre of mass: its inertial path in orbit (km),
                       its x-z path in the ground frame under uniform gravity.
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

AXES = "xyz"
# At most this many segment curves in the elongation plot.
MAX_SEGMENTS = 40
# At most this many point names written on the start plot.
MAX_LABELS = 12


def read(path):
    """A CSV with a header as a structured array (names kept as written)."""
    table = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8", deletechars="")
    return np.atleast_1d(table)


def in_orbit(run):
    """Central gravity: the runner writes the frame CM twice otherwise."""
    return any(not np.array_equal(run[f"cm.{c}"], run[f"cm_inertial.{c}"]) for c in AXES)


def items(run):
    """Names of the points and bodies (the NAME.x columns but the CM's)."""
    names = [n[:-2] for n in run.dtype.names if n.endswith(".x")]
    return [n for n in names if n not in ("cm", "cm_inertial")]


def plane(xyz, orbit):
    """The axes (indices) to draw, (horizontal, vertical): "up" (x in orbit,
    z on the ground) against the other axis of larger spread, or the two of
    largest spread when the network is flat in "up"."""
    up = 0 if orbit else 2
    spread = np.ptp(xyz, axis=0)
    others = sorted((a for a in range(3) if a != up), key=lambda a: -spread[a])
    if spread[up] > 1e-3 * spread.max() or spread.max() == 0:
        return others[0], up
    return others[0], others[1]


def plot_start(start, run, name, out):
    xyz = np.column_stack([start[c] for c in AXES])
    h, v = plane(xyz, in_orbit(run))
    fig, ax = plt.subplots(figsize=(7, 6))
    for line in dict.fromkeys(start["line"]):
        nodes = xyz[start["line"] == line]
        ax.plot(nodes[:, h], nodes[:, v], ".-", lw=1, ms=3)
    names = items(run)
    for n in names:
        p = [run[f"{n}.{c}"][0] for c in AXES]
        ax.plot(p[h], p[v], "ko", ms=5)
        if len(names) <= MAX_LABELS:
            ax.annotate(n, (p[h], p[v]), textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.set_xlabel(f"{AXES[h]} (m)")
    ax.set_ylabel(f"{AXES[v]} (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(f"{name}: lines (nodes) and points at t = 0, frame")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / f"{name}_start.png", dpi=120)
    plt.close(fig)


def plot_elongation(run, name, out):
    columns = [n for n in run.dtype.names if ".elongation[" in n]
    lines = list(dict.fromkeys(n.split(".elongation[")[0] for n in columns))
    colours = plt.cm.viridis(np.linspace(0, 0.9, len(lines)))
    fig, ax = plt.subplots(figsize=(9, 5))
    for line, colour in zip(lines, colours):
        own = [n for n in columns if n.startswith(f"{line}.elongation[")]
        if len(columns) > MAX_SEGMENTS:
            ax.plot(run["t"], np.max([run[n] for n in own], axis=0), color=colour, lw=1, label=line)
            continue
        for k, n in enumerate(own):
            ax.plot(run["t"], run[n], color=colour, lw=0.8, label=line if k == 0 else None)
    what = "largest segment elongation per line" if len(columns) > MAX_SEGMENTS else "segment elongations"
    ax.set_title(f"{name}: {what}")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("elongation (m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=max(1, len(lines) // 10), loc="best")
    fig.tight_layout()
    fig.savefig(out / f"{name}_elongation.png", dpi=120)
    plt.close(fig)


def mark_ends(ax, x, y, t_end):
    ax.plot(x[0], y[0], "go", label="t = 0")
    ax.plot(x[-1], y[-1], "rs", label=f"t = {t_end:.0f} s")


def plot_trajectory(run, name, out):
    orbit = in_orbit(run)
    fig, axes = plt.subplots(1, 2 if orbit else 1, figsize=(12 if orbit else 7, 6), squeeze=False)
    if orbit:
        r = np.column_stack([run[f"cm_inertial.{c}"] for c in AXES]) / 1e3
        # The orbit's plane: the two main directions of the path.
        basis = np.linalg.svd(r, full_matrices=False)[2][:2]
        views = [(axes[0, 0], r[:, 0], r[:, 1], "inertial x (km)", "inertial y (km)", "inertial x-y")]
        u, v = (r @ basis.T).T
        views.append((axes[0, 1], u, v, "in-plane (km)", "in-plane (km)", "in its orbit plane"))
        for ax, x, y, xlabel, ylabel, title in views:
            ax.plot(x, y, lw=1)
            mark_ends(ax, x, y, run["t"][-1])
            ax.plot(0, 0, "k+", ms=12, label="planet centre")
            ax.set(xlabel=xlabel, ylabel=ylabel, title=f"{name}: centre of mass, {title}")
    else:
        ax, x, z = axes[0, 0], run["cm.x"], run["cm.z"]
        ax.plot(x, z, lw=1)
        mark_ends(ax, x, z, run["t"][-1])
        ax.set(xlabel="x (m)", ylabel="z (m, up)", title=f"{name}: centre of mass, ground frame x-z")
    for ax in axes.flat:
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / f"{name}_trajectory.png", dpi=120)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    out, name = Path(sys.argv[1]), sys.argv[2]
    run = read(out / f"{name}.csv")
    start = read(out / f"{name}_start.csv")
    plot_start(start, run, name, out)
    plot_elongation(run, name, out)
    plot_trajectory(run, name, out)
    for kind in ("start", "elongation", "trajectory"):
        print(out / f"{name}_{kind}.png")


if __name__ == "__main__":
    main()
