"""pytest configuration for the tests that drive the packaged Tether.fmu.

The FMU is built by ./fmu-build.sh (tests/run-all.sh runs it first). If it is
missing, every test that needs it fails with a clear message: nothing is skipped.
"""

import importlib.util
import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

import helpers  # noqa: E402

_MEASUREMENTS: list[tuple[str, str]] = []


@pytest.fixture(scope="session")
def fmu_path() -> Path:
    """Path of target/fmu/Tether.fmu; fails (does not skip) when it is missing."""
    return helpers.require_fmu()


@pytest.fixture(scope="session")
def unzipped(fmu_path) -> Path:
    """The FMU extracted once per session."""
    return helpers.unzipdir()


@pytest.fixture(scope="session")
def md(unzipped):
    """fmpy's ModelDescription of the packaged FMU."""
    return helpers.model_description()


@pytest.fixture
def record(request):
    """record(label, value): keep a measured number for the summary printed at
    the end of the run and written to target/results/pytest_measurements.json."""

    def _record(label, value):
        _MEASUREMENTS.append((f"{request.node.name}: {label}", str(value)))

    return _record


# The longest test files (pytest --durations, in seconds on 2 cores:
# memcheck 99, reference 90, soak 54, cosim 54, seed001_curvature 40,
# controller 30, reel_tension 26, misuse 24) are collected first, so that the
# two xdist workers (--dist loadfile) start them first and finish together,
# instead of one worker running memcheck alone at the end. The other files
# keep their order.
SLOW_FILES_FIRST = (
    "test_memcheck.py",
    "test_reference.py",
    "test_soak.py",
    "test_cosim.py",
    "test_seed001_curvature.py",
    "test_controller.py",
    "test_reel_tension.py",
    "test_misuse.py",
)


def pytest_collection_modifyitems(session, config, items):
    rank = {name: i for i, name in enumerate(SLOW_FILES_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))


def pytest_sessionfinish(session, exitstatus):
    """Under pytest-xdist a worker hands its measured values to the
    controller, which prints and writes them (pytest_testnodedown)."""
    workeroutput = getattr(session.config, "workeroutput", None)
    if workeroutput is not None:
        workeroutput["measurements"] = json.dumps(_MEASUREMENTS)


if importlib.util.find_spec("xdist") is not None:

    def pytest_testnodedown(node, error):
        """The controller collects a finished worker's measured values."""
        output = getattr(node, "workeroutput", {}).get("measurements")
        if output:
            _MEASUREMENTS.extend(tuple(m) for m in json.loads(output))


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    if not _MEASUREMENTS:
        return
    terminalreporter.write_sep("-", "measured values")
    for label, value in _MEASUREMENTS:
        terminalreporter.write_line(f"{label} = {value}")
    try:
        helpers.RESULTS.mkdir(parents=True, exist_ok=True)
        (helpers.RESULTS / "pytest_measurements.json").write_text(
            json.dumps(dict(_MEASUREMENTS), indent=1) + "\n"
        )
    except OSError:
        pass
