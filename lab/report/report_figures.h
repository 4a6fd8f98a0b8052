// What the paper report draws, as an interface: the figures are their own target
// (widgets/figures/, Qwt), so the lab links no Qt Widgets. The command line hands the report
// the painter (widgets/figures/report_painter.h); a report given none writes its tables only.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "lab/registry/experiment_spec.h"
#include "lab/runners/landscape_experiment.h"
#include "lab/runners/learning_experiments.h"
#include "lab/studies/study.h"

namespace hexafly {

/// What Fig. 5.2 reads from the walking robot: the front leg's joint ranges and the hind foot's
/// mean positions at touch-down and lift-off.
struct Fig52Numbers {
    double coxaMinDeg = 0, coxaMaxDeg = 0, femurMinDeg = 0, femurMaxDeg = 0, tibiaMinDeg = 0, tibiaMaxDeg = 0;
    double hindAepMm = 0, hindPepMm = 0;  ///< mean foot x (body frame) at touch-down / lift-off
    int hindSteps = 0;
};

class ReportFigures {
public:
    virtual ~ReportFigures() = default;
    /// A study folder's figures (figures/ in dir); the files written.
    virtual std::vector<std::string> study(const StudyDefinition& def, const std::filesystem::path& dir) = 0;
    /// A learning run's figures (Figs. 5.4-5.8 style) into dir; the files written.
    virtual std::vector<std::string> learnRun(const LearnResult& r, const ExperimentSpec& spec,
                                              const std::string& dir) = 0;
    /// The speed landscape with a phase trajectory (and its box) over it, to file.
    virtual void landscape(const LandscapeResult& r, double stepDeg, const std::string& title, const std::string& file,
                           const std::vector<double>& phi2, const std::vector<double>& phi3, const PhaseBox& box) = 0;
    /// Fig. 5.2 from a gaits.csv's G1 rows into dir, and its numbers.
    virtual Fig52Numbers fig52(const std::filesystem::path& gaitsCsv, const std::filesystem::path& dir) = 0;
};

}  // namespace hexafly
