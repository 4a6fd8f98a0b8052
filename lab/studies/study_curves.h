// The learning curves of one condition of a study folder, read from its finished runs' NAME.csv
// (so a merged study reads the same): every seed's speed per iteration, and the median and
// interquartile range of the seeds' means in time bins. Drawn by the study figures and the
// workbench's Compare dock.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "lab/studies/study.h"

namespace hexafly {

struct SeedCurve {
    std::uint64_t seed = 0;
    std::vector<double> t, speed, reference;  ///< per iteration: s, BL/s, BL/s
};

struct LearningCurves {
    std::string condition;                    ///< the condition's folder name (runs/<condition>/seed-N)
    std::vector<SeedCurve> seeds;             ///< the finished runs
    std::vector<double> t, median, q25, q75;  ///< per bin (centres), over the seeds' bin means
};

/// Condition c of the study in dir; runs without NAME.csv (unfinished, another shard's) are left out.
LearningCurves learningCurves(const StudyDefinition& def, std::size_t c, const std::filesystem::path& dir,
                              double binS = 30.0);

}  // namespace hexafly
