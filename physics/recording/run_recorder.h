// Writes a run's recording (docs/FORMATS.md "Recordings"): a frame every 1/rate s of
// simulated time, the learning iterations with the map's weights, and the events a viewer
// jumps to (falls, reflex turns, reference segments, recoveries). Used by the headless runs
// (--record; always for learn, track and generalize) and the workbench alike.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/io/recording_file.h"
#include "physics/recording/frame_layout.h"

namespace hexafly {

class Simulation;

class RunRecorder {
public:
    /// meta: what the run is (experiment, seed, settings); the recorder adds the robot (its
    /// URDF text), the arena, dt, the body length and the frame interval.
    RunRecorder(const std::filesystem::path& file, const Simulation& sim, nlohmann::json meta, double rateHz,
                PartFile::Open how);
    /// After a step: a frame when one is due, and the events it brought.
    void step(const Simulation& sim, const SimSample& sample);
    /// A completed learning iteration (an "iteration" event with the weights).
    void iteration(const LearnSample& s);
    /// Any other event at time t (kind, e.g. "recovery", and a text).
    void note(double t, const std::string& kind, const std::string& text);
    void commit() { m_writer.commit(); }
    /// Writes the frames held so far as a block, so that a reader sees them now.
    void flush() { m_writer.endBlock(); }
    const RecordingWriter& writer() const { return m_writer; }

    template <class Ar> void state(Ar& ar) { ar(m_writer, m_iterations, m_lastTurning, m_wasUpright, m_lastRef); }

private:
    FrameLayout m_layout;
    RecordingWriter m_writer;
    std::int64_t m_every = 1;
    int m_iterations = 0;
    int m_lastTurning = 0;
    bool m_wasUpright = true;
    double m_lastRef = -1;
};

/// The header fields RunRecorder writes for a simulation (exposed for the workbench's
/// in-memory history, which must describe itself the same way).
nlohmann::json recordingHeader(const Simulation& sim, nlohmann::json meta, std::int64_t everySteps);
/// Steps between frames for a rate (at least 1).
std::int64_t framesEverySteps(double dt, double rateHz);

}  // namespace hexafly
