"""The misuse suite of the FMI 3.0 binaries (issue 15): the cases of
misuse_host3.py, generated from each FMU's FMI 3.0 model description and
its section of docs/variables.md (every co-simulation function in every
state, NULL and bogus instances for all 75 exported functions, NULL
arguments, wrong nValues, bad value references, causality and
variability, NaN/Inf/boundary values of every parameter, structural
parameter and input, bad steps, instantiation, FMU-state bytes, the
refused functions of absent features), run in worker processes by
test_misuse.run_cases: a crash or a hang is a failed case, never a dead
pytest. Every case that ends in fmi3Error also checks that the instance is
Terminated and recovers by fmi3Reset."""

from __future__ import annotations

import collections
import tempfile
import zipfile
from pathlib import Path

import pytest

import helpers
import misuse_host3
from test_misuse import library_or, run_cases, worker_env

VARIABLES_MD = helpers.REPO / "docs" / "variables.md"
# name: (FMU, checked-in model description, the variable that overrides its
# library: test_misuse.library_or)
FMUS = {
    "Tether": (helpers.REPO / "target" / "fmu" / "Tether-fmi3.fmu",
               helpers.REPO / "modelDescription" / "modelDescription-fmi3.xml", "MISUSE_FMI3_TETHER_SO"),
    "ReelController": (helpers.REPO / "target" / "fmu" / "ReelController-fmi3.fmu",
                       helpers.REPO / "crates" / "reel-controller" / "modelDescription" / "modelDescription-fmi3.xml",
                       "MISUSE_FMI3_CONTROLLER_SO"),
}
CASES = {name: list(misuse_host3.Cases(misuse_host3.Model(md, VARIABLES_MD)).cases)
         for name, (_, md, _) in FMUS.items()}
PARAMS = [(name, case) for name, cases in CASES.items() for case in cases]


@pytest.fixture(scope="module")
def outcomes():
    results = {}
    with tempfile.TemporaryDirectory(prefix="misuse-fmi3-") as d:
        for name, (fmu, _, variable) in FMUS.items():
            assert fmu.is_file(), f"{fmu} missing: build it with ./fmu-build.sh"
            with zipfile.ZipFile(fmu) as zf:
                zf.extractall(Path(d, name))
            so = library_or(variable, Path(d, name, "binaries", "x86_64-linux", f"{name}.so"))
            results[name] = run_cases(CASES[name], so, Path(d, name, "modelDescription.xml"), VARIABLES_MD,
                                      worker_env(), worker=Path(misuse_host3.__file__))
    return results


def test_no_crash_no_hang_and_enough_cases(outcomes, record):
    for name, results in outcomes.items():
        counts = collections.Counter(r["outcome"] for r in results.values())
        by_cat = collections.Counter(c.split("/", 1)[0] for c in CASES[name])
        record(f"{name}-fmi3 misuse cases", f"{len(CASES[name])}: {dict(counts)}; " +
               ", ".join(f"{c} {n}" for c, n in sorted(by_cat.items())))
        assert len(CASES[name]) >= 300
        assert set(results) == set(CASES[name])
        assert counts["crash"] == 0 and counts["hang"] == 0, counts


@pytest.mark.parametrize("fmu,case", PARAMS, ids=[f"{n}:{c}" for n, c in PARAMS])
def test_misuse(outcomes, fmu, case):
    r = outcomes[fmu].get(case)
    assert r is not None, f"{case} did not run"
    assert r["outcome"] == "ok", f"{case}: {r['outcome']}\n{r['detail']}"
