#pragma once
// Both hands' trackers (XR_EXT_hand_tracking) and their joints as core's
// HandFrame: the OpenXR joint order is the project's Joint order, and the
// location flags are the capture format's flags, so the copy is one to one.

#include <openxr/openxr.h>

#include <array>

#include "handloco/hand/hand_frame.hpp"
#include "xr_session.hpp"

namespace handloco::xr {

class HandTrackers {
 public:
  HandTrackers(const Instance& instance, const Session& session);
  ~HandTrackers();
  HandTrackers(const HandTrackers&) = delete;
  HandTrackers& operator=(const HandTrackers&) = delete;

  // The hand at `time` in `base`; frame.t_ns = time. Inactive: every joint invalid.
  // Returns true when the runtime says the hand is doing its system gesture
  // (XR_FB_hand_tracking_aim; always false without it): the pipe then takes the
  // frame as low confidence, so it cannot steer.
  bool locate(Hand hand, XrSpace base, XrTime time, HandFrame& frame) const;

 private:
  const Instance& instance_;
  std::array<XrHandTrackerEXT, 2> trackers_{XR_NULL_HANDLE, XR_NULL_HANDLE};  // by Hand
};

}  // namespace handloco::xr
