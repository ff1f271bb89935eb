#include "sim/ode_context.h"

#include <ode/ode.h>
#include <cstdarg>
#include <cstdio>
#include <mutex>

namespace evo {

namespace {
// Releases this thread's ODE data when the thread ends.
struct ThreadData {
  ThreadData() { dAllocateODEDataForThread(dAllocateMaskAll); }
  ~ThreadData() { dCleanupODEAllDataForThread(); }
};
[[noreturn]] void throw_failure(int num, const char* msg, va_list ap) {
  OdeFailure f;
  int n = std::snprintf(f.message, sizeof f.message, "ODE %d: ", num);
  if (n < 0) n = 0;
  std::vsnprintf(f.message + n, sizeof f.message - size_t(n), msg, ap);
  throw f;
}
// ODE reports recoverable solver trouble ("LCP internal error, s <= 0") through dMessage and
// carries on; a creature whose solve fails that way is caught by the blow-up checks if its
// state goes bad. Not printed, so it does not tear through progress bars.
void ignore_message(int, const char*, va_list) {}
}  // namespace

void ensure_ode_thread() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetErrorHandler(throw_failure);
    dSetDebugHandler(throw_failure);
    dSetMessageHandler(ignore_message);
  });
  thread_local ThreadData data;
  (void)data;
}

const char* ode_configuration() {
  ensure_ode_thread();
  return dGetConfiguration();
}

}  // namespace evo
