#include "widgets/workbench/cnn_panel.h"

#include <cmath>

#include <QComboBox>
#include <QHBoxLayout>
#include <QListWidget>
#include <QVBoxLayout>

#include "widgets/plots/plot_data.h"
#include "widgets/plots/time_series_plot.h"

namespace hexafly {

namespace {
enum class Layer { Command, Coxa, Double };

struct Trace {
    QString name;
    Layer layer;
    int index;  ///< command cell index (0-8) or leg index (0-5)
    int colour;
};

const std::vector<Trace>& traces() {
    static const std::vector<Trace> all = [] {
        std::vector<Trace> t;
        for (int c = 0; c < kCommandCells; ++c)  // B1-B3 take colours 6-8, legs 0-5
            t.push_back({QString("cmd %1").arg(commandCellName(c)), Layer::Command, c, c < 3 ? 6 + c : c - 3});
        for (LegId leg : kAllLegs)
            t.push_back({QString("coxa %1").arg(legName(leg)), Layer::Coxa, legIndex(leg), legIndex(leg)});
        for (LegId leg : kAllLegs)
            if (legType(leg) != LegType::Hind)
                t.push_back({QString("double %1").arg(legName(leg)), Layer::Double, legIndex(leg), legIndex(leg)});
        return t;
    }();
    return all;
}

double value(const SimSample& s, const Trace& tr) {
    switch (tr.layer) {
    case Layer::Command: return s.cellX1[tr.index];
    case Layer::Coxa: return s.legX1[tr.index];
    case Layer::Double: return s.doubleX1[tr.index];
    }
    return std::nan("");
}
}  // namespace

CnnPanel::CnnPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_preset = new QComboBox;
    m_preset->addItems({"command cells (legs)", "command cells (backbone B1-B3)", "coxa motor neurons",
                        "double-frequency cells", "L1 across the layers", "custom (tick cells in the list)"});
    m_preset->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_preset->setMinimumContentsLength(14);
    m_preset->setToolTip("which cells' x1 to trace; tick or untick cells in the list for any mix");
    layout->addWidget(m_preset);
    auto* row = new QHBoxLayout;
    m_list = new QListWidget;
    m_list->setToolTip("cells traced in the plot (x1 of each)");
    for (const Trace& t : traces()) {
        auto* item = new QListWidgetItem(t.name, m_list);
        item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
        item->setCheckState(Qt::Unchecked);
        item->setForeground(TimeSeriesPlot::paletteColor(t.colour).darker(120));
    }
    m_list->setFixedWidth(m_list->fontMetrics().horizontalAdvance("double R2") + 50);
    m_plot = new TimeSeriesPlot("CNN cells x1");
    m_plot->setLegendVisible(false);  // the list beside the plot names the colours
    m_plot->setAxisTitles("time (s)", "x1");
    m_plot->setAxisScale(QwtPlot::yLeft, -1.2, 1.2);
    m_plot->setMinimumSize(180, 120);
    addExportMenu(m_plot, "cnn");
    row->addWidget(m_list);
    row->addWidget(m_plot, 1);
    layout->addLayout(row, 1);
    connect(m_preset, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int p) {
        if (p < 5)
            setPreset(p);
    });
    connect(m_list, &QListWidget::itemChanged, this, [this](QListWidgetItem*) {
        if (m_applyingPreset)
            return;
        const QSignalBlocker block(m_preset);
        m_preset->setCurrentIndex(5);
        redraw();
    });
    setPreset(0);
}

QStringList CnnPanel::traceNames() const {
    QStringList names;
    for (const Trace& t : traces())
        names << t.name;
    return names;
}

QStringList CnnPanel::checkedTraces() const {
    QStringList names;
    for (int i = 0; i < m_list->count(); ++i)
        if (m_list->item(i)->checkState() == Qt::Checked)
            names << m_list->item(i)->text();
    return names;
}

void CnnPanel::setCheckedTraces(const QStringList& names) {
    m_applyingPreset = true;
    for (int i = 0; i < m_list->count(); ++i)
        m_list->item(i)->setCheckState(names.contains(m_list->item(i)->text()) ? Qt::Checked : Qt::Unchecked);
    m_applyingPreset = false;
    redraw();
}

void CnnPanel::setPreset(int preset) {
    QStringList names;
    for (const Trace& t : traces()) {
        const bool leg = t.layer == Layer::Command && t.index >= 3;
        if ((preset == 0 && leg) || (preset == 1 && t.layer == Layer::Command && t.index < 3) ||
            (preset == 2 && t.layer == Layer::Coxa) || (preset == 3 && t.layer == Layer::Double) ||
            (preset == 4 && t.name.endsWith(" L1")))
            names << t.name;
    }
    {
        const QSignalBlocker block(m_preset);
        m_preset->setCurrentIndex(preset);
    }
    setCheckedTraces(names);
}

void CnnPanel::setSamples(const std::deque<SimSample>& samples) {
    m_samples = &samples;
    redraw();
}

void CnnPanel::redraw() {
    const QStringList chosen = checkedTraces();
    m_plot->keepOnlySeries(chosen);  // drop the curves of cells no longer chosen
    if (m_samples && !m_samples->empty()) {
        QVector<double> t;
        t.reserve(int(m_samples->size()));
        for (const SimSample& s : *m_samples)
            t.push_back(s.t);
        for (const Trace& tr : traces()) {
            if (!chosen.contains(tr.name))
                continue;
            QVector<double> y;
            y.reserve(t.size());
            for (const SimSample& s : *m_samples)
                y.push_back(value(s, tr));
            const Qt::PenStyle pen = tr.layer == Layer::Command ? Qt::SolidLine
                                     : tr.layer == Layer::Coxa  ? Qt::DashLine
                                                                : Qt::DotLine;
            m_plot->setSeries(tr.name, t, y, TimeSeriesPlot::paletteColor(tr.colour), TimeSeriesPlot::Style::Line, pen);
        }
    }
    m_plot->replot();
}

}  // namespace hexafly
