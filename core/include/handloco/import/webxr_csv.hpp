#pragma once
// Importer for WebXR joint dumps with one row per joint, as
// handywork_poses_joints.csv in ../shared/data/hands/quest_handywork:
//   pose,hand,webxr_joint_index,openxr_joint_index,joint,px_m,py_m,pz_m,qx,qy,qz,qw
// Rows come in blocks of 25, one block per pose and hand, joints in WebXR
// order (index 0..24, OpenXR index = WebXR + 1, WebXR joint names);
// positions in metres and unit quaternions (x, y, z, w), wrist-relative.
//
// Each block becomes one row: label by the pose name (handywork_pose_class),
// positions and orientations valid and tracked (flags 15), radius unknown,
// palm invalid, poses re-expressed in the wrist's frame (space: wrist; for
// wrist-relative input that changes no value). Both hands of one pose share
// t_ns = pose index x 11,111,111 (a nominal 90 Hz); a new pose, or a hand
// already seen in the current pose, starts the next index. One block is
// held at a time.
//
// Errors (file:line): a wrong header, field count, number, hand, joint
// index or name, a block cut short, a quaternion off unit length by > 1e-3.

#include <array>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>

#include "handloco/import/import_source.hpp"
#include "handloco/io/text_line_reader.hpp"
#include "handloco/hand/layouts.hpp"

namespace handloco {

class WebXrCsvSource : public ImportSource {
 public:
  static constexpr std::size_t kFields = 12;
  static constexpr std::int64_t kFramePeriodNs = 11'111'111;

  explicit WebXrCsvSource(const std::filesystem::path& path);
  WebXrCsvSource(std::istream& in, std::string display_name);

  const CaptureMetadata& metadata() const override { return metadata_; }
  bool next(CaptureRow& row) override;

 private:
  void init();
  void parse_joint_line(std::size_t webxr_index, JointPose& joint);

  TextLineReader lines_;
  CaptureMetadata metadata_;
  std::array<std::string_view, kFields> cells_{};
  std::array<JointPose, kWebXrJointCount> joints_{};
  std::string pose_;           // the current block's pose
  std::string previous_pose_;  // the previous block's
  std::array<bool, 2> hand_seen_{};  // in the current pose index
  std::int64_t pose_index_ = -1;
};

}  // namespace handloco
