#pragma once
// What bench_cloud_load needs from the operating system, behind one seam so the same
// benchmark runs on Linux and Windows: bench_platform_posix.cpp (getrusage, read(),
// popen of /proc/self/exe) and bench_platform_win32.cpp (GetProcessTimes,
// GetProcessMemoryInfo, ReadFile, CreateProcessW).

#include <cstddef>
#include <filesystem>
#include <string>

namespace handloco::bench {

// User + system CPU seconds of this process so far: on a busy machine wall time
// depends on the neighbours, CPU time much less.
double cpu_seconds();

// This process's peak resident memory in KiB (Linux: ru_maxrss; Windows: the peak
// working set).
long peak_rss_kb();

// The plain read the loader is measured against: the whole file into `buffer` (`size`
// bytes, the file's size) with the platform's own read calls, no library in between.
// False if the file cannot be opened or is shorter.
bool read_file(const std::filesystem::path& path, char* buffer, std::size_t size);

// Runs this same program again as `<self> --child <mode> <file>` and returns what it
// printed on standard output; exits the benchmark with a message if it cannot be run or
// exits with an error. Each measurement gets a fresh process, so its peak memory is its own.
std::string run_self_as_child(const std::string& mode, const std::filesystem::path& file);

}  // namespace handloco::bench
