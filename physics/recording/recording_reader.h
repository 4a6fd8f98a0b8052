// A recording read back (docs/FORMATS.md "Recordings"): the robot and arena it was made with,
// each frame as the snapshot and plot sample the workbench draws, the learning iterations and
// the events to jump to. Opens a recording file, the part file a killed run left, or a result
// folder holding one.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/recording_file.h"
#include "physics/recording/frame_layout.h"
#include "physics/robot_description.h"
#include "physics/world_config.h"

namespace hexafly {

struct RecordedEvent {
    double t = 0;
    std::string kind;  ///< fall, reflex, iteration, segment, recovery, ...
    std::string text;  ///< for a list: "fall", "reflex turn left", "iteration 12 (0.61 BL/s)", ...
};

class Recording {
public:
    /// Throws RecordingFileError naming the file and the problem.
    static Recording open(const std::filesystem::path& fileOrFolder);
    /// From a recording's bytes; `file` names it in the messages.
    static Recording parse(const std::string& bytes, const std::filesystem::path& file);
    /// The recording a result folder holds (RecordingFileError when none): NAME.hxrec, else the
    /// part file of a killed run.
    static std::filesystem::path findIn(const std::filesystem::path& folder);

    const std::filesystem::path& file() const { return m_data.file; }
    const nlohmann::json& header() const { return m_data.header; }
    const RobotDescription& robot() const { return m_robot; }
    const ArenaConfig& arena() const { return m_arena; }
    /// The head rays' geometry (the defaults when the header has none).
    const SensorConfig& sensors() const { return m_sensors; }
    double dt() const { return m_dt; }
    double bodyLengthMm() const { return m_bodyLength; }
    double stepPeriodS() const { return m_stepPeriod; }
    /// "learn seed 3", from the header.
    std::string title() const;
    /// Why the file ended early (a killed run), or empty.
    const std::string& truncated() const { return m_data.truncated; }

    std::size_t frames() const { return m_data.frames(); }
    /// Throws RecordingFileError naming the file when the recording holds no frame (a run
    /// killed before its first block, a part file just started): there is nothing to show.
    void requireFrames() const;
    double time(std::size_t frame) const { return m_times[frame]; }
    double startTime() const { return m_times.empty() ? 0 : m_times.front(); }
    double endTime() const { return m_times.empty() ? 0 : m_times.back(); }
    /// The last frame at or before t (0 before the first).
    std::size_t frameAt(double t) const;
    void frame(std::size_t f, SimSnapshot* s, SimSample* smp, int* iterations) const;
    const SimSample& sample(std::size_t f) const { return m_samples[f]; }
    /// One channel's values over all frames (RecordingFileError when absent).
    const std::vector<float>& column(const std::string& name) const { return m_data.columns[m_data.channel(name)]; }

    const std::vector<LearnSample>& iterations() const { return m_iterations; }
    /// Iterations completed at or before t.
    std::size_t iterationsAt(double t) const;
    const std::vector<RecordedEvent>& events() const { return m_events; }

private:
    explicit Recording(RecordingData d);
    RecordingData m_data;
    std::unique_ptr<FrameLayout> m_layout;
    RobotDescription m_robot;
    ArenaConfig m_arena;
    SensorConfig m_sensors;
    double m_dt = 0, m_bodyLength = 0, m_stepPeriod = 0;
    std::vector<double> m_times;
    std::vector<LearnSample> m_iterations;
    std::vector<RecordedEvent> m_events;
    std::vector<SimSample> m_samples;  ///< per frame, decoded once (scrubbing reads them)
};

}  // namespace hexafly
