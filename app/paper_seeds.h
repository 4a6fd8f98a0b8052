// The paper report's studies over seeds: the learning experiments of the paper run for several
// seeds (5 by default, --seeds), so the report shows in-band fractions and learning-curve bands
// next to the paper's single curves.
#pragma once

#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/progress.h"

namespace hexafly {

/// A number for the report's HTML ("&mdash;" when not finite).
std::string reportNumber(double v, int digits = 3);

/// The seeds the report studies when none are given.
std::vector<std::uint64_t> defaultReportSeeds();

/// Runs learn (0.57 from G1), generalize (from G2 and G3) and track (0.71/0.57/0.71) over the
/// seeds into root/study_*, writes their figures and appends the section to html. Returns
/// the number of runs that blew up.
int paperSeedStudies(std::ostringstream& html, const std::filesystem::path& root,
                     const std::vector<std::uint64_t>& seeds, int threads, ProgressSink& progress);

}  // namespace hexafly
