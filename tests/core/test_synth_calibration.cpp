// The synthesizer's reference hand, recomputed from the real Quest poses.
//
// Every constant in core/src/synth/reference_hand.cpp comes from here: this
// test derives the skeleton and the 7 poses' angles from
// ../shared/data/hands/quest_handywork/poses.capture.csv, and fails if the
// compiled-in numbers differ, printing the block to paste in their place.
// The method is in docs/synthesizer.md ("Calibration").

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/shared_data.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/pipe/features.hpp"
#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/reference_hand.hpp"

namespace handloco::synth {
namespace {

using Eigen::Matrix3f;
using Eigen::Quaternionf;
using Eigen::Vector3f;

using test::kQuestPoses;
constexpr const char* kQuestNamed = "data/hands/quest_handywork/handywork_poses_joints.csv";
constexpr float kDeg = 3.14159265358979f / 180.0f;

// ------------------------------------------------------------ the real poses

struct RealPose {
  QuestPose pose;
  Hand hand;  // as recorded; `joints` is always the right-hand form
  HandJoints joints;
};

// The named WebXR dump: (pose, hand) -> wrist-relative joint positions, to
// name the capture's rows (the capture carries only class labels).
std::map<std::pair<std::string, std::string>, std::array<Vector3f, kJointCount>> named_positions() {
  std::map<std::pair<std::string, std::string>, std::array<Vector3f, kJointCount>> out;
  std::ifstream in(test::shared_path(kQuestNamed));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) c.push_back(cell);
    if (c.size() < 8) continue;
    const std::size_t joint = std::stoul(c[3]);
    out[{c[0], c[1]}][joint] = Vector3f(std::stof(c[5]), std::stof(c[6]), std::stof(c[7]));
  }
  return out;
}

std::vector<RealPose> load_real_poses() {
  const auto named = named_positions();
  std::vector<RealPose> poses;
  for (const CaptureRow& row : read_capture(test::shared_path(kQuestPoses))) {
    HandFrame f;
    to_wrist_frame(row.frame, f);
    // Name the row: the dump's pose of the same hand whose joints coincide.
    std::optional<QuestPose> name;
    for (std::size_t p = 0; p < kQuestPoseCount; ++p) {
      const auto it = named.find({std::string(kQuestPoseNames[p]), std::string(hand_name(row.frame.hand))});
      if (it == named.end()) continue;
      float worst = 0.0f;
      for (std::size_t j = 1; j < kJointCount; ++j) {
        worst = std::max(worst, (it->second[j] - f.joints[j].position).norm());
      }
      if (worst < 1e-5f) name = static_cast<QuestPose>(p);
    }
    EXPECT_TRUE(name.has_value()) << "a capture row matches no named pose";
    if (!name) continue;
    mirror_to_right(f);
    RealPose r{*name, row.frame.hand, {}};
    r.joints = f.joints;
    poses.push_back(r);
  }
  return poses;
}

const RealPose& find(const std::vector<RealPose>& poses, QuestPose p, Hand h) {
  for (const RealPose& r : poses) {
    if (r.pose == p && r.hand == h) return r;
  }
  throw std::runtime_error("pose missing");
}

// ----------------------------------------------------------------- helpers

const JointPose& at(const HandJoints& j, Joint joint) { return j[index_of(joint)]; }
Joint next(Joint j, std::size_t k) { return static_cast<Joint>(index_of(j) + k); }

// Geodesic angle between two rotations, degrees.
float angle_between(const Quaternionf& a, const Quaternionf& b) {
  const Quaternionf d = a.conjugate() * b;
  return 2.0f * std::atan2(d.vec().norm(), std::abs(d.w())) / kDeg;
}

// child in parent's frame
Quaternionf relative(const HandJoints& j, Joint parent, Joint child) {
  return (at(j, parent).orientation.conjugate() * at(j, child).orientation).normalized();
}
Vector3f offset(const HandJoints& j, Joint parent, Joint child) {
  return at(j, parent).orientation.conjugate() * (at(j, child).position - at(j, parent).position);
}

Vector3f rotation_vector(const Quaternionf& q) {
  const Eigen::AngleAxisf aa(q);
  return aa.angle() * aa.axis();
}

// Minimise f over a box: a coarse grid, then pattern search with shrinking steps.
std::pair<float, float> minimize2(const std::function<float(float, float)>& f, float lo0, float hi0, float lo1,
                                  float hi1) {
  float b0 = lo0, b1 = lo1, best = f(lo0, lo1);
  for (float x = lo0; x <= hi0; x += 2.0f) {
    for (float y = lo1; y <= hi1; y += 2.0f) {
      const float v = f(x, y);
      if (v < best) best = v, b0 = x, b1 = y;
    }
  }
  for (float step = 1.0f; step > 1e-4f; step *= 0.5f) {
    bool improved = true;
    while (improved) {
      improved = false;
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          const float x = b0 + static_cast<float>(dx) * step, y = b1 + static_cast<float>(dy) * step;
          const float v = f(x, y);
          if (v < best - 1e-9f) best = v, b0 = x, b1 = y, improved = true;
        }
      }
    }
  }
  return {b0, b1};
}

float minimize1(const std::function<float(float)>& f, float lo, float hi) {
  return minimize2([&](float x, float) { return f(x); }, lo, hi, 0.0f, 0.0f).first;
}

// Golden-section search of a smooth 1-D function.
float golden(const std::function<float(float)>& f, float lo, float hi) {
  const float g = 0.618034f;
  float a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a);
  float fc = f(c), fd = f(d);
  for (int i = 0; i < 40; ++i) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
    }
  }
  return 0.5f * (a + b);
}

// Fits: the angles whose model rotation is closest to `d` (rest removed).
// A tiny pull toward zero abduction picks one answer where the MCP nears
// 90 degrees of flexion and abduction and roll become the same motion.
struct McpFit {
  float abduction, flexion, error_deg;
};
McpFit fit_mcp(const Quaternionf& d, float twist) {
  const auto cost = [&](float abd, float flex) {
    const float e = angle_between(mcp_rotation(abd, flex, twist), d);
    return e * e + 1e-3f * abd * abd;
  };
  const auto [abd, flex] = minimize2(cost, -40.0f, 40.0f, -40.0f, 130.0f);
  return {abd, flex, angle_between(mcp_rotation(abd, flex, twist), d)};
}
std::pair<float, float> fit_hinge(const Quaternionf& d, float twist) {
  const auto cost = [&](float flex) { return angle_between(hinge_rotation(flex, twist), d); };
  const float flex = minimize1(cost, -40.0f, 130.0f);
  return {flex, cost(flex)};
}

// ------------------------------------------------------------- calibration

struct Calibration {
  HandSkeleton skeleton;
  std::vector<HandPose> fits;  // per real pose, in load order
  std::array<HandPose, kQuestPoseCount> poses{};
  float max_offset_spread_mm = 0.0f;  // how rigid the real bones are
  float max_fit_error_deg = 0.0f;
};

Calibration calibrate(const std::vector<RealPose>& real) {
  Calibration c;
  HandSkeleton& s = c.skeleton;
  const HandJoints& flat = find(real, QuestPose::Flat, Hand::Right).joints;

  // Bones: the offset of each joint from its parent, in the parent's frame,
  // from the flat right hand; the spread over all 14 frames shows the real
  // skeleton is rigid.
  const auto bone = [&](Joint parent, Joint child) {
    const Vector3f b = offset(flat, parent, child);
    for (const RealPose& r : real) {
      c.max_offset_spread_mm = std::max(c.max_offset_spread_mm, 1000.0f * (offset(r.joints, parent, child) - b).norm());
    }
    return b;
  };

  // Long fingers.
  for (Finger f : kLongFingers) {
    LongFingerGeometry& g = s.finger(f);
    const Joint j0 = first_joint(f);
    g.metacarpal_position = at(flat, j0).position;
    g.metacarpal_orientation = at(flat, j0).orientation;
    for (const RealPose& r : real) {
      c.max_offset_spread_mm =
          std::max(c.max_offset_spread_mm, 1000.0f * (at(r.joints, j0).position - g.metacarpal_position).norm());
    }
    for (std::size_t k = 0; k < 4; ++k) g.bones[k] = bone(next(j0, k), next(j0, k + 1));
    for (std::size_t k = 0; k < 3; ++k) g.rest[k] = relative(flat, next(j0, k), next(j0, k + 1));
    // Twist: the roll coupling that best explains all 14 frames.
    for (std::size_t k = 0; k < 3; ++k) {
      const auto total = [&](float twist) {
        float sum = 0.0f;
        for (const RealPose& r : real) {
          const Quaternionf d = g.rest[k].conjugate() * relative(r.joints, next(j0, k), next(j0, k + 1));
          const float e = k == 0 ? fit_mcp(d, twist).error_deg : fit_hinge(d, twist).second;
          sum += e * e;
        }
        return sum;
      };
      g.twist[k] = golden(total, -0.4f, 0.4f);
    }
  }

  // Thumb.
  ThumbGeometry& t = s.thumb;
  t.metacarpal_position = at(flat, Joint::ThumbMetacarpal).position;
  t.metacarpal_orientation = at(flat, Joint::ThumbMetacarpal).orientation;
  for (std::size_t k = 0; k < 3; ++k) t.bones[k] = bone(next(Joint::ThumbMetacarpal, k), next(Joint::ThumbMetacarpal, k + 1));
  for (std::size_t k = 0; k < 2; ++k) {
    t.rest[k] = relative(flat, next(Joint::ThumbMetacarpal, k), next(Joint::ThumbMetacarpal, k + 1));
  }
  // CMC axes: principal directions of the 14 metacarpal rotations away from
  // flat (rotation vectors in the flat metacarpal's frame). The largest is the
  // flexion across the palm (sign: the fist flexes), the second the abduction
  // (sign: the vulcan salute, thumb spread, abducts), the third their normal.
  std::vector<Vector3f> rv;
  Matrix3f moment = Matrix3f::Zero();
  for (const RealPose& r : real) {
    rv.push_back(rotation_vector(t.metacarpal_orientation.conjugate() * at(r.joints, Joint::ThumbMetacarpal).orientation));
    moment += rv.back() * rv.back().transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Matrix3f> eig(moment);
  Vector3f e1 = eig.eigenvectors().col(2), e2 = eig.eigenvectors().col(1);
  const auto index_of_pose = [&](QuestPose p, Hand h) {
    for (std::size_t i = 0; i < real.size(); ++i) {
      if (real[i].pose == p && real[i].hand == h) return i;
    }
    return std::size_t{0};
  };
  if (e1.dot(rv[index_of_pose(QuestPose::Fist, Hand::Right)]) < 0.0f) e1 = -e1;
  if (e2.dot(rv[index_of_pose(QuestPose::Vulcan, Hand::Right)]) < 0.0f) e2 = -e2;
  t.cmc_axes.col(0) = e1;
  t.cmc_axes.col(1) = e2;
  t.cmc_axes.col(2) = e1.cross(e2);
  // Glide: least squares of (p - p_flat) = G * (flexion, abduction) in rad.
  // The real roll stays within 2 degrees, too little to measure a glide for
  // it: its column stays zero rather than extrapolate noise.
  Eigen::Matrix<float, 3, 2> pc = Eigen::Matrix<float, 3, 2>::Zero();
  Eigen::Matrix2f cc = Eigen::Matrix2f::Zero();
  std::vector<Vector3f> cmc;
  for (std::size_t i = 0; i < real.size(); ++i) {
    cmc.push_back(t.cmc_axes.transpose() * rv[i]);
    const Eigen::Vector2f c2 = cmc.back().head<2>();
    const Vector3f dp = at(real[i].joints, Joint::ThumbMetacarpal).position - t.metacarpal_position;
    pc += dp * c2.transpose();
    cc += c2 * c2.transpose();
  }
  t.cmc_glide = Matrix3f::Zero();
  t.cmc_glide.leftCols<2>() = pc * cc.inverse();
  for (std::size_t k = 0; k < 2; ++k) {
    const Joint parent = next(Joint::ThumbMetacarpal, k), child = next(Joint::ThumbMetacarpal, k + 1);
    const auto total = [&](float twist) {
      float sum = 0.0f;
      for (const RealPose& r : real) {
        const float e = fit_hinge(t.rest[k].conjugate() * relative(r.joints, parent, child), twist).second;
        sum += e * e;
      }
      return sum;
    };
    t.twist[k] = golden(total, -0.4f, 0.4f);
  }
  s.radius = reference_skeleton().radius;  // not calibrated (no radii in the data)
  s.scale = 1.0f;

  // Every real frame's angles.
  for (std::size_t i = 0; i < real.size(); ++i) {
    const HandJoints& j = real[i].joints;
    HandPose p;
    p.thumb.cmc_flexion = cmc[i].x() / kDeg;
    p.thumb.cmc_abduction = cmc[i].y() / kDeg;
    p.thumb.cmc_roll = cmc[i].z() / kDeg;
    const auto thumb_hinge = [&](std::size_t k) {
      const auto [flex, err] = fit_hinge(
          t.rest[k].conjugate() * relative(j, next(Joint::ThumbMetacarpal, k), next(Joint::ThumbMetacarpal, k + 1)),
          t.twist[k]);
      c.max_fit_error_deg = std::max(c.max_fit_error_deg, err);
      return flex;
    };
    p.thumb.mcp_flexion = thumb_hinge(0);
    p.thumb.ip_flexion = thumb_hinge(1);
    for (Finger f : kLongFingers) {
      const LongFingerGeometry& g = s.finger(f);
      const Joint j0 = first_joint(f);
      const McpFit m = fit_mcp(g.rest[0].conjugate() * relative(j, j0, next(j0, 1)), g.twist[0]);
      c.max_fit_error_deg = std::max(c.max_fit_error_deg, m.error_deg);
      FingerAngles& a = p.finger(f);
      a.mcp_abduction = m.abduction;
      a.mcp_flexion = m.flexion;
      const auto pip = fit_hinge(g.rest[1].conjugate() * relative(j, next(j0, 1), next(j0, 2)), g.twist[1]);
      const auto dip = fit_hinge(g.rest[2].conjugate() * relative(j, next(j0, 2), next(j0, 3)), g.twist[2]);
      c.max_fit_error_deg = std::max({c.max_fit_error_deg, pip.second, dip.second});
      a.pip_flexion = pip.first;
      a.dip_flexion = dip.first;
    }
    c.fits.push_back(p);
  }
  // Each pose: the mean of its two hands.
  for (std::size_t q = 0; q < kQuestPoseCount; ++q) {
    std::vector<HandPose> both;
    for (std::size_t i = 0; i < real.size(); ++i) {
      if (static_cast<std::size_t>(real[i].pose) == q) both.push_back(c.fits[i]);
    }
    if (both.size() == 2) c.poses[q] = blend(both[0], both[1], 0.5f);
  }
  return c;
}

// ------------------------------------------------------------- printing

std::string num(float v) {
  if (std::abs(v) < 5e-8f) v = 0.0f;
  char b[32];
  std::snprintf(b, sizeof b, "%.7gf", static_cast<double>(v));
  std::string s = b;
  if (s.find('.') == std::string::npos && s.find('e') == std::string::npos) s.insert(s.size() - 1, ".0");
  return s;
}
std::string v3(const Vector3f& v) { return "{" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "}"; }
std::string q4(Quaternionf q) {
  q.normalize();
  if (q.w() < 0.0f) q.coeffs() = -q.coeffs();
  return "{" + num(q.x()) + ", " + num(q.y()) + ", " + num(q.z()) + ", " + num(q.w()) + "}";
}

std::string constants_block(const Calibration& c) {
  std::ostringstream o;
  const HandSkeleton& s = c.skeleton;
  o << "// BEGIN calibrated constants\n";
  o << "constexpr std::array<LongFingerNumbers, 4> kLongFingers = {{\n";
  const char* names[] = {"index", "middle", "ring", "little"};
  for (std::size_t i = 0; i < kLongFingerCount; ++i) {
    const LongFingerGeometry& g = s.fingers[i];
    o << "    // " << names[i] << "\n    {" << v3(g.metacarpal_position) << ",\n     " << q4(g.metacarpal_orientation)
      << ",\n     {{" << v3(g.bones[0]) << ", " << v3(g.bones[1]) << ",\n       " << v3(g.bones[2]) << ", "
      << v3(g.bones[3]) << "}},\n     {{" << q4(g.rest[0]) << ",\n       " << q4(g.rest[1]) << ",\n       "
      << q4(g.rest[2]) << "}},\n     {" << num(g.twist[0]) << ", " << num(g.twist[1]) << ", " << num(g.twist[2])
      << "}},\n";
  }
  o << "}};\n";
  const ThumbGeometry& t = s.thumb;
  o << "constexpr ThumbNumbers kThumb = {\n    " << v3(t.metacarpal_position) << ",\n    "
    << q4(t.metacarpal_orientation) << ",\n    {{" << v3(t.cmc_axes.col(0)) << ",\n      " << v3(t.cmc_axes.col(1))
    << ",\n      " << v3(t.cmc_axes.col(2)) << "}},\n    {{" << v3(t.cmc_glide.col(0)) << ",\n      "
    << v3(t.cmc_glide.col(1)) << ",\n      " << v3(t.cmc_glide.col(2)) << "}},\n    {{" << v3(t.bones[0]) << ", "
    << v3(t.bones[1]) << ",\n      " << v3(t.bones[2]) << "}},\n    {{" << q4(t.rest[0]) << ",\n      "
    << q4(t.rest[1]) << "}},\n    {" << num(t.twist[0]) << ", " << num(t.twist[1]) << "}};\n";
  o << "constexpr std::array<PoseNumbers, kQuestPoseCount> kQuestPoses = {{\n";
  for (std::size_t q = 0; q < kQuestPoseCount; ++q) {
    const HandPose& p = c.poses[q];
    o << "    // " << kQuestPoseNames[q] << "\n    {" << num(p.thumb.cmc_flexion) << ", " << num(p.thumb.cmc_abduction)
      << ", " << num(p.thumb.cmc_roll) << ", " << num(p.thumb.mcp_flexion) << ", " << num(p.thumb.ip_flexion);
    for (const FingerAngles& f : p.fingers) {
      o << ",\n     " << num(f.mcp_flexion) << ", " << num(f.mcp_abduction) << ", " << num(f.pip_flexion) << ", "
        << num(f.dip_flexion);
    }
    o << "},\n";
  }
  o << "}};\n// END calibrated constants\n";
  return o.str();
}

// ------------------------------------------------------------- comparing

// The twists come out of nested numerical minimisations, so they are
// compared to 2e-3 (0.2 degrees of roll at 100 degrees of flexion), the rest
// to 2e-5 (m, or quaternion components).
constexpr float kTwistWeight = 0.01f;

float max_diff(const HandSkeleton& a, const HandSkeleton& b) {
  float d = 0.0f;
  const auto qd = [](const Quaternionf& x, const Quaternionf& y) {
    return std::min((x.coeffs() - y.coeffs()).cwiseAbs().maxCoeff(), (x.coeffs() + y.coeffs()).cwiseAbs().maxCoeff());
  };
  for (std::size_t i = 0; i < kLongFingerCount; ++i) {
    const LongFingerGeometry &x = a.fingers[i], &y = b.fingers[i];
    d = std::max(d, (x.metacarpal_position - y.metacarpal_position).cwiseAbs().maxCoeff());
    d = std::max(d, qd(x.metacarpal_orientation, y.metacarpal_orientation));
    for (std::size_t k = 0; k < 4; ++k) d = std::max(d, (x.bones[k] - y.bones[k]).cwiseAbs().maxCoeff());
    for (std::size_t k = 0; k < 3; ++k) d = std::max({d, qd(x.rest[k], y.rest[k]), kTwistWeight * std::abs(x.twist[k] - y.twist[k])});
  }
  const ThumbGeometry &x = a.thumb, &y = b.thumb;
  d = std::max(d, (x.metacarpal_position - y.metacarpal_position).cwiseAbs().maxCoeff());
  d = std::max(d, qd(x.metacarpal_orientation, y.metacarpal_orientation));
  d = std::max(d, (x.cmc_axes - y.cmc_axes).cwiseAbs().maxCoeff());
  d = std::max(d, (x.cmc_glide - y.cmc_glide).cwiseAbs().maxCoeff());
  for (std::size_t k = 0; k < 3; ++k) d = std::max(d, (x.bones[k] - y.bones[k]).cwiseAbs().maxCoeff());
  for (std::size_t k = 0; k < 2; ++k) d = std::max({d, qd(x.rest[k], y.rest[k]), kTwistWeight * std::abs(x.twist[k] - y.twist[k])});
  return d;
}

float max_angle_diff(const HandPose& a, const HandPose& b) {
  float d = std::max({std::abs(a.thumb.cmc_flexion - b.thumb.cmc_flexion),
                      std::abs(a.thumb.cmc_abduction - b.thumb.cmc_abduction),
                      std::abs(a.thumb.cmc_roll - b.thumb.cmc_roll), std::abs(a.thumb.mcp_flexion - b.thumb.mcp_flexion),
                      std::abs(a.thumb.ip_flexion - b.thumb.ip_flexion)});
  for (std::size_t i = 0; i < kLongFingerCount; ++i) {
    const FingerAngles &x = a.fingers[i], &y = b.fingers[i];
    d = std::max({d, std::abs(x.mcp_flexion - y.mcp_flexion), std::abs(x.mcp_abduction - y.mcp_abduction),
                  std::abs(x.pip_flexion - y.pip_flexion), std::abs(x.dip_flexion - y.dip_flexion)});
  }
  return d;
}

// Worst joint distance, mm, between two right-hand wrist-frame hands.
float max_joint_distance_mm(const HandJoints& a, const HandJoints& b) {
  float d = 0.0f;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (j == index_of(Joint::Palm)) continue;  // the real poses have none
    d = std::max(d, 1000.0f * (a[j].position - b[j].position).norm());
  }
  return d;
}

class Calibrated : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::exists(test::shared_path(kQuestPoses))) return;
    real_ = new std::vector<RealPose>(load_real_poses());
    calibration_ = new Calibration(calibrate(*real_));
  }
  static void TearDownTestSuite() {
    delete real_;
    delete calibration_;
    real_ = nullptr;
    calibration_ = nullptr;
  }
  static std::vector<RealPose>* real_;
  static Calibration* calibration_;
};
std::vector<RealPose>* Calibrated::real_ = nullptr;
Calibration* Calibrated::calibration_ = nullptr;

TEST_F(Calibrated, RealSkeletonIsRigidAndFourteenPosesAreNamed) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  ASSERT_EQ(real_->size(), 14u);
  // The Quest's skeleton has fixed bones and a rigid palm: what justifies one
  // offset per bone.
  EXPECT_LT(calibration_->max_offset_spread_mm, 0.05f);
  std::cout << "largest spread of a bone offset over the 14 frames: " << calibration_->max_offset_spread_mm
            << " mm\nlargest joint-rotation fit residual: " << calibration_->max_fit_error_deg << " degrees\n";
}

TEST_F(Calibrated, CompiledConstantsMatchTheRealPoses) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  const float skeleton_diff = max_diff(calibration_->skeleton, reference_skeleton());
  float angle_diff = 0.0f;
  for (std::size_t q = 0; q < kQuestPoseCount; ++q) {
    angle_diff = std::max(angle_diff, max_angle_diff(calibration_->poses[q], quest_pose_angles(static_cast<QuestPose>(q))));
  }
  EXPECT_LT(skeleton_diff, 2e-5f);
  EXPECT_LT(angle_diff, 0.05f);  // degrees
  if (skeleton_diff >= 2e-5f || angle_diff >= 0.05f) {
    std::cout << "core/src/synth/reference_hand.cpp is out of date; paste this block:\n" << constants_block(*calibration_);
  }
}

TEST_F(Calibrated, EachRealFrameIsReproducedByItsFittedAngles) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  // Fitted joint rotations reproduce the real ones to a few degrees (the
  // model's joints have 1 or 2 degrees of freedom and a fixed roll coupling;
  // the runtime's have a little more play: measured 3.8 degrees at worst);
  // positions follow from the rigid bones and, for the thumb's base, the
  // linear glide (measured 2.7 mm at worst).
  EXPECT_LT(calibration_->max_fit_error_deg, 5.0f);
  float worst = 0.0f;
  for (std::size_t i = 0; i < real_->size(); ++i) {
    const HandJoints synthetic = pose_right_hand(reference_skeleton(), calibration_->fits[i]);
    const float d = max_joint_distance_mm(synthetic, (*real_)[i].joints);
    worst = std::max(worst, d);
    std::cout << kQuestPoseNames[static_cast<std::size_t>((*real_)[i].pose)] << " "
              << hand_name((*real_)[i].hand) << ": worst joint " << d << " mm\n";
  }
  EXPECT_LT(worst, 3.0f);
}

// The fitted angles, for docs/synthesizer.md and for choosing the families'
// ranges: thumb cmc flexion/abduction/roll, mcp, ip | per finger mcp flexion,
// abduction, pip, dip (degrees).
TEST_F(Calibrated, PrintsTheFittedAngles) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  for (std::size_t i = 0; i < real_->size(); ++i) {
    const HandPose& p = calibration_->fits[i];
    std::printf("%-7s %-5s | %6.1f %6.1f %6.1f %6.1f %6.1f", kQuestPoseNames[static_cast<std::size_t>((*real_)[i].pose)].data(),
                hand_name((*real_)[i].hand).data(), static_cast<double>(p.thumb.cmc_flexion),
                static_cast<double>(p.thumb.cmc_abduction), static_cast<double>(p.thumb.cmc_roll),
                static_cast<double>(p.thumb.mcp_flexion), static_cast<double>(p.thumb.ip_flexion));
    for (const FingerAngles& f : p.fingers) {
      std::printf(" | %6.1f %6.1f %6.1f %6.1f", static_cast<double>(f.mcp_flexion), static_cast<double>(f.mcp_abduction),
                  static_cast<double>(f.pip_flexion), static_cast<double>(f.dip_flexion));
    }
    std::printf("\n");
  }
}

TEST_F(Calibrated, RealPosesLieWithinTheJointLimits) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  for (std::size_t i = 0; i < real_->size(); ++i) {
    EXPECT_TRUE(within_limits(calibration_->fits[i]))
        << kQuestPoseNames[static_cast<std::size_t>((*real_)[i].pose)] << " " << hand_name((*real_)[i].hand);
  }
}

}  // namespace
}  // namespace handloco::synth
