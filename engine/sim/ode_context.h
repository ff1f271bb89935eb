#pragma once
// ODE needs dInitODE2 once per process and dAllocateODEDataForThread in every thread that
// steps a world. ensure_ode_thread() does both, lazily; any thread may call it any time.
namespace evo {

// Also installs ODE error and debug handlers that throw OdeFailure instead of aborting the
// process (ODE calls abort() after its handler returns), so a creature whose numbers went
// bad inside a step is reported as blown up, never a crash.
void ensure_ode_thread();

struct OdeFailure {
  char message[256];
};

// ODE's configuration string (dGetConfiguration), e.g. "ODE ... ODE_double_precision".
const char* ode_configuration();

}  // namespace evo
