#pragma once
// PCL 1.13's own readers and writers, kept behind this header (one .cpp, the
// handloco_pcl_reference library): the reference the project's loaders are
// checked against point for point, and a writer of genuine PCL files for the
// tests. Nothing here is on the renderer's load path.

#include <filesystem>

#include "handloco/render/point_cloud.hpp"

namespace handloco::render {

// pcl::io::loadPLYFile / loadPCDFile (chosen by extension, .ply or .pcd) into
// a pcl::PCLPointCloud2, converted with the loaders' rules: points with a
// non-finite coordinate dropped, PCL's rgb word unpacked (alpha 255 for `rgb`,
// stored for `rgba`), normals and curvature kept when present. Throws
// InputError if PCL reports a failure.
PointCloud load_point_cloud_with_pcl(const std::filesystem::path& path);

enum class PclFileFormat { PcdAscii, PcdBinary, PcdBinaryCompressed, PlyAscii, PlyBinary };

// Writes through PCL: pcl::PointXYZRGBNormal when the cloud has normals
// (curvature 0 where it has none), else pcl::PointXYZRGBA when `alpha`, else
// pcl::PointXYZRGB. Throws InputError if PCL reports a failure.
void save_point_cloud_with_pcl(const PointCloud& cloud, const std::filesystem::path& path, PclFileFormat format, bool alpha = false);

}  // namespace handloco::render
