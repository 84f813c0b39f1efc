#pragma once
// Importer for handy-work's recorded poses (*.handpose; the Quest poses in
// ../shared/data/hands/quest_handywork). A .handpose file is a little-endian
// float32 array (handy-work src/handpose.js reads it so):
//   [0]                       n, the joint count (25: WebXR joints)
//   [1 .. 16n]                the left hand's n joint poses
//   [1 + 16n .. 32n]          the right hand's
//   [1 + 32n .. 34n]          per-joint match weights, left then right
// Each pose is a 4x4 rigid transform, column-major (translation in elements
// 12..14), metres, relative to the wrist, in WebXR joint order (OpenXR's
// without the palm). 25 joints: 3,404 bytes.
//
// Each file becomes one frame of both hands: left row, then right row, both
// with t_ns = file index x 11,111,111 (a nominal 90 Hz), label by the file
// name (handywork_pose_class of the stem), every joint's position and
// orientation valid and tracked (flags 15), radius unknown (the format has
// none; the weights are match weights, not radii), palm invalid. Poses are
// re-expressed in the wrist's frame (space: wrist). A matrix that is not a
// rigid transform (non-orthonormal rotation within 1e-3, a reflection, a
// bottom row other than 0 0 0 1) is an error.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "handloco/import/import_source.hpp"
#include "handloco/hand/layouts.hpp"

namespace handloco {

// One parsed .handpose file: WebXR-25 joints per hand, as stored.
struct HandPoseFile {
  std::array<std::array<JointPose, kWebXrJointCount>, 2> hands;  // index by Hand: left, right
  std::array<std::array<float, kWebXrJointCount>, 2> weights;
};

// Throws InputError("file: what") for a missing file, a wrong size or count,
// a non-finite value or a matrix that is not a rigid transform.
HandPoseFile read_handpose_file(const std::filesystem::path& path);

class HandPoseSource : public ImportSource {
 public:
  static constexpr std::int64_t kFramePeriodNs = 11'111'111;

  // `in` is one .handpose file or a directory, whose *.handpose files are read
  // in file-name order (error if it has none).
  explicit HandPoseSource(const std::filesystem::path& in);

  const CaptureMetadata& metadata() const override { return metadata_; }
  bool next(CaptureRow& row) override;

  const std::vector<std::filesystem::path>& files() const { return files_; }

 private:
  std::vector<std::filesystem::path> files_;
  CaptureMetadata metadata_;
  std::size_t next_file_ = 0;
  int next_hand_ = 0;  // 0 left, 1 right of files_[next_file_ - 1]
  HandPoseFile current_{};
};

}  // namespace handloco
