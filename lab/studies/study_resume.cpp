// What lets a study survive a kill: study.json (its plan, written before any run) and a
// row.json in each run's folder (written atomically once the run has finished). A resumed
// study reads the rows of the finished runs and runs the others; by determinism it ends with
// the same study.csv as a study that was never interrupted.
#include <unistd.h>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/text_file.h"
#include "core/params/param.h"
#include "lab/studies/study.h"

namespace hexafly {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {
nlohmann::json readJsonFile(const fs::path& f) {
    const std::string text = readTextFileOr<StudyResumeError>(f.string(), "study");
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw StudyResumeError(f.string() + ": not valid JSON (" + e.what() + ")");
    }
}
}  // namespace

void writeStudyPlan(const StudyDefinition& def, const Shard& shard, const fs::path& dir) {
    const ojson j{{"format", "hexafly-study"},
                  {"version", 1},
                  {"shard", {{"index", shard.index}, {"count", shard.count}}},
                  {"study", def.toJson()}};
    fs::create_directories(dir);
    writeFileAtomically(dir / "study.json", jsonText(j, 2) + "\n");
}

StudyPlan readStudyPlan(const fs::path& dir) {
    const fs::path f = dir / "study.json";
    if (!fs::exists(f))
        throw StudyResumeError(dir.string() +
                               ": nothing to resume (no run.json or study.json: it holds no unfinished run or study)");
    const nlohmann::json j = readJsonFile(f);
    if (!j.is_object() || j.value("format", "") != "hexafly-study" || j.value("version", 0) != 1)
        throw StudyResumeError(f.string() + ": not a hexafly study plan (format \"hexafly-study\", version 1)");
    try {
        StudyPlan p;
        p.definition = StudyDefinition::fromJson(j.at("study"));
        p.shard.index = j.at("shard").at("index").get<int>();
        p.shard.count = j.at("shard").at("count").get<int>();
        if (p.shard.count < 1 || p.shard.index < 1 || p.shard.index > p.shard.count)
            throw std::invalid_argument("shard must be I/N with 1 <= I <= N");
        for (std::size_t k = 0; k < p.definition.runCount(); ++k)
            p.definition.runSpec(k);  // every run still valid for this build
        return p;
    } catch (const std::exception& e) {
        throw StudyResumeError(f.string() + ": " + e.what());
    }
}

void removeStaleTemporaries(const fs::path& dir) {
    // writeFileAtomically's temporaries are ".NAME.tmp-PID"; a killed process leaves its own.
    const std::string mine = ".tmp-" + std::to_string(::getpid());
    std::vector<fs::path> stale;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        const auto at = name.rfind(".tmp-");
        if (e.is_regular_file() && name.size() > 1 && name[0] == '.' && at != std::string::npos &&
            name.compare(at, std::string::npos, mine) != 0 &&
            name.find_first_not_of("0123456789", at + 5) == std::string::npos)
            stale.push_back(e.path());
    }
    for (const fs::path& p : stale)
        fs::remove(p);
}

void writeStudyRow(const StudyRow& row, const fs::path& runDir) {
    ojson cells = ojson::array();
    for (const auto& [name, text] : row.cells)
        cells.push_back({name, text});
    const ojson j{{"run", row.run}, {"status", row.status}, {"cells", cells}};
    writeFileAtomically(runDir / "row.json", jsonText(j, 2) + "\n");
}

std::optional<StudyRow> readStudyRow(std::size_t k, const fs::path& runDir) {
    const fs::path f = runDir / "row.json";
    if (!fs::exists(f))
        return std::nullopt;
    const nlohmann::json j = readJsonFile(f);
    try {
        StudyRow row;
        row.run = j.at("run").get<std::size_t>();
        row.status = j.at("status").get<std::string>();
        for (const auto& c : j.at("cells"))
            row.cells.emplace_back(c.at(0).get<std::string>(), c.at(1).get<std::string>());
        if (row.run != k)
            throw std::invalid_argument("it is the row of run " + std::to_string(row.run) + ", not of run " +
                                        std::to_string(k));
        return row;
    } catch (const std::exception& e) {
        throw StudyResumeError(f.string() + ": " + e.what());
    }
}

}  // namespace hexafly
