#include "physics/recording/recording_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "physics/arena_obstacles.h"
#include "physics/hexapod.h"

namespace hexafly {

namespace fs = std::filesystem;

namespace {

double number(const nlohmann::json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : std::nan("");
}

std::vector<double> numbers(const nlohmann::json& j, const char* key) {
    std::vector<double> v;
    const auto it = j.find(key);
    if (it != j.end() && it->is_array())
        for (const auto& x : *it)
            v.push_back(x.is_number() ? x.get<double>() : std::nan(""));
    return v;
}

// A descriptive field (a title, an event's kind, a flag): what a recording written by another
// program holds in its place, if not text or a flag, reads as the fallback.
std::string textOf(const nlohmann::json& j, const char* key, const std::string& fallback) {
    const auto it = j.is_object() ? j.find(key) : j.end();
    return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}

bool flagOf(const nlohmann::json& j, const char* key, bool fallback) {
    const auto it = j.is_object() ? j.find(key) : j.end();
    return it != j.end() && it->is_boolean() ? it->get<bool>() : fallback;
}

int intOf(double v) {
    return std::isfinite(v) && std::fabs(v) < 1e9 ? int(v) : -1;
}

LearnSample iterationOf(const nlohmann::json& e) {
    LearnSample s;
    LearnIteration& it = s.it;
    it.index = intOf(number(e, "index"));
    it.tS = number(e, "t");
    it.speedBlS = number(e, "speed_bl_s");
    it.refBlS = number(e, "v_ref");
    it.error = number(e, "error");
    it.reward = number(e, "reward");
    it.drf = number(e, "drf");
    it.winner = intOf(number(e, "winner"));
    it.dphi2 = number(e, "dphi2");
    it.dphi3 = number(e, "dphi3");
    it.improved = flagOf(e, "improved", false);
    s.wIn = numbers(e, "w_in");
    s.wOut2 = numbers(e, "w_out2");
    s.wOut3 = numbers(e, "w_out3");
    s.winner = it.winner;
    if (s.wOut2.size() != s.wIn.size() || s.wOut3.size() != s.wIn.size())
        throw std::invalid_argument("an iteration event's w_in, w_out2 and w_out3 differ in length");
    if (e.contains("tiles")) {
        const std::vector<double> tiles = numbers(e, "tiles");
        if (tiles.size() != 2)
            throw std::invalid_argument("an iteration event's 'tiles' must be [rows, cols]");
        s.tileRows = intOf(tiles[0]);
        s.tileCols = intOf(tiles[1]);
        if (s.tileRows < 1 || s.tileCols < 1 ||
            static_cast<long long>(s.tileRows) * s.tileCols != static_cast<long long>(s.wIn.size()))
            throw std::invalid_argument("an iteration event's 'tiles' must multiply to its number of neurons");
    }
    return s;
}

std::string describe(const nlohmann::json& e) {
    const std::string kind = textOf(e, "kind", "");
    std::ostringstream os;
    os.precision(3);
    if (kind == "reflex")
        os << "reflex turn " << (number(e, "side") > 0 ? "left" : "right");
    else if (kind == "iteration")
        os << "iteration " << intOf(number(e, "index")) << " (" << number(e, "speed_bl_s") << " BL/s)";
    else if (kind == "segment")
        os << "reference " << number(e, "v_ref") << " BL/s";
    else if (e.contains("text") && e["text"].is_string())
        os << kind << ": " << e["text"].get<std::string>();
    else
        os << kind;
    return os.str();
}

ArenaConfig arenaOf(const nlohmann::json& a) {
    ArenaConfig c;
    if (!a.is_object())
        return c;
    c.size = number(a, "size_mm");
    c.walls = flagOf(a, "walls", true);
    c.wallHeight = number(a, "wall_height_mm");
    c.wallThickness = number(a, "wall_thickness_mm");
    if (a.contains("obstacles")) {
        try {
            c.obstacles = obstaclesOf(a["obstacles"]);
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(std::string("header field \"arena.obstacles\"") + e.what());
        }
    }
    for (double v : {c.size, c.wallHeight, c.wallThickness})
        if (!std::isfinite(v) || v <= 0 || v > 1e5)
            throw std::invalid_argument("header field \"arena\": sizes must be positive and finite");
    return c;
}

}  // namespace

fs::path Recording::findIn(const fs::path& folder) {
    std::vector<fs::path> done, parts;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(folder, ec)) {
        const std::string n = e.path().filename().string();
        if (e.path().extension() == ".hxrec")
            done.push_back(e.path());
        else if (n.size() > 11 && n.front() == '.' && n.compare(n.size() - 11, 11, ".hxrec.part") == 0)
            parts.push_back(e.path());
    }
    if (ec)
        throw RecordingFileError(folder.string() + ": cannot list the folder (" + ec.message() + ")");
    std::sort(done.begin(), done.end());
    std::sort(parts.begin(), parts.end());
    if (!done.empty())
        return done.front();
    if (!parts.empty())
        return parts.front();
    throw RecordingFileError(folder.string() + ": the folder holds no recording (*.hxrec)");
}

Recording Recording::open(const fs::path& fileOrFolder) {
    const fs::path file = fs::is_directory(fileOrFolder) ? findIn(fileOrFolder) : fileOrFolder;
    return Recording(readRecording(file));
}

Recording Recording::parse(const std::string& bytes, const fs::path& file) {
    return Recording(parseRecording(bytes, file));
}

Recording::Recording(RecordingData d) : m_data(std::move(d)) {
    const std::string f = m_data.file.string();
    const nlohmann::json& h = m_data.header;
    try {
        m_layout = std::make_unique<FrameLayout>(FrameLayout::fromChannels(m_data.channels));
        m_dt = number(h, "dt_s");
        m_bodyLength = number(h, "body_length_mm");
        m_stepPeriod = number(h, "step_period_s");
        for (double v : {m_dt, m_bodyLength, m_stepPeriod})
            if (!std::isfinite(v) || v <= 0)
                throw std::invalid_argument("header fields dt_s, body_length_mm and step_period_s must be positive");
        if (!h.contains("robot_urdf") || !h["robot_urdf"].is_string())
            throw std::invalid_argument("header field \"robot_urdf\" is missing");
        m_robot = parseRobotDescription(h["robot_urdf"].get<std::string>(), f + " (robot_urdf)", jointChannelNames());
        if (m_robot.links.size() != m_layout->linkCount())
            throw std::invalid_argument("the robot has " + std::to_string(m_robot.links.size()) +
                                        " links, the frames " + std::to_string(m_layout->linkCount()));
        m_arena = arenaOf(h.value("arena", nlohmann::json()));
        if (h.contains("sensors") && h["sensors"].is_object()) {
            const nlohmann::json& sj = h["sensors"];
            m_sensors.rayAnglesDeg = numbers(sj, "ray_angles_deg");
            m_sensors.rayLength = number(sj, "ray_length_mm");
            m_sensors.rayOriginForward = number(sj, "ray_origin_forward_mm");
            if (m_sensors.rayAnglesDeg.size() != m_layout->rayCount() || !std::isfinite(m_sensors.rayLength) ||
                !std::isfinite(m_sensors.rayOriginForward))
                throw std::invalid_argument("header field \"sensors\" does not describe the frames' rays");
        }
        m_samples.resize(m_data.frames());
        SimSnapshot s;
        int its = 0;
        for (std::size_t k = 0; k < m_samples.size(); ++k) {  // validates every frame once
            frame(k, &s, &m_samples[k], &its);
            if (k > 0 && s.time < m_times.back())
                throw std::invalid_argument("frame " + std::to_string(k + 1) + " goes back in time");
            m_times.push_back(s.time);
        }
        for (const nlohmann::json& e : m_data.events) {
            if (!e.is_object())
                throw std::invalid_argument("an event is not an object");
            if (textOf(e, "kind", "") == "iteration")
                m_iterations.push_back(iterationOf(e));
            m_events.push_back({number(e, "t"), textOf(e, "kind", ""), describe(e)});
        }
    } catch (const RobotFileError& e) {
        throw RecordingFileError(f + ": " + e.what());
    } catch (const std::exception& e) {
        throw RecordingFileError(f + ": " + e.what());
    }
}

void Recording::requireFrames() const {
    if (frames() == 0)
        throw RecordingFileError(m_data.file.string() + ": the recording holds no frame" +
                                 (truncated().empty() ? std::string() : " (" + truncated() + ")"));
}

std::string Recording::title() const {
    std::ostringstream os;
    os << textOf(m_data.header, "experiment", "run");
    if (m_data.header.contains("seed") && m_data.header["seed"].is_number())
        os << " seed " << m_data.header["seed"].dump();
    return os.str();
}

std::size_t Recording::frameAt(double t) const {
    const auto it = std::upper_bound(m_times.begin(), m_times.end(), t + 1e-9);
    return it == m_times.begin() ? 0 : std::size_t(it - m_times.begin()) - 1;
}

void Recording::frame(std::size_t f, SimSnapshot* s, SimSample* smp, int* iterations) const {
    std::vector<float> row(m_data.channels.size());
    for (std::size_t c = 0; c < row.size(); ++c)
        row[c] = m_data.columns[c][f];
    m_layout->decode(row.data(), m_dt, m_bodyLength, s, smp, iterations);
}

std::size_t Recording::iterationsAt(double t) const {
    return std::size_t(std::upper_bound(m_iterations.begin(), m_iterations.end(), t + 1e-9,
                                        [](double x, const LearnSample& s) { return x < s.it.tS; }) -
                       m_iterations.begin());
}

}  // namespace hexafly
