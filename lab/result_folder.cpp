#include "lab/result_folder.h"

#include "core/io/output_dir.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace hexafly {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json readJson(const fs::path& f) {
    std::ifstream in(f);
    json j = json::parse(in, nullptr, false);
    return j.is_discarded() ? json::object() : j;
}

// ", written YYYY-MM-DD HH:MM" (the file's modification time, local), or "" when unreadable.
std::string writtenAt(const fs::path& f, const char* verb = "written") {
    std::error_code ec;
    const auto t = fs::last_write_time(f, ec);
    if (ec)
        return "";
    const auto sys = std::chrono::time_point_cast<std::chrono::system_clock::duration>(
        t - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
    const std::time_t tt = std::chrono::system_clock::to_time_t(sys);
    std::tm tm{};
    localtime_r(&tt, &tm);
    char s[32];
    std::strftime(s, sizeof s, "%Y-%m-%d %H:%M", &tm);
    return std::string(", ") + verb + " " + s;
}

std::string seedsText(const json& seeds) {
    if (!seeds.is_array() || seeds.empty())
        return "";
    std::vector<long long> v;
    for (const json& s : seeds)
        if (s.is_number_integer())
            v.push_back(s.get<long long>());
    if (v.empty())
        return "";
    if (v.size() == 1)
        return "seed " + std::to_string(v[0]);
    return std::to_string(v.size()) + " seeds, " + std::to_string(v.front()) + "-" + std::to_string(v.back());
}

bool anyPartFile(const fs::path& dir) {
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        const std::string n = e.path().filename().string();
        if (n.size() > 6 && n.front() == '.' && n.compare(n.size() - 5, 5, ".part") == 0)
            return true;
    }
    return false;
}

}  // namespace

bool isHexaflyEntry(const std::string& name, bool isFolder) {
    static const std::regex folders(R"(runs|figures|gaits|landscape|study_[A-Za-z0-9_]+|(prelearn|validation)-\d+)");
    static const std::regex files(
        R"((summary|study|report|run|shard|row)\.json|index\.html|(experiments|ladder|study|cpg|walk|gaits)\.csv|)"
        R"(walk\.hxrec|landscape(_[A-Za-z0-9_=.,+-]*)?\.(csv|png)|fig_5_2_[a-z_]+\.png|checkpoint_[a-z]+\.bin|)"
        R"((learn|track|generalize)(\.csv|\.hxrec|_map\.json|_trajectory\.csv|_[a-z0-9_]+\.png))");
    if (isFolder)
        return std::regex_match(name, folders);
    if (name == FolderLock::kFileName || name.rfind(".hexafly-write-probe-", 0) == 0)
        return true;
    std::string n = name;
    if (n.size() > 1 && n.front() == '.') {  // a part file (.NAME.part) or an atomic write's temp (.NAME.tmp-PID)
        const auto part = n.rfind(".part");
        const auto tmp = n.rfind(".tmp-");
        if (part != std::string::npos && part + 5 == n.size())
            n = n.substr(1, part - 1);
        else if (tmp != std::string::npos)
            n = n.substr(1, tmp - 1);
        else
            return false;
    }
    return std::regex_match(n, files);
}

std::optional<std::string> heldResults(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        return std::nullopt;
    if (fs::exists(dir / "report.json", ec)) {
        const json j = readJson(dir / "report.json");
        return "a paper report (" + seedsText(j.value("seeds", json::array())) + writtenAt(dir / "report.json") + ")";
    }
    if (fs::exists(dir / "study.json", ec)) {
        const json j = readJson(dir / "study.json");
        const json s = j.value("study", json::object());
        const bool done = fs::exists(dir / "study.csv", ec);
        return std::string(done ? "a study" : "an unfinished study") + " of " + s.value("experiment", "?") + " (" +
               seedsText(s.value("seeds", json::array())) + writtenAt(dir / "study.json") + ")";
    }
    if (fs::exists(dir / "summary.json", ec)) {
        const json j = readJson(dir / "summary.json");
        std::ostringstream o;
        o << "a " << j.value("experiment", "hexafly") << " run (";
        if (j.contains("seed") && j["seed"].is_number_integer())
            o << "seed " << j["seed"].get<long long>() << ", ";
        o << "status " << j.value("status", "?") << writtenAt(dir / "summary.json") << ")";
        return o.str();
    }
    if (fs::exists(dir / "run.json", ec)) {
        const json j = readJson(dir / "run.json");
        const std::string when = writtenAt(dir / "run.json", "started");
        return "an unfinished " + j.value("experiment", std::string("hexafly")) + " run" +
               (when.empty() ? std::string() : " (" + when.substr(2) + ")");
    }
    for (const char* f : {"landscape.csv", "shard.json"})
        if (fs::exists(dir / f, ec)) {
            const std::string when = writtenAt(dir / f);
            return "a landscape" + (when.empty() ? std::string() : " (" + when.substr(2) + ")");
        }
    if (anyPartFile(dir))
        return std::string("an unfinished run (its part files)");
    return std::nullopt;
}

void removeResults(const fs::path& dir) {
    std::error_code ec;
    std::vector<fs::path> ours;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        const std::string n = e.path().filename().string();
        std::error_code kind;
        if (!isHexaflyEntry(n, e.is_directory(kind)))
            throw ResultFolderError(dir.string() + " holds " + n +
                                    ", which hexafly did not write: --overwrite removes only hexafly's results, so it "
                                    "leaves this folder alone (move that file away, or write elsewhere with --out)");
        if (n != FolderLock::kFileName)
            ours.push_back(e.path());
    }
    if (ec)
        throw ResultFolderError("cannot read the folder " + dir.string() + ": " + ec.message());
    for (const fs::path& p : ours) {
        fs::remove_all(p, ec);
        if (ec)
            throw ResultFolderError("--overwrite: cannot remove " + p.string() + ": " + ec.message());
    }
}

FolderLock::FolderLock(const fs::path& dir) : m_file(dir / kFileName) {
    for (int attempt = 0; attempt < 100; ++attempt) {
        m_fd = ::open(m_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (m_fd < 0)
            throw ResultFolderError("output folder " + dir.string() +
                                    " is not writable (its lock file: " + std::strerror(errno) + ")");
        if (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
            const int err = errno;
            ::close(m_fd);
            m_fd = -1;
            if (err != EWOULDBLOCK)
                throw ResultFolderError("cannot lock the folder " + dir.string() + ": " + std::strerror(err));
            const std::optional<long> pid = holder(dir);
            throw ResultFolderError(dir.string() + " is being written by another hexafly process" +
                                    (pid && *pid > 0 ? " (pid " + std::to_string(*pid) + ")" : std::string()) +
                                    ": one process writes a folder; wait for it, or write elsewhere with --out");
        }
        // A holder that finished removes the file before it lets go: the lock taken may be on a
        // file no longer in the folder. Keep it only if the folder's file is still this one.
        struct stat held {
        }, named{};
        if (::fstat(m_fd, &held) == 0 && ::stat(m_file.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
            held.st_dev == named.st_dev) {
            const std::string pid = std::to_string(::getpid()) + "\n";
            if (::ftruncate(m_fd, 0) != 0 || ::pwrite(m_fd, pid.data(), pid.size(), 0) != ssize_t(pid.size())) {
                // (the pid is for messages only: the lock holds without it)
            }
            return;
        }
        ::close(m_fd);
        m_fd = -1;
    }
    throw ResultFolderError("cannot lock the folder " + dir.string() + ": its lock file keeps changing");
}

FolderLock::~FolderLock() {
    if (m_fd < 0)
        return;
    ::unlink(m_file.c_str());  // (before letting go: see the constructor)
    ::close(m_fd);
}

std::optional<long> FolderLock::holder(const fs::path& dir) {
    const fs::path f = dir / kFileName;
    const int fd = ::open(f.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return std::nullopt;
    std::optional<long> out;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
        ::flock(fd, LOCK_UN);
    } else {
        char buf[32] = {};
        const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
        out = n > 0 ? std::strtol(buf, nullptr, 10) : 0;
    }
    ::close(fd);
    return out;
}

std::unique_ptr<FolderLock> claimResultFolder(const fs::path& dir, OutputDir& out, bool overwrite, bool resume) {
    std::unique_ptr<FolderLock> lock;
    std::error_code ec;
    if (fs::is_directory(dir, ec)) {
        lock = std::make_unique<FolderLock>(dir);
        if (!resume) {
            if (const std::optional<std::string> held = heldResults(dir)) {
                if (!overwrite)
                    throw ResultFolderError(dir.string() + " holds the results of " + *held +
                                            ". To keep them, write elsewhere (--out OTHER)" +
                                            (held->find("unfinished") != std::string::npos
                                                 ? " or finish that run (--resume " + dir.string() + ")"
                                                 : std::string()) +
                                            "; to replace them, add --overwrite");
                removeResults(dir);
            }
        }
    }
    out.prepare(dir);
    if (!lock)
        lock = std::make_unique<FolderLock>(dir);
    return lock;
}

}  // namespace hexafly
