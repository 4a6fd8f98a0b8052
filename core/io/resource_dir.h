// Where hexafly's resources (robots/, scenarios/, the icon) are, found relative to the running
// program rather than through a path compiled in: an installed program (PREFIX/bin/hexafly)
// reads PREFIX/share/hexafly/resources, a build tree the link CMake puts at
// BUILD/share/hexafly/resources; HEXAFLY_RESOURCES overrides both.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hexafly {

/// The resource folder: $HEXAFLY_RESOURCES as given if set, else (symbolic links resolved) the first
/// share/hexafly/resources that holds robots/ in the program's folder or up to three folders
/// above it. When none exists, the installed layout's path (files under it then fail to open,
/// naming the path).
std::filesystem::path resourceDir();

/// The folders resourceDir() looks in, in order (for messages).
std::vector<std::filesystem::path> resourceDirCandidates();

}  // namespace hexafly
