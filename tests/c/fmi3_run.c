/*
 * fmi3_run.c: a small portable FMI 3.0 co-simulation host, built from the
 * same source for Linux (cc, dlopen; also cross-compiled for aarch64) and
 * for Windows (x86_64-w64-mingw32-gcc, LoadLibrary), so that every binary
 * of an FMI 3.0 FMU runs exactly the same call sequence
 * (tests/python/test_platforms_fmi3.py). Every Float64 is printed as its
 * IEEE-754 bit pattern (16 hex digits), so two runs compare bit for bit as
 * text.
 *
 * usage:
 *   fmi3_run lifecycle LIB TOKEN VR[xN]...
 *       version string, instantiate with logging, enter/exit initialization,
 *       100 steps of 10 s, fmi3GetFloat64, terminate, reset, initialize
 *       again, one step, terminate, free. Prints "ok".
 *   fmi3_run run LIB TOKEN STOP STEP [set:VR:BITS...] VR[xN]...
 *       from t = 0 to STOP in steps of STEP (the last one shorter): one line
 *       "t v1 v2 ..." after initialization and after every step, all the
 *       variables read in one fmi3GetFloat64 call. VRxN is an array
 *       variable of N elements. Each set:VR:BITS sets Float64 VR to the
 *       double of bit pattern BITS before initialization.
 *   fmi3_run state LIB TOKEN STEP N1 N2 VR[xN]...
 *       N1 steps, get and serialize the FMU state, N2 more steps (the
 *       reference); then the serialized state deserialized and set in a new
 *       instance, and the live state set back in the first one, each runs
 *       the same N2 steps: both must give the reference bit for bit.
 *   fmi3_run wrongtoken LIB
 *       instantiate with a wrong instantiation token: must return NULL.
 * Log messages go to stdout as "log: <status> <category>: <message>".
 * Exit status 0 on success, 2 on an unexpected FMI status or value, 3 when
 * the library or a symbol cannot be loaded, 1 on a usage error.
 */
#define __USE_MINGW_ANSI_STDIO 1
#include <inttypes.h>
#include <stdbool.h>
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

/* ---- FMI 3.0 types (fmi3PlatformTypes.h / fmi3FunctionTypes.h) ---------- */
typedef void *fmi3Instance;
typedef void *fmi3InstanceEnvironment;
typedef void *fmi3FMUState;
typedef uint32_t fmi3ValueReference;
typedef double fmi3Float64;
typedef bool fmi3Boolean;
typedef const char *fmi3String;
typedef uint8_t fmi3Byte;
typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;
typedef void (*fmi3LogMessageCallback)(fmi3InstanceEnvironment, fmi3Status, fmi3String,
                                       fmi3String);

static struct {
    const char *(*getVersion)(void);
    fmi3Instance (*instantiate)(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean,
                                fmi3Boolean, fmi3Boolean, const fmi3ValueReference *, size_t,
                                fmi3InstanceEnvironment, fmi3LogMessageCallback, void *);
    void (*freeInstance)(fmi3Instance);
    fmi3Status (*setDebugLogging)(fmi3Instance, fmi3Boolean, size_t, const fmi3String *);
    fmi3Status (*enterInit)(fmi3Instance, fmi3Boolean, fmi3Float64, fmi3Float64, fmi3Boolean,
                            fmi3Float64);
    fmi3Status (*exitInit)(fmi3Instance);
    fmi3Status (*terminate)(fmi3Instance);
    fmi3Status (*reset)(fmi3Instance);
    fmi3Status (*getFloat64)(fmi3Instance, const fmi3ValueReference *, size_t, fmi3Float64 *,
                             size_t);
    fmi3Status (*setFloat64)(fmi3Instance, const fmi3ValueReference *, size_t,
                             const fmi3Float64 *, size_t);
    fmi3Status (*doStep)(fmi3Instance, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Boolean *,
                         fmi3Boolean *, fmi3Boolean *, fmi3Float64 *);
    fmi3Status (*getState)(fmi3Instance, fmi3FMUState *);
    fmi3Status (*setState)(fmi3Instance, fmi3FMUState);
    fmi3Status (*freeState)(fmi3Instance, fmi3FMUState *);
    fmi3Status (*stateSize)(fmi3Instance, fmi3FMUState, size_t *);
    fmi3Status (*serialize)(fmi3Instance, fmi3FMUState, fmi3Byte *, size_t);
    fmi3Status (*deserialize)(fmi3Instance, const fmi3Byte *, size_t, fmi3FMUState *);
} F;

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    (void)env;
    printf("log: %d %s: %s\n", (int)status, category ? category : "(null)",
           message ? message : "(null)");
    fflush(stdout);
}

#define CHECK(call)                                                                   \
    do {                                                                              \
        int s_ = (call);                                                              \
        if (s_ != fmi3OK) {                                                           \
            fprintf(stderr, "fmi3_run: %s returned %d, expected fmi3OK\n", #call, s_); \
            exit(2);                                                                  \
        }                                                                             \
    } while (0)

static void *sym(lib_t lib, const char *name) {
    void *p = lib_sym(lib, name);
    if (p == NULL) {
        fprintf(stderr, "fmi3_run: symbol %s not found: %s\n", name, lib_error());
        exit(3);
    }
    return p;
}

static void load(const char *path) {
    lib_t lib = lib_open(path);
    if (lib == NULL) {
        fprintf(stderr, "fmi3_run: cannot load %s: %s\n", path, lib_error());
        exit(3);
    }
#define S(field, name) *(void **)(&F.field) = sym(lib, name)
    S(getVersion, "fmi3GetVersion");
    S(instantiate, "fmi3InstantiateCoSimulation");
    S(freeInstance, "fmi3FreeInstance");
    S(setDebugLogging, "fmi3SetDebugLogging");
    S(enterInit, "fmi3EnterInitializationMode");
    S(exitInit, "fmi3ExitInitializationMode");
    S(terminate, "fmi3Terminate");
    S(reset, "fmi3Reset");
    S(getFloat64, "fmi3GetFloat64");
    S(setFloat64, "fmi3SetFloat64");
    S(doStep, "fmi3DoStep");
    S(getState, "fmi3GetFMUState");
    S(setState, "fmi3SetFMUState");
    S(freeState, "fmi3FreeFMUState");
    S(stateSize, "fmi3SerializedFMUStateSize");
    S(serialize, "fmi3SerializeFMUState");
    S(deserialize, "fmi3DeserializeFMUState");
#undef S
}

/* The variables to read: value references and the element count of each. */
typedef struct {
    fmi3ValueReference *vr;
    size_t n_vr;
    size_t n_values;
} reads_t;

/* Start values given as set:VR:BITS (run only). */
#define MAX_SETS 16
static fmi3ValueReference set_vr[MAX_SETS];
static fmi3Float64 set_value[MAX_SETS];
static size_t n_sets;

static fmi3Instance instantiate(const char *token, int logging) {
    fmi3Instance c =
        F.instantiate("fmi3_run", token, NULL, false, logging, false, false, NULL, 0, NULL, logger, NULL);
    if (c == NULL) {
        fprintf(stderr, "fmi3_run: fmi3InstantiateCoSimulation returned NULL\n");
        exit(2);
    }
    return c;
}

static void initialize(fmi3Instance c, double stop) {
    if (n_sets)
        CHECK(F.setFloat64(c, set_vr, n_sets, set_value, n_sets));
    CHECK(F.enterInit(c, false, 0.0, 0.0, stop > 0.0, stop));
    CHECK(F.exitInit(c));
}

static fmi3Instance start(const char *token, double stop, int logging) {
    fmi3Instance c = instantiate(token, logging);
    initialize(c, stop);
    return c;
}

static uint64_t bits(double x) {
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

/* One fmi3DoStep that must complete whole. */
static void step(fmi3Instance c, double t, double h) {
    fmi3Boolean event = true, terminate = true, early = true;
    fmi3Float64 last = -1.0;
    CHECK(F.doStep(c, t, h, true, &event, &terminate, &early, &last));
    if (event || terminate || early || last != t + h) {
        fprintf(stderr, "fmi3_run: fmi3DoStep at %g: event %d terminate %d early %d last %g\n", t,
                event, terminate, early, last);
        exit(2);
    }
}

/* One line: the time and every value, as bit patterns. */
static void print_point(fmi3Instance c, double t, const reads_t *r, double *v) {
    if (r->n_vr)
        CHECK(F.getFloat64(c, r->vr, r->n_vr, v, r->n_values));
    printf("%016" PRIx64, bits(t));
    for (size_t i = 0; i < r->n_values; i++)
        printf(" %016" PRIx64, bits(v[i]));
    printf("\n");
}

/* The variables argv[first...] (VR or VRxN); set:VR:BITS go to set_vr. */
static reads_t parse_reads(int argc, char **argv, int first) {
    reads_t r = {calloc(argc > first ? (size_t)(argc - first) : 1, sizeof(fmi3ValueReference)), 0,
                 0};
    for (int i = first; i < argc; i++) {
        char *end = NULL;
        if (strncmp(argv[i], "set:", 4) == 0) {
            uint64_t u;
            if (n_sets == MAX_SETS) {
                fprintf(stderr, "fmi3_run: more than %d set: arguments\n", MAX_SETS);
                exit(1);
            }
            set_vr[n_sets] = (fmi3ValueReference)strtoul(argv[i] + 4, &end, 10);
            if (*end != ':') {
                fprintf(stderr, "fmi3_run: bad argument %s (set:VR:BITS)\n", argv[i]);
                exit(1);
            }
            u = (uint64_t)strtoull(end + 1, NULL, 16);
            memcpy(&set_value[n_sets++], &u, sizeof u);
            continue;
        }
        r.vr[r.n_vr++] = (fmi3ValueReference)strtoul(argv[i], &end, 10);
        r.n_values += *end == 'x' ? (size_t)strtoul(end + 1, NULL, 10) : 1;
    }
    return r;
}

static int lifecycle(const char *token, const reads_t *r) {
    double *v = calloc(r->n_values ? r->n_values : 1, sizeof *v);
    printf("version %s\n", F.getVersion());
    fmi3Instance c = start(token, 0.0, 1);
    CHECK(F.setDebugLogging(c, false, 0, NULL));
    double t = 0.0;
    for (int i = 0; i < 100; i++, t += 10.0)
        step(c, t, 10.0);
    print_point(c, t, r, v);
    CHECK(F.terminate(c));
    CHECK(F.reset(c));
    initialize(c, 0.0);
    step(c, 0.0, 10.0);
    print_point(c, 10.0, r, v);
    CHECK(F.terminate(c));
    F.freeInstance(c);
    free(v);
    printf("ok\n");
    return 0;
}

static int run(const char *token, double stop, double h, const reads_t *r) {
    double *v = calloc(r->n_values ? r->n_values : 1, sizeof *v);
    fmi3Instance c = start(token, stop, 0);
    double t = 0.0;
    print_point(c, t, r, v);
    while (t < stop - 1e-9 * h) {
        double dt = stop - t < h ? stop - t : h;
        step(c, t, dt);
        t += dt;
        print_point(c, t, r, v);
    }
    CHECK(F.terminate(c));
    F.freeInstance(c);
    free(v);
    return 0;
}

/* COUNT steps of H from t; the values after each go to out[i * n_values ...]. */
static double steps(fmi3Instance c, double t, double h, int count, const reads_t *r, double *out) {
    for (int i = 0; i < count; i++, t += h) {
        step(c, t, h);
        if (r->n_vr)
            CHECK(F.getFloat64(c, r->vr, r->n_vr, out + (size_t)i * r->n_values, r->n_values));
    }
    return t;
}

static int state(const char *token, double h, int n1, int n2, const reads_t *r) {
    size_t m = (size_t)n2 * (r->n_values ? r->n_values : 1);
    double *ref = calloc(m, sizeof *ref), *again = calloc(m, sizeof *again);
    fmi3Instance a = start(token, 0.0, 0);
    double t = steps(a, 0.0, h, n1, r, ref); /* ref is overwritten below */
    fmi3FMUState s = NULL;
    CHECK(F.getState(a, &s));
    size_t size = 0;
    CHECK(F.stateSize(a, s, &size));
    fmi3Byte *bytes = malloc(size);
    CHECK(F.serialize(a, s, bytes, size));
    steps(a, t, h, n2, r, ref);

    fmi3Instance b = start(token, 0.0, 0);
    fmi3FMUState s2 = NULL;
    CHECK(F.deserialize(b, bytes, size, &s2));
    CHECK(F.setState(b, s2));
    steps(b, t, h, n2, r, again);
    int fresh_same = memcmp(ref, again, m * sizeof *ref) == 0;

    CHECK(F.setState(a, s));
    steps(a, t, h, n2, r, again);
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

static int wrongtoken(void) {
    fmi3Instance c = F.instantiate("fmi3_run", "{00000000-0000-0000-0000-000000000000}", NULL,
                                   false, true, false, false, NULL, 0, NULL, logger, NULL);
    if (c != NULL) {
        fprintf(stderr, "fmi3_run: a wrong instantiation token was accepted\n");
        F.freeInstance(c);
        return 2;
    }
    printf("refused\n");
    return 0;
}

int main(int argc, char **argv) {
    if (argc >= 4 && strcmp(argv[1], "lifecycle") == 0) {
        load(argv[2]);
        reads_t r = parse_reads(argc, argv, 4);
        return lifecycle(argv[3], &r);
    }
    if (argc >= 6 && strcmp(argv[1], "run") == 0) {
        load(argv[2]);
        reads_t r = parse_reads(argc, argv, 6);
        return run(argv[3], atof(argv[4]), atof(argv[5]), &r);
    }
    if (argc >= 7 && strcmp(argv[1], "state") == 0) {
        load(argv[2]);
        reads_t r = parse_reads(argc, argv, 7);
        return state(argv[3], atof(argv[4]), atoi(argv[5]), atoi(argv[6]), &r);
    }
    if (argc == 3 && strcmp(argv[1], "wrongtoken") == 0) {
        load(argv[2]);
        return wrongtoken();
    }
    fprintf(stderr,
            "usage: fmi3_run lifecycle LIB TOKEN VR[xN]... | run LIB TOKEN STOP STEP [set:VR:BITS...] "
            "VR[xN]... |\n       state LIB TOKEN STEP N1 N2 VR[xN]... | wrongtoken LIB\n");
    return 1;
}
