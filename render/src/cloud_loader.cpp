// Format recognition by content, then the format's loader and the optional voxel step.

#include "handloco/render/cloud_loader.hpp"

#include "handloco/io/input_error.hpp"
#include "handloco/render/binary_file.hpp"
#include "handloco/render/header_text.hpp"
#include "handloco/render/pcd_header.hpp"
#include "handloco/render/voxel_downsample.hpp"

namespace handloco::render {

void turn_to_world(PointCloud& cloud, MapAxes axes) {
  if (axes == MapAxes::YUp) return;
  const Eigen::Matrix3f r = world_from_map(axes).orientation.toRotationMatrix().cast<float>();
  for (CloudVertex& v : cloud.vertices) {
    const Eigen::Vector3f p = r * Eigen::Vector3f(v.x, v.y, v.z);
    v.x = p.x();
    v.y = p.y();
    v.z = p.z();
  }
  for (Eigen::Vector3f& n : cloud.normals) n = r * n;
}

PointCloud load_point_cloud(const std::filesystem::path& path, const CloudLoadOptions& options, CloudLoadReport* report) {
  std::string head;
  {
    const BinaryFile file(path);
    head = file.read_head(256);
  }
  PointCloud cloud;
  if (head.starts_with("ply\n") || head.starts_with("ply\r\n")) {
    cloud = load_ply(path, report);
  } else if (looks_like_pcd(head)) {
    cloud = load_pcd(path, report);
  } else {
    throw InputError(path.string(), 0, "neither PLY (first line 'ply') nor PCD ('# .PCD', VERSION or FIELDS): starts with " +
                                           quote_word(head.substr(0, 16)));
  }
  turn_to_world(cloud, options.axes);
  if (options.voxel_size > 0.0f) cloud = voxel_downsample(cloud, options.voxel_size);
  return cloud;
}

}  // namespace handloco::render
