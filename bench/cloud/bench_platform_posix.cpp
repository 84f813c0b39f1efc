// bench_platform.hpp on Linux (and other POSIX systems with /proc/self/exe).

#include "bench_platform.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace handloco::bench {

double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

long peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

bool read_file(const std::filesystem::path& path, char* buffer, std::size_t size) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, buffer + done, size - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return done == size;
}

std::string run_self_as_child(const std::string& mode, const std::filesystem::path& file) {
  const std::string command =
      "'" + std::filesystem::read_symlink("/proc/self/exe").string() + "' --child " + mode + " '" + file.string() + "'";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    std::cerr << "bench_cloud_load: cannot run child '" << mode << "'\n";
    std::exit(1);
  }
  std::string output;
  char chunk[256];
  while (std::fgets(chunk, sizeof chunk, pipe) != nullptr) output += chunk;
  if (::pclose(pipe) != 0) {
    std::cerr << "bench_cloud_load: child '" << mode << "' exited with an error\n";
    std::exit(1);
  }
  return output;
}

}  // namespace handloco::bench
