// A recording opened in the workbench: what the plots and the 3D view show at one of its
// frames, in the same containers the live view fills from the simulation thread, so that the
// plots draw a replay exactly as they drew the run.
#pragma once

#include <deque>

#include "physics/recording/recording_reader.h"

namespace hexafly {

class Replay {
public:
    explicit Replay(Recording r) : m_rec(std::move(r)) {}
    const Recording& recording() const { return m_rec; }
    /// learn, track, generalize: the speed plot shows the reference.
    bool learning() const;
    /// The samples of the bufferS seconds that end at frame f, the iterations completed by
    /// then (the last maxLearned) and the frame's snapshot.
    void show(std::size_t f, double bufferS, std::size_t maxLearned, std::deque<SimSample>* samples,
              std::deque<LearnSample>* learned, SimSnapshot* snapshot) const;

private:
    Recording m_rec;
};

}  // namespace hexafly
