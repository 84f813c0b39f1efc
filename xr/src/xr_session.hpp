#pragma once
// A session and the two spaces the app needs: LOCAL (the tracking space the
// pipe works in; capture files record in it) and VIEW (the head).

#include <openxr/openxr.h>

#include <optional>

#include "handloco/hand_frame.hpp"
#include "xr_instance.hpp"

namespace handloco::xr {

class Session {
 public:
  explicit Session(Instance& instance);  // headless
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  XrSession handle() const { return session_; }
  XrSpace local() const { return local_; }

  void begin();  // on READY
  void end();    // on STOPPING
  bool running() const { return running_; }

  // The head (VIEW) in LOCAL at `time`; nullopt when the runtime cannot say.
  std::optional<Pose> head(XrTime time) const;

 private:
  Instance& instance_;
  XrSession session_ = XR_NULL_HANDLE;
  XrSpace local_ = XR_NULL_HANDLE;
  XrSpace view_ = XR_NULL_HANDLE;
  bool running_ = false;
};

}  // namespace handloco::xr
