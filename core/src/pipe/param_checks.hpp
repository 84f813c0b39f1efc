#pragma once
// The parameter checks the pipe's stages share (private to core/src/pipe):
// a positive number, and a ramp between two speeds (the vignette's, the speed
// gain's) whose start is >= 0 and whose end lies above it.

#include <cmath>
#include <string>

namespace handloco::param_checks {

inline bool positive(double x) { return std::isfinite(x) && x > 0.0; }

// `fail(message)` unless start >= 0 and end > start (both finite); the messages
// read "<prefix><start_name> must be >= 0" and "<prefix><end_name> must be > <start_name>".
template <typename Fail>
void check_speed_ramp(const std::string& prefix, double start, const std::string& start_name, double end,
                      const std::string& end_name, Fail&& fail) {
  if (!(std::isfinite(start) && start >= 0.0)) fail(prefix + start_name + " must be >= 0");
  if (!(std::isfinite(end) && end > start)) fail(prefix + end_name + " must be > " + start_name);
}

}  // namespace handloco::param_checks
