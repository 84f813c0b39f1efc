// bench_platform.hpp on Windows. Under Wine these calls go through Wine's ntdll to
// Linux system calls, so a figure measured there includes Wine's cost (bench/README.md).

#include "bench_platform.hpp"

#include "handloco/io/win32_api.hpp"
// after windows.h, which it needs
#include <psapi.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

namespace handloco::bench {
namespace {

double seconds_of(const FILETIME& t) {  // FILETIME counts 100 ns
  return static_cast<double>((static_cast<std::uint64_t>(t.dwHighDateTime) << 32) | t.dwLowDateTime) * 1e-7;
}

[[noreturn]] void fail(const std::string& mode, const char* what) {
  std::cerr << "bench_cloud_load: child '" << mode << "': " << what << " (Windows error " << GetLastError() << ")\n";
  std::exit(1);
}

// One argument as the C runtime's command-line parser reads it back: in quotes, so
// spaces stay. (The paths here hold no quote and do not end in a backslash, the two
// cases that would need escaping.)
std::wstring in_quotes(const std::wstring& argument) { return L"\"" + argument + L"\""; }

}  // namespace

double cpu_seconds() {
  FILETIME created{}, exited{}, kernel{}, user{};
  GetProcessTimes(GetCurrentProcess(), &created, &exited, &kernel, &user);
  return seconds_of(kernel) + seconds_of(user);
}

long peak_rss_kb() {
  PROCESS_MEMORY_COUNTERS counters{};
  counters.cb = sizeof counters;
  if (!GetProcessMemoryInfo(GetCurrentProcess(), &counters, sizeof counters)) return 0;
  return static_cast<long>(counters.PeakWorkingSetSize / 1024);
}

bool read_file(const std::filesystem::path& path, char* buffer, std::size_t size) {
  // The flags the project's loader opens with (render/src/binary_file_win32.cpp), so the
  // two get the same read-ahead.
  const HANDLE file = CreateFileW(path.c_str(), GENERIC_READ, FILE_SHARE_READ, nullptr, OPEN_EXISTING,
                                  FILE_ATTRIBUTE_NORMAL | FILE_FLAG_SEQUENTIAL_SCAN, nullptr);
  if (file == INVALID_HANDLE_VALUE) return false;
  std::size_t done = 0;
  while (done < size) {
    // ReadFile takes at most a DWORD of bytes at a time.
    const DWORD want = static_cast<DWORD>(std::min<std::size_t>(size - done, std::size_t{1} << 30));
    DWORD got = 0;
    if (!ReadFile(file, buffer + done, want, &got, nullptr) || got == 0) break;
    done += got;
  }
  CloseHandle(file);
  return done == size;
}

std::string run_self_as_child(const std::string& mode, const std::filesystem::path& file) {
  std::wstring self(MAX_PATH, L'\0');
  for (;;) {
    const DWORD length = GetModuleFileNameW(nullptr, self.data(), static_cast<DWORD>(self.size()));
    if (length == 0) fail(mode, "GetModuleFileNameW");
    if (length < self.size()) {
      self.resize(length);
      break;
    }
    self.resize(self.size() * 2);
  }
  // The child's standard output is a pipe read here; its standard error stays ours.
  SECURITY_ATTRIBUTES inherit{sizeof inherit, nullptr, TRUE};
  HANDLE read_end = nullptr, write_end = nullptr;
  if (!CreatePipe(&read_end, &write_end, &inherit, 0)) fail(mode, "CreatePipe");
  SetHandleInformation(read_end, HANDLE_FLAG_INHERIT, 0);
  STARTUPINFOW startup{};
  startup.cb = sizeof startup;
  startup.dwFlags = STARTF_USESTDHANDLES;
  startup.hStdInput = GetStdHandle(STD_INPUT_HANDLE);
  startup.hStdOutput = write_end;
  startup.hStdError = GetStdHandle(STD_ERROR_HANDLE);
  std::wstring command = in_quotes(self) + L" --child " + std::filesystem::path(mode).wstring() + L" " + in_quotes(file.wstring());
  PROCESS_INFORMATION process{};
  if (!CreateProcessW(self.c_str(), command.data(), nullptr, nullptr, TRUE, 0, nullptr, nullptr, &startup, &process)) {
    fail(mode, "CreateProcessW");
  }
  CloseHandle(write_end);  // else the pipe never reports its end
  std::string output;
  char chunk[256];
  DWORD got = 0;
  while (ReadFile(read_end, chunk, sizeof chunk, &got, nullptr) && got > 0) output.append(chunk, got);
  CloseHandle(read_end);
  WaitForSingleObject(process.hProcess, INFINITE);
  DWORD status = 1;
  GetExitCodeProcess(process.hProcess, &status);
  CloseHandle(process.hThread);
  CloseHandle(process.hProcess);
  if (status != 0) {
    std::cerr << "bench_cloud_load: child '" << mode << "' exited with status " << status << '\n';
    std::exit(1);
  }
  return output;
}

}  // namespace handloco::bench
