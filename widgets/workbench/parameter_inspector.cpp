#include "widgets/workbench/parameter_inspector.h"

#include <algorithm>
#include <climits>

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "lab/registry/live_params.h"
#include "lab/registry/registry.h"
#include "lab/registry/scenario.h"

namespace hexafly {

namespace {

constexpr ExperimentKind kKind = ExperimentKind::Learn;

ParameterInspector::Values settingsMap(const ExperimentSpec& s) {
    ParameterInspector::Values out;
    const nlohmann::ordered_json settings = settingsOf(s);  // (items() refers to it: kept alive)
    for (const auto& [k, v] : settings.items())
        out[k] = v;
    return out;
}

ExperimentSpec specOf(const std::string& model, const ParameterInspector::Values& changes) {
    ExperimentSpec s = ExperimentSpec::forKind(kKind);
    ParameterInspector::Values v = changes;
    v["model"] = model;
    applyParams(s, v);
    return s;
}

QString groupOf(const std::string& name) {
    const auto dot = name.find('.');
    return dot == std::string::npos ? QStringLiteral("run") : QString::fromStdString(name.substr(0, dot));
}

QString tooltipOf(const ParamInfo& p, const nlohmann::json& def) {
    QString t = QString::fromStdString(p.name) + "\n" + QString::fromStdString(p.description) +
                "\nrange: " + QString::fromStdString(p.rangeText()) +
                "\ndefault: " + QString::fromStdString(formatParamValue(def));
    if (p.nullable && !p.nullMeaning.empty())
        t += " (null: " + QString::fromStdString(p.nullMeaning) + ")";
    t += paramIsLive(p.name) ? "\napplies at once, to the running simulation"
                             : "\napplies on Apply, which rebuilds the simulation";
    return t;
}

}  // namespace

ParameterInspector::ParameterInspector(QWidget* parent) : QWidget(parent) {
    setObjectName("parameterInspector");
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(4, 4, 4, 4);
    m_search = new QLineEdit(this);
    m_search->setObjectName("parameterSearch");
    m_search->setPlaceholderText("Search parameters (name or description)");
    m_search->setClearButtonEnabled(true);
    connect(m_search, &QLineEdit::textChanged, this, [this](const QString& t) { setFilter(t); });
    lay->addWidget(m_search);
    m_tree = new QTreeWidget(this);
    m_tree->setObjectName("parameterTree");
    m_tree->setColumnCount(4);
    m_tree->setHeaderLabels({"parameter", "value", "unit", ""});
    // (Widths set, not sized to contents, so that the values keep their room: resizeEvent; the
    // tooltip has the whole name and unit. The buttons are short: the dock fits beside the
    // plots at 1280 px.)
    QHeaderView* h = m_tree->header();
    h->setStretchLastSection(false);
    h->setSectionResizeMode(0, QHeaderView::Interactive);
    h->setSectionResizeMode(1, QHeaderView::Stretch);
    h->setSectionResizeMode(2, QHeaderView::Interactive);
    h->setSectionResizeMode(3, QHeaderView::Fixed);
    h->resizeSection(3, 28);
    m_tree->setIndentation(12);
    m_tree->setMinimumWidth(120);
    m_tree->setUniformRowHeights(true);
    lay->addWidget(m_tree, 1);
    m_message = new QLabel(this);
    m_message->setObjectName("parameterMessage");
    m_message->setWordWrap(true);
    m_message->setStyleSheet("color: #b00020");
    m_message->hide();
    lay->addWidget(m_message);
    auto* buttons = new QHBoxLayout;
    m_resetAll = new QPushButton("Reset all", this);
    m_resetAll->setToolTip("Every parameter back to the model's value");
    m_resetAll->setObjectName("parameterResetAll");
    connect(m_resetAll, &QPushButton::clicked, this, [this] { resetAllToDefaults(); });
    m_apply = new QPushButton(this);
    m_apply->setObjectName("parameterApply");
    m_apply->setToolTip("Rebuilds the simulation with every value shown (the parameters that apply live already have)");
    connect(m_apply, &QPushButton::clicked, this, [this] {
        if (!onApply)
            return;
        try {
            onApply();
            m_pending.clear();
            updateApply();
        } catch (const std::exception& e) {
            refused("", e.what());
        }
    });
    buttons->addWidget(m_resetAll);
    buttons->addStretch(1);
    buttons->addWidget(m_apply);
    lay->addLayout(buttons);
    build();
    showSpec(ExperimentSpec::forKind(kKind));
}

void ParameterInspector::resizeEvent(QResizeEvent* e) {
    QWidget::resizeEvent(e);
    // The name gets up to 180 px but no more than 45 % of the tree, the unit 44 px: in the tiled
    // layout's 300-px dock the value keeps about 80 px instead of none.
    const int width = m_tree->viewport()->width();
    m_tree->header()->resizeSection(0, std::clamp(int(0.45 * width), 90, 180));
    m_tree->header()->resizeSection(2, 44);
}

void ParameterInspector::build() {
    std::map<QString, QTreeWidgetItem*> groups;
    for (const ExperimentParam& p : experimentParams()) {
        if (!paramAppliesTo(p, kKind) || p.info.name == "model")  // (the model has its own selector)
            continue;
        const QString g = groupOf(p.info.name);
        QTreeWidgetItem*& group = groups[g];
        if (!group) {
            group = new QTreeWidgetItem(m_tree, {g});
            group->setFirstColumnSpanned(true);
            group->setExpanded(true);
        }
        const std::string& n = p.info.name;
        auto* item = new QTreeWidgetItem(group);
        const auto dot = n.find('.');
        item->setText(0, QString::fromStdString(dot == std::string::npos ? n : n.substr(dot + 1)) +
                             (paramIsLive(n) ? QStringLiteral("  (live)") : QString()));
        item->setData(0, Qt::UserRole, QString::fromStdString(n));
        item->setText(2, QString::fromStdString(p.info.unit));
        Row row;
        row.item = item;
        row.editor = makeEditor(n);
        row.editor->setObjectName(QString::fromStdString("param:" + n));
        m_tree->setItemWidget(item, 1, row.editor);
        row.reset = new QPushButton("↺");
        row.reset->setObjectName(QString::fromStdString("reset:" + n));
        row.reset->setToolTip("Back to the model's value");
        row.reset->setFlat(true);
        row.reset->setMaximumWidth(28);
        connect(row.reset, &QPushButton::clicked, this, [this, n] { resetToDefault(n); });
        m_tree->setItemWidget(item, 3, row.reset);
        m_rows[n] = row;
    }
}

QWidget* ParameterInspector::makeEditor(const std::string& name) {
    const ParamInfo& p = findExperimentParam(name)->info;
    auto edited = [this, name](const nlohmann::json& v) {
        if (!m_showing)
            commit(name, v, nullptr);
    };
    switch (p.type) {
    case ParamType::Bool: {
        auto* c = new QCheckBox;
        connect(c, &QCheckBox::toggled, this, [edited](bool on) { edited(on); });
        return c;
    }
    case ParamType::Choice: {
        auto* c = new QComboBox;
        for (const std::string& s : p.choices)
            c->addItem(QString::fromStdString(s));
        connect(c, QOverload<int>::of(&QComboBox::activated), this,
                [edited, c](int) { edited(c->currentText().toStdString()); });
        return c;
    }
    case ParamType::Integer: {
        if (p.hi > INT_MAX || p.lo < INT_MIN)  // (a seed: past what a spin box holds; the line edit below)
            break;
        auto* s = new QSpinBox;
        s->setRange(int(p.lo), int(p.hi));
        s->setKeyboardTracking(false);
        connect(s, QOverload<int>::of(&QSpinBox::valueChanged), this, [edited](int v) { edited(v); });
        return s;
    }
    default: break;
    }
    // Numbers, lists, files and structured values, as the command line writes them.
    // A value that may be null (the registry says what null means) shows null as an empty field
    // with that meaning greyed in it, and an emptied field is null.
    auto* e = new QLineEdit;
    if (p.nullable && !p.nullMeaning.empty())
        e->setPlaceholderText(QString::fromStdString(p.nullMeaning));
    connect(e, &QLineEdit::editingFinished, this, [this, e, name, &p] {
        if (m_showing || !e->isModified())
            return;
        e->setModified(false);
        try {
            const std::string text = e->text().trimmed().toStdString();
            commit(name, text.empty() && p.nullable ? nlohmann::json() : parseParamText(p, text), nullptr);
        } catch (const std::exception& ex) {
            refused(name, name + ": " + ex.what());
        }
    });
    return e;
}

bool ParameterInspector::commit(const std::string& name, const nlohmann::json& value, std::string* error) {
    const ExperimentParam* p = findExperimentParam(name);
    if (!p || !m_rows.count(name)) {
        refused(name, "no parameter " + name + " in the inspector");
        if (error)
            *error = "no parameter " + name;
        return false;
    }
    Values next = overlayParams(m_changes, {{name, value}});
    try {
        checkParamValue(p->info, value);
        specOf(m_model, next);  // (the cross-field checks: a value may fit alone and not with the rest)
    } catch (const std::exception& e) {
        const auto* pe = dynamic_cast<const ParamError*>(&e);
        const std::string field = pe && !pe->field.empty() ? pe->field : name;
        const std::string why = std::string(e.what()).rfind(field, 0) == 0 ? e.what() : field + ": " + e.what();
        refused(name, why);
        if (error)
            *error = why;
        return false;
    }
    for (auto it = next.begin(); it != next.end();)  // (a value back at the model's is no change)
        it = m_defaults.count(it->first) && m_defaults.at(it->first) == it->second ? next.erase(it) : std::next(it);
    m_changes = std::move(next);
    m_message->hide();
    if (paramIsLive(name)) {
        if (onLiveChange)
            onLiveChange(name, value);
    } else {
        m_pending.insert(name);
    }
    refresh();
    return true;
}

bool ParameterInspector::edit(const std::string& name, const nlohmann::json& value, std::string* error) {
    return commit(name, value, error);
}

void ParameterInspector::showLive(const std::string& name, const nlohmann::json& value) {
    const ExperimentParam* p = findExperimentParam(name);
    if (!p || !m_rows.count(name))
        return;
    Values next = overlayParams(m_changes, {{name, value}});
    try {
        checkParamValue(p->info, value);
        specOf(m_model, next);
    } catch (const std::exception&) {
        return;
    }
    if (m_defaults.count(name) && m_defaults.at(name) == value)
        next.erase(name);
    m_changes = std::move(next);
    refresh();
}

void ParameterInspector::refused(const std::string& name, const std::string& why) {
    m_message->setText(QString::fromStdString(why));
    m_message->show();
    if (m_rows.count(name))
        showValue(name, m_shown[name]);  // (the editor goes back to the value in force)
}

void ParameterInspector::showSpec(const ExperimentSpec& spec) {
    m_model = spec.model;
    m_defaults = settingsMap(specOf(m_model, {}));
    m_changes.clear();
    for (const auto& [k, v] : settingsMap(spec))
        if (k != "model" && m_rows.count(k) && !(m_defaults.count(k) && m_defaults.at(k) == v))
            m_changes[k] = v;
    m_pending.clear();
    m_message->hide();
    refresh();
}

ExperimentSpec ParameterInspector::spec() const {
    return specOf(m_model, m_changes);
}

ParameterInspector::Values ParameterInspector::changed() const {
    Values v = m_changes;
    v["model"] = m_model;
    return v;
}

void ParameterInspector::refresh() {
    m_shown = settingsMap(spec());
    for (const auto& [name, row] : m_rows) {
        const nlohmann::json& v = m_shown[name];
        showValue(name, v);
        const bool differs = !(m_defaults.count(name) && m_defaults.at(name) == v);
        QFont f = row.item->font(0);
        f.setBold(differs);
        row.item->setFont(0, f);
        row.reset->setEnabled(differs);
        const QString tip = tooltipOf(findExperimentParam(name)->info, m_defaults[name]);
        row.item->setToolTip(0, tip);
        row.editor->setToolTip(tip);
    }
    m_resetAll->setEnabled(!m_changes.empty());
    updateApply();
}

void ParameterInspector::showValue(const std::string& name, const nlohmann::json& v) {
    QWidget* w = m_rows.at(name).editor;
    m_showing = true;
    if (auto* c = qobject_cast<QCheckBox*>(w))
        c->setChecked(v.is_boolean() && v.get<bool>());
    else if (auto* c = qobject_cast<QComboBox*>(w))
        c->setCurrentText(v.is_string() ? QString::fromStdString(v.get<std::string>()) : QString());
    else if (auto* s = qobject_cast<QSpinBox*>(w))
        s->setValue(v.is_number() ? v.get<int>() : 0);
    else if (auto* e = qobject_cast<QLineEdit*>(w)) {
        e->setText(v.is_null() && !e->placeholderText().isEmpty() ? QString()
                                                                  : QString::fromStdString(formatParamValue(v)));
        e->setModified(false);
        e->setCursorPosition(0);
    }
    m_showing = false;
}

void ParameterInspector::updateApply() {
    const int n = pendingCount();
    m_apply->setText(n ? QString("Apply %1 change%2").arg(n).arg(n == 1 ? "" : "s") : QString("Apply"));
    m_apply->setEnabled(n > 0);
}

void ParameterInspector::resetToDefault(const std::string& name) {
    if (m_defaults.count(name))
        commit(name, m_defaults.at(name), nullptr);
}

void ParameterInspector::resetAllToDefaults() {
    const Values was = m_changes;
    m_changes.clear();
    for (const auto& [name, v] : was) {
        if (paramIsLive(name)) {
            if (onLiveChange)
                onLiveChange(name, m_defaults[name]);
        } else {
            m_pending.insert(name);
        }
    }
    refresh();
}

void ParameterInspector::setFilter(const QString& text) {
    const QString t = text.trimmed();
    for (int g = 0; g < m_tree->topLevelItemCount(); ++g) {
        QTreeWidgetItem* group = m_tree->topLevelItem(g);
        int shown = 0;
        for (int c = 0; c < group->childCount(); ++c) {
            QTreeWidgetItem* item = group->child(c);
            const std::string name = item->data(0, Qt::UserRole).toString().toStdString();
            const QString desc = QString::fromStdString(findExperimentParam(name)->info.description);
            const bool show = t.isEmpty() || QString::fromStdString(name).contains(t, Qt::CaseInsensitive) ||
                              desc.contains(t, Qt::CaseInsensitive);
            item->setHidden(!show);
            shown += show;
        }
        group->setHidden(shown == 0);
    }
}

int ParameterInspector::visibleCount() const {
    int n = 0;
    for (const auto& [name, row] : m_rows)
        n += !row.item->isHidden() && !row.item->parent()->isHidden();
    return n;
}

}  // namespace hexafly
