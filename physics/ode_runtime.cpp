#include "physics/ode_runtime.h"

#include <cstdarg>
#include <cstdio>
#include <mutex>

#include <ode/ode.h>

namespace hexafly {

namespace {
std::string format(const char* fmt, va_list ap) {
    char buf[1024];
    std::vsnprintf(buf, sizeof buf, fmt, ap);
    return buf;
}
// ODE's default error and debug handlers abort the process. These throw instead: the
// simulation that caused it fails with a message (ODE is C++ inside, so the exception unwinds).
[[noreturn]] void odeError(int num, const char* fmt, va_list ap) {
    throw OdeError("ODE error " + std::to_string(num) + ": " + format(fmt, ap));
}
[[noreturn]] void odeDebug(int num, const char* fmt, va_list ap) {
    throw OdeError("ODE internal error " + std::to_string(num) + ": " + format(fmt, ap));
}
void odeMessage(int num, const char* fmt, va_list ap) {
    std::fprintf(stderr, "hexafly: ODE message %d: %s\n", num, format(fmt, ap).c_str());
}
}  // namespace

void ensureOdeForThisThread() {
    static std::once_flag once;
    std::call_once(once, [] {
        dInitODE2(0);
        dSetErrorHandler(odeError);
        dSetDebugHandler(odeDebug);
        dSetMessageHandler(odeMessage);
    });
    thread_local bool allocated = false;
    if (!allocated) {
        dAllocateODEDataForThread(dAllocateMaskAll);
        allocated = true;
    }
}

}  // namespace hexafly
