"""Bode plot and root locus of the length loop of a tension-controlled reel,
from the linear model that Tether.fmu exports.

The reel brakes the tether with reel.tensionCommand (reel.mode = 2). At the
equilibrium tension the tether is at rest, but the loop is open-loop
unstable: paid-out tether lets the gravity gradient pull B away (a real
eigenvalue near +1.5e-3 1/s). The Rupp law of docs/physics.md section 8 closes
it with dT_cmd = K_L dL + K_V dL' (ReelController.fmu's gains K_L = K_V =
1). The script

1. reads the equilibrium tension at A from the FMU,
2. exports the linear model there with target/fmu/tether-linear,
3. builds it in python-control, takes the transfer functions from
   reel.tensionCommand to length.unstretched and libration.pitch,
4. plots the Bode diagram of the loop k (1 + tau s) G_L(s) (tau = K_V / K_L
   = 1 s) and its root locus over the gain k, marking k = 1, and prints the
   closed-loop eigenvalues at k = 1.

Writes target/results/libration_control.png.
Usage: .venv/bin/python examples/libration_control.py [path/to/Tether.fmu]
"""

import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import control  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import scipy.io  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
OUT = REPO / "target" / "results"
TOOL = REPO / "target" / "fmu" / "tether-linear"
SETTINGS = {"planet.J2": 0.0, "reel.mode": 2}


def linear_model(fmu):
    """The exported model at the equilibrium tension, and its names."""
    r = simulate_fmu(str(fmu), stop_time=1.0, output=["tension.A"], start_values=SETTINGS)
    tension = float(r["tension.A"][0])
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "reel.mat"
        args = [str(TOOL), "--out", str(path), f"reel.tensionCommand={tension!r}"]
        args += [f"{k}={v}" for k, v in SETTINGS.items()]
        subprocess.run(args, check=True, capture_output=True)
        m = scipy.io.loadmat(str(path))
    names = {k: [str(x[0]) for x in m[k].ravel()] for k in ("inputs", "outputs")}
    return m, names, tension


def loop(fmu):
    m, names, tension = linear_model(fmu)
    plant = control.ss(m["A"], m["B"], m["C"], m["D"])
    u = names["inputs"].index("reel.tensionCommand")
    g_length = plant[names["outputs"].index("length.unstretched"), u]
    g_pitch = plant[names["outputs"].index("libration.pitch"), u]
    tau = 1.0
    # dT = k (1 + tau s) dL closes 1 - k (1 + tau s) G_L = 0: in the
    # negative-feedback convention of python-control, the loop is
    # -(1 + tau s) G_L.
    shape = control.tf([tau, 1.0], [1.0])
    open_loop = -shape * g_length
    return m, tension, g_length, g_pitch, open_loop, np.linalg.eigvals(closed_matrix(m, 1.0, tau))


def main():
    fmu = Path(sys.argv[1]) if len(sys.argv) > 1 else REPO / "target" / "fmu" / "Tether.fmu"
    if not fmu.is_file() or not TOOL.is_file():
        sys.exit(f"{fmu} or {TOOL} not found: build them with ./fmu-build.sh")
    m, tension, g_length, g_pitch, open_loop, closed = loop(fmu)
    open_poles = m["eigenvalues"].ravel()
    print(f"equilibrium tension at A: {tension:.4f} N")
    print("open loop, slowest eigenvalues [1/s]:", np.round(sorted(open_poles, key=abs)[:6], 7))
    print("closed loop (K_L = K_V = 1), slowest [1/s]:", np.round(sorted(closed, key=abs)[:6], 7))
    print("closed loop stable:", bool(np.all(closed.real < 1e-9)))
    OUT.mkdir(parents=True, exist_ok=True)
    w = np.logspace(-5, -1, 600)
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    for sys_, label in ((g_length, "length / tensionCommand [m/N]"), (g_pitch, "pitch / tensionCommand [rad/N]")):
        resp = sys_(1j * w)
        axes[0, 0].loglog(w, np.abs(resp).ravel(), label=label)
        axes[1, 0].semilogx(w, np.degrees(np.unwrap(np.angle(resp).ravel())), label=label)
    resp = open_loop(1j * w)
    axes[0, 0].loglog(w, np.abs(resp).ravel(), "--", label="loop (1 + s) G_L")
    axes[1, 0].semilogx(w, np.degrees(np.unwrap(np.angle(resp).ravel())), "--", label="loop (1 + s) G_L")
    axes[0, 0].set_ylabel("magnitude")
    axes[1, 0].set_ylabel("phase [deg]")
    axes[1, 0].set_xlabel("frequency [rad/s]")
    axes[0, 0].legend(fontsize=8)
    axes[0, 0].set_title("Bode, from reel.tensionCommand")
    gains = np.concatenate([np.linspace(0, 1, 200), np.linspace(1, 20, 200)])
    ax = axes[0, 1]
    for k in gains[::4]:
        a_cl = closed_matrix(m, k)
        ev = np.linalg.eigvals(a_cl)
        ev = ev[np.abs(ev) < 2e-2]
        ax.plot(ev.real, ev.imag, ".", color=plt.cm.viridis(min(k / 20, 1)), ms=2)
    ev = closed[np.abs(closed) < 2e-2]
    ax.plot(ev.real, ev.imag, "rx", ms=8, label="K_L = K_V = 1")
    op = open_poles[np.abs(open_poles) < 2e-2]
    ax.plot(op.real, op.imag, "ko", mfc="none", label="open loop")
    ax.axvline(0, color="k", lw=0.5)
    ax.set_xlabel("Re [1/s]")
    ax.set_ylabel("Im [1/s]")
    ax.set_title("Root locus over k (dT = k (dL + 1 s dL')), |lambda| < 0.02")
    ax.legend(fontsize=8)
    axes[1, 1].axis("off")
    axes[1, 1].text(0.0, 0.9, f"equilibrium tension at A: {tension:.3f} N\n"
                    f"open-loop divergence: {max(open_poles.real):.3e} 1/s\n"
                    f"closed loop at k = 1: max Re = {max(closed.real):.3e} 1/s", va="top")
    fig.tight_layout()
    fig.savefig(OUT / "libration_control.png", dpi=110)
    print(OUT / "libration_control.png")


def closed_matrix(m, k, tau=1.0):
    """A of the loop dT_cmd = k (dL + tau dL') closed around the exported model."""
    ins = [str(x[0]) for x in m["inputs"].ravel()]
    outs = [str(x[0]) for x in m["outputs"].ravel()]
    u = ins.index("reel.tensionCommand")
    row = m["C"][[outs.index("length.unstretched")], :] + tau * m["C"][[outs.index("reel.speed")], :]
    return m["A"] + k * m["B"][:, [u]] @ row


if __name__ == "__main__":
    main()
