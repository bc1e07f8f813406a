"""The misuse cases of Tether.so, driven through its C ABI with ctypes.

This module is both the case library and the worker process of
tests/python/test_misuse.py (see there). As a worker it runs

    python misuse_host.py SO MODEL_DESCRIPTION VARIABLES_MD CASE_FILE START

and executes the cases named in CASE_FILE (one per line) from line START on,
printing {"begin": name} before and {"case": name, "ok": ..., "detail": ...}
after each, one JSON object per line. When the process dies (segfault,
abort, an AddressSanitizer report) or stops answering, the parent knows
which case it was in, counts it as a crash or a hang, and starts a new
worker after it.

A case is a function of a `Host` (the loaded library). It creates its
instances through the host, which frees every one of them when the case
ends, and raises `Failed` when the FMU does not do what the FMI 2.0
standard and this FMU's documentation say: the documented status and, where
the host gave a logger, a message through it that names the function or
the variable (and, for a bad value, the value and the allowed range).

Case names are `category/detail`; they are generated from the model
description's variable list and the FMU's section of docs/variables.md
(which holds the supported range of every parameter and input), so the
parent can list them without loading the library.
"""

from __future__ import annotations

import ctypes
import faulthandler
import json
import math
import os
import re
import struct
import sys
import time
import traceback
import xml.etree.ElementTree as ET
from ctypes import (
    CFUNCTYPE,
    POINTER,
    Structure,
    byref,
    c_char,
    c_char_p,
    c_double,
    c_int,
    c_size_t,
    c_uint,
    c_void_p,
)
from pathlib import Path

OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAMES = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"]
CO_SIMULATION, MODEL_EXCHANGE = 1, 0
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = range(4)
SIZE_MAX = 2**64 - 1
INT_MAX, INT_MIN = 2**31 - 1, -(2**31)

# The states of the FMI 2.0 co-simulation state machine that an instance of
# this FMU can be in. stepInProgress and stepCanceled are never entered (no
# asynchronous steps); fatal only after a panic inside the FMU, which no
# input is known to cause (every case would fail on an fmi2Fatal).
STATES = ["Instantiated", "InitializationMode", "StepComplete", "StepFailed", "Terminated", "Error"]
_ALL = set(STATES)
_GET = {"InitializationMode", "StepComplete", "StepFailed", "Terminated", "Error"}
_SET = {"Instantiated", "InitializationMode", "StepComplete"}
_STATUS = {"StepComplete", "StepFailed", "Terminated"}

# Where each function may be called, from the co-simulation call table of
# FMI 2.0 section 4.2.4 (the same sets as the state masks of the FMI SDK
# and the Reference FMUs), restricted to the states above.
ALLOWED = {
    "fmi2SetDebugLogging": _ALL,
    "fmi2SetupExperiment": {"Instantiated"},
    "fmi2EnterInitializationMode": {"Instantiated"},
    "fmi2ExitInitializationMode": {"InitializationMode"},
    "fmi2Terminate": {"StepComplete", "StepFailed"},
    "fmi2Reset": _ALL,
    "fmi2GetReal": _GET,
    "fmi2GetInteger": _GET,
    "fmi2GetBoolean": _GET,
    "fmi2GetString": _GET,
    "fmi2SetReal": _SET,
    "fmi2SetInteger": _SET,
    "fmi2SetBoolean": _SET,
    "fmi2SetString": _SET,
    "fmi2GetFMUstate": _ALL,
    "fmi2SetFMUstate": _ALL,
    "fmi2FreeFMUstate": _ALL,
    "fmi2SerializedFMUstateSize": _ALL,
    "fmi2SerializeFMUstate": _ALL,
    "fmi2DeSerializeFMUstate": _ALL,
    "fmi2GetDirectionalDerivative": _GET,
    "fmi2SetRealInputDerivatives": _SET,
    "fmi2GetRealOutputDerivatives": _GET - {"InitializationMode"},
    "fmi2DoStep": {"StepComplete"},
    "fmi2CancelStep": set(),  # stepInProgress only
    "fmi2GetStatus": _STATUS,
    "fmi2GetRealStatus": _STATUS,
    "fmi2GetIntegerStatus": _STATUS,
    "fmi2GetBooleanStatus": _STATUS,
    "fmi2GetStringStatus": _STATUS,
}
# Functions that exist but are not supported (capability flags false, no
# asynchronous steps): fmi2Error with a message wherever they are called.
UNSUPPORTED = {
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2CancelStep",
}
# What a valid call returns where it is allowed, when that is not fmi2OK:
# no Integer status kind exists, and fmi2PendingStatus needs asynchronous steps.
ALLOWED_RESULT = {"fmi2GetIntegerStatus": DISCARD, "fmi2GetStringStatus": DISCARD}


class Failed(AssertionError):
    """The FMU did not do what the standard or its documentation says."""


def check(cond, msg):
    if not cond:
        raise Failed(msg)


# --------------------------------------------------------------------------
# The interface, from modelDescription.xml and docs/variables.md
# --------------------------------------------------------------------------


# The variables each FMU's cases use for a role (the cases are otherwise
# generated from the model description and the variable table), by
# modelIdentifier. fail_init / fail_set: start values, and values set after
# a first 1 s step, after which the next 1 s step ends in fmi2Discard.
# table: the marker name of the FMU's section of docs/variables.md
# (`<!-- {table}:BEGIN -->` ... `<!-- {table}:END -->`).
ROLES = {
    "Tether": dict(real_out="tension.A", int_out="segments", bool_out="slack", real_in="reel.rate",
                   fixed_real="tether.EA", int_param="tether.segments", int_value=20, bool_param="endA.fixed",
                   fail_init={}, fail_set={"reel.rate": 1e12}, small=lambda i: {"tether.segments": 2 + i},
                   relations=True, table="VARIABLES"),
    "ReelController": dict(real_out="reel.tensionCommand", int_out="program.phase", bool_out="command.saturated",
                           real_in="reel.speed", fixed_real="program.initialLength", int_param="controller.mode",
                           int_value=2, bool_param="program.retrieve",
                           fail_init={"program.initialSpeed": -60.0}, fail_set={}, small=lambda i: {},
                           relations=False, table="REEL-CONTROLLER VARIABLES"),
}


class Model:
    """Variables (name -> dict) and GUID of the model description, the
    supported range of each parameter and input from the FMU's table in
    docs/variables.md, and the variables of the roles the cases use (ROLES)."""

    def __init__(self, md_path: Path, variables_md: Path):
        root = ET.parse(md_path).getroot()
        self.guid = root.get("guid")
        self.identifier = root.find("CoSimulation").get("modelIdentifier")
        self.roles = ROLES[self.identifier]
        self.vars: dict[str, dict] = {}
        for sv in root.iter("ScalarVariable"):
            elem = next(iter(sv))
            self.vars[sv.get("name")] = {
                "name": sv.get("name"),
                "vr": int(sv.get("valueReference")),
                "causality": sv.get("causality", "local"),
                "variability": sv.get("variability", "continuous"),
                "type": elem.tag,
                "start": elem.get("start"),
            }
        table = variable_table(Path(variables_md), self.roles["table"])
        self.ranges: dict[str, str] = {}
        for line in table.splitlines():
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) >= 7 and cells[0].startswith("`"):
                self.ranges[cells[0].strip("`")] = cells[5]
        self.max_vr = max(v["vr"] for v in self.vars.values())

    def of(self, causality, types=None):
        return [
            v for v in self.vars.values()
            if v["causality"] == causality and (types is None or v["type"] in types)
        ]


def variable_table(path: Path, marker: str) -> str:
    """The lines of `path` between the lines `<!-- {marker}:BEGIN -->` and
    `<!-- {marker}:END -->` (each exactly once, on a line of its own)."""
    lines = path.read_text().splitlines()
    begin, end = f"<!-- {marker}:BEGIN -->", f"<!-- {marker}:END -->"
    if lines.count(begin) != 1 or lines.count(end) != 1:
        raise ValueError(f"{path}: expected one line {begin!r} and one line {end!r}")
    i, j = lines.index(begin), lines.index(end)
    if j < i:
        raise ValueError(f"{path}: {end!r} comes before {begin!r}")
    return "\n".join(lines[i + 1:j])


def parse_interval(text):
    """'(0, 1e13]' -> ('(', 0.0, 1e13, ']'); None for 'true/false' and the like."""
    m = re.fullmatch(r"([\[(])\s*([^,]+),\s*([^\])]+)([\])])", text.strip())
    if not m:
        return None
    return m.group(1), float(m.group(2)), float(m.group(3)), m.group(4)


def in_interval(x, iv):
    lo_b, lo, hi, hi_b = iv
    if math.isnan(x):
        return False
    ok_lo = x > lo if lo_b == "(" else x >= lo
    ok_hi = x < hi if hi_b == ")" else x <= hi
    return ok_lo and ok_hi and (math.isfinite(x) or not math.isfinite(hi))


# --------------------------------------------------------------------------
# The C ABI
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


_P = c_void_p
_VR = POINTER(c_uint)
SIGNATURES = {
    "fmi2GetTypesPlatform": (c_char_p, []),
    "fmi2GetVersion": (c_char_p, []),
    "fmi2SetDebugLogging": (c_int, [_P, c_int, c_size_t, POINTER(c_char_p)]),
    "fmi2Instantiate": (_P, [c_char_p, c_int, c_char_p, c_char_p, POINTER(Callbacks), c_int, c_int]),
    "fmi2FreeInstance": (None, [_P]),
    "fmi2SetupExperiment": (c_int, [_P, c_int, c_double, c_double, c_int, c_double]),
    "fmi2EnterInitializationMode": (c_int, [_P]),
    "fmi2ExitInitializationMode": (c_int, [_P]),
    "fmi2Terminate": (c_int, [_P]),
    "fmi2Reset": (c_int, [_P]),
    "fmi2GetReal": (c_int, [_P, _VR, c_size_t, POINTER(c_double)]),
    "fmi2GetInteger": (c_int, [_P, _VR, c_size_t, POINTER(c_int)]),
    "fmi2GetBoolean": (c_int, [_P, _VR, c_size_t, POINTER(c_int)]),
    "fmi2GetString": (c_int, [_P, _VR, c_size_t, POINTER(c_char_p)]),
    "fmi2SetReal": (c_int, [_P, _VR, c_size_t, POINTER(c_double)]),
    "fmi2SetInteger": (c_int, [_P, _VR, c_size_t, POINTER(c_int)]),
    "fmi2SetBoolean": (c_int, [_P, _VR, c_size_t, POINTER(c_int)]),
    "fmi2SetString": (c_int, [_P, _VR, c_size_t, POINTER(c_char_p)]),
    "fmi2GetFMUstate": (c_int, [_P, POINTER(c_void_p)]),
    "fmi2SetFMUstate": (c_int, [_P, _P]),
    "fmi2FreeFMUstate": (c_int, [_P, POINTER(c_void_p)]),
    "fmi2SerializedFMUstateSize": (c_int, [_P, _P, POINTER(c_size_t)]),
    "fmi2SerializeFMUstate": (c_int, [_P, _P, c_void_p, c_size_t]),
    "fmi2DeSerializeFMUstate": (c_int, [_P, c_void_p, c_size_t, POINTER(c_void_p)]),
    "fmi2GetDirectionalDerivative": (c_int, [_P, _VR, c_size_t, _VR, c_size_t, POINTER(c_double), POINTER(c_double)]),
    "fmi2SetRealInputDerivatives": (c_int, [_P, _VR, c_size_t, POINTER(c_int), POINTER(c_double)]),
    "fmi2GetRealOutputDerivatives": (c_int, [_P, _VR, c_size_t, POINTER(c_int), POINTER(c_double)]),
    "fmi2DoStep": (c_int, [_P, c_double, c_double, c_int]),
    "fmi2CancelStep": (c_int, [_P]),
    "fmi2GetStatus": (c_int, [_P, c_int, POINTER(c_int)]),
    "fmi2GetRealStatus": (c_int, [_P, c_int, POINTER(c_double)]),
    "fmi2GetIntegerStatus": (c_int, [_P, c_int, POINTER(c_int)]),
    "fmi2GetBooleanStatus": (c_int, [_P, c_int, POINTER(c_int)]),
    "fmi2GetStringStatus": (c_int, [_P, c_int, POINTER(c_char_p)]),
}
ELEM = {"Real": c_double, "Integer": c_int, "Enumeration": c_int, "Boolean": c_int, "String": c_char_p}
GETTER = {t: f"fmi2Get{'Integer' if t == 'Enumeration' else t}" for t in ELEM}
SETTER = {t: f"fmi2Set{'Integer' if t == 'Enumeration' else t}" for t in ELEM}
TYPES = ["Real", "Integer", "Boolean", "String"]
BODY_SAMPLES = 24  # sampled positions in the model data of a serialized state
SEALED_CHUNKS = 32  # chunks of the model data, every byte flipped behind a new checksum


def start_value(v):
    """The start value of a variable as the C type of its getter holds it
    (0 for a variable without one)."""
    s = v["start"]
    if v["type"] == "Real":
        return float(s or 0.0)
    if v["type"] == "Boolean":
        return 1 if s == "true" else 0
    if v["type"] == "String":
        return (s or "").encode()
    return int(s or 0)


class _Heap:
    """Host arrays of exactly the size passed to the FMU, each in its own
    malloc block (not inside a ctypes object, whose small inline buffer
    would hide an overrun from AddressSanitizer), freed when the case ends.
    The worker switches it on; without it, plain ctypes arrays."""

    def __init__(self):
        libc = ctypes.CDLL(None)
        self.malloc, self.free_ = libc.malloc, libc.free
        self.malloc.restype, self.malloc.argtypes = c_void_p, [c_size_t]
        self.free_.restype, self.free_.argtypes = None, [c_void_p]
        self.blocks = []

    def array(self, ctype, n):
        p = self.malloc(ctypes.sizeof(ctype) * n)
        check(p, "malloc failed")
        self.blocks.append(p)
        a = (ctype * n).from_address(p)
        ctypes.memset(p, 0, ctypes.sizeof(ctype) * n)
        return a

    def release(self):
        blocks, self.blocks = self.blocks, []
        for p in blocks:
            self.free_(p)


HEAP: list[_Heap] = []  # the worker's heap, when on


def hbuf(ctype, n=1):
    """A zeroed host array of `n` (>= 1) elements."""
    n = max(1, n)
    return HEAP[0].array(ctype, n) if HEAP else (ctype * n)()


def arr(ctype, values):
    values = list(values)
    a = hbuf(ctype, len(values))
    for i, x in enumerate(values):
        a[i] = x
    return a


def vrs(*refs):
    return arr(c_uint, refs)


def raw_zeroed(n_or_bytes):
    """create_string_buffer's signature on the host heap."""
    if isinstance(n_or_bytes, bytes):
        return raw(n_or_bytes)
    return hbuf(c_char, n_or_bytes)


def raw(data: bytes):
    """A host byte buffer holding exactly `data` (one byte for b"")."""
    a = hbuf(c_char, len(data))
    ctypes.memmove(a, data, len(data))
    return a


def fnv1a64(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def reseal(blob: bytes) -> bytes:
    """A serialized FMU state with its trailing FNV-1a checksum recomputed,
    so that a change reaches the checks behind the checksum."""
    return blob[:-8] + struct.pack("<Q", fnv1a64(blob[:-8]))


class StateLayout:
    """Offsets of the fields of a serialized FMU state: the frame of
    crates/fmu-core snapshot.rs (magic 8, layout version u32, GUID length
    u64, GUID, payload length u64, payload, FNV-1a checksum u64) around the
    payload of crates/fmi-abi fmu_states.rs encode: the face's fields (time
    f64, terminated u8, lastSuccessfulTime f64, state u8, experiment u8 and,
    when it is 1, tolerance (u8 flag and f64), start f64, stop (u8 flag and
    f64)), then the model's data (fmu_core::Component: initialized u8, the
    parameters and inputs, the model's state)."""

    MAGIC, VERSION, GUID_LEN, GUID = 0, 8, 12, 20

    def __init__(self, blob: bytes):
        self.blob = blob
        (glen,) = struct.unpack_from("<Q", blob, self.GUID_LEN)
        self.guid_len = glen
        self.payload_len_at = self.GUID + glen
        (self.payload_len,) = struct.unpack_from("<Q", blob, self.payload_len_at)
        self.payload = self.payload_len_at + 8
        self.header_len = self.payload  # the frame before the payload
        check(self.payload + self.payload_len + 8 == len(blob), "unexpected FMU-state layout")
        p = self.payload
        self.TIME, self.TERMINATED, self.LAST_TIME, self.STATE, self.EXPERIMENT = p, p + 8, p + 9, p + 17, p + 18
        self.face = self.parse_face(blob[p:p + self.payload_len])

    @staticmethod
    def parse_face(payload: bytes) -> dict:
        """The face's fields and `rest`, the model's data after them."""
        f = {}
        f["time"], f["terminated"], f["last_time"], f["state"], f["experiment"] = struct.unpack_from("<dBdBB", payload, 0)
        at = 19
        if f["experiment"] == 1:
            for key in ("tolerance", None, "stop"):
                if key is None:
                    (f["start"],) = struct.unpack_from("<d", payload, at)
                    at += 8
                    continue
                flag = payload[at]
                at += 1
                f[key + "_flag"] = flag
                if flag == 1:
                    (f[key],) = struct.unpack_from("<d", payload, at)
                    at += 8
        f["rest"] = payload[at:]
        return f

    @staticmethod
    def encode_face(f: dict) -> bytes:
        """The inverse of parse_face (flags written as given, so that an
        invalid flag can be written)."""
        out = struct.pack("<dBdBB", f["time"], f["terminated"], f["last_time"], f["state"], f["experiment"])
        if f["experiment"] == 1:
            for key in ("tolerance", None, "stop"):
                if key is None:
                    out += struct.pack("<d", f["start"])
                    continue
                flag = f.get(key + "_flag", 0)
                out += bytes([flag])
                if flag == 1:
                    out += struct.pack("<d", f[key])
        return out + f["rest"]

    def with_payload(self, payload: bytes) -> bytes:
        """The state with another payload, resealed."""
        b = self.blob
        return reseal(b[:self.payload_len_at] + struct.pack("<Q", len(payload)) + payload + b"\0" * 8)


# --------------------------------------------------------------------------
# The host
# --------------------------------------------------------------------------


class Instance:
    """One fmi2Component with its own message list."""

    def __init__(self, host, c, env, cb, logger=True):
        self.h, self.c, self.env, self.cb, self.has_logger = host, c, env, cb, logger
        self.t = 0.0

    # -- messages -----------------------------------------------------------
    @property
    def logs(self):
        return self.h.logs.setdefault(self.env, [])

    def clear(self):
        self.logs.clear()

    def messages(self, status=None):
        return [m for s, _, m in self.logs if status is None or s == status]

    def text(self):
        return "\n".join(f"[{STATUS_NAMES[s] if 0 <= s < 6 else s}] {m}" for s, _, m in self.logs)

    # -- calls --------------------------------------------------------------
    def __call__(self, fn, *args):
        """Call `fn` on this instance with `args` after the component,
        with this instance's message list cleared first."""
        self.clear()
        return self.h.f[fn](self.c, *args)

    def expect(self, status, want, *words, fn=None):
        """`status` is `want` (one status or a tuple) and, when it is a
        problem status and the instance has a logger, some message of that
        status since the call names every word (case-insensitive)."""
        wants = want if isinstance(want, tuple) else (want,)
        check(status in wants, f"{fn or 'call'} returned {STATUS_NAMES[status] if 0 <= status < 6 else status}, "
              f"expected {' or '.join(STATUS_NAMES[w] for w in wants)}; messages:\n{self.text()}")
        if status in (WARNING, DISCARD, ERROR, FATAL) and self.has_logger:
            msgs = self.messages(status)
            check(msgs, f"{fn or 'call'} returned {STATUS_NAMES[status]} without a message of that status; "
                  f"messages:\n{self.text()}")
            if words:
                hit = [m for m in msgs if all(w.lower() in m.lower() for w in words)]
                check(hit, f"no {STATUS_NAMES[status]} message names {list(words)}; messages:\n{self.text()}")

    # -- values -------------------------------------------------------------
    def var(self, name):
        return self.h.model.vars[name]

    def set(self, name, value):
        v = self.var(name)
        ctype = ELEM[v["type"]]
        if ctype is c_int:
            value = int(value)
        if ctype is c_char_p and isinstance(value, str):
            value = value.encode()
        return self(SETTER[v["type"]], vrs(v["vr"]), 1, arr(ctype, [value]))

    def get(self, name):
        v = self.var(name)
        out = hbuf(ELEM[v["type"]])
        st = self(GETTER[v["type"]], vrs(v["vr"]), 1, out)
        return st, out[0]

    def real_outputs(self):
        names = [v["name"] for v in self.h.model.of("output", ("Real",))]
        out = hbuf(c_double, len(names))
        st = self("fmi2GetReal", vrs(*[self.var(n)["vr"] for n in names]), len(names), out)
        return st, dict(zip(names, out))

    def assert_finite_outputs(self, when):
        st, out = self.real_outputs()
        check(st == OK, f"fmi2GetReal of the outputs {when}: {STATUS_NAMES[st]}\n{self.text()}")
        bad = {k: x for k, x in out.items() if not math.isfinite(x)}
        check(not bad, f"non-finite outputs {when} after fmi2OK: {bad}")

    # -- life cycle ---------------------------------------------------------
    def must(self, fn, *args, want=OK):
        st = self(fn, *args)
        check(st == want, f"set-up call {fn} returned {STATUS_NAMES[st]}:\n{self.text()}")
        return st

    def setup(self, tol=None, start=0.0, stop=None):
        st = self("fmi2SetupExperiment", int(tol is not None), tol or 0.0, start,
                  int(stop is not None), 0.0 if stop is None else stop)
        self.t = start
        return st

    def initialize(self, values=None, stop=None):
        check(self.setup(stop=stop) == OK, f"fmi2SetupExperiment: {self.text()}")
        for k, x in (values or {}).items():
            check(self.set(k, x) == OK, f"set {k} = {x}: {self.text()}")
        self.must("fmi2EnterInitializationMode")
        self.must("fmi2ExitInitializationMode")

    def step(self, h, t=None):
        st = self("fmi2DoStep", self.t if t is None else t, h, 1)
        if st == OK:
            self.t += h
        return st

    def to_state(self, state):
        """Drive a new instance into `state` (of STATES)."""
        if state == "Instantiated":
            return
        if state == "Error":
            check(self.set(self.h.model.roles["fixed_real"], -5.0) == OK, self.text())
            self.must("fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0)
            self.must("fmi2EnterInitializationMode")
            self.must("fmi2ExitInitializationMode", want=ERROR)
            return
        self.must("fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0)
        if state == "StepFailed":
            for k, x in self.h.model.roles["fail_init"].items():
                check(self.set(k, x) == OK, self.text())
        self.must("fmi2EnterInitializationMode")
        if state == "InitializationMode":
            return
        self.must("fmi2ExitInitializationMode")
        check(self.step(1.0) == OK, self.text())
        if state == "StepComplete":
            return
        if state == "StepFailed":
            for k, x in self.h.model.roles["fail_set"].items():
                check(self.set(k, x) == OK, self.text())
            check(self.step(1.0) == DISCARD, f"no fmi2Discard for {self.h.model.roles}:\n{self.text()}")
            return
        if state == "Terminated":
            self.must("fmi2Terminate")
            return
        raise ValueError(state)

    # -- FMU state ----------------------------------------------------------
    def get_state(self):
        st = c_void_p()
        self.must("fmi2GetFMUstate", byref(st))
        return st

    def serialize(self, st):
        n = c_size_t()
        self.must("fmi2SerializedFMUstateSize", st, byref(n))
        buf = raw_zeroed(n.value)
        self.must("fmi2SerializeFMUstate", st, buf, n.value)
        return buf.raw

    def deserialize(self, blob, state=None):
        """fmi2DeSerializeFMUstate of `blob` from a buffer of exactly its size;
        returns (status, state)."""
        st = state if state is not None else c_void_p()
        return self("fmi2DeSerializeFMUstate", raw(blob), len(blob), byref(st)), st


DEFAULT = object()  # "the valid argument" in Host.instantiate


class Host:
    """The loaded library, the interface and the message store."""

    def __init__(self, so: str, md_path: Path, variables_md: Path):
        self.model = Model(md_path, variables_md)
        self.resource_uri = (Path(md_path).parent / "resources").as_uri().encode()
        self.lib = ctypes.CDLL(so)
        self.f = {}
        for name, (res, args) in SIGNATURES.items():
            fn = getattr(self.lib, name)
            fn.restype = res
            fn.argtypes = args
            self.f[name] = fn
        self.logs: dict[int, list] = {}
        self._logger = LOGGER(self._log)  # kept alive with the host
        libc = ctypes.CDLL(None)
        self._calloc = ctypes.cast(libc.calloc, c_void_p).value
        self._free = ctypes.cast(libc.free, c_void_p).value
        self._env = 1000
        self._live: list[Instance] = []
        self._cache: dict = {}

    def _log(self, env, _name, status, category, message):
        self.logs.setdefault(env or 0, []).append(
            (status, (category or b"").decode("utf-8", "replace"),
             (message or b"").decode("utf-8", "replace"))
        )

    def callbacks(self, logger=True):
        self._env += 1
        cb = Callbacks()
        cb.logger = self._logger if logger else LOGGER()
        cb.allocateMemory, cb.freeMemory = self._calloc, self._free
        cb.componentEnvironment = self._env
        self.logs[self._env] = []
        return cb

    def instantiate(self, name=b"misuse", fmu_type=CO_SIMULATION, guid=DEFAULT, resource=DEFAULT,
                    cb=None, visible=0, logging_on=1, logger=True):
        """fmi2Instantiate with valid arguments but those given (None is
        NULL; cb=False passes NULL callbacks); returns (component pointer
        or None, callbacks)."""
        cb = cb if cb is not None else self.callbacks(logger)
        c = self.f["fmi2Instantiate"](
            name, fmu_type, self.model.guid.encode() if guid is DEFAULT else guid,
            self.resource_uri if resource is DEFAULT else resource,
            byref(cb) if cb is not False else None, visible, logging_on)
        return c, cb

    def new(self, logging_on=1, logger=True, **kw):
        """A live instance, freed when the case ends."""
        c, cb = self.instantiate(logging_on=logging_on, logger=logger, **kw)
        check(c, f"fmi2Instantiate returned NULL for valid arguments: {self.logs.get(cb.componentEnvironment)}")
        inst = Instance(self, c, cb.componentEnvironment, cb, logger)
        self._live.append(inst)
        return inst

    def adopt(self, c, cb, logger=True):
        inst = Instance(self, c, cb.componentEnvironment, cb, logger)
        self._live.append(inst)
        return inst

    def end_case(self):
        """Free every instance of the case (the FMU frees its FMU states)."""
        live, self._live = self._live, []
        for inst in live:
            self.f["fmi2FreeInstance"](inst.c)
        self.logs.clear()
        if HEAP:
            HEAP[0].release()

    def valid_blob(self):
        """Serialized FMU state of an instance after one 1 s step (the
        default parameters, tether.segments = 4 for a short blob)."""
        if "blob" not in self._cache:
            inst = self.new()
            inst.initialize(self.model.roles["small"](2))
            check(inst.step(1.0) == OK, inst.text())
            self._cache["blob"] = inst.serialize(inst.get_state())
        return self._cache["blob"]


# --------------------------------------------------------------------------
# The cases
# --------------------------------------------------------------------------


def _value_tokens(message, name):
    """The values printed after `name = ` in a message, as floats."""
    out = []
    for tok in re.findall(re.escape(name) + r" = ([^\s;,]+)", message):
        t = tok.lower()
        if t in ("true", "false"):
            out.append(1.0 if t == "true" else 0.0)
            continue
        try:
            out.append(float(t))
        except ValueError:
            pass
    return out


def _same(a, b):
    return (math.isnan(a) and math.isnan(b)) or a == b


def expect_named_value(inst, status, want, name, value, allowed):
    """An error for variable `name`: status `want` and a message naming the
    variable, the value (as printed by the FMU, compared as numbers) and
    the documented allowed range `allowed`."""
    inst.expect(status, want, name)
    msgs = [m for m in inst.messages(status) if name in m]
    hit = [m for m in msgs if any(_same(x, float(value)) for x in _value_tokens(m, name))]
    check(hit, f"no message names {name} = {value!r}:\n{inst.text()}")
    hit = [m for m in hit if allowed in m]
    check(hit, f"no message with {name} = {value!r} names the allowed range {allowed}:\n{inst.text()}")


class Cases:
    """Builds the named cases for a model description (no library needed)."""

    def __init__(self, model: Model):
        self.m = model
        self.cases: dict[str, callable] = {}
        for gen in (self.gen_state, self.gen_null_component, self.gen_null_args, self.gen_nvr_zero,
                    self.gen_value_references, self.gen_causality, self.gen_parameter_values, self.gen_relations,
                    self.gen_input_values, self.gen_step, self.gen_experiment, self.gen_instantiate,
                    self.gen_debug_logging, self.gen_fmu_state, self.gen_life_cycle, self.gen_status_kinds):
            gen()
        if os.environ.get("MISUSE_SELFTEST"):  # the runner's own test: a crash, a hang, a failure
            self.add("self-test/segfault", lambda h: ctypes.string_at(0))
            self.add("self-test/hang", lambda h: time.sleep(3600))
            self.add("self-test/failed", lambda h: check(False, "deliberately failed"))

    def add(self, name, fn):
        assert name not in self.cases, name
        self.cases[name] = fn

    def vr(self, name):
        return self.m.vars[name]["vr"]

    # -- a valid call of each function ---------------------------------------
    def valid_call(self, h, inst, fn, state):
        """Call `fn` with valid arguments for an instance in `state`;
        returns the status."""
        vr = self.vr
        if fn == "fmi2SetDebugLogging":
            return inst(fn, 1, 0, None)
        if fn == "fmi2SetupExperiment":
            return inst(fn, 0, 0.0, 0.0, 0, 0.0)
        if fn in ("fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
                  "fmi2Reset", "fmi2CancelStep"):
            return inst(fn)
        if fn.startswith("fmi2Get") and fn[7:] in ("Real", "Integer", "Boolean", "String"):
            r = self.m.roles
            var = {"Real": r["fixed_real"], "Integer": r["int_param"], "Boolean": r["bool_param"]}.get(fn[7:])
            if var is None:
                return inst(fn, None, 0, None)
            out = hbuf(ELEM[fn[7:]])
            return inst(fn, vrs(vr(var)), 1, out)
        if fn == "fmi2SetReal":
            return inst(fn, vrs(vr(self.m.roles["real_in"])), 1, arr(c_double, [0.0]))
        if fn in ("fmi2SetInteger", "fmi2SetBoolean"):
            r = self.m.roles
            var, x = (r["int_param"], r["int_value"]) if fn == "fmi2SetInteger" else (r["bool_param"], 0)
            if state == "StepComplete":  # no input or tunable variable of this type
                return inst(fn, None, 0, None)
            return inst(fn, vrs(vr(var)), 1, arr(c_int, [x]))
        if fn == "fmi2SetString":
            return inst(fn, None, 0, None)
        if fn == "fmi2GetFMUstate":
            st = c_void_p()
            return inst(fn, byref(st))
        if fn in ("fmi2SetFMUstate", "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize",
                  "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate"):
            st = inst.get_state()
            if fn == "fmi2SetFMUstate":
                return inst(fn, st)
            if fn == "fmi2FreeFMUstate":
                return inst(fn, byref(st))
            n = c_size_t()
            if fn == "fmi2SerializedFMUstateSize":
                return inst(fn, st, byref(n))
            blob = inst.serialize(st)
            if fn == "fmi2SerializeFMUstate":
                buf = raw_zeroed(len(blob))
                return inst(fn, st, buf, len(blob))
            return inst.deserialize(blob)[0]
        if fn == "fmi2GetDirectionalDerivative":
            out = hbuf(c_double)
            return inst(fn, vrs(vr(self.m.roles["real_out"])), 1, vrs(vr(self.m.roles["real_in"])), 1,
                        arr(c_double, [1.0]), out)
        if fn == "fmi2SetRealInputDerivatives":
            return inst(fn, vrs(vr(self.m.roles["real_in"])), 1, arr(c_int, [1]), arr(c_double, [0.0]))
        if fn == "fmi2GetRealOutputDerivatives":
            out = hbuf(c_double)
            return inst(fn, vrs(vr(self.m.roles["real_out"])), 1, arr(c_int, [1]), out)
        if fn == "fmi2DoStep":
            return inst(fn, inst.t, 1.0, 1)
        if fn.startswith("fmi2Get") and fn.endswith("Status"):
            kind = {"fmi2GetStatus": DO_STEP_STATUS, "fmi2GetRealStatus": LAST_SUCCESSFUL_TIME,
                    "fmi2GetIntegerStatus": DO_STEP_STATUS, "fmi2GetBooleanStatus": TERMINATED,
                    "fmi2GetStringStatus": PENDING_STATUS}[fn]
            out = hbuf({"fmi2GetRealStatus": c_double, "fmi2GetStringStatus": c_char_p}.get(fn, c_int))
            return inst(fn, kind, out)
        raise ValueError(fn)

    # -- state machine ---------------------------------------------------------
    def gen_state(self):
        """Every function in every reachable state: where the standard
        forbids it, fmi2Error and a message naming the function (and the
        state); where it allows it, a valid call does what it documents."""
        for fn in ALLOWED:
            for state in STATES:
                self.add(f"state/{fn}@{state}", lambda h, fn=fn, state=state: self._state_case(h, fn, state))

    def _state_case(self, h, fn, state):
        inst = h.new()
        inst.to_state(state)
        st = self.valid_call(h, inst, fn, state)
        if state not in ALLOWED[fn]:
            words = (fn,) if fn in UNSUPPORTED else (fn, state)
            inst.expect(st, ERROR, *words, fn=fn)
        elif fn in UNSUPPORTED:
            inst.expect(st, ERROR, fn, "not supported", fn=fn)
        else:
            want = ALLOWED_RESULT.get(fn, OK)
            inst.expect(st, want, fn, fn=fn)
            if fn == "fmi2Reset":  # the instance is as new
                inst.initialize()
                check(inst.step(1.0) == OK, f"step after fmi2Reset in {state}: {inst.text()}")

    # -- NULL and bogus component pointers -------------------------------------
    def _call_with_component(self, h, fn, c):
        """Call `fn` on component `c` with otherwise valid (non-NULL)
        arguments; the component is never a live instance here."""
        one_vr = vrs(self.vr(self.m.roles["real_out"]))
        real, integer, string = hbuf(c_double), hbuf(c_int), hbuf(c_char_p)
        st = c_void_p()
        size = c_size_t()
        buf = raw_zeroed(64)
        cat = arr(c_char_p, [b"logEvents"])
        args = {
            "fmi2SetDebugLogging": (1, 1, cat),
            "fmi2SetupExperiment": (0, 0.0, 0.0, 0, 0.0),
            "fmi2GetReal": (one_vr, 1, real), "fmi2GetInteger": (one_vr, 1, integer),
            "fmi2GetBoolean": (one_vr, 1, integer), "fmi2GetString": (one_vr, 1, string),
            "fmi2SetReal": (one_vr, 1, real), "fmi2SetInteger": (one_vr, 1, integer),
            "fmi2SetBoolean": (one_vr, 1, integer), "fmi2SetString": (one_vr, 1, arr(c_char_p, [b"x"])),
            "fmi2GetFMUstate": (byref(st),), "fmi2SetFMUstate": (buf,),
            "fmi2FreeFMUstate": (byref(c_void_p(ctypes.addressof(buf))),),
            "fmi2SerializedFMUstateSize": (buf, byref(size)), "fmi2SerializeFMUstate": (buf, buf, 64),
            "fmi2DeSerializeFMUstate": (buf, 64, byref(st)),
            "fmi2GetDirectionalDerivative": (one_vr, 1, one_vr, 1, real, real),
            "fmi2SetRealInputDerivatives": (one_vr, 1, integer, real),
            "fmi2GetRealOutputDerivatives": (one_vr, 1, integer, real),
            "fmi2DoStep": (0.0, 1.0, 1),
            "fmi2GetStatus": (0, integer), "fmi2GetRealStatus": (2, real), "fmi2GetIntegerStatus": (0, integer),
            "fmi2GetBooleanStatus": (3, integer), "fmi2GetStringStatus": (1, string),
        }.get(fn, ())
        return h.f[fn](c, *args)

    def gen_null_component(self):
        """NULL, a zero-filled buffer and a misaligned pointer as the
        component: fmi2Error from every function (no logger to tell),
        fmi2FreeInstance ignores them."""
        for fn in ALLOWED:
            self.add(f"null-component/{fn}", lambda h, fn=fn: self._bogus_component(h, fn, "null"))
            self.add(f"bogus-component/{fn}@zeros", lambda h, fn=fn: self._bogus_component(h, fn, "zeros"))
            self.add(f"bogus-component/{fn}@misaligned", lambda h, fn=fn: self._bogus_component(h, fn, "misaligned"))
        for kind in ("null", "zeros", "misaligned"):
            self.add(f"{'null' if kind == 'null' else 'bogus'}-component/fmi2FreeInstance@{kind}",
                     lambda h, kind=kind: self._bogus_free(h, kind))

    @staticmethod
    def _bogus_pointer(kind, keep):
        if kind == "null":
            return None
        buf = raw_zeroed(4096)
        keep.append(buf)
        return ctypes.addressof(buf) + (3 if kind == "misaligned" else 0)

    def _bogus_component(self, h, fn, kind):
        keep = []
        st = self._call_with_component(h, fn, self._bogus_pointer(kind, keep))
        check(st == ERROR, f"{fn} on a {kind} component returned {STATUS_NAMES[st] if 0 <= st < 6 else st}")

    def _bogus_free(self, h, kind):
        keep = []
        h.f["fmi2FreeInstance"](self._bogus_pointer(kind, keep))
        check(all(b == 0 for b in keep[0].raw) if keep else True, "fmi2FreeInstance wrote into a bogus component")

    # -- NULL arguments ---------------------------------------------------------
    def gen_null_args(self):
        """NULL in every pointer argument of every function (with a count
        that makes it a real array): fmi2Error and a message naming the
        function, or the documented fmi2OK where NULL is allowed."""
        r = self.m.roles
        real_out = {"Real": r["real_out"], "Integer": r["int_out"], "Boolean": r["bool_out"], "String": None}
        settable = {"Real": r["real_in"], "Integer": r["int_param"], "Boolean": r["bool_param"], "String": None}
        for t in TYPES:
            for op, table, state in (("Get", real_out, "StepComplete"), ("Set", settable, "Instantiated")):
                fn = f"fmi2{op}{t}"
                name = table[t]
                for which in ("vr", "value", "both"):
                    self.add(f"null-args/{fn}@{which}",
                             lambda h, fn=fn, name=name, which=which, t=t, state=state:
                             self._null_array(h, fn, name, which, t, state))
        self.add("null-args/fmi2SetString@element", self._null_string_element)
        for fn, kind in (("fmi2GetStatus", DO_STEP_STATUS), ("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME),
                         ("fmi2GetIntegerStatus", DO_STEP_STATUS), ("fmi2GetBooleanStatus", TERMINATED),
                         ("fmi2GetStringStatus", PENDING_STATUS)):
            self.add(f"null-args/{fn}@value", lambda h, fn=fn, kind=kind: self._null_status(h, fn, kind))
        for which in ("categories", "element"):
            self.add(f"null-args/fmi2SetDebugLogging@{which}", lambda h, which=which: self._null_categories(h, which))
        self.add("null-args/fmi2GetFMUstate@FMUstate", lambda h: self._null_state(h, "get"))
        self.add("null-args/fmi2SetFMUstate@FMUstate", lambda h: self._null_state(h, "set"))
        self.add("null-args/fmi2FreeFMUstate@FMUstate", lambda h: self._null_state(h, "free"))
        self.add("null-args/fmi2FreeFMUstate@*FMUstate", lambda h: self._null_state(h, "free*"))
        self.add("null-args/fmi2SerializedFMUstateSize@FMUstate", lambda h: self._null_state(h, "size-state"))
        self.add("null-args/fmi2SerializedFMUstateSize@size", lambda h: self._null_state(h, "size-size"))
        self.add("null-args/fmi2SerializeFMUstate@FMUstate", lambda h: self._null_state(h, "ser-state"))
        self.add("null-args/fmi2SerializeFMUstate@buffer", lambda h: self._null_state(h, "ser-buf"))
        self.add("null-args/fmi2DeSerializeFMUstate@buffer", lambda h: self._null_state(h, "de-buf"))
        self.add("null-args/fmi2DeSerializeFMUstate@FMUstate", lambda h: self._null_state(h, "de-state"))
        for fn in ("fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives"):
            self.add(f"null-args/{fn}@all", lambda h, fn=fn: self._null_derivatives(h, fn))
        for what in ("instanceName", "fmuGUID", "functions"):
            self.add(f"null-args/fmi2Instantiate@{what}", lambda h, what=what: self._null_instantiate(h, what))
        self.add("null-args/fmi2Instantiate@fmuResourceLocation", lambda h: self._instantiate_ok(h, resource=None))
        for field in ("logger", "allocateMemory+freeMemory", "all"):
            self.add(f"null-args/fmi2Instantiate@callbacks.{field}",
                     lambda h, field=field: self._null_callback(h, field))

    def _null_array(self, h, fn, name, which, t, state):
        inst = h.new()
        inst.to_state(state)
        ref = self.vr(name) if name else self.vr(self.m.roles["real_out"])
        vr_arg = None if which in ("vr", "both") else vrs(ref)
        val_arg = None if which in ("value", "both") else hbuf(ELEM[t])
        st = inst(fn, vr_arg, 1, val_arg)
        inst.expect(st, ERROR, fn, "NULL", fn=fn)

    def _null_string_element(self, h):
        inst = h.new()
        st = inst("fmi2SetString", vrs(self.vr(self.m.roles["real_out"])), 1, (c_char_p * 1)(None))
        inst.expect(st, ERROR, "fmi2SetString", fn="fmi2SetString")

    def _null_status(self, h, fn, kind):
        inst = h.new()
        inst.to_state("StepComplete")
        st = inst(fn, kind, None)
        inst.expect(st, ERROR, fn, "NULL", fn=fn)

    def _null_categories(self, h, which):
        inst = h.new()
        cats = None if which == "categories" else arr(c_char_p, [b"logEvents", None])
        st = inst("fmi2SetDebugLogging", 1, 2, cats)
        inst.expect(st, ERROR, "fmi2SetDebugLogging", "NULL", fn="fmi2SetDebugLogging")

    def _null_state(self, h, what):
        inst = h.new()
        inst.to_state("StepComplete")
        good = inst.get_state()
        n = c_size_t()
        if what == "get":
            st, fn, want = inst("fmi2GetFMUstate", None), "fmi2GetFMUstate", ERROR
        elif what == "set":
            st, fn, want = inst("fmi2SetFMUstate", None), "fmi2SetFMUstate", ERROR
        elif what == "free":  # FMI 2.0: a NULL FMUstate is ignored
            st, fn, want = inst("fmi2FreeFMUstate", None), "fmi2FreeFMUstate", OK
        elif what == "free*":
            st, fn, want = inst("fmi2FreeFMUstate", byref(c_void_p())), "fmi2FreeFMUstate", OK
        elif what == "size-state":
            st, fn, want = inst("fmi2SerializedFMUstateSize", None, byref(n)), "fmi2SerializedFMUstateSize", ERROR
        elif what == "size-size":
            st, fn, want = inst("fmi2SerializedFMUstateSize", good, None), "fmi2SerializedFMUstateSize", ERROR
        elif what == "ser-state":
            buf = raw_zeroed(1 << 16)
            st, fn, want = inst("fmi2SerializeFMUstate", None, buf, 1 << 16), "fmi2SerializeFMUstate", ERROR
        elif what == "ser-buf":
            inst.must("fmi2SerializedFMUstateSize", good, byref(n))
            st, fn, want = inst("fmi2SerializeFMUstate", good, None, n.value), "fmi2SerializeFMUstate", ERROR
        elif what == "de-buf":
            fn, want = "fmi2DeSerializeFMUstate", ERROR
            st = inst(fn, None, 100, byref(c_void_p()))
        elif what == "de-state":
            blob = inst.serialize(good)
            st, fn, want = inst("fmi2DeSerializeFMUstate", raw(blob), len(blob), None), "fmi2DeSerializeFMUstate", ERROR
        else:
            raise ValueError(what)
        inst.expect(st, want, fn, fn=fn)
        check(inst("fmi2SetFMUstate", good) == OK, f"the instance's own state no longer restores: {inst.text()}")

    def _null_derivatives(self, h, fn):
        inst = h.new()
        inst.to_state("StepComplete")
        args = (None, 1, None, 1, None, None) if fn == "fmi2GetDirectionalDerivative" else (None, 1, None, None)
        st = inst(fn, *args)
        inst.expect(st, ERROR, fn, fn=fn)

    def _null_instantiate(self, h, what):
        cb = h.callbacks()
        kw = {"instanceName": {"name": None}, "fmuGUID": {"guid": None}, "functions": {"cb": False}}[what]
        if what != "functions":
            kw["cb"] = cb
        c, _ = h.instantiate(**kw)
        if c:
            h.f["fmi2FreeInstance"](c)
        check(not c, f"fmi2Instantiate with a NULL {what} returned an instance")
        if what != "functions":  # with no callbacks there is no logger
            msgs = [m for s, _, m in h.logs.get(cb.componentEnvironment, []) if s == ERROR]
            check(any(what in m and "fmi2Instantiate" in m for m in msgs), f"no message names {what}: {msgs}")

    def _instantiate_ok(self, h, warn=None, **kw):
        """fmi2Instantiate must succeed (the FMU needs no resources), log
        `warn` as a warning when given, and the instance must run."""
        c, cb = h.instantiate(**kw)
        check(c, f"fmi2Instantiate returned NULL: {h.logs.get(cb.componentEnvironment)}")
        inst = h.adopt(c, cb)
        if warn:
            msgs = [m for s, _, m in h.logs.get(cb.componentEnvironment, []) if s == WARNING]
            check(any(all(w.lower() in m.lower() for w in warn) for m in msgs),
                  f"no warning names {warn}: {h.logs.get(cb.componentEnvironment)}")
        inst.initialize()
        check(inst.step(1.0) == OK, inst.text())

    def _null_callback(self, h, field):
        """One callback function NULL (or all): the FMU never allocates
        through the host and tolerates having no logger."""
        cb = h.callbacks(logger=field == "allocateMemory+freeMemory")
        if field != "logger":
            cb.allocateMemory = cb.freeMemory = None
        c, _ = h.instantiate(cb=cb)
        check(c, "fmi2Instantiate with NULL callback functions returned NULL")
        inst = h.adopt(c, cb, logger=field == "allocateMemory+freeMemory")
        # errors and a discard without a logger must not crash
        check(inst("fmi2DoStep", 0.0, 1.0, 1) == ERROR, "fmi2DoStep in Instantiated")
        roles = self.m.roles
        inst.initialize(roles["fail_init"])
        check(inst.set(roles["fixed_real"], 1.0) == ERROR, "set a fixed parameter after initialization")
        check(inst.step(1.0) == OK, "first step")
        for k, x in roles["fail_set"].items():
            check(inst.set(k, x) == OK, f"set {k}")
        check(inst.step(1.0) == DISCARD, "no discard")

    # -- nvr = 0 ---------------------------------------------------------------
    def gen_nvr_zero(self):
        """nvr = 0 with NULL arrays is allowed: fmi2OK in every state where
        the call is allowed."""
        for t in TYPES:
            for op in ("Get", "Set"):
                fn = f"fmi2{op}{t}"
                for state in STATES:
                    if state in ALLOWED[fn]:
                        self.add(f"nvr0/{fn}@{state}", lambda h, fn=fn, state=state: self._nvr0(h, fn, state))

    def _nvr0(self, h, fn, state):
        inst = h.new()
        inst.to_state(state)
        inst.expect(inst(fn, None, 0, None), OK, fn=fn)

    # -- value references ------------------------------------------------------
    def gen_value_references(self):
        """Unknown value references, references of another type and a
        mixed array, for get and set of each type: fmi2Error naming the
        function and the reference; a set changes nothing."""
        m = self.m
        unknown = [("0", 0), ("max+1", m.max_vr + 1), ("99", 99), ("uint-max", 2**32 - 1)]
        r = self.m.roles
        other = {"Real": r["int_out"], "Integer": r["real_out"], "Boolean": r["fixed_real"], "String": r["real_out"]}
        for t in TYPES:
            for op in ("Get", "Set"):
                fn = f"fmi2{op}{t}"
                state = "StepComplete" if op == "Get" else "Instantiated"
                for label, ref in unknown:
                    self.add(f"vr/{fn}@unknown-{label}",
                             lambda h, fn=fn, ref=ref, t=t, state=state: self._bad_vr(h, fn, t, [ref], state, str(ref)))
                self.add(f"vr/{fn}@wrong-type",
                         lambda h, fn=fn, t=t, state=state:
                         self._bad_vr(h, fn, t, [self.vr(other[t])], state, other[t]))
                valid = {"Get": {"Real": r["real_out"], "Integer": r["int_out"], "Boolean": r["bool_out"]},
                         "Set": {"Real": r["real_in"], "Integer": r["int_param"], "Boolean": r["bool_param"]}}[op].get(t)
                if valid:
                    self.add(f"vr/{fn}@valid-then-unknown",
                             lambda h, fn=fn, t=t, state=state, valid=valid:
                             self._bad_vr(h, fn, t, [self.vr(valid), m.max_vr + 7], state, str(m.max_vr + 7), valid))
        self.add("vr/fmi2GetString@huge-nvr", lambda h: self._huge_nvr(h, "fmi2GetString"))
        self.add("vr/fmi2GetReal@huge-nvr", lambda h: self._huge_nvr(h, "fmi2GetReal"))
        self.add("vr/fmi2SetReal@huge-nvr", lambda h: self._huge_nvr(h, "fmi2SetReal"))

    def _bad_vr(self, h, fn, t, refs, state, word, valid=None):
        inst = h.new()
        inst.to_state(state)
        if t == "String":
            values = arr(c_char_p, ([b"x"] * len(refs)))
        elif t == "Real":
            values = arr(c_double, ([0.5] * len(refs)))
        else:
            values = arr(c_int, ([1] * len(refs)))
        st = inst(fn, vrs(*refs), len(refs), values)
        inst.expect(st, ERROR, fn, word, fn=fn)
        if valid and fn.startswith("fmi2Set"):  # nothing was set
            inst.must("fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0)
            inst.must("fmi2EnterInitializationMode")
            st, after = inst.get(valid)
            start = start_value(self.m.vars[valid])
            check(st == OK and after == start, f"a rejected {fn} changed {valid} from {start} to {after}")

    def _huge_nvr(self, h, fn):
        inst = h.new()
        inst.to_state("StepComplete")
        t = fn[7:]
        st = inst(fn, vrs(self.vr(self.m.roles["real_out"])), SIZE_MAX, hbuf(ELEM[t]))
        inst.expect(st, ERROR, fn, fn=fn)

    # -- causality and variability ---------------------------------------------
    def gen_causality(self):
        """Outputs can never be set; fixed parameters not after
        initialization: fmi2Error naming the variable. Every parameter can
        be set to its start value before initialization; inputs and the
        tunable parameter also at a communication point (controls)."""
        for v in self.m.of("output"):
            for state in ("Instantiated", "InitializationMode", "StepComplete"):
                self.add(f"causality/set-output:{v['name']}@{state}",
                         lambda h, v=v, state=state: self._set_var(h, v, state, ERROR))
        for v in self.m.of("parameter"):
            if v["variability"] == "fixed":
                for state in ("StepComplete",):
                    self.add(f"causality/set-fixed:{v['name']}@{state}",
                             lambda h, v=v, state=state: self._set_var(h, v, state, ERROR))
            else:
                self.add(f"causality/set-tunable:{v['name']}@StepComplete",
                         lambda h, v=v: self._set_var(h, v, "StepComplete", OK))
            self.add(f"causality/set-parameter:{v['name']}@InitializationMode",
                     lambda h, v=v: self._set_var(h, v, "InitializationMode", OK))
        for v in self.m.of("input"):
            self.add(f"causality/set-input:{v['name']}@StepComplete",
                     lambda h, v=v: self._set_var(h, v, "StepComplete", OK))

    def _set_var(self, h, v, state, want):
        inst = h.new()
        inst.to_state(state)
        st = inst.set(v["name"], start_value(v))
        fn = SETTER[v["type"]]
        inst.expect(st, want, fn, v["name"], state, fn=fn) if want == ERROR else inst.expect(st, want, fn=fn)
        if want == ERROR and state == "StepComplete":
            check(inst.step(1.0) == OK, f"the instance is unusable after a refused set: {inst.text()}")

    # -- bad values of parameters and inputs -----------------------------------
    @staticmethod
    def _context(name):
        """Settings that make a parameter matter (rigid bodies, tension reel,
        uniform gravity, drag)."""
        if name.startswith(("endA.inertia", "endA.attachment", "endA.initialRate")):
            return {"endA.rigid": 1}
        if name.startswith(("endB.inertia", "endB.attachment", "endB.initialRate")):
            return {"endB.rigid": 1}
        if name == "reel.inertia":
            return {"reel.mode": 2}
        if name == "gravity.g":
            return {"gravity.model": 2}
        if name in ("tether.dragCoefficient", "tether.diameter", "endA.dragCoefficient",
                    "endA.dragArea", "endB.dragCoefficient", "endB.dragArea"):
            return {"atmosphere.model": 2}
        return {}

    def parameter_values(self, v):
        """(label, value, in_range) for a parameter: non-finite, huge,
        zero, negative, just outside each bound, the bounds themselves and
        the smallest value just inside an open bound."""
        rng = self.m.ranges.get(v["name"], "")
        t = v["type"]
        if t == "Boolean":
            return [("2", 2, True), ("-1", -1, True), ("int-max", INT_MAX, True)]
        iv = parse_interval(rng)
        assert iv, f"no supported range for {v['name']} in docs/variables.md: {rng!r}"
        lo_b, lo, hi, hi_b = iv
        if t in ("Integer", "Enumeration"):
            vals = {"0": 0, "-1": -1, "int-max": INT_MAX, "int-min": INT_MIN,
                    "below-min": int(lo) - 1, "above-max": int(hi) + 1, "min": int(lo), "max": int(hi)}
            return _dedupe([(k, x, in_interval(float(x), iv)) for k, x in vals.items()])
        vals = {"nan": math.nan, "+inf": math.inf, "-inf": -math.inf, "1e300": 1e300, "-1e300": -1e300,
                "0": 0.0, "-1": -1.0, "tiny": 5e-324, "-tiny": -5e-324, "1e-300": 1e-300}
        vals["below-min"] = lo if lo_b == "(" else math.nextafter(lo, -math.inf)
        vals["above-max"] = hi if hi_b == ")" else math.nextafter(hi, math.inf)
        vals["min-inside"] = math.nextafter(lo, math.inf) if lo_b == "(" else lo
        vals["max-inside"] = math.nextafter(hi, -math.inf) if hi_b == ")" else hi
        return _dedupe([(k, x, in_interval(x, iv)) for k, x in vals.items()])

    def gen_parameter_values(self):
        """Every parameter with non-finite, huge, zero, negative and
        boundary values, set before initialization: a value outside the
        documented range gives fmi2Error at the set or at
        fmi2ExitInitializationMode with a message naming the variable, the
        value and the range, after which the instance resets and runs; a
        value inside it initializes to finite outputs (or is refused, with a
        message, by a relation between parameters) and steps."""
        for v in self.m.of("parameter"):
            if v["type"] == "String":
                for label, x in (("empty", ""), ("control-character", "a\nb"), ("too-long", "x" * 5000),
                                 ("unwritable", "/nonexistent-misuse-dir/model.mat")):
                    self.add(f"param/{v['name']}={label}", lambda h, v=v, x=x: self._string_value(h, v, x))
                continue
            for label, x, inside in self.parameter_values(v):
                self.add(f"param/{v['name']}={label}",
                         lambda h, v=v, x=x, inside=inside: self._param_value(h, v, x, inside, "Instantiated"))
            if v["type"] == "Real":  # also in initialization mode
                self.add(f"param/{v['name']}=nan@InitializationMode",
                         lambda h, v=v: self._param_value(h, v, math.nan, False, "InitializationMode"))

    def _string_value(self, h, v, x):
        """A String parameter: printable text up to 4096 bytes is taken at
        the set; longer text or a control character is refused there with
        fmi2Error naming the variable; a value the model cannot use (a file
        that cannot be written) is refused at fmi2ExitInitializationMode,
        named, after which the instance resets and runs."""
        inst = h.new()
        name = v["name"]
        inst.must("fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0)
        st = inst.set(name, x)
        if len(x) > 4096 or any(ord(c) < 32 for c in x):
            inst.expect(st, ERROR, name, fn="fmi2SetString")
            check(any(name in m for m in inst.messages(ERROR)), inst.text())
            return
        inst.expect(st, OK, fn="fmi2SetString")
        inst.must("fmi2EnterInitializationMode")
        st = inst("fmi2ExitInitializationMode")
        if x:
            inst.expect(st, ERROR, name, fn="fmi2ExitInitializationMode")
            check(any(name in m and x in m for m in inst.messages(ERROR)), inst.text())
            inst.must("fmi2Reset")
            inst.initialize()
        else:
            inst.expect(st, OK, fn="fmi2ExitInitializationMode")
        check(inst.step(1.0) == OK, inst.text())

    def _param_value(self, h, v, x, inside, state):
        inst = h.new()
        name, rng = v["name"], self.m.ranges[v["name"]]
        inst.must("fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0)
        context = self._context(name) if inside else {}
        for k, y in context.items():
            check(inst.set(k, y) == OK, inst.text())
        if state == "InitializationMode":
            inst.must("fmi2EnterInitializationMode")
        st = inst.set(name, x)
        fn = SETTER[v["type"]]
        if inside:
            inst.expect(st, OK, fn=fn)
            if state == "Instantiated":
                inst.must("fmi2EnterInitializationMode")
            st = inst("fmi2ExitInitializationMode")
            if st == ERROR:  # refused by a relation between parameters: named
                group = name.rsplit(".", 1)[0] + "."  # endA.inertia.xx = 1e7, .yy = ...
                named = [m for m in inst.messages(ERROR)
                         if name in m or (group in m and "." + name.rsplit(".", 1)[1] + " = " in m)]
                check(named, f"fmi2ExitInitializationMode refused {name} = {x!r} without naming it:\n{inst.text()}")
                return
            inst.expect(st, OK, fn="fmi2ExitInitializationMode")
            inst.assert_finite_outputs("after initialization")
            if name == "tether.segments" and x > 1000:
                return  # 0.01 s with 100 000 segments takes seconds: initialization only
            st = inst.step(0.01)
            inst.expect(st, (OK, DISCARD), fn="fmi2DoStep")
            if st == OK:
                inst.assert_finite_outputs("after a step")
            return
        if st == ERROR:
            expect_named_value(inst, st, ERROR, name, x, rng)
        else:
            inst.expect(st, OK, fn=fn)
            if state == "Instantiated":
                inst.must("fmi2EnterInitializationMode")
            st = inst("fmi2ExitInitializationMode")
            expect_named_value(inst, st, ERROR, name, x, rng)
            # the instance is in state Error: parameters stay readable, and
            # fmi2Reset makes it usable again
            check(inst.get(name)[0] == OK, f"parameter {name} not readable in state Error")
            inst.must("fmi2Reset")
            inst.initialize()
            check(inst.step(1.0) == OK, inst.text())

    def gen_relations(self):
        """Parameters valid one by one but not together: fmi2Error at
        fmi2ExitInitializationMode with a message naming the variables
        involved and their values; the instance then resets and runs
        (Tether's relations; the controller has none)."""
        if not self.m.roles["relations"]:
            return
        for label, values, words in (
            ("below-surface:low-orbit", {"orbit.altitude": 50.0},
             ["planet surface", "orbit.altitude = 50 m", "tether.length = 20000 m"]),
            ("below-surface:deployed-down", {"init.deployUp": 0, "tether.length": 1e6, "endB.mass": 1e6},
             ["planet surface", "tether.length = 1000000 m", "endB.mass = 1000000 kg"]),
            ("below-surface:heavy-soft-tether", {"tether.linearDensity": 1e4},
             ["planet surface", "tether.linearDensity = 10000", "tether.EA = 100000", "stretched"]),
            ("reel.segmentLength:too-short", {"reel.segmentLength": 1e-3}, ["reel.segmentLength = 1e-3", "allowed"]),
            ("endA:rigid-and-fixed", {"endA.rigid": 1, "endA.fixed": 1}, ["endA.rigid = true", "endA.fixed = true"]),
            ("endB.inertia:triangle", {"endB.rigid": 1, "endB.inertia.zz": 1000.0},
             ["endB.inertia.xx = 125", ".zz = 1000", "I3 <= I1 + I2"]),
            ("endB.inertia:not-positive-definite", {"endB.rigid": 1, "endB.inertia.xy": 200.0},
             ["endB.inertia.xx = 125", ".xy = 200", "positive definite"]),
            ("orbit:not-finite-frame", {"orbit.eccentricity": math.nextafter(1.0, 0.0)},
             ["orbit.eccentricity = 0.9999999999999999"]),
        ):
            self.add(f"relation/{label}", lambda h, values=values, words=words: self._relation(h, values, words))

    def _relation(self, h, values, words):
        inst = h.new()
        inst.must("fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0)
        for k, x in values.items():
            check(inst.set(k, x) == OK, f"set {k} = {x}: {inst.text()}")
        inst.must("fmi2EnterInitializationMode")
        st = inst("fmi2ExitInitializationMode")
        inst.expect(st, ERROR, "fmi2ExitInitializationMode", *words, fn="fmi2ExitInitializationMode")
        inst.must("fmi2Reset")
        inst.initialize()
        check(inst.step(1.0) == OK, inst.text())

    def gen_input_values(self):
        """Every input with non-finite, huge, zero, negative and boundary
        values, before initialization (the initial state depends on them)
        and at a communication point: a value outside the documented range
        gives fmi2Error naming the input, the value and the range, and
        changes nothing; one inside initializes to finite outputs and steps
        to fmi2OK with finite outputs or to fmi2Discard with a message."""
        for v in self.m.of("input"):
            iv = parse_interval(self.m.ranges[v["name"]])
            assert iv, f"no supported range for {v['name']} in docs/variables.md"
            lo_b, lo, hi, hi_b = iv
            values = [("nan", math.nan), ("+inf", math.inf), ("-inf", -math.inf), ("1e300", 1e300),
                      ("-1e300", -1e300), ("0", 0.0), ("-1", -1.0),
                      ("below-min", lo if lo_b == "(" else math.nextafter(lo, -math.inf)),
                      ("above-max", hi if hi_b == ")" else math.nextafter(hi, math.inf)),
                      ("min", lo), ("max", hi)]
            for label, x, inside in _dedupe([(k, x, in_interval(x, iv)) for k, x in values]):
                for state in ("Instantiated", "StepComplete"):
                    self.add(f"input/{v['name']}={label}@{state}",
                             lambda h, v=v, x=x, inside=inside, state=state:
                             self._input_value(h, v, x, inside, state))

    def _input_value(self, h, v, x, inside, state):
        inst = h.new()
        name, allowed = v["name"], self.m.ranges[v["name"]]
        inst.to_state(state)
        st = inst.set(name, x)
        if not inside:
            expect_named_value(inst, st, ERROR, name, x, allowed)
            if state == "Instantiated":
                inst.initialize()
            check(inst.get(name) == (OK, 0.0), f"the refused value changed {name}: {inst.get(name)}")
            check(inst.step(1.0) == OK, f"step after a refused input: {inst.text()}")
            return
        inst.expect(st, OK, fn="fmi2SetReal")
        if state == "Instantiated":
            inst.initialize()
            inst.assert_finite_outputs(f"after initialization with {name} = {x!r}")
        st = inst.step(1.0)
        inst.expect(st, (OK, DISCARD), fn="fmi2DoStep")
        if st == OK:
            inst.assert_finite_outputs(f"after a step with {name} = {x!r}")

    # -- fmi2DoStep --------------------------------------------------------------
    def gen_step(self):
        """Communication step sizes that are not positive, not finite or
        absurdly long; a communication point that is not the FMU's time; a
        step past the stop time of fmi2SetupExperiment."""
        for label, hh in (("0", 0.0), ("-0", -0.0), ("-1", -1.0), ("nan", math.nan), ("+inf", math.inf),
                          ("-inf", -math.inf), ("-1e300", -1e300), ("1e300", 1e300), ("1e20", 1e20)):
            self.add(f"step/h={label}", lambda h, hh=hh: self._bad_step(h, hh, None, "communicationStepSize"))
        self.add("step/h=5e-324", lambda h: self._tiny_step(h))
        for label, dt in (("+1", 1.0), ("-1", -1.0), ("+1e-6", 1e-6), ("nan", math.nan), ("+inf", math.inf),
                          ("-inf", -math.inf)):
            self.add(f"step/t=now{label}", lambda h, dt=dt: self._bad_step(h, 1.0, dt, "currentCommunicationPoint"))
        self.add("step/t=now+1e-12", lambda h: self._near_time(h))
        for label, args in (("past", (5.0, [10.0], ERROR)), ("exactly-then-past", (10.0, [10.0, 1.0], ERROR)),
                            ("stop=start", (0.0, [1.0], ERROR)), ("within-1e-9", (10.0, [10.0 * (1 + 1e-10)], OK)),
                            ("two-steps-to-stop", (10.0, [4.0, 6.0], OK))):
            self.add(f"step/stopTime:{label}", lambda h, args=args: self._stop_time(h, *args))
        self.add("step/after-discard", self._after_discard)

    def _bad_step(self, h, hh, dt, word):
        inst = h.new()
        inst.to_state("StepComplete")
        t = inst.t if dt is None else inst.t + dt
        st = inst("fmi2DoStep", t, hh, 1)
        inst.expect(st, ERROR, "fmi2DoStep", word, fn="fmi2DoStep")
        check(inst.step(1.0) == OK, f"the instance is unusable after a refused step: {inst.text()}")
        inst.assert_finite_outputs("after a step")

    def _tiny_step(self, h):
        """A step too short to change the time would be a silent no-op."""
        inst = h.new()
        inst.to_state("StepComplete")
        st = inst("fmi2DoStep", inst.t, 5e-324, 1)
        inst.expect(st, ERROR, "fmi2DoStep", "resolution", fn="fmi2DoStep")
        check(inst.step(1.0) == OK, inst.text())

    def _near_time(self, h):
        inst = h.new()
        inst.to_state("StepComplete")
        st = inst("fmi2DoStep", inst.t + 1e-12, 1.0, 1)
        inst.expect(st, OK, fn="fmi2DoStep")

    def _stop_time(self, h, stop, steps, last_want):
        inst = h.new()
        inst.initialize(stop=stop)
        for i, hh in enumerate(steps):
            st = inst.step(hh)
            want = last_want if i == len(steps) - 1 else OK
            if want == ERROR:
                inst.expect(st, ERROR, "fmi2DoStep", "stopTime", fn="fmi2DoStep")
            else:
                inst.expect(st, OK, fn="fmi2DoStep")
        if last_want == ERROR:  # still usable: a step up to the stop time
            rest = stop - inst.t
            if rest > 0:
                check(inst.step(rest) == OK, f"step to the stop time after a refused step: {inst.text()}")

    def _after_discard(self, h):
        inst = h.new()
        inst.to_state("StepFailed")
        st = inst.step(1.0)
        inst.expect(st, ERROR, "fmi2DoStep", "StepFailed", fn="fmi2DoStep")
        out = hbuf(c_int)
        check(inst("fmi2GetBooleanStatus", TERMINATED, out) == OK and out[0] == 1, "fmi2Terminated after a discard")
        inst.must("fmi2Terminate")

    # -- fmi2SetupExperiment ----------------------------------------------------
    def gen_experiment(self):
        """Tolerances, start and stop times that are not numbers, not
        positive or inconsistent: fmi2Error naming the argument."""
        for label, (tol, start, stop, word) in {
            "tol=nan": (math.nan, 0.0, None, "tolerance"), "tol=-1": (-1.0, 0.0, None, "tolerance"),
            "tol=0": (0.0, 0.0, None, "tolerance"), "tol=+inf": (math.inf, 0.0, None, "tolerance"),
            "start=nan": (None, math.nan, None, "startTime"), "start=+inf": (None, math.inf, None, "startTime"),
            "start=-inf": (None, -math.inf, None, "startTime"), "stop=nan": (None, 0.0, math.nan, "stopTime"),
            "stop<start": (None, 10.0, 1.0, "stopTime"), "stop=-inf": (None, 0.0, -math.inf, "stopTime"),
        }.items():
            self.add(f"experiment/{label}", lambda h, a=(tol, start, stop, word): self._bad_experiment(h, *a))
        for label, start in (("start=1e300", 1e300), ("start=-1e300", -1e300), ("start=1.7e9", 1.7e9)):
            self.add(f"experiment/{label}", lambda h, start=start: self._far_start(h, start))
        self.add("experiment/tol=1e-300", lambda h: self._odd_tolerance(h, 1e-300))
        self.add("experiment/tol=1e300", lambda h: self._odd_tolerance(h, 1e300))

    def _bad_experiment(self, h, tol, start, stop, word):
        inst = h.new()
        st = inst.setup(tol, start, stop)
        inst.expect(st, ERROR, "fmi2SetupExperiment", word, fn="fmi2SetupExperiment")
        inst.initialize()  # a valid experiment is still accepted
        check(inst.step(1.0) == OK, inst.text())

    def _far_start(self, h, start):
        """Any finite start time is accepted (epochs such as Unix time are
        fine); at 1e300 s a step of 1 s is below the time's resolution."""
        inst = h.new()
        check(inst.setup(None, start) == OK, inst.text())
        inst.must("fmi2EnterInitializationMode")
        inst.must("fmi2ExitInitializationMode")
        st = inst.step(1.0)
        if abs(start) > 1e20:
            inst.expect(st, ERROR, "fmi2DoStep", "resolution", fn="fmi2DoStep")
        else:
            inst.expect(st, OK, fn="fmi2DoStep")
            inst.assert_finite_outputs("after a step")

    def _odd_tolerance(self, h, tol):
        inst = h.new()
        check(inst.setup(tol) == OK, inst.text())
        inst.must("fmi2EnterInitializationMode")
        st = inst("fmi2ExitInitializationMode")
        inst.expect(st, OK, fn="fmi2ExitInitializationMode")
        check(any("tolerance" in m for m in inst.messages(WARNING)),
              f"no warning about the clamped tolerance: {inst.text()}")
        check(inst.step(1.0) == OK, inst.text())

    # -- fmi2Instantiate ----------------------------------------------------------
    def gen_instantiate(self):
        """A wrong GUID or FMU type gives NULL and a message; resource
        locations: the FMU needs no resources, so any location (NULL, empty,
        missing folder) gives a working instance, and one that is not a
        local file URI also a warning that names it."""
        guid = self.m.guid
        for label, g in (("empty", b""), ("zeros", b"{00000000-0000-0000-0000-000000000000}"),
                         ("one-char", (guid[:-2] + ("0" if guid[-2] != "0" else "1") + guid[-1]).encode()),
                         ("prefix", guid[:-1].encode()), ("longer", (guid + "x").encode()),
                         ("printf", b"%s%n%s%n#1"), ("long", b"{" + b"a" * 100000 + b"}"),
                         ("not-utf8", b"\xff\xfe{guid}")):
            self.add(f"instantiate/guid:{label}", lambda h, g=g: self._bad_instantiate(h, guid=g, word="GUID"))
        for label, t in (("ModelExchange", MODEL_EXCHANGE), ("2", 2), ("-1", -1), ("int-max", INT_MAX)):
            self.add(f"instantiate/fmuType:{label}",
                     lambda h, t=t: self._bad_instantiate(h, fmu_type=t, word="fmuType"))
        for label, uri, warn in (
            ("empty", b"", None), ("missing-folder", b"file:///nonexistent/tether-misuse/resources", None),
            ("file-localhost", b"file://localhost/tmp/", None), ("file-one-slash", b"file:/tmp", None),
            ("garbage", b"garbage", ["resource location"]),
            ("http", b"http://example.com/resources", ["resource location"]),
            ("other-host", b"file://otherhost/share/resources", ["resource location"]),
            ("relative", b"file:resources", ["resource location"]),
            ("bad-percent", b"file:///tmp/a%zz", ["resource location"]),
            ("percent-printf", b"%s%n%x", ["resource location"]), ("long", b"file:///" + b"a/" * 50000, None),
        ):
            self.add(f"instantiate/resource:{label}",
                     lambda h, uri=uri, warn=warn: self._instantiate_ok(h, resource=uri, warn=warn))
        self.add("instantiate/name:empty", lambda h: self._instantiate_ok(h, name=b""))
        self.add("instantiate/name:printf", lambda h: self._instantiate_ok(h, name=b"%s%n%s"))
        self.add("instantiate/visible+loggingOn=7", lambda h: self._instantiate_ok(h, visible=1, logging_on=7))
        self.add("instantiate/escaped-message", self._escaped_message)
        self.add("instantiate/many-instances", self._many_instances)

    def _bad_instantiate(self, h, word, **kw):
        c, cb = h.instantiate(**kw)
        if c:
            h.f["fmi2FreeInstance"](c)
        check(not c, f"fmi2Instantiate({kw}) returned an instance")
        msgs = [m for s, _, m in h.logs.get(cb.componentEnvironment, []) if s == ERROR]
        check(any("fmi2Instantiate" in m and word.lower() in m.lower() for m in msgs),
              f"no message names {word}: {msgs}")

    def _escaped_message(self, h):
        """A GUID holding printf conversions comes back escaped (the host
        runs vsnprintf on the message): every % doubled."""
        c, cb = h.instantiate(guid=b"%s%n%d#")
        check(not c, "a wrong GUID was accepted")
        msgs = [m for s, _, m in h.logs.get(cb.componentEnvironment, []) if s == ERROR]
        check(msgs and all(re.fullmatch(r"(?:[^%]|%%)*", m) for m in msgs), f"unescaped %: {msgs}")
        check(any("%%s%%n%%d##" in m for m in msgs), f"the received GUID is not quoted escaped: {msgs}")

    def _many_instances(self, h):
        insts = [h.new(logging_on=0) for _ in range(20)]
        for i, inst in enumerate(insts):
            inst.initialize(self.m.roles["small"](i))
        for inst in insts:
            check(inst.step(1.0) == OK, inst.text())

    # -- fmi2SetDebugLogging -----------------------------------------------------
    def gen_debug_logging(self):
        for label, cats, want in (
            ("unknown", [b"noSuchCategory"], ERROR), ("empty-string", [b""], ERROR),
            ("known-and-unknown", [b"logEvents", b"nope"], ERROR), ("printf", [b"%s%n"], ERROR),
            ("known", [b"logEvents", b"logSolver"], OK), ("status", [b"logStatusError"], OK),
        ):
            for on in (0, 1):
                self.add(f"debug-logging/{label}@on={on}",
                         lambda h, cats=cats, want=want, on=on: self._debug(h, cats, want, on))
        self.add("debug-logging/n=SIZE_MAX,NULL", lambda h: self._debug_huge(h))

    def _debug(self, h, cats, want, on):
        inst = h.new(logging_on=0)
        st = inst("fmi2SetDebugLogging", on, len(cats), arr(c_char_p, cats))
        if want == ERROR:
            inst.expect(st, ERROR, "fmi2SetDebugLogging", "unknown log category", fn="fmi2SetDebugLogging")
        else:
            inst.expect(st, OK, fn="fmi2SetDebugLogging")
        # errors still reach the host, unless it switched their category off
        silenced = on == 0 and want == OK and b"logStatusError" in cats
        st = inst("fmi2DoStep", 0.0, 1.0, 1)
        check(st == ERROR and bool(inst.messages(ERROR)) != silenced, f"errors logged wrongly: {inst.text()}")

    def _debug_huge(self, h):
        inst = h.new()
        st = inst("fmi2SetDebugLogging", 1, SIZE_MAX, None)
        inst.expect(st, ERROR, "fmi2SetDebugLogging", fn="fmi2SetDebugLogging")

    # -- FMU states ----------------------------------------------------------------
    def gen_fmu_state(self):
        """Serialized FMU states that are not what the FMU wrote: wrong
        sizes, random bytes, truncations, bit flips at every header byte and
        at sampled data bytes (rejected by the checksum), the same changes
        behind a recomputed checksum (rejected by the field checks and the
        model's loader), another layout version or GUID; handles that are
        not live states of the instance."""
        hdr = StateLayout.GUID + len(self.m.guid) + 8  # the frame ends with the payload length
        for label in ("0", "1", "7", "8", "12", "header-1", "header", "total-1", "total+1", "2total"):
            self.add(f"fmu-state/size={label}", lambda h, label=label: self._blob_case(h, "size", label))
        for seed in range(4):
            self.add(f"fmu-state/random#{seed}", lambda h, seed=seed: self._blob_case(h, "random", seed))
        for i in range(hdr):
            self.add(f"fmu-state/header-flip@{i}", lambda h, i=i: self._blob_case(h, "flip", i))
            self.add(f"fmu-state/truncated@{i}", lambda h, i=i: self._blob_case(h, "truncate", i))
        for k in range(BODY_SAMPLES):
            self.add(f"fmu-state/body-flip@{k}/{BODY_SAMPLES}", lambda h, k=k: self._blob_case(h, "body-flip", k))
        for k in range(SEALED_CHUNKS):
            self.add(f"fmu-state/sealed-body-flips@{k}/{SEALED_CHUNKS}", lambda h, k=k: self._sealed_flips(h, k))
        for k in range(8):
            self.add(f"fmu-state/sealed-body-truncated@{k}/8", lambda h, k=k: self._blob_case(h, "sealed-cut", k))
        self.add("fmu-state/checksum-flip", lambda h: self._blob_case(h, "checksum", 0))
        for label in ("version=0", "version=1", "version=next", "version=max", "guid-char", "guid-len+1",
                      "guid-len-1", "guid-len=max", "payload-len+1", "payload-len-1", "payload-len=max",
                      "state=StepCanceled", "state=Fatal", "state=9", "terminated=2", "experiment=2",
                      "tolerance-flag=2", "time=nan", "time=inf", "last-time=nan", "tolerance=nan",
                      "tolerance=-1", "start=nan", "stop<start", "model-initialized=2", "model-empty", "magic",
                      "trailing-byte"):
            self.add(f"fmu-state/sealed:{label}", lambda h, label=label: self._blob_case(h, "sealed", label))
        for label in ("set-foreign", "free-foreign", "size-foreign", "get-into-foreign", "set-freed",
                      "free-twice", "serialize-freed", "deserialize-into-freed", "set-bogus",
                      "serialize-small-buffer", "serialize-zero-buffer", "deserialize-into-own",
                      "get-into-own", "deserialize-SIZE_MAX", "state-survives-reset", "free-after-reset",
                      "deserialize-invalid-into-own"):
            self.add(f"fmu-state/handle:{label}", lambda h, label=label: self._handle_case(h, label))

    def _blob_case(self, h, kind, arg):
        blob = h.valid_blob()
        lay = StateLayout(blob)
        total, hdr, plen = len(blob), lay.header_len, lay.payload_len
        body = lambda k: hdr + (k * plen) // BODY_SAMPLES  # noqa: E731
        if kind == "size":
            n = {"header-1": hdr - 1, "header": hdr, "total-1": total - 1, "total+1": total + 1,
                 "2total": 2 * total}.get(arg)
            n = int(arg) if n is None else n
            bad = (blob * 3)[:n]
        elif kind == "random":
            import random
            rnd = random.Random(arg)
            bad = bytes(rnd.randrange(256) for _ in range(len(blob)))
            if arg == 0:  # random bytes behind the right magic
                bad = blob[:8] + bad[8:]
        elif kind in ("flip", "body-flip", "checksum"):
            i = {"flip": arg, "checksum": total - 1}.get(kind)
            i = body(arg) if i is None else i
            b = bytearray(blob)
            b[i] ^= 0xFF
            bad = bytes(b)
        elif kind == "truncate":
            bad = blob[:arg]
        elif kind == "sealed-cut":
            cut = (arg * plen) // 8
            payload = blob[lay.payload:lay.payload + cut]
            bad = reseal(blob[:lay.payload_len_at] + struct.pack("<Q", cut) + payload + b"\0" * 8)
        elif kind == "sealed":
            bad = _sealed_variant(blob, lay, arg)
        else:
            raise ValueError(kind)
        inst = h.new()
        inst.to_state("StepComplete")
        st, state = inst.deserialize(bad)
        inst.expect(st, ERROR, "fmi2DeSerializeFMUstate", fn="fmi2DeSerializeFMUstate")
        check(not state.value, "a rejected fmi2DeSerializeFMUstate returned a state")
        check(inst.step(1.0) == OK, f"the instance is unusable after a rejected state: {inst.text()}")

    def _sealed_flips(self, h, k):
        """Bit 6 flipped in every byte of chunk k of the model data, behind a
        recomputed checksum: the model's loader sees it. Rejected with a
        message, or (the bit was in a number) a valid state that restores
        and steps to fmi2OK with finite outputs, or to fmi2Discard or
        fmi2Error with a message; never a crash, a hang or an fmi2Fatal."""
        blob = h.valid_blob()
        lay = StateLayout(blob)
        lo = lay.payload + (k * lay.payload_len) // SEALED_CHUNKS
        hi = lay.payload + ((k + 1) * lay.payload_len) // SEALED_CHUNKS
        inst = h.new()
        inst.to_state("StepComplete")
        home = inst.get_state()
        for i in range(lo, hi):
            b = bytearray(blob)
            b[i] ^= 0x40
            bad = reseal(bytes(b))
            where = f"model-data byte {i - lay.payload} of {lay.payload_len}"
            st, state = inst.deserialize(bad)
            if st == ERROR:
                inst.expect(st, ERROR, "fmi2DeSerializeFMUstate", fn=f"fmi2DeSerializeFMUstate ({where})")
                check(not state.value, f"a rejected state was returned ({where})")
                continue
            inst.expect(st, OK, fn=f"fmi2DeSerializeFMUstate ({where})")
            st = inst("fmi2SetFMUstate", state)
            inst.expect(st, (OK, ERROR), fn=f"fmi2SetFMUstate ({where})")
            if st == OK:
                inst.t = struct.unpack_from("<d", bad, lay.TIME)[0]
                st = inst.step(1.0)
                inst.expect(st, (OK, DISCARD, ERROR), fn=f"fmi2DoStep ({where})")
                if st == OK:
                    inst.assert_finite_outputs(f"after restoring {where} and a step")
            inst.must("fmi2FreeFMUstate", byref(state))
            inst.must("fmi2SetFMUstate", home)  # back to a sound state for the next byte

    def _handle_case(self, h, label):
        a, b = h.new(), h.new()
        a.to_state("StepComplete")
        b.to_state("StepComplete")
        sa, sb = a.get_state(), b.get_state()
        n = c_size_t()
        if label == "set-foreign":
            a.expect(a("fmi2SetFMUstate", sb), ERROR, "fmi2SetFMUstate", fn="fmi2SetFMUstate")
        elif label == "free-foreign":
            a.expect(a("fmi2FreeFMUstate", byref(c_void_p(sb.value))), ERROR, "fmi2FreeFMUstate")
            b.must("fmi2SetFMUstate", sb)  # still B's
        elif label == "size-foreign":
            a.expect(a("fmi2SerializedFMUstateSize", sb, byref(n)), ERROR, "fmi2SerializedFMUstateSize")
        elif label == "get-into-foreign":
            a.expect(a("fmi2GetFMUstate", byref(c_void_p(sb.value))), ERROR, "fmi2GetFMUstate")
        elif label in ("set-freed", "free-twice", "serialize-freed", "deserialize-into-freed"):
            stale = sa.value
            a.must("fmi2FreeFMUstate", byref(sa))
            check(sa.value is None, "fmi2FreeFMUstate did not set *FMUstate to NULL")
            if label == "set-freed":
                a.expect(a("fmi2SetFMUstate", stale), ERROR, "fmi2SetFMUstate")
            elif label == "free-twice":
                a.expect(a("fmi2FreeFMUstate", byref(c_void_p(stale))), ERROR, "fmi2FreeFMUstate")
            elif label == "serialize-freed":
                buf = raw_zeroed(1 << 16)
                a.expect(a("fmi2SerializeFMUstate", stale, buf, 1 << 16), ERROR, "fmi2SerializeFMUstate")
            else:
                blob = b.serialize(sb)
                st, _ = a.deserialize(blob, c_void_p(stale))
                a.expect(st, ERROR, "fmi2DeSerializeFMUstate")
        elif label == "set-bogus":
            buf = raw_zeroed(b"FMI2SBOX" + b"\0" * 56)
            a.expect(a("fmi2SetFMUstate", ctypes.addressof(buf)), ERROR, "fmi2SetFMUstate")
        elif label in ("serialize-small-buffer", "serialize-zero-buffer"):
            a.must("fmi2SerializedFMUstateSize", sa, byref(n))
            size = n.value - 1 if label == "serialize-small-buffer" else 0
            buf = raw_zeroed(max(1, size))
            a.expect(a("fmi2SerializeFMUstate", sa, buf, size), ERROR, "fmi2SerializeFMUstate", "small")
        elif label == "deserialize-into-own":  # overwrites the host's state: allowed
            blob = b.serialize(sb)
            st, _ = a.deserialize(blob, sa)
            a.expect(st, OK)
            a.must("fmi2SetFMUstate", sa)
        elif label == "get-into-own":
            a.step(1.0)
            a.must("fmi2GetFMUstate", byref(sa))
            a.must("fmi2SetFMUstate", sa)
            out = hbuf(c_double)
            a.must("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME, out)
            check(out[0] == 2.0, f"the reused state holds time {out[0]}, not 2")
        elif label == "deserialize-invalid-into-own":  # a rejected state leaves the host's one alone
            blob = a.serialize(sa)
            st, _ = a.deserialize(blob[:-1], sa)
            a.expect(st, ERROR, "fmi2DeSerializeFMUstate")
            a.must("fmi2SetFMUstate", sa)
            check(a.step(1.0, t=1.0) == OK, a.text())
        elif label == "deserialize-SIZE_MAX":
            buf = raw_zeroed(64)
            st = a("fmi2DeSerializeFMUstate", buf, SIZE_MAX, byref(c_void_p()))
            a.expect(st, ERROR, "fmi2DeSerializeFMUstate")
        elif label == "state-survives-reset":
            a.must("fmi2Reset")
            a.must("fmi2SetFMUstate", sa)
            check(a.step(1.0, t=1.0) == OK, a.text())
        elif label == "free-after-reset":
            a.must("fmi2Reset")
            a.must("fmi2FreeFMUstate", byref(sa))
        else:
            raise ValueError(label)

    # -- status kinds ------------------------------------------------------------------
    def gen_status_kinds(self):
        """fmi2StatusKind values that do not exist (or that a function does
        not answer): fmi2Discard, 'not available', with a message naming the
        function and the kind; the output is left alone."""
        answered = {"fmi2GetStatus": DO_STEP_STATUS, "fmi2GetRealStatus": LAST_SUCCESSFUL_TIME,
                    "fmi2GetBooleanStatus": TERMINATED}
        for fn in ("fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus",
                   "fmi2GetStringStatus"):
            for label, kind in (("-1", -1), ("4", 4), ("99", 99), ("int-max", INT_MAX), ("int-min", INT_MIN),
                                ("other-kinds", None)):
                if kind is None:
                    for k in range(4):
                        if answered.get(fn) != k:
                            self.add(f"status-kind/{fn}@{k}", lambda h, fn=fn, k=k: self._status_kind(h, fn, k))
                    continue
                self.add(f"status-kind/{fn}@{label}", lambda h, fn=fn, kind=kind: self._status_kind(h, fn, kind))

    def _status_kind(self, h, fn, kind):
        inst = h.new()
        inst.to_state("StepComplete")
        ctype = {"fmi2GetRealStatus": c_double, "fmi2GetStringStatus": c_char_p}.get(fn, c_int)
        out = hbuf(ctype)
        marker = {c_double: -7.5, c_int: -7, c_char_p: None}[ctype]
        out[0] = marker
        st = inst(fn, kind, out)
        inst.expect(st, DISCARD, fn, str(kind), fn=fn)
        check(out[0] == marker, f"{fn} wrote {out[0]!r} for an unavailable status kind")

    # -- life cycle ------------------------------------------------------------------
    def gen_life_cycle(self):
        """Sequences around the state machine that hosts get wrong."""
        for label in ("terminate-twice", "enter-twice", "exit-twice", "setup-after-enter",
                      "reset-then-reuse-thrice", "free-in-init-mode", "get-after-terminate",
                      "types-platform", "version", "set-after-terminate", "restore-after-error",
                      "step-after-terminate-restore"):
            self.add(f"life-cycle/{label}", lambda h, label=label: self._life(h, label))

    def _life(self, h, label):
        if label == "types-platform":
            check(h.f["fmi2GetTypesPlatform"]() == b"default", "fmi2GetTypesPlatform")
            return
        if label == "version":
            check(h.f["fmi2GetVersion"]() == b"2.0", "fmi2GetVersion")
            return
        inst = h.new()
        if label == "terminate-twice":
            inst.to_state("Terminated")
            inst.expect(inst("fmi2Terminate"), ERROR, "fmi2Terminate", "Terminated")
        elif label == "enter-twice":
            inst.to_state("InitializationMode")
            inst.expect(inst("fmi2EnterInitializationMode"), ERROR, "fmi2EnterInitializationMode")
        elif label == "exit-twice":
            inst.to_state("StepComplete")
            inst.expect(inst("fmi2ExitInitializationMode"), ERROR, "fmi2ExitInitializationMode")
        elif label == "setup-after-enter":
            inst.to_state("InitializationMode")
            inst.expect(inst.setup(), ERROR, "fmi2SetupExperiment", "InitializationMode")
        elif label == "reset-then-reuse-thrice":
            for _ in range(3):
                inst.initialize(self.m.roles["small"](1))
                check(inst.step(1.0) == OK, inst.text())
                inst.must("fmi2Reset")
        elif label == "free-in-init-mode":
            inst.to_state("InitializationMode")
        elif label == "get-after-terminate":
            inst.to_state("Terminated")
            inst.assert_finite_outputs("after fmi2Terminate")
        elif label == "set-after-terminate":
            inst.to_state("Terminated")
            inst.expect(inst.set(self.m.roles["real_in"], 1.0), ERROR, "fmi2SetReal", "Terminated")
        elif label == "restore-after-error":
            inst.to_state("InitializationMode")
            st = inst.get_state()
            inst.must("fmi2ExitInitializationMode")  # valid parameters: fine
            inst.must("fmi2Reset")
            inst.to_state("Error")
            inst.must("fmi2SetFMUstate", st)  # back to a sound initialization mode
            inst.must("fmi2ExitInitializationMode")
            check(inst.step(1.0, t=0.0) == OK, inst.text())
        elif label == "step-after-terminate-restore":
            inst.to_state("StepComplete")
            st = inst.get_state()
            inst.must("fmi2Terminate")
            inst.must("fmi2SetFMUstate", st)
            check(inst.step(1.0, t=1.0) == OK, inst.text())
        else:
            raise ValueError(label)


def _dedupe(values):
    """Drop repeated values (keeping the first label); NaN kept once."""
    seen, out = [], []
    for label, x, inside in values:
        if not any(_same(float(x), float(y)) and math.copysign(1, x) == math.copysign(1, y) for y in seen):
            seen.append(x)
            out.append((label, x, inside))
    return out


def _sealed_variant(blob, lay, label):
    b = bytearray(blob)

    def put(fmt, at, *v):
        struct.pack_into(fmt, b, at, *v)

    def face(**changes):  # the payload with face fields changed, resealed
        f = dict(lay.face)
        if f["experiment"] != 1 and any(k in changes for k in ("tolerance", "start", "stop", "tolerance_flag")):
            f.update(experiment=1, tolerance_flag=0, start=0.0, stop_flag=0)
        f.update(changes)
        return lay.with_payload(StateLayout.encode_face(f))

    if label.startswith("version="):
        # version=next: the layout after this build's (read from the state itself).
        current = struct.unpack_from("<I", b, lay.VERSION)[0]
        put("<I", lay.VERSION, {"version=0": 0, "version=1": 1, "version=next": current + 1,
                                "version=max": 2**32 - 1}[label])
    elif label == "guid-char":
        g = lay.GUID + lay.guid_len // 2
        b[g] = ord("0") if b[g] != ord("0") else ord("1")
    elif label.startswith("guid-len"):
        put("<Q", lay.GUID_LEN, {"guid-len+1": lay.guid_len + 1, "guid-len-1": lay.guid_len - 1,
                                  "guid-len=max": 2**64 - 1}[label])
    elif label.startswith("payload-len"):
        put("<Q", lay.payload_len_at, {"payload-len+1": lay.payload_len + 1, "payload-len-1": lay.payload_len - 1,
                                       "payload-len=max": 2**64 - 1}[label])
    elif label.startswith("state="):
        b[lay.STATE] = {"state=StepCanceled": 4, "state=Fatal": 7, "state=9": 9}[label]
    elif label == "terminated=2":
        b[lay.TERMINATED] = 2
    elif label == "experiment=2":
        b[lay.EXPERIMENT] = 2
    elif label == "tolerance-flag=2":
        return face(tolerance_flag=2)
    elif label in ("time=nan", "time=inf"):
        put("<d", lay.TIME, math.nan if label == "time=nan" else math.inf)
    elif label == "last-time=nan":
        put("<d", lay.LAST_TIME, math.nan)
    elif label.startswith("tolerance="):
        return face(tolerance_flag=1, tolerance=math.nan if label == "tolerance=nan" else -1.0)
    elif label == "start=nan":
        return face(start=math.nan)
    elif label == "stop<start":
        return face(start=10.0, stop_flag=1, stop=1.0)
    elif label == "model-initialized=2":  # the component's first byte: a Boolean
        f = dict(lay.face)
        f["rest"] = bytes([2]) + f["rest"][1:]
        return lay.with_payload(StateLayout.encode_face(f))
    elif label == "model-empty":
        f = dict(lay.face)
        f["rest"] = b""
        return lay.with_payload(StateLayout.encode_face(f))
    elif label == "magic":
        b[0:8] = b"FMI2STAX"
    elif label == "trailing-byte":
        return reseal(bytes(b[:-8]) + b"\0" + b"\0" * 8)
    else:
        raise ValueError(label)
    return reseal(bytes(b))


# --------------------------------------------------------------------------
# Worker
# --------------------------------------------------------------------------


def main(argv, host_class=None, cases_class=None):
    """The worker: runs the cases of CASE_FILE from START on with a host
    of `host_class` (default Host) and the cases of `cases_class` (default
    Cases); misuse_host3.py passes its FMI 3.0 ones."""
    host_class, cases_class = host_class or Host, cases_class or Cases
    so, md, variables_md, case_file, start = argv[1], Path(argv[2]), Path(argv[3]), argv[4], int(argv[5])
    names = Path(case_file).read_text().split("\n")
    names = [n for n in names if n]
    faulthandler.enable()  # a crash prints the Python stack (the case) to stderr
    HEAP.append(_Heap())
    host = host_class(so, md, variables_md)
    cases = cases_class(host.model).cases
    out = sys.stdout
    for name in names[start:]:
        out.write(json.dumps({"begin": name}) + "\n")
        out.flush()
        ok, detail, t0 = True, "", time.perf_counter()
        try:
            fn = cases.get(name)
            if fn is None:
                raise Failed(f"unknown case {name!r}")
            fn(host)
        except Failed as exc:
            ok, detail = False, str(exc)[-4000:]
        except Exception:  # a bug of the case itself, reported as a failure
            ok, detail = False, traceback.format_exc()[-4000:]
        finally:
            try:
                host.end_case()
            except Exception:
                ok, detail = False, detail + "\nfreeing the instances failed: " + traceback.format_exc()[-2000:]
        seconds = round(time.perf_counter() - t0, 4)
        out.write(json.dumps({"case": name, "ok": ok, "detail": detail, "seconds": seconds}) + "\n")
        out.flush()
    out.write(json.dumps({"done": True}) + "\n")
    out.flush()


if __name__ == "__main__":
    main(sys.argv)
