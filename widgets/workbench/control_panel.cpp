#include "widgets/workbench/control_panel.h"

#include <cmath>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>

#include "lab/registry/models.h"
#include "lab/registry/registry.h"
#include "widgets/workbench/stability_bound_label.h"

namespace hexafly {

namespace {
int degrees(double d) {
    return int(std::lround(d)) % 360;
}
}  // namespace

ControlPanel::ControlPanel(const SimulationConfig& config, QWidget* parent) : QScrollArea(parent) {
    auto* controls = new QWidget;
    auto* form = new QFormLayout(controls);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);  // narrow, a field goes under its label
    buildPhaseRows(form, config);
    buildControllerRows(form, config);
    auto* obstacles = new QCheckBox("obstacles (resets)");
    obstacles->setToolTip("Obstacles in the arena: the reflex turns the robot away from them; toggling resets");
    connect(obstacles, &QCheckBox::toggled, this, [this](bool on) { send(intent::Obstacles{on}); });
    form->addRow("", obstacles);
    auto* buffer = new QSpinBox;
    buffer->setRange(5, 600);
    buffer->setValue(int(m_bufferS));
    buffer->setSuffix(" s");
    buffer->setToolTip("how much history the plots keep");
    connect(buffer, QOverload<int>::of(&QSpinBox::valueChanged), this, [this](int v) { m_bufferS = v; });
    form->addRow("plot buffer", buffer);
    buildLearningRows(form);
    m_follow = new QCheckBox("follows the robot");
    m_follow->setChecked(true);
    form->addRow("camera", m_follow);
    for (QComboBox* c : controls->findChildren<QComboBox*>()) {  // long entries must not widen the dock
        c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        c->setMinimumContentsLength(12);
    }
    setWidget(controls);  // a short screen scrolls the controls instead of growing the window
    setWidgetResizable(true);
    setFrameShape(QFrame::NoFrame);
    setMinimumWidth(240);
}

void ControlPanel::buildPhaseRows(QFormLayout* form, const SimulationConfig& config) {
    auto* gaits = new QHBoxLayout;
    for (Gait g : {Gait::G1, Gait::G2, Gait::G3}) {
        auto* b = new QPushButton(gaitName(g));
        b->setMinimumWidth(36);  // three of them fit a narrow dock
        b->setShortcut(QKeySequence(QString::number(int(g) + 1)));
        b->setToolTip(QString("Gait %1 (key %2)").arg(gaitName(g)).arg(int(g) + 1));
        connect(b, &QPushButton::clicked, this, [this, g] { setGait(g); });
        gaits->addWidget(b);
    }
    form->addRow("gait preset", gaits);
    m_phi2 = new QSlider(Qt::Horizontal);
    m_phi3 = new QSlider(Qt::Horizontal);
    m_phiLabel = new QLabel;
    m_phiLabel->setWordWrap(true);
    m_quiet = true;
    for (QSlider* s : {m_phi2, m_phi3}) {
        s->setRange(0, 359);
        connect(s, &QSlider::valueChanged, this, [this](int) { phasesMoved(); });
    }
    m_phi2->setValue(int(std::lround(config.controller.phases.phi2)));
    m_phi3->setValue(int(std::lround(config.controller.phases.phi3)));
    m_quiet = false;
    showPhaseText("imposed", phases());
    form->addRow("φ2 (L1→L2 lag)", m_phi2);
    form->addRow("φ3 (L1→L3 lag)", m_phi3);
    form->addRow("", m_phiLabel);
}

void ControlPanel::buildControllerRows(QFormLayout* form, const SimulationConfig& config) {
    m_period = new QDoubleSpinBox;
    const ParamInfo& period = paramInfo("controller.step_period_s");
    m_period->setObjectName("period");
    m_period->setRange(period.lo, period.hi);
    m_period->setToolTip(QString::fromStdString(period.description + ", " + period.rangeText()));
    m_period->setSingleStep(0.1);
    m_period->setSuffix(" s");
    m_period->setValue(config.controller.stepPeriodS);
    connect(m_period, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
            [this](double v) { send(intent::StepPeriod{v}); });
    form->addRow("stepping period", m_period);
    m_k = new QDoubleSpinBox;
    const ParamInfo& kInfo = paramInfo("controller.k");
    m_k->setObjectName("k");
    m_k->setRange(kInfo.lo, kInfo.hi);
    m_k->setSingleStep(0.1);
    m_k->setDecimals(3);
    m_bound = new StabilityBoundLabel(computeStabilityBound(config.controller.cell));
    m_k->setValue(configuredCouplingGain(config.controller, m_bound->bound()));
    m_bound->setGain(m_k->value());
    m_k->setToolTip(QString::fromStdString(kInfo.description + ", " + kInfo.rangeText()));
    connect(m_k, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this](double v) {
        m_bound->setGain(v);
        send(intent::CouplingGain{v});
    });
    form->addRow("coupling k", m_k);
    form->addRow("", m_bound);
    // Per-leg lags (each leg's tree edge): the Table 5.1 pairs set four of them at once. Laid
    // out as the legs are (left and right, front to back), two to a row so a narrow dock fits.
    auto* legs = new QGridLayout;
    legs->setHorizontalSpacing(4);
    auto* reference = new QLabel("L1 0°");
    reference->setToolTip("L1 is the reference leg: the lags are behind it");
    legs->addWidget(reference, 0, 0, 1, 2, Qt::AlignCenter);
    const auto lags = legLags(config.controller.phases);
    for (LegId leg : {LegId::R1, LegId::L2, LegId::R2, LegId::L3, LegId::R3}) {
        auto* spin = new QSpinBox;
        spin->setRange(0, 359);
        spin->setWrapping(true);
        spin->setSuffix("°");
        spin->setToolTip(QString("lag of %1 behind L1").arg(legName(leg)));
        spin->setValue(int(std::lround(lags[legIndex(leg)])));
        connect(spin, QOverload<int>::of(&QSpinBox::valueChanged), this, [this, leg](int v) {
            send(intent::LegLag{leg, v});
        });
        m_legLags.emplace_back(leg, spin);
        const QString name = legName(leg);
        const int row = name.back().digitValue() - 1, column = name.front() == 'L' ? 0 : 2;
        legs->addWidget(new QLabel(name), row, column, Qt::AlignRight);
        legs->addWidget(spin, row, column + 1);
    }
    form->addRow("leg lags", legs);
}

void ControlPanel::buildLearningRows(QFormLayout* form) {
    m_model = new QComboBox;
    m_model->setObjectName("model");
    QString tips;
    for (const Model& m : models()) {
        m_model->addItem(QString::fromStdString(m.name));
        tips += QString::fromStdString("\n" + m.name + ": " + m.description);
    }
    m_model->setToolTip("The model the simulation runs (hexafly --headless models lists its values); choosing one "
                        "rebuilds the run from learn's defaults with it, keeping the arena, phases and period." +
                        tips);
    connect(m_model, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            [this](int) { send(intent::Model{modelName()}); });
    form->addRow("model", m_model);
    m_learnMode = new QComboBox;
    m_learnMode->setObjectName("learnMode");
    m_learnMode->addItems({"off", "learning", "frozen (test)"});  // LearningSession::Mode's order
    m_learnMode->setToolTip("Motor Map: off (phases as set), learning, or frozen weights (L cycles)");
    m_cycle = new QAction(this);
    m_cycle->setShortcut(QKeySequence("L"));
    m_cycle->setShortcutContext(Qt::ApplicationShortcut);
    connect(m_cycle, &QAction::triggered, this,
            [this] { m_learnMode->setCurrentIndex((m_learnMode->currentIndex() + 1) % 3); });
    connect(m_learnMode, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int) { send(learning()); });
    form->addRow("Motor Map", m_learnMode);
    m_target = new QSlider(Qt::Horizontal);
    const ParamInfo& speeds = paramInfo("reference.speeds_bl_s");
    m_target->setObjectName("target");
    m_target->setRange(int(std::lround(speeds.lo * 100)), int(std::lround(speeds.hi * 100)));  // hundredths of BL/s
    m_target->setToolTip(QString::fromStdString("reference speed, " + speeds.rangeText()));
    m_target->setValue(int(std::lround(kPaperReferenceBlS * 100)));
    m_targetLabel = new QLabel(QString("%1 BL/s").arg(kPaperReferenceBlS, 0, 'f', 2));
    connect(m_target, &QSlider::valueChanged, this, [this](int v) {
        m_targetLabel->setText(QString("%1 BL/s").arg(v / 100.0, 0, 'f', 2));
        send(learning());
    });
    form->addRow("reference speed", m_target);
    form->addRow("", m_targetLabel);
    m_profile = new QComboBox;
    m_profile->setObjectName("profile");
    m_profile->addItem("constant (the slider)");
    m_profile->addItem("0.71 → 0.57 → 0.71, 150 s each (Fig. 5.8)");
    m_profile->addItem("0.89 → 0.46, 150 s each (Fig. 5.10)");
    m_profile->setToolTip("reference-speed profile; a profile starts when chosen");
    connect(m_profile, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int) { send(learning()); });
    form->addRow("reference profile", m_profile);
}

void ControlPanel::send(const ControlIntent& i) {
    if (!m_quiet && onIntent)
        onIntent(i);
}

void ControlPanel::phasesMoved() {
    if (m_quiet)
        return;
    const PhasePair p = phases();
    showPhaseText("imposed", p);
    showLegLags(p);
    send(intent::Phases{p});
}

void ControlPanel::showPhaseText(const char* what, PhasePair p) {
    m_phiLabel->setText(QString("%1 (%2°, %3°)").arg(what).arg(p.phi2, 0, 'f', 1).arg(p.phi3, 0, 'f', 1));
}

void ControlPanel::showLegLags(PhasePair p) {
    const auto lags = legLags(p);
    for (auto& [leg, spin] : m_legLags) {  // the per-leg lags the pair implies, without sending them
        const QSignalBlocker block(spin);
        spin->setValue(degrees(lags[legIndex(leg)]));
    }
}

PhasePair ControlPanel::phases() const {
    return {double(m_phi2->value()), double(m_phi3->value())};
}

double ControlPanel::stepPeriodS() const {
    return m_period->value();
}

bool ControlPanel::followsRobot() const {
    return m_follow->isChecked();
}

intent::Learning ControlPanel::learning() const {
    return {static_cast<LearningSession::Mode>(m_learnMode->currentIndex()), m_target->value() / 100.0,
            static_cast<ProfilePreset>(m_profile->currentIndex())};
}

QString ControlPanel::learningModeText() const {
    if (m_gaitLine)
        return m_learnMode->currentIndex() == int(LearningSession::Mode::Off) ? "gait line: off" : "gait line: on";
    return "Motor Map: " + m_learnMode->currentText();
}

int ControlPanel::naturalWidth() const {
    return widget()->sizeHint().width() + verticalScrollBar()->sizeHint().width() + 4;
}

void ControlPanel::setGait(Gait g) {
    setPhases(gaitPhases(g));
}

void ControlPanel::setPhases(PhasePair p) {
    m_quiet = true;
    m_phi2->setValue(degrees(p.phi2));
    m_phi3->setValue(degrees(p.phi3));
    m_quiet = false;
    phasesMoved();
}

void ControlPanel::setLearning(LearningSession::Mode mode, double targetBlS) {
    m_quiet = true;
    m_target->setValue(int(std::lround(targetBlS * 100)));
    m_learnMode->setCurrentIndex(int(mode));
    m_quiet = false;
    send(learning());
}

void ControlPanel::setProfile(ProfilePreset p) {
    m_profile->setCurrentIndex(int(p));
}

void ControlPanel::showImposedPhases(PhasePair p) {
    if (m_phi2->isSliderDown() || m_phi3->isSliderDown())
        return;
    m_quiet = true;
    m_phi2->setValue(degrees(p.phi2));
    m_phi3->setValue(degrees(p.phi3));
    m_quiet = false;
    showLegLags(p);
    showPhaseText(m_gaitLine ? "gait line:" : "Motor Map:", p);
}

void ControlPanel::showPhases(PhasePair p) {
    m_quiet = true;
    m_phi2->setValue(degrees(p.phi2));
    m_phi3->setValue(degrees(p.phi3));
    m_quiet = false;
    showLegLags(p);
    showPhaseText("imposed", p);
}

std::string ControlPanel::modelName() const {
    return m_model->currentText().toStdString();
}

void ControlPanel::showSpec(const ExperimentSpec& spec, LearningSession::Mode mode) {
    m_quiet = true;
    m_gaitLine = spec.control == SpeedControl::GaitLine;
    m_model->setCurrentText(QString::fromStdString(spec.model));
    m_phi2->setValue(int(std::lround(spec.sim.controller.phases.phi2)));
    m_phi3->setValue(int(std::lround(spec.sim.controller.phases.phi3)));
    m_learnMode->setCurrentIndex(int(mode));
    m_target->setValue(int(std::lround(spec.profile.speedsBlS.front() * 100)));
    showScenarioProfile(spec.profile.speedsBlS);
    m_quiet = false;
    showLegLags(spec.sim.controller.phases);
    showPhaseText("imposed", spec.sim.controller.phases);
    showController(spec.sim.controller);
}

// A scenario's profile of several segments is the list's last item while it is open, and
// chosen: the worker follows it (WorkbenchController::applyScenario), so the list says so.
void ControlPanel::showScenarioProfile(const std::vector<double>& speedsBlS) {
    const int item = int(ProfilePreset::Scenario);
    if (m_profile->count() > item)
        m_profile->removeItem(item);
    if (speedsBlS.size() < 2) {
        m_profile->setCurrentIndex(int(ProfilePreset::Constant));
        return;
    }
    QStringList v;
    for (double s : speedsBlS)
        v << QString::number(s, 'f', 2);
    m_profile->addItem("the scenario's: " + v.join(" → "));
    m_profile->setCurrentIndex(item);
}

void ControlPanel::showController(const ControllerConfig& c) {
    const StabilityBound b = computeStabilityBound(c.cell);
    const double k = configuredCouplingGain(c, b);
    {
        const QSignalBlocker block(m_period);
        m_period->setValue(c.stepPeriodS);
    }
    {
        const QSignalBlocker block(m_k);
        m_k->setValue(k);
    }
    m_bound->setBound(b);
    m_bound->setGain(k);
}

}  // namespace hexafly
