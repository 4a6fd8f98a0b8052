#include "paper_report.h"

#include <QString>
#include <QVector>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "console_progress.h"
#include "fig52.h"
#include "experiments/run_experiment.h"
#include "io/atomic_file.h"
#include "learn_figures.h"
#include "paper_seeds.h"
#include "plots/figure_export.h"

namespace hexafly {

namespace {
std::string fmt(double v, int digits = 3) {
    return reportNumber(v, digits);
}

std::string img(const std::string& path) {
    return "<img src=\"" + path + "\" width=\"640\">\n";
}
}  // namespace

namespace {

// One experiment of the report in its own sub-folder, with its figures.
ExperimentRun runPart(ExperimentSpec spec, const std::filesystem::path& dir, ProgressSink& progress, int threads = 1) {
    OutputDir out;
    out.prepare(dir);
    RunOptions opt;
    opt.threads = threads;
    const ExperimentRun r = runExperiment(spec, out, progress, opt);
    if (r.learn)
        writeLearnFigures(*r.learn, spec, dir.string());
    return r;
}

ExperimentSpec specFor(ExperimentKind k, std::uint64_t seed) {
    ExperimentSpec s = ExperimentSpec::forKind(k);
    s.seed = seed;
    return s;
}

void gaitsSection(std::ostringstream& html, const GaitsResult& g) {
    const double paper[3] = {0.60, 0.73, 0.77};
    html << "<h2>Gait speeds (Table 5.1)</h2><table><tr><th>gait</th><th>paper (BL/s)</th><th>hexafly (BL/s)</th>"
            "<th>stance agreement</th><th>upright</th></tr>\n";
    for (int k = 0; k < 3; ++k)
        html << "<tr><td>" << gaitName(static_cast<Gait>(k)) << "</td><td>" << fmt(paper[k], 2) << "</td><td>"
             << fmt(g.gaits[k].speedBlS) << "</td><td>" << fmt(g.gaits[k].stanceAgreement) << "</td><td>"
             << (g.gaits[k].upright ? "yes" : "no") << "</td></tr>\n";
    html << "</table><p><a href=\"gaits/summary.json\">gaits/summary.json</a></p>\n";
}

void fig52Section(std::ostringstream& html, const Fig52Numbers& n) {
    html << "<h2>Leg kinematics while walking (Fig. 5.2)</h2><p>Measured on the robot in G1 (last two cycles): "
            "front leg (L1) coxa "
         << fmt(n.coxaMinDeg, 1) << "&ndash;" << fmt(n.coxaMaxDeg, 1) << "&deg;, femur " << fmt(n.femurMinDeg, 1)
         << "&ndash;" << fmt(n.femurMaxDeg, 1) << "&deg;, tibia " << fmt(n.tibiaMinDeg, 1) << "&ndash;"
         << fmt(n.tibiaMaxDeg, 1) << "&deg; (controller convention); hind leg (L3) AEP " << fmt(n.hindAepMm, 2)
         << " mm, PEP " << fmt(n.hindPepMm, 2) << " mm along the body (" << n.hindSteps << " steps).</p>\n"
         << img("gaits/fig_5_2_front_joints.png") << img("gaits/fig_5_2_hind_loop.png");
}

void learnSection(std::ostringstream& html, const LearnResult& l) {
    html << "<h2>Learning 0.57 BL/s from G1 (Figs. "
            "5.4&ndash;5.7)</h2><table><tr><th></th><th>paper</th><th>hexafly</th></tr>"
         << "<tr><td>iterations in 1500 s</td><td>200&ndash;300</td><td>" << l.iterations << "</td></tr>"
         << "<tr><td>final speed (BL/s)</td><td>&asymp; 0.57</td><td>" << fmt(l.finalSpeedBlS) << "</td></tr>"
         << "<tr><td>mean |error| last 20 iterations (BL/s)</td><td>&mdash;</td><td>" << fmt(l.meanAbsErrorLast20)
         << "</td></tr><tr><td>avoidance events</td><td>&mdash;</td><td>" << l.avoidanceEvents << "</td></tr>"
         << "<tr><td>falls (robot put back on its feet)</td><td>&mdash;</td><td>" << l.falls << "</td></tr></table>\n"
         << img("learn/learn_speed.png") << img("learn/learn_weights_in.png") << img("learn/learn_weights_out_phi2.png")
         << img("learn/learn_phases.png") << img("learn/learn_stepping.png");
}

void trackSection(std::ostringstream& html, const LearnResult& t, const std::string& title, const std::string& dir) {
    html << "<h2>" << title
         << "</h2><table><tr><th>target</th>"
            "<th>mean speed, last third</th><th>time to &plusmn;0.05 band (s)</th></tr>\n";
    for (const auto& s : t.segments)
        html << "<tr><td>" << fmt(s.targetBlS, 2) << "</td><td>" << fmt(s.meanSpeedLastThirdBlS) << "</td><td>"
             << (s.timeToBandS ? fmt(*s.timeToBandS, 1) : std::string("never")) << "</td></tr>\n";
    html << "</table>\n" << img(dir + "/track_speed.png") << img(dir + "/track_phases.png");
}

}  // namespace

int runPaperReport(OutputDir& out, std::uint64_t seed, bool show, int threads,
                   const std::vector<std::uint64_t>& seeds) {
    const std::filesystem::path root = out.path();
    ConsoleProgress progress(show);
    std::ostringstream html;
    html << "<!doctype html><html><head><meta charset=\"utf-8\"><title>hexafly: the paper's experiments</title>"
            "<style>body{font-family:sans-serif;max-width:1000px;margin:2em auto}table{border-collapse:collapse}"
            "td,th{border:1px solid #aaa;padding:4px 10px;text-align:right}th{background:#eee}</style></head><body>\n"
            "<h1>hexafly: the experiments of Arena, Arena &amp; Patan&egrave;, speed control on a CNN-CPG hexapod, "
            "run with the hexafly model</h1>\n"
            "<p>Seed "
         << seed
         << ". Every number below was measured by running the ODE simulation. This report runs the "
            "<code>hexafly</code> model (the program's defaults, with the departures from the paper that "
            "docs/MODEL.md names), not the Motor Map as the paper prints it; the paper's model is "
            "<code>--model paper</code> (<code>hexafly --headless models</code> lists both), and docs/RESULTS.md "
            "has every experiment under both.</p>\n";
    gaitsSection(html, *runPart(specFor(ExperimentKind::Gaits, seed), root / "gaits", progress).gaits);
    fig52Section(html, writeFig52(root / "gaits" / "gaits.csv", root / "gaits"));
    const ExperimentRun l = runPart(specFor(ExperimentKind::Learn, seed), root / "learn", progress);
    learnSection(html, *l.learn);

    ExperimentSpec tc = specFor(ExperimentKind::Track, seed);
    tc.mapFile = l.learn->mapFile;
    const ExperimentRun t = runPart(tc, root / "track", progress);
    trackSection(html, *t.learn, "Tracking 0.71 &rarr; 0.57 &rarr; 0.71 BL/s with the frozen map (Fig. 5.8)", "track");

    ExperimentSpec fc = tc;  // Fig. 5.10's test trajectory: from the fastest to the slowest speed
    fc.profile = {{}, {0.89, 0.46}};
    const ExperimentRun f = runPart(fc, root / "track_5_10", progress);
    trackSection(html, *f.learn, "Tracking 0.89 &rarr; 0.46 BL/s with the frozen map (Fig. 5.10's test)", "track_5_10");

    ExperimentSpec zc = specFor(ExperimentKind::Generalize, seed);
    zc.mapFile = l.learn->mapFile;
    const ExperimentRun z = runPart(zc, root / "generalize", progress);
    html << "<h2>Generalisation: the learned map started from G2 (Fig. 5.9)</h2><p>final speed "
         << fmt(z.learn->finalSpeedBlS) << " BL/s (target 0.57), mean |error| over the last 20 iterations "
         << fmt(z.learn->meanAbsErrorLast20) << " BL/s.</p>\n"
         << img("generalize/generalize_speed.png");

    const ExperimentSpec sc = specFor(ExperimentKind::Landscape, seed);
    const ExperimentRun s = runPart(sc, root / "landscape", progress, threads);
    writeLandscapeFigure(
        *s.landscape, sc.landscapeStepDeg, "Speed (BL/s) and the 0.89 -> 0.46 track (Fig. 5.10); grey: fell",
        (root / "landscape" / "landscape.png").string(), f.learn->history.phi2, f.learn->history.phi3, fc.phaseBox);
    html << "<h2>Search space (Fig. 5.10)</h2><p>paper: 0.46&ndash;0.89 BL/s along its test trajectory; hexafly: "
         << fmt(s.record.value("min_speed_bl_s")) << "&ndash;" << fmt(s.record.value("max_speed_bl_s"))
         << " BL/s over the 15&deg; grid (" << s.landscape->points.size() << " points, " << fmt(s.record.wallTimeS, 1)
         << " s on " << threads << " threads).</p>\n"
         << img("landscape/landscape.png");
    const int studyBlowUps =
        paperSeedStudies(html, root, seeds.empty() ? defaultReportSeeds() : seeds, threads, progress);
    html << "</body></html>\n";
    const auto index = out.file("index.html");
    writeFileAtomically(index, html.str());
    std::cout << "hexafly: paper report: " << index.string() << "\n";
    return (l.record.blewUp || t.record.blewUp || f.record.blewUp || z.record.blewUp || studyBlowUps) ? 3 : 0;
}

}  // namespace hexafly
