// The paper report's experiments: each experiment of the paper as a study over seeds that
// varies the model (paper, hexafly, the gait line's baseline), so every model runs on the same
// seeds; the table that compares them (in-band counts with their 95% intervals, McNemar's
// exact test against the paper's model on the same seeds), and experiments.csv, the list of
// what each study measures (docs/results keeps it with the studies' study.csv files).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "lab/progress.h"
#include "lab/report/report_figures.h"
#include "lab/studies/study.h"

namespace hexafly {

/// What the report runs, as the command line gave it.
struct PaperReportOptions {
    std::uint64_t seed = 1;                     ///< the single runs (gaits, Fig. 5.2, the landscape)
    std::vector<std::uint64_t> seeds;           ///< the studies' seeds (empty: 1-5)
    std::vector<std::string> models;            ///< empty: every model (models.h)
    bool ladder = false;                        ///< also the two ladders from paper to hexafly
    std::map<std::string, nlohmann::json> set;  ///< --set values, given to every part they apply to
    int threads = 1;
    bool showProgress = true;
    bool resume = false;               ///< finish a report that was stopped (its studies resume)
    ReportFigures* figures = nullptr;  ///< draws the figures (none: tables only); not in report.json

    std::vector<std::uint64_t> studySeeds() const;
    /// The --set values that apply to an experiment of this kind.
    std::map<std::string, nlohmann::json> setFor(ExperimentKind kind) const;
    std::vector<std::string> modelNames() const;
    nlohmann::ordered_json toJson() const;  ///< report.json
    static PaperReportOptions fromJson(const nlohmann::json& j);
};

/// One row of the comparison: an experiment of the paper, or one condition of a study.
struct ReportExperiment {
    std::string study;    ///< its study's folder, study_<study>
    std::string title;    ///< e.g. "learn 0.57 BL/s from G1"
    std::string paper;    ///< what the paper shows for it
    std::string command;  ///< the study command that runs it alone (with --vary model=...)
    std::optional<std::pair<std::string, std::string>> split;  ///< its condition in a study of several
};

/// The report's experiments, in the order they run (track's maps serve generalize and Fig. 5.10).
const std::vector<ReportExperiment>& reportExperiments();

/// The first seed's run of a condition, kept to draw its figures and trajectory.
struct ReportRun {
    ExperimentSpec spec;
    ExperimentRun run;
    std::filesystem::path dir;
    std::vector<std::string> figures;  ///< the files its figures were drawn to
};

/// A finished study of the report: its definition, rows and figures.
struct ReportStudy {
    StudyDefinition definition;
    std::vector<StudyRow> rows;
    int blewUp = 0;
    std::vector<std::string> figures;  ///< the study's own (figures/, learning curves per condition)
    /// The first seed's run of each condition, by its folder's name (none for runs a stopped
    /// report had finished before it was resumed).
    std::map<std::string, ReportRun> firstRuns;
};

/// Runs every experiment's study into root/study_* (resuming those a stopped report left) and
/// draws the first seed's figures; returns the studies by name.
std::map<std::string, ReportStudy> runReportStudies(const PaperReportOptions& opt, const std::filesystem::path& root,
                                                    ProgressSink& progress);

/// The models' comparison table (HTML) and experiments.csv in root.
void writeComparison(std::ostringstream& html, const std::map<std::string, ReportStudy>& studies,
                     const PaperReportOptions& opt, const std::filesystem::path& root);

/// A number for the report's HTML ("&mdash;" when not finite).
std::string reportNumber(double v, int digits = 3);
/// A p-value with two significant digits, in scientific notation below 0.001 (3.8e-06), as
/// docs/RESULTS.md prints them.
std::string reportP(double p);
/// A metric of every row (NaN where unmeasured).
std::vector<double> reportColumn(const std::vector<StudyRow>& rows, const std::string& name);

}  // namespace hexafly
