// The Parameters dock: every registry parameter of the workbench's experiment (learn), grouped
// by its dotted prefix and searchable, each with its unit, range, default and description (its
// tooltip), edited with the widget its type calls for. Values that differ from the model's
// defaults are marked and can be reset one by one or all at once. A parameter the running
// simulation takes between two steps (lab/registry/live_params.h) goes to it at once
// (onLiveChange); the others wait for Apply, which rebuilds the simulation (onApply). A value
// the registry refuses is refused in place with its message, and nothing is sent. The
// inspector owns no simulation.
#pragma once

#include <functional>
#include <map>
#include <set>
#include <string>

#include <QWidget>
#include <nlohmann/json.hpp>

#include "lab/registry/experiment_spec.h"

class QLabel;
class QLineEdit;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace hexafly {

class ParameterInspector : public QWidget {
public:
    using Values = std::map<std::string, nlohmann::json>;
    explicit ParameterInspector(QWidget* parent = nullptr);

    /// Shows a spec's settings: the values of its model are the defaults (unmarked), the rest
    /// is marked as changed; nothing is pending. Sends nothing.
    void showSpec(const ExperimentSpec& spec);
    /// The settings shown, checked: the learn spec they make (the model's values under the
    /// changed ones, the registry's order). Throws ParamError.
    ExperimentSpec spec() const;
    /// The values that differ from the model's defaults, and the model (what a scenario saves).
    Values changed() const;
    const std::string& model() const { return m_model; }
    /// Reset-only changes made since the last showSpec/Apply.
    int pendingCount() const { return int(m_pending.size()); }

    /// Sets a value as a user's edit does (the tests' way in): false, with the registry's
    /// message in *error, when it is refused.
    bool edit(const std::string& name, const nlohmann::json& value, std::string* error = nullptr);
    /// A live value set elsewhere (the control panel's sliders): shown as the value in force,
    /// not sent again, nothing pending. A value the registry refuses is ignored.
    void showLive(const std::string& name, const nlohmann::json& value);
    /// Back to the model's default: one parameter, or every one.
    void resetToDefault(const std::string& name);
    void resetAllToDefaults();
    /// Shows only the parameters whose name, description or group contains the text.
    void setFilter(const QString& text);
    /// The rows shown (after the filter), by name.
    int visibleCount() const;

    /// A live parameter was set to a checked value: send it to the simulation.
    std::function<void(const std::string& name, const nlohmann::json& value)> onLiveChange;
    /// Apply was clicked: rebuild the simulation from spec().
    std::function<void()> onApply;

protected:
    void resizeEvent(QResizeEvent* e) override;  // the columns share a narrow dock

private:
    struct Row {
        QTreeWidgetItem* item = nullptr;
        QWidget* editor = nullptr;
        QPushButton* reset = nullptr;
    };
    void build();
    QWidget* makeEditor(const std::string& name);
    /// A user's edit: checked, laid over the changes, the rows refreshed; live ones sent.
    bool commit(const std::string& name, const nlohmann::json& value, std::string* error);
    /// Every row shows what the spec of the changes gives (a gait moves the phases).
    void refresh();
    void showValue(const std::string& name, const nlohmann::json& v);
    void refused(const std::string& name, const std::string& why);
    void updateApply();

    std::string m_model = "hexafly";
    Values m_defaults;                ///< the model's settings
    Values m_changes;                 ///< what the user (or a scenario) set over them
    Values m_shown;                   ///< the settings the rows show
    std::set<std::string> m_pending;  ///< reset-only parameters changed since the last Apply
    std::map<std::string, Row> m_rows;
    QLineEdit* m_search = nullptr;
    QTreeWidget* m_tree = nullptr;
    QLabel* m_message = nullptr;
    QPushButton* m_apply = nullptr;
    QPushButton* m_resetAll = nullptr;
    bool m_showing = false;  ///< filling the editors: their signals are not edits
};

}  // namespace hexafly
