// The `paper` report: every experiment of the paper as a study over seeds under each named
// model (the paper's Motor Map as printed, hexafly's, and the gait line's baseline) side by
// side with the paper's figures and numbers, the ladder from the paper's model to hexafly's,
// what runs where the paper is silent, the gait speeds, Fig. 5.2 and the speed landscape's
// shape, in one folder with index.html. Every number comes from what this run wrote.
#pragma once

#include "core/io/output_dir.h"
#include "lab/report/report_experiments.h"

namespace hexafly {

/// Runs everything into out (report.json first, so --resume can finish it); returns the exit
/// status (0, or 3 if a simulation blew up).
int runPaperReport(OutputDir& out, const PaperReportOptions& opt);

/// Whether dir holds a report's plan (report.json).
bool hasReportPlan(const std::filesystem::path& dir);
/// The options a report in dir was started with, to resume it. Throws std::invalid_argument
/// naming the file.
PaperReportOptions readReportPlan(const std::filesystem::path& dir);

}  // namespace hexafly
