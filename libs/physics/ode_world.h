// RAII ownership of ODE's global state and of one world with its spaces.
#pragma once

#include <ode/ode.h>

#include <stdexcept>

namespace rig::physics {

// ODE's internal errors and debug assertions (which abort() by default) are raised as this
// exception instead, so the numerical guard can stop the run with a report.
class OdeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// dInitODE2 once per process (reference counted), dCloseODE when the last user goes.
class OdeLibrary {
 public:
  OdeLibrary();
  ~OdeLibrary();
  OdeLibrary(const OdeLibrary&) = delete;
  OdeLibrary& operator=(const OdeLibrary&) = delete;
};

}  // namespace rig::physics
