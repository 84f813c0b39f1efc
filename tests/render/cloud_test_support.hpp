#pragma once
// Helpers for the render tests: the test's output folder, byte-exact file
// building (crafted headers and records in either byte order), random clouds
// and point-for-point comparison.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "handloco/io/input_error.hpp"
#include "handloco/render/cloud_loader.hpp"
#include "handloco/render/point_cloud.hpp"
#include "support/test_output.hpp"

namespace handloco::render::test {

namespace fs = std::filesystem;

inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

inline void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

// `bytes` written as `name` in the test's output folder, then loaded.
inline PointCloud load_written(const std::string& name, const std::string& bytes, CloudLoadReport* report = nullptr) {
  const fs::path path = ::handloco::test::output_dir() / name;
  write_bytes(path, bytes);
  return load_point_cloud(path, {}, report);
}

// Appends values to a byte string in a chosen byte order.
class Bytes {
 public:
  explicit Bytes(bool big_endian = false) : big_(big_endian) {}
  template <typename T>
  Bytes& put(T value) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (big_) {
      for (std::size_t i = sizeof(T); i-- > 0;) bytes_.push_back(static_cast<char>(raw[i]));
    } else {
      bytes_.append(reinterpret_cast<const char*>(raw), sizeof(T));
    }
    return *this;
  }
  Bytes& text(const std::string& s) {
    bytes_ += s;
    return *this;
  }
  const std::string& str() const { return bytes_; }

 private:
  bool big_;
  std::string bytes_;
};

// A cloud with normals and curvature, every 7th point given a NaN or infinite coordinate.
inline PointCloud random_cloud(std::size_t n, std::uint32_t seed, bool with_invalid = true) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coordinate(-5.0f, 5.0f);
  std::uniform_int_distribution<int> channel(0, 255);
  PointCloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    float x = coordinate(rng), y = coordinate(rng), z = coordinate(rng);
    if (with_invalid && i % 7 == 3) x = std::numeric_limits<float>::quiet_NaN();
    if (with_invalid && i % 7 == 5) z = -std::numeric_limits<float>::infinity();
    cloud.vertices.emplace_back(x, y, z, static_cast<std::uint8_t>(channel(rng)), static_cast<std::uint8_t>(channel(rng)),
                                static_cast<std::uint8_t>(channel(rng)), static_cast<std::uint8_t>(channel(rng)));
    Eigen::Vector3f normal(coordinate(rng), coordinate(rng), coordinate(rng));
    cloud.normals.push_back(normal.normalized());
    cloud.curvature.push_back(std::abs(coordinate(rng)) * 0.01f);
  }
  return cloud;
}

// The cloud without its non-finite points (what a loader must return).
inline PointCloud finite_only(const PointCloud& cloud) {
  PointCloud out;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const CloudVertex& v = cloud.vertices[i];
    if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))) continue;
    out.vertices.push_back(v);
    if (cloud.has_normals()) out.normals.push_back(cloud.normals[i]);
    if (cloud.has_curvature()) out.curvature.push_back(cloud.curvature[i]);
  }
  return out;
}

inline PointCloud with_alpha(PointCloud cloud, std::uint8_t alpha) {
  for (CloudVertex& v : cloud.vertices) v.a = alpha;
  return cloud;
}

// Point for point: positions, normals and curvature within `tolerance` (0: bit-equal), colours exact.
inline ::testing::AssertionResult same_cloud(const PointCloud& actual, const PointCloud& expected, float tolerance = 0.0f,
                                             bool compare_normals = true) {
  if (actual.size() != expected.size()) {
    return ::testing::AssertionFailure() << actual.size() << " points, expected " << expected.size();
  }
  if (compare_normals && actual.has_normals() != expected.has_normals()) return ::testing::AssertionFailure() << "normals differ in presence";
  if (compare_normals && actual.has_curvature() != expected.has_curvature()) {
    return ::testing::AssertionFailure() << "curvature differs in presence";
  }
  auto close = [tolerance](float a, float b) { return tolerance == 0.0f ? std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b) || a == b : std::abs(a - b) <= tolerance; };
  for (std::size_t i = 0; i < actual.size(); ++i) {
    const CloudVertex& a = actual.vertices[i];
    const CloudVertex& e = expected.vertices[i];
    if (!close(a.x, e.x) || !close(a.y, e.y) || !close(a.z, e.z) || a.r != e.r || a.g != e.g || a.b != e.b || a.a != e.a) {
      return ::testing::AssertionFailure() << "point " << i << ": (" << a.x << ' ' << a.y << ' ' << a.z << " | " << int{a.r} << ' '
                                           << int{a.g} << ' ' << int{a.b} << ' ' << int{a.a} << "), expected (" << e.x << ' ' << e.y
                                           << ' ' << e.z << " | " << int{e.r} << ' ' << int{e.g} << ' ' << int{e.b} << ' ' << int{e.a}
                                           << ")";
    }
    if (compare_normals && actual.has_normals()) {
      for (int k = 0; k < 3; ++k) {
        if (!close(actual.normals[i][k], expected.normals[i][k]) && !(std::isnan(actual.normals[i][k]) && std::isnan(expected.normals[i][k]))) {
          return ::testing::AssertionFailure() << "point " << i << ": normal differs";
        }
      }
    }
    if (compare_normals && actual.has_curvature() && !close(actual.curvature[i], expected.curvature[i])) {
      return ::testing::AssertionFailure() << "point " << i << ": curvature " << actual.curvature[i] << ", expected " << expected.curvature[i];
    }
  }
  return ::testing::AssertionSuccess();
}

// Runs `load` and checks it throws InputError whose message contains every fragment.
template <typename Load>
::testing::AssertionResult fails_with(Load&& load, const std::vector<std::string>& fragments) {
  try {
    load();
  } catch (const InputError& error) {
    const std::string what = error.what();
    for (const std::string& fragment : fragments) {
      if (what.find(fragment) == std::string::npos) {
        return ::testing::AssertionFailure() << "message '" << what << "' lacks '" << fragment << "'";
      }
    }
    return ::testing::AssertionSuccess();
  } catch (const std::exception& other) {
    return ::testing::AssertionFailure() << "threw a non-InputError: " << other.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

}  // namespace handloco::render::test
