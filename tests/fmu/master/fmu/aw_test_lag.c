/* Test-only FMI 2.0 co-simulation FMU "AwTestLag", standalone (not the project's glue).
   Per step of length h with the input v = u + sum_i gain[i] w[i] held (zero-order hold),
   exactly:
     lag:        x <- a x + (1 - a) k v,  a = exp(-h / tau)
     integrator: x <- x + k v h
   y = x, steps = number of completed steps, above_half = (y > 0.5).
   fmi2DoStep from t >= fail_time (when fail_time >= 0) logs and returns fmi2Error. */
#include <fmi2Functions.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { VR_U, VR_Y, VR_K, VR_TAU, VR_X0, VR_FAIL, VR_STEPS, VR_ABOVE, VR_MODE, VR_W, VR_GAIN = 12 };
enum { kArray = 3 }; /* w[1..3] at VR_W.., gain[1..3] at VR_GAIN.. */

typedef struct {
  fmi2CallbackLogger logger;
  fmi2ComponentEnvironment env;
  char name[64];
  double u, x, k, tau, x0, fail_time, time;
  double w[kArray], gain[kArray];
  int steps;
  int integrator;
  int initialized;
} Lag;

static void log_error(Lag* m, const char* message, double value) {
  if (m->logger) m->logger(m->env, m->name, fmi2Error, "logStatusError", message, value);
}

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String guid,
                              fmi2String resourceLocation, const fmi2CallbackFunctions* functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
  (void)resourceLocation;
  (void)visible;
  (void)loggingOn;
  if (functions == NULL || fmuType != fmi2CoSimulation) return NULL;
  if (guid == NULL || strcmp(guid, "{6b0f2c5e-aw01-4c1a-9d7e-test0lag0001}") != 0) {
    if (functions->logger) {
      functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                        "wrong GUID %s", guid ? guid : "(null)");
    }
    return NULL;
  }
  Lag* m = (Lag*)calloc(1, sizeof(Lag));
  if (m == NULL) return NULL;
  m->logger = functions->logger;
  m->env = functions->componentEnvironment;
  strncpy(m->name, instanceName ? instanceName : "", sizeof m->name - 1);
  m->k = 1.0;
  m->tau = 1.0;
  m->fail_time = -1.0;
  for (int i = 0; i < kArray; ++i) m->gain[i] = 1.0;
  return m;
}

void fmi2FreeInstance(fmi2Component c) { free(c); }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[]) {
  (void)c;
  (void)on;
  (void)n;
  (void)cat;
  return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolDefined, fmi2Real tol,
                               fmi2Real start, fmi2Boolean stopDefined, fmi2Real stop) {
  (void)tolDefined;
  (void)tol;
  (void)stopDefined;
  (void)stop;
  ((Lag*)c)->time = start;
  return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  Lag* m = (Lag*)c;
  m->x = m->x0;
  return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  Lag* m = (Lag*)c;
  m->x = m->x0;
  m->initialized = 1;
  return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
  (void)c;
  return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
  Lag* m = (Lag*)c;
  m->x = m->x0;
  m->steps = 0;
  m->initialized = 0;
  return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
  Lag* m = (Lag*)c;
  for (size_t i = 0; i < n; ++i) {
    if (vr[i] >= VR_W && vr[i] < VR_W + kArray) {
      v[i] = m->w[vr[i] - VR_W];
      continue;
    }
    if (vr[i] >= VR_GAIN && vr[i] < VR_GAIN + kArray) {
      v[i] = m->gain[vr[i] - VR_GAIN];
      continue;
    }
    switch (vr[i]) {
      case VR_U: v[i] = m->u; break;
      case VR_Y: v[i] = m->initialized ? m->x : m->x0; break;
      case VR_K: v[i] = m->k; break;
      case VR_TAU: v[i] = m->tau; break;
      case VR_X0: v[i] = m->x0; break;
      case VR_FAIL: v[i] = m->fail_time; break;
      default:
        log_error(m, "fmi2GetReal: no Real with value reference %g", vr[i]);
        return fmi2Error;
    }
  }
  return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                       const fmi2Real v[]) {
  Lag* m = (Lag*)c;
  for (size_t i = 0; i < n; ++i) {
    if (!isfinite(v[i])) {
      log_error(m, "fmi2SetReal: value reference %g gets a non-finite value", vr[i]);
      return fmi2Error;
    }
    if (vr[i] >= VR_W && vr[i] < VR_W + kArray) {
      m->w[vr[i] - VR_W] = v[i];
      continue;
    }
    if (vr[i] >= VR_GAIN && vr[i] < VR_GAIN + kArray) {
      m->gain[vr[i] - VR_GAIN] = v[i];
      continue;
    }
    switch (vr[i]) {
      case VR_U: m->u = v[i]; break;
      case VR_K: m->k = v[i]; break;
      case VR_TAU:
        if (!(v[i] > 0.0)) {
          log_error(m, "tau must be > 0, got %g", v[i]);
          return fmi2Error;
        }
        m->tau = v[i];
        break;
      case VR_X0: m->x0 = v[i]; break;
      case VR_FAIL: m->fail_time = v[i]; break;
      default:
        log_error(m, "fmi2SetReal: value reference %g is not settable", vr[i]);
        return fmi2Error;
    }
  }
  return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          fmi2Integer v[]) {
  Lag* m = (Lag*)c;
  for (size_t i = 0; i < n; ++i) {
    if (vr[i] != VR_STEPS) {
      log_error(m, "fmi2GetInteger: no Integer %g", vr[i]);
      return fmi2Error;
    }
    v[i] = m->steps;
  }
  return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          fmi2Boolean v[]) {
  Lag* m = (Lag*)c;
  for (size_t i = 0; i < n; ++i) {
    if (vr[i] != VR_ABOVE) {
      log_error(m, "fmi2GetBoolean: no Boolean %g", vr[i]);
      return fmi2Error;
    }
    v[i] = (m->initialized ? m->x : m->x0) > 0.5 ? fmi2True : fmi2False;
  }
  return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
  Lag* m = (Lag*)c;
  for (size_t i = 0; i < n; ++i) {
    if (vr[i] != VR_MODE) {
      log_error(m, "fmi2GetString: no String %g", vr[i]);
      return fmi2Error;
    }
    v[i] = m->integrator ? "integrator" : "lag";
  }
  return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                         const fmi2String v[]) {
  Lag* m = (Lag*)c;
  for (size_t i = 0; i < n; ++i) {
    if (vr[i] != VR_MODE || v[i] == NULL) {
      log_error(m, "fmi2SetString: bad String %g", vr[i]);
      return fmi2Error;
    }
    if (strcmp(v[i], "lag") == 0)
      m->integrator = 0;
    else if (strcmp(v[i], "integrator") == 0)
      m->integrator = 1;
    else {
      log_error(m, "mode must be lag or integrator (value reference %g)", vr[i]);
      return fmi2Error;
    }
  }
  return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          const fmi2Integer v[]) {
  (void)v;
  if (n == 0) return fmi2OK;
  log_error((Lag*)c, "fmi2SetInteger: no settable Integer %g", vr[0]);
  return fmi2Error;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          const fmi2Boolean v[]) {
  (void)v;
  if (n == 0) return fmi2OK;
  log_error((Lag*)c, "fmi2SetBoolean: no settable Boolean %g", vr[0]);
  return fmi2Error;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior) {
  (void)noSetPrior;
  Lag* m = (Lag*)c;
  if (m->fail_time >= 0.0 && t >= m->fail_time - 1e-12) {
    log_error(m, "fail_time reached: doStep from t = %g s refused", t);
    return fmi2Error;
  }
  double input = m->u;
  for (int i = 0; i < kArray; ++i) input += m->gain[i] * m->w[i];
  if (m->integrator) {
    m->x += m->k * input * h;
  } else {
    const double a = exp(-h / m->tau);
    m->x = a * m->x + (1.0 - a) * m->k * input;
  }
  m->time = t + h;
  ++m->steps;
  return fmi2OK;
}

/* Not supported by this test FMU; exported because the standard requires every function. */
#define AW_UNSUPPORTED(name, params, unused) \
  fmi2Status name params {                   \
    unused;                                  \
    return fmi2Error;                        \
  }
AW_UNSUPPORTED(fmi2GetFMUstate, (fmi2Component c, fmi2FMUstate* s), ((void)c, (void)s))
AW_UNSUPPORTED(fmi2SetFMUstate, (fmi2Component c, fmi2FMUstate s), ((void)c, (void)s))
AW_UNSUPPORTED(fmi2FreeFMUstate, (fmi2Component c, fmi2FMUstate* s), ((void)c, (void)s))
AW_UNSUPPORTED(fmi2SerializedFMUstateSize, (fmi2Component c, fmi2FMUstate s, size_t* n),
               ((void)c, (void)s, (void)n))
AW_UNSUPPORTED(fmi2SerializeFMUstate, (fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n),
               ((void)c, (void)s, (void)b, (void)n))
AW_UNSUPPORTED(fmi2DeSerializeFMUstate,
               (fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate* s),
               ((void)c, (void)b, (void)n, (void)s))
AW_UNSUPPORTED(fmi2GetDirectionalDerivative,
               (fmi2Component c, const fmi2ValueReference u[], size_t nu,
                const fmi2ValueReference k[], size_t nk, const fmi2Real dk[], fmi2Real du[]),
               ((void)c, (void)u, (void)nu, (void)k, (void)nk, (void)dk, (void)du))
AW_UNSUPPORTED(fmi2SetRealInputDerivatives,
               (fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[],
                const fmi2Real v[]),
               ((void)c, (void)vr, (void)n, (void)o, (void)v))
AW_UNSUPPORTED(fmi2GetRealOutputDerivatives,
               (fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[],
                fmi2Real v[]),
               ((void)c, (void)vr, (void)n, (void)o, (void)v))
AW_UNSUPPORTED(fmi2CancelStep, (fmi2Component c), ((void)c))
AW_UNSUPPORTED(fmi2GetStatus, (fmi2Component c, const fmi2StatusKind k, fmi2Status* v),
               ((void)c, (void)k, (void)v))
AW_UNSUPPORTED(fmi2GetRealStatus, (fmi2Component c, const fmi2StatusKind k, fmi2Real* v),
               ((void)c, (void)k, (void)v))
AW_UNSUPPORTED(fmi2GetIntegerStatus, (fmi2Component c, const fmi2StatusKind k, fmi2Integer* v),
               ((void)c, (void)k, (void)v))
AW_UNSUPPORTED(fmi2GetBooleanStatus, (fmi2Component c, const fmi2StatusKind k, fmi2Boolean* v),
               ((void)c, (void)k, (void)v))
AW_UNSUPPORTED(fmi2GetStringStatus, (fmi2Component c, const fmi2StatusKind k, fmi2String* v),
               ((void)c, (void)k, (void)v))
