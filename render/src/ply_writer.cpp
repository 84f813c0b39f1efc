// PLY output, batched so a 10 M-point cloud is written with a few large writes.

#include "handloco/render/ply_writer.hpp"

#include <bit>
#include <charconv>
#include <cstring>
#include <string>
#include <vector>

#include "handloco/io/atomic_file.hpp"

namespace handloco::render {

namespace {

void put_float(std::vector<char>& out, float value, bool big_endian) {
  std::uint32_t bits = std::bit_cast<std::uint32_t>(value);
  if (big_endian) bits = __builtin_bswap32(bits);
  char bytes[4];
  std::memcpy(bytes, &bits, 4);
  out.insert(out.end(), bytes, bytes + 4);
}

void put_text(std::vector<char>& out, float value) {
  char text[32];
  // Shortest text that reads back as the same float.
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.insert(out.end(), text, result.ptr);
}

void put_text(std::vector<char>& out, unsigned value) {
  char text[8];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.insert(out.end(), text, result.ptr);
}

}  // namespace

void write_ply(const PointCloud& cloud, const std::filesystem::path& path, const PlyWriteOptions& options) {
  check_consistent(cloud);
  std::string header = "ply\nformat " + std::string(ply_encoding_name(options.encoding)) + " 1.0\n";
  if (!options.comment.empty()) header += "comment " + options.comment + "\n";
  header += "element vertex " + std::to_string(cloud.size()) + "\n";
  header += "property float x\nproperty float y\nproperty float z\n";
  header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (options.alpha) header += "property uchar alpha\n";
  if (cloud.has_normals()) header += "property float normal_x\nproperty float normal_y\nproperty float normal_z\n";
  if (cloud.has_curvature()) header += "property float curvature\n";
  header += "end_header\n";

  AtomicOutputFile file(path);
  std::ostream& stream = file.stream();
  stream.write(header.data(), static_cast<std::streamsize>(header.size()));

  const bool ascii = options.encoding == PlyEncoding::Ascii;
  const bool big = options.encoding == PlyEncoding::BinaryBigEndian;
  constexpr std::size_t kBatch = 1 << 16;
  std::vector<char> out;
  out.reserve(kBatch * 64);
  for (std::size_t begin = 0; begin < cloud.size(); begin += kBatch) {
    out.clear();
    const std::size_t end = std::min(cloud.size(), begin + kBatch);
    for (std::size_t i = begin; i < end; ++i) {
      const CloudVertex& v = cloud.vertices[i];
      const float floats_before[3] = {v.x, v.y, v.z};
      const std::uint8_t channels[4] = {v.r, v.g, v.b, v.a};
      const std::size_t channel_count = options.alpha ? 4 : 3;
      float floats_after[4];
      std::size_t after = 0;
      if (cloud.has_normals()) {
        floats_after[after++] = cloud.normals[i].x();
        floats_after[after++] = cloud.normals[i].y();
        floats_after[after++] = cloud.normals[i].z();
      }
      if (cloud.has_curvature()) floats_after[after++] = cloud.curvature[i];
      if (ascii) {
        for (float f : floats_before) {
          put_text(out, f);
          out.push_back(' ');
        }
        for (std::size_t c = 0; c < channel_count; ++c) {
          put_text(out, unsigned{channels[c]});
          out.push_back(c + 1 < channel_count || after > 0 ? ' ' : '\n');
        }
        for (std::size_t k = 0; k < after; ++k) {
          put_text(out, floats_after[k]);
          out.push_back(k + 1 < after ? ' ' : '\n');
        }
      } else {
        for (float f : floats_before) put_float(out, f, big);
        out.insert(out.end(), reinterpret_cast<const char*>(channels), reinterpret_cast<const char*>(channels) + channel_count);
        for (std::size_t k = 0; k < after; ++k) put_float(out, floats_after[k], big);
      }
    }
    stream.write(out.data(), static_cast<std::streamsize>(out.size()));
  }
  file.commit();
}

}  // namespace handloco::render
