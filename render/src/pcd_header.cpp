// PCD header parsing.

#include "handloco/render/pcd_header.hpp"

#include <array>
#include <optional>

#include "handloco/io/input_error.hpp"
#include "handloco/render/header_text.hpp"

namespace handloco::render {

std::string_view pcd_encoding_name(PcdEncoding encoding) {
  switch (encoding) {
    case PcdEncoding::Ascii: return "ascii";
    case PcdEncoding::Binary: return "binary";
    case PcdEncoding::BinaryCompressed: return "binary_compressed";
  }
  return "?";
}

std::size_t PcdHeader::record_size() const {
  std::size_t size = 0;
  for (const PcdField& field : fields) size += field.bytes();
  return size;
}

bool looks_like_pcd(std::string_view head) {
  if (head.starts_with("# .PCD")) return true;
  // Skip comment lines, then look at the first keyword.
  std::size_t pos = 0;
  while (pos < head.size() && head[pos] == '#') {
    const std::size_t newline = head.find('\n', pos);
    if (newline == std::string_view::npos) return false;
    pos = newline + 1;
  }
  const std::string_view rest = head.substr(pos);
  return rest.starts_with("VERSION") || rest.starts_with("FIELDS");
}

namespace {

// The scalar type for a TYPE letter and SIZE; an empty error means success.
ScalarType pcd_type(char letter, std::uint64_t size, std::string& error) {
  switch (letter) {
    case 'I':
      if (size == 1) return ScalarType::Int8;
      if (size == 2) return ScalarType::Int16;
      if (size == 4) return ScalarType::Int32;
      if (size == 8) return ScalarType::Int64;
      break;
    case 'U':
      if (size == 1) return ScalarType::UInt8;
      if (size == 2) return ScalarType::UInt16;
      if (size == 4) return ScalarType::UInt32;
      if (size == 8) return ScalarType::UInt64;
      break;
    case 'F':
      if (size == 4) return ScalarType::Float32;
      if (size == 8) return ScalarType::Float64;
      error = "TYPE F with SIZE " + std::to_string(size) + " (floats are 4 or 8 bytes)";
      return ScalarType::Float32;
    default:
      error = "unknown TYPE " + quote_word(std::string_view(&letter, 1)) + " (I, U or F)";
      return ScalarType::Float32;
  }
  error = "SIZE " + std::to_string(size) + " (1, 2, 4 or 8)";
  return ScalarType::Float32;
}

}  // namespace

PcdHeader parse_pcd_header(std::string_view head, std::uint64_t file_size, const std::string& file) {
  HeaderLines lines(head, file_size, file);
  PcdHeader header;
  std::vector<std::string_view> names, sizes, types, counts;
  std::int64_t sizes_line = 0, types_line = 0, counts_line = 0;
  std::optional<std::uint64_t> width, height, points;
  auto single_count = [&](const std::vector<std::string_view>& words) {
    if (words.size() != 2) lines.fail(std::string(words[0]) + " needs one value");
    const auto value = parse_count(words[1]);
    if (!value) lines.fail(std::string(words[0]) + " " + quote_word(words[1]) + " is not a non-negative integer");
    return *value;
  };
  for (;;) {
    const auto line = lines.next();
    if (!line) lines.fail_unterminated("DATA");
    if (line->empty() || line->front() == '#') continue;
    std::vector<std::string_view> words = split_words(*line);
    if (words.empty()) continue;
    const std::string_view keyword = words[0];
    if (keyword == "VERSION") continue;  // 0.5 .. 0.7 share everything read here
    if (keyword == "FIELDS" || keyword == "COLUMNS") {
      if (words.size() < 2) lines.fail("FIELDS lists no fields");
      names.assign(words.begin() + 1, words.end());
      header.fields_line = lines.line_number();
    } else if (keyword == "SIZE") {
      sizes.assign(words.begin() + 1, words.end());
      sizes_line = lines.line_number();
    } else if (keyword == "TYPE") {
      types.assign(words.begin() + 1, words.end());
      types_line = lines.line_number();
    } else if (keyword == "COUNT") {
      counts.assign(words.begin() + 1, words.end());
      counts_line = lines.line_number();
    } else if (keyword == "WIDTH") {
      width = single_count(words);
    } else if (keyword == "HEIGHT") {
      height = single_count(words);
    } else if (keyword == "POINTS") {
      points = single_count(words);
    } else if (keyword == "VIEWPOINT") {
      if (words.size() != 8) lines.fail("VIEWPOINT needs 7 values (tx ty tz qw qx qy qz)");
    } else if (keyword == "DATA") {
      if (words.size() != 2) lines.fail("DATA needs one encoding (ascii, binary or binary_compressed)");
      constexpr std::array kEncodings{PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed};
      const auto encoding = from_name(words[1], kEncodings, pcd_encoding_name);
      if (!encoding) lines.fail("unknown DATA encoding " + quote_word(words[1]) + " (ascii, binary or binary_compressed)");
      header.encoding = *encoding;
      header.data_offset = lines.offset();
      header.data_line = lines.line_number();
      break;
    } else {
      lines.fail("unknown PCD header keyword " + quote_word(keyword));
    }
  }

  if (names.empty()) throw InputError(file, header.data_line, "no FIELDS line before DATA");
  if (sizes.size() != names.size()) {
    throw InputError(file, sizes_line != 0 ? sizes_line : header.data_line,
                     "SIZE has " + std::to_string(sizes.size()) + " values for " + std::to_string(names.size()) + " FIELDS");
  }
  if (types.size() != names.size()) {
    throw InputError(file, types_line != 0 ? types_line : header.data_line,
                     "TYPE has " + std::to_string(types.size()) + " values for " + std::to_string(names.size()) + " FIELDS");
  }
  if (!counts.empty() && counts.size() != names.size()) {
    throw InputError(file, counts_line, "COUNT has " + std::to_string(counts.size()) + " values for " + std::to_string(names.size()) + " FIELDS");
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    PcdField field;
    field.name = std::string(names[i]);
    const auto size = parse_count(sizes[i]);
    if (!size) throw InputError(file, sizes_line, "SIZE " + quote_word(sizes[i]) + " for field '" + field.name + "' is not a number");
    if (types[i].size() != 1) throw InputError(file, types_line, "TYPE " + quote_word(types[i]) + " for field '" + field.name + "' (I, U or F)");
    std::string error;
    field.type = pcd_type(types[i][0], *size, error);
    if (!error.empty()) throw InputError(file, types_line, error + " for field '" + field.name + "'");
    if (!counts.empty()) {
      const auto count = parse_count(counts[i]);
      if (!count || *count == 0 || *count > (std::uint64_t{1} << 20)) {
        throw InputError(file, counts_line, "COUNT " + quote_word(counts[i]) + " for field '" + field.name + "' (expected 1 .. 1048576)");
      }
      field.count = static_cast<std::size_t>(*count);
    }
    header.fields.push_back(std::move(field));
  }

  header.height = height.value_or(1);
  if (!width && !points) throw InputError(file, header.data_line, "neither WIDTH nor POINTS given");
  header.width = width.value_or(header.height == 0 ? 0 : *points / header.height);
  if (header.height != 0 && header.width > UINT64_MAX / header.height) {
    throw InputError(file, header.data_line, "WIDTH x HEIGHT overflows");
  }
  const std::uint64_t organised = header.width * header.height;
  header.points = points.value_or(organised);
  if (header.points != organised) {
    throw InputError(file, header.data_line, "WIDTH " + std::to_string(header.width) + " x HEIGHT " + std::to_string(header.height) +
                                                 " = " + std::to_string(organised) + " but POINTS " + std::to_string(header.points));
  }
  return header;
}

}  // namespace handloco::render
