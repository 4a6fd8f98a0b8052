// Replay mode's parts: the recording opened (or a result or study folder holding one), the
// timeline toolbar that moves through it, and the Compare dock with the other runs beside it.
// The window decides what a frame shows; this holds what is replayed and where.
#pragma once

#include <filesystem>
#include <optional>
#include <functional>
#include <memory>

#include "widgets/workbench/replay.h"

class QDockWidget;
class QMainWindow;
class QToolBar;

namespace hexafly {

class ComparePanel;
class TimelineBar;

class ReplayMode {
public:
    /// Adds the timeline toolbar and the Compare dock to window, hidden until a recording opens.
    explicit ReplayMode(QMainWindow* window);
    ~ReplayMode();
    /// The recording is about to be shown (build the scene from it, pause the live run).
    std::function<void(const Recording&)> onEnter;
    /// The timeline moved to a frame.
    std::function<void(std::size_t frame)> onFrame;
    /// Back to live was asked for.
    std::function<void()> onLeave;

    /// A recording read, with the path it was asked for (a study folder is compared too).
    struct Loaded {
        Recording recording;
        std::filesystem::path given;
        /// The folder was still being written by a headless run when read (its lock held):
        /// that process's pid (0: unknown); it is shown as read, and nothing is written into it.
        std::optional<long> writer;
    };
    /// Reads a recording, a result folder holding one, or a study folder's first finished
    /// run's; any thread. Throws RecordingFileError naming the file and the problem.
    static Loaded load(const std::filesystem::path& fileOrFolder);
    /// Shows what load() read at atS (< 0: the end) and, for a study folder, its bands beside it.
    void show(Loaded loaded, double atS);
    /// load() then show(): throws RecordingFileError naming the file; nothing changes then.
    void open(const std::filesystem::path& fileOrFolder, double atS) { show(load(fileOrFolder), atS); }
    /// Hides the timeline and Compare dock and forgets the recording.
    void close();
    /// Adds a run (a recording or a result folder) or a study folder's bands to Compare.
    /// Throws RecordingFileError, StudyResumeError, or std::runtime_error when nothing is open.
    void compareWith(const std::filesystem::path& path);
    /// Adds a recording read elsewhere (e.g. by a BackgroundReader) to Compare; throws
    /// std::runtime_error when nothing is open.
    void compareWith(const Recording& recording);
    /// Marks the time shown in the Compare dock's plots.
    void showTime(double t);

    /// The recording replayed; nullptr while live.
    const Replay* current() const { return m_replay.get(); }
    /// Who was writing the folder shown when it was read (Loaded::writer).
    std::optional<long> writer() const { return m_writer; }
    TimelineBar* timeline() const { return m_timeline; }
    ComparePanel* compare() const { return m_compare; }

private:
    std::unique_ptr<Replay> m_replay;
    std::optional<long> m_writer;
    TimelineBar* m_timeline;
    QToolBar* m_bar;
    ComparePanel* m_compare;
    QDockWidget* m_compareDock;
};

}  // namespace hexafly
