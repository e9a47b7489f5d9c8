#include "physics/ode_world.h"

#include <cstdarg>
#include <cstdio>
#include <mutex>

namespace rig::physics {
namespace {
std::mutex g_mutex;
int g_users = 0;

// ODE is C++ inside, so an exception thrown here unwinds through dWorldStep to our caller.
[[noreturn]] void ThrowOdeError(int num, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  throw OdeError("ODE internal error " + std::to_string(num) + ": " + text);
}

void PrintOdeMessage(int num, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  std::fprintf(stderr, "ODE message %d: %s\n", num, text);
}
}  // namespace

OdeLibrary::OdeLibrary() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_users++ == 0) {
    dInitODE2(0);
    dSetErrorHandler(&ThrowOdeError);
    dSetDebugHandler(&ThrowOdeError);
    dSetMessageHandler(&PrintOdeMessage);
  }
  dAllocateODEDataForThread(dAllocateMaskAll);
}

OdeLibrary::~OdeLibrary() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (--g_users == 0) dCloseODE();
}

}  // namespace rig::physics
