// The replay runtime's XR_FB_hand_tracking_aim (docs/xr.md, "The replay
// runtime"), driven directly through the real loader on a headless instance:
// listed with hand tracking and enableable (only with XR_EXT_hand_tracking),
// the aim state's status bits for an active and an inactive hand, its pose
// (the index tip in the base space), HANDLOCO_REPLAY_SYSTEM_GESTURE's window,
// and an aim state left untouched where the extension is not enabled.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "test_replay_vulkan_client.hpp"

using handloco::xr_test::set_replay_environment;

namespace {

// XrTime of `seconds` after the demo's first row (the demo starts at t_ns 0,
// which the runtime serves at XrTime 1 s).
XrTime after_first(double seconds) { return 1'000'000'000 + std::llround(seconds * 1e9); }

std::vector<std::string> offered_extensions() {
  uint32_t count = 0;
  EXPECT_EQ(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr), XR_SUCCESS);
  std::vector<XrExtensionProperties> properties(count, {XR_TYPE_EXTENSION_PROPERTIES, nullptr, {}, 0});
  EXPECT_EQ(xrEnumerateInstanceExtensionProperties(nullptr, count, &count, properties.data()), XR_SUCCESS);
  std::vector<std::string> names;
  for (const XrExtensionProperties& p : properties) {
    names.emplace_back(p.extensionName);
    if (names.back() == XR_FB_HAND_TRACKING_AIM_EXTENSION_NAME) {
      EXPECT_EQ(p.extensionVersion, static_cast<uint32_t>(XR_FB_hand_tracking_aim_SPEC_VERSION));
    }
  }
  return names;
}

bool contains(const std::vector<std::string>& names, std::string_view name) {
  for (const std::string& n : names) {
    if (n == name) return true;
  }
  return false;
}

// The replay environment with the aim extension offered (only on request:
// entry_points.cpp) and, if given, a system-gesture window.
void set_aim_environment(const char* system_gesture_window = nullptr) {
  set_replay_environment();
  setenv("HANDLOCO_REPLAY_HAND_AIM", "1", 1);
  if (system_gesture_window != nullptr) setenv("HANDLOCO_REPLAY_SYSTEM_GESTURE", system_gesture_window, 1);
}

// Whether the runtime offers hand tracking and the aim extension now; headless always.
void expect_offered(bool hand_tracking, bool aim) {
  const std::vector<std::string> offered = offered_extensions();
  EXPECT_EQ(contains(offered, XR_EXT_HAND_TRACKING_EXTENSION_NAME), hand_tracking);
  EXPECT_EQ(contains(offered, XR_FB_HAND_TRACKING_AIM_EXTENSION_NAME), aim);
  EXPECT_TRUE(contains(offered, XR_MND_HEADLESS_EXTENSION_NAME));
}

XrHandTrackingAimStateFB garbage_aim() {
  XrHandTrackingAimStateFB aim{};
  aim.type = XR_TYPE_HAND_TRACKING_AIM_STATE_FB;
  aim.status = 0xdead;
  aim.aimPose = {{0.5f, 0.5f, 0.5f, 0.5f}, {7.0f, 8.0f, 9.0f}};
  aim.pinchStrengthIndex = aim.pinchStrengthMiddle = aim.pinchStrengthRing = aim.pinchStrengthLittle = 0.75f;
  return aim;
}

// A headless instance with `extensions` (+ XR_MND_headless), and, where it
// has hand tracking, a session, a LOCAL space, one shifted by (1, 2, 3) and a
// tracker per hand.
class AimClient {
 public:
  AimClient() = default;
  AimClient(const AimClient&) = delete;
  AimClient& operator=(const AimClient&) = delete;
  ~AimClient() {
    if (instance != XR_NULL_HANDLE) xrDestroyInstance(instance);  // with everything in it
  }

  XrResult create(std::vector<const char*> extensions) {
    extensions.push_back(XR_MND_HEADLESS_EXTENSION_NAME);
    return handloco::xr_test::create_test_instance("test_replay_aim", extensions, &instance);
  }

  // An instance with hand tracking and aim.
  XrResult create_with_aim() {
    return create({XR_EXT_HAND_TRACKING_EXTENSION_NAME, XR_FB_HAND_TRACKING_AIM_EXTENSION_NAME});
  }
  // That instance, then set_up(); false on failure.
  bool create_with_aim_and_set_up() { return create_with_aim() == XR_SUCCESS && set_up(); }

  // The session, spaces and trackers; false on failure.
  bool set_up() {
    XrSystemGetInfo system_info{};
    system_info.type = XR_TYPE_SYSTEM_GET_INFO;
    system_info.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
    XrSystemId system = XR_NULL_SYSTEM_ID;
    if (XR_FAILED(xrGetSystem(instance, &system_info, &system))) return false;
    XrSessionCreateInfo session_info{};
    session_info.type = XR_TYPE_SESSION_CREATE_INFO;
    session_info.systemId = system;
    if (XR_FAILED(xrCreateSession(instance, &session_info, &session))) return false;
    XrReferenceSpaceCreateInfo space_info{};
    space_info.type = XR_TYPE_REFERENCE_SPACE_CREATE_INFO;
    space_info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_LOCAL;
    space_info.poseInReferenceSpace.orientation.w = 1.0f;
    if (XR_FAILED(xrCreateReferenceSpace(session, &space_info, &local))) return false;
    space_info.poseInReferenceSpace.position = {1.0f, 2.0f, 3.0f};
    if (XR_FAILED(xrCreateReferenceSpace(session, &space_info, &shifted))) return false;
    PFN_xrVoidFunction function = nullptr;
    if (XR_FAILED(xrGetInstanceProcAddr(instance, "xrCreateHandTrackerEXT", &function))) return false;
    const auto create_tracker = reinterpret_cast<PFN_xrCreateHandTrackerEXT>(function);
    if (XR_FAILED(xrGetInstanceProcAddr(instance, "xrLocateHandJointsEXT", &function))) return false;
    locate_joints = reinterpret_cast<PFN_xrLocateHandJointsEXT>(function);
    for (const XrHandEXT hand : {XR_HAND_LEFT_EXT, XR_HAND_RIGHT_EXT}) {
      XrHandTrackerCreateInfoEXT tracker_info{};
      tracker_info.type = XR_TYPE_HAND_TRACKER_CREATE_INFO_EXT;
      tracker_info.hand = hand;
      tracker_info.handJointSet = XR_HAND_JOINT_SET_DEFAULT_EXT;
      if (XR_FAILED(create_tracker(session, &tracker_info, &trackers[hand == XR_HAND_LEFT_EXT ? 0 : 1]))) {
        return false;
      }
    }
    return true;
  }

  // xrLocateHandJointsEXT of hand 0 (left) or 1 (right) at `time` in `base`,
  // `aim` chained on the locations (or, `on_info`, on the locate info).
  XrResult locate(int hand, XrTime time, XrSpace base, XrHandTrackingAimStateFB* aim, bool on_info = false) {
    XrHandJointsLocateInfoEXT info{};
    info.type = XR_TYPE_HAND_JOINTS_LOCATE_INFO_EXT;
    info.baseSpace = base;
    info.time = time;
    locations = {};
    locations.type = XR_TYPE_HAND_JOINT_LOCATIONS_EXT;
    locations.jointCount = XR_HAND_JOINT_COUNT_EXT;
    locations.jointLocations = joints.data();
    if (on_info) {
      info.next = aim;
    } else {
      locations.next = aim;
    }
    return locate_joints(trackers[static_cast<std::size_t>(hand)], &info, &locations);
  }

  XrInstance instance = XR_NULL_HANDLE;
  XrSession session = XR_NULL_HANDLE;
  XrSpace local = XR_NULL_HANDLE;
  XrSpace shifted = XR_NULL_HANDLE;  // LOCAL with poseInReferenceSpace at (1, 2, 3)
  std::array<XrHandTrackerEXT, 2> trackers{};
  PFN_xrLocateHandJointsEXT locate_joints = nullptr;
  XrHandJointLocationsEXT locations{};
  std::array<XrHandJointLocationEXT, XR_HAND_JOINT_COUNT_EXT> joints{};
};

constexpr XrHandTrackingAimFlagsFB kActive = XR_HAND_TRACKING_AIM_COMPUTED_BIT_FB | XR_HAND_TRACKING_AIM_VALID_BIT_FB;

void expect_identity(const XrPosef& pose) {
  EXPECT_EQ(pose.orientation.x, 0.0f);
  EXPECT_EQ(pose.orientation.y, 0.0f);
  EXPECT_EQ(pose.orientation.z, 0.0f);
  EXPECT_EQ(pose.orientation.w, 1.0f);
  EXPECT_EQ(pose.position.x, 0.0f);
  EXPECT_EQ(pose.position.y, 0.0f);
  EXPECT_EQ(pose.position.z, 0.0f);
}

void expect_same_pose(const XrPosef& a, const XrPosef& b) {
  EXPECT_EQ(std::memcmp(&a, &b, sizeof(XrPosef)), 0)
      << "(" << a.position.x << ", " << a.position.y << ", " << a.position.z << ") vs (" << b.position.x << ", "
      << b.position.y << ", " << b.position.z << ")";
}

// Field by field (a struct's padding need not survive a copy).
void expect_same_aim(const XrHandTrackingAimStateFB& a, const XrHandTrackingAimStateFB& b) {
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.next, b.next);
  EXPECT_EQ(a.status, b.status);
  expect_same_pose(a.aimPose, b.aimPose);
  EXPECT_EQ(a.pinchStrengthIndex, b.pinchStrengthIndex);
  EXPECT_EQ(a.pinchStrengthMiddle, b.pinchStrengthMiddle);
  EXPECT_EQ(a.pinchStrengthRing, b.pinchStrengthRing);
  EXPECT_EQ(a.pinchStrengthLittle, b.pinchStrengthLittle);
}

// xrCreateInstance with hand tracking and aim, HANDLOCO_REPLAY_SYSTEM_GESTURE set to `window`.
XrResult create_with_system_gesture(const char* window) {
  set_aim_environment(window);
  AimClient client;
  return client.create_with_aim();
}

TEST(ReplayAim, ListedWithHandTrackingAndEnableable) {
  set_aim_environment();
  expect_offered(/*hand_tracking=*/true, /*aim=*/true);
  {
    AimClient client;
    // The aim extension has no functions; hand tracking's are there.
    EXPECT_TRUE(client.create_with_aim_and_set_up());
  }
  // Without hand tracking, no aim either.
  setenv("HANDLOCO_REPLAY_NO_HAND_TRACKING", "1", 1);
  expect_offered(/*hand_tracking=*/false, /*aim=*/false);
  AimClient client;
  EXPECT_EQ(client.create({XR_FB_HAND_TRACKING_AIM_EXTENSION_NAME}), XR_ERROR_EXTENSION_NOT_PRESENT);
}

TEST(ReplayAim, OfferedOnlyOnRequest) {
  // Debian's 1.0.20 core validation layer rejects the struct where the spec chains it,
  // so by default the runtime does not offer the extension at all.
  set_replay_environment();
  expect_offered(/*hand_tracking=*/true, /*aim=*/false);
  AimClient client;
  EXPECT_EQ(client.create_with_aim(), XR_ERROR_EXTENSION_NOT_PRESENT);
}

TEST(ReplayAim, NeedsHandTrackingEnabledToo) {
  set_aim_environment();
  AimClient client;
  // 1.0.20 has no XR_ERROR_EXTENSION_DEPENDENCY_NOT_ENABLED.
  EXPECT_EQ(client.create({XR_FB_HAND_TRACKING_AIM_EXTENSION_NAME}), XR_ERROR_VALIDATION_FAILURE);
  EXPECT_EQ(client.instance, XR_NULL_HANDLE);
}

TEST(ReplayAim, BadSystemGestureFailsInstanceCreation) {
  for (const char* bad : {"4", "4-", "-4", "6-4", "4-4", "-1-2", "a-b", "4-6-7", "4 - 6", "4-6s", "nan-1", "1-inf",
                          "1-2e7"}) {
    EXPECT_EQ(create_with_system_gesture(bad), XR_ERROR_RUNTIME_FAILURE) << bad;
  }
  for (const char* good : {"4-6.5", "0-0.5", "0.25-1e3"}) {
    EXPECT_EQ(create_with_system_gesture(good), XR_SUCCESS) << good;
  }
}

// The demo's right hand drops out from 15 s to 15.3 s, the left stays: at
// 15.1 s the right's aim state is empty (status 0, identity pose), the left's
// status is `left_status`.
void expect_right_hand_out_at_15_1_s(AimClient& client, XrHandTrackingAimFlagsFB left_status) {
  XrHandTrackingAimStateFB aim = garbage_aim();
  ASSERT_EQ(client.locate(1, after_first(15.1), client.local, &aim), XR_SUCCESS);
  ASSERT_EQ(client.locations.isActive, XR_FALSE);
  EXPECT_EQ(aim.status, 0u);
  expect_identity(aim.aimPose);
  aim = garbage_aim();
  ASSERT_EQ(client.locate(0, after_first(15.1), client.local, &aim), XR_SUCCESS);
  ASSERT_EQ(client.locations.isActive, XR_TRUE);
  EXPECT_EQ(aim.status, left_status);
}

TEST(ReplayAim, StatusForActiveAndInactiveHands) {
  set_aim_environment();
  AimClient client;
  ASSERT_TRUE(client.create_with_aim_and_set_up());
  for (int hand = 0; hand < 2; ++hand) {
    // Active: computed and valid, no pinch, no system gesture (no window set).
    XrHandTrackingAimStateFB aim = garbage_aim();
    ASSERT_EQ(client.locate(hand, after_first(5.0), client.local, &aim), XR_SUCCESS);
    ASSERT_EQ(client.locations.isActive, XR_TRUE) << hand;
    EXPECT_EQ(aim.type, XR_TYPE_HAND_TRACKING_AIM_STATE_FB);
    EXPECT_EQ(aim.next, nullptr);
    EXPECT_EQ(aim.status, kActive) << hand;
    EXPECT_EQ(aim.pinchStrengthIndex, 0.0f);
    EXPECT_EQ(aim.pinchStrengthMiddle, 0.0f);
    EXPECT_EQ(aim.pinchStrengthRing, 0.0f);
    EXPECT_EQ(aim.pinchStrengthLittle, 0.0f);
    // Inactive (before the capture's first row): status 0, identity.
    aim = garbage_aim();
    ASSERT_EQ(client.locate(hand, after_first(-0.5), client.local, &aim), XR_SUCCESS);
    ASSERT_EQ(client.locations.isActive, XR_FALSE);
    EXPECT_EQ(aim.status, 0u) << hand;
    expect_identity(aim.aimPose);
    EXPECT_EQ(aim.pinchStrengthIndex, 0.0f);
  }
  expect_right_hand_out_at_15_1_s(client, kActive);
}

TEST(ReplayAim, AimPoseIsTheIndexTipInTheBaseSpace) {
  set_aim_environment();
  AimClient client;
  ASSERT_TRUE(client.create_with_aim_and_set_up());
  int valid_tips = 0;
  for (int hand = 0; hand < 2; ++hand) {
    for (const double s : {1.0, 5.0, 12.345, 20.0}) {
      XrHandTrackingAimStateFB aim = garbage_aim();
      ASSERT_EQ(client.locate(hand, after_first(s), client.local, &aim), XR_SUCCESS);
      ASSERT_EQ(client.locations.isActive, XR_TRUE) << hand << " " << s;
      const XrHandJointLocationEXT tip = client.joints[XR_HAND_JOINT_INDEX_TIP_EXT];
      expect_same_pose(aim.aimPose, tip.pose);
      const XrSpaceLocationFlags both = XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT;
      if ((tip.locationFlags & both) != both) continue;
      ++valid_tips;
      EXPECT_GT(std::abs(aim.aimPose.position.x) + std::abs(aim.aimPose.position.y) +
                    std::abs(aim.aimPose.position.z),
                0.01f);
      // In a base space shifted by (1, 2, 3): the same tip, moved by -(1, 2, 3).
      XrHandTrackingAimStateFB shifted = garbage_aim();
      ASSERT_EQ(client.locate(hand, after_first(s), client.shifted, &shifted), XR_SUCCESS);
      expect_same_pose(shifted.aimPose, client.joints[XR_HAND_JOINT_INDEX_TIP_EXT].pose);
      EXPECT_NEAR(shifted.aimPose.position.x, tip.pose.position.x - 1.0f, 1e-5);
      EXPECT_NEAR(shifted.aimPose.position.y, tip.pose.position.y - 2.0f, 1e-5);
      EXPECT_NEAR(shifted.aimPose.position.z, tip.pose.position.z - 3.0f, 1e-5);
      EXPECT_NEAR(shifted.aimPose.orientation.w, tip.pose.orientation.w, 1e-6);
      // The 1.0.20 header's place for it (the locate info's chain) works too.
      XrHandTrackingAimStateFB on_info = garbage_aim();
      ASSERT_EQ(client.locate(hand, after_first(s), client.local, &on_info, /*on_info=*/true), XR_SUCCESS);
      EXPECT_EQ(on_info.status, kActive);
      expect_same_pose(on_info.aimPose, aim.aimPose);
    }
  }
  EXPECT_GT(valid_tips, 4);
}

TEST(ReplayAim, SystemGestureOnlyInItsWindowAndOnlyOnActiveHands) {
  set_aim_environment("4-6.5");
  {
    AimClient client;
    ASSERT_TRUE(client.create_with_aim_and_set_up());
    const std::vector<std::pair<XrTime, bool>> cases = {
        {after_first(3.0), false},       {after_first(4.0) - 1, false}, {after_first(4.0), true},
        {after_first(5.0), true},        {after_first(6.5) - 1, true},  {after_first(6.5), false},
        {after_first(7.0), false},       {after_first(20.0), false}};
    for (int hand = 0; hand < 2; ++hand) {
      for (const auto& [time, gesture] : cases) {
        XrHandTrackingAimStateFB aim = garbage_aim();
        ASSERT_EQ(client.locate(hand, time, client.local, &aim), XR_SUCCESS);
        ASSERT_EQ(client.locations.isActive, XR_TRUE) << hand << " " << time;
        EXPECT_EQ(aim.status, gesture ? kActive | XR_HAND_TRACKING_AIM_SYSTEM_GESTURE_BIT_FB : kActive)
            << hand << " at " << time;
      }
    }
  }
  // A window over the right hand's dropout (15 s to 15.3 s): the inactive
  // hand's status stays 0, the active one has the gesture.
  setenv("HANDLOCO_REPLAY_SYSTEM_GESTURE", "14.9-15.5", 1);
  AimClient client;
  ASSERT_TRUE(client.create_with_aim_and_set_up());
  expect_right_hand_out_at_15_1_s(client, kActive | XR_HAND_TRACKING_AIM_SYSTEM_GESTURE_BIT_FB);
  XrHandTrackingAimStateFB aim = garbage_aim();
  ASSERT_EQ(client.locate(1, after_first(15.4), client.local, &aim), XR_SUCCESS);
  ASSERT_EQ(client.locations.isActive, XR_TRUE);
  EXPECT_EQ(aim.status, kActive | XR_HAND_TRACKING_AIM_SYSTEM_GESTURE_BIT_FB);
}

TEST(ReplayAim, NotEnabledLeavesTheAimStateUntouched) {
  set_aim_environment("4-6.5");
  AimClient client;
  ASSERT_EQ(client.create({XR_EXT_HAND_TRACKING_EXTENSION_NAME}), XR_SUCCESS);
  ASSERT_TRUE(client.set_up());
  for (int hand = 0; hand < 2; ++hand) {
    for (const double s : {-0.5, 5.0}) {
      const XrHandTrackingAimStateFB before = garbage_aim();
      XrHandTrackingAimStateFB aim = before;
      ASSERT_EQ(client.locate(hand, after_first(s), client.local, &aim), XR_SUCCESS);
      expect_same_aim(aim, before);
      aim = before;
      ASSERT_EQ(client.locate(hand, after_first(s), client.local, &aim, /*on_info=*/true), XR_SUCCESS);
      expect_same_aim(aim, before);
    }
  }
}

}  // namespace
