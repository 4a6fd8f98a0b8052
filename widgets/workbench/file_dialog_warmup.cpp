#include "widgets/workbench/file_dialog_warmup.h"

#include <QDir>
#include <QFileDialog>
#include <QGuiApplication>

namespace hexafly {

void warmUpFileDialogs() {
    static bool done = false;
    if (done || QGuiApplication::platformName() == "offscreen")  // (no user waits on an offscreen run)
        return;
    done = true;
    // (Measured: constructing the dialog alone saves a third of the first opening; showing it
    // once, off-screen, all of it. No event is processed here: the caller may be half-built.)
    QFileDialog d(nullptr, QString(), QDir::homePath());
    d.setAttribute(Qt::WA_DontShowOnScreen);
    d.show();
    d.hide();
}

}  // namespace hexafly
