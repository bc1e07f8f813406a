"""Shared helpers for the Python tests of Tether.fmu.

Everything here drives the *packaged* FMU (target/fmu/Tether.fmu) through fmpy.
Expected physics values are computed by the small formula functions at the end
(docs/physics.md section 5), never by running the FMU.
"""

from __future__ import annotations

import atexit
import ctypes
import itertools
import json
import math
import os
import shutil
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
# TETHER_FMU=/path/to/Tether.fmu points the tests and benches at another build
# (benches/compare_builds.py uses it); unset, the packaged FMU of this checkout.
FMU_PATH = Path(os.environ.get("TETHER_FMU") or REPO / "target" / "fmu" / "Tether.fmu")
CHECKED_IN_MD = REPO / "modelDescription" / "modelDescription.xml"
RESULTS = REPO / "target" / "results"

# docs/interface.md defaults (the contract), used by the formula side of the tests.
MU = 3.986004418e14  # planet.mu [m3/s2]
RADIUS = 6378137.0  # planet.radius [m]
ALTITUDE = 300e3  # orbit.altitude [m]
G0 = 9.80665  # gravity.g [m/s2]
MASS_A = 1e5  # endA.mass [kg]
MASS_B = 500.0  # endB.mass [kg]
LENGTH = 20e3  # tether.length [m]
EA = 1e5  # tether.EA [N]
RHO_L = 5e-3  # tether.linearDensity [kg/m]
REL_TOL = 1e-6  # solver.relTol

# FMI 2.0 status codes
OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)

PROFILE = [f"tension.profile[{k}]" for k in range(1, 12)]


# --------------------------------------------------------------------------
# The FMU: existence, extraction, model description
# --------------------------------------------------------------------------

_cache: dict = {}


def require_fmu() -> Path:
    """Return the FMU path or fail (never skip) with a clear message."""
    if not FMU_PATH.is_file():
        raise AssertionError(
            f"{FMU_PATH} does not exist: build it with ./fmu-build.sh "
            "(tests/run-all.sh does this before running pytest)"
        )
    return FMU_PATH


def unzipdir() -> Path:
    """The FMU extracted once per test session into a temporary directory."""
    if "unzipdir" not in _cache:
        d = Path(tempfile.mkdtemp(prefix="tether-fmu-"))
        atexit.register(shutil.rmtree, d, ignore_errors=True)
        with zipfile.ZipFile(require_fmu()) as zf:
            zf.extractall(d)
        _cache["unzipdir"] = d
    return _cache["unzipdir"]


def shared_library() -> Path:
    return unzipdir() / "binaries" / "linux64" / "Tether.so"


def model_description():
    if "md" not in _cache:
        from fmpy import read_model_description

        _cache["md"] = read_model_description(str(unzipdir()))
    return _cache["md"]


def variables() -> dict:
    """name -> fmpy ModelVariable"""
    if "vars" not in _cache:
        _cache["vars"] = {v.name: v for v in model_description().modelVariables}
    return _cache["vars"]


def output_names() -> list[str]:
    return [v.name for v in model_description().modelVariables if v.causality == "output"]


# --------------------------------------------------------------------------
# fmpy.simulate_fmu wrapper
# --------------------------------------------------------------------------


def simulate(start_values, stop_time, output_interval, outputs, input=None, **kwargs):
    """Simulate the packaged FMU (co-simulation) and return fmpy's structured array.

    start_values: dict name -> value (parameters are set by name)
    outputs: list of variable names to record (every output_interval seconds)
    input: optional fmpy input signal (structured array with a 'time' field)
    """
    from fmpy import simulate_fmu

    return simulate_fmu(
        str(unzipdir()),
        model_description=model_description(),
        fmi_type="CoSimulation",
        start_time=0.0,
        stop_time=float(stop_time),
        output_interval=float(output_interval),
        start_values=dict(start_values),
        output=list(outputs),
        input=input,
        **kwargs,
    )


# --------------------------------------------------------------------------
# Logging: one process-wide logger callback, dispatched by componentEnvironment
# --------------------------------------------------------------------------
# fmpy's native logger proxy (which formats the variadic message) keeps ONE
# global pointer to the Python logger. So we register exactly one module-level
# callback (never garbage collected) and route messages to per-instance lists
# by the componentEnvironment pointer we hand to each instance.

_LOGS: dict[int, list] = {0: []}
_key_counter = itertools.count(1)
_FMI2 = {}


def _fmi2():
    if not _FMI2:
        from fmpy import calloc, free
        from fmpy import fmi2

        def _logger(env, instance_name, status, category, message):
            key = env or 0
            entry = (
                int(status),
                category.decode("utf-8", "replace") if category else "",
                message.decode("utf-8", "replace") if message else "",
            )
            lst = _LOGS.setdefault(key, [])
            if key == 0 and (status < WARNING or len(lst) > 10000):
                return  # uncaptured instance (e.g. simulate_fmu): keep only problems
            lst.append(entry)

        _FMI2["module"] = fmi2
        _FMI2["logger"] = fmi2.fmi2CallbackLoggerTYPE(_logger)
        _FMI2["alloc"] = fmi2.fmi2CallbackAllocateMemoryTYPE(calloc)
        _FMI2["free"] = fmi2.fmi2CallbackFreeMemoryTYPE(free)
    return _FMI2


def make_callbacks(key: int):
    """fmi2CallbackFunctions whose logger appends to _LOGS[key]."""
    from fmpy.logging import addLoggerProxy

    f = _fmi2()
    cb = f["module"].fmi2CallbackFunctions()
    cb.logger = f["logger"]
    cb.allocateMemory = f["alloc"]
    cb.freeMemory = f["free"]
    cb.stepFinished = f["module"].fmi2StepFinishedTYPE()  # NULL
    cb.componentEnvironment = key
    addLoggerProxy(ctypes.byref(cb))
    _LOGS[key] = []
    return cb


class Slave:
    """A manually driven co-simulation instance (fmpy.fmi2.FMU2Slave) with
    captured log messages and name-based get/set."""

    def __init__(self, instance_name="tether", logging_on=False, guid=None, categories=None):
        from fmpy.fmi2 import FMU2Slave

        md = model_description()
        self.vars = variables()
        self.key = next(_key_counter)
        self.fmu = FMU2Slave(
            guid=guid if guid is not None else md.guid,
            unzipDirectory=str(unzipdir()),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.callbacks = make_callbacks(self.key)
        self.freed = False
        try:
            self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        except Exception as exc:
            exc.logs = list(self.logs)
            self.fmu.freeLibrary()
            self.freed = True
            raise
        if categories is not None:
            self.fmu.setDebugLogging(True, categories)

    # -- logs ---------------------------------------------------------------
    @property
    def logs(self) -> list:
        return _LOGS.get(self.key, [])

    def log_text(self) -> str:
        return "\n".join(f"[{s}] {c}: {m}" for s, c, m in self.logs)

    # -- values -------------------------------------------------------------
    def vr(self, name):
        return self.vars[name].valueReference

    def set(self, values: dict):
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(value)])
            elif v.type in ("Integer", "Enumeration"):
                self.fmu.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            elif v.type == "String":
                self.fmu.setString([v.valueReference], [str(value)])
            else:
                raise ValueError(f"unsupported type {v.type} of {name}")

    def get(self, names):
        """Values of the named variables, in order (Booleans as bool, Integers as int)."""
        out = [None] * len(names)
        groups: dict[str, list] = {}
        for i, n in enumerate(names):
            groups.setdefault(self.vars[n].type, []).append(i)
        for typ, idx in groups.items():
            vrs = [self.vars[names[i]].valueReference for i in idx]
            if typ == "Real":
                vals = self.fmu.getReal(vrs)
            elif typ in ("Integer", "Enumeration"):
                vals = self.fmu.getInteger(vrs)
            elif typ == "Boolean":
                vals = [bool(x) for x in self.fmu.getBoolean(vrs)]
            elif typ == "String":
                vals = [x.decode() if x is not None else None for x in self.fmu.getString(vrs)]
            else:
                raise ValueError(typ)
            for i, val in zip(idx, vals):
                out[i] = val
        return out

    # -- life cycle ---------------------------------------------------------
    def initialize(self, start_values=None, tolerance=None, start_time=0.0, stop_time=None):
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start_time, stopTime=stop_time)
        if start_values:
            self.set(start_values)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def run(self, t0, t1, h, names):
        """doStep from t0 to t1 in communication steps h; return an array of the
        named values after every step (one row per step, float64)."""
        n = int(round((t1 - t0) / h))
        rows = []
        for i in range(n):
            t = t0 + i * h
            self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            rows.append([float(x) for x in self.get(names)])
        return np.array(rows, dtype=np.float64)

    def free(self):
        if not self.freed:
            self.freed = True
            try:
                self.fmu.terminate()
            except Exception:
                pass
            self.fmu.freeInstance()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()
        return False


def start_value(var):
    """Python value of a ModelVariable's start attribute (None when absent)."""
    s = var.start
    if s is None:
        return None
    if isinstance(s, str):
        if var.type == "Real":
            return float(s)
        if var.type in ("Integer", "Enumeration"):
            return int(s)
        if var.type == "Boolean":
            return s.strip() in ("true", "1")
        return s
    if var.type == "Boolean":
        return bool(s)
    return s


# --------------------------------------------------------------------------
# Signal analysis
# --------------------------------------------------------------------------


def zero_crossings(t, y):
    """Times where y changes sign, by linear interpolation between samples."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    out = []
    for i in range(len(y) - 1):
        a, b = y[i], y[i + 1]
        if a == 0.0:
            if not out or out[-1] != t[i]:
                out.append(t[i])
        elif a * b < 0.0:
            out.append(t[i] - a * (t[i + 1] - t[i]) / (b - a))
    return np.array(out)


def period_from_crossings(t, y):
    """Period from the first and last zero crossing (half a period apart each).
    Returns (period, number of periods spanned)."""
    z = zero_crossings(t, y)
    if len(z) < 3:
        raise AssertionError(f"only {len(z)} zero crossings found: {z}")
    half_periods = len(z) - 1
    return 2.0 * (z[-1] - z[0]) / half_periods, half_periods / 2.0


def dominant_period(t, y, pmin, pmax):
    """Period of the dominant sinusoid in y(t): least-squares fit of
    c + a cos(w t) + b sin(w t), first on a fine grid of w for periods in
    [pmin, pmax], then refined. Robust against small higher harmonics, which
    are nearly orthogonal over several periods."""
    from scipy.optimize import minimize_scalar

    t = np.asarray(t, float)
    y = np.asarray(y, float) - np.mean(y)

    def residual(w):
        A = np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)])
        coef = np.linalg.lstsq(A, y, rcond=None)[0]
        return float(np.sum((A @ coef - y) ** 2))

    ws = np.linspace(2 * np.pi / pmax, 2 * np.pi / pmin, 4000)
    r = np.array([residual(w) for w in ws])
    i = int(np.argmin(r))
    lo, hi = ws[max(i - 1, 0)], ws[min(i + 1, len(ws) - 1)]
    best = minimize_scalar(residual, bounds=(lo, hi), method="bounded", options={"xatol": 1e-12})
    return 2 * np.pi / best.x


def rel_err(measured, expected):
    return abs(measured - expected) / abs(expected)


# --------------------------------------------------------------------------
# docs/physics.md section 5 formulas
# --------------------------------------------------------------------------


def orbit_period(a, mu=MU):
    return 2 * math.pi * math.sqrt(a**3 / mu)


def orbit_rate(r, mu=MU):
    return math.sqrt(mu / r**3)


def tss_tension(r1, r2, mA, mB, mu=MU):
    """Case 1: massless tether on the local vertical, circular orbit, exact."""
    return mu * mA * mB * (r2**3 - r1**3) / (r1**2 * r2**2 * (mA * r1 + mB * r2))


def bar_tip_mass_period(EA, rho_L, L, m_tip):
    """Case 7: fixed end + tip mass bar: beta tan(beta) = m_t/m_tip,
    omega = beta sqrt(EA/rho_L)/L."""
    from scipy.optimize import brentq

    ratio = rho_L * L / m_tip
    beta = brentq(lambda b: b * math.tan(b) - ratio, 1e-12, math.pi / 2 - 1e-12, xtol=1e-15)
    return 2 * math.pi * L / (beta * math.sqrt(EA / rho_L))


def spring_period(L, m_tip, EA):
    """Case 7, massless tether, A fixed (infinitely massive)."""
    return 2 * math.pi * math.sqrt(L * m_tip / EA)


# --------------------------------------------------------------------------
# NULL-argument probe, run in a subprocess so that a crash is a test failure
# --------------------------------------------------------------------------


def null_argument_probe(so_path: str, unzip_dir: str):
    """Call the FMU's C ABI with NULL and bogus arguments; print one JSON line
    per case: {"case", "status"|"pointer", "logs"}. Run via subprocess."""
    from ctypes import POINTER, byref, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

    from fmpy import read_model_description

    f = _fmi2()
    md = read_model_description(unzip_dir)
    vars_ = {v.name: v for v in md.modelVariables}
    lib = ctypes.CDLL(so_path)
    CB = POINTER(f["module"].fmi2CallbackFunctions)

    def fn(name, res, *args):
        g = getattr(lib, name)
        g.restype = res
        g.argtypes = list(args)
        return g

    inst = fn("fmi2Instantiate", c_void_p, c_char_p, c_int, c_char_p, c_char_p, CB, c_int, c_int)
    free_inst = fn("fmi2FreeInstance", None, c_void_p)
    setup = fn("fmi2SetupExperiment", c_int, c_void_p, c_int, c_double, c_double, c_int, c_double)
    enter = fn("fmi2EnterInitializationMode", c_int, c_void_p)
    exit_ = fn("fmi2ExitInitializationMode", c_int, c_void_p)
    get_real = fn("fmi2GetReal", c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double))
    set_real = fn("fmi2SetReal", c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double))
    get_int = fn("fmi2GetInteger", c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int))
    get_bool = fn("fmi2GetBoolean", c_int, c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int))
    do_step = fn("fmi2DoStep", c_int, c_void_p, c_double, c_double, c_int)
    get_state = fn("fmi2GetFMUstate", c_int, c_void_p, POINTER(c_void_p))
    ser_size = fn("fmi2SerializedFMUstateSize", c_int, c_void_p, c_void_p, POINTER(c_size_t))
    deser = fn("fmi2DeSerializeFMUstate", c_int, c_void_p, c_char_p, c_size_t, POINTER(c_void_p))
    set_dbg = fn("fmi2SetDebugLogging", c_int, c_void_p, c_int, c_size_t, POINTER(c_char_p))
    real_status = fn("fmi2GetRealStatus", c_int, c_void_p, c_int, POINTER(c_double))

    guid = md.guid.encode()
    res = Path(unzip_dir, "resources").as_uri().encode()

    def emit(case, key, **kw):
        rec = {"case": case, **kw, "logs": [m for (_, _, m) in _LOGS.get(key, [])]}
        _LOGS[key] = []
        print(json.dumps(rec), flush=True)

    key = 7
    cb = make_callbacks(key)

    def fresh():
        """A new instance after fmi2ExitInitializationMode, logging on."""
        c = inst(b"probe", 1, guid, res, byref(cb), 0, 1)
        if not c:
            raise SystemExit("fmi2Instantiate returned NULL for valid arguments")
        assert setup(c, 0, 0.0, 0.0, 0, 0.0) == OK
        assert enter(c) == OK
        assert exit_(c) == OK
        _LOGS[key] = []
        return c

    vr_real = vars_["tension.A"].valueReference
    vr_int = vars_["segments"].valueReference
    vr_bool = vars_["slack"].valueReference
    vr_in = vars_["reel.rate"].valueReference
    vr1 = (c_uint * 1)(vr_real)
    val1 = (c_double * 1)()
    ival = (c_int * 1)()
    bad_vr = max(v.valueReference for v in md.modelVariables) + 100000
    bad = (c_uint * 1)(bad_vr)

    # Each case gets a fresh instance; "begin" is printed first, so that a
    # crash names the call.
    cases = [
        ("getReal_null_vr", lambda c: get_real(c, None, 1, val1)),
        ("getReal_null_values", lambda c: get_real(c, vr1, 1, None)),
        ("getReal_null_component", lambda c: get_real(None, vr1, 1, val1)),
        ("setReal_null_values", lambda c: set_real(c, (c_uint * 1)(vr_in), 1, None)),
        ("getInteger_null_values", lambda c: get_int(c, (c_uint * 1)(vr_int), 1, None)),
        ("getBoolean_null_values", lambda c: get_bool(c, (c_uint * 1)(vr_bool), 1, None)),
        ("getReal_unknown_vr", lambda c: get_real(c, bad, 1, val1)),
        ("getInteger_unknown_vr", lambda c: get_int(c, bad, 1, ival)),
        ("setReal_unknown_vr", lambda c: set_real(c, bad, 1, (c_double * 1)(1.0))),
        ("doStep_null_component", lambda c: do_step(None, 0.0, 1.0, 1)),
        ("setupExperiment_null_component", lambda c: setup(None, 0, 0.0, 0.0, 0, 0.0)),
        ("getFMUstate_null_pointer", lambda c: get_state(c, None)),
        ("serializedFMUstateSize_null_size", lambda c: ser_size(c, None, None)),
        ("deSerializeFMUstate_null_bytes", lambda c: deser(c, None, 64, byref(c_void_p()))),
        ("getRealStatus_null_value", lambda c: real_status(c, 2, None)),
        (
            "setDebugLogging_unknown_category",
            lambda c: set_dbg(c, 1, 1, (c_char_p * 1)(b"noSuchCategory")),
        ),
    ]
    for name, call in cases:
        c = fresh()
        print(json.dumps({"begin": name}), flush=True)
        emit(name, key, status=int(call(c)))
        free_inst(c)

    # Instantiate with bad arguments: must return NULL, not crash.
    inst_cases = [
        ("instantiate_null_callbacks", lambda: inst(b"x", 1, guid, res, None, 0, 1)),
        ("instantiate_null_guid", lambda: inst(b"x", 1, None, res, byref(cb), 0, 1)),
        ("instantiate_null_name", lambda: inst(None, 1, guid, res, byref(cb), 0, 1)),
        ("instantiate_wrong_guid", lambda: inst(b"x", 1, b"{00000000-0000-0000-0000-000000000000}", res, byref(cb), 0, 1)),
        ("instantiate_model_exchange", lambda: inst(b"x", 0, guid, res, byref(cb), 0, 1)),
    ]
    for name, call in inst_cases:
        print(json.dumps({"begin": name}), flush=True)
        p = call()
        emit(name, key, pointer=int(p or 0))
        if p:
            free_inst(p)

    print(json.dumps({"begin": "freeInstance_null"}), flush=True)
    free_inst(None)
    emit("freeInstance_null", key, status=0)
    print(json.dumps({"done": True}), flush=True)


if __name__ == "__main__":  # pragma: no cover - used by test_api via subprocess
    null_argument_probe(sys.argv[1], sys.argv[2])
