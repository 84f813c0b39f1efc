// The only file that includes PCL (its headers are SYSTEM through the imported
// targets: PCL 1.13 does not compile cleanly under -Wpedantic -Wconversion).

#include "handloco/render/pcl_reference.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <string>

#include "handloco/io/input_error.hpp"

namespace handloco::render {

namespace {

double read_value(const std::uint8_t* p, std::uint8_t datatype) {
  auto as = [p](auto zero) {
    decltype(zero) value;
    std::memcpy(&value, p, sizeof value);
    return static_cast<double>(value);
  };
  switch (datatype) {
    case pcl::PCLPointField::INT8: return as(std::int8_t{});
    case pcl::PCLPointField::UINT8: return as(std::uint8_t{});
    case pcl::PCLPointField::INT16: return as(std::int16_t{});
    case pcl::PCLPointField::UINT16: return as(std::uint16_t{});
    case pcl::PCLPointField::INT32: return as(std::int32_t{});
    case pcl::PCLPointField::UINT32: return as(std::uint32_t{});
    case pcl::PCLPointField::INT64: return as(std::int64_t{});
    case pcl::PCLPointField::UINT64: return as(std::uint64_t{});
    case pcl::PCLPointField::FLOAT32: return as(float{});
    case pcl::PCLPointField::FLOAT64: return as(double{});
    default: return std::nan("");
  }
}

const pcl::PCLPointField* field_named(const pcl::PCLPointCloud2& blob, const char* name) {
  for (const pcl::PCLPointField& field : blob.fields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

PointCloud from_blob(const pcl::PCLPointCloud2& blob, const std::string& file) {
  const auto* fx = field_named(blob, "x");
  const auto* fy = field_named(blob, "y");
  const auto* fz = field_named(blob, "z");
  if (fx == nullptr || fy == nullptr || fz == nullptr) throw InputError(file, 0, "PCL: no x, y, z fields");
  const auto* rgba = field_named(blob, "rgba");
  const auto* rgb = rgba != nullptr ? rgba : field_named(blob, "rgb");
  const auto* nx = field_named(blob, "normal_x");
  const auto* ny = field_named(blob, "normal_y");
  const auto* nz = field_named(blob, "normal_z");
  const auto* curvature = field_named(blob, "curvature");
  const bool normals = nx != nullptr && ny != nullptr && nz != nullptr;

  const std::size_t points = static_cast<std::size_t>(blob.width) * blob.height;
  PointCloud cloud;
  for (std::size_t i = 0; i < points; ++i) {
    const std::uint8_t* record = blob.data.data() + i * blob.point_step;
    auto value = [record](const pcl::PCLPointField* f) { return read_value(record + f->offset, f->datatype); };
    const auto x = static_cast<float>(value(fx));
    const auto y = static_cast<float>(value(fy));
    const auto z = static_cast<float>(value(fz));
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) continue;
    CloudVertex v(x, y, z, 255, 255, 255, 255);
    if (rgb != nullptr) {
      std::uint32_t word = 0;
      std::memcpy(&word, record + rgb->offset, 4);
      v.b = static_cast<std::uint8_t>(word & 0xffu);
      v.g = static_cast<std::uint8_t>((word >> 8) & 0xffu);
      v.r = static_cast<std::uint8_t>((word >> 16) & 0xffu);
      v.a = rgb == rgba ? static_cast<std::uint8_t>(word >> 24) : std::uint8_t{255};
    }
    cloud.vertices.push_back(v);
    if (normals) {
      cloud.normals.emplace_back(static_cast<float>(value(nx)), static_cast<float>(value(ny)), static_cast<float>(value(nz)));
    }
    if (curvature != nullptr) cloud.curvature.push_back(static_cast<float>(value(curvature)));
  }
  return cloud;
}

template <typename PointT>
void save_typed(const pcl::PointCloud<PointT>& cloud, const std::string& file, PclFileFormat format) {
  int status = 0;
  switch (format) {
    case PclFileFormat::PcdAscii: status = pcl::io::savePCDFileASCII(file, cloud); break;
    case PclFileFormat::PcdBinary: status = pcl::io::savePCDFileBinary(file, cloud); break;
    case PclFileFormat::PcdBinaryCompressed: status = pcl::io::savePCDFileBinaryCompressed(file, cloud); break;
    case PclFileFormat::PlyAscii: status = pcl::io::savePLYFileASCII(file, cloud); break;
    case PclFileFormat::PlyBinary: status = pcl::io::savePLYFileBinary(file, cloud); break;
  }
  if (status < 0) throw InputError(file, 0, "PCL could not write it (status " + std::to_string(status) + ")");
}

template <typename PointT>
void set_colour(PointT& p, const CloudVertex& v) {
  p.r = v.r;
  p.g = v.g;
  p.b = v.b;
  p.a = v.a;
}

// The cloud as PCL points of PointT, saved: position and colour, and what
// `rest(point, i)` sets.
template <typename PointT, typename Rest>
void save_as(const PointCloud& cloud, const std::string& file, PclFileFormat format, Rest rest) {
  pcl::PointCloud<PointT> out;
  out.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const CloudVertex& v = cloud.vertices[i];
    PointT& p = out[i];
    p.x = v.x;
    p.y = v.y;
    p.z = v.z;
    set_colour(p, v);
    rest(p, i);
  }
  save_typed(out, file, format);
}

}  // namespace

PointCloud load_point_cloud_with_pcl(const std::filesystem::path& path) {
  const std::string file = path.string();
  pcl::PCLPointCloud2 blob;
  const std::string extension = path.extension().string();
  int status = -1;
  if (extension == ".ply") {
    status = pcl::io::loadPLYFile(file, blob);
  } else if (extension == ".pcd") {
    status = pcl::io::loadPCDFile(file, blob);
  } else {
    throw InputError(file, 0, "PCL reference reader: expected a .ply or .pcd file name");
  }
  if (status < 0) throw InputError(file, 0, "PCL could not read it (status " + std::to_string(status) + ")");
  return from_blob(blob, file);
}

void save_point_cloud_with_pcl(const PointCloud& cloud, const std::filesystem::path& path, PclFileFormat format, bool alpha) {
  check_consistent(cloud);
  const std::string file = path.string();
  if (cloud.has_normals()) {
    save_as<pcl::PointXYZRGBNormal>(cloud, file, format, [&](pcl::PointXYZRGBNormal& p, std::size_t i) {
      p.normal_x = cloud.normals[i].x();
      p.normal_y = cloud.normals[i].y();
      p.normal_z = cloud.normals[i].z();
      p.curvature = cloud.has_curvature() ? cloud.curvature[i] : 0.0f;
    });
  } else if (alpha) {
    save_as<pcl::PointXYZRGBA>(cloud, file, format, [](pcl::PointXYZRGBA&, std::size_t) {});
  } else {
    save_as<pcl::PointXYZRGB>(cloud, file, format, [](pcl::PointXYZRGB&, std::size_t) {});
  }
}

}  // namespace handloco::render
