// Reading a whole input file as text, with a message for each way it can fail (missing, a
// folder, unreadable), for the readers of robot, scenario and Motor Map files.
#pragma once

#include <stdexcept>
#include <string>

namespace hexafly {

struct FileReadError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The file's bytes. Throws FileReadError "<file>: <what> file not found|is a folder, not a
/// file|cannot be read (<reason>)"; `what` names the kind of file ("robot", "scenario", ...).
std::string readTextFile(const std::string& file, const std::string& what);

/// The same, its failure thrown as the reader's own error type (RobotFileError, ...).
template <class Error> std::string readTextFileOr(const std::string& file, const std::string& what) {
    try {
        return readTextFile(file, what);
    } catch (const FileReadError& e) {
        throw Error(e.what());
    }
}

}  // namespace hexafly
