#include "lab/studies/study.h"

#include <algorithm>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>

#include "core/io/atomic_file.h"
#include "core/io/state_archive.h"
#include "core/learning/motor_map.h"
#include "core/params/param.h"
#include "lab/registry/models.h"
#include "lab/registry/registry.h"
#include "lab/registry/scenario.h"
#include "lab/parallel_for.h"

namespace hexafly {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
/// A condition's folder name longer than this is shortened (its values, e.g. long file paths).
constexpr std::size_t kMaxLabelBytes = 200;
}  // namespace

std::map<std::string, json> StudyFactor::valuesAt(std::size_t l) const {
    if (!isLadder())
        return {{param, values.at(l)}};
    std::map<std::string, json> m;
    for (auto it = values.at(l).begin(); it != values.at(l).end(); ++it)
        m[it.key()] = it.value();
    return m;
}

namespace {
std::uint64_t parseSeed(const std::string& what, const std::string& text) {
    constexpr std::uint64_t hi = 999999999999ull;
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 18 ||
        std::strtoull(text.c_str(), nullptr, 10) > hi)
        throw std::invalid_argument(what + " needs an integer in [0, " + std::to_string(hi) + "], got '" + text + "'");
    return std::strtoull(text.c_str(), nullptr, 10);
}
}  // namespace

std::vector<std::uint64_t> parseSeedList(const std::string& text, const std::string& what) {
    constexpr std::uint64_t kMaxSeeds = 100000;
    std::vector<std::uint64_t> seeds;
    std::size_t start = 0;
    while (true) {
        const auto comma = text.find(',', start);
        const std::string part = text.substr(start, comma - start);
        const auto dash = part.find('-');
        if (dash == std::string::npos) {
            seeds.push_back(parseSeed(what, part));
        } else {
            const auto a = parseSeed(what, part.substr(0, dash)), b = parseSeed(what, part.substr(dash + 1));
            if (b < a || b - a >= kMaxSeeds)
                throw std::invalid_argument(what + ": range '" + part + "' must go up, at most 100000 seeds");
            if (seeds.size() + (b - a) >= kMaxSeeds)
                throw std::invalid_argument(what + ": at most 100000 seeds in all");
            for (auto s = a; s <= b; ++s)
                seeds.push_back(s);
        }
        if (seeds.size() > kMaxSeeds)
            throw std::invalid_argument(what + ": at most 100000 seeds in all");
        if (comma == std::string::npos)
            break;
        start = comma + 1;
    }
    std::set<std::uint64_t> seen;
    for (const std::uint64_t s : seeds)
        if (!seen.insert(s).second)
            throw std::invalid_argument(what + ": seed " + std::to_string(s) + " is given twice");
    return seeds;
}

StudyFactor parseStudyFactor(const std::string& column, const std::string& param, const std::string& valuesText) {
    const ExperimentParam* p = findExperimentParam(param);
    if (!p)
        throw ParamError(param, "unknown parameter '" + param + "' (hexafly --help lists them)");
    StudyFactor f{column, p->info.name, {}, {}};
    const bool commaChoice = std::any_of(p->info.choices.begin(), p->info.choices.end(),
                                         [](const std::string& c) { return c.find(',') != std::string::npos; });
    const bool list = p->info.type == ParamType::Reals || p->info.type == ParamType::Json || commaChoice;
    const char sep = list && column != "target" ? ';' : ',';  // (target: one speed per value)
    std::size_t start = 0;
    while (true) {
        const auto cut = valuesText.find(sep, start);
        const std::string one = valuesText.substr(start, cut - start);
        f.values.push_back(parseParamText(p->info, one));
        f.texts.push_back(one);
        if (cut == std::string::npos)
            break;
        start = cut + 1;
    }
    return f;
}

StudyFactor ladderFactor(const std::vector<LadderChange>& changes) {
    StudyFactor f{"rung", "", {json::object()}, {"0 base"}};
    json set = json::object();
    for (std::size_t k = 0; k < changes.size(); ++k) {
        set[changes[k].param] = changes[k].value;  // (a later change of the same parameter replaces it)
        f.values.push_back(set);
        f.texts.push_back(std::to_string(k + 1) + " " + changes[k].text);
    }
    return f;
}

std::vector<LadderChange> paperToHexaflyChanges() {
    std::vector<LadderChange> all;
    for (const ModelValue& v : paperToHexaflyLadder())
        all.push_back({v.param, v.value, v.param + "=" + formatParamValue(v.value), v.kinds});
    return all;
}

std::size_t StudyDefinition::conditionCount() const {
    std::size_t n = 1;
    for (const StudyFactor& f : factors)
        n *= f.values.size();
    return n;
}

std::vector<std::size_t> StudyDefinition::levels(std::size_t c) const {
    std::vector<std::size_t> l(factors.size());
    for (std::size_t i = factors.size(); i-- > 0;) {
        l[i] = c % factors[i].values.size();
        c /= factors[i].values.size();
    }
    return l;
}

ExperimentSpec StudyDefinition::runSpec(std::size_t k) const {
    const auto l = levels(k / seeds.size());
    std::map<std::string, json> top;
    for (std::size_t i = 0; i < factors.size(); ++i)
        for (const auto& [name, v] : factors[i].valuesAt(l[i]))
            top[name] = v;
    top["seed"] = seeds[k % seeds.size()];
    ExperimentSpec s = ExperimentSpec::forKind(kind);
    applyParams(s, overlayParams(base, top));
    if (!mapsFrom.empty())
        s.mapFile = mapLearnedFor(*this, k);
    return s;
}

fs::path StudyDefinition::runFolder(std::size_t k) const {
    std::string label;
    const auto l = levels(k / seeds.size());
    for (std::size_t i = 0; i < factors.size(); ++i)
        label += (label.empty() ? "" : "_") + factors[i].column + "=" + factors[i].texts[l[i]];
    if (label.empty())
        label = "base";
    for (char& c : label)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '=' && c != '-' && c != '_')
            c = '_';
    if (label.size() > kMaxLabelBytes) {  // (a file name holds 255 bytes: long values keep a prefix and a hash)
        char tail[24];
        std::snprintf(tail, sizeof tail, "~%016llx", static_cast<unsigned long long>(fnv1a64(label)));
        label = label.substr(0, kMaxLabelBytes - 40) + tail;
    }
    return fs::path("runs") / label / ("seed-" + std::to_string(seeds[k % seeds.size()]));
}

nlohmann::ordered_json StudyDefinition::toJson() const {
    nlohmann::ordered_json j;
    j["experiment"] = experimentName(kind);
    j["base"] = nlohmann::ordered_json::object();
    for (const auto& [k, v] : base)
        j["base"][k] = v;
    j["seeds"] = seeds;
    j["factors"] = nlohmann::ordered_json::array();
    for (const StudyFactor& f : factors)
        j["factors"].push_back({{"name", f.column}, {"param", f.param}, {"values", f.values}, {"texts", f.texts}});
    if (!mapsFrom.empty())
        j["maps_from"] = mapsFrom;
    return j;
}

StudyDefinition StudyDefinition::fromJson(const json& j) {
    StudyDefinition d;
    const auto kind = parseExperimentKind(j.at("experiment").get<std::string>());
    if (!kind)
        throw std::invalid_argument("unknown experiment " + jsonText(j.at("experiment")));
    d.kind = *kind;
    for (auto it = j.at("base").begin(); it != j.at("base").end(); ++it)
        d.base[it.key()] = it.value();
    d.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
    for (const json& f : j.at("factors"))
        d.factors.push_back({f.at("name").get<std::string>(), f.at("param").get<std::string>(),
                             f.at("values").get<std::vector<json>>(), f.at("texts").get<std::vector<std::string>>()});
    d.mapsFrom = j.value("maps_from", std::string());
    return d;
}

namespace {

StudyRow rowOf(std::size_t k, const RunSummary& r) {
    StudyRow row;
    row.run = k;
    row.status = r.status();
    for (const auto& [name, v] : r.metrics)
        row.cells.emplace_back(name, std::isfinite(v) ? formatExact(v) : "");
    return row;
}

// A run's progress: nothing shown; with a cancel flag that is set, the run stops where it is.
class RunProgress : public SilentProgress {
public:
    explicit RunProgress(const std::atomic<bool>* cancel) : m_cancel(cancel) {}
    void update(double, double) override {
        if (m_cancel && m_cancel->load())
            throw StudyCancelled("the study was cancelled");
    }

private:
    const std::atomic<bool>* m_cancel;
};

StudyRow runOne(const StudyDefinition& def, std::size_t k, const fs::path& dir, const RunHook& hook, bool resume,
                const std::atomic<bool>* cancel) {
    const ExperimentSpec spec = def.runSpec(k);
    OutputDir out;
    out.prepare(dir / def.runFolder(k));
    RunProgress quiet(cancel);
    StudyRow row;
    try {
        RunOptions opt;
        opt.resume = resume;  // a run that was killed half-way goes on from its checkpoint
        const ExperimentRun run = runExperiment(spec, out, quiet, opt);
        if (hook)
            hook(spec, run, out.path());
        row = rowOf(k, run.summary);
    } catch (const StudyCancelled&) {
        throw;  // (no row: the run is unfinished, and a resumed study goes on with it)
    } catch (const std::exception& e) {
        // A run that cannot run (e.g. its robot file vanished) is a failed row, with the reason.
        writeFileAtomically(out.path() / "error.txt", std::string(e.what()) + "\n");
        row.run = k;
        row.status = "failed";
    }
    writeStudyRow(row, out.path());  // last: the run's checkpoint (study_resume.cpp)
    return row;
}

}  // namespace

StudyResult runStudy(const StudyDefinition& def, const fs::path& dir, int threads, const Shard& shard,
                     ProgressSink& progress, const RunHook& hook, bool resume, const std::atomic<bool>* cancel) {
    std::vector<std::size_t> mine;
    for (std::size_t k = 0; k < def.runCount(); ++k)
        if (shard.owns(k))
            mine.push_back(k);
    std::set<std::string> maps;
    for (std::size_t k : mine)  // every run's spec is valid before any runs
        if (const ExperimentSpec spec = def.runSpec(k); spec.mapFile)
            maps.insert(*spec.mapFile);
    for (const std::string& m : maps)  // and every map file it acts with reads (MotorMapFileError)
        MotorMap::load(m);
    StudyResult res;
    res.rows.resize(mine.size());
    std::vector<bool> finished(mine.size(), false);
    std::atomic<int> done{0};
    if (resume) {
        removeStaleTemporaries(dir);
        for (std::size_t i = 0; i < mine.size(); ++i)
            if (auto row = readStudyRow(mine[i], dir / def.runFolder(mine[i]))) {
                res.rows[i] = *row;
                finished[i] = true;
                ++done;
            }
    } else {
        writeStudyPlan(def, shard, dir);
    }
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < mine.size(); ++i)
        if (!finished[i])
            todo.push_back(i);
    std::mutex lock;
    progress.begin(std::string("study ") + experimentName(def.kind), double(mine.size()), "runs");
    if (done > 0)
        progress.update(double(done) / double(mine.size()), done);
    const auto wall0 = steadyNowNs();
    try {  // (a run that cannot record its failure, e.g. its folder cannot be made, ends the study)
        parallelFor(todo.size(), threads, [&](std::size_t n) {
            const std::size_t i = todo[n];
            if (cancel && cancel->load())
                throw StudyCancelled("the study was cancelled");
            res.rows[i] = runOne(def, mine[i], dir, hook, resume, cancel);
            const int d = ++done;
            std::lock_guard<std::mutex> g(lock);
            progress.update(double(d) / double(mine.size()), d);
        });
    } catch (...) {
        progress.end();
        throw;
    }
    progress.end();
    res.wallTimeS = secondsSince(wall0);
    writeStudyFiles(def, res.rows, dir, shard, res.wallTimeS);
    return res;
}

std::vector<std::string> metricColumns(const std::vector<StudyRow>& rows) {
    std::vector<std::string> cols;
    for (const StudyRow& r : rows)
        for (const auto& [name, text] : r.cells)
            if (std::find(cols.begin(), cols.end(), name) == cols.end())
                cols.push_back(name);
    return cols;
}

}  // namespace hexafly
