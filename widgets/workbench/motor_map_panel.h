// The Motor Map's three views, each in its own dock: the input weights and the Δφ2 output
// weights of every neuron over the iterations held, and the lattice after the last one.
#pragma once

#include <deque>

#include "physics/recording/plot_samples.h"

namespace hexafly {

class TimeSeriesPlot;
class MotorMapPlot;

class MotorMapPanel {
public:
    MotorMapPanel();
    /// Redraws the three views from the iterations (nothing drawn when there are none).
    void draw(const std::deque<LearnSample>& learned);
    TimeSeriesPlot* inputWeights() const { return m_in; }
    TimeSeriesPlot* outputWeights() const { return m_out; }
    MotorMapPlot* lattice() const { return m_lattice; }

private:
    TimeSeriesPlot* m_in;  ///< the docks own the plots
    TimeSeriesPlot* m_out;
    MotorMapPlot* m_lattice;
    bool m_tiles = false;  ///< the lattice last drawn tiles the phase torus
};

}  // namespace hexafly
