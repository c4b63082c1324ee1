/* fmi2_master.h - a minimal FMI 2.0 Co-Simulation master for the tests:
 * loads an unzipped FMU (modelDescription.xml + binaries/linux64/<id>.so),
 * resolves every function, instantiates it with a logger that records the
 * FMU's messages, and runs a fixed-step loop (plugin/fmi2/README.md). */
#ifndef HN_FMI2_MASTER_H
#define HN_FMI2_MASTER_H

#include "hn_fmi2.h"

#include <stddef.h>

/* Every function of hn_fmi2.h, by its name without the fmi2 prefix: one
 * table for the pointer members and for resolving them. */
/* clang-format off */
#define HN_FMI2_FUNCTIONS(X) \
    X(GetTypesPlatform) \
    X(GetVersion) \
    X(SetDebugLogging) \
    X(Instantiate) \
    X(FreeInstance) \
    X(SetupExperiment) \
    X(EnterInitializationMode) \
    X(ExitInitializationMode) \
    X(Terminate) \
    X(Reset) \
    X(GetReal) \
    X(GetInteger) \
    X(GetBoolean) \
    X(GetString) \
    X(SetReal) \
    X(SetInteger) \
    X(SetBoolean) \
    X(SetString) \
    X(GetFMUstate) \
    X(SetFMUstate) \
    X(FreeFMUstate) \
    X(SerializedFMUstateSize) \
    X(SerializeFMUstate) \
    X(DeSerializeFMUstate) \
    X(GetDirectionalDerivative) \
    X(SetRealInputDerivatives) \
    X(GetRealOutputDerivatives) \
    X(DoStep) \
    X(CancelStep) \
    X(GetStatus) \
    X(GetRealStatus) \
    X(GetIntegerStatus) \
    X(GetBooleanStatus) \
    X(GetStringStatus)
/* clang-format on */

/* A loaded FMU. */
typedef struct hn_fmi2_fmu {
    char dir[1024];             /* the unzipped FMU */
    char model_identifier[256]; /* CoSimulation modelIdentifier */
    char guid[256];
    char *model_description; /* modelDescription.xml's text */
    void *library;           /* dlopen handle */
#define HN_FMI2_MEMBER(name) fmi2##name##TYPE *name;
    HN_FMI2_FUNCTIONS(HN_FMI2_MEMBER)
#undef HN_FMI2_MEMBER
} hn_fmi2_fmu;

/* One recorded logger call. */
typedef struct hn_fmi2_message {
    fmi2Status status;
    char category[64];
    char text[512];
} hn_fmi2_message;

#define HN_FMI2_MAX_MESSAGES 64

/* An instance and what its logger recorded. */
typedef struct hn_fmi2_instance {
    hn_fmi2_fmu *fmu;
    fmi2Component c;
    fmi2CallbackFunctions callbacks; /* alive until hn_fmi2_free_instance */
    hn_fmi2_message messages[HN_FMI2_MAX_MESSAGES];
    int n_messages; /* recorded (the oldest kept if more came) */
    int n_errors;   /* messages with fmi2Error or fmi2Fatal */
} hn_fmi2_instance;

/* Read dir/modelDescription.xml (fmiVersion "2.0", guid, modelIdentifier),
 * dlopen dir/binaries/linux64/<modelIdentifier>.so and resolve every
 * function. 0, or -1 with a message in err. */
int hn_fmi2_load(hn_fmi2_fmu *fmu, const char *dir, char *err, size_t errlen);
void hn_fmi2_unload(hn_fmi2_fmu *fmu);

/* The valueReference of the ScalarVariable named name; -1 if none. */
long hn_fmi2_value_reference(const hn_fmi2_fmu *fmu, const char *name);

/* fmi2Instantiate as Co-Simulation with resourceLocation
 * file://<dir>/resources. NULL if the FMU refused (its messages are lost
 * with the instance; err gets the last one). */
hn_fmi2_instance *hn_fmi2_instantiate(hn_fmi2_fmu *fmu, const char *name, int logging_on, char *err,
                                      size_t errlen);
/* The same with resourceLocation file://<resources> (a folder). */
hn_fmi2_instance *hn_fmi2_instantiate_at(hn_fmi2_fmu *fmu, const char *name, int logging_on,
                                         const char *resources, char *err, size_t errlen);
/* The same with the resource location uri as it is (not made from a path). */
hn_fmi2_instance *hn_fmi2_instantiate_uri(hn_fmi2_fmu *fmu, const char *name, int logging_on,
                                          const char *uri, char *err, size_t errlen);
void hn_fmi2_free_instance(hn_fmi2_instance *in);

/* SetupExperiment(t0, no stop time), Enter/ExitInitializationMode, with the
 * parameter values given set in between. The first failing status. */
fmi2Status hn_fmi2_initialize(hn_fmi2_instance *in, double t0, const fmi2ValueReference *vr,
                              const double *value, size_t n);

/* The input at time t (s). */
typedef double (*hn_fmi2_input_fn)(double t, void *user);

/* n communication steps of h from t0: each sets input u_vr to u(t), steps,
 * reads output y_vr into y[k]. Stops at the first status other than fmi2OK
 * and returns it (then *done says how many steps completed). */
fmi2Status hn_fmi2_step_loop(hn_fmi2_instance *in, double t0, double h, int n,
                             fmi2ValueReference u_vr, hn_fmi2_input_fn u, void *user,
                             fmi2ValueReference y_vr, double *y, int *done);

/* 1 if a recorded message's text contains the substring. */
int hn_fmi2_logged(const hn_fmi2_instance *in, const char *substring);

#endif
