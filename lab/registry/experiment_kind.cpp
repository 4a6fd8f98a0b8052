#include "lab/registry/experiment_kind.h"

namespace hexafly {

const std::vector<ExperimentKind>& allExperimentKinds() {
    static const std::vector<ExperimentKind> k{
        ExperimentKind::Cpg,   ExperimentKind::Gaits,      ExperimentKind::Walk,     ExperimentKind::Learn,
        ExperimentKind::Track, ExperimentKind::Generalize, ExperimentKind::Landscape};
    return k;
}

const char* experimentName(ExperimentKind k) {
    switch (k) {
    case ExperimentKind::Cpg: return "cpg";
    case ExperimentKind::Gaits: return "gaits";
    case ExperimentKind::Walk: return "walk";
    case ExperimentKind::Learn: return "learn";
    case ExperimentKind::Track: return "track";
    case ExperimentKind::Generalize: return "generalize";
    case ExperimentKind::Landscape: return "landscape";
    }
    return "?";
}

std::optional<ExperimentKind> parseExperimentKind(const std::string& name) {
    for (ExperimentKind k : allExperimentKinds())
        if (name == experimentName(k))
            return k;
    return std::nullopt;
}

std::string experimentNameList() {
    std::string s;
    for (ExperimentKind k : allExperimentKinds())
        s += (s.empty() ? "" : ", ") + std::string(experimentName(k));
    return s;
}

bool isLearningKind(ExperimentKind k) {
    return (kindBit(k) & kLearningKinds) != 0;
}
bool isRobotKind(ExperimentKind k) {
    return k != ExperimentKind::Cpg;
}

}  // namespace hexafly
