#include "app/cli_parsers.h"

#include <algorithm>
#include <cstdlib>
#include <set>

#include "lab/registry/models.h"
#include "lab/registry/registry.h"

namespace hexafly::cli {

using nlohmann::json;

std::uint64_t parseCount(const std::string& option, const std::string& text, std::uint64_t lo, std::uint64_t hi) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 18)
        throw UsageError("option " + option + " needs an integer in [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "], got '" + text + "'");
    const std::uint64_t v = std::strtoull(text.c_str(), nullptr, 10);
    if (v < lo || v > hi)
        throw UsageError("option " + option + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                         "], got " + text);
    return v;
}

Vary parseVary(const std::string& text) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw UsageError("option --vary needs NAME=V1,V2,..., got '" + text + "'");
    Vary v;
    v.name = text.substr(0, eq);
    const bool target = v.name == "target";
    const ExperimentParam* p = findExperimentParam(target ? "reference.speeds_bl_s" : v.name);
    if (!p)
        throw UsageError("option --vary: unknown parameter '" + v.name + "' (hexafly --help lists them)");
    v.param = p->info.name;
    // List-valued parameters (and choices spelt with a comma) separate their values with ';',
    // scalars with ','.
    const bool commaChoice = std::any_of(p->info.choices.begin(), p->info.choices.end(),
                                         [](const std::string& c) { return c.find(',') != std::string::npos; });
    const bool list = !target && (p->info.type == ParamType::Reals || p->info.type == ParamType::Json || commaChoice);
    const char sep = list ? ';' : ',';
    const std::string values = text.substr(eq + 1);
    std::size_t start = 0;
    while (true) {
        const auto cut = values.find(sep, start);
        const std::string one = values.substr(start, cut - start);
        try {
            v.values.push_back(parseParamText(p->info, one));
        } catch (const ParamError& e) {
            throw UsageError("option --vary " + v.name + ": " + e.what());
        }
        v.texts.push_back(one);
        if (cut == std::string::npos)
            break;
        start = cut + 1;
    }
    return v;
}

std::vector<LadderChange> parseLadderChange(const std::string& text) {
    if (text == kPaperToHexaflyLadder)
        return paperToHexaflyChanges();
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw UsageError("option --ladder needs NAME=VALUE changes, got '" + text + "'");
    const std::string name = text.substr(0, eq);
    const ExperimentParam* p = findExperimentParam(name);
    if (!p)
        throw UsageError("option --ladder: unknown parameter '" + name + "' (hexafly --help lists them)");
    try {
        return {{p->info.name, parseParamText(p->info, text.substr(eq + 1)), text}};
    } catch (const ParamError& e) {
        throw UsageError("option --ladder " + name + ": " + e.what());
    }
}

std::vector<std::uint64_t> parseSeeds(const std::string& text) {
    constexpr std::uint64_t kMaxSeeds = 100000;
    std::vector<std::uint64_t> seeds;
    std::size_t start = 0;
    while (true) {
        const auto comma = text.find(',', start);
        const std::string part = text.substr(start, comma - start);
        const auto dash = part.find('-');
        if (dash == std::string::npos) {
            seeds.push_back(parseCount("--seeds", part, 0, 999999999999ull));
        } else {
            const auto a = parseCount("--seeds", part.substr(0, dash), 0, 999999999999ull);
            const auto b = parseCount("--seeds", part.substr(dash + 1), 0, 999999999999ull);
            if (b < a || b - a >= 100000)
                throw UsageError("option --seeds: range '" + part + "' must go up, at most 100000 seeds");
            if (seeds.size() + (b - a) >= kMaxSeeds)
                throw UsageError("option --seeds: at most 100000 seeds in all");
            for (auto s = a; s <= b; ++s)
                seeds.push_back(s);
        }
        if (seeds.size() > kMaxSeeds)
            throw UsageError("option --seeds: at most 100000 seeds in all");
        if (comma == std::string::npos)
            break;
        start = comma + 1;
    }
    std::set<std::uint64_t> seen;
    for (const std::uint64_t s : seeds)
        if (!seen.insert(s).second)
            throw UsageError("option --seeds: seed " + std::to_string(s) + " is given twice");
    return seeds;
}

Shard parseShard(const std::string& text) {
    const auto slash = text.find('/');
    if (slash == std::string::npos)
        throw UsageError("option --shard needs I/N (e.g. 1/4), got '" + text + "'");
    Shard s;
    s.count = int(parseCount("--shard", text.substr(slash + 1), 1, 10000));
    s.index = int(parseCount("--shard", text.substr(0, slash), 1, std::uint64_t(s.count)));
    return s;
}

}  // namespace hexafly::cli
