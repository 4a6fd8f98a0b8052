// Simulation ▸ Run study…: a study of the Parameters' settings over seeds and up to two varied
// parameters, as `hexafly --headless study EXPERIMENT --seeds A-B --vary NAME=V1,V2` runs it
// (the settings that apply to the experiment are its base). Not modal: the study runs in the
// background (StudyRunner) with its progress and time left shown here, can be cancelled (the
// folder then resumes with --resume), and when it ends the window opens its folder (the first
// run replayed, the study's bands in the Compare dock).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

#include <QDialog>
#include <nlohmann/json.hpp>

#include "lab/studies/study.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace hexafly {

class StudyRunner;

class StudyDialog : public QDialog {
public:
    using Values = std::map<std::string, nlohmann::json>;
    /// base: the settings the study starts from (the Parameters' changes and model), read when
    /// Run is clicked.
    StudyDialog(std::function<Values()> base, QWidget* parent = nullptr);
    ~StudyDialog() override;

    /// The study the fields describe. Throws ParamError or std::invalid_argument with a message
    /// naming the field.
    StudyDefinition definition() const;
    /// Run: the definition, then the study started into the folder field's folder (false, with
    /// the reason shown, when either fails).
    bool run();
    bool running() const;
    void cancel();

    /// The study ended: its folder (finished true: study.csv is written).
    std::function<void(const QString& folder, bool finished)> onEnded;

private:
    void ended(const std::string& error, bool cancelled);
    void fail(const QString& why);

    std::function<Values()> m_base;
    std::unique_ptr<StudyRunner> m_runner;
    QComboBox* m_experiment = nullptr;
    QLineEdit* m_seeds = nullptr;
    QComboBox* m_param[2] = {nullptr, nullptr};
    QLineEdit* m_values[2] = {nullptr, nullptr};
    QSpinBox* m_threads = nullptr;
    QLineEdit* m_folder = nullptr;
    QProgressBar* m_bar = nullptr;
    QLabel* m_status = nullptr;
    QPushButton* m_run = nullptr;
    QPushButton* m_cancel = nullptr;
};

}  // namespace hexafly
