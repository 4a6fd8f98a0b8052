#include "app/cli_parsers.h"

#include <algorithm>
#include <cstdlib>
#include <set>

#include "lab/registry/models.h"
#include "lab/registry/registry.h"
#include "lab/studies/study.h"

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
    const std::string name = text.substr(0, eq);
    const std::string param = name == "target" ? "reference.speeds_bl_s" : name;
    if (!findExperimentParam(param))
        throw UsageError("option --vary: unknown parameter '" + name + "' (hexafly --help lists them)");
    try {
        const StudyFactor f = parseStudyFactor(name, param, text.substr(eq + 1));
        return {f.column, f.param, f.values, f.texts};
    } catch (const ParamError& e) {
        throw UsageError("option --vary " + name + ": " + e.what());
    }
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
    try {
        return parseSeedList(text, "option --seeds");
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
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
