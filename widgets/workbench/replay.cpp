#include "widgets/workbench/replay.h"

namespace hexafly {

bool Replay::learning() const {
    const std::string e = m_rec.header().value("experiment", "");
    return e == "learn" || e == "track" || e == "generalize" || !m_rec.iterations().empty();
}

void Replay::show(std::size_t f, double bufferS, std::size_t maxLearned, std::deque<SimSample>* samples,
                  std::deque<LearnSample>* learned, SimSnapshot* snapshot) const {
    samples->clear();
    learned->clear();
    if (m_rec.frames() == 0)
        return;
    f = std::min(f, m_rec.frames() - 1);
    const double t = m_rec.time(f);
    for (std::size_t k = m_rec.frameAt(t - bufferS); k <= f; ++k)
        if (m_rec.time(k) >= t - bufferS)
            samples->push_back(m_rec.sample(k));
    const std::size_t done = m_rec.iterationsAt(t);
    const auto& its = m_rec.iterations();
    for (std::size_t k = done > maxLearned ? done - maxLearned : 0; k < done; ++k)
        learned->push_back(its[k]);
    SimSample unused;
    int iterations = 0;
    m_rec.frame(f, snapshot, &unused, &iterations);
}

}  // namespace hexafly
