// A result folder belongs to one run: what of hexafly's results a folder holds (so that --out
// never replaces them silently), removing them for --overwrite (hexafly's own files only), and
// an exclusive lock that one writing process holds on its folder (so that two never write one).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace hexafly {

/// A folder that holds another run's results, or that another process is writing; the message
/// names the folder, what holds it and the ways on. The command line exits with status 2.
struct ResultFolderError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// What of hexafly's results dir holds, e.g. "the results of a learn run (seed 3, status ok,
/// written YYYY-MM-DD HH:MM)"; nullopt when it holds none (missing, empty, or other files only).
std::optional<std::string> heldResults(const std::filesystem::path& dir);

/// For --overwrite: removes every entry of dir that hexafly writes. When dir holds anything
/// else, throws ResultFolderError naming the first such entry, having removed nothing.
void removeResults(const std::filesystem::path& dir);

/// Whether an entry's name is one hexafly writes into a result folder (summary.json,
/// learn_map.json, runs/, checkpoint_learn.bin, .learn.csv.part, ...).
bool isHexaflyEntry(const std::string& name, bool isFolder);

/// An exclusive lock on a folder for as long as the object lives: flock on DIR/.hexafly.lock,
/// which holds the holder's pid and is removed when the lock is released. The lock dies with
/// the process, so a killed run leaves no lock that stands in the way of --resume.
class FolderLock {
public:
    /// Throws ResultFolderError naming the holder's pid when another process holds dir.
    explicit FolderLock(const std::filesystem::path& dir);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

    /// The pid of the process that holds dir's lock now (0 when it cannot be read), or nullopt
    /// when none does. Does not take the lock.
    static std::optional<long> holder(const std::filesystem::path& dir);

    static constexpr const char* kFileName = ".hexafly.lock";

private:
    std::filesystem::path m_file;
    int m_fd = -1;
};

class OutputDir;

/// Claims the folder a run or study writes, for as long as the returned lock lives: locked
/// for this process (FolderLock), and refused when it holds results (another run's, finished
/// or not) unless `overwrite` removes them first; `resume` (continuing the run the folder
/// holds) takes the lock only. Throws ResultFolderError; prepares `out` on success.
std::unique_ptr<FolderLock> claimResultFolder(const std::filesystem::path& dir, OutputDir& out, bool overwrite,
                                              bool resume = false);

}  // namespace hexafly
