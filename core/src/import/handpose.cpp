// handy-work *.handpose (binary float32 matrices) -> capture rows.

#include "handloco/import/handpose.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <system_error>

#include "handloco/import/handywork_poses.hpp"
#include "handloco/io/input_error.hpp"

namespace handloco {

namespace {

constexpr float kBottomRowTolerance = 1e-4f;
constexpr float kOrthonormalTolerance = 1e-3f;
constexpr std::size_t kFloatsPerMatrix = 16;
// count + 2 hands x 25 matrices + 2 hands x 25 weights
constexpr std::size_t kFileFloats = 1 + 2 * kWebXrJointCount * kFloatsPerMatrix + 2 * kWebXrJointCount;

std::string number(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::general, 3);
  return std::string(buffer.data(), result.ptr);
}

// Little-endian float32 at `offset` floats, whatever the machine's byte order.
float float_at(const std::vector<unsigned char>& bytes, std::size_t offset) {
  const unsigned char* b = bytes.data() + 4 * offset;
  const std::uint32_t bits = std::uint32_t{b[0]} | (std::uint32_t{b[1]} << 8) | (std::uint32_t{b[2]} << 16) |
                             (std::uint32_t{b[3]} << 24);
  return std::bit_cast<float>(bits);
}

}  // namespace

HandPoseFile read_handpose_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(name, 0, "file does not exist");
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(name, 0, "is not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  const std::size_t expected = 4 * kFileFloats;
  if (ec || size != expected) {
    throw InputError(name, 0, "is " + std::to_string(size) + " bytes, expected " + std::to_string(expected) +
                                  " for a .handpose of 25 WebXR joints (float32: count, 2 x 25 4x4 matrices, "
                                  "2 x 25 weights)");
  }
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> bytes(expected);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(expected))) {
    throw InputError(name, 0, "cannot read the file");
  }

  const float count = float_at(bytes, 0);
  if (count != static_cast<float>(kWebXrJointCount)) {
    throw InputError(name, 0, "joint count (first float) is " + number(count) + ", expected 25 (WebXR joints)");
  }

  HandPoseFile file;
  for (std::size_t h = 0; h < 2; ++h) {
    const char* hand = h == 0 ? "left" : "right";
    for (std::size_t j = 0; j < kWebXrJointCount; ++j) {
      const std::size_t first = 1 + (h * kWebXrJointCount + j) * kFloatsPerMatrix;
      std::array<float, kFloatsPerMatrix> m;
      for (std::size_t k = 0; k < kFloatsPerMatrix; ++k) m[k] = float_at(bytes, first + k);
      auto bad = [&](const std::string& what) {
        throw InputError(name, 0, std::string(hand) + " hand, WebXR joint " + std::to_string(j) + " (" +
                                      std::string(joint_name(kWebXrJoint[j])) + "): " + what);
      };
      if (!std::all_of(m.begin(), m.end(), [](float v) { return std::isfinite(v); })) bad("matrix has a non-finite value");
      if (std::abs(m[3]) > kBottomRowTolerance || std::abs(m[7]) > kBottomRowTolerance ||
          std::abs(m[11]) > kBottomRowTolerance || std::abs(m[15] - 1.0f) > kBottomRowTolerance) {
        bad("bottom row is (" + number(m[3]) + ", " + number(m[7]) + ", " + number(m[11]) + ", " + number(m[15]) +
            "), expected (0, 0, 0, 1): not a rigid transform");
      }
      Eigen::Matrix3f r;  // column-major: element (row, col) is m[4 col + row]
      for (int c = 0; c < 3; ++c) {
        for (int row = 0; row < 3; ++row) r(row, c) = m[static_cast<std::size_t>(4 * c + row)];
      }
      const float off = (r.transpose() * r - Eigen::Matrix3f::Identity()).cwiseAbs().maxCoeff();
      if (off > kOrthonormalTolerance) {
        bad("rotation part is not orthonormal (max |R^T R - I| = " + number(off) + ", must be within 1e-3)");
      }
      if (r.determinant() < 0.0f) bad("rotation part is a reflection (determinant < 0)");
      JointPose& joint = file.hands[h][j];
      joint.position = Eigen::Vector3f(m[12], m[13], m[14]);
      joint.orientation = Eigen::Quaternionf(r).normalized();
      joint.flags = location_flags::kAll;
    }
    for (std::size_t j = 0; j < kWebXrJointCount; ++j) {
      const float w = float_at(bytes, 1 + 2 * kWebXrJointCount * kFloatsPerMatrix + h * kWebXrJointCount + j);
      if (!std::isfinite(w)) throw InputError(name, 0, std::string(hand) + " hand, weight " + std::to_string(j) + " is not finite");
      file.weights[h][j] = w;
    }
  }
  return file;
}

HandPoseSource::HandPoseSource(const std::filesystem::path& in) {
  const std::string name = in.string();
  std::error_code ec;
  if (std::filesystem::is_directory(in, ec)) {
    for (const auto& entry : std::filesystem::directory_iterator(in)) {
      if (entry.is_regular_file() && entry.path().extension() == ".handpose") files_.push_back(entry.path());
    }
    std::sort(files_.begin(), files_.end());
    if (files_.empty()) throw InputError(name, 0, "directory has no *.handpose files");
  } else if (std::filesystem::exists(in, ec)) {
    files_.push_back(in);
  } else {
    throw InputError(name, 0, "does not exist (expected a .handpose file or a directory of them)");
  }

  std::string labels;
  for (const auto& f : files_) {
    labels += (labels.empty() ? "" : ", ") + f.filename().string() + " = " +
              std::string(handywork_pose_class(f.stem().string()));
  }
  metadata_.source = "handy-work .handpose poses (WebXR, Meta Quest), one frame of both hands per file: " + labels;
  metadata_.space = "wrist";
  metadata_.units = "m";
  metadata_.labels = std::vector<std::string>{"fist", "pointing", "unknown"};
}

bool HandPoseSource::next(CaptureRow& row) {
  if (next_hand_ == 0) {
    if (next_file_ == files_.size()) return false;
    current_ = read_handpose_file(files_[next_file_]);
    for (auto& hand : current_.hands) to_wrist_space(hand);
    ++next_file_;
  }
  const std::size_t file_index = next_file_ - 1;
  const Hand hand = next_hand_ == 0 ? Hand::Left : Hand::Right;
  row.frame = from_webxr25(current_.hands[static_cast<std::size_t>(next_hand_)], hand,
                           static_cast<std::int64_t>(file_index) * kFramePeriodNs);
  row.label.assign(handywork_pose_class(files_[file_index].stem().string()));
  row.head.reset();
  next_hand_ = 1 - next_hand_;
  return true;
}

}  // namespace handloco
