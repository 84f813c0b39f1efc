// Independent synthetic frames (frames.hpp).

#include "handloco/synth/frames.hpp"

#include <stdexcept>

#include "handloco/synth/arm_pose.hpp"
#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/random.hpp"

namespace handloco::synth {

void synthesize_frames(const FrameSynthOptions& options, const RowSink& sink) {
  if (options.frames < 0) throw std::invalid_argument("frames must not be negative");
  if (!(options.rate_hz > 0.0)) throw std::invalid_argument("rate must be positive");
  if (options.hands.empty()) throw std::invalid_argument("no hands to synthesize");
  if (options.mix.families.empty()) throw std::invalid_argument("no gesture families to draw from");
  // Separate streams: what a hand looks like, where it is, and the tracker's
  // noise do not shift one another when one of them changes.
  Rng poses = Rng::derived(options.seed, 1);
  Rng places = Rng::derived(options.seed, 2);
  Rng noise = Rng::derived(options.seed, 3);
  for (std::int64_t k = 0; k < options.frames; ++k) {
    const std::int64_t t = frame_time_ns(k, options.rate_hz);
    const Pose head = sample_head(places);
    for (Hand hand : options.hands) {
      const Family family = options.mix.draw(poses);
      const HandPose pose = sample_pose(family, poses);
      const HandSkeleton skeleton = sample_skeleton(poses, options.size);
      // Drawn as a right hand beside the (mirrored, for a left hand) head;
      // place_hand mirrors a left hand back to the head's other side.
      const Pose wrist = sample_wrist(hand == Hand::Left ? mirrored(head) : head, places);
      CaptureRow row;
      row.frame = place_hand(pose_right_hand(skeleton, pose), wrist, hand, t);
      TrackerNoiseState(options.noise).apply(row.frame, 0.0, noise);
      row.label = std::string(family_label(family, pose));
      row.head = head;
      sink(row, family);
    }
  }
}

}  // namespace handloco::synth
