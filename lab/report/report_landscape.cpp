// The report's speed landscape (Fig. 5.10): the mean speed over the phase grid, its shape
// beside what the paper shows, and a frozen map's Fig. 5.10 trajectory drawn over it.
#include "lab/report/report_landscape.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace hexafly {

namespace fs = std::filesystem;

LandscapeShape landscapeShape(const LandscapeResult& r, double stepDeg) {
    std::map<std::pair<long, long>, double> up;  // upright points by grid index
    for (const LandscapePoint& p : r.points)
        if (p.upright && !p.blewUp && std::isfinite(p.speedBlS))
            up[{std::lround(p.phi2 / stepDeg), std::lround(p.phi3 / stepDeg)}] = p.speedBlS;
    LandscapeShape s;
    s.points = int(r.points.size());
    s.fallen = s.points - int(up.size());
    const long n = std::lround(360.0 / stepDeg);
    auto at = [&](long a, long b) -> const double* {
        const auto it = up.find({((a % n) + n) % n, ((b % n) + n) % n});
        return it == up.end() ? nullptr : &it->second;
    };
    if (const double* g3 = at(std::lround(180.0 / stepDeg), 0))  // G3: (180, 0)
        s.g3BlS = *g3;
    double sum = 0;
    for (const auto& [k, v] : up) {
        sum += v;
        s.maxBlS = std::max(s.maxBlS, v);
    }
    if (up.size() < 2)
        return s;
    const double mean = sum / double(up.size());
    double var = 0, res2 = 0;
    int above = 0, resN = 0;
    for (const auto& [k, v] : up) {
        var += (v - mean) * (v - mean);
        above += v > s.g3BlS;
        const double* nb[4] = {at(k.first - 1, k.second), at(k.first + 1, k.second), at(k.first, k.second - 1),
                               at(k.first, k.second + 1)};
        if (nb[0] && nb[1] && nb[2] && nb[3]) {
            const double d = v - (*nb[0] + *nb[1] + *nb[2] + *nb[3]) / 4;
            res2 += d * d;
            ++resN;
        }
    }
    const double sd = std::sqrt(var / double(up.size() - 1));
    s.aboveG3Share = double(above) / double(up.size());
    s.roughness = resN > 0 && sd > 0 ? std::sqrt(res2 / resN) / sd : std::nan("");
    return s;
}

void landscapeSection(std::ostringstream& h, const LandscapeResult& r, const ExperimentSpec& spec, const fs::path& dir,
                      const ReportRun* trajectory, ReportFigures* figures) {
    const LandscapeShape s = landscapeShape(r, spec.landscapeStepDeg);
    std::vector<double> p2, p3;
    PhaseBox box;
    if (trajectory && trajectory->run.learn) {
        p2 = trajectory->run.learn->history.phi2;
        p3 = trajectory->run.learn->history.phi3;
        box = trajectory->spec.phaseBox;
    }
    if (figures)
        figures->landscape(r, spec.landscapeStepDeg,
                           "Speed (BL/s) over the phases and a frozen map's Fig. 5.10 track; grey: fell",
                           (dir / "landscape.png").string(), p2, p3, box);
    const double g3 = s.g3BlS;
    h << "<h2>The speed landscape (Fig. 5.10)</h2>\n<p>The mean speed of every phase pair on a "
      << reportNumber(spec.landscapeStepDeg, 0) << "&deg; grid (seed " << spec.seed << ", " << s.points << " points, "
      << s.fallen << " fallen), beside what the paper's figures imply.</p>\n"
      << "<table><tr><th></th><th>the paper</th><th>hexafly's robot</th></tr>\n"
      << "<tr><td>top speed (BL/s)</td><td>&ge; 0.89 (Fig. 5.10's start), about 1.0 (Fig. 5.6's start)</td><td>"
      << reportNumber(s.maxBlS) << "</td></tr>\n<tr><td>top / G3</td><td>1.16&ndash;1.3</td><td>"
      << reportNumber(g3 > 0 ? s.maxBlS / g3 : std::nan(""), 2) << "</td></tr>\n"
      << "<tr><td>points faster than G3</td><td>&mdash;</td><td>" << reportNumber(100 * s.aboveG3Share, 0)
      << " %</td></tr>\n<tr><td>roughness (RMS departure from the four neighbours' mean / SD)</td>"
         "<td>\"highly non-linear\"</td><td>"
      << reportNumber(s.roughness, 2) << "</td></tr></table>\n"
      << "<p>Roughness is 0 for a plane and about 1.1 for independent noise. docs/RESULTS.md measures "
         "how the contact parameters move the top and the roughness (<code>study landscape --vary "
         "physics.friction_slip=...</code>).</p>\n"
      << "<img src=\"landscape/landscape.png\" width=\"640\">\n";
}

}  // namespace hexafly
