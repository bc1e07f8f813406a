"""Draws assets/model.png, the FMU icon (FMI 2.0: model.png at the FMU's root):
a small body below, a subsatellite above, the tether between them, and a
piece of the orbit. Run once; the PNG is checked in and packed as it is.

    .venv/bin/python assets/make_icon.py
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

fig = plt.figure(figsize=(1.28, 1.28), dpi=100)
ax = fig.add_axes([0, 0, 1, 1])
ax.set_xlim(-1, 1)
ax.set_ylim(-1, 1)
ax.axis("off")
ax.add_patch(plt.Circle((0, -2.6), 2.0, color="#2b6cb0"))  # the planet's limb
th = np.linspace(np.radians(60), np.radians(120), 50)
ax.plot(2.45 * np.cos(th), 2.45 * np.sin(th) - 2.6, color="#a0aec0", lw=1, ls="--")  # orbit
s = np.linspace(0, 1, 30)
ax.plot(0.12 * np.sin(np.pi * s) * 0.4 + 0.15 * s - 0.05, -0.25 + 1.05 * s, color="#2d3748", lw=1.6)  # tether
ax.add_patch(plt.Rectangle((-0.22, -0.38), 0.34, 0.2, color="#e2e8f0", ec="#2d3748", lw=1))  # orbiter
ax.add_patch(plt.Circle((0.1, 0.84), 0.09, color="#ed8936", ec="#2d3748", lw=1))  # subsatellite
fig.savefig(Path(__file__).with_name("model.png"), dpi=100, facecolor="white",
            metadata={"Software": None})
