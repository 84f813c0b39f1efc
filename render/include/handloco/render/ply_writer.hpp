#pragma once
// Writing a PointCloud as PLY in RTAB-Map's export layout: float x y z, uchar
// red green blue [alpha], then float normal_x normal_y normal_z and curvature
// when the cloud has them (31 bytes a point with normals and curvature).

#include <filesystem>

#include "handloco/render/ply_header.hpp"
#include "handloco/render/point_cloud.hpp"

namespace handloco::render {

struct PlyWriteOptions {
  PlyEncoding encoding = PlyEncoding::BinaryLittleEndian;
  bool alpha = false;  // add `property uchar alpha` after blue
  std::string comment = "handloco";
};

// Through <path>.tmp and a rename (atomic_file.hpp): the path holds the whole
// file or what it held before. Throws InputError naming the file if it cannot
// be written, std::invalid_argument for an inconsistent cloud.
void write_ply(const PointCloud& cloud, const std::filesystem::path& path, const PlyWriteOptions& options = {});

}  // namespace handloco::render
