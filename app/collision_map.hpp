#pragma once
// `handloco replay --cloud F` and `handloco xr --cloud F`: the map the eye
// collides with and is tethered to (core's collision.hpp), loaded with
// render/'s cloud loader (so only in a build with render/; core takes points
// and never sees a file format). Included by cmd_replay.cpp only with
// HANDLOCO_HAS_RENDER, and by cmd_xr.cpp (xr/ needs render/).

#include <chrono>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "handloco/io/input_error.hpp"
#include "handloco/pipe/point_index.hpp"
#include "handloco/render/cloud_loader.hpp"

namespace handloco::app {

// With --watch: whether `path` is a directory of maps (the app starts with none: the
// watch brings each one) rather than one map file to load now. A path that does not
// exist is an InputError before anything is loaded or written.
inline bool watched_directory(const std::filesystem::path& path, bool watch) {
  if (!watch) return false;
  if (!std::filesystem::exists(path)) throw InputError(path.string(), 0, "--watch: no such file or directory");
  return std::filesystem::is_directory(path);
}

struct CollisionMap {
  std::shared_ptr<const PointIndex> index;
  double build_s = 0.0;  // the index's build time, for the log line
};

// Indexes the points of `cloud`, read from `path`: a cloud without points is an
// InputError.
inline CollisionMap index_collision_map(const render::PointCloud& cloud, const std::filesystem::path& path) {
  if (cloud.empty()) throw InputError(path.string(), 0, "the map has no points: nothing to collide with or tether to");
  std::vector<Eigen::Vector3f> points;
  points.reserve(cloud.size());
  for (const render::CloudVertex& v : cloud.vertices) points.push_back(v.position());
  const auto start = std::chrono::steady_clock::now();
  CollisionMap map;
  map.index = std::make_shared<const PointIndex>(std::move(points));
  map.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return map;
}

// The log line for a loaded map: "map F: N points, indexed in S s" (and whether collision is off).
inline std::string describe(const CollisionMap& map, const std::filesystem::path& path, bool collision_enabled) {
  return "map " + path.string() + ": " + std::to_string(map.index->size()) + " points, indexed in " +
         std::to_string(map.build_s) + " s" + (collision_enabled ? "" : " (locomotion.collision off)");
}

}  // namespace handloco::app
