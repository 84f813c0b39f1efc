// run_program.hpp on Windows: CreateProcessW on the program found on PATH, with a command
// line that the child's C runtime (CommandLineToArgvW's rules) splits back into exactly
// the arguments given, spaces, quotes and non-ASCII characters included.

#include "run_program.hpp"

#include "handloco/io/win32_api.hpp"

#include <cstddef>
#include <cwchar>
#include <string_view>
#include <system_error>

#include "handloco/io/utf8_path.hpp"

namespace handloco::app {
namespace {

std::wstring wide(const std::string& utf8) { return path_from_utf8(utf8).wstring(); }

// One argument as the C runtime reads it back: quoted when it has a space, a tab or a
// quote (or is empty); a quote escaped with a backslash; backslashes doubled only where
// they come before a quote (the argument's own, or the closing one).
void append_quoted(std::wstring& line, const std::wstring& argument) {
  if (!argument.empty() && argument.find_first_of(L" \t\n\v\"") == std::wstring::npos) {
    line += argument;
    return;
  }
  line += L'"';
  std::size_t backslashes = 0;
  for (const wchar_t c : argument) {
    if (c == L'\\') {
      ++backslashes;
      continue;
    }
    line.append(c == L'"' ? backslashes * 2 + 1 : backslashes, L'\\');
    backslashes = 0;
    line += c;
  }
  line.append(backslashes * 2, L'\\');
  line += L'"';
}

}  // namespace

std::filesystem::path find_on_path(const std::string& program) {
  const wchar_t* path = _wgetenv(L"PATH");
  if (path == nullptr) return {};
  const std::filesystem::path name = path_from_utf8(program);
  std::wstring_view rest(path);
  while (!rest.empty()) {
    const auto semicolon = rest.find(L';');
    const std::wstring_view folder = rest.substr(0, semicolon);
    if (!folder.empty()) {
      for (const wchar_t* suffix : {L"", L".exe"}) {
        std::filesystem::path candidate = std::filesystem::path(folder) / name;
        candidate += suffix;
        std::error_code error;
        if (std::filesystem::is_regular_file(candidate, error)) return candidate;
      }
    }
    if (semicolon == std::wstring_view::npos) break;
    rest.remove_prefix(semicolon + 1);
  }
  return {};
}

int run_program(const std::vector<std::string>& args) {
  if (args.empty()) return -1;
  const std::filesystem::path program = find_on_path(args[0]);
  if (program.empty()) return -1;
  std::wstring line;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i > 0) line += L' ';
    append_quoted(line, wide(args[i]));
  }
  STARTUPINFOW startup{};
  startup.cb = sizeof startup;
  PROCESS_INFORMATION process{};
  // The command line must be writable (CreateProcessW may change it in place).
  if (!CreateProcessW(program.c_str(), line.data(), nullptr, nullptr, FALSE, 0, nullptr, nullptr, &startup, &process)) {
    return -1;
  }
  CloseHandle(process.hThread);
  WaitForSingleObject(process.hProcess, INFINITE);
  DWORD status = 0;
  const BOOL got = GetExitCodeProcess(process.hProcess, &status);
  CloseHandle(process.hProcess);
  return got ? static_cast<int>(status) : -1;
}

}  // namespace handloco::app
