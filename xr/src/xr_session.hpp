#pragma once
// A session and the two spaces the app needs: the tracking space the pipe works in
// (STAGE where the runtime offers it: its origin on the floor, so heights are real;
// else LOCAL) and VIEW (the head). Recordings are written in the tracking space.

#include <openxr/openxr.h>

#include <optional>

#include "handloco/hand/hand_frame.hpp"
#include "xr_instance.hpp"

namespace handloco::xr {

class Session {
 public:
  // graphics_binding: the XrGraphicsBindingVulkan2KHR to chain, or null (headless).
  Session(Instance& instance, const void* graphics_binding);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  XrSession handle() const { return session_; }
  XrSpace tracking() const { return tracking_; }
  // "stage" or "local": the capture format's name of the tracking space.
  const char* tracking_name() const { return stage_ ? "stage" : "local"; }

  void begin();  // on READY
  void end();    // on STOPPING
  bool running() const { return running_; }

  // The head (VIEW) in the tracking space at `time`; nullopt when the runtime cannot say.
  std::optional<Pose> head(XrTime time) const;

 private:
  Instance& instance_;
  XrSession session_ = XR_NULL_HANDLE;
  XrSpace tracking_ = XR_NULL_HANDLE;
  bool stage_ = false;
  XrSpace view_ = XR_NULL_HANDLE;
  bool running_ = false;
};

}  // namespace handloco::xr
