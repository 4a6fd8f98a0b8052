#include "paper_seeds.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "experiments/study.h"
#include "experiments/study_stats.h"
#include "study_figures.h"

namespace hexafly {

namespace {
// A metric of every run (NaN where unmeasured).
std::vector<double> column(const std::vector<StudyRow>& rows, const std::string& name) {
    std::vector<double> c;
    for (const StudyRow& r : rows) {
        double v = std::nan("");
        for (const auto& [n, text] : r.cells)
            if (n == name && !text.empty())
                v = std::stod(text);
        c.push_back(v);
    }
    return c;
}

double median(const std::vector<double>& v) {
    return describe(v).median;  // over the finite values; NaN when there are none
}

struct Part {
    std::vector<StudyRow> rows;
    int blewUp = 0;
};

Part runPart(StudyDefinition def, const std::filesystem::path& dir, int threads, ProgressSink& progress) {
    const StudyResult r = runStudy(def, dir, threads, Shard{}, progress);
    writeStudyFigures(def, dir);
    Part p{r.rows, 0};
    for (const StudyRow& row : r.rows)
        p.blewUp += row.status == "blew_up";
    return p;
}

// Runs of a part whose every segment's last third is within 0.05 BL/s of its target.
int segmentsInBand(const std::vector<StudyRow>& rows, const std::vector<double>& targets) {
    std::vector<bool> ok(rows.size(), true);
    for (std::size_t s = 0; s < targets.size(); ++s) {
        const std::vector<double> v = column(rows, "segment" + std::to_string(s + 1) + ".mean_speed_bl_s");
        for (std::size_t k = 0; k < rows.size(); ++k)
            ok[k] = ok[k] && std::isfinite(v[k]) && std::fabs(v[k] - targets[s]) <= 0.05;
    }
    return int(std::count(ok.begin(), ok.end(), true));
}
}  // namespace

std::string reportNumber(double v, int digits) {
    if (!std::isfinite(v))
        return "&mdash;";
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

std::vector<std::uint64_t> defaultReportSeeds() {
    return {1, 2, 3, 4, 5};
}

int paperSeedStudies(std::ostringstream& html, const std::filesystem::path& root,
                     const std::vector<std::uint64_t>& seeds, int threads, ProgressSink& progress) {
    const std::size_t n = seeds.size();
    StudyDefinition learn;
    learn.kind = ExperimentKind::Learn;
    learn.seeds = seeds;
    const Part l = runPart(learn, root / "study_learn", threads, progress);
    const std::vector<double> err = column(l.rows, "mean_abs_error_last_20");
    const int inBand =
        int(std::count_if(err.begin(), err.end(), [](double e) { return std::isfinite(e) && e <= kInBandBlS; }));
    html << "<h2>Over " << n << " seeds</h2><p>The paper shows one run of each experiment; here each runs for seeds "
         << seeds.front() << "&ndash;" << seeds.back() << " (<code>--seeds</code> to change them; every run's folder "
         << "under <code>study_*/runs/</code>).</p>\n<table><tr><th>experiment</th><th>in band</th><th>median</th></tr>"
         << "<tr><td>learn 0.57 BL/s from G1: mean |error| of the last 20 iterations &le; 0.05</td><td>" << inBand
         << "/" << n << "</td><td>" << reportNumber(median(err)) << " BL/s</td></tr>\n";

    StudyDefinition gen;
    gen.kind = ExperimentKind::Generalize;
    gen.seeds = seeds;
    StudyFactor start{"controller.gait", "controller.gait", {"G2", "G3"}, {"G2", "G3"}};
    gen.factors.push_back(start);
    const Part g = runPart(gen, root / "study_generalize", threads, progress);
    const std::vector<double> ttb = column(g.rows, "segment1.time_to_band_s");
    for (int c = 0; c < 2; ++c) {
        int reached = 0;
        std::vector<double> t;
        for (std::size_t k = 0; k < n; ++k) {
            const double v = ttb[c * n + k];
            reached += std::isfinite(v) && v <= 150.0;
            t.push_back(v);
        }
        html << "<tr><td>generalize from " << start.texts[c]
             << " (frozen map learned from G1 until it holds the check profile): 0.57 &plusmn; 0.05 BL/s within 150 "
                "s</td><td>"
             << reached << "/" << n << "</td><td>" << reportNumber(median(t), 1) << " s to the band</td></tr>\n";
    }

    StudyDefinition track;
    track.kind = ExperimentKind::Track;
    track.seeds = seeds;
    const Part t = runPart(track, root / "study_track", threads, progress);
    html << "<tr><td>track 0.71 &rarr; 0.57 &rarr; 0.71: every segment's last third within 0.05 BL/s</td><td>"
         << segmentsInBand(t.rows, {0.71, 0.57, 0.71}) << "/" << n << "</td><td>"
         << reportNumber(median(column(t.rows, "segment2.time_to_band_s")), 1)
         << " s to the 0.57 band</td></tr></table>\n"
         << "<p>Learning curves of the " << n << " seeds (median and interquartile band; the paper's Fig. 5.4 is one "
         << "curve):</p>\n<img src=\"study_learn/figures/curve_base.png\" width=\"640\">\n";
    return l.blewUp + g.blewUp + t.blewUp;
}

}  // namespace hexafly
