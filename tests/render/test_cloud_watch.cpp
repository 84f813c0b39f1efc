// Following a map (cloud_watch.hpp): temporary names and files still being
// written are never taken, the newest complete file is, a replaced file is
// reloaded, a bad file is reported once and the map in use stays, and the
// watch thread holds at most one map beyond the one in use.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "handloco/render/cloud_watch.hpp"
#include "handloco/render/ply_writer.hpp"
#include "render/cloud_test_support.hpp"
#include "support/test_output.hpp"

namespace handloco::render {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = handloco::test::output_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

PointCloud cloud_of(std::size_t n) {
  PointCloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    cloud.vertices.emplace_back(static_cast<float>(i) * 0.01f, 0.0f, -1.0f, 200, 200, 200, 255);
  }
  return cloud;
}

// Collects the watch's messages for the assertions.
struct Messages {
  std::mutex mutex;
  std::vector<std::string> lines;
  std::function<void(const std::string&)> sink() {
    return [this](const std::string& line) {
      std::lock_guard lock(mutex);
      lines.push_back(line);
    };
  }
  std::size_t count() {
    std::lock_guard lock(mutex);
    return lines.size();
  }
};

CloudWatchOptions quick(const fs::path& path, Messages& messages) {
  CloudWatchOptions o;
  o.path = path;
  o.poll = 20ms;
  o.settle = 60ms;
  o.on_message = messages.sink();
  return o;
}

TEST(CloudWatchNames, TemporaryNamesAndTheNewestMap) {
  for (const char* name : {".maps_1.pcd", "map.pcd~", "map.pcd.tmp", "map.tmp.ply", "cloud.partial.pcd", "a.part"}) {
    EXPECT_TRUE(is_temporary_name(name)) << name;
  }
  for (const char* name : {"1702990000.123456.pcd", "map.PLY", "rtabmap_cloud.pcd"}) {
    EXPECT_FALSE(is_temporary_name(name)) << name;
  }
  const fs::path dir = fresh_dir("names");
  EXPECT_FALSE(newest_map_file(dir));
  write_ply(cloud_of(3), dir / "b.ply");
  write_ply(cloud_of(3), dir / "a.ply");
  fs::last_write_time(dir / "b.ply", fs::last_write_time(dir / "a.ply") + 1s);
  std::ofstream(dir / "notes.txt") << "not a map\n";
  write_ply(cloud_of(3), dir / "c.ply.tmp");
  fs::last_write_time(dir / "c.ply.tmp", fs::last_write_time(dir / "a.ply") + 5s);
  EXPECT_EQ(newest_map_file(dir), dir / "b.ply");
}

TEST(CloudWatch, TakesEachNewCompleteMapInTheDirectory) {
  const fs::path dir = fresh_dir("dir");
  Messages messages;
  CloudWatch watch(quick(dir, messages));
  EXPECT_FALSE(watch.wait_take(150ms));  // nothing there yet
  write_ply(cloud_of(10), dir / "0001.ply");
  auto first = watch.wait_take(2s);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->file, dir / "0001.ply");
  EXPECT_EQ(first->cloud.size(), 10u);
  write_ply(cloud_of(25), dir / "0002.ply");
  fs::last_write_time(dir / "0002.ply", fs::last_write_time(dir / "0001.ply") + 1s);
  auto second = watch.wait_take(2s);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->file, dir / "0002.ply");
  EXPECT_EQ(second->cloud.size(), 25u);
  EXPECT_FALSE(watch.wait_take(200ms));  // the same file again is no new map
  EXPECT_EQ(watch.loads(), 2u);
  EXPECT_EQ(messages.count(), 0u);
}

TEST(CloudWatch, AFileStillBeingWrittenInPlaceIsNotTaken) {
  // pointcloud_to_pcd writes the stamped file in place: half of it is there first.
  const fs::path dir = fresh_dir("growing");
  write_ply(cloud_of(2000), dir / "whole.ply");
  std::string bytes;
  {
    std::ifstream in(dir / "whole.ply", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  fs::remove(dir / "whole.ply");
  Messages messages;
  CloudWatchOptions o = quick(dir, messages);
  o.settle = 400ms;  // far above the 30 ms between pieces, however loaded the machine
  CloudWatch watch(o);
  {
    std::ofstream out(dir / "0001.ply", std::ios::binary);
    // Growing in pieces faster than the settle time: never stable, never loaded.
    for (std::size_t at = 0; at < bytes.size(); at += bytes.size() / 8) {
      out.write(bytes.data() + at, static_cast<std::streamsize>(std::min(bytes.size() / 8, bytes.size() - at)));
      out.flush();
      EXPECT_FALSE(watch.wait_take(30ms)) << "taken at " << at << " of " << bytes.size() << " bytes";
    }
  }
  auto map = watch.wait_take(2s);
  ASSERT_TRUE(map);
  EXPECT_EQ(map->cloud.size(), 2000u);
  EXPECT_EQ(watch.errors(), 0u);  // the partial file was never tried
}

TEST(CloudWatch, ABadFileIsReportedOnceAndTheMapInUseStays) {
  const fs::path dir = fresh_dir("bad");
  write_ply(cloud_of(10), dir / "0001.ply");
  Messages messages;
  CloudWatchOptions o = quick(dir, messages);
  o.current = dir / "0001.ply";  // the caller loaded it already
  CloudWatch watch(o);
  std::ofstream(dir / "0002.ply") << "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nend_header\n1\n";
  fs::last_write_time(dir / "0002.ply", fs::last_write_time(dir / "0001.ply") + 1s);
  EXPECT_FALSE(watch.wait_take(500ms));
  EXPECT_EQ(watch.errors(), 1u);
  ASSERT_EQ(messages.count(), 1u);
  EXPECT_NE(messages.lines[0].find("0002.ply"), std::string::npos) << messages.lines[0];
  EXPECT_NE(messages.lines[0].find("keeping the current map"), std::string::npos) << messages.lines[0];
  // Fixed in place: taken.
  write_ply(cloud_of(7), dir / "0002.ply");
  fs::last_write_time(dir / "0002.ply", fs::last_write_time(dir / "0001.ply") + 2s);
  auto map = watch.wait_take(2s);
  ASSERT_TRUE(map);
  EXPECT_EQ(map->cloud.size(), 7u);
}

TEST(CloudWatch, AWatchedFileIsReloadedWhenReplaced) {
  const fs::path dir = fresh_dir("file");
  const fs::path file = dir / "map.ply";
  write_ply(cloud_of(10), file);
  Messages messages;
  CloudWatchOptions o = quick(file, messages);
  o.current = file;
  o.voxel_size = 0.05f;  // ten points 1 cm apart: two voxels
  CloudWatch watch(o);
  EXPECT_FALSE(watch.wait_take(200ms));
  write_ply(cloud_of(30), dir / "next.ply");
  fs::rename(dir / "next.ply", file);  // the atomic replace a careful writer does
  fs::last_write_time(file, fs::last_write_time(file) + 1s);
  auto map = watch.wait_take(2s);
  ASSERT_TRUE(map);
  EXPECT_EQ(map->file, file);
  EXPECT_EQ(map->cloud.size(), 6u);  // 30 points over 0.3 m in 5 cm voxels
}

TEST(CloudWatch, HoldsAtMostOneMapBeyondTheOneInUse) {
  // Three maps arrive while the frame loop takes none: one is prepared and waits;
  // the watch loads no more until it is taken, then the newest comes next.
  const fs::path dir = fresh_dir("backlog");
  Messages messages;
  CloudWatchOptions o = quick(dir, messages);
  std::atomic<int> prepared{0};
  o.prepare = [&](WatchedMap&) { ++prepared; };
  CloudWatch watch(o);
  const auto base = fs::file_time_type::clock::now();
  for (int k = 1; k <= 3; ++k) {
    const fs::path file = dir / ("000" + std::to_string(k) + ".ply");
    write_ply(cloud_of(static_cast<std::size_t>(10 * k)), file);
    fs::last_write_time(file, base + std::chrono::seconds(k));
    std::this_thread::sleep_for(300ms);  // each is loaded (or skipped) before the next arrives
  }
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(prepared.load(), 1);  // waiting for take(): no second map made
  auto first = watch.take();
  ASSERT_TRUE(first);
  auto next = watch.wait_take(2s);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->file, dir / "0003.ply");  // the newest, not the one in between
  EXPECT_EQ(prepared.load(), 2);
}

TEST(CloudWatch, AMissingPathIsAnError) {
  Messages messages;
  EXPECT_THROW(CloudWatch(quick(handloco::test::output_dir() / "nowhere", messages)), InputError);
}

}  // namespace
}  // namespace handloco::render
