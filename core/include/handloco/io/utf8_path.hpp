#pragma once
// Paths as UTF-8 text, the one place that knows how. handloco's text is UTF-8 everywhere:
// arguments, file contents, messages. On Linux a path's bytes are that text. On Windows a
// std::filesystem::path made from a std::string reads the bytes in the C runtime's locale (one
// byte, one character: "é" becomes "Ã©"), so a path made from text goes through here; a path
// turned back into text (path::string()) is UTF-8 on both.

#include <filesystem>
#include <string>
#include <string_view>

namespace handloco {

// The path whose name is this UTF-8 text.
std::filesystem::path path_from_utf8(std::string_view utf8);

// The path's name as UTF-8 text.
std::string utf8_of(const std::filesystem::path& path);

}  // namespace handloco
