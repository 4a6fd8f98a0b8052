#include "lab/studies/merge_results.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "core/io/atomic_file.h"
#include "core/params/param.h"
#include "lab/registry/registry.h"

namespace hexafly {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct ShardFolder {
    fs::path dir;
    json meta;
};

std::vector<std::string> readLines(const fs::path& file) {
    std::ifstream in(file);
    if (!in)
        throw MergeError(file.string() + ": cannot read");
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);)
        lines.push_back(l);
    if (lines.empty())
        throw MergeError(file.string() + ": empty");
    return lines;
}

std::vector<ShardFolder> readShards(const std::vector<fs::path>& inputs) {
    std::vector<ShardFolder> shards;
    for (const fs::path& d : inputs) {
        std::ifstream in(d / "shard.json");
        if (!in)
            throw MergeError(d.string() + ": no shard.json (not a --shard run, or it did not finish)");
        try {
            shards.push_back({d, json::parse(in)});
        } catch (const json::exception& e) {
            throw MergeError((d / "shard.json").string() + ": not valid JSON (" + e.what() + ")");
        }
        const json& m = shards.back().meta;
        if (!m.is_object() || m.value("format", "") != "hexafly-shard" || m.value("version", 0) != 1 ||
            !m.contains("index") || !m.contains("count"))
            throw MergeError((d / "shard.json").string() + ": not a hexafly shard file (format, version 1)");
    }
    const json& first = shards.front().meta;
    std::set<int> seen;
    for (const ShardFolder& s : shards) {
        for (const char* key : {"what", "count", "study", "settings"})
            if (s.meta.value(key, json()) != first.value(key, json()))
                throw MergeError(s.dir.string() + ": belongs to another " +
                                 (first["what"] == "study" ? "study" : "landscape") + " than " +
                                 shards.front().dir.string() + " (its '" + key + "' differs)");
        if (!seen.insert(s.meta["index"].get<int>()).second)
            throw MergeError(s.dir.string() + ": shard " + jsonText(s.meta["index"]) + " is given twice");
    }
    const int count = first["count"].get<int>();
    for (int i = 1; i <= count; ++i)
        if (!seen.count(i))
            throw MergeError("shard " + std::to_string(i) + "/" + std::to_string(count) + " is missing");
    return shards;
}

void copyRuns(const fs::path& from, const fs::path& to) {
    if (!fs::exists(from / "runs"))
        return;
    fs::create_directories(to / "runs");
    fs::copy(from / "runs", to / "runs", fs::copy_options::recursive | fs::copy_options::skip_existing);
}

// Rebuilds a row's run index from its factor texts and seed.
StudyRow parseRow(const StudyDefinition& def, const std::vector<std::string>& header,
                  const std::vector<std::string>& cells, const fs::path& file) {
    if (cells.size() != header.size())
        throw MergeError(file.string() + ": a row has " + std::to_string(cells.size()) + " cells, the header " +
                         std::to_string(header.size()));
    std::size_t cond = 0;
    for (std::size_t i = 0; i < def.factors.size(); ++i) {
        const auto& t = def.factors[i].texts;
        const auto it = std::find(t.begin(), t.end(), cells[i]);
        if (it == t.end())
            throw MergeError(file.string() + ": unknown value '" + cells[i] + "' of " + def.factors[i].column);
        cond = cond * t.size() + std::size_t(it - t.begin());
    }
    const std::size_t nf = def.factors.size();
    const auto seed = std::strtoull(cells[nf].c_str(), nullptr, 10);
    const auto s = std::find(def.seeds.begin(), def.seeds.end(), seed);
    if (s == def.seeds.end())
        throw MergeError(file.string() + ": seed " + cells[nf] + " is not in the study");
    StudyRow row;
    row.run = cond * def.seeds.size() + std::size_t(s - def.seeds.begin());
    row.status = cells[nf + 1];
    for (std::size_t c = nf + 2; c < header.size(); ++c)
        if (!cells[c].empty())
            row.cells.emplace_back(header[c], cells[c]);
    return row;
}

MergeResult mergeStudy(const std::vector<ShardFolder>& shards, const fs::path& out) {
    MergeResult m;
    m.study = true;
    m.definition = StudyDefinition::fromJson(shards.front().meta["study"]);
    std::map<std::size_t, StudyRow> rows;
    double wall = 0;
    for (const ShardFolder& s : shards) {
        const auto lines = readLines(s.dir / "study.csv");
        const auto header = splitCsvLine(lines[0]);
        for (std::size_t k = 1; k < lines.size(); ++k) {
            StudyRow r = parseRow(m.definition, header, splitCsvLine(lines[k]), s.dir / "study.csv");
            if (!rows.emplace(r.run, r).second)
                throw MergeError((s.dir / "study.csv").string() + ": run " + std::to_string(r.run) + " appears twice");
        }
        std::ifstream sum(s.dir / "summary.json");
        if (sum)
            wall += json::parse(sum, nullptr, false).value("timing", json::object()).value("wall_time_s", 0.0);
    }
    if (rows.size() != m.definition.runCount())
        throw MergeError("the shards hold " + std::to_string(rows.size()) + " of the study's " +
                         std::to_string(m.definition.runCount()) + " runs (a shard did not finish?)");
    std::vector<StudyRow> ordered;
    for (auto& [k, r] : rows)
        ordered.push_back(r);
    for (const ShardFolder& s : shards)
        copyRuns(s.dir, out);
    writeStudyFiles(m.definition, ordered, out, Shard{}, wall);
    return m;
}

MergeResult mergeLandscape(const std::vector<ShardFolder>& shards, const fs::path& out) {
    ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Landscape);
    std::map<std::string, json> settings;
    for (auto it = shards.front().meta["settings"].begin(); it != shards.front().meta["settings"].end(); ++it)
        settings[it.key()] = it.value();
    applyParams(spec, settings);
    const int n = int(std::lround(360.0 / spec.landscapeStepDeg));
    std::map<long, std::pair<std::string, LandscapePoint>> points;
    std::string header;
    for (const ShardFolder& s : shards) {
        const auto lines = readLines(s.dir / "landscape.csv");
        header = lines[0];
        for (std::size_t k = 1; k < lines.size(); ++k) {
            const auto c = splitCsvLine(lines[k]);
            if (c.size() != 4)
                throw MergeError((s.dir / "landscape.csv").string() + ": row " + std::to_string(k) +
                                 " is not phi2,phi3,speed,upright");
            LandscapePoint p{std::strtod(c[0].c_str(), nullptr), std::strtod(c[1].c_str(), nullptr),
                             c[2] == "nan" ? std::nan("") : std::strtod(c[2].c_str(), nullptr), c[3] == "1", false};
            p.blewUp = std::isnan(p.speedBlS);
            const long key =
                std::lround(p.phi2 / spec.landscapeStepDeg) * n + std::lround(p.phi3 / spec.landscapeStepDeg);
            if (!points.emplace(key, std::make_pair(lines[k], p)).second)
                throw MergeError((s.dir / "landscape.csv").string() + ": point " + c[0] + "," + c[1] +
                                 " appears twice");
        }
    }
    if (points.size() != std::size_t(n) * std::size_t(n))
        throw MergeError("the shards hold " + std::to_string(points.size()) + " of the landscape's " +
                         std::to_string(n * n) + " points (a shard did not finish?)");
    std::string csv = header + "\n";
    MergeResult m;
    m.landscape.emplace();
    m.landscape->n = n;
    for (const auto& [k, lp] : points) {
        csv += lp.first + "\n";
        m.landscape->points.push_back(lp.second);
    }
    fs::create_directories(out);
    writeFileAtomically(out / "landscape.csv", csv);
    summariseLandscape(*m.landscape, spec.landscapeStepDeg);
    OutputDir od;
    od.prepare(out);
    writeSummary(spec, m.landscape->run, od);
    m.landscapeSpec = spec;
    return m;
}

}  // namespace

MergeResult mergeShards(const std::vector<fs::path>& inputs, const fs::path& out) {
    if (inputs.empty())
        throw MergeError("no shard folders given");
    const auto shards = readShards(inputs);
    fs::create_directories(out);
    if (shards.front().meta["what"] == "study")
        return mergeStudy(shards, out);
    return mergeLandscape(shards, out);
}

}  // namespace hexafly
