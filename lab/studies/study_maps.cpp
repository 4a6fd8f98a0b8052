// A study that tests the maps another study learned (StudyDefinition::mapsFrom): each run acts
// with the map of the source study's run of the same seed and the same values of the factors
// both studies vary. A test's map is its own learning's when the source learned it the way the
// test would have (the same model and seed learn the same map: the report shares one learning
// per model and seed between track, generalize and Fig. 5.10 this way). A ladder's rung takes
// the map of the source's rung that sets the same values, leaving out the changes that do not
// touch the source's experiment (a frozen map's gain does not change what a learning learns), so
// a track ladder can test the maps a learn ladder learned.
#include <nlohmann/json.hpp>

#include "core/io/text_file.h"
#include "core/params/param.h"
#include "lab/registry/models.h"
#include "lab/studies/study.h"

namespace hexafly {

namespace fs = std::filesystem;

namespace {

// The source's run of `seed` whose shared factors have the values `want` gives ({column: text}).
std::size_t sourceRun(const StudyDefinition& src, const fs::path& dir, std::uint64_t seed,
                      const std::map<std::string, std::string>& want) {
    for (const StudyFactor& f : src.factors)
        if (!want.count(f.column) && f.values.size() > 1)
            throw StudyMapsError(dir.string() + ": it varies " + f.column +
                                 ", which the study taking its maps does not (whose map would a run take?)");
    for (std::size_t k = 0; k < src.runCount(); ++k) {
        if (src.seeds[k % src.seeds.size()] != seed)
            continue;
        const auto l = src.levels(k / src.seeds.size());
        bool same = true;
        for (std::size_t i = 0; i < src.factors.size(); ++i)
            if (auto it = want.find(src.factors[i].column);
                it != want.end() && it->second != src.factors[i].texts[l[i]])
                same = false;
        if (same)
            return k;
    }
    std::string what = "seed " + std::to_string(seed);
    for (const auto& [c, t] : want)
        what += ", " + c + "=" + t;
    throw StudyMapsError(dir.string() + ": no run with " + what);
}

// The text of the source ladder's rung that learned what the test's rung `values` would have:
// its values equal, less the built-in ladder's changes that do not apply to the source's kind.
std::string sourceRung(const StudyDefinition& src, const StudyFactor& ladder, const nlohmann::json& values,
                       const fs::path& dir) {
    nlohmann::json want = nlohmann::json::object();
    for (const auto& [name, v] : values.items()) {
        const ModelValue* c = findLadderChange(name, v);
        if (!c || (c->kinds & kindBit(src.kind)))
            want[name] = v;
    }
    for (std::size_t j = 0; j < ladder.values.size(); ++j)
        if (ladder.values[j] == want)
            return ladder.texts[j];
    throw StudyMapsError(dir.string() + ": no rung of its ladder sets " + jsonText(want));
}

}  // namespace

std::optional<std::string> mapLearnedFor(const StudyDefinition& def, std::size_t k) {
    const fs::path dir(def.mapsFrom);
    // Reading the source's plan checks its runs, which may take maps from another study: a
    // chain that does not end (a plan edited to take its maps from itself) is refused.
    thread_local int depth = 0;
    if (depth >= 8)
        throw StudyMapsError(dir.string() + ": studies taking each other's maps more than 8 deep (a circle?)");
    StudyDefinition src;
    ++depth;
    try {
        src = readStudyPlan(dir).definition;
    } catch (const StudyResumeError& e) {
        --depth;
        throw StudyMapsError(std::string("the maps' study: ") + e.what());
    } catch (...) {
        --depth;
        throw;
    }
    --depth;
    std::map<std::string, std::string> want;
    const auto l = def.levels(k / def.seeds.size());
    for (std::size_t i = 0; i < def.factors.size(); ++i)
        for (const StudyFactor& f : src.factors)
            if (f.column == def.factors[i].column)
                want[f.column] = f.isLadder() && def.factors[i].isLadder()
                                     ? sourceRung(src, f, def.factors[i].values[l[i]], dir)
                                     : def.factors[i].texts[l[i]];
    const fs::path run = dir / src.runFolder(sourceRun(src, dir, def.seeds[k % def.seeds.size()], want));
    const fs::path summary = run / "summary.json";
    if (!fs::exists(summary))
        throw StudyMapsError(run.string() + ": the run whose map this study tests has not finished (no summary.json)");
    nlohmann::json s;
    try {
        s = nlohmann::json::parse(readTextFileOr<StudyMapsError>(summary.string(), "summary"));
    } catch (const nlohmann::json::exception& e) {
        throw StudyMapsError(summary.string() + ": not valid JSON (" + e.what() + ")");
    }
    // A test names the map it learned first (prelearn_map, when it learned in rounds); a
    // learning's map is its map_file; a controller without a map (the gait line) learned none.
    std::string name;
    if (s.contains("prelearn_map") && s["prelearn_map"].is_string())
        name = s["prelearn_map"].get<std::string>();
    else if (fs::exists(run / "learn_map.json"))
        name = "learn_map.json";
    if (name.empty())
        return std::nullopt;
    return fs::absolute(run / name).lexically_normal().string();
}

}  // namespace hexafly
