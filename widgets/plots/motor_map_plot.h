// The Motor Map's lattice: one disc per neuron at its lattice position, coloured by its input
// weight (the speed error it stands for), an arrow for its output weights (dphi2, dphi3), and
// the winner ringed. A lattice that tiles the phase torus is drawn as the torus: columns along
// phi2 (right), rows along phi3 (up), each disc labelled with its tile's centre.
#pragma once

#include <qwt_plot.h>
#include <vector>

#include <QString>

namespace hexafly {

class MotorMapPlot : public QwtPlot {
public:
    explicit MotorMapPlot(const QString& title, QWidget* parent = nullptr);
    /// wIn/wOut2/wOut3 per neuron, row-major on a rows x cols lattice; winner -1 for none.
    void setMap(int rows, int cols, const std::vector<double>& wIn, const std::vector<double>& wOut2,
                const std::vector<double>& wOut3, int winner, bool tiles = false);
    int drawnNeurons() const { return m_drawn; }
    /// What setMap() last drew (for the CSV export).
    struct Data {
        int rows = 0, cols = 1;
        std::vector<double> wIn, wOut2, wOut3;
        int winner = -1;
        bool tiles = false;
    };
    const Data& data() const { return m_data; }

private:
    int m_drawn = 0;
    Data m_data;
};

}  // namespace hexafly
