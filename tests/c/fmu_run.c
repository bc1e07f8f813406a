/*
 * fmu_run.c: a small portable FMI 2.0 co-simulation host, built from the same
 * source for Linux (cc, dlopen) and for Windows (x86_64-w64-mingw32-gcc,
 * LoadLibrary), so that the linux64 and win64 binaries of an FMU run exactly
 * the same call sequence (tests/python/test_win64.py runs the Windows build
 * under Wine). Every Real is printed as its IEEE-754 bit pattern (16 hex
 * digits), so two runs compare bit for bit as text.
 *
 * usage:
 *   fmu_run lifecycle LIB GUID VR...
 *       version and platform strings, instantiate with logging, setup,
 *       enter/exit initialization, 100 steps of 10 s, getReal, terminate,
 *       reset, initialize again, one step, terminate, free. Prints "ok".
 *   fmu_run run LIB GUID STOP STEP [set:VR:BITS...] VR...
 *       from t = 0 to STOP in steps of STEP (the last one shorter): one line
 *       "t v1 v2 ..." after initialization and after every step. Each
 *       set:VR:BITS sets Real VR to the double of bit pattern BITS (16 hex
 *       digits) before initialization.
 *   fmu_run state LIB GUID STEP N1 N2 VR...
 *       N1 steps, get and serialize the state, N2 more steps (the
 *       reference); then the serialized state deserialized and set in a new
 *       instance, and the live state set back in the first one, each runs
 *       the same N2 steps: both must give the reference bit for bit.
 *   fmu_run wrongguid LIB
 *       instantiate with a wrong GUID: must return NULL; the FMU's log
 *       messages are printed.
 * Log messages go to stdout as "log: <status> <category>: <message>".
 * Exit status 0 on success, 2 on an unexpected FMI status or value, 3 when
 * the library or a symbol cannot be loaded, 1 on a usage error.
 */
#define __USE_MINGW_ANSI_STDIO 1
#include <inttypes.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *path) { return LoadLibraryA(path); }
static void *lib_sym(lib_t lib, const char *name) { return (void *)GetProcAddress(lib, name); }
static const char *lib_error(void) {
    static char buf[64];
    snprintf(buf, sizeof buf, "Windows error %lu", (unsigned long)GetLastError());
    return buf;
}
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t lib, const char *name) { return dlsym(lib, name); }
static const char *lib_error(void) { return dlerror(); }
#endif

/* ---- FMI 2.0 types (fmi2TypesPlatform.h / fmi2FunctionTypes.h) ---------- */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef char fmi2Byte;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String,
                                   fmi2String, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

static struct {
    const char *(*getVersion)(void);
    const char *(*getTypesPlatform)(void);
    fmi2Component (*instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                 const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
    void (*freeInstance)(fmi2Component);
    fmi2Status (*setDebugLogging)(fmi2Component, fmi2Boolean, size_t, const fmi2String *);
    fmi2Status (*setupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                                  fmi2Real);
    fmi2Status (*enterInit)(fmi2Component);
    fmi2Status (*exitInit)(fmi2Component);
    fmi2Status (*terminate)(fmi2Component);
    fmi2Status (*reset)(fmi2Component);
    fmi2Status (*getReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
    fmi2Status (*setReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
    fmi2Status (*doStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*getState)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*setState)(fmi2Component, fmi2FMUstate);
    fmi2Status (*freeState)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*stateSize)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*serialize)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t);
    fmi2Status (*deserialize)(fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *);
} F;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char buf[4096];
    va_list ap;
    (void)env;
    (void)name;
    if (message == NULL)
        return;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    printf("log: %d %s: %s\n", (int)status, category ? category : "(null)", buf);
    fflush(stdout);
}

static fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

#define CHECK(call)                                                                  \
    do {                                                                             \
        int s_ = (call);                                                             \
        if (s_ != fmi2OK) {                                                          \
            fprintf(stderr, "fmu_run: %s returned %d, expected fmi2OK\n", #call, s_); \
            exit(2);                                                                 \
        }                                                                            \
    } while (0)

static void *sym(lib_t lib, const char *name) {
    void *p = lib_sym(lib, name);
    if (p == NULL) {
        fprintf(stderr, "fmu_run: symbol %s not found: %s\n", name, lib_error());
        exit(3);
    }
    return p;
}

static void load(const char *path) {
    lib_t lib = lib_open(path);
    if (lib == NULL) {
        fprintf(stderr, "fmu_run: cannot load %s: %s\n", path, lib_error());
        exit(3);
    }
#define S(field, name) *(void **)(&F.field) = sym(lib, name)
    S(getVersion, "fmi2GetVersion");
    S(getTypesPlatform, "fmi2GetTypesPlatform");
    S(instantiate, "fmi2Instantiate");
    S(freeInstance, "fmi2FreeInstance");
    S(setDebugLogging, "fmi2SetDebugLogging");
    S(setupExperiment, "fmi2SetupExperiment");
    S(enterInit, "fmi2EnterInitializationMode");
    S(exitInit, "fmi2ExitInitializationMode");
    S(terminate, "fmi2Terminate");
    S(reset, "fmi2Reset");
    S(getReal, "fmi2GetReal");
    S(setReal, "fmi2SetReal");
    S(doStep, "fmi2DoStep");
    S(getState, "fmi2GetFMUstate");
    S(setState, "fmi2SetFMUstate");
    S(freeState, "fmi2FreeFMUstate");
    S(stateSize, "fmi2SerializedFMUstateSize");
    S(serialize, "fmi2SerializeFMUstate");
    S(deserialize, "fmi2DeSerializeFMUstate");
#undef S
}

/* Start values given as set:VR:BITS (run only). */
#define MAX_SETS 16
static fmi2ValueReference set_vr[MAX_SETS];
static fmi2Real set_value[MAX_SETS];
static size_t n_sets;

static fmi2Component start(const char *guid, double stop, int logging) {
    fmi2Component c =
        F.instantiate("fmu_run", fmi2CoSimulation, guid, NULL, &callbacks, 0, logging);
    if (c == NULL) {
        fprintf(stderr, "fmu_run: fmi2Instantiate returned NULL\n");
        exit(2);
    }
    if (n_sets)
        CHECK(F.setReal(c, set_vr, n_sets, set_value));
    CHECK(F.setupExperiment(c, 0, 0.0, 0.0, stop > 0.0, stop));
    CHECK(F.enterInit(c));
    CHECK(F.exitInit(c));
    return c;
}

static uint64_t bits(double x) {
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

/* One line: the time and every value, as bit patterns. */
static void print_point(fmi2Component c, double t, const fmi2ValueReference *vr, size_t n,
                        double *v) {
    if (n)
        CHECK(F.getReal(c, vr, n, v));
    printf("%016" PRIx64, bits(t));
    for (size_t i = 0; i < n; i++)
        printf(" %016" PRIx64, bits(v[i]));
    printf("\n");
}

/* The value references argv[first...]; set:VR:BITS arguments go to set_vr. */
static size_t parse_vrs(int argc, char **argv, int first, fmi2ValueReference **vr) {
    size_t n = 0;
    *vr = calloc(argc > first ? (size_t)(argc - first) : 1, sizeof **vr);
    for (int i = first; i < argc; i++) {
        if (strncmp(argv[i], "set:", 4) == 0) {
            char *end = NULL;
            uint64_t u;
            if (n_sets == MAX_SETS) {
                fprintf(stderr, "fmu_run: more than %d set: arguments\n", MAX_SETS);
                exit(1);
            }
            set_vr[n_sets] = (fmi2ValueReference)strtoul(argv[i] + 4, &end, 10);
            if (*end != ':') {
                fprintf(stderr, "fmu_run: bad argument %s (set:VR:BITS)\n", argv[i]);
                exit(1);
            }
            u = (uint64_t)strtoull(end + 1, NULL, 16);
            memcpy(&set_value[n_sets++], &u, sizeof u);
        } else {
            (*vr)[n++] = (fmi2ValueReference)strtoul(argv[i], NULL, 10);
        }
    }
    return n;
}

static int lifecycle(const char *guid, const fmi2ValueReference *vr, size_t n) {
    double *v = calloc(n ? n : 1, sizeof *v);
    printf("version %s, types platform %s\n", F.getVersion(), F.getTypesPlatform());
    fmi2Component c = start(guid, 0.0, 1);
    CHECK(F.setDebugLogging(c, 0, 0, NULL));
    double t = 0.0;
    for (int i = 0; i < 100; i++, t += 10.0)
        CHECK(F.doStep(c, t, 10.0, 1));
    print_point(c, t, vr, n, v);
    CHECK(F.terminate(c));
    CHECK(F.reset(c));
    CHECK(F.setupExperiment(c, 0, 0.0, 0.0, 0, 0.0));
    CHECK(F.enterInit(c));
    CHECK(F.exitInit(c));
    CHECK(F.doStep(c, 0.0, 10.0, 1));
    print_point(c, 10.0, vr, n, v);
    CHECK(F.terminate(c));
    F.freeInstance(c);
    free(v);
    printf("ok\n");
    return 0;
}

static int run(const char *guid, double stop, double step, const fmi2ValueReference *vr,
               size_t n) {
    double *v = calloc(n ? n : 1, sizeof *v);
    fmi2Component c = start(guid, stop, 0);
    double t = 0.0;
    print_point(c, t, vr, n, v);
    while (t < stop - 1e-9 * step) {
        double h = stop - t < step ? stop - t : step;
        CHECK(F.doStep(c, t, h, 1));
        t += h;
        print_point(c, t, vr, n, v);
    }
    CHECK(F.terminate(c));
    F.freeInstance(c);
    free(v);
    return 0;
}

/* N steps of STEP from t; the values after each step go to out[i*n ...]. */
static double steps(fmi2Component c, double t, double step, int count,
                    const fmi2ValueReference *vr, size_t n, double *out) {
    for (int i = 0; i < count; i++, t += step) {
        CHECK(F.doStep(c, t, step, 1));
        if (n)
            CHECK(F.getReal(c, vr, n, out + (size_t)i * n));
    }
    return t;
}

static int state(const char *guid, double step, int n1, int n2, const fmi2ValueReference *vr,
                 size_t n) {
    size_t m = (size_t)n2 * (n ? n : 1);
    double *ref = calloc(m, sizeof *ref), *again = calloc(m, sizeof *again);
    fmi2Component a = start(guid, 0.0, 0);
    double t = steps(a, 0.0, step, n1, vr, n, ref); /* ref is overwritten below */
    fmi2FMUstate s = NULL;
    CHECK(F.getState(a, &s));
    size_t size = 0;
    CHECK(F.stateSize(a, s, &size));
    fmi2Byte *bytes = malloc(size);
    CHECK(F.serialize(a, s, bytes, size));
    steps(a, t, step, n2, vr, n, ref);

    /* the serialized state in a new instance */
    fmi2Component b = start(guid, 0.0, 0);
    fmi2FMUstate s2 = NULL;
    CHECK(F.deserialize(b, bytes, size, &s2));
    CHECK(F.setState(b, s2));
    steps(b, t, step, n2, vr, n, again);
    int fresh_same = memcmp(ref, again, m * sizeof *ref) == 0;

    /* the live state back in the first instance, after its detour */
    CHECK(F.setState(a, s));
    steps(a, t, step, n2, vr, n, again);
    int back_same = memcmp(ref, again, m * sizeof *ref) == 0;

    printf("state: %zu bytes at t = %g; new instance %s, same instance %s over %d steps\n", size,
           t, fresh_same ? "bit-identical" : "DIFFERS", back_same ? "bit-identical" : "DIFFERS",
           n2);
    CHECK(F.freeState(a, &s));
    CHECK(F.freeState(b, &s2));
    F.freeInstance(a);
    F.freeInstance(b);
    free(bytes);
    free(ref);
    free(again);
    return fresh_same && back_same ? 0 : 2;
}

static int wrongguid(void) {
    fmi2Component c = F.instantiate("fmu_run", fmi2CoSimulation,
                                    "{00000000-0000-0000-0000-000000000000}", NULL, &callbacks,
                                    0, 1);
    if (c != NULL) {
        fprintf(stderr, "fmu_run: a wrong GUID was accepted\n");
        F.freeInstance(c);
        return 2;
    }
    printf("refused\n");
    return 0;
}

int main(int argc, char **argv) {
    fmi2ValueReference *vr = NULL;
    if (argc >= 5 && strcmp(argv[1], "lifecycle") == 0) {
        load(argv[2]);
        size_t n = parse_vrs(argc, argv, 4, &vr);
        return lifecycle(argv[3], vr, n);
    }
    if (argc >= 6 && strcmp(argv[1], "run") == 0) {
        load(argv[2]);
        size_t n = parse_vrs(argc, argv, 6, &vr);
        return run(argv[3], atof(argv[4]), atof(argv[5]), vr, n);
    }
    if (argc >= 7 && strcmp(argv[1], "state") == 0) {
        load(argv[2]);
        size_t n = parse_vrs(argc, argv, 7, &vr);
        return state(argv[3], atof(argv[4]), atoi(argv[5]), atoi(argv[6]), vr, n);
    }
    if (argc == 3 && strcmp(argv[1], "wrongguid") == 0) {
        load(argv[2]);
        return wrongguid();
    }
    fprintf(stderr,
            "usage: fmu_run lifecycle LIB GUID VR... | run LIB GUID STOP STEP [set:VR:BITS...] VR... |\n"
            "       state LIB GUID STEP N1 N2 VR... | wrongguid LIB\n");
    return 1;
}
