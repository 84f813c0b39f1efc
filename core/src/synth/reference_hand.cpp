// The reference hand: Meta Quest's hand skeleton and the angles of its 7 real
// poses, as calibrated on ../shared/data/hands/quest_handywork/poses.capture.csv
// by tests/core/test_synth_calibration.cpp (docs/synthesizer.md, "Calibration").
// The block between BEGIN and END is that test's output, pasted verbatim.

#include "handloco/synth/reference_hand.hpp"

namespace handloco::synth {

namespace {

using V3 = std::array<float, 3>;
using Q4 = std::array<float, 4>;  // x, y, z, w

struct LongFingerNumbers {
  V3 metacarpal_position;
  Q4 metacarpal_orientation;
  std::array<V3, 4> bones;
  std::array<Q4, 3> rest;
  V3 twist;
};

struct ThumbNumbers {
  V3 metacarpal_position;
  Q4 metacarpal_orientation;
  std::array<V3, 3> cmc_axes;   // flexion, abduction, roll
  std::array<V3, 3> cmc_glide;  // per radian of flexion, abduction, roll
  std::array<V3, 3> bones;
  std::array<Q4, 2> rest;
  std::array<float, 2> twist;
};

// cmc flexion, abduction, roll, thumb mcp, ip; then mcp flexion, abduction,
// pip, dip for index, middle, ring, little.
using PoseNumbers = std::array<float, 5 + 4 * 4>;

// BEGIN calibrated constants
constexpr std::array<LongFingerNumbers, 4> kLongFingers = {{
    // index
    {{-0.015884f, -0.00942f, -0.041028f},
     {-0.103015f, 0.09777496f, 0.009749996f, 0.9898146f},
     {{{0.003229209f, 0.01346628f, -0.05378589f}, {4.736357e-07f, -7.596973e-07f, -0.03792729f},
       {-1.422886e-07f, -8.882125e-08f, -0.02430443f}, {0.0002950662f, 0.001025931f, -0.02236277f}}},
     {{{0.1097025f, -0.2034449f, 0.01584697f, 0.9727921f},
       {-0.03694044f, -0.006241576f, -0.02600853f, 0.9989595f},
       {0.0007249955f, -0.02604385f, -0.01644836f, 0.9995252f}}},
     {0.01162829f, 0.001255156f, 0.01761207f}},
    // middle
    {{-0.003259f, -0.00942f, -0.040879f},
     {-0.115359f, 0.011635f, -0.05907098f, 0.9914976f},
     {{{0.001215068f, 0.01942524f, -0.05167553f}, {2.280867e-07f, 1.267399e-07f, -0.04292686f},
       {0.0f, -2.679444e-07f, -0.02754891f}, {0.0003083895f, 0.001136742f, -0.02496541f}}},
     {{{0.08200323f, -0.08081611f, 0.04233604f, 0.9924474f},
       {0.001977936f, -0.004378565f, -0.01122891f, 0.9999254f},
       {0.008160166f, -0.0009091271f, -0.04282345f, 0.9990489f}}},
     {0.01376096f, -0.001164215f, -0.07999574f}},
    // ring
    {{0.008266f, -0.00942f, -0.037907f},
     {-0.126282f, -0.07464898f, -0.127165f, 0.9809738f},
     {{{-0.0009370847f, 0.0167925f, -0.04888183f}, {7.257331e-07f, -5.539332e-07f, -0.03899576f},
       {-3.986788e-07f, -9.140058e-08f, -0.02657368f}, {0.0002575416f, 0.001608017f, -0.02432595f}}},
     {{{0.094253f, 0.03208779f, 0.07166929f, 0.9924467f},
       {-0.00567625f, -0.00279035f, -0.03363248f, 0.9994143f},
       {0.02414134f, 0.02918429f, -0.003519714f, 0.9992763f}}},
     {0.008708213f, -0.01319753f, -0.06134307f}},
    // little
    {{0.022999f, -0.00942f, -0.034074f},
     {-0.01831199f, -0.140343f, -0.2070359f, 0.9680417f},
     {{{-2.704095e-06f, -8.575153e-07f, -0.0456501f}, {-3.560126e-07f, 1.498702e-07f, -0.03071991f},
       {2.848246e-07f, -4.10364e-07f, -0.02031178f}, {-0.0002465638f, 0.001216368f, -0.02192279f}}},
     {{{-0.02157297f, 0.1456859f, 0.08981709f, 0.9850093f},
       {0.01328367f, -0.04293732f, -0.03761721f, 0.9982809f},
       {-0.022801f, 0.04913789f, 0.0008062121f, 0.9985315f}}},
     {-0.08007406f, -0.02961184f, -0.04071721f}},
}};
constexpr ThumbNumbers kThumb = {
    {-0.03032f, -0.015908f, -0.034412f},
    {0.1943609f, 0.2202099f, 0.5249498f, 0.7988487f},
    {{{-0.4513124f, 0.8101553f, 0.3741193f},
      {0.6264458f, 0.5862098f, -0.5137352f},
      {-0.6355177f, 0.002510428f, -0.7720821f}}},
    {{{0.008763017f, -0.009229192f, -0.004175181f},
      {-0.006231781f, 0.01799428f, 0.009187319f},
      {0.0f, 0.0f, 0.0f}}},
    {{{-4.582107e-07f, 3.49246e-07f, -0.03251296f}, {8.195639e-08f, 3.732275e-07f, -0.03379276f},
      {0.0006704489f, 0.001026865f, -0.024591f}}},
    {{{-0.2430284f, -0.04785f, -0.08123638f, 0.9654264f},
      {0.05149104f, 0.06448018f, 0.08338143f, 0.9930955f}}},
    {0.06545536f, -0.07323974f}};
constexpr std::array<PoseNumbers, kQuestPoseCount> kQuestPoses = {{
    // fist
    {53.99593f, -3.276702f, 0.4137447f, 3.817627f, 55.87457f,
     55.396f, 8.96582f, 103.8031f, 65.1225f,
     61.03625f, 2.950317f, 107.0454f, 57.974f,
     71.57092f, -6.142761f, 97.09381f, 63.97803f,
     78.99524f, -7.730042f, 91.66199f, 46.948f},
    // flat
    {0.95841f, -1.565318f, -0.3221362f, -2.461243f, 2.290344f,
     -1.226624f, 2.666626f, 3.618286f, 2.93335f,
     0.1005249f, 3.109497f, -6.103516e-05f, -1.490784f,
     0.03747559f, 3.039001f, 0.0f, -0.05084229f,
     -1.553894f, 2.462585f, 1.22467f, -2.360657f},
    // horns
    {55.19777f, 1.24658f, 1.079764f, 8.016357f, 48.45575f,
     14.30188f, 18.87939f, 4.846558f, -0.8286133f,
     56.12427f, 1.168091f, 99.44739f, 66.15881f,
     62.72235f, -8.421753f, 93.15625f, 67.9151f,
     24.38159f, -28.64551f, 0.2288208f, -5.361206f},
    // point
    {0.9131989f, 9.647935f, 0.1266676f, -25.0459f, -15.55835f,
     -5.79895f, 4.369507f, 8.936829f, -0.4029541f,
     69.9505f, 0.09667969f, 95.78174f, 63.94189f,
     77.99628f, -6.652405f, 93.55725f, 63.22839f,
     79.75952f, -7.089294f, 94.1828f, 49.19214f},
    // relax
    {28.29375f, 7.153425f, -1.33768f, -15.8374f, 11.14453f,
     7.836243f, 6.265808f, 13.2467f, 2.966736f,
     10.81909f, 0.557373f, 18.94208f, 5.293396f,
     8.376892f, -7.641174f, 13.58716f, 8.681213f,
     3.511169f, -17.48401f, 18.00702f, 1.765564f},
    // shaka
    {25.71212f, 2.748128f, -1.50961f, -12.00415f, 4.415283f,
     76.63763f, 15.89325f, 70.69336f, 34.10425f,
     60.44281f, 6.115906f, 101.574f, 53.48828f,
     50.41077f, -4.826172f, 101.2679f, 61.26886f,
     27.55682f, -25.36542f, 45.19617f, 6.367676f},
    // vulcan
    {-8.137222f, 20.43971f, 0.4603518f, -16.2467f, -4.192627f,
     7.990723f, 17.16339f, 11.29004f, 3.221497f,
     13.58154f, 14.64624f, 1.458862f, -0.1409912f,
     17.396f, -14.60901f, 2.093628f, 4.529907f,
     10.58154f, -22.21191f, 17.89404f, -2.939026f},
}};
// END calibrated constants

// Joint radii: the real poses carry none (WebXR reported no radii in that
// dump), so these are typical adult values at the reference size, m. Nothing
// in the pipe reads them; they keep the capture's columns filled as a live
// OpenXR runtime fills them.
constexpr std::array<float, kJointCount> kRadius = {
    0.0200f,                                 // palm
    0.0180f,                                 // wrist
    0.0170f, 0.0120f, 0.0100f, 0.0085f,      // thumb metacarpal .. tip
    0.0160f, 0.0105f, 0.0090f, 0.0080f, 0.0070f,  // index
    0.0160f, 0.0110f, 0.0095f, 0.0082f, 0.0072f,  // middle
    0.0150f, 0.0100f, 0.0088f, 0.0078f, 0.0068f,  // ring
    0.0140f, 0.0090f, 0.0078f, 0.0070f, 0.0062f,  // little
};

Eigen::Vector3f vec(const V3& v) { return {v[0], v[1], v[2]}; }
Eigen::Quaternionf quat(const Q4& q) { return Eigen::Quaternionf(q[3], q[0], q[1], q[2]).normalized(); }

HandSkeleton build_reference() {
  HandSkeleton s;
  for (std::size_t i = 0; i < kLongFingerCount; ++i) {
    const LongFingerNumbers& n = kLongFingers[i];
    LongFingerGeometry& g = s.fingers[i];
    g.metacarpal_position = vec(n.metacarpal_position);
    g.metacarpal_orientation = quat(n.metacarpal_orientation);
    for (std::size_t k = 0; k < 4; ++k) g.bones[k] = vec(n.bones[k]);
    for (std::size_t k = 0; k < 3; ++k) g.rest[k] = quat(n.rest[k]);
    g.twist = n.twist;
  }
  ThumbGeometry& t = s.thumb;
  t.metacarpal_position = vec(kThumb.metacarpal_position);
  t.metacarpal_orientation = quat(kThumb.metacarpal_orientation);
  for (int c = 0; c < 3; ++c) {
    t.cmc_axes.col(c) = vec(kThumb.cmc_axes[static_cast<std::size_t>(c)]);
    t.cmc_glide.col(c) = vec(kThumb.cmc_glide[static_cast<std::size_t>(c)]);
  }
  for (std::size_t k = 0; k < 3; ++k) t.bones[k] = vec(kThumb.bones[k]);
  for (std::size_t k = 0; k < 2; ++k) t.rest[k] = quat(kThumb.rest[k]);
  t.twist = kThumb.twist;
  s.radius = kRadius;
  s.scale = 1.0f;
  return s;
}

HandPose build_pose(const PoseNumbers& n) {
  HandPose p;
  p.thumb = {n[0], n[1], n[2], n[3], n[4]};
  for (std::size_t i = 0; i < kLongFingerCount; ++i) {
    p.fingers[i] = {n[5 + 4 * i], n[6 + 4 * i], n[7 + 4 * i], n[8 + 4 * i]};
  }
  return p;
}

}  // namespace

const HandSkeleton& reference_skeleton() {
  static const HandSkeleton skeleton = build_reference();
  return skeleton;
}

const HandPose& quest_pose_angles(QuestPose pose) {
  static const std::array<HandPose, kQuestPoseCount> poses = [] {
    std::array<HandPose, kQuestPoseCount> p;
    for (std::size_t i = 0; i < kQuestPoseCount; ++i) p[i] = build_pose(kQuestPoses[i]);
    return p;
  }();
  return poses[static_cast<std::size_t>(pose)];
}

}  // namespace handloco::synth
