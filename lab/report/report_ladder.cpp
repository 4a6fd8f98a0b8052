// The report's departures from the paper: the ladder from `paper` to `hexafly` (measured with
// --ladder, else listed), and what each model does where the paper is silent.
#include "lab/report/report_ladder.h"

#include <algorithm>

#include "core/io/csv.h"
#include "lab/registry/models.h"
#include "lab/registry/registry.h"
#include "lab/runners/prelearning.h"

namespace hexafly {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string html(const std::string& s) {
    std::string o;
    for (char c : s)
        o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
    return o;
}

StudyDefinition ladderStudy(ExperimentKind kind, const PaperReportOptions& opt) {
    StudyDefinition d;
    d.kind = kind;
    d.base = opt.setFor(kind);
    d.base["model"] = "paper";
    d.seeds = opt.studySeeds();
    std::vector<LadderChange> changes;
    for (LadderChange& c : paperToHexaflyChanges())
        if (c.kinds & kindBit(kind))
            changes.push_back(std::move(c));
    d.factors.push_back(ladderFactor(changes));
    return d;
}

// "3 NAME=V" -> "NAME=V" (the rung number has its own column); "0 base" -> "base".
std::string changeText(const std::string& c) {
    const auto space = c.find(' ');
    return space == std::string::npos ? c : c.substr(space + 1);
}

// ladder.csv as a table: each rung's change, kind, in-band count, the test against the rung below.
void ladderTable(std::ostringstream& h, const fs::path& file) {
    const CsvTable t = readCsvTable(file);
    auto cell = [&](const std::vector<std::string>& r, const char* name) {
        const int c = t.column(name);
        return c >= 0 && std::size_t(c) < r.size() ? r[std::size_t(c)] : std::string();
    };
    h << "<table><tr><th>rung</th><th>change</th><th>kind</th><th>in band</th><th>95% CI</th>"
         "<th>fixed, lost, p (vs the rung below)</th><th style=\"text-align:left\">what it answers</th></tr>\n";
    for (const auto& r : t.rows) {
        const double lo = std::stod(cell(r, "in_band_ci_low")), hi = std::stod(cell(r, "in_band_ci_high"));
        const std::string p = cell(r, "mcnemar_p_vs_below");
        h << "<tr><td>" << cell(r, "rung") << "</td><td style=\"text-align:left;min-width:240px\"><code class=\"long\">"
          << html(changeText(cell(r, "change"))) << "</code></td><td>" << cell(r, "kind") << "</td><td class=\"n\">"
          << cell(r, "in_band") << "/" << cell(r, "n") << "</td><td class=\"n\">" << reportNumber(100 * lo, 0)
          << "&ndash;" << reportNumber(100 * hi, 0) << " %</td><td class=\"n\">"
          << (p.empty()
                  ? "&mdash;"
                  : cell(r, "fixed_vs_below") + ", " + cell(r, "lost_vs_below") + ", p = " + reportP(std::stod(p)))
          << "</td><td style=\"text-align:left\">"
          << (cell(r, "rung") == "0" ? std::string("the base: the model the ladder starts from")
                                     : html(cell(r, "answers")))
          << "</td></tr>\n";
    }
    h << "</table>\n";
}

// The ladder's changes, unmeasured (the report ran without --ladder).
void ladderList(std::ostringstream& h) {
    h << "<table><tr><th>rung</th><th>change</th><th>departure</th><th>kind</th>"
         "<th style=\"text-align:left\">what it answers</th></tr>\n";
    int k = 0;
    for (const ModelValue& v : paperToHexaflyLadder())
        h << "<tr><td>" << ++k << "</td><td style=\"text-align:left;min-width:240px\"><code class=\"long\">"
          << html(v.param) << "=" << html(formatParamValue(v.value)) << "</code></td><td style=\"text-align:left\">"
          << html(v.source) << "</td><td>" << v.role << "</td><td style=\"text-align:left\">" << html(v.answers)
          << "</td></tr>\n";
    h << "</table>\n";
}

}  // namespace

int ladderSection(std::ostringstream& h, const PaperReportOptions& opt, const fs::path& root, ProgressSink& progress) {
    h << "<h2>From the paper's model to hexafly's, one departure at a time</h2>\n<p>Each rung adds one "
         "departure to the rung below, on the same seeds; <i>mechanism</i>: it answers something the robot or "
         "the map does (measured); <i>engineering</i>: a rule that filters or keeps good outcomes, with no "
         "mechanism behind it. The learn ladder leaves out the changes that only a frozen map uses; each track rung "
         "tests the map its learn rung learned (the same rules and seed learn the same map).</p>\n";
    if (!opt.ladder) {
        const auto rungs = [](ExperimentKind k) {
            return 1 + std::count_if(paperToHexaflyLadder().begin(), paperToHexaflyLadder().end(),
                                     [&](const ModelValue& v) { return (v.kinds & kindBit(k)) != 0; });
        };
        h << "<p>Not measured in this report (<code>--ladder</code> runs both ladders over the report's seeds: "
          << rungs(ExperimentKind::Learn) << " rungs on learn, " << rungs(ExperimentKind::Track)
          << " on track; docs/RESULTS.md has them over 20 seeds). The changes, in order:</p>\n";
        ladderList(h);
        return 0;
    }
    int blewUp = 0;
    for (const auto& [kind, name] : {std::pair{ExperimentKind::Learn, "learn 0.57 BL/s from G1"},
                                     std::pair{ExperimentKind::Track, "track 0.71 → 0.57 → 0.71 BL/s"}}) {
        StudyDefinition d = ladderStudy(kind, opt);
        const fs::path dir = root / (std::string("study_ladder_") + experimentName(kind));
        // Each track rung tests the map the learn rung of the same rules learned, when that
        // learning is the one the test would do first (not with --set changing the pre-learning).
        if (kind == ExperimentKind::Track &&
            learnsTheMapOf(ladderStudy(ExperimentKind::Learn, opt).runSpec(0), d.runSpec(0)))
            d.mapsFrom = fs::absolute(root / "study_ladder_learn").lexically_normal().string();
        const StudyResult r =
            runStudy(d, dir, opt.threads, Shard{}, progress, {}, opt.resume && fs::exists(dir / "study.json"));
        blewUp +=
            int(std::count_if(r.rows.begin(), r.rows.end(), [](const StudyRow& x) { return x.status == "blew_up"; }));
        if (opt.figures)
            opt.figures->study(d, dir);
        h << "<h3>" << name << "</h3>\n";
        ladderTable(h, dir / "ladder.csv");
    }
    return blewUp;
}

void silentSection(std::ostringstream& h) {
    h << "<h2>Where the paper is silent</h2>\n<p>Where the paper says nothing that fixes a behaviour, every "
         "model here runs hexafly's choice (<code>paper</code> borrows it); the switch that changes it is "
         "named.</p>\n<table><tr><th>topic</th><th style=\"text-align:left\">what runs</th></tr>\n";
    for (const ModelChoice& c : findModel("paper")->silent)
        h << "<tr><td style=\"text-align:left\">" << html(c.topic) << "</td><td style=\"text-align:left\">"
          << html(c.choice) << "</td></tr>\n";
    h << "</table>\n";
}

}  // namespace hexafly
