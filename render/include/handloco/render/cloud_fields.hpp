#pragma once
// What PLY and PCD headers describe, in one vocabulary: stored scalar fields
// (type, where point i's value lies) and which of them become the cloud's
// position, colour, normal and curvature. Both formats' loaders map their
// header onto a CloudFieldMap and hand it to the same decoder (point_decoder.hpp).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace handloco::render {

enum class ScalarType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64 };

std::size_t scalar_size(ScalarType type);
std::string_view scalar_name(ScalarType type);  // "uint8", "float32", ...
bool is_floating(ScalarType type);

// Where point i's value is: offset + i * step bytes into the decoded data.
// Point-major records have step = record size; PCD's field-major
// binary_compressed blocks have step = the field's size.
struct FieldAccess {
  ScalarType type = ScalarType::Float32;
  std::size_t offset = 0;
  std::size_t step = 0;
};

// One field as the header declares it; `line` is its header line (for errors).
struct StoredField {
  std::string name;
  ScalarType type = ScalarType::Float32;
  std::size_t count = 1;  // PCD COUNT: elements per point (PLY scalars: 1)
  FieldAccess access;
  std::int64_t line = 0;
};

enum class ColourSource : std::uint8_t {
  None,        // no colour: the cloud gets white, opaque points
  Channels,    // red, green, blue (and alpha) as separate scalars
  PackedRgb,   // PCL's rgb: one 4-byte word 0x??RRGGBB (float bits or uint); alpha forced to 255
  PackedRgba,  // PCL's rgba: 0xAARRGGBB
};

struct CloudFieldMap {
  FieldAccess x, y, z;
  ColourSource colour = ColourSource::None;
  FieldAccess red, green, blue;    // ColourSource::Channels
  std::optional<FieldAccess> alpha;  // ColourSource::Channels; absent -> 255
  FieldAccess packed;              // ColourSource::PackedRgb / PackedRgba
  std::optional<FieldAccess> normal_x, normal_y, normal_z;  // all three or none
  std::optional<FieldAccess> curvature;
};

// Picks the cloud's attributes out of the stored fields by name: x y z
// (required); rgb / rgba (packed, 4-byte type) or red|r green|g blue|b
// [alpha|a]; normal_x|nx normal_y|ny normal_z|nz; curvature. Every other field
// is ignored. Throws InputError(file, line of the offending field, what) for a
// missing coordinate, a half-present colour or normal, a duplicated name, an
// attribute with COUNT > 1, or a type the attribute cannot have (positions,
// normals, curvature: float32/float64; channels: uint8, uint16 or float; packed
// colour: any 4-byte type). `header_end_line` is reported for a missing field.
CloudFieldMap map_cloud_fields(std::span<const StoredField> fields, const std::string& file,
                               std::int64_t header_end_line);

}  // namespace handloco::render
