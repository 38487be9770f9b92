/* fmus/type1_dc: FMI 2.0 co-simulation wrapper of the Type I robot (type1_dc_model.h).
 *
 * Exports every common and co-simulation function of fmi2Functions.h, because fmpy (like most
 * importers) binds them all at instantiation; the ones this FMU has no use for return fmi2Error
 * with a log message. Errors are always logged, whatever loggingOn says, so the bench can quote
 * the FMU's own words when a run ends on one.
 * Compile with -DTYPE1_DC_FAIL_AFTER_STEPS=n to get an FMU that fails its n-th doStep (tests).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "type1_dc_model.h"

typedef enum { ST_INSTANTIATED, ST_INIT, ST_STEP, ST_TERMINATED, ST_ERROR } State;

typedef struct {
    Type1DcModel m;
    State state;
    char *name;
    fmi2CallbackFunctions cb;
    fmi2Boolean logging;
} Instance;

static void log_msg(Instance *inst, fmi2Status status, const char *category, const char *fmt, ...) {
    if (!inst->cb.logger) return;
    if (status == fmi2OK && !inst->logging) return;
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    /* The message is a format string for the logger: pass it through "%s". */
    inst->cb.logger(inst->cb.componentEnvironment, inst->name, status, category, "%s", buf);
}

static fmi2Status fail(Instance *inst, const char *fn, const char *why) {
    log_msg(inst, fmi2Error, "logStatusError", "%s: %s", fn, why);
    return fmi2Error;
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    (void)nCategories; (void)categories;
    ((Instance *)c)->logging = loggingOn;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
    (void)fmuResourceLocation; (void)visible;
    if (!functions || fmuType != fmi2CoSimulation || !fmuGUID || strcmp(fmuGUID, TYPE1_DC_GUID) != 0) {
        if (functions && functions->logger)
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                              "fmi2Instantiate: %s", fmuType != fmi2CoSimulation ? "only co-simulation is supported"
                                                                                  : "GUID does not match");
        return NULL;
    }
    Instance *inst = calloc(1, sizeof *inst);
    if (!inst) return NULL;
    inst->cb = *functions;
    inst->logging = loggingOn;
    const char *name = instanceName ? instanceName : "type1_dc";
    inst->name = malloc(strlen(name) + 1);
    if (!inst->name) {
        free(inst);
        return NULL;
    }
    memcpy(inst->name, name, strlen(name) + 1);
    model_defaults(&inst->m);
    inst->state = ST_INSTANTIATED;
    return inst;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *inst = c;
    if (!inst) return;
    free(inst->name);
    free(inst);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    (void)toleranceDefined; (void)tolerance; (void)stopTimeDefined; (void)stopTime;
    Instance *inst = c;
    if (inst->state != ST_INSTANTIATED) return fail(inst, "fmi2SetupExperiment", "only before initialisation");
    inst->m.time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Instance *inst = c;
    if (inst->state != ST_INSTANTIATED) return fail(inst, "fmi2EnterInitializationMode", "not instantiated");
    inst->state = ST_INIT;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *inst = c;
    if (inst->state != ST_INIT) return fail(inst, "fmi2ExitInitializationMode", "not in initialisation mode");
    const char *why = model_check(&inst->m);
    if (why) {
        inst->state = ST_ERROR;
        return fail(inst, "fmi2ExitInitializationMode", why);
    }
    model_initialise(&inst->m);
    inst->state = ST_STEP;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    ((Instance *)c)->state = ST_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    Instance *inst = c;
    model_defaults(&inst->m);
    inst->state = ST_INSTANTIATED;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    Instance *inst = c;
    for (size_t k = 0; k < nvr; k++) {
        double *p = model_real(&inst->m, vr[k]);
        if (!p) return fail(inst, "fmi2GetReal", "unknown value reference");
        value[k] = *p;
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    Instance *inst = c;
    for (size_t k = 0; k < nvr; k++) {
        if (vr[k] != VR_SUBSTEPS) return fail(inst, "fmi2GetInteger", "unknown value reference");
        value[k] = inst->m.substeps;
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    (void)vr; (void)value;
    return nvr ? fail(c, "fmi2GetBoolean", "this FMU has no Boolean variables") : fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    (void)vr; (void)value;
    return nvr ? fail(c, "fmi2GetString", "this FMU has no String variables") : fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    Instance *inst = c;
    for (size_t k = 0; k < nvr; k++) {
        if (vr[k] == VR_U_VOLTS) {
            inst->m.u_volts = value[k];
            continue;
        }
        if (!model_is_parameter(vr[k])) return fail(inst, "fmi2SetReal", "only u_volts and parameters can be set");
        if (inst->state != ST_INSTANTIATED && inst->state != ST_INIT)
            return fail(inst, "fmi2SetReal", "parameters are fixed after initialisation");
        *model_real(&inst->m, vr[k]) = value[k];
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    Instance *inst = c;
    for (size_t k = 0; k < nvr; k++) {
        if (vr[k] != VR_SUBSTEPS) return fail(inst, "fmi2SetInteger", "unknown value reference");
        if (inst->state != ST_INSTANTIATED && inst->state != ST_INIT)
            return fail(inst, "fmi2SetInteger", "parameters are fixed after initialisation");
        inst->m.substeps = value[k];
    }
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    (void)vr; (void)value;
    return nvr ? fail(c, "fmi2SetBoolean", "this FMU has no Boolean variables") : fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    (void)vr; (void)value;
    return nvr ? fail(c, "fmi2SetString", "this FMU has no String variables") : fmi2OK;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    (void)FMUstate;
    return fail(c, "fmi2GetFMUstate", "not supported");
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
    (void)FMUstate;
    return fail(c, "fmi2SetFMUstate", "not supported");
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    (void)FMUstate;
    return fail(c, "fmi2FreeFMUstate", "not supported");
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size) {
    (void)FMUstate; (void)size;
    return fail(c, "fmi2SerializedFMUstateSize", "not supported");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size) {
    (void)FMUstate; (void)serializedState; (void)size;
    return fail(c, "fmi2SerializeFMUstate", "not supported");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate) {
    (void)serializedState; (void)size; (void)FMUstate;
    return fail(c, "fmi2DeSerializeFMUstate", "not supported");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[]) {
    (void)vUnknown_ref; (void)nUnknown; (void)vKnown_ref; (void)nKnown; (void)dvKnown; (void)dvUnknown;
    return fail(c, "fmi2GetDirectionalDerivative", "not supported");
}

/* Co-simulation */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    (void)vr; (void)nvr; (void)order; (void)value;
    return fail(c, "fmi2SetRealInputDerivatives", "not supported (canInterpolateInputs=false)");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
    (void)vr; (void)nvr; (void)order; (void)value;
    return fail(c, "fmi2GetRealOutputDerivatives", "not supported (maxOutputDerivativeOrder=0)");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    (void)noSetFMUStatePriorToCurrentPoint;
    Instance *inst = c;
    if (inst->state != ST_STEP) return fail(inst, "fmi2DoStep", "not initialised (or terminated after an error)");
    if (!(communicationStepSize > 0)) return fail(inst, "fmi2DoStep", "communicationStepSize must be > 0");
#ifdef TYPE1_DC_FAIL_AFTER_STEPS
    if (inst->m.steps + 1 >= TYPE1_DC_FAIL_AFTER_STEPS) {
        inst->state = ST_ERROR;
        log_msg(inst, fmi2Error, "logStatusError", "fmi2DoStep: injected fault at step %ld (t = %g s)",
                inst->m.steps + 1, currentCommunicationPoint);
        return fmi2Error;
    }
#endif
    if (model_do_step(&inst->m, communicationStepSize)) {
        inst->state = ST_ERROR;
        log_msg(inst, fmi2Error, "logStatusError", "fmi2DoStep: state is no longer finite at t = %g s",
                currentCommunicationPoint + communicationStepSize);
        return fmi2Error;
    }
    inst->m.time = currentCommunicationPoint + communicationStepSize;
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) { return fail(c, "fmi2CancelStep", "doStep never returns pending"); }

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)s; (void)value;
    return fail(c, "fmi2GetStatus", "doStep never returns pending");
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    Instance *inst = c;
    if (s == fmi2LastSuccessfulTime) {
        *value = inst->m.time;
        return fmi2OK;
    }
    return fail(inst, "fmi2GetRealStatus", "only fmi2LastSuccessfulTime");
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)s; (void)value;
    return fail(c, "fmi2GetIntegerStatus", "not supported");
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    (void)s; (void)value;
    return fail(c, "fmi2GetBooleanStatus", "not supported");
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)s; (void)value;
    return fail(c, "fmi2GetStringStatus", "not supported");
}
