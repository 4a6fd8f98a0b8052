// The workbench left running, and a seeded monkey let loose on it (run under xvfb-run):
//   xvfb-run -a -s "-screen 0 1280x800x24" build/tests/hexafly_gui_soak soak 3600 OUT.csv
//     fastest rate, every plot tiled at 1280x800; every minute: resident memory, simulated
//     steps per wall second, frames drawn.
//   xvfb-run -a -s "-screen 0 1280x800x24" build/tests/hexafly_gui_soak monkey 600 SEED
//     random clicks on buttons, menu actions, slider drags, spin-box and combo changes, dock
//     moves, scenario and Motor Map loads through the file dialogs; every 50 ms a zero-delay
//     timer measures how long a posted event waits. A watchdog thread aborts on a hang (the
//     GUI thread silent for 10 s). Exit 0 when the program survived and no event waited more
//     than MAX_WAIT_MS (default 100), 1 otherwise (each longer wait is printed with the
//     action before it). The suite runs it for 20 s (tests/CMakeLists.txt, label gl). SEED 0
//     takes no action: the running workbench alone, the baseline for the waits and for the
//     relayouts of top-level windows the summary counts.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <random>
#include <thread>
#include <time.h>

#include <QAbstractButton>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QPointer>
#include <QMenuBar>
#include <QMessageBox>
#include <QSpinBox>
#include <QStatusBar>
#include <QTimer>

#include "lab/runners/learning_experiments.h"
#include "widgets/scene/gl_format.h"
#include "widgets/scene/osg_view_widget.h"
#include "widgets/workbench/main_window.h"

using namespace hexafly;

namespace {
double residentMb() {
    std::ifstream f("/proc/self/status");
    for (std::string line; std::getline(f, line);)
        if (line.rfind("VmRSS:", 0) == 0)
            return std::stod(line.substr(6)) / 1024.0;
    return 0;
}

template <class T> T* pick(std::mt19937_64& rng, const QList<T*>& all) {
    QList<T*> usable;
    for (T* w : all)
        if (w->isVisible() && w->isEnabled())
            usable.push_back(w);
    if (usable.empty())
        return nullptr;
    return usable[int(rng() % std::uint64_t(usable.size()))];
}

// Answers a modal dialog the way a user would: a file dialog gets a file of its kind (or is
// cancelled), a message box is closed, a popup menu dismissed.
void answerModal(std::mt19937_64& rng, const QString& scratch) {
    if (QWidget* popup = QApplication::activePopupWidget()) {  // a button's menu: dismissed
        if (std::getenv("HEXAFLY_MONKEY_DEBUG"))
            std::fprintf(stderr, "popup: %s\n", popup->metaObject()->className());
        popup->close();
        return;
    }
    QWidget* m = QApplication::activeModalWidget();
    if (!m)
        return;
    if (std::getenv("HEXAFLY_MONKEY_DEBUG"))
        std::fprintf(stderr, "modal: %s '%s'\n", m->metaObject()->className(), qPrintable(m->windowTitle()));
    auto* fd = qobject_cast<QFileDialog*>(m);
    if (std::getenv("HEXAFLY_MONKEY_DEBUG"))
        std::fprintf(stderr, "modal %s '%s'\n", m->metaObject()->className(), qPrintable(m->windowTitle()));
    // A dialog answered three times and still open (a folder dialog can take "accept" as
    // "open this folder") is cancelled.
    const int tries = m->property("monkeyTries").toInt();
    m->setProperty("monkeyTries", tries + 1);
    if (!fd || tries >= 2 || rng() % 4 == 0) {  // (a question such as "replace the file?" ignores close())
        QPointer<QWidget> later(m);
        QTimer::singleShot(0, [later] {
            if (!later)
                return;
            if (auto* d = qobject_cast<QDialog*>(later.data()))
                d->reject();
            else
                later->close();
        });
        return;
    }
    // Opening reads a file of the tree (a scenario, a map); saving writes to the scratch folder
    // only (File > Save as scenario had saved into resources/scenarios).
    const bool saving = fd->acceptMode() == QFileDialog::AcceptSave;
    const QString title = saving ? QString() : fd->windowTitle();
    const QString src = QStringLiteral(HEXAFLY_SOURCE_DIR);
    QStringList files;
    if (title.contains("scenario", Qt::CaseInsensitive))
        files = QDir(src + "/resources/scenarios").entryList({"*.json"});
    else if (title.contains("Load Motor Map"))
        files = QDir(src + "/tests/fuzz/corpus/motor_map").entryList({"*.json"});
    QString chosen;
    if (title.contains("scenario", Qt::CaseInsensitive) && !files.empty())
        chosen = src + "/resources/scenarios/" + files[int(rng() % std::uint64_t(files.size()))];
    else if (title.contains("Load Motor Map") && !files.empty())
        chosen = src + "/tests/fuzz/corpus/motor_map/" + files[int(rng() % std::uint64_t(files.size()))];
    else
        chosen = scratch + "/out" + QString::number(rng() % 5);  // saves and exports
    if (fd->fileMode() == QFileDialog::Directory)
        QDir().mkpath(chosen);
    else if (fd->acceptMode() == QFileDialog::AcceptSave)
        chosen += ".json";
    fd->selectFile(chosen);
    if (std::getenv("HEXAFLY_MONKEY_DEBUG"))
        std::fprintf(stderr, "  answering with %s\n", qPrintable(chosen));
    // Accepting may open a dialog of its own ("replace the file?", "could not write"): posted, so
    // that its event loop does not run inside this timer's slot (Qt does not re-enter a timer's
    // slot, and the dialog would never be answered).
    QPointer<QFileDialog> later(fd);
    QTimer::singleShot(0, [later] {
        if (later)
            static_cast<QDialog*>(later.data())->accept();  // (QFileDialog's override is protected)
    });
}

QString g_lastAction;  // what the monkey did last (named next to a long wait)

// Times every event the interface thread delivers (nested ones too: a dialog's event loop runs
// inside the delivery that opened it) and keeps those over 20 ms, so that a long wait can say
// what the thread was doing meanwhile.
class TimedApplication : public QApplication {
public:
    using QApplication::QApplication;
    struct Slow {
        qint64 endNs;
        double ms;
        QString what;
    };
    bool notify(QObject* receiver, QEvent* e) override {
        if (!m_clock.isValid())
            return QApplication::notify(receiver, e);
        const int depth = m_depth++;  // > 0: delivered inside another delivery (a dialog's event loop)
        // What the receiver is, read before the delivery: the delivery may delete it (a
        // dialog's deferred delete), and nothing may touch it after that.
        const QPointer<QObject> alive(receiver);
        const char* className = receiver->metaObject()->className();
        const int type = int(e->type());
        const bool topLevelRelayout = e->type() == QEvent::LayoutRequest && receiver->isWidgetType() &&
                                      static_cast<QWidget*>(receiver)->isWindow();
        const qint64 t0 = m_clock.nsecsElapsed();
        const bool r = QApplication::notify(receiver, e);
        const qint64 t1 = m_clock.nsecsElapsed();
        --m_depth;
        if (topLevelRelayout) {  // a top-level window relaid out
            ++m_relayouts;
            m_relayoutMs += double(t1 - t0) * 1e-6;
        }
        if (t1 - t0 > 20000000) {
            const QString name = alive ? alive->objectName() : QString("(deleted)");
            m_slow.push_back({t1, double(t1 - t0) * 1e-6,
                              QString("%1%2 event %3%4")
                                  .arg(className)
                                  .arg(name.isEmpty() ? QString() : " '" + name + "'")
                                  .arg(type)
                                  .arg(depth > 0 ? QString(" (nested %1)").arg(depth) : QString())});
            if (m_slow.size() > 64)
                m_slow.erase(m_slow.begin());
        }
        return r;
    }
    void startClock() { m_clock.start(); }
    /// Layout requests delivered to top-level windows since the clock started, and their time.
    long long relayouts() const { return m_relayouts; }
    double relayoutMs() const { return m_relayoutMs; }
    qint64 nowNs() const { return m_clock.nsecsElapsed(); }
    /// The slow deliveries that ended after fromNs, longest first, as text.
    QString slowSince(qint64 fromNs) const {
        std::vector<Slow> in;
        for (const Slow& s : m_slow)
            if (s.endNs >= fromNs)
                in.push_back(s);
        std::sort(in.begin(), in.end(), [](const Slow& a, const Slow& b) { return a.ms > b.ms; });
        QStringList out;
        for (std::size_t k = 0; k < in.size() && k < 4; ++k)
            out << QString("%1 %2 ms").arg(in[k].what).arg(in[k].ms, 0, 'f', 1);
        return out.isEmpty() ? QString("none over 20 ms") : out.join("; ");
    }

private:
    QElapsedTimer m_clock;
    int m_depth = 0;
    std::vector<Slow> m_slow;
    long long m_relayouts = 0;
    double m_relayoutMs = 0;
};

TimedApplication* timedApp() {
    return static_cast<TimedApplication*>(QCoreApplication::instance());
}

void monkeyStep(std::mt19937_64& rng, MainWindow& w) {
    const auto kind = rng() % 8;
    if (std::getenv("HEXAFLY_MONKEY_DEBUG"))
        std::fprintf(stderr, "action kind %d\n", int(kind));
    switch (kind) {
    case 0:
        if (auto* b = pick(rng, w.findChildren<QAbstractButton*>())) {
            g_lastAction = "button '" + b->text() + "'";
            if (std::getenv("HEXAFLY_MONKEY_DEBUG"))
                std::fprintf(stderr, "  button '%s' %s\n", qPrintable(b->text()), b->metaObject()->className());
            b->click();
        }
        break;
    case 1: {
        QList<QAction*> acts;
        for (QAction* a : w.findChildren<QAction*>())
            if (!a->text().contains("Quit") && !a->isSeparator() && a->menu() == nullptr)
                acts.push_back(a);
        if (!acts.empty()) {
            QAction* a = acts[int(rng() % std::uint64_t(acts.size()))];
            g_lastAction = "menu action '" + a->text() + "'";
            if (std::getenv("HEXAFLY_MONKEY_DEBUG"))
                std::fprintf(stderr, "  action '%s'\n", qPrintable(a->text()));
            a->trigger();
        }
        break;
    }
    case 2:
    case 3:
        if (auto* s = pick(rng, w.findChildren<QAbstractSlider*>())) {
            const int target = s->minimum() + int(rng() % std::uint64_t(s->maximum() - s->minimum() + 1));
            g_lastAction = "slider " + s->objectName() + " drag";
            s->setSliderDown(true);
            for (int k = 1; k <= 4; ++k)  // a drag: several moves, then the release
                s->setSliderPosition(s->value() + (target - s->value()) * k / 4);
            s->setSliderDown(false);
        }
        break;
    case 4:
        if (auto* s = pick(rng, w.findChildren<QDoubleSpinBox*>()))
            s->setValue(s->minimum() + (s->maximum() - s->minimum()) * double(rng() % 1001) / 1000.0);
        else if (auto* i = pick(rng, w.findChildren<QSpinBox*>()))
            i->setValue(i->minimum() + int(rng() % std::uint64_t(i->maximum() - i->minimum() + 1)));
        break;
    case 5:
        if (auto* c = pick(rng, w.findChildren<QComboBox*>()); c && c->count() > 0)
            c->setCurrentIndex(int(rng() % std::uint64_t(c->count())));
        break;
    case 6:
        if (auto* d = pick(rng, w.findChildren<QDockWidget*>())) {
            g_lastAction = "dock '" + d->windowTitle() + "' moved";
            if (rng() % 3 == 0)
                d->setFloating(!d->isFloating());
            else
                w.addDockWidget(rng() % 2 ? Qt::LeftDockWidgetArea : Qt::RightDockWidgetArea, d);
        }
        break;
    case 7:
        if (rng() % 4 == 0) {
            const QString dir(HEXAFLY_SOURCE_DIR "/resources/scenarios/");
            const QStringList s = QDir(dir).entryList({"*.json"});
            if (!s.empty()) {
                const QString f = s[int(rng() % std::uint64_t(s.size()))];
                g_lastAction = "scenario " + f + " opened";
                w.openScenarioFile(dir + f);
            }
        }
        break;
    }
}

int monkey(MainWindow& w, int seconds, std::uint64_t seed, double maxWaitMs) {
    std::mt19937_64 rng(seed), answers(seed ^ 0x5bd1e995ull);  // actions; dialog answers
    const QString scratch = QDir::tempPath() + "/hexafly_monkey_" + QString::number(QApplication::applicationPid());
    QDir().mkpath(scratch);
    // What the window writes into a default folder of its own (a study run from its dialog:
    // results/study-...) lands in the scratch folder, not where the test was started.
    const QString startedIn = QDir::currentPath();
    QDir::setCurrent(scratch);
    std::atomic<std::int64_t> heartbeat{0};
    std::atomic<bool> done{false};
    QElapsedTimer clock;
    clock.start();
    std::thread watchdog([&] {
        while (!done) {
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
            if (clock.elapsed() - heartbeat.load() > 10000) {
                std::fprintf(stderr, "monkey: the GUI thread has not answered for 10 s: a hang\n");
                std::_Exit(2);
            }
        }
    });
    std::vector<double> waits;
    QTimer probe;
    probe.setObjectName("monkeyProbe");
    probe.setInterval(50);
    timedApp()->startClock();
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 posted = clock.nsecsElapsed(), postedApp = timedApp()->nowNs();
        QTimer::singleShot(0, [&, posted, postedApp] {
            waits.push_back(double(clock.nsecsElapsed() - posted) * 1e-6);
            if (waits.back() > maxWaitMs)
                std::printf("monkey: an event waited %.0f ms at t = %.1f s, after: %s; meanwhile: %s\n", waits.back(),
                            double(clock.elapsed()) * 1e-3, qPrintable(g_lastAction),
                            qPrintable(timedApp()->slowSince(postedApp)));
            heartbeat = clock.elapsed();
        });
    });
    QTimer act;
    act.setObjectName("monkeyAction");
    act.setInterval(40);
    std::int64_t actions = 0;
    qint64 longest = 0;  // ms, the longest action (a dialog's time included)
    bool busy = false;
    QObject::connect(&act, &QTimer::timeout, [&] {
        heartbeat = clock.elapsed();
        answerModal(answers, scratch);
        // One action at a time: while an action waits in a dialog's event loop, this timer
        // still fires inside it, but only answers the dialog (as a user could only do).
        if (busy || QApplication::activeModalWidget() || seed == 0)  // seed 0: no action, the idle baseline
            return;
        busy = true;
        for (QWidget* t : QApplication::topLevelWidgets())  // non-modal error boxes
            if (t != &w && qobject_cast<QMessageBox*>(t) && t->isVisible() && rng() % 2)
                t->close();
        const qint64 started = clock.elapsed();
        monkeyStep(rng, w);
        if (std::getenv("HEXAFLY_MONKEY_DEBUG"))
            std::fprintf(stderr, "  done after %lld ms\n", static_cast<long long>(clock.elapsed() - started));
        if (clock.elapsed() - started > 1000)
            std::printf("monkey: %s took %.1f s (in a dialog, or its own event loop)\n", qPrintable(g_lastAction),
                        double(clock.elapsed() - started) * 1e-3);
        longest = std::max(longest, clock.elapsed() - started);
        ++actions;
        busy = false;
    });
    QTimer modal;  // answers dialogs opened inside the action (their own event loop runs it)
    modal.setObjectName("monkeyDialogs");
    modal.setInterval(150);
    QObject::connect(&modal, &QTimer::timeout, [&] { answerModal(answers, scratch); });
    probe.start();
    act.start();
    modal.start();
    QTimer::singleShot(seconds * 1000, [&] { QApplication::quit(); });
    QApplication::exec();
    done = true;
    watchdog.join();
    std::sort(waits.begin(), waits.end());
    const double p50 = waits.empty() ? 0 : waits[waits.size() / 2];
    const double p99 = waits.empty() ? 0 : waits[std::size_t(0.99 * double(waits.size() - 1))];
    const double worst = waits.empty() ? 0 : waits.back();
    const auto over = std::count_if(waits.begin(), waits.end(), [&](double x) { return x > maxWaitMs; });
    std::printf(
        "monkey: seed %llu, %d s, %lld actions, %zu probes: event wait median %.1f ms, p99 %.1f ms, max %.1f ms, "
        "%lld over %.0f ms; longest action %lld ms; worker errors reported %llu; resident %.1f MB; "
        "top-level relayouts %lld (%.1f ms in all)\n",
        static_cast<unsigned long long>(seed), seconds, static_cast<long long>(actions), waits.size(), p50, p99, worst,
        static_cast<long long>(over), maxWaitMs, static_cast<long long>(longest),
        static_cast<unsigned long long>(w.worker().errorCount()), residentMb(), timedApp()->relayouts(),
        timedApp()->relayoutMs());
    QDir::setCurrent(startedIn);
    QDir(scratch).removeRecursively();
    return over == 0 ? 0 : 1;
}

double cpuSeconds(clockid_t clock) {
    timespec t{};
    clock_gettime(clock, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Every minute: memory, simulated time, steps and frames per wall second, and where the time
// went: the worker thread's CPU share and its steps per CPU second (a simulation that got
// dearer per step lowers the second; a worker that got less of the machine, the first), the
// contacts per step, the interface thread's and the whole process's CPU share.
int soak(MainWindow& w, int seconds, const char* csvPath) {
    w.worker().setRate(0.0);
    w.arrangePlots(true);
    std::FILE* csv = std::fopen(csvPath, "w");
    if (!csv) {
        std::fprintf(stderr, "cannot write %s\n", csvPath);
        return 2;
    }
    std::fprintf(csv, "wall_s,rss_mb,sim_s,steps_per_s,frames_per_s,worker_cpu_share,steps_per_worker_cpu_s,"
                      "step_wall_us,contacts_per_step,gui_cpu_share,process_cpu_share\n");
    QElapsedTimer clock;
    clock.start();
    SimSnapshot snap;
    std::uint64_t seen = 0;
    double lastT = 0, lastWall = 0;
    std::uint64_t lastFrames = 0;
    WorkerLoad last = w.worker().load();
    double lastGui = cpuSeconds(CLOCK_THREAD_CPUTIME_ID), lastProcess = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID);
    QTimer sample;
    sample.setInterval(60000);
    QObject::connect(&sample, &QTimer::timeout, [&] {
        w.worker().takeSnapshot(&snap, &seen);
        const WorkerLoad now = w.worker().load();
        const double gui = cpuSeconds(CLOCK_THREAD_CPUTIME_ID), process = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID);
        const double wall = double(clock.elapsed()) * 1e-3, span = wall - lastWall, dt = snap.time - lastT;
        const std::uint64_t frames = w.framesDrawn();
        const double steps = double(now.steps - last.steps), cpu = now.cpuSeconds - last.cpuSeconds;
        std::fprintf(csv, "%.1f,%.2f,%.2f,%.1f,%.1f,%.3f,%.1f,%.1f,%.2f,%.3f,%.3f\n", wall, residentMb(), snap.time,
                     dt / span / w.worker().config().world.dt, double(frames - lastFrames) / span, cpu / span,
                     cpu > 0 ? steps / cpu : 0.0, steps > 0 ? 1e6 * (now.stepSeconds - last.stepSeconds) / steps : 0.0,
                     steps > 0 ? double(now.contactSum - last.contactSum) / steps : 0.0, (gui - lastGui) / span,
                     (process - lastProcess) / span);
        std::fflush(csv);
        lastT = snap.time;
        lastWall = wall;
        lastFrames = frames;
        last = now;
        lastGui = gui;
        lastProcess = process;
    });
    sample.start();
    QTimer::singleShot(seconds * 1000, [&] { QApplication::quit(); });
    QApplication::exec();
    std::fclose(csv);
    std::printf("soak: %d s, simulated %.0f s, worker errors %llu\n", seconds, snap.time,
                static_cast<unsigned long long>(w.worker().errorCount()));
    return 0;
}
}  // namespace

int main(int argc, char** argv) {
    useCompatibilityGlFormat();
    TimedApplication app(argc, argv);
    const std::string mode = argc > 1 ? argv[1] : "";
    if (argc < 4 || argc > 5 || (mode != "soak" && mode != "monkey" && mode != "shot")) {
        std::fprintf(stderr, "usage: hexafly_gui_soak soak SECONDS OUT.csv | monkey SECONDS SEED [MAX_WAIT_MS] | "
                             "shot SECONDS OUT.png\n");
        return 2;
    }
    // HEXAFLY_SOAK_NO_GL: the window without its 3D view (a placeholder label), so that no
    // OpenGL runs in the process at all (HEXAFLY_GL_VIEW=widget: the view as a QOpenGLWidget).
    MainWindow w(learningSimulationConfig(), 1, std::getenv("HEXAFLY_SOAK_NO_GL") == nullptr);
    w.resize(1280, 800);
    w.show();
    const int seconds = std::atoi(argv[2]);
    if (mode == "shot") {  // the window as a user sees it after SECONDS of running (README screenshots)
        if (const char* k = std::getenv("HEXAFLY_SHOT_K"))  // a coupling gain typed into its control
            if (auto* spin = w.findChild<QDoubleSpinBox*>("k"))
                spin->setValue(std::atof(k));
        if (std::getenv("HEXAFLY_SHOT_OVERLAYS"))  // every overlay of the 3D view on
            for (int o = 0; o < kOverlayCount; ++o)
                if (auto* a = w.findChild<QAction*>(QString("overlay%1").arg(o)))
                    a->setChecked(true);
        if (const char* msg = std::getenv("HEXAFLY_SHOT_MESSAGE"))  // a transient status-bar message, after 1 s
            QTimer::singleShot(1000, &w,
                               [&w, text = QString::fromLocal8Bit(msg)] { w.statusBar()->showMessage(text); });
        if (std::getenv("HEXAFLY_SHOT_TILED"))  // View > Tile every plot
            w.arrangePlots(true);
        if (const char* rate = std::getenv("HEXAFLY_SHOT_RATE"))  // simulated per wall second (0: fastest)
            w.worker().setRate(std::atof(rate));
        if (const char* sc = std::getenv("HEXAFLY_SHOT_SCENARIO"))  // a scenario file, opened at once
            w.openScenarioFile(QString::fromLocal8Bit(sc));
        if (const char* rec = std::getenv("HEXAFLY_SHOT_OPEN")) {  // a recording, at HEXAFLY_SHOT_AT s
            const char* at = std::getenv("HEXAFLY_SHOT_AT");
            w.openRecording(QString::fromLocal8Bit(rec), at ? std::atof(at) : -1.0);
            if (const char* others = std::getenv("HEXAFLY_SHOT_COMPARE"))  // colon-separated runs
                for (const QString& o : QString::fromLocal8Bit(others).split(':', Qt::SkipEmptyParts))
                    w.compareWith(o);
        }
        QTimer::singleShot(seconds * 1000, [&] {
            const bool ok = grabWithView(w, w.view()).save(QString::fromLocal8Bit(argv[3]));
            QApplication::exit(ok ? 0 : 1);
        });
        return QApplication::exec();
    }
    if (mode == "soak")
        return soak(w, seconds, argv[3]);
    return monkey(w, seconds, std::strtoull(argv[3], nullptr, 10), argc == 5 ? std::atof(argv[4]) : 100.0);
}
