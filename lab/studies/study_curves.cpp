#include "lab/studies/study_curves.h"

#include <cmath>
#include <cstdlib>
#include <map>

#include "core/io/csv.h"
#include "lab/studies/study_stats.h"

namespace hexafly {

namespace fs = std::filesystem;

namespace {
double number(const std::string& s) {
    return s.empty() ? std::nan("") : std::strtod(s.c_str(), nullptr);
}
}  // namespace

LearningCurves learningCurves(const StudyDefinition& def, std::size_t c, const fs::path& dir, double binS) {
    LearningCurves out;
    out.condition = def.runFolder(c * def.seeds.size()).parent_path().filename().string();
    std::map<long, std::vector<double>> bins;
    for (std::size_t s = 0; s < def.seeds.size(); ++s) {
        const fs::path csv =
            dir / def.runFolder(c * def.seeds.size() + s) / (std::string(experimentName(def.kind)) + ".csv");
        if (!fs::exists(csv))
            continue;
        const CsvTable table = readCsvTable(csv);
        const int ct = table.column("t"), cv = table.column("speed_bl_s"), cr = table.column("v_ref");
        if (ct < 0 || cv < 0)
            continue;
        SeedCurve curve;
        curve.seed = def.seeds[s];
        std::map<long, std::pair<double, int>> mine;
        for (const auto& row : table.rows) {
            curve.t.push_back(number(row[ct]));
            curve.speed.push_back(number(row[cv]));
            curve.reference.push_back(cr >= 0 ? number(row[cr]) : std::nan(""));
            auto& m = mine[long(curve.t.back() / binS)];
            m.first += curve.speed.back();
            ++m.second;
        }
        for (const auto& [b, m] : mine)
            bins[b].push_back(m.first / m.second);
        out.seeds.push_back(std::move(curve));
    }
    for (const auto& [b, v] : bins) {
        const Describe d = describe(v);
        out.t.push_back((double(b) + 0.5) * binS);
        out.median.push_back(d.median);
        out.q25.push_back(d.q25);
        out.q75.push_back(d.q75);
    }
    return out;
}

}  // namespace hexafly
