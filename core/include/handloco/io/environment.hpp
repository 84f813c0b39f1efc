#pragma once
// An environment variable's value as UTF-8 text, on every platform: Linux's environment is
// bytes (UTF-8); Windows' std::getenv gives the ANSI code page, which loses most non-ASCII
// names, so there the UTF-16 environment is read and converted. For values that are paths
// (HANDLOCO_REPLAY_CAPTURE, ..._FRAMES_DIR), together with path_from_utf8.

#include <optional>
#include <string>

namespace handloco {

// The value, or nullopt when the variable is not set (an empty value is returned as such).
std::optional<std::string> environment_variable(const std::string& name);

}  // namespace handloco
