// Joins the folders of a sharded study or landscape (--shard I/N) into exactly what one
// process writes: study.csv / landscape.csv byte for byte, the same statistics, and the runs'
// folders. Refuses incomplete or mismatched shard sets.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "core/io/csv.h"
#include "lab/runners/landscape_experiment.h"
#include "lab/studies/study.h"

namespace hexafly {

/// A shard set that cannot be merged; the message names the folder and the reason.
struct MergeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct MergeResult {
    bool study = false;          ///< a study (else a landscape)
    StudyDefinition definition;  ///< study
    std::optional<LandscapeResult> landscape;
    std::optional<ExperimentSpec> landscapeSpec;
};

MergeResult mergeShards(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out);

}  // namespace hexafly
