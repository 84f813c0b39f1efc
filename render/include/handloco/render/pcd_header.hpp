#pragma once
// The PCD header (PCL's Point Cloud Data format, v0.5-0.7): fields, their
// sizes, types and counts, the point count and the data encoding.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "handloco/render/cloud_fields.hpp"

namespace handloco::render {

enum class PcdEncoding : std::uint8_t { Ascii, Binary, BinaryCompressed };
std::string_view pcd_encoding_name(PcdEncoding encoding);  // "ascii", "binary", "binary_compressed"

struct PcdField {
  std::string name;  // "_" marks padding (PCL writes it for gaps in binary records)
  ScalarType type = ScalarType::Float32;
  std::size_t count = 1;
  std::size_t bytes() const { return scalar_size(type) * count; }
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0;
  std::uint64_t height = 1;
  std::uint64_t points = 0;
  PcdEncoding encoding = PcdEncoding::Ascii;
  std::size_t data_offset = 0;   // first byte after the DATA line
  std::int64_t fields_line = 0;  // for errors about fields
  std::int64_t data_line = 0;    // line number of DATA

  // Bytes of one point-major record (padding included).
  std::size_t record_size() const;
};

// Parses the header at the start of `head` up to and including the DATA line.
// Throws InputError(file, line, what) for unknown keywords, FIELDS / SIZE /
// TYPE / COUNT that disagree in length or hold bad values (sizes 1, 2, 4, 8;
// types I U F; F only 4 or 8 bytes), WIDTH x HEIGHT != POINTS, an unknown DATA
// encoding, or a header that does not end.
PcdHeader parse_pcd_header(std::string_view head, std::uint64_t file_size, const std::string& file);

// True when `head` starts like a PCD file (a `# .PCD` comment, or VERSION or FIELDS first).
bool looks_like_pcd(std::string_view head);

}  // namespace handloco::render
