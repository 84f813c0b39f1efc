// Field names and types -> the cloud's attributes, shared by the PLY and PCD loaders.

#include "handloco/render/cloud_fields.hpp"

#include <array>
#include <initializer_list>
#include <stdexcept>

#include "handloco/io/input_error.hpp"

namespace handloco::render {

std::size_t scalar_size(ScalarType type) {
  switch (type) {
    case ScalarType::Int8:
    case ScalarType::UInt8: return 1;
    case ScalarType::Int16:
    case ScalarType::UInt16: return 2;
    case ScalarType::Int32:
    case ScalarType::UInt32:
    case ScalarType::Float32: return 4;
    case ScalarType::Int64:
    case ScalarType::UInt64:
    case ScalarType::Float64: return 8;
  }
  throw std::logic_error("scalar_size: bad ScalarType");
}

std::string_view scalar_name(ScalarType type) {
  switch (type) {
    case ScalarType::Int8: return "int8";
    case ScalarType::UInt8: return "uint8";
    case ScalarType::Int16: return "int16";
    case ScalarType::UInt16: return "uint16";
    case ScalarType::Int32: return "int32";
    case ScalarType::UInt32: return "uint32";
    case ScalarType::Int64: return "int64";
    case ScalarType::UInt64: return "uint64";
    case ScalarType::Float32: return "float32";
    case ScalarType::Float64: return "float64";
  }
  throw std::logic_error("scalar_name: bad ScalarType");
}

bool is_floating(ScalarType type) { return type == ScalarType::Float32 || type == ScalarType::Float64; }

namespace {

// The first field called any of `names`; a second field with one of them is an error
// (two `x`, or both `nx` and `normal_x`, leave it unclear which one is meant).
const StoredField* find_field(std::span<const StoredField> fields, std::initializer_list<std::string_view> names,
                              const std::string& file) {
  const StoredField* found = nullptr;
  for (const StoredField& field : fields) {
    for (std::string_view name : names) {
      if (field.name != name) continue;
      if (found != nullptr) {
        throw InputError(file, field.line,
                         "field '" + field.name + "' duplicates '" + found->name + "' (line " + std::to_string(found->line) + ")");
      }
      found = &field;
    }
  }
  if (found != nullptr && found->count != 1) {
    throw InputError(file, found->line, "field '" + found->name + "' has COUNT " + std::to_string(found->count) + ", expected 1");
  }
  return found;
}

FieldAccess require_float(const StoredField& field, const std::string& file, std::string_view role) {
  if (!is_floating(field.type)) {
    throw InputError(file, field.line, std::string(role) + " field '" + field.name + "' has type " +
                                           std::string(scalar_name(field.type)) + ", expected float32 or float64");
  }
  return field.access;
}

FieldAccess require_channel(const StoredField& field, const std::string& file) {
  if (field.type != ScalarType::UInt8 && field.type != ScalarType::UInt16 && !is_floating(field.type)) {
    throw InputError(file, field.line, "colour field '" + field.name + "' has type " + std::string(scalar_name(field.type)) +
                                           ", expected uint8, uint16, float32 or float64");
  }
  return field.access;
}

}  // namespace

CloudFieldMap map_cloud_fields(std::span<const StoredField> fields, const std::string& file, std::int64_t header_end_line) {
  CloudFieldMap map;
  const std::array<std::string_view, 3> axes{"x", "y", "z"};
  std::array<FieldAccess*, 3> targets{&map.x, &map.y, &map.z};
  for (std::size_t i = 0; i < 3; ++i) {
    const StoredField* field = find_field(fields, {axes[i]}, file);
    if (field == nullptr) {
      throw InputError(file, header_end_line, "no '" + std::string(axes[i]) + "' field: a point cloud needs x, y and z");
    }
    *targets[i] = require_float(*field, file, "position");
  }

  const StoredField* rgb = find_field(fields, {"rgb"}, file);
  const StoredField* rgba = find_field(fields, {"rgba"}, file);
  const StoredField* red = find_field(fields, {"red", "r"}, file);
  const StoredField* green = find_field(fields, {"green", "g"}, file);
  const StoredField* blue = find_field(fields, {"blue", "b"}, file);
  const StoredField* alpha = find_field(fields, {"alpha", "a"}, file);
  const StoredField* packed = rgba != nullptr ? rgba : rgb;
  if (rgb != nullptr && rgba != nullptr) {
    throw InputError(file, rgba->line, "both 'rgb' (line " + std::to_string(rgb->line) + ") and 'rgba': which colour is meant?");
  }
  if (packed != nullptr && (red != nullptr || green != nullptr || blue != nullptr)) {
    throw InputError(file, packed->line, "packed '" + packed->name + "' and separate colour channels both present");
  }
  if (packed != nullptr) {
    if (scalar_size(packed->type) != 4) {
      throw InputError(file, packed->line, "packed colour '" + packed->name + "' has type " + std::string(scalar_name(packed->type)) +
                                               ", expected a 4-byte type (float32 bits or uint32)");
    }
    map.colour = packed == rgba ? ColourSource::PackedRgba : ColourSource::PackedRgb;
    map.packed = packed->access;
  } else if (red != nullptr || green != nullptr || blue != nullptr) {
    if (red == nullptr || green == nullptr || blue == nullptr) {
      const StoredField* present = red != nullptr ? red : (green != nullptr ? green : blue);
      throw InputError(file, present->line, "colour field '" + present->name + "' without all of red, green and blue");
    }
    map.colour = ColourSource::Channels;
    map.red = require_channel(*red, file);
    map.green = require_channel(*green, file);
    map.blue = require_channel(*blue, file);
    if (alpha != nullptr) map.alpha = require_channel(*alpha, file);
  }

  const StoredField* nx = find_field(fields, {"normal_x", "nx"}, file);
  const StoredField* ny = find_field(fields, {"normal_y", "ny"}, file);
  const StoredField* nz = find_field(fields, {"normal_z", "nz"}, file);
  if (nx != nullptr || ny != nullptr || nz != nullptr) {
    if (nx == nullptr || ny == nullptr || nz == nullptr) {
      const StoredField* present = nx != nullptr ? nx : (ny != nullptr ? ny : nz);
      throw InputError(file, present->line, "normal field '" + present->name + "' without all three normal components");
    }
    map.normal_x = require_float(*nx, file, "normal");
    map.normal_y = require_float(*ny, file, "normal");
    map.normal_z = require_float(*nz, file, "normal");
  }
  if (const StoredField* curvature = find_field(fields, {"curvature"}, file)) {
    map.curvature = require_float(*curvature, file, "curvature");
  }
  return map;
}

}  // namespace handloco::render
