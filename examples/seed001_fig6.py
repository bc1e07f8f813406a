"""Seed 001 Fig. 6: the first in-plane natural frequencies of a slightly
curved tether, omega_bar = omega L sqrt(rho / T), against
lambda^2 = (L / R)^2 EA / T, for R / L = 10 and 100, with one end held and a
point mass of five times the tether's mass at the other.

Three sets on each panel (the system and the two boundary conditions are
explained in examples/curved_tether.py):
- the FMU's own modes (its exported linear model, 40 segments), markers;
- the continuum of seed 001 eq. 19 with the strain-consistent point-mass
  condition, solid lines;
- the same with eq. 20c as printed, dashed: the pendular mode climbs and
  meets the first lateral mode near lambda^2 = 20 to 30 (the seed: 32),
  where the pair turns complex and leaves the plot.

The FMU follows the consistent continuum: the pendular mode stays at its
straight-line value (a rigid swing of the arc does not stretch it) and the
curvature couples the lateral modes with the longitudinal bounce instead
(seed 001 Fig. 6b).

Writes target/results/seed001_fig6.csv and target/results/seed001_fig6.png.
Usage: .venv/bin/python examples/seed001_fig6.py [path/to/Tether.fmu] [--quick]
(--quick: the continuum on 12 instead of 50 values of lambda^2 per panel)
"""

import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import extract  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import curved_tether as ct  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
OUT = REPO / "target" / "results"
PANELS = {10.0: (0.3, 100.0), 100.0: (0.01, 100.0)}  # R / L: lambda^2 range
WMAX = 12.0


def fmu_points(fmu_dir, rbar, lambdas, scratch):
    """(lambda^2, epsilon, R / L, T, omega_bar below WMAX) of the FMU's
    trimmed line at each nominal lambda^2, with epsilon, R / L and lambda^2
    those of its mean tension T."""
    rows = []
    for l2 in lambdas:
        eps = 1.0 / (rbar**2 * l2)
        ea = ct.tension(rbar) / eps
        model = ct.linear_model(fmu_dir, ct.fmu_settings(eps, rbar), Path(scratch) / "model.mat")
        w, t = ct.in_plane_frequencies(model)
        r_actual = t / (ct.DENSITY * ct.G * ct.LENGTH)
        rows.append((ea / t / r_actual**2, t / ea, r_actual, t, w[w < WMAX]))
    return rows


def main():
    args = [a for a in sys.argv[1:] if a != "--quick"]
    curve_points = 12 if "--quick" in sys.argv[1:] else 50
    fmu = Path(args[0] if args else REPO / "target" / "fmu" / "Tether.fmu")
    if not fmu.is_file():
        sys.exit(f"{fmu} not found: build it with ./fmu-build.sh")
    OUT.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    table = []
    with tempfile.TemporaryDirectory() as scratch:
        fmu_dir = extract(str(fmu), unzipdir=str(Path(scratch) / "fmu"))
        for ax, (rbar, (lo, hi)) in zip(axes, PANELS.items()):
            fine = np.geomspace(lo, hi, curve_points)
            for consistent, style, label in ((True, "-", "eq. 19, consistent end"), (False, "--", "eq. 19-20c as printed")):
                xs, ys = [], []
                for l2 in fine:
                    for w in ct.natural_frequencies(1.0 / (rbar**2 * l2), rbar, consistent=consistent, wmax=WMAX):
                        xs.append(l2)
                        ys.append(w)
                ax.semilogx(xs, ys, "k" + ("." if consistent else "x"), ms=2 if consistent else 3,
                            alpha=0.6 if consistent else 0.35, label=label)
            coarse = np.geomspace(lo, hi, 9)
            for i, (l2, eps, r_actual, t, w) in enumerate(fmu_points(fmu_dir, rbar, coarse, scratch)):
                ax.semilogx([l2] * len(w), w, "o", mfc="none", color="tab:red", ms=6,
                            label="FMU (40 segments)" if i == 0 else None)
                exact = ct.natural_frequencies(eps, r_actual, wmax=WMAX)
                table.append((rbar, l2, t, t / eps, w, exact))
            ax.set_title(f"R / L = {rbar:g}, m / (rho L) = {ct.MASS_RATIO:g}")
            ax.set_xlabel("lambda^2 = (L / R)^2 EA / T")
            ax.set_ylim(0, WMAX)
            ax.grid(True, which="both", alpha=0.3)
        axes[0].set_ylabel("omega L sqrt(rho / T)")
        axes[0].legend(loc="upper left", fontsize=8)
    fig.suptitle("Seed 001 Fig. 6: in-plane natural frequencies of a slightly curved tether")
    fig.tight_layout()
    fig.savefig(OUT / "seed001_fig6.png", dpi=120)
    with open(OUT / "seed001_fig6.csv", "w") as f:
        f.write("R_over_L,lambda2,tension,EA,fmu_omega_bar,continuum_omega_bar\n")
        for rbar, l2, t, ea, w, exact in table:
            f.write(f"{rbar:g},{l2:.6g},{t:.6g},{ea:.6g},{' '.join(f'{x:.5f}' for x in w)},"
                    f"{' '.join(f'{x:.5f}' for x in exact)}\n")
    worst = 0.0
    print(f"{'R/L':>5} {'lambda^2':>9}  lowest three in-plane omega_bar: FMU / consistent continuum")
    for rbar, l2, t, ea, w, exact in table:
        k = min(3, len(w), len(exact))
        rel = np.abs(w[:k] / exact[:k] - 1)
        worst = max(worst, rel.max())
        print(f"{rbar:5g} {l2:9.3g}  " + "  ".join(f"{a:.4f}/{b:.4f}" for a, b in zip(w[:k], exact[:k])))
    print(f"largest relative difference: {worst:.2e}")
    print(OUT / "seed001_fig6.png")


if __name__ == "__main__":
    main()
