// UTF-8 checks for text that comes from outside (command-line arguments, names read from
// XML) before it goes into JSON, whose writer refuses invalid UTF-8 with an exception.
#pragma once

#include <string>

namespace hexafly {

/// True when s is well-formed UTF-8 (no overlong forms, no surrogates, at most U+10FFFF).
bool isValidUtf8(const std::string& s);

}  // namespace hexafly
