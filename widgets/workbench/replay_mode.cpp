#include "widgets/workbench/replay_mode.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QToolBar>

#include "lab/result_folder.h"
#include "lab/studies/study.h"
#include "widgets/workbench/compare_panel.h"
#include "widgets/workbench/timeline_bar.h"

namespace hexafly {

namespace {
// A study folder opens its first finished run's recording (the study is then compared).
std::filesystem::path recordingToOpen(const std::filesystem::path& p) {
    if (!std::filesystem::exists(p / "study.json"))
        return p;
    const StudyDefinition def = readStudyPlan(p).definition;
    for (std::size_t k = 0; k < def.runCount(); ++k) {
        const std::filesystem::path run = p / def.runFolder(k);
        std::error_code ec;
        for (const auto& e : std::filesystem::directory_iterator(run, ec))
            if (e.path().extension() == ".hxrec")
                return e.path();
    }
    throw RecordingFileError(p.string() + ": no run of the study has a recording yet");
}
}  // namespace

ReplayMode::ReplayMode(QMainWindow* window)
    : m_timeline(new TimelineBar), m_bar(new QToolBar("Timeline", window)), m_compare(new ComparePanel),
      m_compareDock(new QDockWidget("Compare", window)) {
    m_timeline->onSeek = [this](std::size_t f) {
        if (m_replay && onFrame)
            onFrame(f);
    };
    m_timeline->onLeave = [this] {
        if (onLeave)
            onLeave();
    };
    m_bar->setObjectName("timelineToolbar");
    m_bar->setMovable(false);
    m_bar->addWidget(m_timeline);
    window->addToolBar(Qt::BottomToolBarArea, m_bar);
    m_bar->hide();
    m_compareDock->setObjectName("compareDock");
    m_compareDock->setWidget(m_compare);
    window->addDockWidget(Qt::RightDockWidgetArea, m_compareDock);
    // A tab of the plots' group, not a third row under them: its three plots stacked there left
    // them unreadable, and the window taller than a 800-px screen.
    if (auto* cnn = window->findChild<QDockWidget*>("cnnDock"))
        window->tabifyDockWidget(cnn, m_compareDock);
    m_compareDock->hide();
}

ReplayMode::~ReplayMode() = default;

ReplayMode::Loaded ReplayMode::load(const std::filesystem::path& given) {
    Loaded l{Recording::open(recordingToOpen(given)), given, std::nullopt};
    l.recording.requireFrames();
    std::error_code ec;
    l.writer = FolderLock::holder(std::filesystem::is_directory(given, ec) ? given : given.parent_path());
    return l;
}

void ReplayMode::show(Loaded loaded, double atS) {
    const std::filesystem::path given = loaded.given;
    m_writer = loaded.writer;
    m_replay = std::make_unique<Replay>(std::move(loaded.recording));
    const Recording& r = m_replay->recording();
    if (onEnter)
        onEnter(r);
    std::vector<double> times(r.frames());
    for (std::size_t f = 0; f < times.size(); ++f)
        times[f] = r.time(f);
    m_bar->show();
    m_compare->clear();
    m_compare->addRecording(r);
    if (std::filesystem::exists(given / "study.json"))
        m_compare->addStudy(given);
    m_compareDock->show();
    m_compareDock->raise();
    const std::size_t start = atS < 0 ? r.frames() - 1 : r.frameAt(atS);
    m_timeline->setTimeline(std::move(times), r.events(), QString::fromStdString(r.title()), start);
}

void ReplayMode::close() {
    m_replay.reset();
    m_bar->hide();
    m_compare->clear();
    m_compareDock->hide();
}

namespace {
void requireReplay(bool replaying) {
    if (!replaying)
        throw std::runtime_error("open a recording first (File ▸ Open recording…): runs are compared with the one "
                                 "replayed");
}
}  // namespace

void ReplayMode::compareWith(const std::filesystem::path& p) {
    requireReplay(m_replay != nullptr);
    if (!std::filesystem::exists(p / "study.json")) {
        compareWith(Recording::open(p));
        return;
    }
    if (m_compare->addStudy(p) == 0)
        throw RecordingFileError(p.string() + ": the study has no finished run to draw");
    m_compareDock->show();
    m_compareDock->raise();
}

void ReplayMode::compareWith(const Recording& r) {
    requireReplay(m_replay != nullptr);
    m_compare->addRecording(r);
    m_compareDock->show();
    m_compareDock->raise();
}

void ReplayMode::showTime(double t) {
    if (m_compareDock->isVisible())
        m_compare->setTime(t);
}

}  // namespace hexafly
