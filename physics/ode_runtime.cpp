#include "ode_runtime.h"

#include <mutex>
#include <ode/ode.h>

namespace hexafly {

void ensureOdeForThisThread() {
    static std::once_flag once;
    std::call_once(once, [] { dInitODE2(0); });
    thread_local bool allocated = false;
    if (!allocated) {
        dAllocateODEDataForThread(dAllocateMaskAll);
        allocated = true;
    }
}

}  // namespace hexafly
