// Process- and thread-level ODE initialisation (dInitODE2 once; per-thread data).
#pragma once

namespace hexafly {

/// Initialises ODE once for the process and allocates ODE's data for the calling thread.
/// Call from every thread that creates or steps a simulation (it is cheap when repeated).
void ensureOdeForThisThread();

}  // namespace hexafly
