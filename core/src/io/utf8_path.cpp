#include "handloco/io/utf8_path.hpp"

namespace handloco {

std::filesystem::path path_from_utf8(std::string_view utf8) {
  // From char8_t text the standard library decodes UTF-8 on every platform.
  return std::filesystem::path(std::u8string(utf8.begin(), utf8.end()));
}

std::string utf8_of(const std::filesystem::path& path) {
  const std::u8string text = path.u8string();
  return std::string(text.begin(), text.end());
}

}  // namespace handloco
