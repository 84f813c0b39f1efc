// PLY header parsing.

#include "handloco/render/ply_header.hpp"

#include <array>
#include <utility>

#include "handloco/io/input_error.hpp"
#include "handloco/render/header_text.hpp"

namespace handloco::render {

std::string_view ply_encoding_name(PlyEncoding encoding) {
  switch (encoding) {
    case PlyEncoding::Ascii: return "ascii";
    case PlyEncoding::BinaryLittleEndian: return "binary_little_endian";
    case PlyEncoding::BinaryBigEndian: return "binary_big_endian";
  }
  return "?";
}

bool PlyElement::has_list() const {
  for (const PlyProperty& property : properties) {
    if (property.is_list) return true;
  }
  return false;
}

std::size_t PlyElement::record_size() const {
  std::size_t size = 0;
  for (const PlyProperty& property : properties) size += scalar_size(property.type);
  return size;
}

bool parse_ply_type(std::string_view word, ScalarType& type) {
  static constexpr std::array<std::pair<std::string_view, ScalarType>, 16> kTypes{{
      {"char", ScalarType::Int8},     {"int8", ScalarType::Int8},       {"uchar", ScalarType::UInt8},
      {"uint8", ScalarType::UInt8},   {"short", ScalarType::Int16},     {"int16", ScalarType::Int16},
      {"ushort", ScalarType::UInt16}, {"uint16", ScalarType::UInt16},   {"int", ScalarType::Int32},
      {"int32", ScalarType::Int32},   {"uint", ScalarType::UInt32},     {"uint32", ScalarType::UInt32},
      {"float", ScalarType::Float32}, {"float32", ScalarType::Float32}, {"double", ScalarType::Float64},
      {"float64", ScalarType::Float64},
  }};
  for (const auto& [name, value] : kTypes) {
    if (word == name) {
      type = value;
      return true;
    }
  }
  return false;
}

PlyHeader parse_ply_header(std::string_view head, std::uint64_t file_size, const std::string& file) {
  HeaderLines lines(head, file_size, file);
  const auto first = lines.next();
  if (!first || *first != "ply") {
    throw InputError(file, 1, "not a PLY file: the first line is " + quote_word(first.value_or(head.substr(0, 16))) + ", expected 'ply'");
  }
  PlyHeader header;
  bool have_format = false;
  for (;;) {
    const auto line = lines.next();
    if (!line) lines.fail_unterminated("end_header");
    const std::vector<std::string_view> words = split_words(*line);
    if (words.empty()) continue;  // tolerated: some writers leave blank lines
    const std::string_view keyword = words[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      if (words.size() != 1) lines.fail("end_header followed by " + quote_word(words[1]));
      if (!have_format) lines.fail("end_header before any format line");
      header.data_offset = lines.offset();
      header.end_header_line = lines.line_number();
      return header;
    }
    if (keyword == "format") {
      if (have_format) lines.fail("a second format line");
      if (words.size() != 3) lines.fail("format line needs an encoding and a version, e.g. 'format binary_little_endian 1.0'");
      constexpr std::array kEncodings{PlyEncoding::Ascii, PlyEncoding::BinaryLittleEndian, PlyEncoding::BinaryBigEndian};
      const auto encoding = from_name(words[1], kEncodings, ply_encoding_name);
      if (!encoding) {
        lines.fail("unknown PLY format " + quote_word(words[1]) + " (ascii, binary_little_endian or binary_big_endian)");
      }
      header.encoding = *encoding;
      if (words[2] != "1.0" && words[2] != "1") lines.fail("unsupported PLY version " + quote_word(words[2]) + " (1.0)");
      have_format = true;
      continue;
    }
    if (keyword == "element") {
      if (words.size() != 3) lines.fail("element line needs a name and a count, e.g. 'element vertex 1000'");
      const auto count = parse_count(words[2]);
      if (!count) lines.fail("element " + quote_word(words[1]) + " has count " + quote_word(words[2]) + ", expected a non-negative integer");
      for (const PlyElement& element : header.elements) {
        if (element.name == words[1]) lines.fail("element " + quote_word(words[1]) + " declared twice (first on line " + std::to_string(element.line) + ")");
      }
      header.elements.push_back(PlyElement{std::string(words[1]), *count, {}, lines.line_number()});
      continue;
    }
    if (keyword == "property") {
      if (header.elements.empty()) lines.fail("property before any element");
      PlyProperty property;
      property.line = lines.line_number();
      if (words.size() >= 2 && words[1] == "list") {
        if (words.size() != 5) lines.fail("list property needs a count type, an item type and a name");
        property.is_list = true;
        if (!parse_ply_type(words[2], property.list_count_type)) lines.fail("unknown PLY type " + quote_word(words[2]));
        if (is_floating(property.list_count_type)) lines.fail("list count type " + quote_word(words[2]) + " must be an integer type");
        if (!parse_ply_type(words[3], property.type)) lines.fail("unknown PLY type " + quote_word(words[3]));
        property.name = std::string(words[4]);
      } else {
        if (words.size() != 3) lines.fail("property line needs a type and a name, e.g. 'property float x'");
        if (!parse_ply_type(words[1], property.type)) lines.fail("unknown PLY type " + quote_word(words[1]));
        property.name = std::string(words[2]);
      }
      header.elements.back().properties.push_back(std::move(property));
      continue;
    }
    lines.fail("unknown PLY header keyword " + quote_word(keyword));
  }
}

}  // namespace handloco::render
