#include "utf8_arguments.hpp"

#ifdef _WIN32
#include "handloco/io/win32_api.hpp"
#include <shellapi.h>  // CommandLineToArgvW
#endif

namespace handloco::app {

namespace {
#ifdef _WIN32
std::string utf8_of(const wchar_t* wide) {
  const int bytes = WideCharToMultiByte(CP_UTF8, 0, wide, -1, nullptr, 0, nullptr, nullptr);
  if (bytes <= 1) return {};
  std::string text(static_cast<std::size_t>(bytes - 1), '\0');
  WideCharToMultiByte(CP_UTF8, 0, wide, -1, text.data(), bytes, nullptr, nullptr);
  return text;
}
#endif
}  // namespace

Utf8Arguments::Utf8Arguments(int argc, char** argv) {
#ifdef _WIN32
  int count = 0;
  if (wchar_t** wide = CommandLineToArgvW(GetCommandLineW(), &count); wide != nullptr) {
    for (int i = 0; i < count; ++i) arguments_.push_back(utf8_of(wide[i]));
    LocalFree(wide);
  }
  SetConsoleOutputCP(CP_UTF8);  // messages name paths; the console would show UTF-8 as ANSI
#endif
  if (arguments_.empty()) arguments_.assign(argv, argv + argc);
  for (auto& argument : arguments_) pointers_.push_back(argument.data());
  pointers_.push_back(nullptr);
}

}  // namespace handloco::app
