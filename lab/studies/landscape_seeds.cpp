#include "lab/studies/landscape_seeds.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/cnn/rotation.h"
#include "core/cpg/gait.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"
#include "core/params/param.h"
#include "core/params/signals.h"
#include "lab/studies/study_stats.h"

namespace hexafly {

namespace fs = std::filesystem;

namespace {

bool nearAGait(const LandscapeSeedPoint& p) {
    for (Gait g : {Gait::G1, Gait::G2, Gait::G3}) {
        const PhasePair q = gaitPhases(g);
        if (std::fabs(wrapDeg180(p.phi2 - q.phi2)) <= kNearGaitDeg + 1e-9 &&
            std::fabs(wrapDeg180(p.phi3 - q.phi3)) <= kNearGaitDeg + 1e-9)
            return true;
    }
    return false;
}

}  // namespace

LandscapeSeedTable combineLandscapeSeeds(const StudyDefinition& def, std::size_t c, const fs::path& dir) {
    LandscapeSeedTable t;
    std::vector<std::vector<double>> speeds;
    for (std::size_t s = 0; s < def.seeds.size(); ++s) {
        const fs::path file = dir / def.runFolder(c * def.seeds.size() + s) / "landscape.csv";
        const CsvTable csv = readCsvTable(file);
        const int c2 = csv.column("phi2"), c3 = csv.column("phi3"), cv = csv.column("speed_bl_s"),
                  cu = csv.column("upright");
        if (c2 < 0 || c3 < 0 || cv < 0 || cu < 0 || csv.rows.empty())
            throw std::runtime_error(file.string() + ": missing or not a landscape table");
        if (t.points.empty()) {
            t.points.resize(csv.rows.size());
            speeds.resize(csv.rows.size());
        } else if (csv.rows.size() != t.points.size()) {
            throw std::runtime_error(file.string() + ": " + std::to_string(csv.rows.size()) +
                                     " points, the first seed has " + std::to_string(t.points.size()));
        }
        for (std::size_t i = 0; i < csv.rows.size(); ++i) {
            const auto& row = csv.rows[i];
            LandscapeSeedPoint& p = t.points[i];
            const double phi2 = std::strtod(row[c2].c_str(), nullptr), phi3 = std::strtod(row[c3].c_str(), nullptr);
            if (s > 0 && (phi2 != p.phi2 || phi3 != p.phi3))
                throw std::runtime_error(file.string() + ": row " + std::to_string(i + 2) + " is not the grid's point");
            p.phi2 = phi2;
            p.phi3 = phi3;
            ++p.seeds;
            const double v = row[cv].empty() ? std::nan("") : std::strtod(row[cv].c_str(), nullptr);
            if (row[cu] == "1" && std::isfinite(v)) {
                ++p.uprightSeeds;
                speeds[i].push_back(v);
            }
        }
    }
    for (std::size_t i = 0; i < t.points.size(); ++i) {
        const Describe d = describe(speeds[i]);
        t.points[i].meanSpeedBlS = d.n > 0 ? d.mean : std::nan("");
        t.points[i].sdSpeedBlS = d.n > 1 ? d.sd : std::nan("");
    }
    t.n = int(std::lround(std::sqrt(double(t.points.size()))));
    t.stepDeg = t.n > 0 ? 360.0 / t.n : 0;
    return t;
}

void writeLandscapeSeedCsv(const LandscapeSeedTable& t, const fs::path& file) {
    AtomicFileWriter csv(file);
    csv.stream() << CsvColumns()
                        .add("phi2")
                        .add("phi3")
                        .add("seeds")
                        .add("upright_seeds")
                        .add("speed_mean_bl_s")
                        .add("speed_sd_bl_s")
                        .header();
    auto num = [](double v) { return std::isfinite(v) ? formatExact(v) : std::string(); };
    for (const LandscapeSeedPoint& p : t.points)
        csv.stream() << formatExact(p.phi2) << ',' << formatExact(p.phi3) << ',' << p.seeds << ',' << p.uprightSeeds
                     << ',' << num(p.meanSpeedBlS) << ',' << num(p.sdSpeedBlS) << '\n';
    csv.commit();
}

nlohmann::ordered_json landscapeSeedSummary(const LandscapeSeedTable& t) {
    int fallen = 0;
    nlohmann::ordered_json near = nlohmann::ordered_json::array();
    std::vector<double> means, sds;
    for (const LandscapeSeedPoint& p : t.points) {
        if (p.uprightSeeds < p.seeds) {
            ++fallen;
            if (nearAGait(p))
                near.push_back({p.phi2, p.phi3});
            continue;
        }
        means.push_back(p.meanSpeedBlS);
        if (std::isfinite(p.sdSpeedBlS))
            sds.push_back(p.sdSpeedBlS);
    }
    const Describe m = describe(means), s = describe(sds);
    auto opt = [](bool ok, double v) { return ok ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); };
    const auto [lo, hi] = means.empty() ? std::pair{0.0, 0.0}
                                        : std::pair{*std::min_element(means.begin(), means.end()),
                                                    *std::max_element(means.begin(), means.end())};
    return {{"points", t.points.size()},
            {"step_deg", t.stepDeg},
            {"points_fallen", fallen},
            {"fallen_fraction", t.points.empty() ? 0.0 : double(fallen) / double(t.points.size())},
            {"near_gait_deg", kNearGaitDeg},
            {"fallen_near_gaits", near},
            {"upright_speed_min_bl_s", opt(!means.empty(), lo)},
            {"upright_speed_max_bl_s", opt(!means.empty(), hi)},
            {"upright_speed_mean_bl_s", opt(m.n > 0, m.mean)},
            {"point_sd_median_bl_s", opt(s.n > 0, s.median)},
            {"point_sd_max_bl_s", opt(s.n > 0, sds.empty() ? 0.0 : *std::max_element(sds.begin(), sds.end()))}};
}

}  // namespace hexafly
