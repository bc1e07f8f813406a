"""FMI 2.0 C-ABI behaviour: wrong-state calls, NULL arguments, unknown value
references, GUID mismatch, reset, FMU-state round trips, and threads."""

import json
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import helpers
from helpers import ERROR, Slave

# fmi2StatusKind
LAST_SUCCESSFUL_TIME = 2
TERMINATED = 3

RUN = {"init.pitch": 0.05, "tether.segments": 10}


def _outputs():
    return helpers.output_names()


def _mentions(logs, *words):
    text = "\n".join(m for (_, _, m) in logs).lower()
    return any(w.lower() in text for w in words)


# --------------------------------------------------------------------------
# Wrong-state calls
# --------------------------------------------------------------------------


def test_do_step_before_initialization_is_an_error():
    with Slave(logging_on=True) as s:
        with pytest.raises(FMICallException) as e:
            s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.0)
        assert e.value.status == ERROR
        assert _mentions(s.logs, "fmi2DoStep", "DoStep"), s.log_text()


def test_exit_initialization_without_enter_is_an_error():
    with Slave(logging_on=True) as s:
        s.fmu.setupExperiment(startTime=0.0)
        with pytest.raises(FMICallException) as e:
            s.fmu.exitInitializationMode()
        assert e.value.status == ERROR
        assert _mentions(s.logs, "fmi2ExitInitializationMode", "ExitInitializationMode"), s.log_text()


def test_fixed_parameter_after_initialization_is_an_error():
    with Slave(logging_on=True) as s:
        s.initialize(RUN)
        with pytest.raises(FMICallException) as e:
            s.set({"tether.EA": 2e5})
        assert e.value.status == ERROR
        assert _mentions(s.logs, "tether.EA", "fmi2SetReal"), s.log_text()


def test_input_and_tunable_parameter_settable_at_communication_points():
    with Slave(logging_on=False) as s:
        s.initialize(RUN)
        s.run(0.0, 20.0, 10.0, ["tension.A"])
        s.set({"reel.rate": 0.5, "solver.relTol": 1e-7})  # must not raise
        s.run(20.0, 40.0, 10.0, ["tension.A"])
        assert s.get(["reel.rate"]) == [0.5]


def test_invalid_parameter_value_is_reported_at_initialization():
    with Slave(logging_on=True) as s:
        s.fmu.setupExperiment(startTime=0.0)
        with pytest.raises(FMICallException) as e:
            # rejected by fmi2SetReal or, at the latest, at initialization
            s.set({"tether.EA": -5.0})
            s.fmu.enterInitializationMode()
            s.fmu.exitInitializationMode()
        assert e.value.status == ERROR
        # the message names the variable and the value (issue: "names the
        # variable, the value and the allowed range")
        assert _mentions(s.logs, "tether.EA"), s.log_text()
        assert _mentions(s.logs, "-5"), s.log_text()


def test_guid_mismatch_gives_null_instance():
    with pytest.raises(Exception, match="Failed to instantiate") as e:
        Slave(logging_on=True, guid="{00000000-0000-0000-0000-000000000000}")
    logs = getattr(e.value, "logs", [])
    assert _mentions(logs, "guid"), logs


def test_status_queries():
    with Slave() as s:
        s.initialize(RUN)
        s.run(0.0, 100.0, 10.0, ["tension.A"])
        assert s.fmu.getRealStatus(LAST_SUCCESSFUL_TIME) == 100.0
        assert s.fmu.getBooleanStatus(TERMINATED) is False


# --------------------------------------------------------------------------
# NULL arguments and unknown value references (in a subprocess: a crash is
# a failed test, not a dead pytest)
# --------------------------------------------------------------------------

STATUS_CASES = [
    "getReal_null_vr",
    "getReal_null_values",
    "getReal_null_component",
    "setReal_null_values",
    "getInteger_null_values",
    "getBoolean_null_values",
    "getReal_unknown_vr",
    "getInteger_unknown_vr",
    "setReal_unknown_vr",
    "doStep_null_component",
    "setupExperiment_null_component",
    "getFMUstate_null_pointer",
    "serializedFMUstateSize_null_size",
    "deSerializeFMUstate_null_bytes",
    "getRealStatus_null_value",
    "setDebugLogging_unknown_category",
]
NULL_INSTANCE_CASES = [
    "instantiate_null_callbacks",
    "instantiate_null_guid",
    "instantiate_null_name",
    "instantiate_wrong_guid",
    "instantiate_model_exchange",
]


@pytest.fixture(scope="module")
def probe(unzipped):
    p = subprocess.run(
        [sys.executable, str(Path(helpers.__file__)), str(helpers.shared_library()), str(unzipped)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    results, last_begin = {}, None
    for line in p.stdout.splitlines():
        try:
            rec = json.loads(line)
        except ValueError:
            continue
        if "begin" in rec:
            last_begin = rec["begin"]
        elif "case" in rec:
            results[rec["case"]] = rec
    return {"returncode": p.returncode, "results": results, "last": last_begin, "stderr": p.stderr[-3000:]}


def test_probe_process_did_not_crash(probe):
    assert probe["returncode"] == 0, (
        f"the NULL-argument probe died (exit {probe['returncode']}) in case {probe['last']!r}\n{probe['stderr']}"
    )


@pytest.mark.parametrize("case", STATUS_CASES)
def test_bad_argument_returns_error(probe, case):
    rec = probe["results"].get(case)
    assert rec is not None, f"case {case} did not run (probe stopped in {probe['last']!r}): {probe['stderr']}"
    assert rec["status"] == ERROR, rec
    if "null_component" not in case:
        # a clear error: something was logged (loggingOn = true)
        assert rec["logs"], f"{case}: no log message"


@pytest.mark.parametrize("case", NULL_INSTANCE_CASES)
def test_bad_instantiate_returns_null(probe, case):
    rec = probe["results"].get(case)
    assert rec is not None, f"case {case} did not run (probe stopped in {probe['last']!r}): {probe['stderr']}"
    assert rec["pointer"] == 0, rec
    if case in ("instantiate_wrong_guid",):
        assert any("guid" in m.lower() for m in rec["logs"]), rec


# --------------------------------------------------------------------------
# Reset
# --------------------------------------------------------------------------


def test_reset_restores_every_start_value():
    vars_ = helpers.variables()
    with_start = [n for n, v in vars_.items() if v.start is not None]
    everything = list(vars_)
    changed = {
        "tether.EA": 2e5,
        "tether.length": 15e3,
        "endB.mass": 800.0,
        "init.pitch": 0.1,
        "tether.segments": 8,
        "solver.relTol": 1e-7,
        "init.equilibriumStretch": False,
        "reel.rate": 0.5,
    }
    with Slave() as s:
        s.initialize(changed)
        s.run(0.0, 100.0, 10.0, ["tension.A"])
        s.fmu.reset()
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        after_reset = dict(zip(with_start, s.get(with_start)))
        s.fmu.exitInitializationMode()
        after_reset_all = s.get(everything)
    mismatches = {
        n: (after_reset[n], helpers.start_value(vars_[n]))
        for n in with_start
        if after_reset[n] != helpers.start_value(vars_[n])
    }
    # exact: the start values are restored, not recomputed
    assert not mismatches, mismatches
    with Slave() as f:
        f.fmu.setupExperiment(startTime=0.0)
        f.fmu.enterInitializationMode()
        f.fmu.exitInitializationMode()
        fresh_all = f.get(everything)
    diff = {n: (a, b) for n, a, b in zip(everything, after_reset_all, fresh_all) if a != b}
    assert not diff, f"after reset + initialization, differs from a fresh instance: {diff}"


# --------------------------------------------------------------------------
# FMU state: bit-exact round trips, corrupted bytes
# --------------------------------------------------------------------------


def test_state_round_trip_bit_exact():
    outs = _outputs()
    with Slave() as s:
        s.initialize(RUN)
        s.run(0.0, 100.0, 10.0, outs)
        state = s.fmu.getFMUstate()
        a = s.run(100.0, 300.0, 10.0, outs)
        s.fmu.setFMUstate(state)
        assert s.fmu.getRealStatus(LAST_SUCCESSFUL_TIME) == 100.0
        b = s.run(100.0, 300.0, 10.0, outs)
        assert a.tobytes() == b.tobytes(), "set/get FMU state: continuation differs"

        blob = s.fmu.serializeFMUstate(state)
        s.fmu.freeFMUstate(state)
        restored = s.fmu.deSerializeFMUstate(blob)
        s.fmu.setFMUstate(restored)
        c = s.run(100.0, 300.0, 10.0, outs)
        s.fmu.freeFMUstate(restored)
        assert a.tobytes() == c.tobytes(), "serialize/deserialize (same instance): continuation differs"

    # ...and in a fresh instance of the same parameters
    with Slave() as f:
        f.initialize(RUN)
        restored = f.fmu.deSerializeFMUstate(blob)
        f.fmu.setFMUstate(restored)
        d = f.run(100.0, 300.0, 10.0, outs)
        f.fmu.freeFMUstate(restored)
    assert a.tobytes() == d.tobytes(), "serialize/deserialize (new instance): continuation differs"


@pytest.fixture(scope="module")
def serialized():
    with Slave() as s:
        s.initialize(RUN)
        s.run(0.0, 20.0, 10.0, ["tension.A"])
        st = s.fmu.getFMUstate()
        blob = s.fmu.serializeFMUstate(st)
        s.fmu.freeFMUstate(st)
    return blob


def _corruptions(blob):
    md = helpers.model_description()
    out = {
        "truncated_by_1": blob[:-1],
        "truncated_to_half": blob[: len(blob) // 2],
        "truncated_to_8": blob[:8],
    }
    for i in range(4):  # the leading magic number
        b = bytearray(blob)
        b[i] ^= 0x01
        out[f"bitflip_byte_{i}"] = bytes(b)
    for label, i in (("middle", len(blob) // 2), ("last", len(blob) - 1)):  # the data / its end
        b = bytearray(blob)
        b[i] ^= 0x10
        out[f"bitflip_{label}"] = bytes(b)
    pos = blob.find(md.guid.encode())
    if pos >= 0:  # the GUID carried in the header
        b = bytearray(blob)
        b[pos + len(md.guid) // 2] ^= 0x04
        out["bitflip_guid"] = bytes(b)
    return out


@pytest.mark.parametrize(
    "kind",
    ["truncated_by_1", "truncated_to_half", "truncated_to_8"]
    + [f"bitflip_byte_{i}" for i in range(4)]
    + ["bitflip_middle", "bitflip_last", "bitflip_guid"],
)
def test_corrupted_serialized_state_is_an_error(serialized, kind):
    bad = _corruptions(serialized).get(kind)
    if bad is None:
        pytest.fail("the GUID does not appear in the serialized state (issue: bytes carry the GUID)")
    with Slave(logging_on=True) as s:
        s.initialize(RUN)
        with pytest.raises(FMICallException) as e:
            st = s.fmu.deSerializeFMUstate(bad)
            s.fmu.setFMUstate(st)
        assert e.value.status == ERROR
        assert s.logs, "no log message for corrupted state bytes"


# --------------------------------------------------------------------------
# Threads
# --------------------------------------------------------------------------


def test_eight_instances_in_eight_threads_match_sequential():
    """Eight instances with different configurations (point and rigid ends,
    rate and tension reels, both integrators) run at once in eight threads
    (ctypes releases the GIL in every FMI call, so they really overlap) and
    give bit-identical results to the same runs one after another:
    instances share nothing mutable."""
    outs = _outputs()
    params = [
        {**RUN, "init.pitch": 0.05},
        {**RUN, "init.pitch": -0.08, "endB.mass": 700.0},
        {**RUN, "solver.method": 2, "init.roll": 0.03},
        {**RUN, "endB.rigid": True, "endB.attachment.x": -0.75, "endB.initialRate.z": 0.01},
        {**RUN, "reel.mode": 2, "reel.tensionCommand": 35.0},
        {**RUN, "reel.rate": 2.0},
        {**RUN, "endA.rigid": True, "endA.attachment.x": 10.0, "tether.kappa": 0.5},
        {**RUN, "tether.segments": 40, "atmosphere.model": 2, "endB.dragArea": 1.0},
    ]
    n = len(params)

    def job(slave, sv, out, i):
        try:
            slave.initialize(sv)
            out[i] = slave.run(0.0, 300.0, 10.0, outs)
        except BaseException as exc:  # reported in the main thread
            out[i] = exc

    sequential = [None] * n
    for i, sv in enumerate(params):
        with Slave(instance_name=f"seq{i}") as s:
            job(s, sv, sequential, i)
    # FMU2Slave construction changes the working directory while loading the
    # library, so the instances are created here and run in the threads.
    slaves = [Slave(instance_name=f"thr{i}") for i in range(n)]
    threaded = [None] * n
    try:
        threads = [threading.Thread(target=job, args=(slaves[i], params[i], threaded, i)) for i in range(n)]
        for th in threads:
            th.start()
        for th in threads:
            th.join(timeout=300)
    finally:
        for s in slaves:
            s.free()
    for i in range(n):
        assert not isinstance(sequential[i], BaseException), sequential[i]
        assert not isinstance(threaded[i], BaseException), threaded[i]
        assert sequential[i].tobytes() == threaded[i].tobytes(), f"instance {i}: threaded run differs"
    assert len({r.tobytes() for r in sequential}) == n  # the runs are all different
