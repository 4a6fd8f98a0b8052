#include "lab/runners/run_checkpoint.h"

#include <map>

#include "core/io/atomic_file.h"
#include "core/io/text_file.h"
#include "core/params/param.h"
#include "lab/registry/registry.h"
#include "core/cpg/cpg_controller.h"
#include "core/cpg/gait.h"
#include "core/cpg/primitives.h"
#include "core/learning/speed_learner.h"
#include "physics/simulation.h"

namespace hexafly {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {
constexpr const char* kMagic = "hexafly-checkpoint 1\n";

std::string checksumText(std::string_view header, std::string_view state) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a64(state, fnv1a64(header))));
    return buf;
}
}  // namespace

fs::path checkpointPath(const fs::path& dir, ExperimentKind kind) {
    return dir / ("checkpoint_" + std::string(experimentName(kind)) + ".bin");
}

std::string stateLayoutSignature() {
    // The sizes of the types stored as bytes, and the compiler that laid them out.
    return std::string("compiler " __VERSION__ " / ") + std::to_string(sizeof(LearnIteration)) + "." +
           std::to_string(sizeof(ControllerOutput)) + "." + std::to_string(sizeof(PhasePair)) + "." +
           std::to_string(sizeof(JointCommand)) + "." + std::to_string(sizeof(std::size_t));
}

void writeCheckpoint(const fs::path& file, const ojson& header, const std::string& state) {
    const std::string h = header.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    writeFileAtomically(file, kMagic + h + "\n" + checksumText(h, state) + "\n" + state);
}

Checkpoint readCheckpoint(const fs::path& file) {
    const std::string text = readTextFileOr<CheckpointError>(file.string(), "checkpoint");
    const std::string bad = file.string() + ": not a usable checkpoint: ";
    const std::size_t magic = std::string(kMagic).size();
    if (text.compare(0, magic, kMagic) != 0)
        throw CheckpointError(bad + "it does not start with \"hexafly-checkpoint 1\"");
    const std::size_t headerEnd = text.find('\n', magic);
    if (headerEnd == std::string::npos || text.size() < headerEnd + 18 || text[headerEnd + 17] != '\n')
        throw CheckpointError(bad + "truncated");
    Checkpoint c;
    const std::string_view header(text.data() + magic, headerEnd - magic);
    c.state = text.substr(headerEnd + 18);
    if (text.compare(headerEnd + 1, 16, checksumText(header, c.state)) != 0)
        throw CheckpointError(bad + "its checksum does not match (truncated or damaged)");
    try {
        c.header = nlohmann::json::parse(header);
    } catch (const nlohmann::json::exception& e) {
        throw CheckpointError(bad + e.what());
    }
    if (!c.header.is_object() || c.header.value("layout", "") != stateLayoutSignature())
        throw CheckpointError(bad + "written by another build of hexafly (" + stateLayoutSignature() + ")");
    return c;
}

void writeRunPlan(const ExperimentSpec& spec, const fs::path& dir) {
    const ojson j{{"format", "hexafly-run"},
                  {"version", 1},
                  {"experiment", experimentName(spec.kind)},
                  {"settings", settingsOf(spec)}};
    writeFileAtomically(dir / "run.json", jsonText(j, 2) + "\n");
}

bool hasRunPlan(const fs::path& dir) {
    return fs::is_regular_file(dir / "run.json");
}

ExperimentSpec readRunPlan(const fs::path& dir) {
    const fs::path f = dir / "run.json";
    const std::string text = readTextFileOr<RunResumeError>(f.string(), "run plan");
    try {
        const nlohmann::json j = nlohmann::json::parse(text);
        if (!j.is_object() || j.value("format", "") != "hexafly-run" || j.value("version", 0) != 1)
            throw std::invalid_argument("not a hexafly run plan (format \"hexafly-run\", version 1)");
        const auto kind = parseExperimentKind(j.at("experiment").get<std::string>());
        if (!kind)
            throw std::invalid_argument("unknown experiment " + j.at("experiment").dump());
        ExperimentSpec spec = ExperimentSpec::forKind(*kind);
        std::map<std::string, nlohmann::json> values;
        for (const auto& [k, v] : j.at("settings").items())
            values[k] = v;
        applyParams(spec, values);
        if (nlohmann::json(settingsOf(spec)) != j.at("settings"))
            throw std::invalid_argument("its settings do not read back as they were written");
        return spec;
    } catch (const std::exception& e) {
        throw RunResumeError(f.string() + ": " + e.what());
    }
}

}  // namespace hexafly
