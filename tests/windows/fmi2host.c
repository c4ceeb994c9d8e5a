/* A minimal FMI 2.0 co-simulation host for Windows, independent of boomsim (built with
 * mingw-w64 and run under Wine by tests/test_windows.py).
 *
 * usage: fmi2host.exe DIR IDENTIFIER GUID STEPS DT [SET...] -- VR[,VR...]
 *   DIR         the unpacked FMU (a Windows path); the library is
 *               DIR\binaries\win64\IDENTIFIER.dll, the resources DIR\resources
 *   STEPS, DT   fmi2DoStep STEPS times from t = 0 with communication step DT
 *   SET         r:VR=VALUE, i:VR=VALUE, b:VR=0|1 or s:VR=TEXT, set in initialisation mode
 *   VR,...      the Real outputs read with fmi2GetReal after the last step
 *
 * It goes through the standard's sequence: fmi2Instantiate, fmi2SetupExperiment,
 * fmi2EnterInitializationMode, the sets, fmi2ExitInitializationMode, STEPS x fmi2DoStep,
 * fmi2GetReal, fmi2Terminate, fmi2FreeInstance. On the way it checks the FMU-state copies
 * (state taken after STEPS/2 steps, restored after the last step: the second half must
 * give bitwise the same outputs) and an error through the logger (fmi2SetReal of an
 * unknown value reference must return fmi2Error and log a message).
 *
 * Build: x86_64-w64-mingw32-gcc -I FMI2_HEADERS -o fmi2host.exe fmi2host.c, with
 * FMI2_HEADERS the standard's header folder (the fmi-sys crate's fmi-standard2/headers).
 *
 * Output on stdout, one item a line: "out VR VALUE" (%.17g), "state identical",
 * "unknown-vr STATUS MESSAGE", "log STATUS CATEGORY MESSAGE" for every message logged with
 * a status other than fmi2OK (all are counted), and "ok" at the end. Any failure prints
 * "error: ..." on stderr and exits with 1. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <windows.h>

#include "fmi2FunctionTypes.h" /* the standard's own headers (FMI 2.0.x, from fmi-sys) */

#define MAX_OUTPUTS 256

static char last_message[4096];
static int messages;

static void fail(const char *what, ...) {
    va_list args;
    va_start(args, what);
    fputs("error: ", stderr);
    vfprintf(stderr, what, args);
    fputc('\n', stderr);
    va_end(args);
    exit(1);
}

/* The FMU's logger: the message is a printf format with its arguments. */
static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    (void)instance;
    va_start(args, message);
    vsnprintf(last_message, sizeof last_message, message ? message : "", args);
    va_end(args);
    messages++;
    if (status != fmi2OK) {
        printf("log %d %s %s\n", (int)status, category ? category : "", last_message);
    }
}

static void *symbol(HMODULE lib, const char *name) {
    void *f = (void *)GetProcAddress(lib, name);
    if (!f) {
        fail("the DLL does not export %s", name);
    }
    return f;
}

/* The library's fmi2NAME, typed by the standard's fmi2NAMETYPE. */
#define FMI2(NAME) ((fmi2##NAME##TYPE *)symbol(lib, "fmi2" #NAME))

static void check(fmi2Status status, const char *call) {
    if (status != fmi2OK) {
        fail("%s returned status %d (last message: %s)", call, (int)status, last_message);
    }
}

/* file:///C:/a/b for C:\a\b, percent-encoding all but unreserved characters. */
static void resource_uri(const char *dir, char *out, size_t size) {
    char full[MAX_PATH];
    DWORD n = GetFullPathNameA(dir, sizeof full, full, NULL);
    size_t k = 0;
    if (n == 0 || n >= sizeof full) {
        fail("cannot resolve the directory %s", dir);
    }
    k += (size_t)snprintf(out, size, "file:///");
    for (const char *p = full; *p && k + 4 < size; p++) {
        unsigned char c = (unsigned char)*p;
        if (c == '\\') {
            out[k++] = '/';
        } else if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                   strchr("/:-_.~", c)) {
            out[k++] = (char)c;
        } else {
            k += (size_t)snprintf(out + k, size - k, "%%%02X", c);
        }
    }
    if (k > 0 && out[k - 1] != '/') {
        out[k++] = '/';
    }
    snprintf(out + k, size - k, "resources");
}

static size_t parse_refs(const char *text, fmi2ValueReference *refs) {
    size_t n = 0;
    char *copy = _strdup(text);
    for (char *t = strtok(copy, ","); t; t = strtok(NULL, ",")) {
        if (n == MAX_OUTPUTS) {
            fail("more than %d outputs", MAX_OUTPUTS);
        }
        refs[n++] = (fmi2ValueReference)strtoul(t, NULL, 10);
    }
    free(copy);
    return n;
}

int main(int argc, char **argv) {
    if (argc < 8) {
        fail("usage: fmi2host.exe DIR IDENTIFIER GUID STEPS DT [SET...] -- VR[,VR...]");
    }
    const char *dir = argv[1], *identifier = argv[2], *guid = argv[3];
    long steps = strtol(argv[4], NULL, 10);
    double dt = strtod(argv[5], NULL);
    if (steps < 2 || !(dt > 0)) {
        fail("STEPS must be at least 2 and DT positive");
    }
    int separator = 0;
    for (int i = 6; i < argc; i++) {
        if (strcmp(argv[i], "--") == 0) {
            separator = i;
            break;
        }
    }
    if (!separator || separator + 1 >= argc) {
        fail("missing -- VR[,VR...] after the sets");
    }
    fmi2ValueReference outputs[MAX_OUTPUTS];
    size_t n_outputs = parse_refs(argv[separator + 1], outputs);

    char path[MAX_PATH];
    snprintf(path, sizeof path, "%s\\binaries\\win64\\%s.dll", dir, identifier);
    HMODULE lib = LoadLibraryA(path);
    if (!lib) {
        fail("LoadLibrary(%s) failed: error %lu", path, (unsigned long)GetLastError());
    }
    fmi2GetVersionTYPE *get_version = FMI2(GetVersion);
    fmi2GetTypesPlatformTYPE *get_platform = FMI2(GetTypesPlatform);
    fmi2InstantiateTYPE *instantiate = FMI2(Instantiate);
    fmi2FreeInstanceTYPE *free_instance = FMI2(FreeInstance);
    fmi2SetupExperimentTYPE *setup = FMI2(SetupExperiment);
    fmi2EnterInitializationModeTYPE *enter_init = FMI2(EnterInitializationMode);
    fmi2ExitInitializationModeTYPE *exit_init = FMI2(ExitInitializationMode);
    fmi2TerminateTYPE *terminate = FMI2(Terminate);
    fmi2GetRealTYPE *get_real = FMI2(GetReal);
    fmi2SetRealTYPE *set_real = FMI2(SetReal);
    fmi2SetIntegerTYPE *set_integer = FMI2(SetInteger);
    fmi2SetBooleanTYPE *set_boolean = FMI2(SetBoolean);
    fmi2SetStringTYPE *set_string = FMI2(SetString);
    fmi2DoStepTYPE *do_step = FMI2(DoStep);
    fmi2GetFMUstateTYPE *get_state = FMI2(GetFMUstate);
    fmi2SetFMUstateTYPE *set_state = FMI2(SetFMUstate);
    fmi2FreeFMUstateTYPE *free_state = FMI2(FreeFMUstate);
    printf("version %s\nplatform %s\n", get_version(), get_platform());

    char uri[3 * MAX_PATH + 32];
    resource_uri(dir, uri, sizeof uri);
    printf("resources %s\n", uri);
    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmi2Component c = instantiate("host", fmi2CoSimulation, guid, uri, &callbacks, 0, 1);
    if (!c) {
        fail("fmi2Instantiate returned NULL (last message: %s)", last_message);
    }
    check(setup(c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
    check(enter_init(c), "fmi2EnterInitializationMode");
    for (int i = 6; i < separator; i++) {
        char kind = argv[i][0];
        char *eq = strchr(argv[i], '=');
        if (argv[i][1] != ':' || !eq) {
            fail("bad set %s (want r:VR=VALUE, i:, b: or s:)", argv[i]);
        }
        fmi2ValueReference vr = (fmi2ValueReference)strtoul(argv[i] + 2, NULL, 10);
        const char *value = eq + 1;
        fmi2Status status;
        if (kind == 'r') {
            fmi2Real x = strtod(value, NULL);
            status = set_real(c, &vr, 1, &x);
        } else if (kind == 'i' || kind == 'b') {
            fmi2Integer x = (fmi2Integer)strtol(value, NULL, 10);
            status = kind == 'i' ? set_integer(c, &vr, 1, &x) : set_boolean(c, &vr, 1, &x);
        } else if (kind == 's') {
            status = set_string(c, &vr, 1, &value);
        } else {
            fail("bad set kind in %s", argv[i]);
        }
        check(status, argv[i]);
    }
    check(exit_init(c), "fmi2ExitInitializationMode");

    long half = steps / 2;
    fmi2FMUstate state = NULL;
    for (long k = 0; k < steps; k++) {
        if (k == half) {
            check(get_state(c, &state), "fmi2GetFMUstate");
        }
        check(do_step(c, (double)k * dt, dt, 0), "fmi2DoStep");
    }
    static fmi2Real values[MAX_OUTPUTS], again[MAX_OUTPUTS];
    check(get_real(c, outputs, n_outputs, values), "fmi2GetReal");
    for (size_t i = 0; i < n_outputs; i++) {
        printf("out %u %.17g\n", outputs[i], values[i]);
    }

    /* the second half again from the saved state */
    check(set_state(c, state), "fmi2SetFMUstate");
    for (long k = half; k < steps; k++) {
        check(do_step(c, (double)k * dt, dt, 0), "fmi2DoStep after fmi2SetFMUstate");
    }
    check(get_real(c, outputs, n_outputs, again), "fmi2GetReal after fmi2SetFMUstate");
    if (memcmp(values, again, n_outputs * sizeof values[0]) != 0) {
        fail("the outputs after restoring the FMU state differ from the first run");
    }
    check(free_state(c, &state), "fmi2FreeFMUstate");
    printf("state identical\n");

    /* an error goes through the logger and changes nothing */
    fmi2ValueReference unknown = 999999;
    fmi2Real x = 1.0;
    int before = messages;
    fmi2Status status = set_real(c, &unknown, 1, &x);
    if (status != fmi2Error || messages == before) {
        fail("fmi2SetReal of an unknown value reference returned %d and logged %d messages",
             (int)status, messages - before);
    }
    printf("unknown-vr %d %s\n", (int)status, last_message);

    check(terminate(c), "fmi2Terminate");
    free_instance(c);
    FreeLibrary(lib);
    printf("ok\n");
    return 0;
}
