/*
 * fmu_cycles.c: a minimal FMI 2.0 co-simulation host for memory checking.
 *
 * Loads Tether.so with dlopen and runs N full life cycles of one instance:
 *   instantiate, setupExperiment, [setInteger tether.segments], enter/exit
 *   initialization, doStep x STEPS, getReal, getFMUstate,
 *   serializedFMUstateSize, serializeFMUstate, deSerializeFMUstate,
 *   setFMUstate (both states), freeFMUstate (both), one more doStep,
 *   terminate, freeInstance.
 * Every 10th cycle also exercises error paths and fmi2Reset: fmi2DoStep before
 * initialization (must not return OK), fmi2Reset, then re-initialization.
 *
 * Meant to be run under valgrind (tests/python/test_memcheck.py). Any
 * unexpected status prints a message and exits non-zero. Depends only on libc
 * and libdl; the FMI 2.0 types are declared here.
 *
 * usage: fmu_cycles SO GUID RESOURCE_URI|NULL [N [VR_SEGMENTS SEGMENTS VR_OUT...]]
 */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- FMI 2.0 types (fmi2TypesPlatform.h / fmi2FunctionTypes.h) ---------- */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String,
                                   fmi2String, ...);
typedef void *(*fmi2CallbackAllocateMemory)(size_t, size_t);
typedef void (*fmi2CallbackFreeMemory)(void *);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);

typedef struct {
    fmi2CallbackLogger logger;
    fmi2CallbackAllocateMemory allocateMemory;
    fmi2CallbackFreeMemory freeMemory;
    fmi2StepFinished stepFinished;
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*fmi2InstantiateTYPE)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                             const fmi2CallbackFunctions *, fmi2Boolean,
                                             fmi2Boolean);
typedef void (*fmi2FreeInstanceTYPE)(fmi2Component);
typedef fmi2Status (*fmi2SetupExperimentTYPE)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real,
                                              fmi2Boolean, fmi2Real);
typedef fmi2Status (*fmi2ComponentFnTYPE)(fmi2Component); /* enter/exit init, terminate, reset */
typedef fmi2Status (*fmi2GetRealTYPE)(fmi2Component, const fmi2ValueReference *, size_t,
                                      fmi2Real *);
typedef fmi2Status (*fmi2SetIntegerTYPE)(fmi2Component, const fmi2ValueReference *, size_t,
                                         const fmi2Integer *);
typedef fmi2Status (*fmi2DoStepTYPE)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef fmi2Status (*fmi2GetFMUstateTYPE)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*fmi2SetFMUstateTYPE)(fmi2Component, fmi2FMUstate);
typedef fmi2Status (*fmi2FreeFMUstateTYPE)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*fmi2SerializedFMUstateSizeTYPE)(fmi2Component, fmi2FMUstate, size_t *);
typedef fmi2Status (*fmi2SerializeFMUstateTYPE)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t);
typedef fmi2Status (*fmi2DeSerializeFMUstateTYPE)(fmi2Component, const fmi2Byte *, size_t,
                                                  fmi2FMUstate *);

static struct {
    fmi2InstantiateTYPE instantiate;
    fmi2FreeInstanceTYPE freeInstance;
    fmi2SetupExperimentTYPE setupExperiment;
    fmi2ComponentFnTYPE enterInit, exitInit, terminate, reset;
    fmi2GetRealTYPE getReal;
    fmi2SetIntegerTYPE setInteger;
    fmi2DoStepTYPE doStep;
    fmi2GetFMUstateTYPE getState;
    fmi2SetFMUstateTYPE setState;
    fmi2FreeFMUstateTYPE freeState;
    fmi2SerializedFMUstateSizeTYPE stateSize;
    fmi2SerializeFMUstateTYPE serialize;
    fmi2DeSerializeFMUstateTYPE deserialize;
} F;

/* ---- callbacks --------------------------------------------------------- */
static unsigned long n_messages;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char buf[4096];
    va_list ap;
    (void)env;
    (void)name;
    (void)status;
    (void)category;
    if (message == NULL)
        return;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    n_messages++; /* formatted (so valgrind checks the arguments), then discarded */
}

/* ---- helpers ----------------------------------------------------------- */
static const char *status_name(int s) {
    static const char *names[] = {"fmi2OK",    "fmi2Warning", "fmi2Discard",
                                  "fmi2Error", "fmi2Fatal",   "fmi2Pending"};
    return (s >= 0 && s <= 5) ? names[s] : "(invalid status)";
}

static int cycle_no;

#define CHECK(call)                                                                          \
    do {                                                                                     \
        int s_ = (call);                                                                     \
        if (s_ != fmi2OK) {                                                                  \
            fprintf(stderr, "fmu_cycles: cycle %d: %s returned %s (%d), expected fmi2OK\n", \
                    cycle_no, #call, status_name(s_), s_);                                   \
            exit(2);                                                                         \
        }                                                                                    \
    } while (0)

static void *sym(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (p == NULL) {
        fprintf(stderr, "fmu_cycles: dlsym(%s) failed: %s\n", name, dlerror());
        exit(3);
    }
    return p;
}

#define STEPS 3
#define STEP_SIZE 10.0
#define MAX_OUT 16

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr,
                "usage: %s SO GUID RESOURCE_URI|NULL [N [VR_SEGMENTS SEGMENTS VR_OUT...]]\n",
                argv[0]);
        return 1;
    }
    const char *so = argv[1], *guid = argv[2];
    const char *resources = strcmp(argv[3], "NULL") == 0 ? NULL : argv[3];
    int n = argc > 4 ? atoi(argv[4]) : 1000;
    int have_segments = argc > 6;
    fmi2ValueReference vr_segments = have_segments ? (fmi2ValueReference)strtoul(argv[5], 0, 10) : 0;
    fmi2Integer segments = have_segments ? atoi(argv[6]) : 0;
    fmi2ValueReference vr_out[MAX_OUT];
    size_t n_out = 0;
    for (int i = 7; i < argc && n_out < MAX_OUT; i++)
        vr_out[n_out++] = (fmi2ValueReference)strtoul(argv[i], 0, 10);
    if (n <= 0) {
        fprintf(stderr, "fmu_cycles: bad cycle count %s\n", argv[4]);
        return 1;
    }

    void *lib = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    if (lib == NULL) {
        fprintf(stderr, "fmu_cycles: dlopen(%s) failed: %s\n", so, dlerror());
        return 3;
    }
    F.instantiate = (fmi2InstantiateTYPE)sym(lib, "fmi2Instantiate");
    F.freeInstance = (fmi2FreeInstanceTYPE)sym(lib, "fmi2FreeInstance");
    F.setupExperiment = (fmi2SetupExperimentTYPE)sym(lib, "fmi2SetupExperiment");
    F.enterInit = (fmi2ComponentFnTYPE)sym(lib, "fmi2EnterInitializationMode");
    F.exitInit = (fmi2ComponentFnTYPE)sym(lib, "fmi2ExitInitializationMode");
    F.terminate = (fmi2ComponentFnTYPE)sym(lib, "fmi2Terminate");
    F.reset = (fmi2ComponentFnTYPE)sym(lib, "fmi2Reset");
    F.getReal = (fmi2GetRealTYPE)sym(lib, "fmi2GetReal");
    F.setInteger = (fmi2SetIntegerTYPE)sym(lib, "fmi2SetInteger");
    F.doStep = (fmi2DoStepTYPE)sym(lib, "fmi2DoStep");
    F.getState = (fmi2GetFMUstateTYPE)sym(lib, "fmi2GetFMUstate");
    F.setState = (fmi2SetFMUstateTYPE)sym(lib, "fmi2SetFMUstate");
    F.freeState = (fmi2FreeFMUstateTYPE)sym(lib, "fmi2FreeFMUstate");
    F.stateSize = (fmi2SerializedFMUstateSizeTYPE)sym(lib, "fmi2SerializedFMUstateSize");
    F.serialize = (fmi2SerializeFMUstateTYPE)sym(lib, "fmi2SerializeFMUstate");
    F.deserialize = (fmi2DeSerializeFMUstateTYPE)sym(lib, "fmi2DeSerializeFMUstate");

    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    unsigned long misuse_calls = 0, resets = 0, steps = 0;
    size_t state_bytes = 0;
    double checksum = 0.0;

    for (cycle_no = 1; cycle_no <= n; cycle_no++) {
        /* logging on every 10th cycle, so the logger's formatting path runs too */
        int extra = (cycle_no % 10) == 1;
        fmi2Component c = F.instantiate("tether", fmi2CoSimulation, guid, resources, &cb,
                                        fmi2False, extra ? fmi2True : fmi2False);
        if (c == NULL) {
            fprintf(stderr, "fmu_cycles: cycle %d: fmi2Instantiate returned NULL\n", cycle_no);
            return 2;
        }

        if (extra) {
            /* misuse: doStep before initialization must fail (not OK) */
            int s = F.doStep(c, 0.0, STEP_SIZE, fmi2True);
            if (s != fmi2Error && s != fmi2Fatal && s != fmi2Discard) {
                fprintf(stderr,
                        "fmu_cycles: cycle %d: fmi2DoStep before initialization returned %s, "
                        "expected an error\n",
                        cycle_no, status_name(s));
                return 2;
            }
            misuse_calls++;
            if (s == fmi2Fatal) {
                fprintf(stderr, "fmu_cycles: cycle %d: misuse returned fmi2Fatal\n", cycle_no);
                return 2;
            }
            /* an initialized instance, reset back to instantiated */
            CHECK(F.setupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
            if (have_segments)
                CHECK(F.setInteger(c, &vr_segments, 1, &segments));
            CHECK(F.enterInit(c));
            CHECK(F.exitInit(c));
            CHECK(F.doStep(c, 0.0, STEP_SIZE, fmi2True));
            CHECK(F.reset(c));
            resets++;
        }

        CHECK(F.setupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
        if (have_segments)
            CHECK(F.setInteger(c, &vr_segments, 1, &segments));
        CHECK(F.enterInit(c));
        CHECK(F.exitInit(c));

        double t = 0.0;
        for (int k = 0; k < STEPS; k++) {
            CHECK(F.doStep(c, t, STEP_SIZE, fmi2True));
            t += STEP_SIZE;
            steps++;
        }
        fmi2Real out[MAX_OUT];
        if (n_out) {
            CHECK(F.getReal(c, vr_out, n_out, out));
            for (size_t i = 0; i < n_out; i++)
                checksum += out[i];
        }

        fmi2FMUstate s1 = NULL, s2 = NULL;
        CHECK(F.getState(c, &s1));
        size_t size = 0;
        CHECK(F.stateSize(c, s1, &size));
        if (size == 0) {
            fprintf(stderr, "fmu_cycles: cycle %d: serialized state size is 0\n", cycle_no);
            return 2;
        }
        fmi2Byte *bytes = malloc(size);
        if (bytes == NULL) {
            fprintf(stderr, "fmu_cycles: malloc(%zu) failed\n", size);
            return 2;
        }
        CHECK(F.serialize(c, s1, bytes, size));
        CHECK(F.deserialize(c, bytes, size, &s2));
        free(bytes);
        state_bytes = size;

        CHECK(F.doStep(c, t, STEP_SIZE, fmi2True)); /* move on, then go back */
        CHECK(F.setState(c, s2));
        CHECK(F.setState(c, s1));
        if (n_out) {
            fmi2Real back[MAX_OUT];
            CHECK(F.getReal(c, vr_out, n_out, back));
            for (size_t i = 0; i < n_out; i++)
                if (back[i] != out[i]) {
                    fprintf(stderr,
                            "fmu_cycles: cycle %d: output %zu after fmi2SetFMUstate is %.17g, "
                            "expected %.17g\n",
                            cycle_no, i, back[i], out[i]);
                    return 2;
                }
        }
        CHECK(F.freeState(c, &s1));
        CHECK(F.freeState(c, &s2));
        if (s1 != NULL || s2 != NULL) {
            fprintf(stderr, "fmu_cycles: cycle %d: fmi2FreeFMUstate did not NULL the state\n",
                    cycle_no);
            return 2;
        }

        CHECK(F.doStep(c, t, STEP_SIZE, fmi2True));
        steps++;
        CHECK(F.terminate(c));
        F.freeInstance(c);
    }

    if (dlclose(lib) != 0) {
        fprintf(stderr, "fmu_cycles: dlclose failed: %s\n", dlerror());
        return 3;
    }
    printf("fmu_cycles: cycles=%d steps=%lu resets=%lu misuse_calls=%lu messages=%lu "
           "state_bytes=%zu checksum=%.6g\n",
           n, steps, resets, misuse_calls, n_messages, state_bytes, checksum);
    return 0;
}
