#pragma once
// The reference hand, calibrated on the real Meta Quest poses in
// ../shared/data/hands/quest_handywork/poses.capture.csv (7 poses x 2 hands):
// its skeleton and the joint angles of those 7 poses. The numbers are
// constants in reference_hand.cpp: the library never reads ../shared.
// tests/core/test_synth_calibration.cpp recomputes every one of them from the
// real file and fails (printing the new table) if they differ; how each is
// derived is in docs/synthesizer.md.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "handloco/synth/hand_pose.hpp"
#include "handloco/synth/skeleton.hpp"

namespace handloco::synth {

// Quest's hand at scale 1: zero angles are the real "flat" right hand.
const HandSkeleton& reference_skeleton();

// The real poses, in the order of the capture file.
enum class QuestPose : std::uint8_t { Fist, Flat, Horns, Point, Relax, Shaka, Vulcan };
inline constexpr std::size_t kQuestPoseCount = 7;
inline constexpr std::array<std::string_view, kQuestPoseCount> kQuestPoseNames = {
    "fist", "flat", "horns", "point", "relax", "shaka", "vulcan"};

// The angles that reproduce a real pose on the reference skeleton: the mean
// of the fits to its right hand and to its mirrored left hand.
const HandPose& quest_pose_angles(QuestPose pose);

}  // namespace handloco::synth
