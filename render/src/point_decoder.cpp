// The conversion loops. The fast one covers what RTAB-Map and PCL write
// (float32 coordinates, normals and curvature; uint8 or packed colour) with
// fixed-type loads; the general one converts any allowed type per value.

#include "handloco/render/point_decoder.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace handloco::render {

namespace {

template <typename T>
T load_raw(const std::byte* p, bool swap) {
  if constexpr (sizeof(T) == 1) {
    T value;
    std::memcpy(&value, p, 1);
    return value;
  } else {
    using Bits = std::conditional_t<sizeof(T) == 2, std::uint16_t, std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>;
    Bits bits;
    std::memcpy(&bits, p, sizeof(T));
    if (swap) {
      if constexpr (sizeof(T) == 2) bits = __builtin_bswap16(bits);
      if constexpr (sizeof(T) == 4) bits = __builtin_bswap32(bits);
      if constexpr (sizeof(T) == 8) bits = __builtin_bswap64(bits);
    }
    return std::bit_cast<T>(bits);
  }
}

double load_as_double(const FieldAccess& field, const std::byte* p, bool swap) {
  switch (field.type) {
    case ScalarType::Int8: return load_raw<std::int8_t>(p, swap);
    case ScalarType::UInt8: return load_raw<std::uint8_t>(p, swap);
    case ScalarType::Int16: return load_raw<std::int16_t>(p, swap);
    case ScalarType::UInt16: return load_raw<std::uint16_t>(p, swap);
    case ScalarType::Int32: return load_raw<std::int32_t>(p, swap);
    case ScalarType::UInt32: return load_raw<std::uint32_t>(p, swap);
    case ScalarType::Int64: return static_cast<double>(load_raw<std::int64_t>(p, swap));
    case ScalarType::UInt64: return static_cast<double>(load_raw<std::uint64_t>(p, swap));
    case ScalarType::Float32: return load_raw<float>(p, swap);
    case ScalarType::Float64: return load_raw<double>(p, swap);
  }
  return 0.0;
}

// A colour channel in 0..255: uint8 as stored, uint16 scaled from 0..65535, floats from 0..1.
std::uint8_t load_channel(const FieldAccess& field, const std::byte* p, bool swap) {
  if (field.type == ScalarType::UInt8) return load_raw<std::uint8_t>(p, swap);
  if (field.type == ScalarType::UInt16) {
    return static_cast<std::uint8_t>((static_cast<unsigned>(load_raw<std::uint16_t>(p, swap)) * 255u + 32767u) / 65535u);
  }
  const double value = load_as_double(field, p, swap) * 255.0;
  if (!(value > 0.0)) return 0;  // also NaN
  return value >= 255.0 ? std::uint8_t{255} : static_cast<std::uint8_t>(std::lround(value));
}

// PCL's packed colour word: 0xAARRGGBB.
void unpack_colour(std::uint32_t word, bool with_alpha, CloudVertex& v) {
  v.b = static_cast<std::uint8_t>(word & 0xffu);
  v.g = static_cast<std::uint8_t>((word >> 8) & 0xffu);
  v.r = static_cast<std::uint8_t>((word >> 16) & 0xffu);
  v.a = with_alpha ? static_cast<std::uint8_t>(word >> 24) : std::uint8_t{255};
}

bool fast_layout(const CloudFieldMap& map) {
  auto is_f32 = [](const FieldAccess& f) { return f.type == ScalarType::Float32; };
  auto opt_f32 = [&](const std::optional<FieldAccess>& f) { return !f || is_f32(*f); };
  const bool channels_u8 = map.colour != ColourSource::Channels ||
                           (map.red.type == ScalarType::UInt8 && map.green.type == ScalarType::UInt8 &&
                            map.blue.type == ScalarType::UInt8 && (!map.alpha || map.alpha->type == ScalarType::UInt8));
  return is_f32(map.x) && is_f32(map.y) && is_f32(map.z) && channels_u8 && opt_f32(map.normal_x) && opt_f32(map.normal_y) &&
         opt_f32(map.normal_z) && opt_f32(map.curvature);
}

struct Outputs {
  CloudVertex* vertices;
  Eigen::Vector3f* normals;  // null: the cloud has none
  float* curvature;          // null: none
};

// The one point loop of both paths: `field` reads point i of a coordinate,
// normal or curvature field as float, `channel` a colour channel as 0..255.
template <typename Field, typename Channel>
std::size_t decode_points(const CloudFieldMap& map, const std::byte* data, std::size_t count, bool swap, Outputs out,
                          Field field, Channel channel) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const float x = field(map.x, i);
    const float y = field(map.y, i);
    const float z = field(map.z, i);
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) continue;
    CloudVertex& v = out.vertices[kept];
    v.x = x;
    v.y = y;
    v.z = z;
    switch (map.colour) {
      case ColourSource::None:
        v.r = v.g = v.b = v.a = 255;
        break;
      case ColourSource::Channels:
        v.r = channel(map.red, i);
        v.g = channel(map.green, i);
        v.b = channel(map.blue, i);
        v.a = map.alpha ? channel(*map.alpha, i) : std::uint8_t{255};
        break;
      case ColourSource::PackedRgb:
      case ColourSource::PackedRgba:
        unpack_colour(load_raw<std::uint32_t>(data + map.packed.offset + i * map.packed.step, swap),
                      map.colour == ColourSource::PackedRgba, v);
        break;
    }
    if (out.normals != nullptr) {
      out.normals[kept] = {field(*map.normal_x, i), field(*map.normal_y, i), field(*map.normal_z, i)};
    }
    if (out.curvature != nullptr) out.curvature[kept] = field(*map.curvature, i);
    ++kept;
  }
  return kept;
}

// The hot path: fixed-type loads (float32 fields, uint8 channels), the byte
// order a template argument, so every branch but the finiteness test is the
// same for all points.
template <bool kSwap>
std::size_t decode_fast(const CloudFieldMap& map, const std::byte* data, std::size_t count, Outputs out) {
  return decode_points(
      map, data, count, kSwap, out,
      [data](const FieldAccess& f, std::size_t i) { return load_raw<float>(data + f.offset + i * f.step, kSwap); },
      [data](const FieldAccess& f, std::size_t i) {
        return load_raw<std::uint8_t>(data + f.offset + i * f.step, kSwap);
      });
}

// Any allowed type (double coordinates, uint16 or float colour channels, ...).
std::size_t decode_general(const CloudFieldMap& map, const std::byte* data, std::size_t count, bool swap, Outputs out) {
  return decode_points(
      map, data, count, swap, out,
      // Converted to float first, so a double beyond float's range counts as infinite.
      [&](const FieldAccess& f, std::size_t i) {
        return static_cast<float>(load_as_double(f, data + f.offset + i * f.step, swap));
      },
      [&](const FieldAccess& f, std::size_t i) { return load_channel(f, data + f.offset + i * f.step, swap); });
}

}  // namespace

CloudBuilder::CloudBuilder(const CloudFieldMap& map, std::size_t capacity)
    : map_(map), capacity_(capacity), fast_(fast_layout(map)) {
  cloud_.vertices.resize(capacity);
  if (map.normal_x) cloud_.normals.resize(capacity);
  if (map.curvature) cloud_.curvature.resize(capacity);
}

void CloudBuilder::append(const std::byte* data, std::size_t count, bool swap_bytes) {
  if (count > capacity_ - kept_) throw std::logic_error("CloudBuilder::append: more points than the capacity");
  const Outputs out{cloud_.vertices.data() + kept_, cloud_.normals.empty() ? nullptr : cloud_.normals.data() + kept_,
                    cloud_.curvature.empty() ? nullptr : cloud_.curvature.data() + kept_};
  std::size_t kept = 0;
  if (fast_) {
    kept = swap_bytes ? decode_fast<true>(map_, data, count, out) : decode_fast<false>(map_, data, count, out);
  } else {
    kept = decode_general(map_, data, count, swap_bytes, out);
  }
  kept_ += kept;
  seen_ += count;
}

PointCloud CloudBuilder::take() {
  cloud_.vertices.resize(kept_);
  if (!cloud_.normals.empty()) cloud_.normals.resize(kept_);
  if (!cloud_.curvature.empty()) cloud_.curvature.resize(kept_);
  capacity_ = kept_;
  return std::move(cloud_);
}

}  // namespace handloco::render
