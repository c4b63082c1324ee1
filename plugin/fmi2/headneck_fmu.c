/*
 * headneck_fmu.c - the neck as an FMI 2.0 Co-Simulation FMU
 * (headneck_female35.fmu), on the plugin's C ABI (plugin/headneck_plugin.h).
 *
 * Variables: fmu_variables.h. The model file and the load case that give the
 * case's settled posture are in the FMU's resources/ folder.
 *
 * Inputs follow FMI 2.0: values at the current communication point t. Over
 * fmi2DoStep(t, h) the FMU extrapolates T1's motion from them: the
 * acceleration linearly, with the rate of change between the last two
 * communication points (held constant on the first step), and pose and
 * velocity as its exact integrals; the neck integrates across the step
 * with that motion (the ABI's interpolation reproduces it exactly).
 * Gravity is held over the step. Outputs depend directly on the inputs at
 * the same instant (the load on T1 holds the reaction to T1's
 * acceleration): after fmi2SetReal of inputs, fmi2GetReal of outputs
 * gives the outputs for them. Outputs read after fmi2DoStep and before new
 * inputs are the neck at the step's end with the inputs given before the
 * step (FMI 2.0's piecewise-constant inputs): a master that reads before it
 * sets the new inputs sees the T1-dependent outputs one step late.
 *
 * Errors (illegal arguments, NaN or out-of-range inputs and parameters,
 * calls out of order, a failed step) return fmi2Error with a message
 * through the logger that names the fmi2 function called; the instance
 * then accepts fmi2SetFMUstate, fmi2Reset, fmi2FreeInstance and getters
 * (FMI 2.0 §2.1.3). The FMU state (fmi2GetFMUstate) is the neck's whole
 * state (hnp_neck_save_state) and the FMU's own, with a marker, a format
 * version, the FMU's guid, a hash of its model file and an FNV-1a 64
 * checksum; setting it replays bit for bit, and a corrupted, truncated or
 * foreign state is refused.
 */
#include "fmu_variables.h"
#include "base/hash.h"
#include "hn_fmi2.h"
#include "plugin/headneck_plugin.h"
#include "plugin/headneck_plugin_internal.h"
#include "model/neck.h"

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef HN_FMU_GUID
#error "HN_FMU_GUID (modelDescription.xml's guid) must be defined by the build"
#endif
/* the bundled models, resources/models/NAME.yaml, by the parameter model's value */
static const char *const MODEL_NAMES[HN_FMU_MODEL_MAX + 1] = {
#define HN_FMU_MODEL_NAME(k, name) [k] = name,
    HN_FMU_MODELS(HN_FMU_MODEL_NAME)
#undef HN_FMU_MODEL_NAME
};
static const char *const CONTROL_NAMES[3] = {"none", "posture", "posture+reflex"};

typedef enum {
    MODE_INSTANTIATED,
    MODE_INITIALIZATION,
    MODE_STEP,
    MODE_TERMINATED,
    MODE_ERROR
} mode;

enum { NIN = 11 }; /* t1_x_host_m .. gravity_z_mps2, value references 10 .. 20 */
enum { NIN2 = 9 }; /* restraint_x .. head_load_my, value references 43 .. 51 (ABI 3) */

/* The FMU's own part of its state. */
typedef struct fmu_core {
    int mode;
    double time_s;
    int case_number, passive;
    int control; /* 0 none, 1 posture, 2 posture+reflex (the parameter control) */
    int model;   /* the parameter model: 1.. a bundled model, 0 control's choice */
    double stiffness_scale, damping_factor;
    double in[NIN];     /* inputs as set, at time_s */
    double prev_acc[3]; /* T1's acceleration at the previous communication point */
    double prev_h;      /* the step from there (0: none yet) */
    double rel0_rad;    /* head angle rel. T1 at the start (head_rel_t1_deg's zero) */
    int started;        /* the neck runs */
    int inputs_applied; /* the neck's T1 state is in[] */
    /* the head restraint and the external head load (ABI 3) */
    int head_restraint;
    double backset_mm, hr_height_mm;
    double in2[NIN2]; /* restraint pose, velocity; head load; at time_s */
} fmu_core;

typedef struct fmu {
    const fmi2CallbackFunctions *cb;
    char *name;
    int log_calls;
    char path[HN_FMU_MODEL_MAX + 1][1400]; /* the bundled models' files, by model (1..) */
    uint64_t hash[HN_FMU_MODEL_MAX + 1];   /* FNV-1a 64 of their bytes */
    hnp_neck *neck;
    hnp_output out;
    fmu_core c;
} fmu;

/* A saved state, in memory as serialized: a header that identifies the
 * FMU, the core, the checksum (FNV-1a 64 of the header and core before it
 * and of the neck's bytes), then the neck's own saved state (with its own
 * checksum and model fingerprint). */
typedef struct saved {
    char magic[8];
    uint32_t version, header_size; /* SAVED_VERSION, sizeof(saved) */
    char guid[40];                 /* HN_FMU_GUID */
    uint64_t model_hash;           /* the FMU's model file's */
    uint64_t neck_size;            /* bytes after the header (0 until the neck starts) */
    fmu_core c;
    uint64_t checksum;
    unsigned char neck[]; /* neck_size bytes, when c.started */
} saved;
static const char SAVED_MAGIC[8] = {'H', 'N', 'F', 'M', 'U', 'S', 'T', 'A'};
#define SAVED_VERSION                                                                              \
    5u /* 2: guid, model hash, checksum; 3: control; 4: the head restraint; 5: model */
#define MAX_NECK_STATE 65536u /* far above the neck's (hnp_neck_state_size) */
_Static_assert(sizeof HN_FMU_GUID <= sizeof((saved *)0)->guid, "the guid fits the saved state");

/* ---- logging -------------------------------------------------------- */

static void vlog_to(const fmi2CallbackFunctions *cb, const char *name, fmi2Status st,
                    const char *category, const char *fmt, va_list ap)
{
    if (!cb || !cb->logger)
        return;
    char text[1200], escaped[2400];
    vsnprintf(text, sizeof text, fmt, ap);
    size_t j = 0; /* the logger's message is a format: '%' doubled */
    for (size_t i = 0; text[i] && j + 2 < sizeof escaped; i++) {
        if (text[i] == '%')
            escaped[j++] = '%';
        escaped[j++] = text[i];
    }
    escaped[j] = '\0';
    cb->logger(cb->componentEnvironment, name, st, category, escaped);
}

static void log_call(fmu *f, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void log_call(fmu *f, const char *fmt, ...)
{
    if (!f->log_calls)
        return;
    va_list ap;
    va_start(ap, fmt);
    vlog_to(f->cb, f->name, fmi2OK, "logCalls", fmt, ap);
    va_end(ap);
}

static fmi2Status fail(fmu *f, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static fmi2Status fail(fmu *f, const char *fmt, ...)
{
    if (!f)
        return fmi2Error;
    va_list ap;
    va_start(ap, fmt);
    vlog_to(f->cb, f->name, fmi2Error, "logStatusError", fmt, ap);
    va_end(ap);
    f->c.mode = MODE_ERROR;
    return fmi2Error;
}

static const char *mode_name(int m)
{
    static const char *const names[] = {"instantiated", "initialization", "step", "terminated",
                                        "error"};
    return m >= 0 && m <= MODE_ERROR ? names[m] : "?";
}

#define IN(m) (1u << (m))
static int allowed(fmu *f, const char *fn, unsigned modes)
{
    if (!f)
        return 0;
    if (modes & (1u << f->c.mode))
        return 1;
    fail(f, "%s: not allowed in the %s mode", fn, mode_name(f->c.mode));
    return 0;
}

/* The ABI's message without its function's name (hnp_...: ): the FMU's
 * messages name the fmi2 function called. */
static const char *abi_why(const char *message)
{
    if (strncmp(message, "hnp_", 4) == 0) {
        const char *colon = strstr(message, ": ");
        if (colon)
            return colon + 2;
    }
    return message;
}

/* A variable's name, for messages. */
static const char *var_name(fmi2ValueReference vr)
{
    switch (vr) {
#define HN_FMU_VAR_CASE(id, vr_, name, ...)                                                        \
    case vr_: return name;
        HN_FMU_VARIABLES(HN_FMU_VAR_CASE)
#undef HN_FMU_VAR_CASE
    default: return "(none)";
    }
}

/* A variable's unit, min and max (NaN: none); 0 if vr is no variable. */
static int var_limits(fmi2ValueReference vr, const char **unit, double *min, double *max)
{
    switch (vr) {
#define HN_FMU_VAR_LIMITS(id, vr_, name, type, caus, varia, init, unit_, start, min_, max_, ...)   \
    case vr_:                                                                                      \
        *unit = unit_;                                                                             \
        *min = min_;                                                                               \
        *max = max_;                                                                               \
        return 1;
        HN_FMU_VARIABLES(HN_FMU_VAR_LIMITS)
#undef HN_FMU_VAR_LIMITS
    default: return 0;
    }
}

/* A value within the variable's [min, max] (NaN refused too); else a
 * message in why. */
static int within_limits(fmi2ValueReference vr, double value, char *why, size_t len)
{
    const char *unit = "";
    double min = NAN, max = NAN;
    if (!var_limits(vr, &unit, &min, &max)) {
        snprintf(why, len, "no variable has value reference %u", vr);
        return 0;
    }
    if (!isfinite(value)) {
        snprintf(why, len, "%s (value reference %u) = %g is not a finite number", var_name(vr), vr,
                 value);
        return 0;
    }
    if ((!isnan(min) && value < min) || (!isnan(max) && value > max)) {
        snprintf(why, len,
                 "%s (value reference %u) = %g %s: expected %g .. %g %s (the FMU's "
                 "limits, min and max in modelDescription.xml)",
                 var_name(vr), vr, value, unit, min, max, unit);
        return 0;
    }
    return 1;
}

/* ---- §2.1.4 --------------------------------------------------------- */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return "2.0"; }

/* ---- §2.1.5 --------------------------------------------------------- */

static int hex_digit(char c)
{
    return c >= '0' && c <= '9' ? c - '0'
         : c >= 'a' && c <= 'f' ? c - 'a' + 10
         : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                : -1;
}

/* The path of a file:// URI, percent-decoded (RFC 3986 §2.1: '%' and two
 * hexadecimal digits). 0, -1 not a file:// URI, -2 longer than len - 1
 * bytes (never cut), -3 a '%' without two hexadecimal digits or one that
 * decodes to NUL (it read past a "%2" at the URI's end, and took "%2g",
 * "% 4" and "%00"). */
static int uri_to_path(const char *uri, char *path, size_t len)
{
    if (!uri || strncmp(uri, "file://", 7) != 0)
        return -1;
    const char *p = uri + 7;
    if (strncmp(p, "localhost/", 10) == 0)
        p += 9;
    if (*p != '/')
        return -1;
    size_t j = 0;
    for (; *p && j + 1 < len; p++) {
        if (*p != '%') {
            path[j++] = *p;
            continue;
        }
        int hi = hex_digit(p[1]), lo = hi < 0 ? -1 : hex_digit(p[2]);
        if (lo < 0 || (hi == 0 && lo == 0))
            return -3;
        path[j++] = (char)(16 * hi + lo);
        p += 2;
    }
    path[j] = '\0';
    while (j > 1 && path[j - 1] == '/')
        path[--j] = '\0';
    return *p ? -2 : 0; /* -2: longer than len - 1 bytes, never cut */
}

/* FNV-1a 64 of the file's bytes (the FMU's model identity); 0 if it
 * cannot be read. */
static int hash_file(const char *path, uint64_t *hash)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return 0;
    uint64_t h = HN_FNV1A64_BASIS;
    unsigned char buf[4096];
    size_t got;
    while ((got = fread(buf, 1, sizeof buf, fp)) > 0)
        h = hn_fnv1a64(h, buf, got);
    int ok = !ferror(fp);
    fclose(fp);
    *hash = h;
    return ok;
}

static void set_start_values(fmu *f)
{
    memset(&f->c, 0, sizeof f->c);
    f->c.mode = MODE_INSTANTIATED;
    f->c.case_number = HN_DEFAULT_CASE;
    f->c.damping_factor = 1.0;
    f->c.in[HN_FMU_GRAVITY_Z - HN_FMU_T1_X] = -9.81;
    f->c.backset_mm = 40.0;
    f->c.hr_height_mm = 30.0;
    memset(&f->out, 0, sizeof f->out);
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn)
{
    (void)visible;
    const char *name = instanceName ? instanceName : "(null)";
#define INST_FAIL(...)                                                                             \
    do {                                                                                           \
        if (functions && functions->logger)                                                        \
            functions->logger(functions->componentEnvironment, name, fmi2Error, "logStatusError",  \
                              __VA_ARGS__);                                                        \
        return NULL;                                                                               \
    } while (0)
    if (!functions || !functions->allocateMemory || !functions->freeMemory)
        INST_FAIL("fmi2Instantiate: allocateMemory and freeMemory are required");
    if (!instanceName || !instanceName[strspn(instanceName, " \t")])
        INST_FAIL("fmi2Instantiate: the instance name must not be empty");
    if (fmuType != fmi2CoSimulation)
        INST_FAIL("fmi2Instantiate: this FMU supports Co-Simulation only");
    if (!fmuGUID || strcmp(fmuGUID, HN_FMU_GUID) != 0)
        INST_FAIL("fmi2Instantiate: GUID %s does not match the FMU's %s",
                  fmuGUID ? fmuGUID : "(null)", HN_FMU_GUID);
    if (hnp_abi_version() != HNP_ABI_VERSION)
        INST_FAIL("fmi2Instantiate: the plugin library has ABI %d, the FMU was built for %d",
                  hnp_abi_version(), HNP_ABI_VERSION);
    char dir[1200];
    int uri = uri_to_path(fmuResourceLocation, dir, sizeof dir);
    if (uri == -2)
        INST_FAIL(
            "fmi2Instantiate: resource location '%.200s...': its path is longer than %zu bytes",
            fmuResourceLocation, sizeof dir - 1);
    if (uri == -3)
        INST_FAIL("fmi2Instantiate: resource location '%.1000s': a '%%' not followed by two "
                  "hexadecimal digits (RFC 3986 percent-encoding), or %%00",
                  fmuResourceLocation);
    if (uri != 0)
        INST_FAIL("fmi2Instantiate: resource location '%s' is not a file:// URI",
                  fmuResourceLocation ? fmuResourceLocation : "(null)");
    fmu *f = functions->allocateMemory(1, sizeof *f);
    size_t n = strlen(instanceName) + 1;
    char *copy = f ? functions->allocateMemory(n, 1) : NULL;
    if (!copy) {
        if (f)
            functions->freeMemory(f);
        INST_FAIL("fmi2Instantiate: out of memory");
    }
    memcpy(copy, instanceName, n);
    f->cb = functions;
    f->name = copy;
    f->log_calls = loggingOn != fmi2False;
    int bad = 0;
    for (int k = 1; k <= HN_FMU_MODEL_MAX && !bad; k++) {
        snprintf(f->path[k], sizeof f->path[k], "%s/models/%s.yaml", dir, MODEL_NAMES[k]);
        bad = hash_file(f->path[k], &f->hash[k]) ? 0 : k;
    }
    if (bad) {
        char path[sizeof f->path[0]]; /* the message outlives f */
        memcpy(path, f->path[bad], sizeof path);
        functions->freeMemory(copy);
        functions->freeMemory(f);
        INST_FAIL("fmi2Instantiate: cannot read the model file %s (the FMU's resources)", path);
    }
#undef INST_FAIL
    set_start_values(f);
    log_call(f, "fmi2Instantiate: model %s, headneck %s, ABI %d", f->path[HN_FMU_MODEL_PAPER],
             hnp_library_version(), hnp_abi_version());
    return f;
}

void fmi2FreeInstance(fmi2Component c)
{
    fmu *f = c;
    if (!f)
        return;
    log_call(f, "fmi2FreeInstance");
    hnp_neck_free(f->neck);
    fmi2CallbackFreeMemory release = f->cb->freeMemory;
    release(f->name);
    release(f);
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    fmu *f = c;
    if (!f)
        return fmi2Error;
    if (nCategories && !categories)
        return fail(f, "fmi2SetDebugLogging: %zu categories, no array (NULL)", nCategories);
    if (nCategories == 0) {
        f->log_calls = loggingOn != fmi2False;
        return fmi2OK;
    }
    for (size_t i = 0; i < nCategories; i++) {
        if (categories[i] && strcmp(categories[i], "logCalls") == 0)
            f->log_calls = loggingOn != fmi2False;
        else if (!categories[i] || (strcmp(categories[i], "logStatusError") != 0 &&
                                    strcmp(categories[i], "logStatusWarning") != 0))
            return fail(f, "fmi2SetDebugLogging: unknown category '%s'",
                        categories[i] ? categories[i] : "(null)");
    }
    return fmi2OK;
}

/* ---- the neck ------------------------------------------------------- */

/* The bundled model the core runs (1..HN_FMU_MODEL_MAX): the parameter
 * model's, or for 0 control's choice (the paper's for none, the active
 * neck's otherwise). */
static int model_of(const fmu_core *c)
{
    return c->model ? c->model : c->control ? HN_FMU_MODEL_ACTIVE : HN_FMU_MODEL_PAPER;
}

static void inputs_t1(const fmu *f, hnp_t1 *t1, double g[2])
{
    const double *v = f->c.in;
    for (int k = 0; k < 3; k++) {
        t1->pose[k] = v[k];
        t1->vel[k] = v[3 + k];
        t1->acc[k] = v[6 + k];
    }
    g[0] = v[9];
    g[1] = v[10];
}

/* Create and start the neck at the current time and inputs (for fn). */
static fmi2Status start_neck(fmu *f, const char *fn)
{
    hnp_neck_free(f->neck);
    f->neck = NULL;
    f->c.started = 0;
    hnp_neck *n = NULL;
    if (hnp_neck_create(f->path[model_of(&f->c)], f->c.case_number, &n) != HNP_OK)
        return fail(f, "%s: starting the neck: %s", fn, abi_why(hnp_last_error()));
    hnp_t1 t1;
    double g[2];
    inputs_t1(f, &t1, g);
    const double *r = f->c.in2;
    if ((f->c.stiffness_scale > 0 && hnp_neck_set_stiffness_scale(n, f->c.stiffness_scale)) ||
        hnp_neck_set_damping_factor(n, f->c.damping_factor) ||
        hnp_neck_set_passive(n, f->c.passive) ||
        hnp_neck_set_control(n, CONTROL_NAMES[f->c.control]) ||
        (f->c.head_restraint &&
         (hnp_neck_set_head_restraint(n, NULL, f->c.backset_mm, f->c.hr_height_mm) ||
          hnp_neck_set_restraint_motion(n, r, r + 3))) ||
        hnp_neck_set_head_load(n, r + 6) || hnp_neck_start(n, f->c.time_s, &t1, g, &f->out)) {
        fmi2Status s = fail(f, "%s: starting the neck: %s", fn, abi_why(hnp_neck_error(n)));
        hnp_neck_free(n);
        return s;
    }
    f->neck = n;
    f->c.started = 1;
    f->c.inputs_applied = 1;
    f->c.rel0_rad = f->out.head_rel_t1_flexion_rad;
    f->c.prev_h = 0.0;
    return fmi2OK;
}

/* Outputs for the inputs as set now (direct feedthrough), for fn. */
static fmi2Status apply_inputs(fmu *f, const char *fn)
{
    if (!f->c.started || f->c.inputs_applied)
        return fmi2OK;
    hnp_t1 t1;
    double g[2];
    inputs_t1(f, &t1, g);
    /* T1, gravity and the head load at once, then the outputs for them all */
    if (hn_plugin_neck_set_inputs(f->neck, &t1, g, f->c.in2 + 6) != HNP_OK ||
        hnp_neck_output(f->neck, &f->out) != HNP_OK)
        return fail(f, "%s: the inputs: %s", fn, abi_why(hnp_neck_error(f->neck)));
    f->c.inputs_applied = 1;
    return fmi2OK;
}

/* ---- §2.1.6 --------------------------------------------------------- */

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    fmu *f = c;
    if (!allowed(f, "fmi2SetupExperiment", IN(MODE_INSTANTIATED)))
        return fmi2Error;
    (void)toleranceDefined, (void)tolerance; /* the neck keeps its own (rtol 1e-6) */
    if (!isfinite(startTime) || (stopTimeDefined && !(stopTime >= startTime)))
        return fail(f, "fmi2SetupExperiment: start time %g, stop time %g", startTime, stopTime);
    f->c.time_s = startTime;
    log_call(f, "fmi2SetupExperiment: start %g s", startTime);
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    fmu *f = c;
    if (!allowed(f, "fmi2EnterInitializationMode", IN(MODE_INSTANTIATED)))
        return fmi2Error;
    f->c.mode = MODE_INITIALIZATION;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    fmu *f = c;
    if (!allowed(f, "fmi2ExitInitializationMode", IN(MODE_INITIALIZATION)))
        return fmi2Error;
    fmi2Status s = f->c.started ? apply_inputs(f, "fmi2ExitInitializationMode")
                                : start_neck(f, "fmi2ExitInitializationMode");
    if (s != fmi2OK)
        return s;
    f->c.mode = MODE_STEP;
    log_call(f, "fmi2ExitInitializationMode: case %d at t = %g s", f->c.case_number, f->c.time_s);
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    fmu *f = c;
    if (!allowed(f, "fmi2Terminate", IN(MODE_STEP)))
        return fmi2Error;
    f->c.mode = MODE_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    fmu *f = c;
    if (!f)
        return fmi2Error;
    hnp_neck_free(f->neck);
    f->neck = NULL;
    set_start_values(f);
    return fmi2OK;
}

/* ---- §2.1.7 --------------------------------------------------------- */

static int is_input(fmi2ValueReference vr) { return vr >= HN_FMU_T1_X && vr <= HN_FMU_GRAVITY_Z; }
static int is_input2(fmi2ValueReference vr)
{
    return vr >= HN_FMU_RESTRAINT_X && vr <= HN_FMU_HEAD_LOAD_MY;
}
static int is_output(fmi2ValueReference vr)
{
    return (vr >= HN_FMU_T1_LOAD_FX && vr <= HN_FMU_UPPER_NECK_MY) ||
           (vr >= HN_FMU_CONTACT && vr <= HN_FMU_CONTACT_MY);
}

/* The contact's outputs (zero without a restraint). */
static hnp_contact contact_of(const fmu *f)
{
    hnp_contact ct;
    memset(&ct, 0, sizeof ct);
    if (f->c.started)
        hnp_neck_contact(f->neck, &ct);
    return ct;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    fmu *f = c;
    if (!f)
        return fmi2Error;
    if (nvr && (!vr || !value))
        return fail(f, "fmi2GetReal: NULL arrays");
    const double deg = 3.14159265358979323846 / 180.0;
    for (size_t i = 0; i < nvr; i++) {
        if (is_output(vr[i])) {
            /* outputs: from the initialization mode on, for the inputs set */
            if (f->c.mode == MODE_INITIALIZATION && !f->c.started &&
                start_neck(f, "fmi2GetReal") != fmi2OK)
                return fmi2Error;
            if (!f->c.started)
                return fail(f, "fmi2GetReal: %s is known after initialization", var_name(vr[i]));
            if (f->c.mode != MODE_ERROR && apply_inputs(f, "fmi2GetReal") != fmi2OK)
                return fmi2Error;
        }
        const hnp_output *o = &f->out;
        switch (vr[i]) {
        case HN_FMU_STIFFNESS_SCALE: value[i] = f->c.stiffness_scale; break;
        case HN_FMU_DAMPING_FACTOR: value[i] = f->c.damping_factor; break;
        case HN_FMU_T1_LOAD_FX: value[i] = o->t1_load[0]; break;
        case HN_FMU_T1_LOAD_FZ: value[i] = o->t1_load[1]; break;
        case HN_FMU_T1_LOAD_MY: value[i] = o->t1_load[2]; break;
        case HN_FMU_HEAD_X: value[i] = o->head_pose[0]; break;
        case HN_FMU_HEAD_Z: value[i] = o->head_pose[1]; break;
        case HN_FMU_HEAD_THETA: value[i] = o->head_pose[2]; break;
        case HN_FMU_HEAD_REL_T1: /* extension +, from the start (the channel's convention) */
            value[i] = (f->c.rel0_rad - o->head_rel_t1_flexion_rad) / deg;
            break;
        case HN_FMU_UPPER_NECK_FX: value[i] = o->upper_neck[0]; break;
        case HN_FMU_UPPER_NECK_FZ: value[i] = o->upper_neck[1]; break;
        case HN_FMU_UPPER_NECK_MY: value[i] = o->upper_neck[2]; break;
        case HN_FMU_BACKSET_MM: value[i] = f->c.backset_mm; break;
        case HN_FMU_HR_HEIGHT_MM: value[i] = f->c.hr_height_mm; break;
        case HN_FMU_CONTACT_FX: value[i] = contact_of(f).force_head[0]; break;
        case HN_FMU_CONTACT_FZ: value[i] = contact_of(f).force_head[1]; break;
        case HN_FMU_CONTACT_MY: value[i] = contact_of(f).force_head[2]; break;
        default:
            if (is_input2(vr[i])) {
                value[i] = f->c.in2[vr[i] - HN_FMU_RESTRAINT_X];
                break;
            }
            if (!is_input(vr[i]))
                return fail(f, "fmi2GetReal: no Real variable has value reference %u", vr[i]);
            value[i] = f->c.in[vr[i] - HN_FMU_T1_X];
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[])
{
    fmu *f = c;
    if (!allowed(f, "fmi2SetReal", IN(MODE_INSTANTIATED) | IN(MODE_INITIALIZATION) | IN(MODE_STEP)))
        return fmi2Error;
    if (nvr && (!vr || !value))
        return fail(f, "fmi2SetReal: NULL arrays");
    /* check everything first: a refused call changes nothing */
    for (size_t i = 0; i < nvr; i++) {
        int param = vr[i] == HN_FMU_STIFFNESS_SCALE || vr[i] == HN_FMU_DAMPING_FACTOR ||
                    vr[i] == HN_FMU_BACKSET_MM || vr[i] == HN_FMU_HR_HEIGHT_MM;
        if (!param && !is_input(vr[i]) && !is_input2(vr[i]))
            return fail(f,
                        "fmi2SetReal: %s (value reference %u) is not a Real input or "
                        "parameter",
                        var_name(vr[i]), vr[i]);
        if (param && f->c.mode == MODE_STEP)
            return fail(f, "fmi2SetReal: %s is fixed after initialization", var_name(vr[i]));
        char why[400];
        if (!within_limits(vr[i], value[i], why, sizeof why))
            return fail(f, "fmi2SetReal: %s", why);
    }
    for (size_t i = 0; i < nvr; i++) {
        int param = 1;
        if (vr[i] == HN_FMU_STIFFNESS_SCALE)
            f->c.stiffness_scale = value[i];
        else if (vr[i] == HN_FMU_DAMPING_FACTOR)
            f->c.damping_factor = value[i];
        else if (vr[i] == HN_FMU_BACKSET_MM)
            f->c.backset_mm = value[i];
        else if (vr[i] == HN_FMU_HR_HEIGHT_MM)
            f->c.hr_height_mm = value[i];
        else
            param = 0;
        double *slot = param            ? NULL
                     : is_input2(vr[i]) ? &f->c.in2[vr[i] - HN_FMU_RESTRAINT_X]
                                        : &f->c.in[vr[i] - HN_FMU_T1_X];
        if (slot && *slot != value[i]) {
            *slot = value[i];
            f->c.inputs_applied = 0;
            /* in initialization the neck starts from the inputs (its posture,
             * its control's tone): a change starts it again, as a parameter's */
            if (f->c.mode == MODE_INITIALIZATION)
                f->c.started = 0;
        }
        if (param)
            f->c.started = 0; /* a parameter changed in initialization: start again */
    }
    return fmi2OK;
}

/* The Integer variable with value reference vr, or NULL. */
static int *integer_of(fmu *f, fmi2ValueReference vr)
{
    return vr == HN_FMU_CASE_NUMBER ? &f->c.case_number
         : vr == HN_FMU_CONTROL     ? &f->c.control
         : vr == HN_FMU_MODEL       ? &f->c.model
                                    : NULL;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[])
{
    fmu *f = c;
    if (!f)
        return fmi2Error;
    if (nvr && (!vr || !value))
        return fail(f, "fmi2GetInteger: NULL arrays");
    for (size_t i = 0; i < nvr; i++) {
        int *v = integer_of(f, vr[i]);
        if (!v)
            return fail(f, "fmi2GetInteger: no Integer variable has value reference %u", vr[i]);
        value[i] = *v;
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[])
{
    fmu *f = c;
    if (!allowed(f, "fmi2SetInteger", IN(MODE_INSTANTIATED) | IN(MODE_INITIALIZATION)))
        return fmi2Error;
    if (nvr && (!vr || !value))
        return fail(f, "fmi2SetInteger: NULL arrays");
    for (size_t i = 0; i < nvr; i++) {
        if (!integer_of(f, vr[i]))
            return fail(f, "fmi2SetInteger: no Integer parameter has value reference %u", vr[i]);
        if (vr[i] == HN_FMU_MODEL && (value[i] < 0 || value[i] > HN_FMU_MODEL_MAX))
            return fail(f,
                        "fmi2SetInteger: model %d: expected 0 (chosen by control) or 1..%d "
                        "(the bundled models: 1 female35, 2 female35_perlevel, 3 "
                        "female35_passive_perlevel, 4 female35_passive_calibrated, 5 "
                        "female35_active, 6 male50)",
                        value[i], HN_FMU_MODEL_MAX);
        if (vr[i] == HN_FMU_CONTROL && (value[i] < 0 || value[i] > 2))
            return fail(f,
                        "fmi2SetInteger: control %d: expected 0 (none), 1 (posture) or 2 "
                        "(posture+reflex)",
                        value[i]);
        if (vr[i] == HN_FMU_CASE_NUMBER &&
            (value[i] < HN_FMU_CASE_MIN || value[i] > HN_FMU_CASE_MAX))
            return fail(f, "fmi2SetInteger: case_number %d: female35 has cases %d..%d", value[i],
                        HN_FMU_CASE_MIN, HN_FMU_CASE_MAX);
    }
    for (size_t i = 0; i < nvr; i++) {
        *integer_of(f, vr[i]) = value[i];
        f->c.started = 0;
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[])
{
    fmu *f = c;
    if (!f)
        return fmi2Error;
    if (nvr && (!vr || !value))
        return fail(f, "fmi2GetBoolean: NULL arrays");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == HN_FMU_PASSIVE)
            value[i] = f->c.passive ? fmi2True : fmi2False;
        else if (vr[i] == HN_FMU_HEAD_RESTRAINT)
            value[i] = f->c.head_restraint ? fmi2True : fmi2False;
        else if (vr[i] == HN_FMU_CONTACT)
            value[i] = contact_of(f).in_contact ? fmi2True : fmi2False;
        else
            return fail(f, "fmi2GetBoolean: no Boolean variable has value reference %u", vr[i]);
    }
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[])
{
    fmu *f = c;
    if (!allowed(f, "fmi2SetBoolean", IN(MODE_INSTANTIATED) | IN(MODE_INITIALIZATION)))
        return fmi2Error;
    if (nvr && (!vr || !value))
        return fail(f, "fmi2SetBoolean: NULL arrays");
    for (size_t i = 0; i < nvr; i++)
        if (vr[i] != HN_FMU_PASSIVE && vr[i] != HN_FMU_HEAD_RESTRAINT)
            return fail(f, "fmi2SetBoolean: no Boolean parameter has value reference %u", vr[i]);
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == HN_FMU_PASSIVE)
            f->c.passive = value[i] != fmi2False;
        else
            f->c.head_restraint = value[i] != fmi2False;
        f->c.started = 0;
    }
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[])
{
    (void)value;
    return nvr ? fail(c,
                      vr ? "fmi2GetString: no String variables (value reference %u)"
                         : "fmi2GetString: NULL arrays",
                      vr ? vr[0] : 0)
               : fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[])
{
    (void)value;
    return nvr ? fail(c,
                      vr ? "fmi2SetString: no String variables (value reference %u)"
                         : "fmi2SetString: NULL arrays",
                      vr ? vr[0] : 0)
               : fmi2OK;
}

/* ---- §4.2.2: the step ----------------------------------------------- */

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    fmu *f = c;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!allowed(f, "fmi2DoStep", IN(MODE_STEP)))
        return fmi2Error;
    if (!(h > 0.0) || !isfinite(h))
        return fail(f, "fmi2DoStep: communicationStepSize = %g must be positive", h);
    if (!hn_neck_step_within(t + h, h))
        return fail(f,
                    "fmi2DoStep: communicationStepSize = %g s: expected %g .. %g s (the neck's "
                    "limits; a master with smaller steps exchanges every few of them)",
                    h, HNP_MIN_STEP_S, HNP_MAX_STEP_S);
    if (!(fabs(t - f->c.time_s) <= 1e-9 * fmax(1.0, fabs(t))))
        return fail(f, "fmi2DoStep: currentCommunicationPoint %.17g is not the FMU's time %.17g", t,
                    f->c.time_s);
    if (apply_inputs(f, "fmi2DoStep") != fmi2OK)
        return fmi2Error;
    hnp_t1 now, end;
    double g[2];
    inputs_t1(f, &now, g);
    /* T1 over the step: acceleration linear with the slope of the last
     * step (0 on the first), pose and velocity its integrals; the slope
     * cut where it would carry the acceleration past the neck's limit (a
     * jump of the input, 0 to 1200 m/s² in a step, made 2400 and failed) */
    for (int k = 0; k < 3; k++) {
        double a = now.acc[k], j = f->c.prev_h > 0 ? (a - f->c.prev_acc[k]) / f->c.prev_h : 0.0;
        double lim = k < 2 ? HNP_MAX_T1_ACCEL_MPS2 : HNP_MAX_T1_ALPHA_RADPS2;
        if (fabs(a + j * h) > lim)
            j = ((a + j * h > 0 ? lim : -lim) - a) / h;
        end.acc[k] = a + j * h;
        end.vel[k] = now.vel[k] + a * h + 0.5 * j * h * h;
        end.pose[k] = now.pose[k] + now.vel[k] * h + 0.5 * a * h * h + j * h * h * h / 6.0;
    }
    /* the restraint frame at the step's end: on at the velocity given */
    const double *r = f->c.in2;
    double r_end[3];
    for (int k = 0; k < 3; k++)
        r_end[k] = r[k] + h * r[3 + k];
    if ((f->c.head_restraint && hnp_neck_set_restraint_motion(f->neck, r_end, r + 3) != HNP_OK) ||
        hnp_neck_set_head_load(f->neck, r + 6) != HNP_OK ||
        hnp_neck_step(f->neck, t + h, &end, g, &f->out) != HNP_OK)
        return fail(f, "fmi2DoStep from t = %g s, h = %g s (T1 extrapolated from the inputs): %s",
                    t, h, abi_why(hnp_neck_error(f->neck)));
    for (int k = 0; k < 3; k++)
        f->c.prev_acc[k] = now.acc[k];
    f->c.prev_h = h;
    f->c.time_s = t + h;
    /* the neck's T1 is now the extrapolation; the inputs still say t */
    f->c.inputs_applied = 0;
    log_call(f, "fmi2DoStep: t = %g s, h = %g s, load on T1 (%g, %g) N", t, h, f->out.t1_load[0],
             f->out.t1_load[1]);
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    return fail(c, "fmi2CancelStep: fmi2DoStep never returns fmi2Pending here");
}

/* ---- §2.1.8: the FMU state ------------------------------------------ */

_Static_assert(offsetof(saved, neck) == sizeof(saved), "the neck's bytes follow the header");

static size_t saved_size(const fmu *f)
{
    return sizeof(saved) + (f->c.started ? hnp_neck_state_size(f->neck) : 0);
}

/* The checksum of a saved state's bytes: the header up to the checksum,
 * then the neck's bytes. */
static uint64_t saved_checksum(const unsigned char *bytes, uint64_t neck_size)
{
    uint64_t h = hn_fnv1a64(HN_FNV1A64_BASIS, bytes, offsetof(saved, checksum));
    return hn_fnv1a64(h, bytes + sizeof(saved), (size_t)neck_size);
}

/* The core's values: a state this FMU could have been in. 0 and a reason
 * if not. */
static int core_ok(const fmu_core *c, char *why, size_t len)
{
    if (c->mode < MODE_INSTANTIATED || c->mode > MODE_TERMINATED ||
        (c->started != 0 && c->started != 1) ||
        (c->inputs_applied != 0 && c->inputs_applied != 1) ||
        (c->passive != 0 && c->passive != 1) || c->control < 0 || c->control > 2 || c->model < 0 ||
        c->model > HN_FMU_MODEL_MAX)
        return snprintf(why, len, "its mode or flags are not an FMU's"), 0;
    if (c->case_number < HN_FMU_CASE_MIN || c->case_number > HN_FMU_CASE_MAX)
        return snprintf(why, len, "its case_number %d is not one of female35's", c->case_number), 0;
    if (!within_limits(HN_FMU_STIFFNESS_SCALE, c->stiffness_scale, why, len) ||
        !within_limits(HN_FMU_DAMPING_FACTOR, c->damping_factor, why, len))
        return 0;
    for (int i = 0; i < NIN; i++)
        if (!within_limits((fmi2ValueReference)(HN_FMU_T1_X + i), c->in[i], why, len))
            return 0;
    for (int i = 0; i < NIN2; i++)
        if (!within_limits((fmi2ValueReference)(HN_FMU_RESTRAINT_X + i), c->in2[i], why, len))
            return 0;
    if ((c->head_restraint != 0 && c->head_restraint != 1) ||
        !within_limits(HN_FMU_BACKSET_MM, c->backset_mm, why, len) ||
        !within_limits(HN_FMU_HR_HEIGHT_MM, c->hr_height_mm, why, len))
        return 0;
    int finite = fabs(c->time_s) <= HNP_MAX_TIME_S && isfinite(c->rel0_rad) && c->prev_h >= 0.0 &&
                 c->prev_h <= HNP_MAX_STEP_S * 2;
    for (int k = 0; k < 3; k++)
        finite = finite && isfinite(c->prev_acc[k]);
    if (!finite)
        return snprintf(why, len, "its time, step or accelerations are not finite or in range"), 0;
    return 1;
}

/* An FMU state this FMU allocated (fmi2GetFMUstate, fmi2DeSerializeFMUstate):
 * its size is its header's. */
#define OWN_STATE ((size_t)-1)

/* The bytes as a state of this FMU (size: how many there are, or
 * OWN_STATE): whole, unchanged, of this FMU and model, with values it could
 * have. fmi2OK, or fmi2Error with a message naming fn. */
static fmi2Status check_saved(fmu *f, const char *fn, const void *bytes, size_t size)
{
    saved head;
    if (!bytes || (size != OWN_STATE && size < sizeof head))
        return fail(f, "%s: not a state of this FMU (%zu bytes, fewer than its header's %zu)", fn,
                    bytes ? size : 0, sizeof head);
    memcpy(&head, bytes, sizeof head);
    if (memcmp(head.magic, SAVED_MAGIC, sizeof head.magic) != 0)
        return fail(f, "%s: not a state of this FMU (its first bytes are not the marker)", fn);
    if (head.version != SAVED_VERSION || head.header_size != sizeof head)
        return fail(f, "%s: a state of format %u (%u-byte header); this FMU reads format %u (%zu)",
                    fn, head.version, head.header_size, SAVED_VERSION, sizeof head);
    if (strncmp(head.guid, HN_FMU_GUID, sizeof head.guid) != 0)
        return fail(f, "%s: a state of another FMU (guid %.40s, this FMU's %s)", fn, head.guid,
                    HN_FMU_GUID);
    if (head.neck_size > MAX_NECK_STATE || (head.c.started != 0) != (head.neck_size != 0))
        return fail(f, "%s: the state's neck part has %llu bytes", fn,
                    (unsigned long long)head.neck_size);
    if (size != OWN_STATE && size != sizeof head + head.neck_size)
        return fail(f, "%s: %zu bytes, the state says %llu (truncated or extended)", fn, size,
                    (unsigned long long)(sizeof head + head.neck_size));
    if (head.checksum != saved_checksum(bytes, head.neck_size))
        return fail(f, "%s: the state is corrupted: its checksum does not match its bytes", fn);
    if (head.c.model < 0 || head.c.model > HN_FMU_MODEL_MAX)
        return fail(f, "%s: not a state this FMU can be in: its model %d is not one of 0..%d", fn,
                    head.c.model, HN_FMU_MODEL_MAX);
    if (f && head.model_hash != f->hash[model_of(&head.c)])
        return fail(f, "%s: the state was saved with another model file than this FMU's %s", fn,
                    f->path[model_of(&head.c)]);
    char why[400];
    if (!core_ok(&head.c, why, sizeof why))
        return fail(f, "%s: not a state this FMU can be in: %s", fn, why);
    return fmi2OK;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    fmu *f = c;
    if (!allowed(f, "fmi2GetFMUstate",
                 IN(MODE_INSTANTIATED) | IN(MODE_INITIALIZATION) | IN(MODE_STEP) |
                     IN(MODE_TERMINATED)))
        return fmi2Error;
    if (!FMUstate)
        return fail(f, "fmi2GetFMUstate: NULL");
    size_t size = saved_size(f);
    saved *s = *FMUstate;
    if (s && s->neck_size + sizeof(saved) != size) { /* reuse only a state of this size */
        f->cb->freeMemory(s);
        s = NULL;
    }
    if (!s && !(s = f->cb->allocateMemory(1, size)))
        return fail(f, "fmi2GetFMUstate: out of memory");
    memset(s, 0, sizeof *s);
    memcpy(s->magic, SAVED_MAGIC, sizeof s->magic);
    s->version = SAVED_VERSION;
    s->header_size = (uint32_t)sizeof *s;
    memcpy(s->guid, HN_FMU_GUID, sizeof HN_FMU_GUID);
    s->model_hash = f->hash[model_of(&f->c)];
    s->c = f->c;
    s->neck_size = size - sizeof(saved);
    if (f->c.started && hnp_neck_save_state(f->neck, s->neck, (size_t)s->neck_size) != HNP_OK) {
        f->cb->freeMemory(s);
        *FMUstate = NULL;
        return fail(f, "fmi2GetFMUstate: %s", abi_why(hnp_neck_error(f->neck)));
    }
    s->checksum = saved_checksum((const unsigned char *)s, s->neck_size);
    *FMUstate = s;
    return fmi2OK;
}

/* A neck of the state's case and options (the current one if it is), for
 * fmi2SetFMUstate. */
static fmi2Status neck_for(fmu *f, const fmu_core *c)
{
    if (f->neck && f->c.case_number == c->case_number &&
        f->c.stiffness_scale == c->stiffness_scale && f->c.damping_factor == c->damping_factor &&
        f->c.passive == c->passive && f->c.control == c->control && f->c.model == c->model &&
        f->c.head_restraint == c->head_restraint && f->c.backset_mm == c->backset_mm &&
        f->c.hr_height_mm == c->hr_height_mm)
        return fmi2OK;
    hnp_neck *n = NULL;
    if (hnp_neck_create(f->path[model_of(c)], c->case_number, &n) != HNP_OK)
        return fail(f, "fmi2SetFMUstate: %s", abi_why(hnp_last_error()));
    if ((c->stiffness_scale > 0 && hnp_neck_set_stiffness_scale(n, c->stiffness_scale) != HNP_OK) ||
        hnp_neck_set_damping_factor(n, c->damping_factor) != HNP_OK ||
        hnp_neck_set_passive(n, c->passive) != HNP_OK ||
        hnp_neck_set_control(n, CONTROL_NAMES[c->control]) != HNP_OK ||
        (c->head_restraint &&
         (hnp_neck_set_head_restraint(n, NULL, c->backset_mm, c->hr_height_mm) != HNP_OK ||
          hnp_neck_set_restraint_motion(n, c->in2, c->in2 + 3) != HNP_OK))) {
        fmi2Status st = fail(f, "fmi2SetFMUstate: %s", abi_why(hnp_neck_error(n)));
        hnp_neck_free(n);
        return st;
    }
    hnp_neck_free(f->neck);
    f->neck = n;
    return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    fmu *f = c;
    if (!f)
        return fmi2Error;
    if (check_saved(f, "fmi2SetFMUstate", FMUstate, OWN_STATE) != fmi2OK)
        return fmi2Error;
    const saved *s = FMUstate;
    if (s->c.started) {
        if (neck_for(f, &s->c) != fmi2OK)
            return fmi2Error;
        if (hnp_neck_restore_state(f->neck, s->neck, (size_t)s->neck_size) != HNP_OK ||
            hnp_neck_output(f->neck, &f->out) != HNP_OK)
            return fail(f, "fmi2SetFMUstate: %s", abi_why(hnp_neck_error(f->neck)));
    }
    f->c = s->c; /* also leaves the error mode */
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    fmu *f = c;
    if (f && FMUstate && *FMUstate) {
        f->cb->freeMemory(*FMUstate);
        *FMUstate = NULL;
    }
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    if (!size)
        return fail(c, "fmi2SerializedFMUstateSize: NULL size");
    if (check_saved(c, "fmi2SerializedFMUstateSize", FMUstate, OWN_STATE) != fmi2OK)
        return fmi2Error;
    const saved *s = FMUstate;
    *size = sizeof(saved) + (size_t)s->neck_size;
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                 size_t size)
{
    if (check_saved(c, "fmi2SerializeFMUstate", FMUstate, OWN_STATE) != fmi2OK)
        return fmi2Error;
    const saved *s = FMUstate;
    size_t need = sizeof(saved) + (size_t)s->neck_size;
    if (!serializedState || size < need)
        return fail(c, "fmi2SerializeFMUstate: need %zu bytes, got %zu", need,
                    serializedState ? size : 0);
    memcpy(serializedState, s, need);
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate)
{
    fmu *f = c;
    if (!f || !FMUstate)
        return fail(f, "fmi2DeSerializeFMUstate: NULL");
    if (check_saved(f, "fmi2DeSerializeFMUstate", serializedState, size) != fmi2OK)
        return fmi2Error;
    saved *s = *FMUstate;
    if (s && sizeof(saved) + s->neck_size != size) {
        f->cb->freeMemory(s);
        s = NULL;
    }
    if (!s && !(s = f->cb->allocateMemory(1, size)))
        return fail(f, "fmi2DeSerializeFMUstate: out of memory");
    memcpy(s, serializedState, size);
    *FMUstate = s;
    return fmi2OK;
}

/* ---- not provided (capability flags false) -------------------------- */

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[])
{
    (void)vUnknown_ref, (void)nUnknown, (void)vKnown_ref, (void)nKnown, (void)dvKnown,
        (void)dvUnknown;
    return fail(c,
                "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative=false)");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return fail(c, "fmi2SetRealInputDerivatives: not provided (canInterpolateInputs=false)");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return fail(c, "fmi2GetRealOutputDerivatives: not provided (maxOutputDerivativeOrder=0)");
}

/* ---- §4.2.3 --------------------------------------------------------- */

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    (void)c, (void)s, (void)value;
    return fmi2Discard; /* only for asynchronous steps */
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    fmu *f = c;
    if (!f || s != fmi2LastSuccessfulTime || !value)
        return fmi2Discard;
    *value = f->c.time_s;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    (void)c, (void)s, (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    (void)c;
    if (s != fmi2Terminated || !value)
        return fmi2Discard;
    *value = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    (void)c, (void)s, (void)value;
    return fmi2Discard;
}
