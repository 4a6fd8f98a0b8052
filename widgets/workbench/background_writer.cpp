#include "widgets/workbench/background_writer.h"

#include "widgets/plots/figure_export.h"

namespace hexafly {

void BackgroundWriter::write(const QString& file, std::function<QByteArray()> bytes, QObject* context,
                             std::function<void(const QString&)> done) {
    m_thread.enqueue(context, [file, bytes = std::move(bytes), done = std::move(done)]() -> std::function<void()> {
        QString error;
        try {
            writeFileAtomically(file, bytes());
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        } catch (...) {
            error = file + ": the file could not be made";
        }
        if (!done)
            return {};
        return [done, error] { done(error); };
    });
}

}  // namespace hexafly
