"""The misuse suite of test_misuse.py on ReelController.fmu: the same
generated cases (every function in every wrong state, NULLs, bad value
references, causality, NaN/Inf/boundary values of every parameter and
input, steps, experiments, instantiation, logging, FMU state bytes, life
cycle), from the controller's model description and the ranges of its
section of docs/variables.md, with the variables of
misuse_host.ROLES["ReelController"]. Tether's parameter relations do not
apply."""

from __future__ import annotations

import collections
import tempfile
import zipfile
from pathlib import Path

import pytest

import helpers
import misuse_host
from test_misuse import library_or, run_cases, worker_env

CONTROLLER = helpers.REPO / "target" / "fmu" / "ReelController.fmu"
MD = helpers.REPO / "crates" / "reel-controller" / "modelDescription" / "modelDescription.xml"
VARIABLES_MD = helpers.REPO / "docs" / "variables.md"
CASE_NAMES = list(misuse_host.Cases(misuse_host.Model(MD, VARIABLES_MD)).cases)


@pytest.fixture(scope="module")
def outcomes():
    assert CONTROLLER.is_file(), f"{CONTROLLER} missing: build it with ./fmu-build.sh"
    with tempfile.TemporaryDirectory(prefix="controller-misuse-") as d:
        with zipfile.ZipFile(CONTROLLER) as zf:
            zf.extractall(d)
        so = library_or("MISUSE_CONTROLLER_SO", Path(d, "binaries", "linux64", "ReelController.so"))
        yield run_cases(CASE_NAMES, so, Path(d, "modelDescription.xml"), VARIABLES_MD, worker_env())


def test_no_crash_no_hang_and_enough_cases(outcomes, record):
    counts = collections.Counter(r["outcome"] for r in outcomes.values())
    record("ReelController misuse cases", f"{len(CASE_NAMES)}: {dict(counts)}")
    assert len(CASE_NAMES) >= 200
    assert set(outcomes) == set(CASE_NAMES)
    assert counts["crash"] == 0 and counts["hang"] == 0, counts


@pytest.mark.parametrize("case", CASE_NAMES)
def test_misuse(outcomes, case):
    r = outcomes.get(case)
    assert r is not None, f"{case} did not run"
    assert r["outcome"] == "ok", f"{case}: {r['outcome']}\n{r['detail']}"
