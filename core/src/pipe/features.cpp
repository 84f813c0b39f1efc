// The feature pipeline: wrist frame, mirroring, sign rule, and the feature
// sets' extraction functions behind FeatureExtractor.

#include "handloco/pipe/features.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

#include "handloco/hand/finger_chains.hpp"

namespace handloco {

namespace {

// Normalised by hand rather than with Eigen's normalized(), which returns a
// zero quaternion unchanged: here a zero (or NaN) quaternion becomes NaN and
// the frame is reported NonFinite instead of yielding plausible zeros.
Eigen::Quaternionf unit(const Eigen::Quaternionf& q) {
  return Eigen::Quaternionf(q.coeffs() / std::sqrt(q.coeffs().squaredNorm()));
}

}  // namespace

// ------------------------------------------------------------ wrist frame

WristFrame wrist_frame_of(const JointPose& wrist) {
  WristFrame f;
  f.origin = wrist.position;
  f.inverse = unit(wrist.orientation).conjugate();
  return f;
}

void to_wrist_frame(std::span<JointPose> joints, const WristFrame& wrist) {
  for (JointPose& j : joints) wrist.apply(j);
}

void to_wrist_frame(const HandFrame& in, HandFrame& out) {
  const WristFrame wrist = wrist_frame_of(in[Joint::Wrist]);  // before `out` may overwrite it
  if (&out != &in) out = in;
  to_wrist_frame(std::span<JointPose>(out.joints), wrist);
}

// --------------------------------------------------------------- mirroring

void mirror_x(std::span<JointPose> joints) {
  for (JointPose& j : joints) {
    j.position = mirror_x(j.position);
    j.orientation = mirror_x(j.orientation);
  }
}

void mirror_to_right(HandFrame& wrist_frame) {
  if (wrist_frame.hand != Hand::Left) return;
  mirror_x(std::span<JointPose>(wrist_frame.joints));
  wrist_frame.hand = Hand::Right;
}

// ------------------------------------------------------------ feature sets

namespace {

constexpr std::size_t kPaper168PerBone = 7;
// The table's width, without comparing pointers in a constant expression
// (GCC's -fsanitize=undefined rejects that).
constexpr std::size_t declared_width(std::string_view name) {
  for (const auto& info : kFeatureSets) {
    if (info.name == name) return info.width;
  }
  return 0;
}
static_assert(declared_width("paper168") == kOculusBoneCount * kPaper168PerBone);

// Every mapped joint needs both poses: the set reads positions and rotations.
constexpr std::uint32_t kPaper168Joints = oculus24_joint_mask();
constexpr std::uint32_t kPoseValid = location_flags::kPositionValid | location_flags::kOrientationValid;

bool all_valid(const HandFrame& frame, std::uint32_t joint_mask, std::uint32_t needed_flags) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (((joint_mask >> j) & 1u) != 0 && (frame.joints[j].flags & needed_flags) != needed_flags) return false;
  }
  return true;
}

// Exponent bits all set: infinity or NaN. Integer ops, so the loop
// vectorises (a float reduction would not, without -ffast-math).
bool all_finite(const float* v, std::size_t n) {
  std::uint32_t bad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    bad |= static_cast<std::uint32_t>((std::bit_cast<std::uint32_t>(v[i]) & 0x7f800000u) == 0x7f800000u);
  }
  return bad == 0;
}

// The 7 numbers of one bone, from its wrist-frame (and mirrored) pose.
void write_bone(float* out, std::size_t bone, const Eigen::Vector3f& p, const Eigen::Quaternionf& q) {
  const auto& r = kPaper168SignReference[bone];
  const Eigen::Quaternionf u = canonical_sign(unit(q), Eigen::Quaternionf(r[3], r[0], r[1], r[2]));
  float* o = out + bone * kPaper168PerBone;
  o[0] = p.x();
  o[1] = p.y();
  o[2] = p.z();
  o[3] = u.x();
  o[4] = u.y();
  o[5] = u.z();
  o[6] = u.w();
}

// A runtime glitch can collapse joints onto each other. Such a "hand" has
// finger bones of (almost) no length, and its wrist-relative features could
// read as a tight fist: it must never be classified (it would move the view).
// The shortest real bone, a little finger's distal phalanx, is about 15 mm.
constexpr float kMinBoneLength = 0.001f;  // m

bool has_collapsed_bone(const HandFrame& frame) {
  for (const auto& chain : kFingerChains) {
    Eigen::Vector3f previous = frame[Joint::Wrist].position;
    for (Joint j : chain) {
      const Eigen::Vector3f& p = frame[j].position;
      if ((p - previous).norm() < kMinBoneLength) return true;
      previous = p;
    }
  }
  return false;
}

FeatureStatus extract_paper168(const HandFrame& frame, float* out) {
  if (!frame.active) return FeatureStatus::HandInactive;
  if (!all_valid(frame, kPaper168Joints, kPoseValid)) return FeatureStatus::MissingJoints;
  if (has_collapsed_bone(frame)) return FeatureStatus::NonFinite;  // no usable geometry, like a NaN

  // Wrist frame and mirror folded into one map, computed once per frame:
  // positions p' = S R_w^T (p - p_w) with S = diag(-1, 1, 1) for a left hand,
  // orientations q' = mirror(q_w^-1 q), mirror negating y and z.
  const JointPose& wrist = frame[Joint::Wrist];
  const Eigen::Quaternionf wrist_inverse = wrist_frame_of(wrist).inverse;
  Eigen::Matrix3f to_local = wrist_inverse.toRotationMatrix();
  Eigen::Array4f q_sign(1.0f, 1.0f, 1.0f, 1.0f);  // x, y, z, w
  if (frame.hand == Hand::Left) {
    to_local.row(0) *= -1.0f;
    q_sign = Eigen::Array4f(1.0f, -1.0f, -1.0f, 1.0f);
  }

  // The 22 mapped bones. The wrist itself comes out as the exact identity.
  for (std::size_t b = 0; b < kOculusBoneCount; ++b) {
    const auto j = kOculusBoneJoint[b];
    if (!j || *j == Joint::Wrist) continue;
    const JointPose& joint = frame[*j];
    Eigen::Quaternionf q = wrist_inverse * joint.orientation;
    q.coeffs() = q.coeffs().array() * q_sign;
    write_bone(out, b, to_local * (joint.position - wrist.position), q);
  }
  write_bone(out, index_of(OculusBone::WristRoot), Eigen::Vector3f::Zero(), Eigen::Quaternionf::Identity());

  // The derived bones, in the wrist frame (where the wrist is the identity at
  // the origin): the derivations commute with rigid motions and the mirror.
  JointPose local_wrist;
  write_bone(out, index_of(OculusBone::ForearmStub), oculus_forearm_stub(local_wrist).position,
             Eigen::Quaternionf::Identity());
  const float* t1 = out + index_of(OculusBone::Thumb1) * kPaper168PerBone;
  JointPose local_metacarpal;
  local_metacarpal.position = Eigen::Vector3f(t1[0], t1[1], t1[2]);
  local_metacarpal.orientation = Eigen::Quaternionf(t1[6], t1[3], t1[4], t1[5]);
  const JointPose thumb0 = oculus_thumb0(local_wrist, local_metacarpal);
  write_bone(out, index_of(OculusBone::Thumb0), thumb0.position, thumb0.orientation);

  return all_finite(out, kOculusBoneCount * kPaper168PerBone) ? FeatureStatus::Ok : FeatureStatus::NonFinite;
}

// ------------------------------------------------------------- position

static_assert(declared_width("position") == 3 * kMediaPipeLandmarkCount);
static_assert(kMediaPipeJoint[5] == Joint::IndexProximal && kMediaPipeJoint[17] == Joint::LittleProximal,
              "kPositionConstantFeatures names the y of landmarks 5 and 17");

constexpr std::uint32_t kPositionJoints = [] {
  std::uint32_t mask = 0;
  for (Joint j : kMediaPipeJoint) mask |= std::uint32_t{1} << index_of(j);
  return mask;
}();

// Below this sine of the angle between the wrist->index and wrist->little
// bases, the hand is taken as degenerate (no plane to build the frame on).
// Real hands sit near 0.3-0.5; 1e-4 is far below any pose.
constexpr float kPositionMinPalmSine = 1e-4f;

FeatureStatus extract_position(const HandFrame& frame, float* out) {
  if (!frame.active) return FeatureStatus::HandInactive;
  if (!all_valid(frame, kPositionJoints, location_flags::kPositionValid)) return FeatureStatus::MissingJoints;

  // Wrist-relative, a left hand mirrored in x: the frame built below is
  // rigid-motion invariant, so the plane of the reflection does not matter and
  // a left hand comes out exactly as the right hand it mirrors.
  const Eigen::Vector3f origin = frame[Joint::Wrist].position;
  const Eigen::Array3f mirror = frame.hand == Hand::Left ? Eigen::Array3f(-1.0f, 1.0f, 1.0f) : Eigen::Array3f::Ones();
  const auto relative = [&](Joint j) -> Eigen::Vector3f { return (frame[j].position - origin).array() * mirror; };

  const Eigen::Vector3f index = relative(Joint::IndexProximal);
  const Eigen::Vector3f little = relative(Joint::LittleProximal);
  const float size = relative(Joint::MiddleProximal).norm();
  const Eigen::Vector3f back = little.cross(index);  // right hand: out of the back
  const float back_norm = back.norm();
  if (!(size > 0.0f) || !(back_norm > kPositionMinPalmSine * index.norm() * little.norm())) {
    return FeatureStatus::NonFinite;  // degenerate geometry (or NaN input): no frame exists
  }
  const Eigen::Vector3f y = back / back_norm;
  // index + little lies in the plane y is normal to; the projection only
  // removes float error, so the axes are orthonormal to float precision.
  Eigen::Vector3f z = -(index + little);
  z -= z.dot(y) * y;
  z.normalize();
  const Eigen::Vector3f x = y.cross(z);
  Eigen::Matrix3f to_local;
  to_local.row(0) = x / size;
  to_local.row(1) = y / size;
  to_local.row(2) = z / size;

  for (std::size_t k = 0; k < kMediaPipeLandmarkCount; ++k) {
    const Eigen::Vector3f p = to_local * relative(kMediaPipeJoint[k]);
    out[3 * k + 0] = p.x();
    out[3 * k + 1] = p.y();
    out[3 * k + 2] = p.z();
  }
  for (std::size_t i : kPositionConstantFeatures) out[i] = 0.0f;  // exact, not float noise
  return all_finite(out, 3 * kMediaPipeLandmarkCount) ? FeatureStatus::Ok : FeatureStatus::NonFinite;
}

// The extraction of each set in kFeatureSets. A new set is a row in
// kFeatureSets (feature_sets.hpp), a function above and a row here.
struct FeatureSetImpl {
  std::string_view name;
  FeatureExtractor::ExtractFn extract;
};

constexpr std::array<FeatureSetImpl, 2> kFeatureSetImpls = {{
    {"paper168", &extract_paper168},
    {"position", &extract_position},
}};

std::string known_feature_sets() {
  std::string names;
  for (const auto& info : kFeatureSets) {
    if (!names.empty()) names += ", ";
    names += info.name;
  }
  return names;
}

}  // namespace

std::string_view feature_status_name(FeatureStatus s) {
  switch (s) {
    case FeatureStatus::Ok: return "ok";
    case FeatureStatus::HandInactive: return "hand_inactive";
    case FeatureStatus::MissingJoints: return "missing_joints";
    case FeatureStatus::NonFinite: return "non_finite";
  }
  return "unknown";
}

FeatureExtractor::FeatureExtractor(std::string_view feature_set)
    : info_(find_feature_set(feature_set)), extract_(nullptr) {
  if (info_ == nullptr) {
    throw std::invalid_argument("unknown feature set '" + std::string(feature_set) +
                                "' (known: " + known_feature_sets() + ")");
  }
  for (const auto& impl : kFeatureSetImpls) {
    if (impl.name == info_->name) extract_ = impl.extract;
  }
  if (extract_ == nullptr) {
    throw std::invalid_argument("feature set '" + std::string(feature_set) +
                                "' has no extractor in this build");
  }
}

FeatureStatus FeatureExtractor::extract(const HandFrame& frame, float* out) const {
  return extract_(frame, out);
}

}  // namespace handloco
