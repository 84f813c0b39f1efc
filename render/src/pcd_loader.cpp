// PCD bodies: binary records streamed through CloudBuilder; binary_compressed
// decompressed (LZF) and decoded from its field-major blocks; ASCII lines
// parsed into records first.

#include <algorithm>
#include <cstring>
#include <fstream>
#include <vector>

#include "handloco/io/input_error.hpp"
#include "handloco/render/ascii_records.hpp"
#include "handloco/render/binary_file.hpp"
#include "handloco/render/cloud_loader.hpp"
#include "handloco/render/header_text.hpp"
#include "handloco/render/lzf.hpp"
#include "handloco/render/pcd_header.hpp"
#include "handloco/render/point_decoder.hpp"

namespace handloco::render {

namespace {

// Fields as point-major records: offsets in header order, step = record size.
std::vector<StoredField> record_fields(const PcdHeader& header) {
  std::vector<StoredField> fields;
  const std::size_t record_size = header.record_size();
  std::size_t offset = 0;
  for (const PcdField& field : header.fields) {
    fields.push_back(StoredField{field.name, field.type, field.count, FieldAccess{field.type, offset, record_size}, header.fields_line});
    offset += field.bytes();
  }
  return fields;
}

// binary_compressed stores each field's values for all points as one block,
// in header order, padding ("_") left out (PCL's writer and reader agree on this).
std::vector<StoredField> block_fields(const PcdHeader& header, std::uint64_t& total_bytes, const std::string& file) {
  std::vector<StoredField> fields;
  std::uint64_t offset = 0;
  for (const PcdField& field : header.fields) {
    if (field.name == "_") continue;
    if (header.points != 0 && field.bytes() > (UINT64_MAX - offset) / header.points) {
      throw InputError(file, header.data_line, "POINTS " + std::to_string(header.points) + " x the fields' size overflows");
    }
    fields.push_back(StoredField{field.name, field.type, field.count,
                                 FieldAccess{field.type, static_cast<std::size_t>(offset), field.bytes()}, header.fields_line});
    offset += field.bytes() * header.points;
  }
  total_bytes = offset;
  return fields;
}

std::uint32_t read_u32_le(const std::byte* p) {
  std::uint32_t value = 0;
  std::memcpy(&value, p, 4);
  return value;
}

}  // namespace

PointCloud load_pcd(const std::filesystem::path& path, CloudLoadReport* report) {
  const BinaryFile file(path);
  const std::string& name = file.name();
  const std::string head = file.read_head(kMaxHeaderBytes);
  if (!looks_like_pcd(head)) throw InputError(name, 1, "not a PCD file: it does not start with a '# .PCD' comment, VERSION or FIELDS");
  const PcdHeader header = parse_pcd_header(head, file.size(), name);
  const std::uint64_t body_bytes = file.size() - header.data_offset;

  CloudLoadReport found;
  found.format = "pcd";
  found.encoding = std::string(pcd_encoding_name(header.encoding));
  found.declared_points = header.points;
  for (const PcdField& field : header.fields) found.fields.push_back(field.name);

  PointCloud cloud;
  const std::size_t record_size = header.record_size();
  switch (header.encoding) {
    case PcdEncoding::Binary: {
      const std::vector<StoredField> fields = record_fields(header);
      const CloudFieldMap map = map_cloud_fields(fields, name, header.data_line);
      if (header.points > body_bytes / record_size) {
        throw InputError(name, header.data_line, "POINTS " + std::to_string(header.points) + " of " + std::to_string(record_size) +
                                                     " bytes but only " + std::to_string(body_bytes) +
                                                     " bytes follow the header (truncated or corrupt file)");
      }
      CloudBuilder builder(map, static_cast<std::size_t>(header.points));
      for_each_record_batch(file, header.data_offset, header.points, record_size,
                            [&](const std::byte* records, std::size_t n) { builder.append(records, n, false); });
      found.fast_path = builder.uses_fast_path();
      found.non_finite_dropped = builder.dropped();
      cloud = builder.take();
      break;
    }
    case PcdEncoding::BinaryCompressed: {
      std::uint64_t expected = 0;
      const std::vector<StoredField> fields = block_fields(header, expected, name);
      const CloudFieldMap map = map_cloud_fields(fields, name, header.data_line);
      if (body_bytes < 8) throw InputError(name, header.data_line, "binary_compressed data lacks its 8-byte size prefix");
      std::byte sizes[8];
      file.read_at(header.data_offset, sizes);
      const std::uint32_t compressed_size = read_u32_le(sizes);
      const std::uint32_t uncompressed_size = read_u32_le(sizes + 4);
      if (compressed_size > body_bytes - 8) {
        throw InputError(name, header.data_line, "compressed size " + std::to_string(compressed_size) + " but only " +
                                                     std::to_string(body_bytes - 8) + " bytes follow (truncated file)");
      }
      if (uncompressed_size != expected) {
        throw InputError(name, header.data_line, "uncompressed size " + std::to_string(uncompressed_size) + " but POINTS " +
                                                     std::to_string(header.points) + " x the fields' size is " + std::to_string(expected));
      }
      if (uncompressed_size > std::uint64_t{compressed_size} * kLzfMaxExpansion) {
        throw InputError(name, header.data_line, "uncompressed size " + std::to_string(uncompressed_size) + " is more than LZF can expand " +
                                                     std::to_string(compressed_size) + " bytes to (corrupt size prefix)");
      }
      std::vector<std::byte> unpacked(uncompressed_size);
      {
        std::vector<std::byte> packed(compressed_size);
        file.read_at(header.data_offset + 8, packed);
        const LzfResult result = lzf_decompress(packed, unpacked);
        if (!result.ok()) throw InputError(name, header.data_line, "corrupt binary_compressed data: " + result.error);
        if (result.written != uncompressed_size) {
          throw InputError(name, header.data_line, "binary_compressed data expands to " + std::to_string(result.written) +
                                                       " bytes, the header says " + std::to_string(uncompressed_size));
        }
      }
      CloudBuilder builder(map, static_cast<std::size_t>(header.points));
      builder.append(unpacked.data(), static_cast<std::size_t>(header.points), false);
      found.fast_path = builder.uses_fast_path();
      found.non_finite_dropped = builder.dropped();
      cloud = builder.take();
      break;
    }
    case PcdEncoding::Ascii: {
      const std::vector<StoredField> fields = record_fields(header);
      const CloudFieldMap map = map_cloud_fields(fields, name, header.data_line);
      const AsciiRecordParser parser(fields, record_size);
      // No more lines fit (a value and a separator each): a hostile POINTS cannot size the cloud.
      const std::uint64_t most = (body_bytes + 1) / (2 * parser.words_per_line());
      std::ifstream in(path, std::ios::binary);
      in.seekg(static_cast<std::streamoff>(header.data_offset));
      if (!in) throw InputError(name, 0, "cannot read after the header");
      CloudBuilder builder(map, static_cast<std::size_t>(std::min(header.points, most)));
      constexpr std::size_t kBatch = 4096;
      std::vector<std::byte> records(kBatch * record_size);
      std::size_t batched = 0;
      std::uint64_t parsed = 0;
      std::int64_t line = header.data_line;
      std::string text;
      while (std::getline(in, text)) {
        ++line;
        if (text.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank lines carry no point (PCL skips them too)
        if (parsed == header.points) throw InputError(name, line, "more points than POINTS " + std::to_string(header.points));
        parser.parse(text, records.data() + batched * record_size, name, line);
        ++parsed;
        if (++batched == kBatch) {
          builder.append(records.data(), batched, false);
          batched = 0;
        }
      }
      if (parsed != header.points) {
        // The line where the next point should have been, as the PLY loader reports it.
        throw InputError(name, line + 1, "file ends after " + std::to_string(parsed) + " of the " + std::to_string(header.points) + " points");
      }
      builder.append(records.data(), batched, false);
      found.non_finite_dropped = builder.dropped();
      cloud = builder.take();
      break;
    }
  }
  found.loaded_points = cloud.size();
  if (report != nullptr) *report = std::move(found);
  return cloud;
}

}  // namespace handloco::render
