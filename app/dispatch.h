// Runs a parsed headless invocation: one experiment, the paper report, a study or a merge;
// prints what it did and where the results are, and maps every failure to an exit status
// (0 ok, 1 run failed, 2 bad input, 3 blew up).
#pragma once

#include "app/cli.h"

namespace hexafly {

int runHeadless(const cli::Invocation& inv);

}  // namespace hexafly
