#include "lab/report/report_experiments.h"

#include <cmath>
#include <cstdio>
#include <mutex>

#include "core/io/atomic_file.h"
#include "lab/registry/models.h"
#include "lab/registry/registry.h"
#include "lab/studies/study_stats.h"

namespace hexafly {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::uint64_t> PaperReportOptions::studySeeds() const {
    return seeds.empty() ? std::vector<std::uint64_t>{1, 2, 3, 4, 5} : seeds;
}

std::map<std::string, json> PaperReportOptions::setFor(ExperimentKind kind) const {
    std::map<std::string, json> out;
    for (const auto& [k, v] : set)
        if (const ExperimentParam* p = findExperimentParam(k); p && paramAppliesTo(*p, kind))
            out[k] = v;
    return out;
}

std::vector<std::string> PaperReportOptions::modelNames() const {
    if (!models.empty())
        return models;
    // The paper's model first: every other model is compared with it.
    std::vector<std::string> m{"paper"};
    for (const Model& x : hexafly::models())
        if (x.name != "paper")
            m.push_back(x.name);
    return m;
}

nlohmann::ordered_json PaperReportOptions::toJson() const {
    nlohmann::ordered_json j{{"format", "hexafly-report"}, {"version", 1},           {"seed", seed},
                             {"seeds", studySeeds()},      {"models", modelNames()}, {"ladder", ladder}};
    j["set"] = nlohmann::ordered_json::object();
    for (const auto& [k, v] : set)
        j["set"][k] = v;
    return j;
}

PaperReportOptions PaperReportOptions::fromJson(const json& j) {
    if (!j.is_object() || j.value("format", "") != "hexafly-report" || j.value("version", 0) != 1)
        throw std::invalid_argument("not a hexafly report plan (format \"hexafly-report\", version 1)");
    PaperReportOptions o;
    o.seed = j.at("seed").get<std::uint64_t>();
    o.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
    o.models = j.at("models").get<std::vector<std::string>>();
    o.ladder = j.at("ladder").get<bool>();
    for (auto it = j.at("set").begin(); it != j.at("set").end(); ++it)
        o.set[it.key()] = it.value();
    return o;
}

const std::vector<ReportExperiment>& reportExperiments() {
    static const std::vector<ReportExperiment> e = {
        {"learn_g1", "learn 0.57 BL/s from G1", "Figs. 5.4-5.7: the speed converges to 0.57 in about 1500 s",
         "study learn --target 0.57", std::nullopt},
        {"learn_g2", "learn 0.57 BL/s from G2", "Figs. 5.5, 5.7: learning starts from G2",
         "study learn --target 0.57 --gait G2", std::nullopt},
        {"learn_fast", "learn 0.57 BL/s from the fastest point (135, 225)", "Fig. 5.6: learning starts at about 1 BL/s",
         "study learn --target 0.57 --phases 135,225", std::nullopt},
        {"track", "track 0.71 → 0.57 → 0.71 BL/s", "Fig. 5.8: the frozen map follows each reference", "study track",
         std::nullopt},
        {"generalize", "generalize to 0.57 BL/s from G2", "Fig. 5.9: the frozen map reaches 0.57 from G2",
         "study generalize --vary controller.gait=G2,G3", std::pair<std::string, std::string>{"controller.gait", "G2"}},
        {"generalize", "generalize to 0.57 BL/s from G3", "(the paper shows G2 only)",
         "study generalize --vary controller.gait=G2,G3", std::pair<std::string, std::string>{"controller.gait", "G3"}},
        {"fig510", "Fig. 5.10: from the fastest point to 0.46 BL/s (300 s)",
         "Fig. 5.10: the frozen map goes from 0.89 to 0.46 BL/s",
         "study track --profile 0.46 --duration 300 --phases 135,225", std::nullopt},
    };
    return e;
}

namespace {

// The study of an experiment: its kind, its own values, its factors besides the model.
StudyDefinition studyOf(const std::string& name) {
    StudyDefinition d;
    if (name.rfind("learn_", 0) == 0)
        d.kind = ExperimentKind::Learn;
    else
        d.kind = name == "generalize" ? ExperimentKind::Generalize : ExperimentKind::Track;
    if (name == "learn_g2")
        d.base["controller.gait"] = "G2";
    if (name == "learn_fast" || name == "fig510")
        d.base["controller.phases_deg"] = json::array({135.0, 225.0});
    if (name == "fig510") {
        d.base["reference.speeds_bl_s"] = json::array({0.46});
        d.base["duration_s"] = 300.0;
    }
    if (name == "generalize")
        d.factors.push_back({"controller.gait", "controller.gait", {"G2", "G3"}, {"G2", "G3"}});
    return d;
}

ReportStudy runOneStudy(const std::string& name, const PaperReportOptions& opt, const fs::path& root,
                        ProgressSink& progress) {
    ReportStudy s;
    StudyDefinition& d = s.definition;
    d = studyOf(name);
    for (const auto& [k, v] : opt.setFor(d.kind))  // over the experiment's own: what the user sets wins
        d.base[k] = v;
    d.seeds = opt.studySeeds();
    StudyFactor model{"model", "model", {}, opt.modelNames()};
    for (const std::string& m : model.texts)
        model.values.push_back(m);
    d.factors.insert(d.factors.begin(), model);
    if (name == "generalize" || name == "fig510")  // one learning per model and seed (study_maps.cpp)
        d.mapsFrom = fs::absolute(root / "study_track").lexically_normal().string();
    const fs::path dir = root / ("study_" + name);
    std::mutex lock;
    const RunHook keep = [&](const ExperimentSpec& spec, const ExperimentRun& run, const fs::path& runDir) {
        if (spec.seed != d.seeds.front())
            return;
        std::lock_guard<std::mutex> g(lock);
        s.firstRuns[runDir.parent_path().filename().string()] = {spec, run, runDir, {}};
    };
    const bool resume = opt.resume && fs::exists(dir / "study.json");
    const StudyResult r = runStudy(d, dir, opt.threads, Shard{}, progress, keep, resume);
    s.rows = r.rows;
    for (const StudyRow& row : r.rows)
        s.blewUp += row.status == "blew_up";
    if (opt.figures)
        s.figures = opt.figures->study(d, dir);
    for (auto& [label, first] : s.firstRuns)  // (Qwt draws on this thread, not the study's)
        if (first.run.learn && opt.figures)
            first.figures = opt.figures->learnRun(*first.run.learn, first.spec, first.dir.string());
    return s;
}

}  // namespace

std::map<std::string, ReportStudy> runReportStudies(const PaperReportOptions& opt, const fs::path& root,
                                                    ProgressSink& progress) {
    std::map<std::string, ReportStudy> out;
    for (const ReportExperiment& e : reportExperiments())
        if (!out.count(e.study))
            out[e.study] = runOneStudy(e.study, opt, root, progress);
    return out;
}

std::string reportNumber(double v, int digits) {
    if (!std::isfinite(v))
        return "&mdash;";
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

std::string reportP(double p) {
    if (!std::isfinite(p))
        return "&mdash;";
    char b[32];
    std::snprintf(b, sizeof b, p >= 0.001 ? "%.2g" : "%.1e", p);
    return b;
}

std::vector<double> reportColumn(const std::vector<StudyRow>& rows, const std::string& name) {
    std::vector<double> c;
    for (const StudyRow& r : rows)
        c.push_back(studyCellValue(r, name));
    return c;
}

}  // namespace hexafly
