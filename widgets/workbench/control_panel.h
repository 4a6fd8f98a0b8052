// The workbench's controls (the Controls dock): gait presets, the phase sliders and per-leg
// lags, the stepping period, the coupling gain k beside its stability bound, the Motor Map's
// mode, reference speed and profile, obstacles, the plots' buffer and the camera. The panel
// owns no simulation: every change a user makes leaves it as one typed intent (onIntent); what
// the simulation does (a scenario opened, the phases the Motor Map imposes) is shown with the
// show* calls, which send nothing.
#pragma once

#include <functional>
#include <variant>
#include <vector>

#include <QScrollArea>

#include "lab/registry/experiment_spec.h"
#include "physics/learning_session.h"

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QSlider;
class QSpinBox;

namespace hexafly {

class StabilityBoundLabel;

/// The reference-speed profiles the panel offers, in its list's order; Scenario (the opened
/// scenario's own profile) is listed only while a scenario with several segments is open.
enum class ProfilePreset { Constant, Track, TestTrajectory, Scenario };

namespace intent {
struct Phases {
    PhasePair phases;
};
struct LegLag {
    LegId leg;
    int degrees;
};
struct StepPeriod {
    double seconds;
};
struct CouplingGain {
    double k;
};
struct Learning {
    LearningSession::Mode mode = LearningSession::Mode::Off;
    double targetBlS = 0;  ///< the slider's reference speed (ProfilePreset::Constant)
    ProfilePreset profile = ProfilePreset::Constant;
};
/// Two boxes in the arena (or none): the simulation is rebuilt.
struct Obstacles {
    bool on;
};
/// A named model (lab/registry/models.h): the simulation and its session are rebuilt with it.
struct Model {
    std::string name;
};
}  // namespace intent

using ControlIntent = std::variant<intent::Phases, intent::LegLag, intent::StepPeriod, intent::CouplingGain,
                                   intent::Learning, intent::Obstacles, intent::Model>;

class ControlPanel : public QScrollArea {
public:
    explicit ControlPanel(const SimulationConfig& config, QWidget* parent = nullptr);
    /// Receives every change the user makes.
    std::function<void(const ControlIntent&)> onIntent;

    PhasePair phases() const;
    double stepPeriodS() const;
    double bufferS() const { return m_bufferS; }
    bool followsRobot() const;
    intent::Learning learning() const;
    /// What sets the phases and how: "Motor Map: learning", ..., or "gait line: on" / "off" for
    /// the baseline that needs no learning (learning.controller=gait_line).
    QString learningModeText() const;
    /// The model the controls were built with (the selector's name).
    std::string modelName() const;
    const StabilityBoundLabel& bound() const { return *m_bound; }
    /// The L shortcut: cycles the Motor Map's mode (the window adds it, so it works anywhere).
    QAction* cycleLearningAction() const { return m_cycle; }
    /// The width that shows every control without scrolling sideways.
    int naturalWidth() const;

    /// Set as a user would: the controls change and their intent is sent.
    void setGait(Gait g);
    void setPhases(PhasePair p);
    void setLearning(LearningSession::Mode mode, double targetBlS);
    void setProfile(ProfilePreset p);

    /// Shown only: the phases the Motor Map imposes (while a slider is not held).
    void showImposedPhases(PhasePair p);
    /// Shown only: phases set elsewhere (the Parameters dock), as if the sliders had set them.
    void showPhases(PhasePair p);
    /// Shown only: a scenario's start phases, Motor Map mode, reference and controller.
    void showSpec(const ExperimentSpec& spec, LearningSession::Mode mode);
    /// Shown only: the period and k a configuration sets, and the bound beside k for its cell.
    void showController(const ControllerConfig& c);

private:
    void buildPhaseRows(QFormLayout* form, const SimulationConfig& config);
    void buildControllerRows(QFormLayout* form, const SimulationConfig& config);
    void buildLearningRows(QFormLayout* form);
    void send(const ControlIntent& i);
    void phasesMoved();
    void showLegLags(PhasePair p);
    void showScenarioProfile(const std::vector<double>& speedsBlS);
    void showPhaseText(const char* what, PhasePair p);

    QSlider *m_phi2 = nullptr, *m_phi3 = nullptr, *m_target = nullptr;
    QLabel *m_phiLabel = nullptr, *m_targetLabel = nullptr;
    QDoubleSpinBox *m_period = nullptr, *m_k = nullptr;
    StabilityBoundLabel* m_bound = nullptr;
    std::vector<std::pair<LegId, QSpinBox*>> m_legLags;
    QComboBox *m_learnMode = nullptr, *m_profile = nullptr, *m_model = nullptr;
    QCheckBox* m_follow = nullptr;
    QAction* m_cycle = nullptr;
    double m_bufferS = 20.0;
    bool m_quiet = false;     ///< set while shown values change: nothing is sent
    bool m_gaitLine = false;  ///< the spec shown sets the phases with the gait line, not a map
};

}  // namespace hexafly
