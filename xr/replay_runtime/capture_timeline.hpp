#pragma once
// A capture CSV v1 as a continuous signal: both hands and the head at any time
// between the first and the last row, which is what an OpenXR runtime must
// answer for a predicted display time that need not fall on a recorded row.
//
// Between two rows of a hand: positions (and radii) linearly, orientations by
// slerp. A joint is valid only where BOTH neighbouring rows have it valid (its
// flags are the AND of theirs): interpolation never invents tracking. A hand
// is active only where both neighbours are active. On a row's exact time the
// row itself comes back unchanged. Outside [first, last] a hand is inactive.
//
// The head: per time, the right hand's row's head, else the left's (what
// `handloco replay` uses for the right hand), interpolated the same way.
//
// No OpenXR here: the runtime converts; this stays testable on its own. The
// whole capture is held in memory (about 1 KB per row).

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "handloco/hand/hand_frame.hpp"

namespace handloco::replay_runtime {

class CaptureTimeline {
 public:
  // Reads the capture (InputError for a bad file, naming file:line).
  static CaptureTimeline load(const std::filesystem::path& path);
  // From rows already in memory, each hand's in time order (as CaptureReader guarantees).
  CaptureTimeline(std::vector<HandFrame> left, std::vector<HandFrame> right,
                  std::vector<std::pair<std::int64_t, Pose>> head);

  // Earliest and latest row time over both hands (and the head); 0, 0 when empty.
  std::int64_t first_t_ns() const { return first_; }
  std::int64_t last_t_ns() const { return last_; }
  bool empty() const { return empty_; }

  // The hand at t_ns (frame.t_ns = t_ns).
  HandFrame hand(Hand hand, std::int64_t t_ns) const;
  // The head at t_ns; nullopt where unknown.
  std::optional<Pose> head(std::int64_t t_ns) const;

 private:
  std::array<std::vector<HandFrame>, 2> hands_;
  std::vector<std::pair<std::int64_t, Pose>> head_;
  std::int64_t first_ = 0;
  std::int64_t last_ = 0;
  bool empty_ = true;
};

// One joint between two samples at fraction u in [0, 1] (exposed for tests).
JointPose interpolate_joint(const JointPose& a, const JointPose& b, float u);

}  // namespace handloco::replay_runtime
