#include "lab/report/paper_report.h"

#include <algorithm>
#include <iostream>

#include "core/io/atomic_file.h"
#include "core/io/text_file.h"
#include "lab/console_progress.h"
#include "lab/registry/models.h"
#include "lab/registry/registry.h"
#include "lab/report/report_ladder.h"
#include "lab/report/report_landscape.h"
#include "lab/runners/run_experiment.h"

namespace hexafly {

namespace fs = std::filesystem;

namespace {

std::string img(const fs::path& root, const std::string& file, int width = 480) {
    if (!fs::exists(file))
        return "";
    return "<img src=\"" + fs::relative(file, root).generic_string() + "\" width=\"" + std::to_string(width) + "\">\n";
}

// A single run of the report (gaits, landscape) in its own folder, with the --set values that apply.
ExperimentRun runSingle(ExperimentKind kind, const PaperReportOptions& opt, const fs::path& dir, ProgressSink& progress,
                        ExperimentSpec& spec) {
    std::map<std::string, nlohmann::json> values = opt.setFor(kind);
    values["seed"] = opt.seed;
    spec = ExperimentSpec::forKind(kind);
    applyParams(spec, values);
    OutputDir out;
    out.prepare(dir);
    RunOptions ro;
    ro.threads = opt.threads;
    return runExperiment(spec, out, progress, ro);
}

void header(std::ostringstream& h, const PaperReportOptions& opt) {
    const auto seeds = opt.studySeeds();
    h << "<!doctype html><html><head><meta charset=\"utf-8\"><title>hexafly: the paper's experiments under "
         "each model</title><style>body{font-family:sans-serif;max-width:1300px;margin:2em auto}"
         "table{border-collapse:collapse;margin-bottom:1em}td,th{border:1px solid #aaa;padding:3px 8px;"
         "text-align:right;vertical-align:top}th{background:#eee;text-align:center}small{color:#555}"
         "td.n{white-space:nowrap}code.long{overflow-wrap:anywhere}</style></head><body>\n"
         "<h1>Speed control on a CNN-CPG hexapod (Arena, Arena &amp; Patan&egrave;): the paper's experiments "
         "under the paper's model, hexafly's, and a controller that needs no learning</h1>\n<p>Every number "
         "below was measured by this run, in the ODE simulation, on seeds "
      << seeds.front() << "&ndash;" << seeds.back() << " (" << seeds.size()
      << " per experiment and model; <code>--seeds</code> changes them, <code>--model</code> the models). "
         "The models (<code>hexafly --headless models</code> lists their values):</p>\n<ul>\n";
    for (const std::string& n : opt.modelNames())
        h << "<li><code>" << n << "</code>: " << findModel(n)->description << "</li>\n";
    h << "</ul>\n";
    if (!opt.set.empty()) {
        h << "<p>Changed for every part they apply to:";
        for (const auto& [k, v] : opt.set)
            h << " <code>" << k << "=" << formatParamValue(v) << "</code>";
        h << "</p>\n";
    }
}

void gaitsSection(std::ostringstream& h, const GaitsResult& g, const Fig52Numbers& n) {
    const double paper[3] = {0.60, 0.73, 0.77};
    h << "<h2>Gait speeds (Table 5.1) and leg kinematics (Fig. 5.2)</h2><table><tr><th>gait</th><th>paper "
         "(BL/s)</th><th>hexafly's robot (BL/s)</th><th>stance agreement</th><th>upright</th></tr>\n";
    for (int k = 0; k < 3; ++k)
        h << "<tr><td>" << gaitName(static_cast<Gait>(k)) << "</td><td>" << reportNumber(paper[k], 2) << "</td><td>"
          << reportNumber(g.gaits[k].speedBlS) << "</td><td>" << reportNumber(g.gaits[k].stanceAgreement) << "</td><td>"
          << (g.gaits[k].upright ? "yes" : "no") << "</td></tr>\n";
    h << "</table><p>Every model walks the same robot. In G1 (last two cycles): front leg coxa "
      << reportNumber(n.coxaMinDeg, 1) << "&ndash;" << reportNumber(n.coxaMaxDeg, 1) << "&deg;, femur "
      << reportNumber(n.femurMinDeg, 1) << "&ndash;" << reportNumber(n.femurMaxDeg, 1) << "&deg;, tibia "
      << reportNumber(n.tibiaMinDeg, 1) << "&ndash;" << reportNumber(n.tibiaMaxDeg, 1) << "&deg;; hind leg AEP "
      << reportNumber(n.hindAepMm, 2) << " mm, PEP " << reportNumber(n.hindPepMm, 2) << " mm (" << n.hindSteps
      << " steps).</p>\n"
      << "<img src=\"gaits/fig_5_2_front_joints.png\" width=\"480\"><img src=\"gaits/fig_5_2_hind_loop.png\" "
         "width=\"480\">\n";
}

// Each experiment's learning curves over the seeds and its first seed's run under each model.
void figureSections(std::ostringstream& h, const std::map<std::string, ReportStudy>& studies,
                    const std::vector<std::string>& models, const fs::path& root) {
    h << "<h2>Figures</h2><p>Per experiment: every seed's speed with the median and interquartile band, then "
         "the first seed's run under each model (the paper shows one run: Figs. 5.4&ndash;5.10).</p>\n";
    for (const ReportExperiment& e : reportExperiments()) {
        if (e.split && e.split->second != "G2")
            continue;  // (generalize: one section for both starts)
        const ReportStudy& s = studies.at(e.study);
        h << "<h3>" << (e.split ? std::string("generalize to 0.57 BL/s from G2 and G3") : e.title) << "</h3>\n";
        for (const std::string& f : s.figures)
            if (fs::path(f).filename().string().rfind("curve_", 0) == 0)
                h << img(root, f, 400);
        h << "<br>\n";
        for (const std::string& m : models)
            for (const auto& [label, r] : s.firstRuns) {
                if (r.spec.model != m)
                    continue;
                h << "<p><code>" << label << "</code>, seed " << r.spec.seed << ":</p>\n";
                for (const std::string& f : r.figures) {
                    const std::string name = fs::path(f).filename().string();
                    const bool weights =
                        name.find("weights") != std::string::npos || name.find("stepping") != std::string::npos;
                    if (!weights || e.study == "learn_g1")  // (the map's weights and the stepping: Figs. 5.4-5.7)
                        h << img(root, f, 400);
                }
            }
    }
}

}  // namespace

bool hasReportPlan(const fs::path& dir) {
    return fs::exists(dir / "report.json");
}

PaperReportOptions readReportPlan(const fs::path& dir) {
    const fs::path f = dir / "report.json";
    try {
        return PaperReportOptions::fromJson(
            nlohmann::json::parse(readTextFileOr<std::invalid_argument>(f.string(), "report plan")));
    } catch (const std::exception& e) {
        throw std::invalid_argument(f.string() + ": " + e.what());
    }
}

int runPaperReport(OutputDir& out, const PaperReportOptions& opt) {
    const fs::path root = out.path();
    writeFileAtomically(root / "report.json", jsonText(opt.toJson(), 2) + "\n");
    ConsoleProgress progress(opt.showProgress);
    std::ostringstream h;
    header(h, opt);
    const auto studies = runReportStudies(opt, root, progress);
    writeComparison(h, studies, opt, root);
    int blewUp = 0;
    for (const auto& [name, s] : studies)
        blewUp += s.blewUp;
    blewUp += ladderSection(h, opt, root, progress);
    silentSection(h);
    ExperimentSpec gs, ls;
    const ExperimentRun g = runSingle(ExperimentKind::Gaits, opt, root / "gaits", progress, gs);
    gaitsSection(h, *g.gaits,
                 opt.figures ? opt.figures->fig52(root / "gaits" / "gaits.csv", root / "gaits") : Fig52Numbers{});
    const ExperimentRun l = runSingle(ExperimentKind::Landscape, opt, root / "landscape", progress, ls);
    const auto& fig510 = studies.at("fig510").firstRuns;
    const auto traj = fig510.find("model=hexafly");
    landscapeSection(h, *l.landscape, ls, root / "landscape", traj == fig510.end() ? nullptr : &traj->second,
                     opt.figures);
    figureSections(h, studies, opt.modelNames(), root);
    h << "</body></html>\n";
    const auto index = out.file("index.html");
    writeFileAtomically(index, h.str());
    std::cout << "hexafly: paper report: " << index.string() << "\n";
    return blewUp > 0 || g.summary.blewUp ? 3 : 0;
}

}  // namespace hexafly
