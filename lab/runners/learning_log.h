// Per-step recording of a learning run (learn, track, generalize): the trajectory CSV, the
// map's weights after each iteration and the last stretch of per-step contacts (the stepping
// diagram), and the run's recording (spec.recordHz; recording/run_recorder.h). The CSV grows in a part file
// (io/part_file.h) so that a checkpoint can say how much of it belongs to the saved state: rows after the last
// checkpoint wait in memory.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "core/io/output_dir.h"
#include "core/io/part_file.h"
#include "core/io/state_archive.h"
#include "lab/registry/experiment_spec.h"
#include "core/learning/speed_learner.h"
#include "lab/runners/learn_history.h"
#include "physics/recording/run_recorder.h"
#include "physics/simulation.h"

namespace hexafly {

class LearningLog {
public:
    /// Fresh: a new CSV with its header. Resume: continues the part file a killed run left
    /// (state() then cuts it back to the checkpoint's length).
    LearningLog(const ExperimentSpec& spec, OutputDir& out, const std::string& name, std::int64_t steps,
                PartFile::Open how, const Simulation& sim);

    void iteration(const Simulation& sim, const MotorMap& map, const LearnIteration& it);
    void step(std::int64_t i, const Simulation& sim, int reflexSide);
    /// A recovery (or any other event) for the recording.
    void note(double t, const std::string& kind, const std::string& text);
    /// Writes the rows held in memory to the part file (before a checkpoint's state()).
    void flush();
    /// Iterations recorded (the learner's log must hold as many).
    std::size_t iterations() const { return m_hist.phi2.size(); }
    /// Renames the CSV into place and hands over the history.
    LearnHistory finish();

    /// Checkpoint state: the history and how many bytes of the CSV it has written. Saving
    /// needs flush() first; loading drops the rows since and cuts the file back.
    template <class Ar> void state(Ar& ar) {
        if constexpr (!Ar::kLoading)
            if (!m_pending.empty())
                throw std::logic_error("LearningLog::state: flush() first");
        ar(m_hist, m_written);
        if (m_recording)
            ar(*m_recording);
        if constexpr (Ar::kLoading) {
            const std::size_t n = m_hist.phi2.size();
            if (m_hist.phi3.size() != n || m_hist.wIn.size() != n || m_hist.wOut2.size() != n ||
                m_hist.wOut3.size() != n || m_hist.steppingContact.size() != m_hist.steppingCommanded.size())
                throw CheckpointError("the saved state holds a learning history of uneven lengths");
            m_pending.clear();
            m_traj.truncate(m_written);
        }
    }

private:
    PartFile m_traj;
    std::string m_pending;
    std::uint64_t m_written = 0;
    ReferenceProfile m_profile;
    std::int64_t m_sampleEvery, m_windowStart;
    LearnHistory m_hist;
    std::unique_ptr<RunRecorder> m_recording;  ///< none when spec.recordHz is 0
};

}  // namespace hexafly
