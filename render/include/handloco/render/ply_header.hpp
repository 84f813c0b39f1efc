#pragma once
// The PLY header (http://paulbourke.net/dataformats/ply/): format, elements
// and their properties, parsed and checked before any data is touched.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "handloco/render/cloud_fields.hpp"

namespace handloco::render {

enum class PlyEncoding : std::uint8_t { Ascii, BinaryLittleEndian, BinaryBigEndian };
std::string_view ply_encoding_name(PlyEncoding encoding);  // as in the header: "binary_little_endian", ...

struct PlyProperty {
  std::string name;
  ScalarType type = ScalarType::Float32;  // of the items, for a list
  bool is_list = false;
  ScalarType list_count_type = ScalarType::UInt8;
  std::int64_t line = 0;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  std::int64_t line = 0;

  bool has_list() const;
  // Bytes per binary record (no list properties).
  std::size_t record_size() const;
};

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::BinaryLittleEndian;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;        // first byte after end_header's newline
  std::int64_t end_header_line = 0;   // line number of end_header
};

// Parses the header at the start of `head` (the file's first bytes; the whole
// header must be inside them). Throws InputError(file, line, what) for a first
// line other than `ply`, a missing or unknown format, an unknown keyword or
// type, a bad count, a property outside an element, a duplicated element, or a
// header that does not end.
PlyHeader parse_ply_header(std::string_view head, std::uint64_t file_size, const std::string& file);

// PLY's type names (char uchar short ushort int uint float double and the
// int8 .. float64 spellings); false for anything else.
bool parse_ply_type(std::string_view word, ScalarType& type);

}  // namespace handloco::render
