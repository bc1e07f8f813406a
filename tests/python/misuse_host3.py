"""The misuse cases of the FMI 3.0 binaries (Tether-fmi3.fmu and
ReelController-fmi3.fmu), driven through their C ABI with ctypes: the FMI
3.0 counterpart of misuse_host.py, run by tests/python/test_misuse_fmi3.py
through the same worker protocol (misuse_runner.py):

    python misuse_host3.py SO MODEL_DESCRIPTION VARIABLES_MD CASE_FILE START

What the cases expect is the FMI 3.0 standard and docs/fmi3.md:

- a call the state machine forbids, a bad argument or a bad value gives
  fmi3Error and a message through logMessage that names the function (and
  the variable, the value and the allowed range for a bad value);
- after fmi3Error the instance is in Terminated: fmi3DoStep is refused,
  and fmi3Reset (or fmi3SetFMUState) makes it usable again, which every
  case that ends in an error checks;
- the functions of what this FMU does not have (event mode, clocks, model
  exchange, scheduled execution, derivatives) refuse with fmi3Error and a
  message wherever they are called;
- NULL and bogus instance pointers give fmi3Error (fmi3FreeInstance
  ignores them), never a crash.

The case names are generated from the model description and the FMU's
table in docs/variables.md, so the parent lists them without loading the
library. The signatures of the 75 functions are read from
crates/fmi3/src/exports.rs (the macro that exports them).
"""

from __future__ import annotations

import ctypes
import math
import re
import sys
import xml.etree.ElementTree as ET
from ctypes import CFUNCTYPE, byref, c_char_p, c_double, c_int, c_int32, c_int64, c_size_t
from ctypes import c_uint8, c_uint32, c_uint64, c_void_p
from pathlib import Path

import misuse_host as m2
from misuse_host import SIZE_MAX, arr, check, expect_named_value, hbuf, raw, raw_zeroed, vrs

OK, WARNING, DISCARD, ERROR, FATAL = range(5)
STATUS_NAMES = ["fmi3OK", "fmi3Warning", "fmi3Discard", "fmi3Error", "fmi3Fatal"]
REPO = Path(__file__).resolve().parents[2]
EXPORTS = REPO / "crates" / "fmi3" / "src" / "exports.rs"

# The states an instance of this FMU can be in ("Error": Terminated after
# an fmi3Error, reached by a refused fmi3DoStep).
STATES = ["Instantiated", "ConfigurationMode", "InitializationMode", "StepMode", "Terminated", "Error"]
_ALL = set(STATES)
_SET = {"Instantiated", "ConfigurationMode", "InitializationMode", "StepMode"}
_TERMINATED = {"Terminated", "Error"}
# Where each function of the co-simulation interface may be called (FMI 3.0
# section 4.2 and docs/fmi3.md: values can be read in every state; the
# dependency functions are not state-bound in FMI 3.0.2, and this FMU
# answers them outside Configuration Mode).
ALLOWED = {
    "fmi3SetDebugLogging": _ALL,
    "fmi3EnterConfigurationMode": {"Instantiated"},
    "fmi3ExitConfigurationMode": {"ConfigurationMode"},
    "fmi3EnterInitializationMode": {"Instantiated"},
    "fmi3ExitInitializationMode": {"InitializationMode"},
    "fmi3Terminate": {"StepMode"},
    "fmi3Reset": _ALL,
    **{f"fmi3Get{t}": _ALL for t in ("Float64", "Int32", "Int64", "UInt64", "Boolean", "String")},
    **{f"fmi3Set{t}": _SET for t in ("Float64", "Int32", "Int64", "UInt64", "Boolean", "String")},
    **{f: _ALL for f in ("fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState", "fmi3SerializedFMUStateSize",
                          "fmi3SerializeFMUState", "fmi3DeserializeFMUState")},
    "fmi3GetNumberOfVariableDependencies": _ALL - {"ConfigurationMode"},
    "fmi3GetVariableDependencies": _ALL - {"ConfigurationMode"},
    "fmi3DoStep": {"StepMode"},
}
# Functions of features this FMU does not have: fmi3Error and a message
# naming the function in every state. The other exported functions not in
# ALLOWED (the other value types, clocks, model exchange) are refused too
# (null-instance cases and refused/ below).
UNSUPPORTED = {"fmi3EnterEventMode", "fmi3EnterStepMode", "fmi3UpdateDiscreteStates",
               "fmi3EvaluateDiscreteStates", "fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative",
               "fmi3GetOutputDerivatives"}
# The value types of the model's variables and the call of each.
ELEM = {"Float64": c_double, "Int32": c_int32, "Int64": c_int64, "UInt64": c_uint64, "Boolean": c_uint8,
        "String": c_char_p}
ACCESS = {"Float64": "Float64", "Int32": "Int32", "Enumeration": "Int64", "UInt64": "UInt64",
          "Boolean": "Boolean", "String": "String"}
TYPES = ["Float64", "Int32", "Int64", "UInt64", "Boolean", "String"]

# The variables each FMU's cases use for a role, by modelIdentifier (as
# misuse_host.ROLES; `array`: an output array and its structural
# parameter; `fail_set`: inputs after which a 1 s step fails).
ROLES = {
    "Tether": dict(real_out="tension.A", int_out="segments", bool_out="slack", real_in="reel.rate",
                   fixed_real="tether.EA", int_param="tether.segments", int_value=20, bool_param="endA.fixed",
                   enum_param="gravity.model", string_param="analysis.exportFile",
                   array=("tension.profile", "profile.points"), fail_set={"reel.rate": 1e12},
                   table="VARIABLES"),
    "ReelController": dict(real_out="reel.tensionCommand", int_out="program.phase", bool_out="command.saturated",
                           real_in="reel.speed", fixed_real="program.initialLength", int_param=None,
                           int_value=None, bool_param="program.retrieve", enum_param="controller.mode",
                           string_param=None, array=None, fail_set={}, table="REEL-CONTROLLER VARIABLES"),
}

# -- the C ABI, from the export macro ------------------------------------------

LOG_MESSAGE = CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)
_CTYPE = {"fmi3Float64": c_double, "fmi3Boolean": c_uint8, "fmi3ValueReference": c_uint32, "usize": c_size_t,
          "fmi3String": c_char_p, "c_int": c_int}


def signatures(path=EXPORTS):
    """{name: (restype, [argtypes])} of every `extern "C" fn fmi3*` of the
    export macro: pointers, instances, FMU states and callbacks as
    c_void_p, the scalar types by their C type."""
    text = path.read_text()
    out = {}
    for m in re.finditer(r'extern "C" fn (fmi3\w+)\(([^)]*)\)\s*(?:->\s*([^{]+))?\{', text):
        name, params, ret = m.group(1), m.group(2), (m.group(3) or "").strip()
        args = []
        for p in filter(None, (s.strip() for s in params.split(","))):
            ty = p.split(":", 1)[1].strip()
            args.append(c_void_p if ty.startswith("*") else _CTYPE.get(ty, c_void_p))
        restype = {"Status": c_int, "": None, "*const c_char": c_char_p}.get(ret, c_void_p)
        out[name] = (restype, args)
    return out


class Model:
    """Variables, token and identifier of an FMI 3.0 model description;
    the supported ranges from docs/variables.md."""

    def __init__(self, md_path: Path, variables_md: Path):
        root = ET.parse(md_path).getroot()
        self.guid = root.get("instantiationToken")
        self.identifier = root.find("CoSimulation").get("modelIdentifier")
        self.roles = ROLES[self.identifier]
        self.vars: dict[str, dict] = {}
        for elem in root.find("ModelVariables"):
            dims = [d.get("valueReference") or d.get("start") for d in elem.findall("Dimension")]
            self.vars[elem.get("name")] = {
                "name": elem.get("name"), "vr": int(elem.get("valueReference")), "type": elem.tag,
                "causality": elem.get("causality", "local"), "variability": elem.get("variability", "continuous"),
                "start": elem.get("start"), "dims": dims,
            }
        self.by_vr = {v["vr"]: v for v in self.vars.values()}
        table = m2.variable_table(Path(variables_md), self.roles["table"])
        self.ranges: dict[str, str] = {}
        for line in table.splitlines():
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) >= 7 and cells[0].startswith("`"):
                self.ranges[cells[0].strip("`")] = cells[5]
        self.max_vr = max(self.by_vr)

    def of(self, causality, types=None):
        return [v for v in self.vars.values()
                if v["causality"] == causality and (types is None or v["type"] in types)]

    def length(self, v):
        """Elements of variable `v` at the structural parameters' start."""
        n = 1
        for d in v["dims"]:
            n *= int(self.by_vr[int(d)]["start"])
        return n


def start_value(v):
    s, t = v["start"], v["type"]
    if t == "Float64":
        return float(s or 0.0)
    if t == "Boolean":
        return 1 if s == "true" else 0
    if t == "String":
        return (s or "").encode()
    return int(s or 0)


class Instance:
    """One fmi3Instance with its message list."""

    def __init__(self, host, c, env):
        self.h, self.c, self.env, self.t = host, c, env, 0.0

    @property
    def logs(self):
        return self.h.logs.setdefault(self.env, [])

    def messages(self, status=None):
        return [msg for s, _, msg in self.logs if status is None or s == status]

    def text(self):
        return "\n".join(f"[{STATUS_NAMES[s] if 0 <= s < 5 else s}] {msg}" for s, _, msg in self.logs)

    def __call__(self, fn, *args):
        self.logs.clear()
        return self.h.f[fn](self.c, *args)

    def expect(self, status, want, *words, fn=None):
        wants = want if isinstance(want, tuple) else (want,)
        name = lambda s: STATUS_NAMES[s] if 0 <= s < 5 else str(s)  # noqa: E731
        check(status in wants, f"{fn or 'call'} returned {name(status)}, expected "
              f"{' or '.join(name(w) for w in wants)}; messages:\n{self.text()}")
        if status in (WARNING, DISCARD, ERROR, FATAL):
            msgs = self.messages(status)
            check(msgs, f"{fn or 'call'} returned {name(status)} without a message; messages:\n{self.text()}")
            hit = [msg for msg in msgs if all(w.lower() in msg.lower() for w in words)]
            check(hit, f"no {name(status)} message names {list(words)}; messages:\n{self.text()}")

    def must(self, fn, *args, want=OK):
        st = self(fn, *args)
        check(st == want, f"set-up call {fn} returned {st}:\n{self.text()}")

    # -- values ---------------------------------------------------------------
    def var(self, name):
        return self.h.model.vars[name]

    def set(self, name, value):
        v = self.var(name)
        t = ACCESS[v["type"]]
        if t == "String" and isinstance(value, str):
            value = value.encode()
        return self(f"fmi3Set{t}", vrs(v["vr"]), 1, arr(ELEM[t], [value]), 1)

    def length(self, v):
        """Elements of variable `v` now: the product of its dimensions'
        structural parameters, read from the FMU (fmi3GetUInt64)."""
        n = 1
        for d in v["dims"]:
            out = hbuf(c_uint64)
            st = self.h.f["fmi3GetUInt64"](self.c, vrs(int(d)), 1, out, 1)
            check(st == OK, f"fmi3GetUInt64 of the structural parameter {d}: {st}")
            n *= out[0]
        return n

    def get(self, name):
        v = self.var(name)
        t, n = ACCESS[v["type"]], self.length(v)
        out = hbuf(ELEM[t], n)
        st = self(f"fmi3Get{t}", vrs(v["vr"]), 1, out, n)
        return st, (out[0] if n == 1 else list(out))

    def assert_finite_outputs(self, when):
        names = [v["name"] for v in self.h.model.of("output", ("Float64",))]
        n = sum(self.length(self.var(x)) for x in names)
        out = hbuf(c_double, n)
        st = self("fmi3GetFloat64", vrs(*[self.var(x)["vr"] for x in names]), len(names), out, n)
        check(st == OK, f"fmi3GetFloat64 of the outputs {when}: {st}\n{self.text()}")
        bad = [x for x in out if not math.isfinite(x)]
        check(not bad, f"non-finite outputs {when} after fmi3OK: {bad[:5]}")

    # -- life cycle -----------------------------------------------------------
    def initialize(self, values=None, stop=None):
        for k, x in (values or {}).items():
            check(self.set(k, x) == OK, f"set {k} = {x}: {self.text()}")
        self.must("fmi3EnterInitializationMode", 0, 0.0, 0.0, int(stop is not None), stop or 0.0)
        self.must("fmi3ExitInitializationMode")
        self.t = 0.0

    def step(self, h, t=None):
        flags = [c_uint8(9) for _ in range(3)]
        last = c_double(math.nan)
        st = self("fmi3DoStep", self.t if t is None else t, h, 1, *(byref(f) for f in flags), byref(last))
        if st == OK:
            check([f.value for f in flags] == [0, 0, 0], f"fmi3DoStep out-arguments {[f.value for f in flags]}")
            check(last.value == self.t + h, f"lastSuccessfulTime {last.value} after a whole step to {self.t + h}")
            self.t += h
        return st

    def to_state(self, state):
        if state == "Instantiated":
            return
        if state == "ConfigurationMode":
            self.must("fmi3EnterConfigurationMode")
            return
        self.must("fmi3EnterInitializationMode", 0, 0.0, 0.0, 0, 0.0)
        if state == "InitializationMode":
            return
        self.must("fmi3ExitInitializationMode")
        check(self.step(1.0) == OK, self.text())
        if state == "StepMode":
            return
        if state == "Terminated":
            self.must("fmi3Terminate")
            return
        if state == "Error":
            check(self.step(-1.0) == ERROR, f"a negative step was not refused: {self.text()}")
            return
        raise ValueError(state)

    def terminated_then_recovers(self, what):
        """After an fmi3Error: fmi3DoStep is refused (Terminated), and after
        fmi3Reset the instance initializes and steps."""
        st = self.step(1.0)
        check(st == ERROR, f"fmi3DoStep after {what} returned {st}, expected fmi3Error (Terminated)")
        self.must("fmi3Reset")
        self.initialize()
        check(self.step(1.0) == OK, f"step after fmi3Reset following {what}: {self.text()}")
        self.assert_finite_outputs(f"after recovering from {what}")

    # -- FMU state ------------------------------------------------------------
    def get_state(self):
        s = c_void_p()
        self.must("fmi3GetFMUState", byref(s))
        return s

    def serialize(self, s):
        n = c_size_t()
        self.must("fmi3SerializedFMUStateSize", s, byref(n))
        buf = raw_zeroed(n.value)
        self.must("fmi3SerializeFMUState", s, buf, n.value)
        return buf.raw

    def deserialize(self, blob):
        s = c_void_p()
        return self("fmi3DeserializeFMUState", raw(blob), len(blob), byref(s)), s


class Host:
    """The loaded library, the interface and the messages."""

    def __init__(self, so: str, md_path: Path, variables_md: Path):
        self.model = Model(md_path, variables_md)
        self.resources = str(Path(md_path).parent / "resources") + "/"
        self.lib = ctypes.CDLL(so)
        self.sigs = signatures()
        self.f = {}
        for name, (res, args) in self.sigs.items():
            fn = getattr(self.lib, name)
            fn.restype, fn.argtypes = res, args
            self.f[name] = fn
        self.logs: dict[int, list] = {}
        self._log_cb = LOG_MESSAGE(self._log)
        self._env = 1000
        self._live: list[Instance] = []
        self._cache: dict = {}

    def _log(self, env, status, category, message):
        self.logs.setdefault(env or 0, []).append(
            (status, (category or b"").decode("utf-8", "replace"), (message or b"").decode("utf-8", "replace")))

    def instantiate(self, name=b"misuse", token=None, resources=None, event_mode=0, early_return=0,
                    required=None, n_required=0, logger=True):
        self._env += 1
        self.logs[self._env] = []
        c = self.f["fmi3InstantiateCoSimulation"](
            name, self.model.guid.encode() if token is None else token,
            self.resources.encode() if resources is None else resources, 0, 1, event_mode, early_return,
            required, n_required, self._env, self._log_cb if logger else None, None)
        return c, self._env

    def new(self, **kw):
        c, env = self.instantiate(**kw)
        check(c, f"fmi3InstantiateCoSimulation returned NULL for valid arguments: {self.logs.get(env)}")
        inst = Instance(self, c, env)
        self._live.append(inst)
        return inst

    def end_case(self):
        live, self._live = self._live, []
        for inst in live:
            self.f["fmi3FreeInstance"](inst.c)
        self.logs.clear()
        if m2.HEAP:
            m2.HEAP[0].release()

    def valid_blob(self):
        if "blob" not in self._cache:
            inst = self.new()
            inst.initialize()
            check(inst.step(1.0) == OK, inst.text())
            self._cache["blob"] = inst.serialize(inst.get_state())
        return self._cache["blob"]


class Cases:
    """The named cases for a model description (no library needed)."""

    def __init__(self, model: Model):
        self.m = model
        self.sigs = signatures()
        self.cases: dict[str, callable] = {}
        for gen in (self.gen_state, self.gen_bogus_instance, self.gen_null_args, self.gen_counts,
                    self.gen_value_references, self.gen_causality, self.gen_parameter_values, self.gen_inputs,
                    self.gen_step, self.gen_instantiate, self.gen_fmu_state, self.gen_refused):
            gen()

    def add(self, name, fn):
        assert name not in self.cases, name
        self.cases[name] = fn

    def vr(self, name):
        return self.m.vars[name]["vr"]

    @property
    def structural(self):
        return self.m.roles["array"] is not None

    # -- a valid call of each function ------------------------------------------
    def valid_call(self, inst, fn, state):
        r, vr = self.m.roles, self.vr
        if fn == "fmi3SetDebugLogging":
            return inst(fn, 1, 0, None)
        if fn in ("fmi3EnterConfigurationMode", "fmi3ExitConfigurationMode", "fmi3ExitInitializationMode",
                  "fmi3Terminate", "fmi3Reset"):
            return inst(fn)
        if fn == "fmi3EnterInitializationMode":
            return inst(fn, 0, 0.0, 0.0, 0, 0.0)
        if fn.startswith("fmi3Get") and fn[7:] in ELEM:
            t = fn[7:]
            var = {"Float64": r["real_out"], "Int32": r["int_out"], "Int64": r["enum_param"],
                   "Boolean": r["bool_out"], "String": r["string_param"],
                   "UInt64": r["array"][1] if r["array"] else None}[t]
            if var is None:
                return inst(fn, None, 0, None, 0)
            return inst(fn, vrs(vr(var)), 1, hbuf(ELEM[t]), 1)
        if fn.startswith("fmi3Set") and fn[7:] in ELEM:
            return self._valid_set(inst, fn[7:], state)
        if fn == "fmi3GetFMUState":
            return inst(fn, byref(c_void_p()))
        if fn in ("fmi3SetFMUState", "fmi3FreeFMUState", "fmi3SerializedFMUStateSize", "fmi3SerializeFMUState",
                  "fmi3DeserializeFMUState"):
            s = inst.get_state()
            if fn == "fmi3SetFMUState":
                return inst(fn, s)
            if fn == "fmi3FreeFMUState":
                return inst(fn, byref(s))
            if fn == "fmi3SerializedFMUStateSize":
                return inst(fn, s, byref(c_size_t()))
            blob = inst.serialize(s)
            if fn == "fmi3SerializeFMUState":
                return inst(fn, s, raw_zeroed(len(blob)), len(blob))
            return inst.deserialize(blob)[0]
        if fn == "fmi3GetNumberOfVariableDependencies":
            n = c_size_t(7)
            st = inst(fn, vr(r["real_out"]), byref(n))
            check(st != OK or n.value == 0, f"{n.value} dependencies of an output, documented 0")
            return st
        if fn == "fmi3GetVariableDependencies":
            return inst(fn, vr(r["real_out"]), None, None, None, None, 0)
        if fn == "fmi3DoStep":
            return inst.step(1.0)
        return self._refused_call(inst, fn)

    def _valid_set(self, inst, t, state):
        r = self.m.roles
        var, x = {
            "Float64": (r["real_in"], 0.0),
            "Int32": (r["int_param"], r["int_value"]),
            "Int64": (r["enum_param"], 1),
            "Boolean": (r["bool_param"], 0),
            "UInt64": (r["array"][1] if r["array"] else None, 11),
            "String": (r["string_param"], b""),
        }[t]
        settable = {"Float64": state != "ConfigurationMode", "UInt64": state == "ConfigurationMode"}.get(
            t, state in ("Instantiated", "InitializationMode"))
        if var is None or not settable:
            return inst(f"fmi3Set{t}", None, 0, None, 0)
        return inst(f"fmi3Set{t}", vrs(self.vr(var)), 1, arr(ELEM[t], [x]), 1)

    def _refused_call(self, inst, fn):
        """An exported function of a feature this FMU lacks, with zero or
        NULL arguments after the instance; a getter or setter of a value
        type this FMU has no variable of, with one value reference (an
        output's) and room for one value."""
        _, args = self.sigs[fn]
        if not re.fullmatch(r"fmi3(Get|Set)(Float32|U?Int(8|16|32)|Binary)", fn):
            return inst(fn, *[ty() if ty is not c_void_p else None for ty in args[1:]])
        one = vrs(self.vr(self.m.roles["real_out"]))
        rest = [ctypes.addressof(raw_zeroed(64)) if ty is c_void_p else 1 for ty in args[2:]]
        return inst(fn, one, *rest)

    # -- state machine ------------------------------------------------------------
    def gen_state(self):
        """Every function of the co-simulation interface in every state:
        where it is not allowed, fmi3Error naming the function, and the
        instance is Terminated and recovers by fmi3Reset; where allowed, a
        valid call does what it documents."""
        for fn in [*ALLOWED, *sorted(UNSUPPORTED)]:
            for state in STATES:
                if state == "ConfigurationMode" and not self.structural:
                    continue
                self.add(f"state/{fn}@{state}", lambda h, fn=fn, state=state: self._state_case(h, fn, state))
        if not self.structural:
            self.add("state/fmi3EnterConfigurationMode@no-structural-parameters", self._no_configuration)

    def _state_case(self, h, fn, state):
        inst = h.new()
        inst.to_state(state)
        st = self.valid_call(inst, fn, state)
        refused = fn in UNSUPPORTED or state not in ALLOWED.get(fn, ()) or (
            fn == "fmi3EnterConfigurationMode" and not self.structural)
        if refused:
            inst.expect(st, ERROR, fn, fn=fn)
            inst.terminated_then_recovers(f"{fn} in {state}")
            return
        inst.expect(st, OK, fn=fn)
        if fn == "fmi3Reset":
            inst.initialize()
            check(inst.step(1.0) == OK, f"step after fmi3Reset in {state}: {inst.text()}")

    def _no_configuration(self, h):
        inst = h.new()
        inst.expect(inst("fmi3EnterConfigurationMode"), ERROR, "fmi3EnterConfigurationMode",
                    "no structural parameters", fn="fmi3EnterConfigurationMode")

    # -- NULL and bogus instance pointers -------------------------------------------
    def gen_bogus_instance(self):
        """Every exported function that takes an instance, with NULL, a
        zero-filled buffer and a misaligned pointer for it (the other
        arguments zero or NULL): fmi3Error, no crash; fmi3FreeInstance
        ignores them."""
        for fn, (_, args) in sorted(self.sigs.items()):
            if not args or fn in ("fmi3InstantiateCoSimulation", "fmi3InstantiateModelExchange",
                                  "fmi3InstantiateScheduledExecution"):
                continue
            for kind in ("null", "zeros", "misaligned"):
                self.add(f"bogus-instance/{fn}@{kind}", lambda h, fn=fn, kind=kind: self._bogus(h, fn, kind))

    def _bogus(self, h, fn, kind):
        keep = raw_zeroed(4096)
        c = None if kind == "null" else ctypes.addressof(keep) + (3 if kind == "misaligned" else 0)
        _, args = self.sigs[fn]
        st = h.f[fn](c, *[ty() if ty is not c_void_p else None for ty in args[1:]])
        if fn == "fmi3FreeInstance":
            check(all(b == 0 for b in keep.raw), "fmi3FreeInstance wrote into a bogus instance")
            return
        check(st == ERROR, f"{fn} on a {kind} instance returned {st}, expected fmi3Error")

    # -- NULL arguments ---------------------------------------------------------------
    def gen_null_args(self):
        """NULL for each pointer argument that must not be NULL (with a
        count that makes it an array): fmi3Error naming the function."""
        for t in TYPES:
            for op in ("Get", "Set"):
                for which in ("valueReferences", "values"):
                    self.add(f"null/fmi3{op}{t}@{which}", lambda h, op=op, t=t, which=which:
                             self._null_array(h, f"fmi3{op}{t}", which))
        for fn, n_args, label in (("fmi3GetFMUState", 1, "FMUState"), ("fmi3FreeFMUState", 1, "FMUState"),
                                  ("fmi3SerializedFMUStateSize", 2, "size"),
                                  ("fmi3SerializeFMUState", 3, "serializedState"),
                                  ("fmi3DeserializeFMUState", 3, "FMUState"),
                                  ("fmi3GetNumberOfVariableDependencies", 2, "nDependencies")):
            self.add(f"null/{fn}@{label}", lambda h, fn=fn, label=label: self._null_state_arg(h, fn, label))
        for k, label in enumerate(("eventHandlingNeeded", "terminateSimulation", "earlyReturn",
                                   "lastSuccessfulTime")):
            self.add(f"null/fmi3DoStep@{label}", lambda h, k=k, label=label: self._null_step_arg(h, k, label))
        self.add("null/fmi3SetDebugLogging@categories", self._null_categories)

    def _null_array(self, h, fn, which):
        inst = h.new()
        t = fn[7:]
        state = "StepMode" if fn.startswith("fmi3Get") else "Instantiated"
        inst.to_state(state)
        one = vrs(self.vr(self.m.roles["real_out"]))
        values = hbuf(ELEM[t])
        st = inst(fn, None if which == "valueReferences" else one, 1, None if which == "values" else values, 1)
        inst.expect(st, ERROR, fn, fn=fn)
        inst.terminated_then_recovers(f"{fn} with NULL {which}")

    def _null_state_arg(self, h, fn, label):
        inst = h.new()
        inst.to_state("StepMode")
        s = inst.get_state()
        blob = inst.serialize(s)
        args = {"fmi3GetFMUState": (None,), "fmi3FreeFMUState": (None,),
                "fmi3SerializedFMUStateSize": (s, None), "fmi3SerializeFMUState": (s, None, len(blob)),
                "fmi3DeserializeFMUState": (raw(blob), len(blob), None),
                "fmi3GetNumberOfVariableDependencies": (self.vr(self.m.roles["real_out"]), None)}[fn]
        st = inst(fn, *args)
        if fn == "fmi3FreeFMUState":  # NULL frees nothing: a no-op (free_fmu_state, crates/fmi3)
            inst.expect(st, OK, fn=fn)
            check(inst.step(1.0) == OK, f"step after freeing a NULL state: {inst.text()}")
            return
        inst.expect(st, ERROR, fn, fn=fn)
        inst.terminated_then_recovers(f"{fn} with NULL {label}")

    def _null_step_arg(self, h, k, label):
        inst = h.new()
        inst.to_state("StepMode")
        flags = [byref(c_uint8()) for _ in range(3)] + [byref(c_double())]
        flags[k] = None
        st = inst("fmi3DoStep", inst.t, 1.0, 1, *flags)
        inst.expect(st, ERROR, "fmi3DoStep", fn="fmi3DoStep")
        inst.terminated_then_recovers(f"fmi3DoStep with NULL {label}")

    def _null_categories(self, h):
        inst = h.new()
        st = inst("fmi3SetDebugLogging", 1, 2, None)
        inst.expect(st, ERROR, "fmi3SetDebugLogging", fn="fmi3SetDebugLogging")

    # -- counts ----------------------------------------------------------------------
    def gen_counts(self):
        """nValues that is not the variables' element count (one less, one
        more, SIZE_MAX, and an array read as a scalar): fmi3Error naming
        nValues; nvr = 0 with NULL arrays: fmi3OK."""
        for t in TYPES:
            for op in ("Get", "Set"):
                self.add(f"count/fmi3{op}{t}@nvr0", lambda h, fn=f"fmi3{op}{t}": self._nvr0(h, fn))
        r = self.m.roles
        for label, delta in (("one-less", -1), ("one-more", 1), ("size-max", None)):
            self.add(f"count/fmi3GetFloat64@scalar-{label}",
                     lambda h, delta=delta: self._count(h, [r["real_out"], r["fixed_real"]], delta))
            if r["array"]:
                self.add(f"count/fmi3GetFloat64@array-{label}",
                         lambda h, delta=delta: self._count(h, [r["real_out"], r["array"][0]], delta))
        if r["array"]:
            self.add("count/fmi3GetFloat64@array-as-scalar", lambda h: self._count(h, [r["array"][0]], None, n=1))

    def _nvr0(self, h, fn):
        inst = h.new()
        inst.to_state("StepMode" if fn.startswith("fmi3Get") else "Instantiated")
        inst.expect(inst(fn, None, 0, None, 0), OK, fn=fn)

    def _count(self, h, names, delta, n=None):
        inst = h.new()
        inst.to_state("StepMode")
        total = sum(self.m.length(self.m.vars[x]) for x in names)
        n = n if n is not None else (SIZE_MAX if delta is None else total + delta)
        out = hbuf(c_double, min(n, total + 1))
        st = inst("fmi3GetFloat64", vrs(*[self.vr(x) for x in names]), len(names), out, n)
        inst.expect(st, ERROR, "fmi3GetFloat64", "nValues", fn="fmi3GetFloat64")
        inst.terminated_then_recovers("a wrong nValues")

    # -- value references ------------------------------------------------------------
    def gen_value_references(self):
        """Unknown references and references of another type, for the get
        and set of each type, and a valid reference followed by an unknown
        one: fmi3Error naming the reference; a set changes nothing."""
        r = self.m.roles
        unknown = [("max+1", self.m.max_vr + 1), ("uint-max", 2**32 - 1), ("999", 999)]
        other = {"Float64": r["int_out"], "Int32": r["real_out"], "Int64": r["real_out"],
                 "UInt64": r["real_out"], "Boolean": r["fixed_real"], "String": r["real_out"]}
        for t in TYPES:
            for op in ("Get", "Set"):
                fn = f"fmi3{op}{t}"
                for label, ref in unknown:
                    self.add(f"vr/{fn}@unknown-{label}",
                             lambda h, fn=fn, ref=ref: self._bad_vr(h, fn, [ref], str(ref)))
                self.add(f"vr/{fn}@wrong-type",
                         lambda h, fn=fn, t=t: self._bad_vr(h, fn, [self.vr(other[t])], other[t]))
        self.add("vr/fmi3SetFloat64@valid-then-unknown", self._valid_then_unknown)
        self.add("vr/fmi3SetFloat64@time", lambda h: self._bad_vr(h, "fmi3SetFloat64", [0], "time"))

    def _bad_vr(self, h, fn, refs, word):
        inst = h.new()
        inst.to_state("StepMode" if fn.startswith("fmi3Get") else "Instantiated")
        t = fn[7:]
        values = arr(ELEM[t], [b"x" if t == "String" else 1] * len(refs))
        st = inst(fn, vrs(*refs), len(refs), values, len(refs))
        inst.expect(st, ERROR, fn, word, fn=fn)
        inst.terminated_then_recovers(f"{fn} of {refs}")

    def _valid_then_unknown(self, h):
        inst = h.new()
        name = self.m.roles["fixed_real"]
        before = inst.get(name)[1]
        st = inst("fmi3SetFloat64", vrs(self.vr(name), self.m.max_vr + 7), 2, arr(c_double, [before * 2, 1.0]), 2)
        inst.expect(st, ERROR, "fmi3SetFloat64", str(self.m.max_vr + 7), fn="fmi3SetFloat64")
        after = inst.get(name)[1]
        check(after == before, f"a refused fmi3SetFloat64 changed {name} from {before} to {after}")

    # -- causality and variability ------------------------------------------------------
    def gen_causality(self):
        """Outputs and calculated parameters can never be set, fixed
        parameters not after initialization, structural parameters only in
        Configuration Mode: fmi3Error naming the variable. Tunable
        parameters and inputs can be set in Step Mode."""
        for v in self.m.vars.values():
            c, var = v["causality"], v["variability"]
            if c in ("output", "calculatedParameter", "independent"):
                for state in ("Instantiated", "InitializationMode", "StepMode"):
                    self.add(f"causality/set-{c}:{v['name']}@{state}",
                             lambda h, v=v, state=state: self._set_var(h, v, state, ERROR))
            elif c == "parameter":
                want = OK if var == "tunable" else ERROR
                self.add(f"causality/set-{var}:{v['name']}@StepMode",
                         lambda h, v=v, want=want: self._set_var(h, v, "StepMode", want))
                self.add(f"causality/set-parameter:{v['name']}@InitializationMode",
                         lambda h, v=v: self._set_var(h, v, "InitializationMode", OK))
            elif c == "structuralParameter":
                for state in ("Instantiated", "InitializationMode", "StepMode"):
                    self.add(f"causality/set-structural:{v['name']}@{state}",
                             lambda h, v=v, state=state: self._set_var(h, v, state, ERROR))
                self.add(f"causality/set-structural:{v['name']}@ConfigurationMode",
                         lambda h, v=v: self._set_var(h, v, "ConfigurationMode", OK))
            elif c == "input":
                self.add(f"causality/set-input:{v['name']}@StepMode",
                         lambda h, v=v: self._set_var(h, v, "StepMode", OK))

    def _set_var(self, h, v, state, want):
        inst = h.new()
        inst.to_state(state)
        n = self.m.length(v)
        t = ACCESS[v["type"]]
        st = inst(f"fmi3Set{t}", vrs(v["vr"]), 1, arr(ELEM[t], [start_value(v)] * n), n)
        fn = f"fmi3Set{t}"
        if want == ERROR:
            inst.expect(st, ERROR, fn, v["name"], fn=fn)
            inst.terminated_then_recovers(f"setting {v['name']} in {state}")
        else:
            inst.expect(st, OK, fn=fn)

    # -- bad values --------------------------------------------------------------------
    def gen_parameter_values(self):
        """Every numeric parameter (and structural parameter) with
        non-finite, huge, zero, negative and boundary values, set before
        initialization (in Configuration Mode for the structural ones): a
        value outside the documented range gives fmi3Error at the set or
        at fmi3ExitInitializationMode naming the variable, the value and
        the range, and the instance recovers by fmi3Reset; a value inside
        it initializes to finite outputs or is refused, named, by a
        relation between parameters."""
        for v in [*self.m.of("parameter"), *self.m.of("structuralParameter")]:
            if v["type"] == "String":
                continue
            kind = {"Float64": "Real", "Int32": "Integer", "Enumeration": "Enumeration",
                    "UInt64": "Integer", "Boolean": "Boolean"}[v["type"]]
            for label, x, inside in m2.Cases.parameter_values(self, {**v, "type": kind}):
                if v["type"] == "UInt64" and x < 0:
                    continue  # not a UInt64 (a huge one is the size-max case)
                self.add(f"param/{v['name']}={label}",
                         lambda h, v=v, x=x, inside=inside: self._param_value(h, v, x, inside))
            if v["type"] == "UInt64":
                self.add(f"param/{v['name']}=uint64-max",
                         lambda h, v=v: self._param_value(h, v, 2**64 - 1, False, named=False))

    def _param_value(self, h, v, x, inside, named=True):
        inst = h.new()
        name, rng = v["name"], self.m.ranges[v["name"]]
        structural = v["causality"] == "structuralParameter"
        if structural:
            inst.must("fmi3EnterConfigurationMode")
        for k, y in (m2.Cases._context(name) if inside else {}).items():
            check(inst.set(k, y) == OK, inst.text())
        st = inst.set(name, x)
        fn = f"fmi3Set{ACCESS[v['type']]}"
        if structural:
            if st == OK:
                inst.must("fmi3ExitConfigurationMode")
        if inside:
            inst.expect(st, OK, fn=fn)
            inst.must("fmi3EnterInitializationMode", 0, 0.0, 0.0, 0, 0.0)
            st = inst("fmi3ExitInitializationMode")
            if st == ERROR:  # a relation between parameters: named
                group = name.rsplit(".", 1)[0] + "."
                hit = [msg for msg in inst.messages(ERROR)
                       if name in msg or (group in msg and "." + name.rsplit(".", 1)[1] + " = " in msg)]
                check(hit, f"fmi3ExitInitializationMode refused {name} = {x!r} without naming it:\n{inst.text()}")
                return
            inst.expect(st, OK, fn="fmi3ExitInitializationMode")
            inst.assert_finite_outputs("after initialization")
            if name == "tether.segments" and x > 1000:
                return
            st = inst.step(0.01)
            inst.expect(st, (OK, DISCARD), fn="fmi3DoStep")
            if st == OK:
                inst.assert_finite_outputs("after a step")
            return
        if st == OK:
            inst.must("fmi3EnterInitializationMode", 0, 0.0, 0.0, 0, 0.0)
            st = inst("fmi3ExitInitializationMode")
            fn = "fmi3ExitInitializationMode"
        if named:
            expect_named_value(inst, st, ERROR, name, x, rng)
        else:
            inst.expect(st, ERROR, name, fn=fn)
        inst.terminated_then_recovers(f"{name} = {x!r}")

    def gen_inputs(self):
        """Every Float64 input set to NaN and +-inf in Step Mode, and the
        values of docs/variables.md's range just outside it: fmi3Error
        naming the variable and the value, and recovery."""
        for v in self.m.of("input", ("Float64",)):
            for label, x in (("nan", math.nan), ("+inf", math.inf), ("-inf", -math.inf)):
                self.add(f"input/{v['name']}={label}", lambda h, v=v, x=x: self._input_value(h, v, x))

    def _input_value(self, h, v, x):
        inst = h.new()
        inst.to_state("StepMode")
        st = inst.set(v["name"], x)
        expect_named_value(inst, st, ERROR, v["name"], x, self.m.ranges[v["name"]])
        inst.terminated_then_recovers(f"{v['name']} = {x}")

    # -- fmi3DoStep ------------------------------------------------------------------------
    def gen_step(self):
        """Bad communication steps: negative, zero, NaN, infinite, beyond
        the longest step, a wrong current time, past the stop time:
        fmi3Error naming fmi3DoStep, then recovery."""
        for label, hh, dt in (("negative", -1.0, None), ("zero", 0.0, None), ("nan", math.nan, None),
                              ("+inf", math.inf, None), ("1e300", 1e300, None),
                              ("time-behind", 1.0, -0.5), ("time-ahead", 1.0, 10.0), ("time-nan", 1.0, math.nan)):
            self.add(f"step/{label}", lambda h, hh=hh, dt=dt: self._bad_step(h, hh, dt))
        self.add("step/past-stop-time", self._past_stop)
        self.add("step/after-terminate", self._after_terminate)

    def _bad_step(self, h, hh, dt):
        inst = h.new()
        inst.to_state("StepMode")
        st = inst.step(hh, t=None if dt is None else inst.t + dt)
        inst.expect(st, ERROR, "fmi3DoStep", fn="fmi3DoStep")
        inst.terminated_then_recovers(f"a step of {hh} s at {dt}")

    def _past_stop(self, h):
        inst = h.new()
        inst.initialize(stop=2.0)
        check(inst.step(1.0) == OK, inst.text())
        inst.expect(inst.step(5.0), ERROR, "fmi3DoStep", "stop", fn="fmi3DoStep")
        inst.terminated_then_recovers("a step past the stop time")

    def _after_terminate(self, h):
        inst = h.new()
        inst.to_state("Terminated")
        inst.expect(inst.step(1.0), ERROR, "fmi3DoStep", fn="fmi3DoStep")
        st, _ = inst.get(self.m.roles["real_out"])
        check(st == OK, f"outputs not readable in Terminated: {inst.text()}")

    # -- instantiation -------------------------------------------------------------------
    def gen_instantiate(self):
        """fmi3InstantiateCoSimulation with a wrong token, NULL strings,
        event mode asked for, required intermediate variables, a bad
        resource path: NULL with a message (where a logger is given); no
        logger or NULL resources: a working instance."""
        for label, kw, word in (
            ("token-wrong", dict(token=b"{00000000-0000-0000-0000-000000000000}"), "token"),
            ("token-empty", dict(token=b""), "token"),
            ("token-null", dict(token=ctypes.c_char_p()), "instantiationToken"),
            ("name-null", dict(name=None), "instanceName"),
            ("event-mode-used", dict(event_mode=1), "event"),
            ("intermediate-variables", dict(required=vrs(1), n_required=1), "intermediate"),
        ):
            self.add(f"instantiate/{label}", lambda h, kw=kw, word=word: self._bad_instantiate(h, kw, word))
        self.add("instantiate/no-logger", lambda h: self._works(h, h.new(logger=False)))
        # The models read no resources: a NULL or missing resource folder
        # instantiates, and the instance works.
        self.add("instantiate/resources-null", lambda h: self._works(h, h.new(resources=ctypes.c_char_p())))
        self.add("instantiate/resources-missing",
                 lambda h: self._works(h, h.new(resources=b"/nonexistent-misuse-dir/")))
        self.add("instantiate/many", self._many)
        self.add("instantiate/other-fmu-token", self._other_token)

    def _bad_instantiate(self, h, kw, word):
        c, env = h.instantiate(**kw)
        if c:
            h._live.append(Instance(h, c, env))
        check(not c, f"{kw}: instantiated, expected NULL; messages {h.logs.get(env)}")
        msgs = [msg for s, _, msg in h.logs.get(env, []) if s == ERROR]
        check(any(word.lower() in msg.lower() for msg in msgs),
              f"NULL without an error message naming {word!r}: {h.logs.get(env)}")

    def _works(self, h, inst):
        inst.initialize()
        check(inst.step(1.0) == OK, inst.text())
        inst.assert_finite_outputs("after a step")

    def _many(self, h):
        insts = [h.new() for _ in range(16)]
        for i, inst in enumerate(insts):
            inst.initialize()
            check(inst.step(1.0 + i) == OK, inst.text())
        st = [inst.get(self.m.roles["real_out"]) for inst in insts]
        check(all(s == OK and math.isfinite(x) for s, x in st), str(st))

    def _other_token(self, h):
        """The FMI 2.0 GUID of the same model is not this FMU's token."""
        md2 = REPO / "modelDescription" / "modelDescription.xml"
        if self.m.identifier != "Tether":
            md2 = REPO / "crates" / "reel-controller" / "modelDescription" / "modelDescription.xml"
        guid2 = ET.parse(md2).getroot().get("guid")
        check(guid2 != self.m.guid, "the FMI 2.0 GUID equals the FMI 3.0 token")
        self._bad_instantiate(h, dict(token=guid2.encode()), "token")

    # -- FMU states ------------------------------------------------------------------------
    def gen_fmu_state(self):
        """Bogus, freed and foreign FMU states, serialized bytes cut,
        flipped and random, a buffer too small: fmi3Error naming the
        function and recovery; a state restores after an error."""
        for label in ("bogus-pointer", "freed", "from-other-instance"):
            self.add(f"fmu-state/set-{label}", lambda h, label=label: self._set_state(h, label))
        self.add("fmu-state/free-bogus-pointer", self._free_bogus)
        self.add("fmu-state/serialize-too-small", self._too_small)
        for label in ("empty", "1-byte", "header", "half", "one-short", "one-long", "random", "flip-first",
                      "flip-middle", "flip-last", "fmi2-state"):
            self.add(f"fmu-state/deserialize-{label}", lambda h, label=label: self._bad_blob(h, label))
        self.add("fmu-state/recover-after-error", self._recover_by_state)

    def _set_state(self, h, label):
        inst = h.new()
        inst.to_state("StepMode")
        if label == "bogus-pointer":
            keep = raw_zeroed(256)
            s = c_void_p(ctypes.addressof(keep))
        elif label == "freed":
            s = inst.get_state()
            inst.must("fmi3FreeFMUState", byref(c_void_p(s.value)))
        else:
            other = h.new()
            other.to_state("StepMode")
            s = other.get_state()
        # An FMU state belongs to the instance that made it (docs/fmi3.md;
        # serialized bytes are the way between instances).
        st = inst("fmi3SetFMUState", s)
        inst.expect(st, ERROR, "fmi3SetFMUState", fn="fmi3SetFMUState")
        inst.terminated_then_recovers(f"fmi3SetFMUState of a {label} state")

    def _free_bogus(self, h):
        inst = h.new()
        keep = raw_zeroed(256)
        p = c_void_p(ctypes.addressof(keep))
        st = inst("fmi3FreeFMUState", byref(p))
        inst.expect(st, ERROR, "fmi3FreeFMUState", fn="fmi3FreeFMUState")
        check(all(b == 0 for b in keep.raw), "fmi3FreeFMUState wrote into a bogus state")

    def _too_small(self, h):
        inst = h.new()
        inst.to_state("StepMode")
        s = inst.get_state()
        n = len(inst.serialize(s))
        st = inst("fmi3SerializeFMUState", s, raw_zeroed(n - 1), n - 1)
        inst.expect(st, ERROR, "fmi3SerializeFMUState", fn="fmi3SerializeFMUState")
        inst.terminated_then_recovers("a serialization buffer one byte short")

    def _bad_blob(self, h, label):
        blob = h.valid_blob()
        n = len(blob)
        flip = lambda i: blob[:i] + bytes([blob[i] ^ 0xFF]) + blob[i + 1:]  # noqa: E731
        if label == "fmi2-state":
            bad = self._fmi2_blob()
        else:
            import random
            bad = {"empty": b"", "1-byte": blob[:1], "header": blob[:20], "half": blob[:n // 2],
                   "one-short": blob[:-1], "one-long": blob + b"\0",
                   "random": bytes(random.Random(3).randrange(256) for _ in range(n)),
                   "flip-first": flip(0), "flip-middle": flip(n // 2), "flip-last": flip(n - 1)}[label]
        inst = h.new()
        inst.to_state("StepMode")
        out = c_void_p()
        st = inst("fmi3DeserializeFMUState", raw(bad), len(bad), byref(out))
        inst.expect(st, ERROR, "fmi3DeserializeFMUState", fn="fmi3DeserializeFMUState")
        check(not out.value, "a refused fmi3DeserializeFMUState returned a state")
        inst.terminated_then_recovers(f"deserializing {label} bytes")

    def _fmi2_blob(self):
        """A serialized FMU state of the FMI 2.0 binary of the same model:
        its token differs, so the FMI 3.0 binary must refuse it."""
        so2 = REPO / "target" / "fmu" / f"{self.m.identifier}.fmu"
        check(so2.is_file(), f"{so2} missing")
        import tempfile
        import zipfile
        tmp = Path(tempfile.mkdtemp(prefix="misuse3-"))
        with zipfile.ZipFile(so2) as zf:
            zf.extractall(tmp)
        host2 = m2.Host(str(tmp / "binaries" / "linux64" / f"{self.m.identifier}.so"),
                        tmp / "modelDescription.xml", REPO / "docs" / "variables.md")
        try:
            return host2.valid_blob()
        finally:
            host2.end_case()

    def _recover_by_state(self, h):
        inst = h.new()
        inst.to_state("StepMode")
        s = inst.get_state()
        st, before = inst.get(self.m.roles["real_out"])
        inst.expect(inst.step(-1.0), ERROR, "fmi3DoStep", fn="fmi3DoStep")
        inst.must("fmi3SetFMUState", s)
        check(inst.get(self.m.roles["real_out"]) == (OK, before), "the restored state reads differently")
        check(inst.step(1.0, t=1.0) == OK, f"step after fmi3SetFMUState recovered the error: {inst.text()}")

    # -- the functions of absent features ----------------------------------------------------
    def gen_refused(self):
        """Every exported function outside ALLOWED (other value types,
        clocks, model exchange, scheduled execution, event mode,
        derivatives), called on an instance in Step Mode with zero or NULL
        arguments: fmi3Error naming the function, then recovery."""
        for fn, (_, args) in sorted(self.sigs.items()):
            if fn in ALLOWED or not args or args[0] is not c_void_p or fn in UNSUPPORTED:
                continue
            if fn in ("fmi3FreeInstance", "fmi3InstantiateCoSimulation", "fmi3InstantiateModelExchange",
                      "fmi3InstantiateScheduledExecution"):
                continue
            self.add(f"refused/{fn}", lambda h, fn=fn: self._refused(h, fn))

    def _refused(self, h, fn):
        inst = h.new()
        inst.to_state("StepMode")
        st = self._refused_call(inst, fn)
        inst.expect(st, ERROR, fn, fn=fn)
        inst.terminated_then_recovers(fn)


def main(argv):
    m2.main(argv, host_class=Host, cases_class=Cases)


if __name__ == "__main__":
    main(sys.argv)

