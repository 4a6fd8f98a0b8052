#include "physics/recording/plot_samples.h"

#include <cmath>

#include "physics/learning_session.h"
#include "physics/simulation.h"

namespace hexafly {

SimSample sampleOf(const Simulation& sim, double vRef, int turning) {
    const SimSnapshot& s = sim.snapshot();
    SimSample smp;
    smp.t = s.time;
    smp.contact = s.footContact;
    smp.stanceCommanded = s.stanceCommanded;
    for (int c = 0; c < kCommandCells; ++c) {
        smp.cellX1[c] = s.commandCells[c].x();
        smp.cellX2[c] = s.commandCells[c].y();
    }
    const CpgController& c = sim.controller();
    for (LegId leg : kAllLegs) {
        smp.legX1[legIndex(leg)] = c.coxaNeuronState(leg).x();
        smp.doubleX1[legIndex(leg)] = c.hasDoubleCell(leg) ? c.doubleCellState(leg).x() : std::nan("");
    }
    smp.x = s.body.xyz.x();
    smp.y = s.body.xyz.y();
    smp.phi2 = s.phi2;
    smp.phi3 = s.phi3;
    smp.vRef = vRef;
    smp.turning = turning;
    return smp;
}

SimSample sampleOf(const Simulation& sim, const LearningSession& session) {
    return sampleOf(sim, session.reference().at(sim.time()), session.turningSide());
}

LearnSample learnSampleOf(const LearnIteration& it, const MotorMap& map) {
    LearnSample ls;
    ls.it = it;
    for (int n = 0; n < map.neurons(); ++n) {
        ls.wIn.push_back(map.wIn(n)(0));
        ls.wOut2.push_back(map.wOut(n)(0));
        ls.wOut3.push_back(map.wOut(n).size() > 1 ? map.wOut(n)(1) : 0.0);
    }
    ls.winner = it.winner;
    if (map.tilesTheTorus()) {
        ls.tileRows = map.params().rows;
        ls.tileCols = map.params().cols;
    }
    return ls;
}

}  // namespace hexafly
