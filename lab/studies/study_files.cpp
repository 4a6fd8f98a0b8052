// A study's files: study.csv, summary.json (statistics per condition, comparisons) and, for
// a shard, shard.json. Computed from the rows' exact texts, so a merge of shards writes the
// same bytes and the same statistics as one process.
#include <cmath>
#include <cstdlib>

#include "core/io/atomic_file.h"
#include "core/params/param.h"
#include "lab/registry/models.h"
#include "lab/studies/landscape_seeds.h"
#include "lab/studies/study.h"
#include "lab/studies/study_stats.h"

namespace hexafly {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

double studyCellValue(const StudyRow& r, const std::string& name) {
    for (const auto& [n, text] : r.cells)
        if (n == name)
            return text.empty() ? std::nan("") : std::strtod(text.c_str(), nullptr);
    return std::nan("");
}

bool studyRowInBand(const StudyRow& r) {
    const double v = studyCellValue(r, "in_band");
    return std::isfinite(v) ? v > 0.5 : studyCellValue(r, "mean_abs_error_last_20") <= kInBandBlS;
}

namespace {

void writeCsv(const StudyDefinition& def, const std::vector<StudyRow>& rows, const std::vector<std::string>& cols,
              const fs::path& file) {
    std::string s;
    for (const StudyFactor& f : def.factors)
        s += f.column + ",";
    s += "seed,status";
    for (const std::string& c : cols)
        s += "," + c;
    s += "\n";
    for (const StudyRow& r : rows) {
        const auto l = def.levels(r.run / def.seeds.size());
        for (std::size_t i = 0; i < def.factors.size(); ++i) {
            const std::string& t = def.factors[i].texts[l[i]];
            s += (t.find(',') != std::string::npos ? "\"" + t + "\"" : t) + ",";
        }
        s += std::to_string(def.seeds[r.run % def.seeds.size()]) + "," + r.status;
        for (const std::string& c : cols) {
            std::string cell;
            for (const auto& [n, text] : r.cells)
                if (n == c)
                    cell = text;
            s += "," + cell;
        }
        s += "\n";
    }
    writeFileAtomically(file, s);
}

// G2 - G1 and G3 - G2, paired by seed: is each gap beyond twice its standard error?
ojson gaitGaps(const std::vector<const StudyRow*>& rows) {
    ojson g = ojson::object();
    for (auto [hi, lo] : {std::pair<const char*, const char*>{"G2", "G1"}, {"G3", "G2"}}) {
        std::vector<double> d;
        for (const StudyRow* r : rows)
            d.push_back(studyCellValue(*r, std::string(hi) + ".speed_bl_s") -
                        studyCellValue(*r, std::string(lo) + ".speed_bl_s"));
        const Describe s = describe(d);
        ojson j = toJson(s);
        j["beyond_2se"] = s.n > 1 && std::fabs(s.mean) > 2 * s.se;
        g[std::string(hi) + "-" + lo] = j;
    }
    return g;
}

ojson conditionJson(const StudyDefinition& def, std::size_t c, const std::vector<const StudyRow*>& rows,
                    const std::vector<std::string>& cols) {
    ojson j;
    const auto l = def.levels(c);
    j["params"] = ojson::object();
    for (std::size_t i = 0; i < def.factors.size(); ++i)
        j["params"][def.factors[i].column] = def.factors[i].texts[l[i]];
    j["n"] = rows.size();
    int ok = 0, blew = 0, failed = 0;
    for (const StudyRow* r : rows) {
        ok += r->status == "ok";
        blew += r->status == "blew_up";
        failed += r->status == "failed";
    }
    j["status"] = {{"ok", ok}, {"blew_up", blew}, {"failed", failed}};
    j["metrics"] = ojson::object();
    for (const std::string& m : cols) {
        std::vector<double> v;
        for (const StudyRow* r : rows)
            v.push_back(studyCellValue(*r, m));
        j["metrics"][m] = toJson(describe(v));
    }
    if (isLearningKind(def.kind)) {
        int in = 0;
        for (const StudyRow* r : rows)
            in += studyRowInBand(*r) ? 1 : 0;
        j["in_band"] = in;
        j["in_band_fraction"] = rows.empty() ? ojson(nullptr) : ojson(double(in) / double(rows.size()));
    }
    if (def.kind == ExperimentKind::Gaits)
        j["gaps"] = gaitGaps(rows);
    return j;
}

// A landscape condition: every point over the seeds (landscape_<condition>.csv) and its summary.
ojson landscapeOverSeeds(const StudyDefinition& def, std::size_t c, const fs::path& dir) {
    try {
        const LandscapeSeedTable t = combineLandscapeSeeds(def, c, dir);
        const std::string label = def.runFolder(c * def.seeds.size()).parent_path().filename().string();
        writeLandscapeSeedCsv(t, dir / ("landscape_" + label + ".csv"));
        ojson j = landscapeSeedSummary(t);
        j["csv"] = "landscape_" + label + ".csv";
        return j;
    } catch (const std::exception& e) {
        return {{"error", e.what()}};
    }
}

// Each condition's in-band count against the first condition's (Fisher's exact test).
ojson comparisons(const ojson& conds) {
    ojson out = ojson::array();
    if (conds.size() < 2 || !conds[0].contains("in_band"))
        return out;
    const int a = conds[0]["in_band"], na = conds[0]["n"];
    for (std::size_t c = 1; c < conds.size(); ++c) {
        const int b = conds[c]["in_band"], nb = conds[c]["n"];
        out.push_back({{"condition", conds[c]["params"]},
                       {"against", conds[0]["params"]},
                       {"in_band", {b, nb}},
                       {"reference_in_band", {a, na}},
                       {"fisher_exact_p", fisherExactTwoSided(a, na - a, b, nb - b)}});
    }
    return out;
}

}  // namespace

void writeStudyFiles(const StudyDefinition& def, const std::vector<StudyRow>& rows, const fs::path& dir,
                     const Shard& shard, double wallTimeS) {
    const std::vector<std::string> cols = metricColumns(rows);
    writeCsv(def, rows, cols, dir / "study.csv");
    ojson j;
    j["study"] = def.toJson();
    j["runs"] = def.runCount();
    j["runs_here"] = rows.size();
    j["shard"] = shard.whole() ? ojson(nullptr) : ojson{{"index", shard.index}, {"count", shard.count}};
    j["in_band_rule"] =
        "each run's in_band: learn, mean_abs_error_last_20 <= 0.05 BL/s; track and generalize, every segment's "
        "last third within 0.05 BL/s of its target";
    auto& conds = j["conditions"] = ojson::array();
    for (std::size_t c = 0; c < def.conditionCount(); ++c) {
        std::vector<const StudyRow*> in;
        for (const StudyRow& r : rows)
            if (r.run / def.seeds.size() == c)
                in.push_back(&r);
        if (in.empty())
            continue;
        ojson cj = conditionJson(def, c, in, cols);
        if (def.kind == ExperimentKind::Landscape && shard.whole())
            cj["landscape"] = landscapeOverSeeds(def, c, dir);
        conds.push_back(cj);
    }
    j["comparisons"] = comparisons(conds);
    if (shard.whole() && def.factors.size() == 1 && def.factors[0].isLadder() && isLearningKind(def.kind))
        writeLadderTable(def, rows, dir / "ladder.csv");
    j["timing"] = {{"wall_time_s", wallTimeS}};
    writeFileAtomically(dir / "summary.json", jsonText(j, 2) + "\n");
    if (!shard.whole()) {
        ojson s{{"format", "hexafly-shard"}, {"version", 1},         {"what", "study"},
                {"index", shard.index},      {"count", shard.count}, {"study", def.toJson()}};
        writeFileAtomically(dir / "shard.json", jsonText(s, 2) + "\n");
    }
}

namespace {
// A rung of the built-in ladder: its change's role and what it answers (CSV cells); else empty.
std::string ladderRole(const StudyFactor& ladder, std::size_t c) {
    if (c == 0)
        return ",";
    const auto now = ladder.valuesAt(c), below = ladder.valuesAt(c - 1);
    for (const auto& [param, v] : now) {
        const auto it = below.find(param);
        if (it != below.end() && it->second == v)
            continue;
        if (const ModelValue* m = findLadderChange(param, v))
            return m->role + ",\"" + m->answers + "\"";
    }
    return ",";
}
}  // namespace

void writeLadderTable(const StudyDefinition& def, const std::vector<StudyRow>& rows, const fs::path& file) {
    const std::size_t seeds = def.seeds.size(), rungs = def.conditionCount();
    std::vector<std::vector<const StudyRow*>> byRung(rungs, std::vector<const StudyRow*>(seeds, nullptr));
    for (const StudyRow& r : rows)
        byRung[r.run / seeds][r.run % seeds] = &r;
    auto pass = [](const StudyRow* r) { return r && r->status == "ok" && studyRowInBand(*r); };
    std::string s =
        "rung,change,n,in_band,in_band_ci_low,in_band_ci_high,fixed_vs_below,lost_vs_below,mcnemar_p_vs_below,"
        "falls_median,kind,answers\n";
    for (std::size_t c = 0; c < rungs; ++c) {
        int n = 0, in = 0, fixed = 0, lost = 0;
        std::vector<double> falls;
        for (std::size_t k = 0; k < seeds; ++k) {
            if (!byRung[c][k])
                continue;
            ++n;
            in += pass(byRung[c][k]);
            falls.push_back(studyCellValue(*byRung[c][k], "falls"));
            if (c > 0 && byRung[c - 1][k]) {
                fixed += pass(byRung[c][k]) && !pass(byRung[c - 1][k]);
                lost += !pass(byRung[c][k]) && pass(byRung[c - 1][k]);
            }
        }
        const auto [lo, hi] = clopperPearson95(in, n);
        const std::string& text = def.factors[0].texts[c];
        s += std::to_string(c) + "," + (text.find(',') != std::string::npos ? "\"" + text + "\"" : text) + "," +
             std::to_string(n) + "," + std::to_string(in) + "," + formatExact(lo) + "," + formatExact(hi) + ",";
        s += c == 0
                 ? ",,"
                 : std::to_string(fixed) + "," + std::to_string(lost) + "," + formatExact(mcnemarExactP(fixed, lost));
        s += "," + formatExact(describe(falls).median) + "," + ladderRole(def.factors[0], c) + "\n";
    }
    writeFileAtomically(file, s);
}

}  // namespace hexafly
