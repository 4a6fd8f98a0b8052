// The paper report's figures drawn with the Qwt plot classes (lab/report/report_figures.h).
// Needs a QApplication.
#pragma once

#include "lab/report/report_figures.h"

namespace hexafly {

class ReportPainter : public ReportFigures {
public:
    std::vector<std::string> study(const StudyDefinition& def, const std::filesystem::path& dir) override;
    std::vector<std::string> learnRun(const LearnResult& r, const ExperimentSpec& spec,
                                      const std::string& dir) override;
    void landscape(const LandscapeResult& r, double stepDeg, const std::string& title, const std::string& file,
                   const std::vector<double>& phi2, const std::vector<double>& phi3, const PhaseBox& box) override;
    Fig52Numbers fig52(const std::filesystem::path& gaitsCsv, const std::filesystem::path& dir) override;
};

}  // namespace hexafly
