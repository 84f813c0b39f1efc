#pragma once
// Loading point clouds from RTAB-Map exports and PCL files: PLY (binary little-
// and big-endian, ASCII) and PCD (ascii, binary, binary_compressed). The
// format is recognised from the first bytes, not the file name. See
// docs/point-clouds.md.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "handloco/render/point_cloud.hpp"
#include "handloco/robot/robot_pose.hpp"

namespace handloco::render {

struct CloudLoadOptions {
  // > 0: voxel_downsample() with this edge (metres) after loading.
  float voxel_size = 0.0f;
  // How the file's frame sits in the world (config map.axes, robot_pose.hpp): a z-up map
  // (ROS, RTAB-Map) is turned so its up is the world's +Y, before the voxel step.
  MapAxes axes = MapAxes::YUp;
};

// Turns `cloud` (points and normals) from a map frame of these axes into the world.
void turn_to_world(PointCloud& cloud, MapAxes axes);

// What a load found, for `handloco cloud info` and the tests.
struct CloudLoadReport {
  std::string format;    // "ply" or "pcd"
  std::string encoding;  // "binary_little_endian", "binary_big_endian", "ascii", "binary", "binary_compressed"
  std::uint64_t declared_points = 0;
  std::uint64_t non_finite_dropped = 0;  // points whose x, y or z is NaN or infinite
  std::uint64_t loaded_points = 0;       // before voxel downsampling
  std::vector<std::string> fields;       // every stored field, in file order
  bool fast_path = false;                // the float32 conversion loop served the data
};

// Loads `path`. Points with a non-finite coordinate are dropped; normals and
// curvature are kept when the file has them; a cloud without colour is white.
// Throws InputError(file, line, what) for anything malformed: unknown format,
// bad or hostile header, counts beyond the file's size, truncated data,
// missing x/y/z. Never allocates more than the file's size can justify.
PointCloud load_point_cloud(const std::filesystem::path& path, const CloudLoadOptions& options = {},
                            CloudLoadReport* report = nullptr);

// The format-specific loaders behind load_point_cloud (same contract, no voxel step).
PointCloud load_ply(const std::filesystem::path& path, CloudLoadReport* report = nullptr);
PointCloud load_pcd(const std::filesystem::path& path, CloudLoadReport* report = nullptr);

}  // namespace handloco::render
