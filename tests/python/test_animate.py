"""examples/animate.py (issue 6, item 4): a short run becomes a GIF of the
tether's shape and a PNG of snapshots, and the shape it draws is the FMU's:
the last point is B relative to A (relative.*), the first is A itself."""

import importlib.util
from pathlib import Path

import numpy as np
from PIL import Image

import helpers

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "animate.py"


def test_a_short_run_becomes_a_gif_and_a_snapshot_png(tmp_path):
    spec = importlib.util.spec_from_file_location("animate_example", EXAMPLE)
    animate = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(animate)
    t, pts = animate.run(helpers.require_fmu(), 600.0, 60.0, {"init.pitch": 0.3, "tether.segments": 20})
    assert pts.shape == (len(t), 11, 3)
    assert np.all(pts[:, 0, :] == 0.0)
    relative = helpers.simulate({"init.pitch": 0.3, "tether.segments": 20}, 600.0, 60.0,
                                ["relative.radial", "relative.alongTrack", "relative.normal"])
    expected = np.stack([relative[n] for n in ("relative.radial", "relative.alongTrack", "relative.normal")], axis=1)
    assert np.allclose(pts[:, -1, :], expected, rtol=1e-12, atol=1e-9)
    gif, png = tmp_path / "shape.gif", tmp_path / "shape.png"
    animate.animate(t, pts, "test", gif)
    animate.snapshots(t, pts, "test", png)
    with Image.open(gif) as im:
        assert im.n_frames == len(t)
    with Image.open(png) as im:
        assert im.size[0] > 500 and im.size[1] > 500
