#include "core/io/text_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hexafly {

namespace fs = std::filesystem;

std::string readTextFile(const std::string& file, const std::string& what) {
    std::error_code ec;
    const fs::file_status st = fs::status(file, ec);
    if (!fs::exists(st))
        throw FileReadError(file + ": " + what + " file not found");
    if (fs::is_directory(st))
        throw FileReadError(file + ": is a folder, not a " + what + " file");
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw FileReadError(file + ": cannot open the " + what + " file (" + std::strerror(errno) + ")");
    std::ostringstream text;
    try {
        in.exceptions(std::ios::badbit);
        text << in.rdbuf();
    } catch (const std::ios_base::failure&) {
        throw FileReadError(file + ": cannot read the " + what + " file (" + std::strerror(errno) + ")");
    }
    return text.str();
}

}  // namespace hexafly
