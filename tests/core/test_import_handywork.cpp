// The handy-work importers: *.handpose (binary 4x4 matrices) and the WebXR
// one-row-per-joint CSV. Format details, wrist space, labels, malformed
// inputs, and that both reproduce ../shared's poses.capture.csv.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/shared_data.hpp"
#include "core/test_import_files.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/import/handpose.hpp"
#include "handloco/import/handywork_poses.hpp"
#include "handloco/import/webxr_csv.hpp"

namespace handloco {
namespace {

using ::testing::HasSubstr;
using Eigen::Matrix3f;
using Eigen::Quaternionf;
using Eigen::Vector3f;

constexpr const char* kQuestDir = "data/hands/quest_handywork";
using test::kQuestPoses;
constexpr const char* kQuestJoints = "data/hands/quest_handywork/handywork_poses_joints.csv";

// ----------------------------------------------------- .handpose fixtures

// A .handpose's float32 values: count, 2 x 25 column-major matrices, 2 x 25 weights.
struct HandPoseFloats {
  std::vector<float> v = std::vector<float>(1 + 2 * 25 * 16 + 2 * 25, 0.0f);
  HandPoseFloats() {
    v[0] = 25.0f;
    for (std::size_t h = 0; h < 2; ++h) {
      for (std::size_t j = 0; j < 25; ++j) {
        // Joint j of hand h: a turn about Z by (10 j) degrees at (0.01 j, 0.002 h, -0.003 j).
        const float a = static_cast<float>(j) * 10.0f * std::numbers::pi_v<float> / 180.0f;
        Matrix3f r = Eigen::AngleAxisf(a, Vector3f::UnitZ()).toRotationMatrix();
        set(h, j, r, Vector3f(0.01f * static_cast<float>(j), 0.002f * static_cast<float>(h), -0.003f * static_cast<float>(j)));
      }
    }
    for (std::size_t i = 0; i < 50; ++i) v[1 + 800 + i] = 1.0f;
  }
  float* matrix(std::size_t hand, std::size_t joint) { return v.data() + 1 + (hand * 25 + joint) * 16; }
  void set(std::size_t hand, std::size_t joint, const Matrix3f& r, const Vector3f& p) {
    float* m = matrix(hand, joint);
    for (int c = 0; c < 3; ++c) {
      for (int row = 0; row < 3; ++row) m[4 * c + row] = r(row, c);
      m[4 * c + 3] = 0.0f;
    }
    m[12] = p.x();
    m[13] = p.y();
    m[14] = p.z();
    m[15] = 1.0f;
  }
  std::filesystem::path write(const std::filesystem::path& path) const {
    std::string bytes;
    for (float f : v) {
      const auto bits = std::bit_cast<std::uint32_t>(f);
      for (int b = 0; b < 4; ++b) bytes.push_back(static_cast<char>((bits >> (8 * b)) & 0xffu));
    }
    return test::write_text(path, bytes);
  }
};

std::string handpose_error(const HandPoseFloats& floats) {
  const auto path = floats.write(test::output_dir() / "bad.handpose");
  return test::input_error_of([&] { read_handpose_file(path); });
}

// ------------------------------------------------------------ pose names

TEST(ImportHandywork, PoseNameRule) {
  EXPECT_EQ(handywork_pose_class("fist"), "fist");
  EXPECT_EQ(handywork_pose_class("point"), "pointing");
  EXPECT_EQ(handywork_pose_class("pointing"), "pointing");
  for (const char* other : {"flat", "horns", "relax", "shaka", "vulcan", "Fist", ""}) {
    EXPECT_EQ(handywork_pose_class(other), "unknown") << other;
  }
}

TEST(ImportHandywork, WebXrJointNamesFollowTheLayout) {
  for (std::size_t i = 0; i < kWebXrJointCount; ++i) {
    // OpenXR names use '_' and say "little" where WebXR says "pinky-finger".
    std::string expected(joint_name(kWebXrJoint[i]));
    std::string webxr(kWebXrJointNames[i]);
    for (auto [from, to] : {std::pair<std::string, std::string>{"pinky-finger", "little"},
                            {"-finger", ""}, {"phalanx-", ""}}) {
      for (auto at = webxr.find(from); at != std::string::npos; at = webxr.find(from)) webxr.replace(at, from.size(), to);
    }
    std::replace(webxr.begin(), webxr.end(), '-', '_');
    // OpenXR: thumb_proximal/_distal are phalanx-proximal/-distal; fingers as named.
    EXPECT_EQ(webxr, expected) << i;
  }
}

// -------------------------------------------------------------- .handpose

TEST(ImportHandpose, ReadsColumnMajorMatricesPerHand) {
  const auto path = HandPoseFloats().write(test::output_dir() / "fist.handpose");
  const HandPoseFile file = read_handpose_file(path);
  for (std::size_t h = 0; h < 2; ++h) {
    for (std::size_t j = 0; j < 25; ++j) {
      const JointPose& joint = file.hands[h][j];
      EXPECT_LT((joint.position - Vector3f(0.01f * static_cast<float>(j), 0.002f * static_cast<float>(h),
                                           -0.003f * static_cast<float>(j)))
                    .norm(),
                1e-7f);
      // Read as row-major the turn would come out the other way round.
      const Quaternionf expected(Eigen::AngleAxisf(static_cast<float>(j) * 10.0f * std::numbers::pi_v<float> / 180.0f,
                                                   Vector3f::UnitZ()));
      EXPECT_LT(joint.orientation.angularDistance(expected), 1e-5f) << h << " " << j;
      EXPECT_EQ(joint.flags, location_flags::kAll);
      EXPECT_EQ(file.weights[h][j], 1.0f);
    }
  }
}

TEST(ImportHandpose, SourceGivesLeftThenRightInWristSpace) {
  const auto dir = test::output_dir();
  HandPoseFloats floats;
  // Move the whole left hand: wrist somewhere else, turned; the joints follow.
  const Matrix3f turn = Eigen::AngleAxisf(0.7f, Vector3f(1, 2, 3).normalized()).toRotationMatrix();
  const Vector3f shift(0.3f, 1.2f, -0.5f);
  for (std::size_t j = 0; j < 25; ++j) {
    float* m = floats.matrix(0, j);
    Matrix3f r;
    for (int c = 0; c < 3; ++c)
      for (int row = 0; row < 3; ++row) r(row, c) = m[4 * c + row];
    const Vector3f p(m[12], m[13], m[14]);
    floats.set(0, j, turn * r, turn * p + shift);
  }
  floats.write(dir / "point.handpose");
  HandPoseFloats().write(dir / "fist.handpose");
  test::write_text(dir / "notes.txt", "not a pose");

  HandPoseSource source(dir);
  ASSERT_EQ(source.files().size(), 2u);
  EXPECT_EQ(source.files()[0].filename(), "fist.handpose");
  EXPECT_EQ(source.metadata().space, "wrist");
  EXPECT_THAT(*source.metadata().source, HasSubstr("fist.handpose = fist, point.handpose = pointing"));
  const auto rows = test::all_rows(source);
  ASSERT_EQ(rows.size(), 4u);
  const std::array<Hand, 4> hands = {Hand::Left, Hand::Right, Hand::Left, Hand::Right};
  const std::array<const char*, 4> labels = {"fist", "fist", "pointing", "pointing"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(rows[i].frame.hand, hands[i]);
    EXPECT_EQ(rows[i].label, labels[i]);
    EXPECT_EQ(rows[i].frame.t_ns, static_cast<std::int64_t>(i / 2) * HandPoseSource::kFramePeriodNs);
    EXPECT_FALSE(rows[i].frame[Joint::Palm].position_valid());
    EXPECT_TRUE(std::isnan(rows[i].frame[Joint::Wrist].radius));
  }
  // The moved left hand comes out as the unmoved one: wrist space.
  for (std::size_t j = 0; j < 25; ++j) {
    const Joint joint = kWebXrJoint[j];
    EXPECT_LT((rows[2].frame[joint].position - rows[0].frame[joint].position).norm(), 2e-6f) << j;
    EXPECT_LT(rows[2].frame[joint].orientation.angularDistance(rows[0].frame[joint].orientation), 1e-4f) << j;
  }
}

TEST(ImportHandpose, MalformedFiles) {
  EXPECT_THAT(test::input_error_of([] { read_handpose_file("/nonexistent/x.handpose"); }),
              HasSubstr("/nonexistent/x.handpose: file does not exist"));
  {
    const auto path = test::write_text(test::output_dir() / "short.handpose", std::string(100, '\0'));
    EXPECT_THAT(test::input_error_of([&] { read_handpose_file(path); }),
                HasSubstr("short.handpose: is 100 bytes, expected 3404"));
  }
  HandPoseFloats count;
  count.v[0] = 24.0f;
  EXPECT_THAT(handpose_error(count), HasSubstr("joint count (first float) is 24, expected 25"));
  HandPoseFloats nan;
  nan.matrix(1, 7)[5] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THAT(handpose_error(nan), HasSubstr("right hand, WebXR joint 7 (index_intermediate): matrix has a non-finite value"));
  HandPoseFloats scaled;
  for (int k = 0; k < 3; ++k) scaled.matrix(0, 3)[k] *= 1.1f;
  EXPECT_THAT(handpose_error(scaled), HasSubstr("left hand, WebXR joint 3 (thumb_distal): rotation part is not orthonormal"));
  HandPoseFloats mirrored;
  for (int k = 0; k < 3; ++k) mirrored.matrix(0, 4)[k] *= -1.0f;
  EXPECT_THAT(handpose_error(mirrored), HasSubstr("left hand, WebXR joint 4 (thumb_tip): rotation part is a reflection"));
  HandPoseFloats projective;
  projective.matrix(1, 0)[3] = 0.5f;
  EXPECT_THAT(handpose_error(projective), HasSubstr("right hand, WebXR joint 0 (wrist): bottom row is (0.5, 0, 0, 1)"));
  HandPoseFloats weight;
  weight.v[1 + 800 + 30] = std::numeric_limits<float>::infinity();
  EXPECT_THAT(handpose_error(weight), HasSubstr("right hand, weight 5 is not finite"));
  const auto empty = test::output_dir("empty");  // a folder with no files at all
  EXPECT_THAT(test::input_error_of([&] { HandPoseSource source(empty); }), HasSubstr("directory has no *.handpose files"));
}

// -------------------------------------------------------------- webxr-csv

const std::string kWebXrHeader = "pose,hand,webxr_joint_index,openxr_joint_index,joint,px_m,py_m,pz_m,qx,qy,qz,qw";

std::string webxr_block(const std::string& pose, const std::string& hand) {
  std::string text;
  for (std::size_t i = 0; i < 25; ++i) {
    text += pose + "," + hand + "," + std::to_string(i) + "," + std::to_string(i + 1) + "," +
            std::string(kWebXrJointNames[i]) + "," +
            (i == 0 ? "0,0,0,0,0,0,1" : std::to_string(0.01 * static_cast<double>(i)) + ",-0.002,0.003,0.6,0,0,0.8") +
            "\n";
  }
  return text;
}

std::string webxr_error(const std::string& text) { return test::import_error_of<WebXrCsvSource>(text, "joints.csv"); }

TEST(ImportWebXrCsv, BlocksBecomeRowsAndHandsOfAPoseShareTime) {
  std::istringstream in(kWebXrHeader + "\r\n" + webxr_block("fist", "left") + webxr_block("fist", "right") +
                        webxr_block("point", "right") + webxr_block("point", "left") + webxr_block("point", "left"));
  WebXrCsvSource source(in, "joints.csv");
  const auto rows = test::all_rows(source);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].frame.t_ns, 0);
  EXPECT_EQ(rows[1].frame.t_ns, 0);
  EXPECT_EQ(rows[2].frame.t_ns, WebXrCsvSource::kFramePeriodNs);
  EXPECT_EQ(rows[3].frame.t_ns, WebXrCsvSource::kFramePeriodNs);
  EXPECT_EQ(rows[4].frame.t_ns, 2 * WebXrCsvSource::kFramePeriodNs) << "a hand seen again: the next frame";
  EXPECT_EQ(rows[0].label, "fist");
  EXPECT_EQ(rows[2].label, "pointing");
  EXPECT_EQ(rows[2].frame.hand, Hand::Right);
  const JointPose& tip = rows[0].frame[Joint::LittleTip];
  EXPECT_EQ(tip.position, Vector3f(0.24f, -0.002f, 0.003f));
  EXPECT_EQ(tip.orientation.coeffs(), Eigen::Vector4f(0.6f, 0.0f, 0.0f, 0.8f));
  EXPECT_EQ(tip.flags, location_flags::kAll);
  EXPECT_EQ(rows[0].frame[Joint::Palm].flags, 0u);
}

TEST(ImportWebXrCsv, MalformedInput) {
  EXPECT_THAT(webxr_error(""), HasSubstr("joints.csv: empty file"));
  EXPECT_THAT(webxr_error("pose,hand\n"), HasSubstr("joints.csv:1: header has 2 fields, expected 12"));
  std::string header = kWebXrHeader;
  header.replace(header.find("qw"), 2, "w");
  EXPECT_THAT(webxr_error(header + "\n"), HasSubstr("joints.csv:1: header field 12 is `w`, expected `qw`"));

  const std::string good = kWebXrHeader + "\n" + webxr_block("fist", "left");  // lines 1..26
  std::string block = webxr_block("flat", "right");                            // lines 27..51
  const auto line_start = [&](int k) {  // offset of the k-th line (0-based) of `block`
    std::size_t at = 0;
    for (int i = 0; i < k; ++i) at = block.find('\n', at) + 1;
    return at;
  };
  EXPECT_THAT(webxr_error(good + block.substr(0, line_start(10))),
              HasSubstr("joints.csv:36: file ends inside a block: 10 of 25 joints of pose `flat`"));
  {
    std::string b = block;
    b.replace(line_start(3), 0, "flat,right,3,4,thumb-phalanx-distal,0,0,0,0,0,0,1,9\n");
    EXPECT_THAT(webxr_error(good + b), HasSubstr("joints.csv:30: row has 13 fields, expected 12"));
  }
  // One text replaced in the second block, and the error it must give.
  const struct {
    const char* from;
    const char* to;
    const char* error;
  } replaced[] = {
      {",5,6,", ",6,7,", "joints.csv:32: field 3 (webxr_joint_index): `6`, expected 5"},
      {"index-finger-tip", "index-finger-end", "joints.csv:36: field 5 (joint): `index-finger-end`"},
      {"0.6,0,0,0.8", "0.6,0,0,0.9", "joints.csv:28: fields 9..12 (qx..qw): quaternion is not unit length"},
      {",-0.002,", ",-0.0o2,", "joints.csv:28: field 7 (py_m): `-0.0o2` is not a finite number"},
  };
  for (const auto& r : replaced) {
    std::string b = block;
    b.replace(b.find(r.from), std::string_view(r.from).size(), r.to);
    EXPECT_THAT(webxr_error(good + b), HasSubstr(r.error)) << r.from << " -> " << r.to;
  }
  EXPECT_THAT(webxr_error(good + webxr_block("flat", "middle")), HasSubstr("joints.csv:27: field 2 (hand): `middle`"));
  {
    std::string b = block;
    b.replace(line_start(24), 4, "horn");
    EXPECT_THAT(webxr_error(good + b), HasSubstr("joints.csv:51: pose `horn`, hand `right` inside the block of pose `flat`"));
  }
}

// ---------------------------------------------------- real Quest poses

// The reference: ../shared's poses.capture.csv is the same 14 hand poses
// already in capture CSV v1 (6-digit values).
void expect_reproduces_reference(const std::vector<CaptureRow>& imported) {
  const auto reference = read_capture(test::shared_path(kQuestPoses));
  ASSERT_EQ(imported.size(), reference.size());
  ASSERT_EQ(imported.size(), 14u);
  for (std::size_t r = 0; r < imported.size(); ++r) {
    const HandFrame& a = imported[r].frame;
    const HandFrame& b = reference[r].frame;
    EXPECT_EQ(a.hand, b.hand) << r;
    EXPECT_EQ(imported[r].label, reference[r].label) << r;
    EXPECT_EQ(a.active, b.active) << r;
    for (std::size_t j = 0; j < kJointCount; ++j) {
      EXPECT_EQ(a.joints[j].flags, b.joints[j].flags) << r << " " << kJointNames[j];
      if (!b.joints[j].position_valid()) continue;
      // 6-digit rounding in the reference: half a unit of the 6th decimal.
      EXPECT_LT((a.joints[j].position - b.joints[j].position).cwiseAbs().maxCoeff(), 1e-6f) << r << " " << kJointNames[j];
      // Same rotation and the same sign as the reference.
      EXPECT_LT((a.joints[j].orientation.coeffs() - b.joints[j].orientation.coeffs()).cwiseAbs().maxCoeff(), 2e-6f)
          << r << " " << kJointNames[j];
    }
  }
}

TEST(ImportHandyworkReal, HandposeFilesReproducePosesCapture) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  HandPoseSource source(test::shared_path(kQuestDir));
  ASSERT_EQ(source.files().size(), 7u);
  expect_reproduces_reference(test::all_rows(source));
}

TEST(ImportHandyworkReal, WebXrCsvReproducesPosesCapture) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  HANDLOCO_REQUIRE_SHARED(kQuestJoints);
  WebXrCsvSource source(test::shared_path(kQuestJoints));
  expect_reproduces_reference(test::all_rows(source));
}

TEST(ImportHandyworkReal, CountsPerClassAfterImport) {
  // 7 poses x 2 hands: fist and point once each (2 rows each), 5 others unknown
  // (ls *.handpose: fist flat horns point relax shaka vulcan).
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  const auto out = test::output_dir() / "quest.capture.csv";
  auto source = open_import_source(ImportFormat::HandPose, test::shared_path(kQuestDir), {});
  const ImportSummary summary = import_capture(*source, out, kQuestDir);
  EXPECT_EQ(summary.rows, 14);
  EXPECT_EQ(summary.rows_per_label,
            (std::map<std::string, std::int64_t>{{"fist", 2}, {"pointing", 2}, {"unknown", 10}}));
  const auto back = read_capture(out);
  EXPECT_EQ(back.size(), 14u);
}

}  // namespace
}  // namespace handloco
