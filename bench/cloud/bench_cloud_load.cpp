// Point-cloud loading benchmark: a binary PLY in RTAB-Map's layout (float xyz,
// uchar rgb, float normal xyz + curvature: 31 B/point) loaded by the project's
// loader, against a plain read() of the same file into one buffer, in the same
// run. Each measurement runs in a fresh child process so its peak RSS is its
// own. Targets (issue 5): load <= 3x the plain read; peak memory <= 1.5x the
// loaded cloud's arrays. The same on Linux and Windows: what differs (CPU time,
// peak memory, the plain read, the child) is behind bench_platform.hpp.
//
//   bench_cloud_load [--points N] [--file PATH] [--repeat R] [--pcl]
//
// --pcl (PCL's reader, one run) only where the build has PCL (not on Windows).
//
// The file is generated once (kept, reused when its size matches). The page
// cache is warm for every run: this measures the loader's own cost against
// the cheapest way to get the bytes, not the disk.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bench_platform.hpp"
#include "handloco/render/cloud_loader.hpp"
#include "median.hpp"
#ifdef HANDLOCO_HAS_PCL
#include "handloco/render/pcl_reference.hpp"
#endif

using handloco::bench::cpu_seconds;
using handloco::bench::median;
using handloco::bench::peak_rss_kb;

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr std::size_t kRecord = 31;

std::string header(std::uint64_t points) {
  return "ply\nformat binary_little_endian 1.0\ncomment bench_cloud_load: RTAB-Map export layout\nelement vertex " +
         std::to_string(points) +
         "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
         "property float normal_x\nproperty float normal_y\nproperty float normal_z\nproperty float curvature\nend_header\n";
}

// Streams a synthetic map to `path` in batches (no cloud held in memory).
void generate(const fs::path& path, std::uint64_t points) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  const std::string head = header(points);
  out.write(head.data(), static_cast<std::streamsize>(head.size()));
  std::uint64_t state = 0x9e3779b97f4a7c15ull;
  auto next = [&state] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  auto unit = [&] { return static_cast<float>(next() >> 40) / static_cast<float>(1 << 24); };
  std::vector<char> batch;
  for (std::uint64_t done = 0; done < points;) {
    const std::uint64_t n = std::min<std::uint64_t>(1 << 16, points - done);
    batch.resize(n * kRecord);
    for (std::uint64_t i = 0; i < n; ++i) {
      char* r = batch.data() + i * kRecord;
      const float xyz[3] = {unit() * 40.0f - 20.0f, unit() * 3.0f, unit() * -60.0f};
      const std::uint64_t colour = next();
      const float tail[4] = {0.0f, 1.0f, 0.0f, unit() * 0.01f};
      std::memcpy(r, xyz, 12);
      std::memcpy(r + 12, &colour, 3);
      std::memcpy(r + 15, tail, 16);
    }
    out.write(batch.data(), static_cast<std::streamsize>(batch.size()));
    done += n;
  }
  if (!out) {
    std::cerr << "bench_cloud_load: cannot write " << path << '\n';
    std::exit(1);
  }
}

// One measurement inside the child; prints "seconds cpu_seconds rss_kb points payload_bytes".
int child(const std::string& mode, const fs::path& path) {
  double seconds = 0.0;
  const double cpu_start = cpu_seconds();
  std::size_t points = 0, payload = 0;
  if (mode == "idle") {
  } else if (mode == "plain") {
    const auto start = Clock::now();
    const auto size = static_cast<std::size_t>(fs::file_size(path));
    std::unique_ptr<char[]> buffer(new char[size]);  // not zeroed: the read faults its pages in, as the loader's do
    if (!handloco::bench::read_file(path, buffer.get(), size)) return 1;
    seconds = std::chrono::duration<double>(Clock::now() - start).count();
    volatile char sink = buffer[size / 2];
    (void)sink;
    payload = size;
  } else if (mode == "fast" || mode == "pcl") {
    const auto start = Clock::now();
#ifdef HANDLOCO_HAS_PCL
    const handloco::render::PointCloud cloud =
        mode == "fast" ? handloco::render::load_point_cloud(path) : handloco::render::load_point_cloud_with_pcl(path);
#else
    if (mode == "pcl") return 2;
    const handloco::render::PointCloud cloud = handloco::render::load_point_cloud(path);
#endif
    seconds = std::chrono::duration<double>(Clock::now() - start).count();
    points = cloud.size();
    payload = cloud.payload_bytes();
  } else {
    return 2;
  }
  std::printf("%.6f %.6f %ld %zu %zu\n", seconds, cpu_seconds() - cpu_start, peak_rss_kb(), points, payload);
  return 0;
}

struct Sample {
  double seconds = 0;
  double cpu = 0;
  long rss_kb = 0;
  std::size_t points = 0, payload = 0;
};

Sample run_child(const std::string& mode, const fs::path& path) {
  const std::string output = handloco::bench::run_self_as_child(mode, path);
  Sample s;
  if (std::sscanf(output.c_str(), "%lf %lf %ld %zu %zu", &s.seconds, &s.cpu, &s.rss_kb, &s.points, &s.payload) != 5) {
    std::cerr << "bench_cloud_load: child '" << mode << "' printed no measurement: " << output << '\n';
    std::exit(1);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 3 && args[0] == "--child") return child(args[1], args[2]);

  std::uint64_t points = 10'000'000;
  fs::path file = fs::temp_directory_path() / "handloco_bench_rtabmap_10M.ply";
  int repeat = 5;
  bool with_pcl = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--points" && i + 1 < args.size()) {
      points = std::stoull(args[++i]);
    } else if (args[i] == "--file" && i + 1 < args.size()) {
      file = args[++i];
    } else if (args[i] == "--repeat" && i + 1 < args.size()) {
      repeat = std::max(1, std::stoi(args[++i]));
    } else if (args[i] == "--pcl") {
#ifndef HANDLOCO_HAS_PCL
      std::cerr << "bench_cloud_load: --pcl: this build has no PCL\n";
      return 2;
#endif
      with_pcl = true;
    } else {
      std::cerr << "usage: bench_cloud_load [--points N] [--file PATH] [--repeat R] [--pcl]\n";
      return 2;
    }
  }
  const std::uint64_t expected_size = header(points).size() + points * kRecord;
  if (!fs::exists(file) || fs::file_size(file) != expected_size) {
    std::cout << "generating " << file.string() << " (" << points << " points, " << static_cast<double>(expected_size) / 1e6 << " MB)\n";
    generate(file, points);
  }
  run_child("plain", file);  // warm the page cache
  const Sample idle = run_child("idle", file);

  std::vector<double> plain_s, fast_s, plain_cpu, fast_cpu;
  Sample plain, fast;
  for (int r = 0; r < repeat; ++r) {
    plain = run_child("plain", file);
    fast = run_child("fast", file);
    plain_s.push_back(plain.seconds);
    fast_s.push_back(fast.seconds);
    plain_cpu.push_back(plain.cpu);
    fast_cpu.push_back(fast.cpu);
  }
  const double plain_median = median(plain_s), fast_median = median(fast_s);
  const double plain_cpu_median = median(plain_cpu), fast_cpu_median = median(fast_cpu);
  const double mb = static_cast<double>(expected_size) / 1e6;
  std::printf("file: %s, %llu points, %.1f MB (warm page cache), %d runs each, medians\n", file.string().c_str(),
              static_cast<unsigned long long>(points), mb, repeat);
  std::printf("%-22s %9s %9s %9s %11s\n", "", "wall s", "MB/s", "CPU s", "peak RSS MB");
  auto row = [mb](const char* name, double wall, double cpu, long rss_kb) {
    std::printf("%-22s %9.3f %9.0f %9.3f %11.1f\n", name, wall, mb / wall, cpu, static_cast<double>(rss_kb) / 1024.0);
  };
  row("plain read()", plain_median, plain_cpu_median, plain.rss_kb);
  row("handloco load", fast_median, fast_cpu_median, fast.rss_kb);
  if (with_pcl) {
    const Sample pcl = run_child("pcl", file);
    row("PCL loadPLYFile+conv", pcl.seconds, pcl.cpu, pcl.rss_kb);
    std::printf("PCL (one run) / plain read: %.1fx wall, %.1fx CPU\n", pcl.seconds / plain_median, pcl.cpu / plain_cpu_median);
  }
  std::printf("load / plain read: %.2fx wall, %.2fx CPU (target <= 3x)\n", fast_median / plain_median, fast_cpu_median / plain_cpu_median);
  const double payload_mb = static_cast<double>(fast.payload) / (1024.0 * 1024.0);
  const double rss_mb = static_cast<double>(fast.rss_kb) / 1024.0;
  const double idle_mb = static_cast<double>(idle.rss_kb) / 1024.0;
  std::printf("peak RSS / loaded cloud (%zu points, %.1f MiB of arrays): %.2fx; %.2fx above an idle child's %.1f MiB (target <= 1.5x)\n",
              fast.points, payload_mb, rss_mb / payload_mb, (rss_mb - idle_mb) / payload_mb, idle_mb);
  return 0;
}
