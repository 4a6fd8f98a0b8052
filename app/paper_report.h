// The `paper` experiment: gaits, learn, track and generalize (with the learned map) and the
// landscape (with the tracking trajectory overlaid), each in its own sub-folder of one report
// folder, the learning experiments again over several seeds (paper_seeds.h), and an
// index.html comparing every result with the paper's numbers.
#pragma once

#include <cstdint>
#include <vector>

#include "io/output_dir.h"

namespace hexafly {

/// Runs everything; returns the process exit status (0, or 3 if a simulation blew up).
/// seeds: the report's studies over seeds (empty: defaultReportSeeds()).
int runPaperReport(OutputDir& out, std::uint64_t seed, bool showProgress, int threads,
                   const std::vector<std::uint64_t>& seeds = {});

}  // namespace hexafly
