// WebXR one-row-per-joint CSV (handywork_poses_joints.csv) -> capture rows.

#include "handloco/import/webxr_csv.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "handloco/import/handywork_poses.hpp"
#include "handloco/io/utf8_path.hpp"

namespace handloco {

namespace {

constexpr double kUnitQuaternionTolerance = 1e-3;

constexpr std::array<std::string_view, WebXrCsvSource::kFields> kHeader = {
    "pose", "hand", "webxr_joint_index", "openxr_joint_index", "joint", "px_m", "py_m", "pz_m", "qx", "qy", "qz", "qw"};

std::string header_text() {
  std::string s;
  for (auto name : kHeader) s += (s.empty() ? "" : ",") + std::string(name);
  return s;
}

}  // namespace

WebXrCsvSource::WebXrCsvSource(const std::filesystem::path& path) : lines_(path) { init(); }

WebXrCsvSource::WebXrCsvSource(std::istream& in, std::string display_name) : lines_(in, std::move(display_name)) {
  init();
}

void WebXrCsvSource::init() {
  metadata_.source = "WebXR joint dump, one row per joint (handy-work poses, Meta Quest): " +
                     utf8_of(path_from_utf8(lines_.display_name()).filename()) +
                     "; labels by pose name: fist -> fist, point -> pointing, others -> unknown";
  metadata_.space = "wrist";
  metadata_.units = "m";
  metadata_.labels = std::vector<std::string>{"fist", "pointing", "unknown"};

  if (!lines_.next()) lines_.fail("empty file: expected the header `" + header_text() + "`");
  lines_.split_exactly(cells_, "header", "`" + header_text() + "`");
  for (std::size_t i = 0; i < kFields; ++i) {
    if (cells_[i] != kHeader[i]) {
      lines_.fail("header field " + std::to_string(i + 1) + " is " + quote_cell(cells_[i]) + ", expected `" +
                  std::string(kHeader[i]) + "`");
    }
  }
}

void WebXrCsvSource::parse_joint_line(std::size_t webxr_index, JointPose& joint) {
  lines_.split_exactly(cells_, "row", header_text());
  const std::string expected_index = std::to_string(webxr_index);
  if (cells_[2] != expected_index) {
    lines_.fail("field 3 (webxr_joint_index): " + quote_cell(cells_[2]) + ", expected " + expected_index +
                (webxr_index == 0 ? " (a block of 25 joints starts here)"
                                  : " (joint " + expected_index + " of the block that began " +
                                        std::to_string(webxr_index) + " lines above)"));
  }
  if (cells_[3] != std::to_string(webxr_index + 1)) {
    lines_.fail("field 4 (openxr_joint_index): " + quote_cell(cells_[3]) + ", expected " +
                std::to_string(webxr_index + 1) + " (WebXR index + 1)");
  }
  if (cells_[4] != kWebXrJointNames[webxr_index]) {
    lines_.fail("field 5 (joint): " + quote_cell(cells_[4]) + ", expected `" +
                std::string(kWebXrJointNames[webxr_index]) + "`");
  }
  double v[7];
  for (std::size_t i = 0; i < 7; ++i) {
    const auto value = parse_finite_number(cells_[5 + i]);
    if (!value) {
      lines_.fail("field " + std::to_string(6 + i) + " (" + std::string(kHeader[5 + i]) + "): " +
                  quote_cell(cells_[5 + i]) + " is not a finite number");
    }
    v[i] = *value;
  }
  const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (!(std::abs(norm - 1.0) <= kUnitQuaternionTolerance)) {
    lines_.fail("fields 9..12 (qx..qw): quaternion is not unit length (|q| = " + std::to_string(norm) +
                ", must be within 1e-3 of 1)");
  }
  joint.position = Eigen::Vector3d(v[0], v[1], v[2]).cast<float>();
  joint.orientation = Eigen::Quaternionf(static_cast<float>(v[6]), static_cast<float>(v[3]), static_cast<float>(v[4]),
                                         static_cast<float>(v[5]));
  joint.radius = std::numeric_limits<float>::quiet_NaN();
  joint.flags = location_flags::kAll;
}

bool WebXrCsvSource::next(CaptureRow& row) {
  if (!lines_.next()) return false;
  Hand hand = Hand::Left;
  for (std::size_t i = 0; i < kWebXrJointCount; ++i) {
    if (i > 0 && !lines_.next()) {
      lines_.fail("file ends inside a block: " + std::to_string(i) + " of 25 joints of pose `" + pose_ + "`");
    }
    parse_joint_line(i, joints_[i]);
    if (i == 0) {
      const auto h = hand_from_name(cells_[1]);
      if (!h) lines_.fail("field 2 (hand): " + quote_cell(cells_[1]) + " is not left or right");
      hand = *h;
      if (cells_[0].empty()) lines_.fail("field 1 (pose) is empty");
      pose_.assign(cells_[0]);
    } else if (cells_[0] != pose_ || cells_[1] != hand_name(hand)) {
      lines_.fail("pose " + quote_cell(cells_[0]) + ", hand " + quote_cell(cells_[1]) + " inside the block of pose `" +
                  pose_ + "`, hand `" + std::string(hand_name(hand)) + "` (" + std::to_string(i) + " of 25 joints read)");
    }
  }

  const auto h = static_cast<std::size_t>(hand);
  if (pose_index_ < 0 || pose_ != previous_pose_ || hand_seen_[h]) {
    ++pose_index_;
    hand_seen_ = {};
  }
  hand_seen_[h] = true;
  previous_pose_ = pose_;

  to_wrist_space(joints_);
  row.frame = from_webxr25(joints_, hand, pose_index_ * kFramePeriodNs);
  row.label.assign(handywork_pose_class(pose_));
  row.head.reset();
  return true;
}

}  // namespace handloco
