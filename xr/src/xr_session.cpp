#include "xr_session.hpp"

#include "xr_check.hpp"

namespace handloco::xr {
namespace {

XrSpace reference_space(XrSession session, XrReferenceSpaceType type) {
  auto info = xr_struct<XrReferenceSpaceCreateInfo>(XR_TYPE_REFERENCE_SPACE_CREATE_INFO);
  info.referenceSpaceType = type;
  info.poseInReferenceSpace.orientation.w = 1.0f;
  XrSpace space = XR_NULL_HANDLE;
  HANDLOCO_XR_CHECK(xrCreateReferenceSpace(session, &info, &space));
  return space;
}

}  // namespace

Session::Session(Instance& instance) : instance_(instance) {
  // Headless (XR_MND_headless): no graphics binding in the chain.
  auto info = xr_struct<XrSessionCreateInfo>(XR_TYPE_SESSION_CREATE_INFO);
  info.systemId = instance.system();
  HANDLOCO_XR_CHECK(xrCreateSession(instance.handle(), &info, &session_));
  try {
    local_ = reference_space(session_, XR_REFERENCE_SPACE_TYPE_LOCAL);
    view_ = reference_space(session_, XR_REFERENCE_SPACE_TYPE_VIEW);
  } catch (...) {
    xrDestroySession(session_);  // destroys its spaces too
    throw;
  }
}

Session::~Session() {
  if (instance_.lost()) return;  // everything went with the instance
  // Destroying the session destroys its spaces; results are moot on the way out.
  xrDestroySession(session_);
}

void Session::begin() {
  auto info = xr_struct<XrSessionBeginInfo>(XR_TYPE_SESSION_BEGIN_INFO);
  // Headless sessions have no views; the type is required by the struct, ignored by the runtime.
  info.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  HANDLOCO_XR_CHECK(xrBeginSession(session_, &info));
  running_ = true;
}

void Session::end() {
  HANDLOCO_XR_CHECK(xrEndSession(session_));
  running_ = false;
}

std::optional<Pose> Session::head(XrTime time) const {
  auto location = xr_struct<XrSpaceLocation>(XR_TYPE_SPACE_LOCATION);
  HANDLOCO_XR_CHECK(xrLocateSpace(view_, local_, time, &location));
  constexpr XrSpaceLocationFlags kValid = XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT;
  if ((location.locationFlags & kValid) != kValid) return std::nullopt;
  Pose head;
  const XrPosef& p = location.pose;
  head.position = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  head.orientation = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  return head;
}

}  // namespace handloco::xr
