#include "physics/ode_world.h"

#include <mutex>

namespace rig::physics {
namespace {
std::mutex g_mutex;
int g_users = 0;
}  // namespace

OdeLibrary::OdeLibrary() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_users++ == 0) dInitODE2(0);
  dAllocateODEDataForThread(dAllocateMaskAll);
}

OdeLibrary::~OdeLibrary() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (--g_users == 0) dCloseODE();
}

}  // namespace rig::physics
