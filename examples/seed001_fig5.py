"""Seed 001 Fig. 5: |H_{1,2}(L, omega_bar)|, the tangential motion of the
free end body per unit lateral motion of the held end, for a slightly curved
tether: (a) at T / EA = 1e-3, (b) at T / EA = 1e-2, for R / L = 10 and 100,
with m / (rho L) = 5. A straight tether (R / L infinite) would give zero.

On each panel: the continuum of seed 001 eq. 19 and 22 with the
strain-consistent point-mass condition (lines; eq. 20c as printed, dotted),
and the FMU's exported linear model (markers): the system of
examples/curved_tether.py with A free but 4e5 times heavier than the rest,
driven by a thrust normal to the line at A. H is the ratio of two of its
frequency responses, B's tangential displacement over A's normal one, so
A's mass drops out except for its own tiny tangential recoil.

Writes target/results/seed001_fig5.csv and target/results/seed001_fig5.png.
Usage: .venv/bin/python examples/seed001_fig5.py [path/to/Tether.fmu]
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
A_MASS = 1e6  # kg: the held end, free but 4e5 times the rest
PANELS = (1e-3, 1e-2)  # epsilon = T / EA
RBARS = (10.0, 100.0)
WMAX = 12.0


def _unit(v):
    return v / np.linalg.norm(v)


def fmu_response(model, wbars, total_mass):
    """H = xi_B / eta_A of an exported model at the frequencies wbars
    (omega_bar), driven by A's thrust along the line's normal at A. The
    model's states are relative to the centre of mass, which the thrust
    moves too, as F / (-M omega^2) for the system's mass M = total_mass
    (kg): H is the ratio of the absolute displacements."""
    names = [str(x[0]) for x in model["states"].ravel()]
    outputs = [str(x[0]) for x in model["outputs"].ravel()]
    inputs = [str(x[0]) for x in model["inputs"].ravel()]
    a, b, c = model["A"], model["B"], model["C"]
    n = len(names) // 2
    axes = ("alongTrack", "normal", "radial")  # the ground frame's x, y, z
    last = max(int(s.split("[")[1].split("]")[0]) for s in names[:n])

    def node_rows(i):
        return [names.index(f"node[{i}].{ax}") for ax in axes]

    x0 = model["x0"].ravel()
    y0 = model["y0"].ravel()
    rel = [outputs.index(f"relative.{ax}") for ax in axes]
    xb = x0[node_rows(last)]
    xa = xb - y0[rel]
    # The arc's tangents at its ends: each end segment's direction turned on
    # by half the turn to the next (a segment's direction is the tangent at
    # its middle), not the end segments' own, which are half a segment's
    # turn, ds / 2R, off and would tilt xi by as much.
    nodes = [xa] + [x0[node_rows(i)] for i in range(1, last + 1)]
    t_a = _unit(1.5 * _unit(nodes[1] - nodes[0]) - 0.5 * _unit(nodes[2] - nodes[1]))
    t_b = _unit(1.5 * _unit(nodes[-1] - nodes[-2]) - 0.5 * _unit(nodes[-2] - nodes[-3]))
    up = np.array([0.0, 0.0, 1.0])
    n_a = _unit(up - t_a * (up @ t_a))
    cols = [inputs.index(f"endA.thrust.{ax}") for ax in axes]
    u = b[:, cols] @ n_a
    # B's displacement (states) and A's (B's minus relative.*), as rows on y.
    sel_b = np.zeros((3, 2 * n))
    for k, r in enumerate(node_rows(last)):
        sel_b[k, r] = 1.0
    sel_a = sel_b - c[rel, :]
    t = 0.5 * (y0[outputs.index("tension.A")] + y0[outputs.index("tension.B")])
    scale = np.sqrt(t / ct.DENSITY) / ct.LENGTH  # omega = omega_bar * scale
    h = []
    for wb in wbars:
        omega = wb * scale
        y = np.linalg.solve(1j * omega * np.eye(2 * n) - a, u)
        cm = n_a / (-total_mass * omega**2)
        h.append((t_b @ (sel_b @ y + cm)) / (n_a @ (sel_a @ y + cm)))
    return np.array(h), t


def total_mass(settings):
    """A, B and the line (kg)."""
    return settings["endA.mass"] + settings["endB.mass"] + ct.DENSITY * ct.LENGTH


def main():
    fmu = Path(sys.argv[1] if len(sys.argv) > 1 else REPO / "target" / "fmu" / "Tether.fmu")
    if not fmu.is_file():
        sys.exit(f"{fmu} not found: build it with ./fmu-build.sh")
    OUT.mkdir(parents=True, exist_ok=True)
    fine = np.linspace(0.02, WMAX, 1200)
    coarse = np.linspace(0.05, WMAX, 120)
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        fmu_dir = extract(str(fmu), unzipdir=str(Path(scratch) / "fmu"))
        for ax, eps, tag in zip(axes, PANELS, "ab"):
            for rbar, colour in zip(RBARS, ("tab:blue", "tab:orange")):
                settings = ct.fmu_settings(eps, rbar, free_a_mass=A_MASS)
                model = ct.linear_model(fmu_dir, settings, Path(scratch) / "model.mat")
                h, t = fmu_response(model, coarse, total_mass(settings))
                r_actual = t / (ct.DENSITY * ct.G * ct.LENGTH)
                e_actual = t / settings["tether.EA"]
                exact = np.array([ct.tangential_response(w, e_actual, r_actual) for w in coarse])
                printed = np.array([ct.tangential_response(w, eps, rbar, consistent=False) for w in fine])
                line = np.array([ct.tangential_response(w, e_actual, r_actual) for w in fine])
                ax.semilogy(fine, np.abs(line), "-", color=colour, lw=1, label=f"R/L = {rbar:g}, eq. 19 consistent")
                ax.semilogy(fine, np.abs(printed), ":", color=colour, lw=1, label=f"R/L = {rbar:g}, eq. 20c as printed")
                ax.semilogy(coarse, np.abs(h), "o", mfc="none", ms=3, color=colour, label=f"R/L = {rbar:g}, FMU")
                rows.extend((eps, rbar, w, abs(x), abs(y)) for w, x, y in zip(coarse, h, exact))
            ax.set_title(f"({tag}) T / EA = {eps:g}, m / (rho L) = {ct.MASS_RATIO:g}")
            ax.set_xlabel("omega L sqrt(rho / T)")
            ax.set_ylim(1e-4, 1e2)
            ax.grid(True, which="both", alpha=0.3)
        axes[0].set_ylabel("|xi(L) / eta(0)|")
        axes[0].legend(fontsize=7, loc="lower right")
    fig.suptitle("Seed 001 Fig. 5: tangential response at the far end to lateral motion of the near end")
    fig.tight_layout()
    fig.savefig(OUT / "seed001_fig5.png", dpi=120)
    np.savetxt(OUT / "seed001_fig5.csv", np.array(rows), delimiter=",", comments="",
               header="epsilon,R_over_L,omega_bar,fmu_abs_H,continuum_abs_H")
    data = np.array(rows)
    # Away from the resonances (where both are large and a 0.2 % frequency
    # shift moves the peak): the median agreement.
    rel = np.abs(data[:, 3] / data[:, 4] - 1)
    print(f"|H| FMU against the consistent continuum: median relative difference {np.median(rel):.2e}")
    print(OUT / "seed001_fig5.png")


if __name__ == "__main__":
    main()
