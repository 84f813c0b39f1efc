// PLY bodies: binary records streamed through CloudBuilder, ASCII lines parsed
// into the same records first.

#include <algorithm>
#include <bit>
#include <fstream>
#include <limits>
#include <vector>

#include "handloco/io/input_error.hpp"
#include "handloco/render/ascii_records.hpp"
#include "handloco/render/binary_file.hpp"
#include "handloco/render/cloud_loader.hpp"
#include "handloco/render/header_text.hpp"
#include "handloco/render/ply_header.hpp"
#include "handloco/render/point_decoder.hpp"

namespace handloco::render {

static_assert(std::endian::native == std::endian::little, "the loaders assume a little-endian host");

namespace {

std::string bytes_text(std::uint64_t bytes) { return std::to_string(bytes) + " bytes"; }

// Skips the ASCII lines of one element; throws if the file ends first.
void skip_ascii_element(std::istream& in, const PlyElement& element, std::int64_t& line, const std::string& file) {
  std::string text;
  for (std::uint64_t i = 0; i < element.count; ++i) {
    if (!std::getline(in, text)) {
      throw InputError(file, line, "file ends after " + std::to_string(i) + " of the " + std::to_string(element.count) +
                                       " '" + element.name + "' lines declared on line " + std::to_string(element.line));
    }
    ++line;
  }
}

}  // namespace

PointCloud load_ply(const std::filesystem::path& path, CloudLoadReport* report) {
  const BinaryFile file(path);
  const std::string& name = file.name();
  const std::string head = file.read_head(kMaxHeaderBytes);
  const PlyHeader header = parse_ply_header(head, file.size(), name);

  std::size_t vertex_index = header.elements.size();
  for (std::size_t i = 0; i < header.elements.size(); ++i) {
    if (header.elements[i].name == "vertex") vertex_index = i;
  }
  if (vertex_index == header.elements.size()) throw InputError(name, header.end_header_line, "no 'vertex' element");
  const PlyElement& vertex = header.elements[vertex_index];
  for (const PlyProperty& property : vertex.properties) {
    if (property.is_list) throw InputError(name, property.line, "list property '" + property.name + "' in the vertex element is not supported");
  }

  // Vertex properties as point-major records (the binary layout; ASCII lines are parsed into it).
  std::vector<StoredField> fields;
  const std::size_t record_size = vertex.record_size();
  std::size_t offset = 0;
  for (const PlyProperty& property : vertex.properties) {
    fields.push_back(StoredField{property.name, property.type, 1, FieldAccess{property.type, offset, record_size}, property.line});
    offset += scalar_size(property.type);
  }
  const CloudFieldMap map = map_cloud_fields(fields, name, vertex.line);

  CloudLoadReport found;
  found.format = "ply";
  found.encoding = std::string(ply_encoding_name(header.encoding));
  found.declared_points = vertex.count;
  for (const StoredField& field : fields) found.fields.push_back(field.name);

  const std::uint64_t body_bytes = file.size() - header.data_offset;
  PointCloud cloud;
  if (header.encoding != PlyEncoding::Ascii) {
    // Elements before the vertices (rare) are skipped by size, which lists make unknowable.
    std::uint64_t vertex_offset = 0;
    for (std::size_t i = 0; i < vertex_index; ++i) {
      const PlyElement& element = header.elements[i];
      if (element.has_list()) {
        throw InputError(name, element.line, "element '" + element.name + "' has a list property and comes before 'vertex': not supported in binary PLY");
      }
      const std::uint64_t size = element.record_size();
      if (size != 0 && element.count > (body_bytes - vertex_offset) / size) {
        throw InputError(name, element.line, "element '" + element.name + "' declares " + std::to_string(element.count) +
                                                 " records of " + bytes_text(size) + ", more than the file holds");
      }
      vertex_offset += element.count * size;
    }
    if (vertex.count > (body_bytes - vertex_offset) / record_size) {
      throw InputError(name, vertex.line, "element vertex declares " + std::to_string(vertex.count) + " vertices of " +
                                              bytes_text(record_size) + " but only " + bytes_text(body_bytes - vertex_offset) +
                                              " follow the header (truncated or corrupt file)");
    }
    CloudBuilder builder(map, static_cast<std::size_t>(vertex.count));
    const bool swap = header.encoding == PlyEncoding::BinaryBigEndian;
    for_each_record_batch(file, header.data_offset + vertex_offset, vertex.count, record_size,
                          [&](const std::byte* records, std::size_t n) { builder.append(records, n, swap); });
    found.fast_path = builder.uses_fast_path();
    found.non_finite_dropped = builder.dropped();
    cloud = builder.take();
  } else {
    // Every value takes a character and a separator (the last line may lack
    // its newline): no more lines fit, so a hostile count cannot size the cloud.
    const std::uint64_t most = (body_bytes + 1) / (2 * vertex.properties.size());
    const std::uint64_t capacity = std::min(vertex.count, most);
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(header.data_offset));
    if (!in) throw InputError(name, 0, "cannot read after the header");
    std::int64_t line = header.end_header_line + 1;
    for (std::size_t i = 0; i < vertex_index; ++i) skip_ascii_element(in, header.elements[i], line, name);

    const AsciiRecordParser parser(fields, record_size);
    CloudBuilder builder(map, static_cast<std::size_t>(capacity));
    constexpr std::size_t kBatch = 4096;
    std::vector<std::byte> records(kBatch * record_size);
    std::size_t batched = 0;
    std::string text;
    for (std::uint64_t i = 0; i < vertex.count; ++i, ++line) {
      if (!std::getline(in, text)) {
        throw InputError(name, line, "file ends after " + std::to_string(i) + " of the " + std::to_string(vertex.count) + " vertices");
      }
      parser.parse(text, records.data() + batched * record_size, name, line);
      if (++batched == kBatch) {
        builder.append(records.data(), batched, false);
        batched = 0;
      }
    }
    builder.append(records.data(), batched, false);
    found.non_finite_dropped = builder.dropped();
    cloud = builder.take();
  }
  found.loaded_points = cloud.size();
  if (report != nullptr) *report = std::move(found);
  return cloud;
}

}  // namespace handloco::render
