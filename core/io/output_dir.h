// The output folder of one experiment run. prepare() creates it when missing and checks that
// it is writable before any work starts; abandon() removes what this run created, so a failed
// run leaves nothing partial behind.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hexafly {

class OutputDir {
public:
    /// Throws std::runtime_error with a message naming the folder when it cannot be used.
    void prepare(const std::filesystem::path& dir);
    /// Path of a result file inside the folder; remembered so abandon() can remove it.
    std::filesystem::path file(const std::string& name);
    /// Removes the files of this run and the folder itself if this run created it.
    void abandon();
    const std::filesystem::path& path() const { return m_dir; }

    /// results/<experiment>-YYYYmmdd-HHMMSS[-N] under base, not yet existing.
    static std::filesystem::path defaultFor(const std::string& experiment,
                                            const std::filesystem::path& base = "results");

private:
    std::filesystem::path m_dir;
    bool m_created = false;
    std::filesystem::path m_createdRoot;  ///< top-most folder this run created
    std::vector<std::filesystem::path> m_files;
};

}  // namespace hexafly
