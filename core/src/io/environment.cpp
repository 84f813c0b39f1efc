#include "handloco/io/environment.hpp"

#include <cstdlib>

#include "handloco/io/utf8_path.hpp"

namespace handloco {

std::optional<std::string> environment_variable(const std::string& name) {
#ifdef _WIN32
  // UTF-16 in and out; path_from_utf8 / utf8_of are the project's one UTF-8 <-> UTF-16 seam.
  const wchar_t* value = _wgetenv(path_from_utf8(name).wstring().c_str());
  if (value == nullptr) return std::nullopt;
  return utf8_of(std::filesystem::path(std::wstring(value)));
#else
  const char* value = std::getenv(name.c_str());
  if (value == nullptr) return std::nullopt;
  return std::string(value);
#endif
}

}  // namespace handloco
