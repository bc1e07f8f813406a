"""FMI 2.0 co-simulation behaviour of the packaged Tether.fmu, driven through
its C ABI with ctypes (the GIL is released during every FMI call).

What an importer (fmpy, OSP libcosim, Ecos, Simulink, Dymola) relies on:
the state machine, which variables are settable when, initialization-mode
outputs, fmi2SetupExperiment (tolerance precedence, stop time without
effect), fmi2Reset, FMU states (also across instances), fmi2DoStep from
milliseconds to hours, fmi2Discard, logging, threads, and that no input
aborts the process (those probes run in a subprocess).
"""

from __future__ import annotations

import ctypes
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import threading
import zipfile
from ctypes import CFUNCTYPE, POINTER, Structure, byref, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
# TETHER_FMU: drive another build of the FMU (e.g. to show a test fails on it).
FMU = Path(os.environ.get("TETHER_FMU", REPO / "target" / "fmu" / "Tether.fmu"))

OK, WARNING, DISCARD, ERROR, FATAL = range(5)
LAST_SUCCESSFUL_TIME, TERMINATED = 2, 3

# --------------------------------------------------------------------------
# A minimal ctypes host
# --------------------------------------------------------------------------

LOGGER = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p)


class Callbacks(Structure):
    _fields_ = [
        ("logger", LOGGER),
        ("allocateMemory", c_void_p),
        ("freeMemory", c_void_p),
        ("stepFinished", c_void_p),
        ("componentEnvironment", c_void_p),
    ]


_LOGS: dict[int, list] = {}


def _log(env, _name, status, category, message):
    _LOGS.setdefault(env or 0, []).append(
        (status, (category or b"").decode(), (message or b"").decode("utf-8", "replace"))
    )


_LOGGER = LOGGER(_log)  # kept alive for the whole process


class Library:
    """The extracted FMU: binary, model description, value references."""

    def __init__(self, fmu: Path):
        if not fmu.is_file():
            raise AssertionError(f"{fmu} does not exist: build it with ./fmu-build.sh")
        self.dir = Path(tempfile.mkdtemp(prefix="tether-fmi-"))
        with zipfile.ZipFile(fmu) as zf:
            zf.extractall(self.dir)
        xml = (self.dir / "modelDescription.xml").read_text()
        self.guid = re.search(r'guid="([^"]+)"', xml).group(1).encode()
        self.vars = {}
        for m in re.finditer(
            r'<ScalarVariable name="([^"]+)" valueReference="(\d+)"([^>]*)>\s*<(\w+)', xml
        ):
            attrs = m.group(3)
            caus = re.search(r'causality="(\w+)"', attrs)
            var = re.search(r'variability="(\w+)"', attrs)
            self.vars[m.group(1)] = {
                "vr": int(m.group(2)),
                "causality": caus.group(1) if caus else "local",
                "variability": var.group(1) if var else "continuous",
                "type": m.group(4),
            }
        self.real_outputs = [
            n for n, v in self.vars.items() if v["causality"] == "output" and v["type"] == "Real"
        ]
        self.so = str(self.dir / "binaries" / "linux64" / "Tether.so")
        lib = ctypes.CDLL(self.so)

        def fn(name, res, *args):
            f = getattr(lib, name)
            f.restype = res
            f.argtypes = list(args)
            return f

        C = c_void_p
        self.instantiate = fn("fmi2Instantiate", C, c_char_p, c_int, c_char_p, c_char_p, POINTER(Callbacks), c_int, c_int)
        self.free = fn("fmi2FreeInstance", None, C)
        self.setup = fn("fmi2SetupExperiment", c_int, C, c_int, c_double, c_double, c_int, c_double)
        self.enter = fn("fmi2EnterInitializationMode", c_int, C)
        self.exit = fn("fmi2ExitInitializationMode", c_int, C)
        self.terminate = fn("fmi2Terminate", c_int, C)
        self.reset = fn("fmi2Reset", c_int, C)
        self.get_real = fn("fmi2GetReal", c_int, C, POINTER(c_uint), c_size_t, POINTER(c_double))
        self.set_real = fn("fmi2SetReal", c_int, C, POINTER(c_uint), c_size_t, POINTER(c_double))
        self.get_integer = fn("fmi2GetInteger", c_int, C, POINTER(c_uint), c_size_t, POINTER(c_int))
        self.set_integer = fn("fmi2SetInteger", c_int, C, POINTER(c_uint), c_size_t, POINTER(c_int))
        self.set_string = fn("fmi2SetString", c_int, C, POINTER(c_uint), c_size_t, POINTER(c_char_p))
        self.set_boolean = fn("fmi2SetBoolean", c_int, C, POINTER(c_uint), c_size_t, POINTER(c_int))
        self.do_step = fn("fmi2DoStep", c_int, C, c_double, c_double, c_int)
        self.get_state = fn("fmi2GetFMUstate", c_int, C, POINTER(c_void_p))
        self.set_state = fn("fmi2SetFMUstate", c_int, C, c_void_p)
        self.free_state = fn("fmi2FreeFMUstate", c_int, C, POINTER(c_void_p))
        self.state_size = fn("fmi2SerializedFMUstateSize", c_int, C, c_void_p, POINTER(c_size_t))
        self.serialize = fn("fmi2SerializeFMUstate", c_int, C, c_void_p, c_char_p, c_size_t)
        self.deserialize = fn("fmi2DeSerializeFMUstate", c_int, C, c_char_p, c_size_t, POINTER(c_void_p))
        self.set_debug = fn("fmi2SetDebugLogging", c_int, C, c_int, c_size_t, POINTER(c_char_p))
        self.real_status = fn("fmi2GetRealStatus", c_int, C, c_int, POINTER(c_double))
        self.bool_status = fn("fmi2GetBooleanStatus", c_int, C, c_int, POINTER(c_int))


_LIB: list[Library] = []
_ENV = iter(range(1000, 10**9))


def lib() -> Library:
    if not _LIB:
        _LIB.append(Library(FMU))
    return _LIB[0]


class Instance:
    """One FMU instance with its own log list (keyed by componentEnvironment)."""

    def __init__(self, logging_on=False, null_logger=False):
        L = self.L = lib()
        self.env = next(_ENV)
        _LOGS[self.env] = []
        self.cb = Callbacks()
        self.cb.logger = LOGGER() if null_logger else _LOGGER
        self.cb.componentEnvironment = self.env
        uri = (L.dir / "resources").as_uri().encode()
        self.c = L.instantiate(b"tether", 1, L.guid, uri, byref(self.cb), 0, int(logging_on))
        assert self.c, f"fmi2Instantiate returned NULL: {self.logs}"
        self.t = 0.0

    @property
    def logs(self):
        return _LOGS[self.env]

    def messages(self, status=None):
        return [m for s, _, m in self.logs if status is None or s == status]

    def vr(self, name):
        return self.L.vars[name]["vr"]

    # values
    def set(self, name, value):
        v = self.L.vars[name]
        vr = (c_uint * 1)(v["vr"])
        if v["type"] == "Real":
            return self.L.set_real(self.c, vr, 1, (c_double * 1)(value))
        if v["type"] == "Boolean":
            return self.L.set_boolean(self.c, vr, 1, (c_int * 1)(int(value)))
        if v["type"] == "String":
            return self.L.set_string(self.c, vr, 1, (c_char_p * 1)(value.encode()))
        return self.L.set_integer(self.c, vr, 1, (c_int * 1)(int(value)))

    def get_reals(self, names):
        vr = (c_uint * len(names))(*[self.vr(n) for n in names])
        out = (c_double * len(names))()
        status = self.L.get_real(self.c, vr, len(names), out)
        return status, list(out)

    def reals(self, names=None):
        names = names or self.L.real_outputs
        status, values = self.get_reals(names)
        assert status == OK, self.messages()
        return values

    def get_integer(self, name):
        out = (c_int * 1)()
        assert self.L.get_integer(self.c, (c_uint * 1)(self.vr(name)), 1, out) == OK
        return out[0]

    # life cycle
    def setup(self, tolerance=None, start=0.0, stop=None):
        s = self.L.setup(self.c, tolerance is not None, tolerance or 0.0, start,
                         stop is not None, stop if stop is not None else 0.0)
        self.t = start
        return s

    def initialize(self, values=None, tolerance=None, start=0.0, stop=None):
        assert self.setup(tolerance, start, stop) == OK, self.messages()
        for k, v in (values or {}).items():
            assert self.set(k, v) == OK, (k, self.messages())
        assert self.L.enter(self.c) == OK, self.messages()
        assert self.L.exit(self.c) == OK, self.messages()

    def step(self, h):
        s = self.L.do_step(self.c, self.t, h, 1)
        if s == OK:
            self.t += h
        return s

    def run(self, h, n, read=True, names=None):
        """n steps of h; the outputs after each step (or only after the last)."""
        rows = []
        t0 = self.t
        for i in range(n):
            s = self.L.do_step(self.c, t0 + i * h, h, 1)
            assert s == OK, (s, self.messages()[-3:])
            if read:
                rows.append(self.reals(names))
        self.t = t0 + n * h
        return rows if read else [self.reals(names)]

    # FMU state
    def get_state(self):
        st = c_void_p()
        assert self.L.get_state(self.c, byref(st)) == OK, self.messages()
        return st

    def set_state(self, st):
        return self.L.set_state(self.c, st)

    def serialize(self, st):
        n = c_size_t()
        assert self.L.state_size(self.c, st, byref(n)) == OK
        buf = ctypes.create_string_buffer(n.value)
        assert self.L.serialize(self.c, st, buf, n.value) == OK
        return buf.raw

    def deserialize(self, blob):
        st = c_void_p()
        assert self.L.deserialize(self.c, blob, len(blob), byref(st)) == OK, self.messages()
        return st

    def real_status(self, kind):
        x = c_double()
        return self.L.real_status(self.c, kind, byref(x)), x.value

    def bool_status(self, kind):
        x = c_int()
        return self.L.bool_status(self.c, kind, byref(x)), x.value

    def set_debug(self, on, categories):
        arr = (c_char_p * max(1, len(categories)))(*[c.encode() for c in categories])
        return self.L.set_debug(self.c, int(on), len(categories), arr if categories else None)

    def free(self):
        if self.c:
            self.L.free(self.c)
            self.c = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()
        return False


def fresh_run(values=None, h=10.0, n=20, read=True, **init):
    with Instance() as f:
        f.initialize(values, **init)
        return f.run(h, n, read=read)


# --------------------------------------------------------------------------
# Initialization mode: outputs follow what was set
# --------------------------------------------------------------------------

# Outputs that depend on reel.rate at t = 0: the paid-out material moves with
# the reel, so velocities and kinetic energy do.
RATE_DEPENDENT = ["endB.velocity.x", "endB.velocity.y", "endA.velocity.x", "energy.total"]


def test_outputs_in_initialization_mode_follow_an_input_set_after_reading_them():
    """InitialUnknowns depend on every known (no dependencies attribute), so
    after fmi2SetReal(reel.rate) in initialization mode an importer doing
    initial-value iteration (libcosim, Dymola, SSP tools) must read values
    for the new input, not the ones it read before."""
    with Instance() as s, Instance() as ref:
        s.setup()
        assert s.L.enter(s.c) == OK
        before = s.reals(RATE_DEPENDENT)
        assert s.set("reel.rate", 5.0) == OK
        after = s.reals(RATE_DEPENDENT)
        assert s.L.exit(s.c) == OK
        after_exit = s.reals(RATE_DEPENDENT)

        ref.setup()
        assert ref.set("reel.rate", 5.0) == OK
        assert ref.L.enter(ref.c) == OK
        expected = ref.reals(RATE_DEPENDENT)
    assert before != expected, "test premise: these outputs depend on reel.rate"
    assert after == expected, f"stale outputs after setting reel.rate in initialization mode: {after} != {expected}"
    assert after_exit == expected


def test_state_saved_in_initialization_mode_keeps_following_inputs():
    """A state taken in initialization mode (after outputs were read) is
    still an initialization-mode state when restored in another instance."""
    with Instance() as a:
        a.setup()
        assert a.L.enter(a.c) == OK
        a.reals(RATE_DEPENDENT)
        blob = a.serialize(a.get_state())
    with Instance() as b:
        b.setup()
        assert b.set_state(b.deserialize(blob)) == OK
        assert b.set("reel.rate", 5.0) == OK
        got = b.reals(RATE_DEPENDENT)
        assert b.L.exit(b.c) == OK
        cont = b.run(10.0, 5)
    with Instance() as ref:
        ref.setup()
        ref.set("reel.rate", 5.0)
        assert ref.L.enter(ref.c) == OK
        expected = ref.reals(RATE_DEPENDENT)
        assert ref.L.exit(ref.c) == OK
        expected_cont = ref.run(10.0, 5)
    assert got == expected
    assert cont == expected_cont


def test_outputs_not_readable_in_instantiated_readable_in_initialization_mode():
    with Instance() as s:
        s.setup()
        status, _ = s.get_reals(["tension.A"])
        assert status == ERROR
        assert any("fmi2GetReal" in m and "Instantiated" in m for m in s.messages(ERROR))
        assert s.L.enter(s.c) == OK
        status, (t_a,) = s.get_reals(["tension.A"])
        assert status == OK and t_a > 0.0


def test_invalid_parameter_in_initialization_mode_is_an_error_with_a_message():
    with Instance() as s:
        s.setup()
        assert s.set("tether.EA", -5.0) == OK  # checked at initialization
        assert s.L.enter(s.c) == OK
        status, _ = s.get_reals(["tension.A"])
        assert status == ERROR
        msg = s.messages(ERROR)[-1]
        assert "tether.EA" in msg and "-5" in msg and "(0, 1e13]" in msg, msg
        status, (ea,) = s.get_reals(["tether.EA"])  # parameters stay readable
        assert status == OK and ea == -5.0
        assert s.L.exit(s.c) == ERROR
        assert "fmi2ExitInitializationMode" in s.messages(ERROR)[-1]
        # the instance can be reset and used again
        assert s.L.reset(s.c) == OK
        s.initialize()
        assert s.step(10.0) == OK


# --------------------------------------------------------------------------
# Which variables may be set when
# --------------------------------------------------------------------------


def test_fixed_parameter_after_initialization_fails_and_names_call_and_state():
    with Instance() as s:
        s.initialize()
        assert s.set("tether.EA", 2e5) == ERROR
        msg = s.messages(ERROR)[-1]
        assert "fmi2SetReal" in msg and "tether.EA" in msg and "StepComplete" in msg, msg
        assert s.set("tether.segments", 5) == ERROR
        assert s.set("solver.method", 2) == ERROR
        assert s.set("endA.fixed", 1) == ERROR
        assert s.step(10.0) == OK  # the failed sets did not break the instance


def test_tunable_rel_tol_and_input_take_effect_at_a_communication_point():
    base = fresh_run(n=10)
    with Instance() as s:
        s.initialize()
        s.run(10.0, 5, read=False)
        assert s.set("solver.relTol", 1e-10) == OK
        tighter = s.run(10.0, 5)
    assert tighter[-1] != base[-1], "solver.relTol set at a communication point had no effect"
    with Instance() as s:
        s.initialize()
        s.run(10.0, 5, read=False)
        assert s.set("reel.rate", 2.0) == OK
        s.run(10.0, 5, read=False)
        assert s.reals(["length.unstretched"])[0] == pytest.approx(20e3 + 100.0, rel=1e-12)
    with Instance() as s:  # an out-of-range tunable value is refused, named
        s.initialize()
        assert s.set("solver.relTol", 0.5) == ERROR
        assert "solver.relTol" in s.messages(ERROR)[-1]


def test_setup_tolerance_takes_precedence_over_rel_tol():
    a = fresh_run(tolerance=1e-6, n=10)
    b = fresh_run({"solver.relTol": 1e-3}, tolerance=1e-6, n=10)
    c = fresh_run({"solver.relTol": 1e-3}, n=10)
    assert a == b
    assert a != c


def test_stop_time_does_not_change_results_bit_for_bit():
    without = fresh_run(n=30)
    assert fresh_run(n=30, stop=300.0) == without
    assert fresh_run(n=30, stop=1e6) == without


def test_results_do_not_depend_on_reading_outputs_or_on_logging():
    read_every_step = fresh_run(n=30)[-1]
    read_at_end = fresh_run(n=30, read=False)[-1]
    assert read_every_step == read_at_end
    with Instance(logging_on=True) as s:
        s.initialize()
        logged = s.run(10.0, 30)[-1]
        assert s.logs
    assert logged == read_every_step


# --------------------------------------------------------------------------
# Reset
# --------------------------------------------------------------------------


def test_reset_then_rerun_is_bit_identical_to_a_fresh_instance():
    changed = {"tether.EA": 2e5, "solver.method": 2, "reel.rate": 1.5, "solver.relTol": 1e-8}
    with Instance() as s:
        s.initialize(changed)
        s.run(10.0, 10, read=False)
        assert s.L.reset(s.c) == OK
        s.setup()
        assert s.L.enter(s.c) == OK
        params = s.reals(["tether.EA", "reel.rate", "solver.relTol"])
        assert params == [1e5, 0.0, 1e-6]
        assert s.get_integer("solver.method") == 1
        assert s.L.exit(s.c) == OK
        s.t = 0.0
        again = s.run(10.0, 20)
    assert again == fresh_run(n=20)


# --------------------------------------------------------------------------
# FMU state
# --------------------------------------------------------------------------


@pytest.mark.parametrize("method", [1, 2])
def test_state_round_trip_with_reel_change_and_across_instances(method):
    def continuation(inst):
        a = inst.run(10.0, 3)
        assert inst.set("reel.rate", -1.0) == OK
        return a + inst.run(7.0, 6)

    with Instance() as s:
        s.initialize({"solver.method": method})
        s.run(10.0, 5, read=False)
        assert s.set("reel.rate", 2.0) == OK
        s.run(10.0, 5, read=False)
        st = s.get_state()
        blob = s.serialize(st)
        first = continuation(s)
        assert s.set_state(st) == OK
        assert s.real_status(LAST_SUCCESSFUL_TIME) == (OK, 100.0)
        s.t = 100.0
        assert continuation(s) == first
    with Instance() as other:  # never initialized: the state carries everything
        assert other.set_state(other.deserialize(blob)) == OK
        other.t = 100.0
        assert continuation(other) == first


@pytest.mark.parametrize("method", [1, 2])
def test_state_round_trip_with_rigid_ends_and_a_tension_reel(method):
    """The extra state blocks (reel payout, attitudes) and what goes with
    them (reference attitudes, torques, the reel command) are part of the
    FMU state: a continuation after a restore, here and in a fresh
    instance, is bit-identical, also across an input change."""
    values = {"solver.method": method, "reel.mode": 2, "endA.rigid": True, "endA.attachment.x": 10.0,
              "endB.rigid": True, "endB.attachment.x": -0.75, "endB.initialRate.y": 0.05,
              "reel.tensionCommand": 35.0, "endB.torque.z": 0.01}

    def continuation(inst):
        a = inst.run(2.0, 3)
        assert inst.set("reel.tensionCommand", 50.0) == OK
        assert inst.set("endA.torque.x", 5.0) == OK
        return a + inst.run(2.0, 4)

    with Instance() as s:
        s.initialize(values)
        s.run(2.0, 10, read=False)
        st = s.get_state()
        blob = s.serialize(st)
        first = continuation(s)
        assert s.set_state(st) == OK
        s.t = 20.0
        assert continuation(s) == first
    with Instance() as other:
        assert other.set_state(other.deserialize(blob)) == OK
        other.t = 20.0
        assert continuation(other) == first


def test_state_from_before_a_discard_restores_and_continues():
    with Instance() as s:
        s.initialize()
        s.run(10.0, 5, read=False)
        st = s.get_state()
        reference = s.run(10.0, 5)
        assert s.set_state(st) == OK
        s.t = 50.0
        assert s.set("reel.rate", 1e12) == OK  # no step can follow that
        assert s.step(10.0) == DISCARD
        assert s.bool_status(TERMINATED) == (OK, 1)
        status, lst = s.real_status(LAST_SUCCESSFUL_TIME)
        assert status == OK and 50.0 <= lst < 60.0
        assert s.messages(DISCARD), "a discard must say why"
        assert s.step(10.0) == ERROR  # StepFailed
        assert "StepFailed" in s.messages(ERROR)[-1]
        assert s.set_state(st) == OK
        assert s.bool_status(TERMINATED) == (OK, 0)
        assert s.set("reel.rate", 0.0) == OK
        s.t = 50.0
        assert s.run(10.0, 5) == reference


# --------------------------------------------------------------------------
# fmi2DoStep
# --------------------------------------------------------------------------


@pytest.mark.parametrize("method", [1, 2])
@pytest.mark.parametrize("h", [1e-3, 0.1, 10.0, 600.0, 3600.0])
def test_communication_steps_from_a_millisecond_to_an_hour(method, h):
    with Instance() as s:
        s.initialize({"solver.method": method})
        n = 2 if h >= 600 else 5
        for _ in range(n):
            assert s.step(h) == OK, s.messages()
        out = s.reals(["tension.A", "tension.B", "elongation"])
        assert all(math.isfinite(x) for x in out)
        assert 30.0 < out[0] < 60.0 and 5.0 < out[2] < 12.0, out


def test_invalid_step_arguments_are_errors_and_keep_the_instance_usable():
    with Instance() as s:
        s.initialize()
        for h in (-1.0, 0.0, float("nan"), float("inf"), -float("inf")):
            assert s.L.do_step(s.c, 0.0, h, 1) == ERROR
            assert "communicationStepSize" in s.messages(ERROR)[-1]
        for t in (float("nan"), 5.0, -1.0):
            assert s.L.do_step(s.c, t, 1.0, 1) == ERROR
            assert "currentCommunicationPoint" in s.messages(ERROR)[-1]
        assert s.step(10.0) == OK


# --------------------------------------------------------------------------
# Logging
# --------------------------------------------------------------------------


def test_log_solver_gives_one_line_per_communication_step_discards_included():
    with Instance() as s:
        s.initialize()
        assert s.set_debug(True, ["logSolver"]) == OK
        s.run(10.0, 4, read=False)
        solver = [m for _, c, m in s.logs if c == "logSolver"]
        assert len(solver) == 4, solver
        assert all(re.search(r"\d+ steps, \d+ rejected", m) for m in solver), solver
        assert not [c for _, c, _ in s.logs if c == "logEvents"], "only logSolver was enabled"
        s.set("reel.rate", 1e12)
        assert s.step(10.0) == DISCARD
        solver = [m for _, c, m in s.logs if c == "logSolver"]
        assert len(solver) == 5 and "discarded" in solver[-1], solver


def test_messages_escape_percent_and_hash():
    with Instance() as s:
        assert s.set_debug(True, ["no%s%n#1"]) == ERROR
        msg = s.messages(ERROR)[-1]
        assert "no%%s%%n##1" in msg, msg
        assert "logSolver" in msg  # names the declared categories


def test_null_logger_is_tolerated_through_errors_and_discards():
    with Instance(null_logger=True) as s:
        assert s.step(1.0) == ERROR  # wrong state
        s.initialize()
        s.run(10.0, 3, read=False)
        assert s.set("tether.EA", 1.0) == ERROR
        assert s.set_debug(True, []) == OK
        s.run(10.0, 2, read=False)
        assert s.set("reel.rate", 1e12) == OK
        assert s.step(10.0) == DISCARD


def test_wrong_state_calls_name_the_function_and_the_state():
    with Instance() as s:
        assert s.L.exit(s.c) == ERROR
        assert s.messages(ERROR)[-1] == "fmi2ExitInitializationMode called in state Instantiated"
        assert s.step(1.0) == ERROR
        assert s.messages(ERROR)[-1] == "fmi2DoStep called in state Instantiated"
        s.initialize()
        assert s.setup() == ERROR
        assert s.messages(ERROR)[-1] == "fmi2SetupExperiment called in state StepComplete"
        assert s.L.terminate(s.c) == OK
        assert s.step(1.0) == ERROR
        assert s.messages(ERROR)[-1] == "fmi2DoStep called in state Terminated"


# --------------------------------------------------------------------------
# Threads
# --------------------------------------------------------------------------


def test_two_instances_in_two_threads_match_sequential_runs():
    cases = [({"solver.method": 1, "reel.rate": 1.0}, 10.0), ({"solver.method": 2, "init.pitch": 0.1}, 5.0)]

    def job(values, h, out, i):
        try:
            with Instance() as s:
                s.initialize(values)
                out[i] = s.run(h, 60)
        except BaseException as exc:
            out[i] = exc

    sequential = [None, None]
    for i, (v, h) in enumerate(cases):
        job(v, h, sequential, i)
    threaded = [None, None]
    threads = [threading.Thread(target=job, args=(v, h, threaded, i)) for i, (v, h) in enumerate(cases)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for i in range(2):
        assert not isinstance(threaded[i], BaseException), threaded[i]
        assert threaded[i] == sequential[i]


# --------------------------------------------------------------------------
# No input aborts the process (subprocess)
# --------------------------------------------------------------------------


def _hostile_inputs_probe():
    """Run in a subprocess: every parameter with non-finite and huge values
    at initialization, non-finite inputs and steps, bad experiment values.
    Prints one JSON line per case; "begin" first, so a crash names it."""
    L = lib()
    nonfinite = [float("nan"), float("inf"), -float("inf"), 1e308, -1e308]
    values = {
        "Real": nonfinite,
        "Integer": [0, -1, 2**31 - 1, -(2**31)],
        "Enumeration": [0, 3, -1, 2**31 - 1],
        "Boolean": [2, -1],
        # analysis.exportFile: too long, a control character, unwritable.
        "String": ["x" * 5000, "a\nb", "/nonexistent-dir/x.mat"],
    }

    def emit(case, **kw):
        print(json.dumps({"case": case, **kw}), flush=True)

    for name, v in L.vars.items():
        if v["causality"] != "parameter":
            continue
        for x in values[v["type"]]:
            case = f"{name}={x!r}"
            emit(case, begin=True)
            with Instance() as s:
                s.setup()
                r = {"set": s.set(name, x), "enter": L.enter(s.c)}
                r["get_in_init"] = s.get_reals(["tension.A"])[0]
                r["exit"] = L.exit(s.c)
                if r["exit"] == OK:
                    r["step"] = s.step(10.0)
                r["errors"] = s.messages(ERROR)[-1:]
                emit(case, **r)
    inputs = [n for n, v in L.vars.items() if v["causality"] == "input"]
    for name in inputs:
        for x in nonfinite + [1e12, -1e12]:
            case = f"input {name}={x!r}"
            emit(case, begin=True)
            with Instance() as s:
                s.initialize()
                s.run(10.0, 1, read=False)
                r = {"set": s.set(name, x), "step": s.step(10.0)}
                r["get"] = s.get_reals(["tension.A"])[0]
                r["errors"] = s.messages(ERROR)[-1:]
                emit(case, **r)
    for tol, start, stop in [
        (float("nan"), 0.0, None), (-1.0, 0.0, None), (0.0, 0.0, None), (float("inf"), 0.0, None),
        (1e-300, 0.0, None), (None, float("nan"), None), (None, float("inf"), None),
        (None, 0.0, float("nan")), (None, 10.0, 1.0), (None, -1e9, None),
    ]:
        case = f"setup tol={tol!r} start={start!r} stop={stop!r}"
        emit(case, begin=True)
        with Instance() as s:
            r = {"setup": s.setup(tol, start, stop)}
            if r["setup"] == OK:
                r["enter"] = L.enter(s.c)
                r["exit"] = L.exit(s.c)
                if r["exit"] == OK:
                    r["step"] = s.step(1.0)
            emit(case, **r)
    print(json.dumps({"done": True}), flush=True)


@pytest.fixture(scope="module")
def hostile():
    code = (
        "import sys; sys.path.insert(0, %r); import test_fmi_behaviour as t; t._hostile_inputs_probe()"
        % str(Path(__file__).parent)
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    lines = [json.loads(l) for l in p.stdout.splitlines() if l.startswith("{")]
    return p, lines


def test_hostile_inputs_never_abort_the_process(hostile):
    p, lines = hostile
    last = next((l["case"] for l in reversed(lines) if l.get("begin")), None)
    assert p.returncode == 0 and lines and lines[-1].get("done"), (
        f"probe process died (rc {p.returncode}) during {last!r}: {p.stderr[-2000:]}"
    )
    results = [l for l in lines if "case" in l and not l.get("begin")]
    assert len(results) > 100
    for r in results:
        statuses = [v for k, v in r.items() if k in ("set", "enter", "get_in_init", "exit", "step", "get", "setup")]
        assert FATAL not in statuses, r


def test_hostile_parameter_values_are_refused_with_a_message(hostile):
    _, lines = hostile
    for r in lines:
        if "case" not in r or r.get("begin") or r["case"].startswith(("input", "setup")):
            continue
        if r["set"] == ERROR:
            assert r["errors"] and r["case"].split("=")[0] in r["errors"][0], r
        elif r["exit"] == ERROR:
            # Outputs cannot be computed from an unsupported value either; a
            # file the linear model cannot be written to is no such value
            # (the model is fine: it is the export at initialization that fails).
            if not r["case"].startswith("analysis.exportFile="):
                assert r["get_in_init"] == ERROR, r
            assert r["errors"] and r["case"].split("=")[0] in r["errors"][0], r
        else:  # accepted: a value inside the declared range (booleans, enumeration limits)
            assert r["step"] in (OK, DISCARD), r


def test_hostile_input_values(hostile):
    _, lines = hostile
    for r in lines:
        if "case" not in r or r.get("begin") or not r["case"].startswith("input"):
            continue
        name, value = r["case"].removeprefix("input ").split("=")
        value = float(value)
        # Refused: values outside [-1e12, 1e12] (non-finite ones too), and a
        # negative braking tension (a reel cannot push the tether).
        if not abs(value) <= 1e12 or (name == "reel.tensionCommand" and value < 0):
            assert r["set"] == ERROR and r["errors"], r
            assert r["step"] == OK, r  # the refused value changed nothing
        else:
            assert r["set"] == OK and r["step"] in (OK, DISCARD), r


def test_hostile_experiment_values(hostile):
    _, lines = hostile
    for r in lines:
        if "case" not in r or r.get("begin") or not r["case"].startswith("setup"):
            continue
        assert r["setup"] in (OK, ERROR), r
        if r["setup"] == OK:
            assert r["exit"] == OK and r["step"] == OK, r
