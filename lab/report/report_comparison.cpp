// The report's table of the models side by side, from the rows its studies wrote.
#include <algorithm>
#include <cmath>

#include "core/io/atomic_file.h"
#include "lab/report/report_experiments.h"
#include "lab/studies/study_stats.h"

namespace hexafly {

namespace fs = std::filesystem;

namespace {

// The text of factor `column` in run k's condition ("" when the study does not vary it).
std::string levelText(const StudyDefinition& d, std::size_t run, const std::string& column) {
    const auto l = d.levels(run / d.seeds.size());
    for (std::size_t i = 0; i < d.factors.size(); ++i)
        if (d.factors[i].column == column)
            return d.factors[i].texts[l[i]];
    return "";
}

// An experiment's runs under one model, by seed.
std::map<std::uint64_t, const StudyRow*> runsOf(const ReportStudy& s, const ReportExperiment& e,
                                                const std::string& model) {
    std::map<std::uint64_t, const StudyRow*> by;
    const StudyDefinition& d = s.definition;
    for (const StudyRow& r : s.rows) {
        if (levelText(d, r.run, "model") != model)
            continue;
        if (e.split && levelText(d, r.run, e.split->first) != e.split->second)
            continue;
        by[d.seeds[r.run % d.seeds.size()]] = &r;
    }
    return by;
}

bool passes(const StudyRow* r) {
    return r && r->status == "ok" && studyRowInBand(*r);
}

// The runs' rows, in seed order, and how many are in band.
std::pair<std::vector<StudyRow>, int> rowsInBand(const std::map<std::uint64_t, const StudyRow*>& runs) {
    std::pair<std::vector<StudyRow>, int> out{{}, 0};
    for (const auto& [seed, r] : runs) {
        out.first.push_back(*r);
        out.second += passes(r);
    }
    return out;
}

std::string medianIqr(const std::vector<double>& v, int digits) {
    const Describe d = describe(v);
    if (d.n == 0)
        return "&mdash;";
    return reportNumber(d.median, digits) + " <small>[" + reportNumber(d.q25, digits) + "&ndash;" +
           reportNumber(d.q75, digits) + "]</small>";
}

// One model's cell: in band k/n (95% CI), the segments' median speeds, the time to the band.
std::string modelCell(const std::map<std::uint64_t, const StudyRow*>& runs) {
    const auto [rows, k] = rowsInBand(runs);
    const int n = int(rows.size());
    if (n == 0)
        return "<td>&mdash;</td><td></td><td></td>";
    const auto [lo, hi] = clopperPearson95(k, n);
    std::string speeds;
    for (int seg = 1;; ++seg) {
        const auto c = reportColumn(rows, "segment" + std::to_string(seg) + ".mean_speed_bl_s");
        if (describe(c).n == 0)
            break;
        speeds += (seg > 1 ? "<br>" : "") + medianIqr(c, 2);
    }
    return "<td class=\"n\"><b>" + std::to_string(k) + "/" + std::to_string(n) + "</b><br><small>(" +
           reportNumber(100 * lo, 0) + "&ndash;" + reportNumber(100 * hi, 0) + " %)</small></td><td class=\"n\">" +
           speeds + "</td><td class=\"n\">" + medianIqr(reportColumn(rows, "segment1.time_to_band_s"), 0) + "</td>";
}

// In band k/n and the median time to the band.
std::string bandCell(const std::map<std::uint64_t, const StudyRow*>& runs) {
    const auto [rows, k] = rowsInBand(runs);
    const double t = describe(reportColumn(rows, "segment1.time_to_band_s")).median;
    return "<td>" + std::to_string(k) + "/" + std::to_string(rows.size()) +
           (std::isfinite(t) ? ", " + reportNumber(t, 0) + " s" : std::string()) + "</td>";
}

// Against another model on the same seeds: in band only here, only there, McNemar's exact p.
std::string pairedCell(const std::map<std::uint64_t, const StudyRow*>& model,
                       const std::map<std::uint64_t, const StudyRow*>& paper) {
    int fixed = 0, lost = 0, n = 0;
    for (const auto& [seed, r] : model) {
        const auto it = paper.find(seed);
        if (it == paper.end())
            continue;
        ++n;
        fixed += passes(r) && !passes(it->second);
        lost += !passes(r) && passes(it->second);
    }
    if (n == 0)
        return "<td>&mdash;</td>";
    const double p = mcnemarExactP(fixed, lost);
    return "<td class=\"n\">" + std::to_string(fixed) + ", " + std::to_string(lost) + ", p = " + reportP(p) + "</td>";
}

// The baseline against each Motor Map model: in band under each, and the seeds it fixed and lost.
void baselineTable(std::ostringstream& html, const std::map<std::string, ReportStudy>& studies,
                   const std::vector<std::string>& models) {
    std::vector<std::string> maps;
    for (const std::string& m : models)
        if (m != "gait_line")
            maps.push_back(m);
    if (maps.size() == models.size() || maps.empty())
        return;
    html << "<h3>Does the Motor Map beat a controller that needs no learning?</h3>\n<p><code>gait_line</code> "
            "walks the line through the gaits G3, G2, G1 with an integral law on the speed error (docs/MODEL.md "
            "&sect;3); it uses two printed facts, the gaits' phases and the order of their speeds. Per "
            "experiment, in band under each controller and, on the same seeds, the seeds in band under the "
            "baseline only, under the Motor Map only, McNemar's exact p; the median time to the band.</p>\n"
            "<table><tr><th>experiment</th><th><code>gait_line</code></th>";
    for (const std::string& m : maps)
        html << "<th><code>" << m << "</code></th><th>gait_line vs " << m << "</th>";
    html << "</tr>\n";
    for (const ReportExperiment& e : reportExperiments()) {
        const ReportStudy& s = studies.at(e.study);
        const auto line = runsOf(s, e, "gait_line");
        html << "<tr><td style=\"text-align:left\">" << e.title << "</td>" << bandCell(line);
        for (const std::string& m : maps) {
            const auto runs = runsOf(s, e, m);
            html << bandCell(runs) << pairedCell(line, runs);
        }
        html << "</tr>\n";
    }
    html << "</table>\n";
}

std::string csvCell(const std::string& s) {
    if (s.find_first_of(",\"") == std::string::npos)
        return s;
    std::string q = "\"";
    for (char c : s)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

}  // namespace

void writeComparison(std::ostringstream& html, const std::map<std::string, ReportStudy>& studies,
                     const PaperReportOptions& opt, const fs::path& root) {
    const std::vector<std::string> models = opt.modelNames();
    const bool withPaper = std::find(models.begin(), models.end(), "paper") != models.end();
    const auto seeds = opt.studySeeds();
    html << "<h2>The paper's experiments under each model</h2>\n<p>Every experiment is one study over seeds "
         << seeds.front() << "&ndash;" << seeds.back() << " (" << seeds.size()
         << " seeds) varying the model, so the models run on the same seeds. In band: learn, the mean |error| "
            "of the last 20 iterations &le; 0.05 BL/s; the tests (track, generalize, Fig. 5.10), every "
            "reference segment's last third within 0.05 BL/s of its target. In band k/n with its 95% "
            "Clopper-Pearson interval; segment speeds and time to the band (segment 1) as median "
            "[interquartile range] over the seeds."
         << (withPaper ? " Against <code>paper</code>: the seeds in band only under this model, only under "
                         "<code>paper</code>, McNemar's exact p."
                       : "")
         << "</p>\n<table><tr><th rowspan=\"2\">experiment</th><th rowspan=\"2\">the paper</th>";
    for (const std::string& m : models)
        html << "<th colspan=\"" << (m == "paper" || !withPaper ? 3 : 4) << "\"><code>" << m << "</code></th>";
    html << "</tr><tr>";
    for (const std::string& m : models)
        html << "<th>in band</th><th>segment speeds (BL/s)</th><th>to band (s)</th>"
             << (m != "paper" && withPaper ? "<th>vs paper</th>" : "");
    html << "</tr>\n";
    std::string csv = "study,condition,title,paper,command\n";
    for (const ReportExperiment& e : reportExperiments()) {
        const ReportStudy& s = studies.at(e.study);
        html << "<tr><td style=\"text-align:left\"><a href=\"study_" << e.study << "/study.csv\">" << e.title
             << "</a></td><td style=\"text-align:left\">" << e.paper << "</td>";
        const auto paper = runsOf(s, e, "paper");
        for (const std::string& m : models) {
            const auto runs = runsOf(s, e, m);
            html << modelCell(runs) << (m != "paper" && withPaper ? pairedCell(runs, paper) : "");
        }
        html << "</tr>\n";
        csv += e.study + "," + (e.split ? e.split->first + "=" + e.split->second : "") + "," + csvCell(e.title) + "," +
               csvCell(e.paper) + "," + csvCell(e.command) + "\n";
    }
    html << "</table>\n";
    baselineTable(html, studies, models);
    writeFileAtomically(root / "experiments.csv", csv);
}

}  // namespace hexafly
