#include "xr_check.hpp"

#include <openxr/openxr_reflection.h>

#include <string_view>

namespace handloco::xr {

const char* result_name(XrResult result) {
  switch (result) {
#define HANDLOCO_RESULT_CASE(name, value) \
  case name:                             \
    return #name;
    XR_LIST_ENUM_XrResult(HANDLOCO_RESULT_CASE)
#undef HANDLOCO_RESULT_CASE
    default:
      return result < 0 ? "an unknown XrResult failure" : "an unknown XrResult success";
  }
}

XrResult check_result(XrResult result, const char* call, const char* file, int line) {
  if (XR_SUCCEEDED(result)) return result;
  // Source paths from the repository root down: xr/src/...
  std::string_view where = file;
  if (const auto at = where.rfind("xr/src/"); at != std::string_view::npos) where.remove_prefix(at);
  std::string what = std::string(call) + " failed: " + result_name(result) + " (" + std::string(where) + ":" +
                     std::to_string(line) + ")";
  if (result == XR_ERROR_RUNTIME_UNAVAILABLE) {
    what += "; no OpenXR runtime is active (set XR_RUNTIME_JSON to a runtime's manifest, e.g. "
            "<build>/xr/replay_runtime/handloco_replay_runtime.json)";
  } else if (result == XR_ERROR_RUNTIME_FAILURE) {
    what += "; the runtime's own message, if any, is above";
  }
  if (result == XR_ERROR_SESSION_LOST || result == XR_ERROR_INSTANCE_LOST) throw XrLost(what, result);
  throw XrError(what, result);
}

}  // namespace handloco::xr
