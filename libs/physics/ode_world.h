// RAII ownership of ODE's global state and of one world with its spaces.
#pragma once

#include <ode/ode.h>

namespace rig::physics {

// dInitODE2 once per process (reference counted), dCloseODE when the last user goes.
class OdeLibrary {
 public:
  OdeLibrary();
  ~OdeLibrary();
  OdeLibrary(const OdeLibrary&) = delete;
  OdeLibrary& operator=(const OdeLibrary&) = delete;
};

}  // namespace rig::physics
