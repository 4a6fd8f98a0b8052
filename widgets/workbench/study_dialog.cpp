#include "widgets/workbench/study_dialog.h"

#include <cmath>
#include <thread>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "core/io/output_dir.h"
#include "lab/registry/registry.h"
#include "widgets/workbench/study_runner.h"

namespace hexafly {

namespace {

constexpr ExperimentKind kKinds[] = {ExperimentKind::Learn, ExperimentKind::Track, ExperimentKind::Generalize,
                                     ExperimentKind::Walk, ExperimentKind::Gaits};

QString timeText(double s) {
    if (s < 0)
        return "…";
    const int m = int(s / 60);
    return m > 0 ? QString("%1 min %2 s").arg(m).arg(int(std::fmod(s, 60.0))) : QString("%1 s").arg(int(s));
}

}  // namespace

StudyDialog::StudyDialog(std::function<Values()> base, QWidget* parent)
    : QDialog(parent), m_base(std::move(base)), m_runner(std::make_unique<StudyRunner>(this)) {
    setObjectName("studyDialog");
    setWindowTitle("Run study");
    auto* form = new QFormLayout;
    m_experiment = new QComboBox;
    m_experiment->setObjectName("studyExperiment");
    for (ExperimentKind k : kKinds)
        m_experiment->addItem(experimentName(k));
    form->addRow("experiment", m_experiment);
    m_seeds = new QLineEdit("1-5");
    m_seeds->setObjectName("studySeeds");
    m_seeds->setToolTip("as --seeds: 1-20, 3,5,9 or 1-5,11");
    form->addRow("seeds", m_seeds);
    for (int i = 0; i < 2; ++i) {
        m_param[i] = new QComboBox;
        m_param[i]->setObjectName(QString("studyParam%1").arg(i));
        m_param[i]->addItem("");  // (none)
        for (const ExperimentParam& p : experimentParams())
            if (p.info.name != "seed")
                m_param[i]->addItem(QString::fromStdString(p.info.name));
        m_values[i] = new QLineEdit;
        m_values[i]->setObjectName(QString("studyValues%1").arg(i));
        m_values[i]->setPlaceholderText("values, as --vary writes them: 0.8,1.0");
        auto* row = new QHBoxLayout;
        row->addWidget(m_param[i], 1);
        row->addWidget(m_values[i], 1);
        form->addRow(QString("vary %1").arg(i + 1), row);
    }
    m_threads = new QSpinBox;
    m_threads->setObjectName("studyThreads");
    m_threads->setRange(1, 256);
    m_threads->setValue(int(std::max(1u, std::thread::hardware_concurrency())));
    form->addRow("threads", m_threads);
    m_folder = new QLineEdit(QString::fromStdString(OutputDir::defaultFor("study-learn").string()));
    m_folder->setObjectName("studyFolder");
    auto* browse = new QPushButton("Browse…");
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, "Study folder");
        if (!d.isEmpty())
            m_folder->setText(d);
    });
    auto* folderRow = new QHBoxLayout;
    folderRow->addWidget(m_folder, 1);
    folderRow->addWidget(browse);
    form->addRow("folder", folderRow);
    connect(m_experiment, &QComboBox::currentTextChanged, this, [this](const QString& e) {
        if (!running())
            m_folder->setText(QString::fromStdString(OutputDir::defaultFor("study-" + e.toStdString()).string()));
    });
    m_bar = new QProgressBar;
    m_bar->setObjectName("studyProgress");
    m_bar->setRange(0, 1);
    m_bar->setValue(0);
    m_status = new QLabel("The Parameters' settings are the study's base (those that apply to the experiment).");
    m_status->setObjectName("studyStatus");
    m_status->setWordWrap(true);
    auto* buttons = new QDialogButtonBox;
    m_run = buttons->addButton("Run", QDialogButtonBox::AcceptRole);
    m_run->setObjectName("studyRun");
    m_cancel = buttons->addButton("Cancel study", QDialogButtonBox::RejectRole);
    m_cancel->setObjectName("studyCancel");
    m_cancel->setEnabled(false);
    auto* close = buttons->addButton(QDialogButtonBox::Close);
    connect(m_run, &QPushButton::clicked, this, [this] { run(); });
    connect(m_cancel, &QPushButton::clicked, this, [this] { cancel(); });
    connect(close, &QPushButton::clicked, this, [this] { hide(); });  // (a study under way goes on)
    auto* lay = new QVBoxLayout(this);
    lay->addLayout(form);
    lay->addWidget(m_bar);
    lay->addWidget(m_status);
    lay->addWidget(buttons);
    m_runner->onProgress = [this](const StudyRunner::Status& s) {
        m_bar->setRange(0, std::max(1, s.total));
        m_bar->setValue(s.done);
        m_status->setText(QString("%1 of %2 runs done in %3; about %4 left")
                              .arg(s.done)
                              .arg(s.total)
                              .arg(timeText(s.elapsedS))
                              .arg(timeText(s.remainingS())));
    };
    m_runner->onFinished = [this](const std::string& error, bool cancelled) { ended(error, cancelled); };
}

StudyDialog::~StudyDialog() = default;

StudyDefinition StudyDialog::definition() const {
    StudyDefinition def;
    def.kind = *parseExperimentKind(m_experiment->currentText().toStdString());
    def.seeds = parseSeedList(m_seeds->text().trimmed().toStdString());
    for (const auto& [name, v] : m_base())  // (what applies to the experiment; the seeds are the study's)
        if (const ExperimentParam* p = findExperimentParam(name);
            name != "seed" && p && p->info.name == name && paramAppliesTo(*p, def.kind))
            def.base[name] = v;
    for (int i = 0; i < 2; ++i) {
        const std::string param = m_param[i]->currentText().toStdString();
        if (param.empty())
            continue;
        if (m_values[i]->text().trimmed().isEmpty())
            throw std::invalid_argument("vary " + param + ": give its values (V1,V2,...)");
        def.factors.push_back(parseStudyFactor(param, param, m_values[i]->text().trimmed().toStdString()));
    }
    for (std::size_t k = 0; k < def.runCount(); ++k)  // (every run fits the experiment: ParamError)
        def.runSpec(k);
    return def;
}

bool StudyDialog::run() {
    try {
        m_runner->start(definition(), m_folder->text().trimmed().toStdString(), m_threads->value());
    } catch (const std::exception& e) {
        fail(e.what());
        return false;
    }
    m_run->setEnabled(false);
    m_cancel->setEnabled(true);
    m_status->setStyleSheet("");
    m_status->setText("starting " + QString::fromStdString(m_runner->folder().string()));
    return true;
}

bool StudyDialog::running() const {
    return m_runner->running();
}

void StudyDialog::cancel() {
    m_runner->cancel();
    m_cancel->setEnabled(false);
    m_status->setText("cancelling: the runs under way stop at their next step…");
}

void StudyDialog::fail(const QString& why) {
    m_status->setStyleSheet("color: #b00020");
    m_status->setText(why);
}

void StudyDialog::ended(const std::string& error, bool cancelled) {
    m_run->setEnabled(true);
    m_cancel->setEnabled(false);
    const QString folder = QString::fromStdString(m_runner->folder().string());
    if (!error.empty())
        fail("the study failed: " + QString::fromStdString(error));
    else if (cancelled)
        m_status->setText("cancelled; hexafly --headless --resume " + folder + " finishes it");
    else
        m_status->setText("done: " + folder);
    m_folder->setText(
        QString::fromStdString(OutputDir::defaultFor("study-" + m_experiment->currentText().toStdString()).string()));
    if (onEnded)
        onEnded(folder, error.empty() && !cancelled);
}

}  // namespace hexafly
