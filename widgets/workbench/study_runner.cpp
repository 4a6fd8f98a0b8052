#include "widgets/workbench/study_runner.h"

#include <chrono>
#include <stdexcept>

#include <QCoreApplication>
#include <QMetaObject>

#include "core/io/output_dir.h"
#include "lab/result_folder.h"
#include "physics/ode_runtime.h"

namespace hexafly {

namespace {

// The study's progress (runs done of all), handed to a callback with the time so far.
class StatusSink : public ProgressSink {
public:
    explicit StatusSink(std::function<void(const StudyRunner::Status&)> to) : m_to(std::move(to)) {}
    void begin(const std::string&, double total, const std::string&) override {
        m_total = int(total);
        m_start = std::chrono::steady_clock::now();
        send(0);
    }
    void update(double, double done) override { send(int(done)); }
    void end() override {}

private:
    void send(int done) {
        StudyRunner::Status s;
        s.done = done;
        s.total = m_total;
        s.elapsedS = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
        m_to(s);
    }
    std::function<void(const StudyRunner::Status&)> m_to;
    int m_total = 0;
    std::chrono::steady_clock::time_point m_start;
};

}  // namespace

StudyRunner::StudyRunner(QObject* context) : m_context(context) {}

StudyRunner::~StudyRunner() {
    m_cancel = true;
    if (m_thread.joinable())
        m_thread.join();
}

void StudyRunner::post(std::function<void()> f) {
    QPointer<QObject> context = m_context;
    QMetaObject::invokeMethod(
        context ? static_cast<QObject*>(context) : qApp,
        [context, f = std::move(f)] {
            if (context)
                f();
        },
        Qt::QueuedConnection);
}

void StudyRunner::start(const StudyDefinition& def, const std::filesystem::path& dir, int threads) {
    if (m_running)
        throw std::logic_error("a study is under way: cancel it or wait for it to end");
    if (m_thread.joinable())
        m_thread.join();
    auto out = std::make_shared<OutputDir>();
    std::shared_ptr<FolderLock> lock = claimResultFolder(dir, *out, false);  // (throws: nothing started)
    m_folder = out->path();
    m_cancel = false;
    m_running = true;
    m_thread = std::thread([this, def, out, lock, threads] {
        std::string error;
        bool cancelled = false;
        try {
            ensureOdeForThisThread();
            StatusSink sink([this](const Status& s) {
                post([this, s] {
                    if (onProgress)
                        onProgress(s);
                });
            });
            runStudy(def, out->path(), threads, Shard{}, sink, {}, false, &m_cancel);
        } catch (const StudyCancelled&) {
            cancelled = true;
        } catch (const std::exception& e) {
            error = e.what();
        }
        m_running = false;
        post([this, error, cancelled] {
            if (onFinished)
                onFinished(error, cancelled);
        });
    });
}

void StudyRunner::cancel() {
    m_cancel = true;
}

}  // namespace hexafly
