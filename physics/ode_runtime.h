// Process- and thread-level ODE initialisation (dInitODE2 once; per-thread data) and ODE's
// error, debug and message handlers: nothing inside ODE ends the program unreported.
#pragma once

#include <stdexcept>
#include <string>

namespace hexafly {

/// An error or failed internal assertion reported by ODE (instead of ODE's abort()).
struct OdeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Initialises ODE once for the process (installing handlers that throw OdeError) and
/// allocates ODE's data for the calling thread. Call from every thread that creates or steps
/// a simulation (it is cheap when repeated).
void ensureOdeForThisThread();

}  // namespace hexafly
