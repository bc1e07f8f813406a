"""Seed 001's curved tether (Fig. 5 and 6) through the FMU's exported linear
model, against the continuum of seed 001 eq. 19 and 22 solved independently
in examples/curved_tether.py (numpy: a 4 x 4 matrix exponential and a root
search). The FMU's system realises the continuum's assumptions: uniform
tension, a dead uniform lateral load (the line's weight, the line
horizontal), A held, a point mass of five times the line's at B.

Tolerances: the lumped line's k-th string frequency is low by
(omega_bar / 2N)^2 / 6, 0.1% for omega_bar = 6.3 at N = 40; eq. 19 drops
terms of relative order epsilon = T / EA (here at most 3e-3) and the
tension varies along the sagged line by (L / 2R)^2 / 2 = 0.1% at R / L = 10.
So 0.5% on the three lowest in-plane frequencies.
"""

import subprocess
import sys

import numpy as np
import pytest

import helpers

sys.path.insert(0, str(helpers.REPO / "examples"))
import curved_tether as ct  # noqa: E402
import seed001_fig5 as fig5  # noqa: E402


@pytest.mark.parametrize("rbar,lambda2", [(10.0, 10.0), (10.0, 100.0), (100.0, 0.03), (100.0, 10.0)])
def test_in_plane_frequencies_match_the_continuum(tmp_path, record, rbar, lambda2):
    """Fig. 6: the FMU's three lowest in-plane modes of the curved line
    against eq. 19 with the strain-consistent point-mass condition, within
    0.5%. Eq. 20c as printed puts the pendular mode elsewhere once lambda^2
    is of order 10 (1.11 against 0.433 at R / L = 10, lambda^2 = 10; at
    lambda^2 = 100 it has coalesced with the first lateral mode and is
    gone): the FMU tells the two conditions apart."""
    eps = 1.0 / (rbar**2 * lambda2)
    model = ct.linear_model(helpers.require_fmu(), ct.fmu_settings(eps, rbar), tmp_path / "m.mat")
    w, t = ct.in_plane_frequencies(model)
    r_actual = t / (ct.DENSITY * ct.G * ct.LENGTH)
    exact = ct.natural_frequencies(t / (ct.tension(rbar) / eps), r_actual, wmax=10.0)
    rel = np.abs(w[:3] / exact[:3] - 1)
    record(f"R/L={rbar:g}, lambda^2={lambda2:g}: FMU / continuum omega_bar",
           ", ".join(f"{a:.4f}/{b:.4f}" for a, b in zip(w[:3], exact[:3])))
    assert rel.max() < 5e-3, (w[:3], exact[:3])
    printed = ct.natural_frequencies(eps, rbar, consistent=False, wmax=10.0)
    if lambda2 >= 10.0 and rbar == 10.0:
        assert abs(printed[0] / w[0] - 1) > 0.5, (printed, w)


def test_tangential_response_matches_the_continuum(tmp_path, record):
    """Fig. 5: |xi(L) / eta(0)| of the FMU's model (A free but 4e5 times
    heavier than the rest, thrust normal to the line at A) against eq. 22
    with the consistent end, at R / L = 10, T / EA = 1e-3, below the
    antiresonance near omega_bar = 6.3, at frequencies more than 10% from a
    resonance and where |H| > 0.01 (not at a zero of the response): within
    3%. Near a resonance omega_p the response moves by about
    2 d omega_p^2 / |omega^2 - omega_p^2| for a pole shifted by d (the
    lumped line's 0.2% at omega_bar = 3.14): 2% at 10% from it, plus the
    0.5% of the frequency test."""
    eps, rbar = 1e-3, 10.0
    settings = ct.fmu_settings(eps, rbar, free_a_mass=fig5.A_MASS)
    model = ct.linear_model(helpers.require_fmu(), settings, tmp_path / "m.mat")
    _, t = ct.in_plane_frequencies(model)
    r_actual = t / (ct.DENSITY * ct.G * ct.LENGTH)
    e_actual = t / settings["tether.EA"]
    poles = ct.natural_frequencies(e_actual, r_actual, wmax=12.0)
    grid = np.linspace(0.1, 5.5, 60)
    exact = np.array([ct.tangential_response(g, e_actual, r_actual) for g in grid])
    keep = np.array([np.min(np.abs(g / poles - 1)) > 0.1 for g in grid]) & (np.abs(exact) > 0.01)
    h, _ = fig5.fmu_response(model, grid[keep], fig5.total_mass(settings))
    rel = np.abs(np.abs(h) / np.abs(exact[keep]) - 1)
    record("Fig. 5 |H| at R/L=10, eps=1e-3: worst relative difference", f"{rel.max():.2e} ({keep.sum()} frequencies)")
    assert keep.sum() > 30 and rel.max() < 0.03, (grid[keep][np.argmax(rel)], rel.max())
    # The eq. 20c boundary condition as printed gives a different response
    # (its pendular resonance is at 1.11, not 0.43): this test tells them apart.
    printed = np.array([ct.tangential_response(g, eps, rbar, consistent=False) for g in grid[keep]])
    assert np.max(np.abs(np.abs(printed) / np.abs(exact[keep]) - 1)) > 0.3


def test_the_figure_examples_run():
    """examples/seed001_fig5.py and seed001_fig6.py (--quick: fewer points
    on its continuum curves) write their plots."""
    for script, args in (("seed001_fig5.py", []), ("seed001_fig6.py", ["--quick"])):
        res = subprocess.run([sys.executable, str(helpers.REPO / "examples" / script), *args],
                             capture_output=True, text=True, timeout=900)
        assert res.returncode == 0, res.stderr[-2000:]
        assert (helpers.REPO / "target" / "results" / script.replace(".py", ".png")).is_file()
