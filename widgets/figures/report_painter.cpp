#include "widgets/figures/report_painter.h"

#include <QString>

#include "widgets/figures/learn_figures.h"
#include "widgets/figures/paper_fig_5_2.h"
#include "widgets/figures/study_figures.h"

namespace hexafly {

std::vector<std::string> ReportPainter::study(const StudyDefinition& def, const std::filesystem::path& dir) {
    return writeStudyFigures(def, dir);
}

std::vector<std::string> ReportPainter::learnRun(const LearnResult& r, const ExperimentSpec& spec,
                                                 const std::string& dir) {
    return writeLearnFigures(r, spec, dir);
}

void ReportPainter::landscape(const LandscapeResult& r, double stepDeg, const std::string& title,
                              const std::string& file, const std::vector<double>& phi2, const std::vector<double>& phi3,
                              const PhaseBox& box) {
    writeLandscapeFigure(r, stepDeg, QString::fromStdString(title), file, phi2, phi3, box);
}

Fig52Numbers ReportPainter::fig52(const std::filesystem::path& gaitsCsv, const std::filesystem::path& dir) {
    return writeFig52(gaitsCsv, dir);
}

}  // namespace hexafly
