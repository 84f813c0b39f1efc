// The replay runtime's graphics side (docs/xr.md, "The replay runtime"):
// XR_KHR_vulkan_enable2 sessions on lavapipe with Vulkan's validation layer,
// swapchains whose images come back as PNGs, stereo views from the recorded
// head, the HANDLOCO_REPLAY_STOP_AT restart, the error cases, and Debian's
// hello_xr run against the runtime with the OpenXR core validation layer.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/png_reader.hpp"
#include "support/test_output.hpp"
#include "test_replay_vulkan_client.hpp"

namespace fs = std::filesystem;
using handloco::xr_test::create_test_instance;
using handloco::xr_test::set_replay_environment;
using handloco::xr_test::wait_and_begin_frame;
using handloco::xr_test::VulkanXrClient;

namespace {

// A folder inside the running test's own output folder, emptied.
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = handloco::test::output_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

using handloco::Rgb;
using handloco::RgbImage;
using handloco::test::packed;
using handloco::test::read_png_rgb;

// --- the runtime's environment variables, checked at xrCreateInstance ---

XrResult create_instance_with(const char* name, const char* value) {
  set_replay_environment();
  setenv(name, value, 1);
  VulkanXrClient client;
  return client.create_instance();
}

TEST(ReplayVulkan, BadViewSizeFailsInstanceCreation) {
  for (const char* bad : {"0x0", "15x64", "64x4097", "abc", "128x", "x128", "128x128x1", "-16x16", "64X64"}) {
    EXPECT_EQ(create_instance_with("HANDLOCO_REPLAY_VIEW_SIZE", bad), XR_ERROR_RUNTIME_FAILURE) << bad;
  }
  EXPECT_EQ(create_instance_with("HANDLOCO_REPLAY_VIEW_SIZE", "16x4096"), XR_SUCCESS);
}

TEST(ReplayVulkan, BadFramesEveryAndStopAtFailInstanceCreation) {
  for (const char* bad : {"0", "-1", "1.5", "x"}) {
    EXPECT_EQ(create_instance_with("HANDLOCO_REPLAY_FRAMES_EVERY", bad), XR_ERROR_RUNTIME_FAILURE) << bad;
  }
  for (const char* bad : {"0", "-2", "nan", "1s"}) {
    EXPECT_EQ(create_instance_with("HANDLOCO_REPLAY_STOP_AT", bad), XR_ERROR_RUNTIME_FAILURE) << bad;
  }
}

TEST(ReplayVulkan, UnwritableFramesDirFailsInstanceCreation) {
  const fs::path dir = fresh_dir("unwritable");
  std::ofstream(dir / "a_file") << "not a directory\n";
  // Below a regular file: no one (root included) can create that directory.
  EXPECT_EQ(create_instance_with("HANDLOCO_REPLAY_FRAMES_DIR", (dir / "a_file" / "frames").c_str()),
            XR_ERROR_RUNTIME_FAILURE);
  // A missing directory is created.
  EXPECT_EQ(create_instance_with("HANDLOCO_REPLAY_FRAMES_DIR", (dir / "new" / "frames").c_str()), XR_SUCCESS);
  EXPECT_TRUE(fs::is_directory(dir / "new" / "frames"));
}

// --- sessions ---

TEST(ReplayVulkan, SessionNeedsTheGraphicsRequirementsCall) {
  set_replay_environment();
  VulkanXrClient client;
  ASSERT_EQ(client.create_instance(), XR_SUCCESS);
  ASSERT_TRUE(client.create_vulkan(/*requirements=*/false));
  EXPECT_EQ(client.create_session(), XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING);
  client.session = XR_NULL_HANDLE;
  // Neither a binding nor XR_MND_headless: no device to show anything on.
  EXPECT_EQ(client.create_session(/*with_binding=*/false), XR_ERROR_GRAPHICS_DEVICE_INVALID);
  client.session = XR_NULL_HANDLE;
  EXPECT_TRUE(VulkanXrClient::messages().empty());
}

TEST(ReplayVulkan, EnableTwoFunctionsOnlyOnAnInstanceThatEnabledIt) {
  set_replay_environment();
  XrInstance instance = XR_NULL_HANDLE;
  ASSERT_EQ(create_test_instance("test", {XR_MND_HEADLESS_EXTENSION_NAME}, &instance), XR_SUCCESS);
  PFN_xrVoidFunction function = nullptr;
  EXPECT_EQ(xrGetInstanceProcAddr(instance, "xrCreateVulkanDeviceKHR", &function), XR_ERROR_FUNCTION_UNSUPPORTED);
  EXPECT_EQ(function, nullptr);
  // A headless instance has no views.
  XrSystemGetInfo system_info{};
  system_info.type = XR_TYPE_SYSTEM_GET_INFO;
  system_info.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  XrSystemId system = XR_NULL_SYSTEM_ID;
  ASSERT_EQ(xrGetSystem(instance, &system_info, &system), XR_SUCCESS);
  uint32_t count = 99;
  EXPECT_EQ(xrEnumerateViewConfigurations(instance, system, 0, &count, nullptr), XR_SUCCESS);
  EXPECT_EQ(count, 0u);
  xrDestroyInstance(instance);
}

// A 2-layer swapchain, layer 0 cleared to one colour and layer 1 to another,
// shown as a projection layer's two views: the PNG's halves are exactly those.
TEST(ReplayVulkan, ClearedSwapchainLayersComeBackAsThePng) {
  set_replay_environment();
  const fs::path frames = fresh_dir("cleared") / "frames";
  setenv("HANDLOCO_REPLAY_FRAMES_DIR", frames.c_str(), 1);
  setenv("HANDLOCO_REPLAY_VIEW_SIZE", "64x48", 1);
  VulkanXrClient client;
  ASSERT_EQ(client.create_instance(), XR_SUCCESS);
  ASSERT_TRUE(client.create_vulkan());
  ASSERT_EQ(client.create_session(), XR_SUCCESS);
  ASSERT_TRUE(client.begin());

  // The views and formats this instance offers.
  uint32_t count = 0;
  ASSERT_EQ(xrEnumerateViewConfigurationViews(client.instance, client.system,
                                              XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 0, &count, nullptr),
            XR_SUCCESS);
  ASSERT_EQ(count, 2u);
  std::vector<XrViewConfigurationView> views(2, {XR_TYPE_VIEW_CONFIGURATION_VIEW, nullptr, 0, 0, 0, 0, 0, 0});
  ASSERT_EQ(xrEnumerateViewConfigurationViews(client.instance, client.system,
                                              XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 2, &count, views.data()),
            XR_SUCCESS);
  EXPECT_EQ(views[0].recommendedImageRectWidth, 64u);
  EXPECT_EQ(views[0].recommendedImageRectHeight, 48u);
  EXPECT_EQ(views[1].maxImageRectWidth, 4096u);
  EXPECT_EQ(views[1].recommendedSwapchainSampleCount, 1u);
  ASSERT_EQ(xrEnumerateSwapchainFormats(client.session, 0, &count, nullptr), XR_SUCCESS);
  std::vector<int64_t> formats(count);
  ASSERT_EQ(xrEnumerateSwapchainFormats(client.session, count, &count, formats.data()), XR_SUCCESS);
  ASSERT_GE(formats.size(), 4u);
  EXPECT_EQ(formats[0], VK_FORMAT_R8G8B8A8_SRGB);
  EXPECT_EQ(formats[1], VK_FORMAT_R8G8B8A8_UNORM);
  EXPECT_EQ(formats[2], VK_FORMAT_B8G8R8A8_SRGB);
  EXPECT_EQ(formats[3], VK_FORMAT_B8G8R8A8_UNORM);

  // BGRA: the read-back must swap it into RGB.
  XrSwapchainCreateInfo create{};
  create.type = XR_TYPE_SWAPCHAIN_CREATE_INFO;
  create.usageFlags = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT;
  create.format = VK_FORMAT_B8G8R8A8_UNORM;
  create.sampleCount = 1;
  create.width = 64;
  create.height = 48;
  create.faceCount = 1;
  create.arraySize = 2;
  create.mipCount = 1;
  XrSwapchain swapchain = XR_NULL_HANDLE;
  XrSwapchainCreateInfo bad = create;
  bad.arraySize = 17;
  EXPECT_EQ(xrCreateSwapchain(client.session, &bad, &swapchain), XR_ERROR_VALIDATION_FAILURE);
  bad = create;
  bad.format = VK_FORMAT_R16G16B16A16_SFLOAT;
  EXPECT_EQ(xrCreateSwapchain(client.session, &bad, &swapchain), XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED);
  // Depth, storage (where the format allows it) and mutable-format swapchains
  // are made and moved to their layouts without a validation message too.
  for (const auto& [format, usage] : std::vector<std::pair<VkFormat, XrSwapchainUsageFlags>>{
           {VK_FORMAT_D32_SFLOAT, XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT},
           {VK_FORMAT_R8G8B8A8_SRGB, XR_SWAPCHAIN_USAGE_UNORDERED_ACCESS_BIT | XR_SWAPCHAIN_USAGE_SAMPLED_BIT},
           {VK_FORMAT_R8G8B8A8_UNORM, XR_SWAPCHAIN_USAGE_UNORDERED_ACCESS_BIT | XR_SWAPCHAIN_USAGE_MUTABLE_FORMAT_BIT}}) {
    XrSwapchainCreateInfo other = create;
    other.format = format;
    other.usageFlags = usage;
    XrSwapchain made = XR_NULL_HANDLE;
    ASSERT_EQ(xrCreateSwapchain(client.session, &other, &made), XR_SUCCESS) << format;
    client.swapchains.push_back(made);
  }
  ASSERT_EQ(xrCreateSwapchain(client.session, &create, &swapchain), XR_SUCCESS);
  client.swapchains.push_back(swapchain);
  ASSERT_EQ(xrEnumerateSwapchainImages(swapchain, 0, &count, nullptr), XR_SUCCESS);
  ASSERT_EQ(count, 3u);
  std::vector<XrSwapchainImageVulkanKHR> images(count, {XR_TYPE_SWAPCHAIN_IMAGE_VULKAN2_KHR, nullptr, VK_NULL_HANDLE});
  ASSERT_EQ(xrEnumerateSwapchainImages(swapchain, count, &count,
                                       reinterpret_cast<XrSwapchainImageBaseHeader*>(images.data())),
            XR_SUCCESS);

  XrFrameState frame{};
  ASSERT_TRUE(wait_and_begin_frame(client.session, &frame));

  // Call order: no wait or release before an acquire.
  XrSwapchainImageWaitInfo wait{};
  wait.type = XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO;
  wait.timeout = XR_INFINITE_DURATION;
  EXPECT_EQ(xrWaitSwapchainImage(swapchain, &wait), XR_ERROR_CALL_ORDER_INVALID);
  EXPECT_EQ(xrReleaseSwapchainImage(swapchain, nullptr), XR_ERROR_CALL_ORDER_INVALID);
  uint32_t index = 99;
  ASSERT_EQ(xrAcquireSwapchainImage(swapchain, nullptr, &index), XR_SUCCESS);
  EXPECT_EQ(index, 0u);
  EXPECT_EQ(xrReleaseSwapchainImage(swapchain, nullptr), XR_ERROR_CALL_ORDER_INVALID);  // not waited
  ASSERT_EQ(xrWaitSwapchainImage(swapchain, &wait), XR_SUCCESS);

  const VkClearColorValue left{{1.0f, 0.0f, 0.0f, 1.0f}};
  const VkClearColorValue right{{0.0f, 51.0f / 255.0f, 1.0f, 1.0f}};
  ASSERT_TRUE(client.submit([&](VkCommandBuffer commands) {
    VkImageMemoryBarrier barrier{};
    barrier.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
    barrier.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.oldLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;  // as acquired (XR_KHR_vulkan_enable)
    barrier.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = images[index].image;
    barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 2};
    vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                         0, nullptr, 0, nullptr, 1, &barrier);
    const VkImageSubresourceRange layer0{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    const VkImageSubresourceRange layer1{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 1, 1};
    vkCmdClearColorImage(commands, images[index].image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &left, 1, &layer0);
    vkCmdClearColorImage(commands, images[index].image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &right, 1, &layer1);
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    barrier.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    barrier.newLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;  // as it must be released
    vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, 0,
                         0, nullptr, 0, nullptr, 1, &barrier);
  }));
  ASSERT_EQ(xrReleaseSwapchainImage(swapchain, nullptr), XR_SUCCESS);

  std::array<XrCompositionLayerProjectionView, 2> layer_views{};
  for (uint32_t i = 0; i < 2; ++i) {
    layer_views[i].type = XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW;
    layer_views[i].pose.orientation.w = 1.0f;
    layer_views[i].fov = {-0.785398f, 0.785398f, 0.785398f, -0.785398f};
    layer_views[i].subImage.swapchain = swapchain;
    layer_views[i].subImage.imageRect = {{0, 0}, {64, 48}};
    layer_views[i].subImage.imageArrayIndex = i;
  }
  XrCompositionLayerProjection projection{};
  projection.type = XR_TYPE_COMPOSITION_LAYER_PROJECTION;
  projection.space = client.local;
  projection.viewCount = 2;
  projection.views = layer_views.data();
  const XrCompositionLayerBaseHeader* layers[] = {reinterpret_cast<XrCompositionLayerBaseHeader*>(&projection)};
  XrFrameEndInfo end{};
  end.type = XR_TYPE_FRAME_END_INFO;
  end.displayTime = frame.predictedDisplayTime;
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  end.layerCount = 1;
  end.layers = layers;

  // The error cases first (a failed xrEndFrame leaves the frame begun).
  layer_views[1].subImage.imageRect = {{10, 0}, {64, 48}};  // runs off the image
  EXPECT_EQ(xrEndFrame(client.session, &end), XR_ERROR_SWAPCHAIN_RECT_INVALID);
  layer_views[1].subImage.imageRect = {{0, 0}, {0, 48}};  // empty
  EXPECT_EQ(xrEndFrame(client.session, &end), XR_ERROR_SWAPCHAIN_RECT_INVALID);
  layer_views[1].subImage.imageRect = {{-1, 0}, {8, 8}};  // negative offset
  EXPECT_EQ(xrEndFrame(client.session, &end), XR_ERROR_SWAPCHAIN_RECT_INVALID);
  layer_views[1].subImage.imageRect = {{0, 0}, {64, 48}};
  layer_views[1].subImage.imageArrayIndex = 2;  // the swapchain has 2 layers
  EXPECT_EQ(xrEndFrame(client.session, &end), XR_ERROR_VALIDATION_FAILURE);
  layer_views[1].subImage.imageArrayIndex = 1;
  projection.viewCount = 1;
  EXPECT_EQ(xrEndFrame(client.session, &end), XR_ERROR_VALIDATION_FAILURE);
  projection.viewCount = 2;
  // A swapchain nothing was released from shows nothing.
  XrSwapchain unreleased = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateSwapchain(client.session, &create, &unreleased), XR_SUCCESS);
  client.swapchains.push_back(unreleased);
  layer_views[0].subImage.swapchain = unreleased;
  EXPECT_EQ(xrEndFrame(client.session, &end), XR_ERROR_LAYER_INVALID);
  layer_views[0].subImage.swapchain = swapchain;
  EXPECT_TRUE(fs::is_empty(frames));

  ASSERT_EQ(xrEndFrame(client.session, &end), XR_SUCCESS);
  const RgbImage png = read_png_rgb(frames / "frame_000000.png");
  ASSERT_EQ(png.width(), 128);
  ASSERT_EQ(png.height(), 48);
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 128; ++x) {
      const Rgb want = x < 64 ? Rgb{255, 0, 0} : Rgb{0, 51, 255};
      ASSERT_EQ(packed(png.at(x, y)), packed(want)) << x << "," << y;
    }
  }

  // A frame with no layers writes nothing; a sub-rect of the next frame is just that rect.
  ASSERT_TRUE(wait_and_begin_frame(client.session, &frame));
  XrFrameEndInfo empty = end;
  empty.displayTime = frame.predictedDisplayTime;
  empty.layerCount = 0;
  empty.layers = nullptr;
  ASSERT_EQ(xrEndFrame(client.session, &empty), XR_SUCCESS);
  ASSERT_TRUE(wait_and_begin_frame(client.session, &frame));
  layer_views[0].subImage.imageRect = {{4, 4}, {20, 10}};
  layer_views[1].subImage.imageRect = {{0, 0}, {30, 16}};
  end.displayTime = frame.predictedDisplayTime;
  ASSERT_EQ(xrEndFrame(client.session, &end), XR_SUCCESS);
  EXPECT_FALSE(fs::exists(frames / "frame_000001.png"));
  const RgbImage second = read_png_rgb(frames / "frame_000002.png");
  ASSERT_EQ(second.width(), 50);
  ASSERT_EQ(second.height(), 16);  // the shorter left view is padded (black) below
  EXPECT_EQ(packed(second.at(0, 0)), 0xff0000u);
  EXPECT_EQ(packed(second.at(0, 12)), 0x000000u);
  EXPECT_EQ(packed(second.at(49, 15)), 0x0033ffu);

  ASSERT_EQ(xrDestroySwapchain(unreleased), XR_SUCCESS);
  EXPECT_EQ(xrDestroySwapchain(unreleased), XR_ERROR_HANDLE_INVALID);
  client.swapchains.pop_back();
  EXPECT_TRUE(VulkanXrClient::messages().empty()) << VulkanXrClient::messages().front();
}

// xrLocateViews: the recorded head, each eye half the IPD along its X axis.
TEST(ReplayVulkan, ViewsAreTheHeadWithTheEyesAnIpdApart) {
  set_replay_environment();
  VulkanXrClient client;
  ASSERT_EQ(client.create_instance(), XR_SUCCESS);
  ASSERT_TRUE(client.create_vulkan());
  ASSERT_EQ(client.create_session(), XR_SUCCESS);
  ASSERT_TRUE(client.begin());
  XrReferenceSpaceCreateInfo view_info{};
  view_info.type = XR_TYPE_REFERENCE_SPACE_CREATE_INFO;
  view_info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_VIEW;
  view_info.poseInReferenceSpace.orientation.w = 1.0f;
  XrSpace head_space = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateReferenceSpace(client.session, &view_info, &head_space), XR_SUCCESS);

  XrFrameState frame{};
  frame.type = XR_TYPE_FRAME_STATE;
  for (int i = 0; i < 100; ++i) ASSERT_EQ(xrWaitFrame(client.session, nullptr, &frame), XR_SUCCESS);
  XrViewLocateInfo locate{};
  locate.type = XR_TYPE_VIEW_LOCATE_INFO;
  locate.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  locate.displayTime = frame.predictedDisplayTime;
  locate.space = client.local;
  XrViewState state{};
  state.type = XR_TYPE_VIEW_STATE;
  uint32_t count = 0;
  ASSERT_EQ(xrLocateViews(client.session, &locate, &state, 0, &count, nullptr), XR_SUCCESS);
  ASSERT_EQ(count, 2u);
  std::array<XrView, 2> views{};
  views[0].type = views[1].type = XR_TYPE_VIEW;
  EXPECT_EQ(xrLocateViews(client.session, &locate, &state, 1, &count, views.data()), XR_ERROR_SIZE_INSUFFICIENT);
  ASSERT_EQ(xrLocateViews(client.session, &locate, &state, 2, &count, views.data()), XR_SUCCESS);
  const XrViewStateFlags all = XR_VIEW_STATE_ORIENTATION_VALID_BIT | XR_VIEW_STATE_POSITION_VALID_BIT |
                               XR_VIEW_STATE_ORIENTATION_TRACKED_BIT | XR_VIEW_STATE_POSITION_TRACKED_BIT;
  ASSERT_EQ(state.viewStateFlags, all);

  XrSpaceLocation head{};
  head.type = XR_TYPE_SPACE_LOCATION;
  ASSERT_EQ(xrLocateSpace(head_space, client.local, locate.displayTime, &head), XR_SUCCESS);
  ASSERT_NE(head.locationFlags & XR_SPACE_LOCATION_POSITION_VALID_BIT, 0u);
  const auto& q = head.pose.orientation;
  // The head's X axis in LOCAL: the first column of its rotation.
  const double ax = 1 - 2 * (q.y * q.y + q.z * q.z), ay = 2 * (q.x * q.y + q.w * q.z), az = 2 * (q.x * q.z - q.w * q.y);
  const auto& l = views[0].pose.position;
  const auto& r = views[1].pose.position;
  EXPECT_NEAR(r.x - l.x, 0.063 * ax, 1e-5);
  EXPECT_NEAR(r.y - l.y, 0.063 * ay, 1e-5);
  EXPECT_NEAR(r.z - l.z, 0.063 * az, 1e-5);
  EXPECT_NEAR((l.x + r.x) / 2, head.pose.position.x, 1e-5);
  EXPECT_NEAR((l.y + r.y) / 2, head.pose.position.y, 1e-5);
  EXPECT_NEAR((l.z + r.z) / 2, head.pose.position.z, 1e-5);
  for (const XrView& view : views) {
    EXPECT_NEAR(std::abs(view.pose.orientation.x * q.x + view.pose.orientation.y * q.y +
                         view.pose.orientation.z * q.z + view.pose.orientation.w * q.w),
                1.0, 1e-5);  // the head's orientation
    EXPECT_FLOAT_EQ(view.fov.angleLeft, -0.785398f);
    EXPECT_FLOAT_EQ(view.fov.angleRight, 0.785398f);
    EXPECT_FLOAT_EQ(view.fov.angleUp, 0.785398f);
    EXPECT_FLOAT_EQ(view.fov.angleDown, -0.785398f);
  }
  // In the VIEW space itself the eyes sit at -/+ IPD/2 on X.
  locate.space = head_space;
  ASSERT_EQ(xrLocateViews(client.session, &locate, &state, 2, &count, views.data()), XR_SUCCESS);
  EXPECT_NEAR(views[0].pose.position.x, -0.0315, 1e-6);
  EXPECT_NEAR(views[1].pose.position.x, 0.0315, 1e-6);
  EXPECT_NEAR(views[1].pose.position.y, 0.0, 1e-6);
  EXPECT_NEAR(views[1].pose.position.z, 0.0, 1e-6);
  // Mono is not offered.
  locate.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_MONO;
  EXPECT_EQ(xrLocateViews(client.session, &locate, &state, 2, &count, views.data()),
            XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED);
  // Past the capture's end the head is unknown: no flags, identity views.
  locate.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  locate.space = client.local;
  locate.displayTime = frame.predictedDisplayTime + 3600'000'000'000LL;
  ASSERT_EQ(xrLocateViews(client.session, &locate, &state, 2, &count, views.data()), XR_SUCCESS);
  EXPECT_EQ(state.viewStateFlags, 0u);
  EXPECT_EQ(views[0].pose.orientation.w, 1.0f);
  EXPECT_EQ(views[0].pose.position.x, 0.0f);
  xrDestroySpace(head_space);
  EXPECT_TRUE(VulkanXrClient::messages().empty());
}

// A controller-free action system: everything is created and checked, nothing is active.
TEST(ReplayVulkan, ActionsExistButAreNeverActive) {
  set_replay_environment();
  VulkanXrClient client;
  ASSERT_EQ(client.create_instance(/*headless=*/true), XR_SUCCESS);
  ASSERT_EQ(client.create_session(/*with_binding=*/false), XR_SUCCESS);
  XrPath path = XR_NULL_PATH;
  for (const char* bad : {"", "user/hand", "/user//hand", "/user/hand/", "/User/hand", "/user/hand left"}) {
    EXPECT_EQ(xrStringToPath(client.instance, bad, &path), XR_ERROR_PATH_FORMAT_INVALID) << bad;
  }
  XrPath left = XR_NULL_PATH, again = XR_NULL_PATH;
  ASSERT_EQ(xrStringToPath(client.instance, "/user/hand/left", &left), XR_SUCCESS);
  ASSERT_EQ(xrStringToPath(client.instance, "/user/hand/left", &again), XR_SUCCESS);
  EXPECT_EQ(left, again);
  char text[64];
  uint32_t count = 0;
  ASSERT_EQ(xrPathToString(client.instance, left, sizeof(text), &count, text), XR_SUCCESS);
  EXPECT_STREQ(text, "/user/hand/left");
  EXPECT_EQ(count, 16u);

  XrActionSetCreateInfo set_info{};
  set_info.type = XR_TYPE_ACTION_SET_CREATE_INFO;
  std::strcpy(set_info.actionSetName, "gameplay");
  std::strcpy(set_info.localizedActionSetName, "Gameplay");
  XrActionSet set = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateActionSet(client.instance, &set_info, &set), XR_SUCCESS);
  XrActionCreateInfo action_info{};
  action_info.type = XR_TYPE_ACTION_CREATE_INFO;
  action_info.actionType = XR_ACTION_TYPE_POSE_INPUT;
  std::strcpy(action_info.actionName, "hand_pose");
  std::strcpy(action_info.localizedActionName, "Hand pose");
  action_info.countSubactionPaths = 1;
  action_info.subactionPaths = &left;
  XrAction pose = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateAction(set, &action_info, &pose), XR_SUCCESS);
  XrPath profile = XR_NULL_PATH, grip = XR_NULL_PATH;
  ASSERT_EQ(xrStringToPath(client.instance, "/interaction_profiles/khr/simple_controller", &profile), XR_SUCCESS);
  ASSERT_EQ(xrStringToPath(client.instance, "/user/hand/left/input/grip/pose", &grip), XR_SUCCESS);
  const XrActionSuggestedBinding binding{pose, grip};
  XrInteractionProfileSuggestedBinding suggested{};
  suggested.type = XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING;
  suggested.interactionProfile = profile;
  suggested.countSuggestedBindings = 1;
  suggested.suggestedBindings = &binding;
  EXPECT_EQ(xrSuggestInteractionProfileBindings(client.instance, &suggested), XR_SUCCESS);

  XrActionStateGetInfo get{};
  get.type = XR_TYPE_ACTION_STATE_GET_INFO;
  get.action = pose;
  XrActionStatePose pose_state{};
  pose_state.type = XR_TYPE_ACTION_STATE_POSE;
  EXPECT_EQ(xrGetActionStatePose(client.session, &get, &pose_state), XR_ERROR_ACTIONSET_NOT_ATTACHED);
  XrSessionActionSetsAttachInfo attach{};
  attach.type = XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO;
  attach.countActionSets = 1;
  attach.actionSets = &set;
  ASSERT_EQ(xrAttachSessionActionSets(client.session, &attach), XR_SUCCESS);
  EXPECT_EQ(xrAttachSessionActionSets(client.session, &attach), XR_ERROR_ACTIONSETS_ALREADY_ATTACHED);
  pose_state.isActive = XR_TRUE;
  ASSERT_EQ(xrGetActionStatePose(client.session, &get, &pose_state), XR_SUCCESS);
  EXPECT_EQ(pose_state.isActive, XR_FALSE);
  XrActionStateBoolean boolean{};
  boolean.type = XR_TYPE_ACTION_STATE_BOOLEAN;
  EXPECT_EQ(xrGetActionStateBoolean(client.session, &get, &boolean), XR_ERROR_ACTION_TYPE_MISMATCH);

  const XrActiveActionSet active{set, XR_NULL_PATH};
  XrActionsSyncInfo sync{};
  sync.type = XR_TYPE_ACTIONS_SYNC_INFO;
  sync.countActiveActionSets = 1;
  sync.activeActionSets = &active;
  EXPECT_EQ(xrSyncActions(client.session, &sync), XR_SESSION_NOT_FOCUSED);  // not begun yet
  ASSERT_TRUE(client.begin());
  XrSessionState state = XR_SESSION_STATE_UNKNOWN;
  while (client.poll(&state)) {
  }
  EXPECT_EQ(state, XR_SESSION_STATE_FOCUSED);
  EXPECT_EQ(xrSyncActions(client.session, &sync), XR_SUCCESS);

  XrActionSpaceCreateInfo space_info{};
  space_info.type = XR_TYPE_ACTION_SPACE_CREATE_INFO;
  space_info.action = pose;
  space_info.subactionPath = left;
  space_info.poseInActionSpace.orientation.w = 1.0f;
  XrSpace hand = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateActionSpace(client.session, &space_info, &hand), XR_SUCCESS);
  XrFrameState frame{};
  frame.type = XR_TYPE_FRAME_STATE;
  ASSERT_EQ(xrWaitFrame(client.session, nullptr, &frame), XR_SUCCESS);
  XrSpaceLocation location{};
  location.type = XR_TYPE_SPACE_LOCATION;
  location.locationFlags = 0xff;
  ASSERT_EQ(xrLocateSpace(hand, client.local, frame.predictedDisplayTime, &location), XR_SUCCESS);
  EXPECT_EQ(location.locationFlags, 0u);
  XrBoundSourcesForActionEnumerateInfo bound{};
  bound.type = XR_TYPE_BOUND_SOURCES_FOR_ACTION_ENUMERATE_INFO;
  bound.action = pose;
  count = 7;
  EXPECT_EQ(xrEnumerateBoundSourcesForAction(client.session, &bound, 0, &count, nullptr), XR_SUCCESS);
  EXPECT_EQ(count, 0u);
  XrInteractionProfileState profile_state{};
  profile_state.type = XR_TYPE_INTERACTION_PROFILE_STATE;
  EXPECT_EQ(xrGetCurrentInteractionProfile(client.session, left, &profile_state), XR_SUCCESS);
  EXPECT_EQ(profile_state.interactionProfile, XR_NULL_PATH);
  // Destroying the set takes its actions and their spaces with it.
  ASSERT_EQ(xrDestroyActionSet(set), XR_SUCCESS);
  EXPECT_EQ(xrDestroySpace(hand), XR_ERROR_HANDLE_INVALID);
  EXPECT_EQ(xrGetActionStatePose(client.session, &get, &pose_state), XR_ERROR_HANDLE_INVALID);
}

// HANDLOCO_REPLAY_STOP_AT: the headset comes off once at that time (STOPPING),
// READY again after xrEndSession, the frames go on where they were, and the
// capture's end exits as usual.
TEST(ReplayVulkan, StopAtStopsOnceAndTheSessionComesBack) {
  set_replay_environment();
  setenv("HANDLOCO_REPLAY_STOP_AT", "2.5", 1);
  VulkanXrClient client;
  ASSERT_EQ(client.create_instance(/*headless=*/true), XR_SUCCESS);
  ASSERT_EQ(client.create_session(/*with_binding=*/false), XR_SUCCESS);
  std::vector<XrSessionState> states;
  std::vector<XrTime> times;           // every frame's display time
  std::vector<std::size_t> restarts;   // index into times of each xrBeginSession
  XrTime first_stop = 0;
  bool running = false;
  for (int guard = 0; guard < 10000; ++guard) {
    XrEventDataBuffer event{};
    event.type = XR_TYPE_EVENT_DATA_BUFFER;
    bool exiting = false;
    while (xrPollEvent(client.instance, &event) == XR_SUCCESS) {
      if (event.type != XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED) continue;
      const auto& changed = *reinterpret_cast<const XrEventDataSessionStateChanged*>(&event);
      states.push_back(changed.state);
      if (changed.state == XR_SESSION_STATE_READY) {
        XrSessionBeginInfo begin{};
        begin.type = XR_TYPE_SESSION_BEGIN_INFO;
        begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
        ASSERT_EQ(xrBeginSession(client.session, &begin), XR_SUCCESS);
        restarts.push_back(times.size());
        running = true;
      } else if (changed.state == XR_SESSION_STATE_STOPPING) {
        if (first_stop == 0) first_stop = changed.time;
        ASSERT_EQ(xrEndSession(client.session), XR_SUCCESS);
        running = false;
      } else if (changed.state == XR_SESSION_STATE_EXITING) {
        exiting = true;
      }
      event = {};
      event.type = XR_TYPE_EVENT_DATA_BUFFER;
    }
    if (exiting) break;
    if (!running) continue;
    XrFrameState frame{};
    ASSERT_TRUE(wait_and_begin_frame(client.session, &frame));
    XrFrameEndInfo end{};
    end.type = XR_TYPE_FRAME_END_INFO;
    end.displayTime = frame.predictedDisplayTime;
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
    ASSERT_EQ(xrEndFrame(client.session, &end), XR_SUCCESS);
    times.push_back(frame.predictedDisplayTime);
  }
  using S = XrSessionState;
  const std::vector<S> expected = {
      XR_SESSION_STATE_IDLE,     XR_SESSION_STATE_READY,   XR_SESSION_STATE_SYNCHRONIZED,
      XR_SESSION_STATE_VISIBLE,  XR_SESSION_STATE_FOCUSED, XR_SESSION_STATE_VISIBLE,
      XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_STOPPING, XR_SESSION_STATE_IDLE,
      XR_SESSION_STATE_READY,    XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_VISIBLE,
      XR_SESSION_STATE_FOCUSED,  XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_SYNCHRONIZED,
      XR_SESSION_STATE_STOPPING, XR_SESSION_STATE_IDLE,    XR_SESSION_STATE_EXITING};
  EXPECT_EQ(states, expected);
  ASSERT_EQ(restarts.size(), 2u);
  // The demo: 1350 rows per hand at 45 Hz from t = 1 s (XrTime): 1350 frames in all, none twice.
  EXPECT_EQ(times.size(), 1350u);
  for (std::size_t i = 1; i < times.size(); ++i) ASSERT_GT(times[i], times[i - 1]) << i;
  // The stop came with the first frame at or past 2.5 s after the first row,
  // and the session went on with the very next frame.
  const XrTime stop_time = 1'000'000'000 + 2'500'000'000LL;
  const std::size_t resumed = restarts[1];
  ASSERT_GT(resumed, 0u);
  EXPECT_GE(times[resumed - 1], stop_time);
  EXPECT_LT(times[resumed - 2], stop_time);
  EXPECT_EQ(times[resumed] - times[resumed - 1], std::llround(1e9 / 45.0));
  EXPECT_GT(first_stop, 0);
}

// --- hello_xr -g Vulkan2 against the runtime, with the core validation layer ---

// Runs `argv` with `env` added, stdin a pipe kept open until it exits (hello_xr
// quits when its stdin ends), stdout + stderr into `log`; its exit code (-1:
// a signal or the timeout).
int run_with_open_stdin(const std::vector<std::string>& argv, const std::vector<std::pair<std::string, std::string>>& env,
                        const fs::path& log, int timeout_s) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    for (const auto& [name, value] : env) setenv(name.c_str(), value.c_str(), 1);
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || dup2(pipe_fds[0], 0) < 0 || dup2(out, 1) < 0 || dup2(out, 2) < 0) _exit(127);
    close(pipe_fds[1]);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  close(pipe_fds[0]);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      close(pipe_fds[1]);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  close(pipe_fds[1]);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ReplayVulkan, HelloXrRunsToTheCapturesEnd) {
  const std::string hello_xr = HANDLOCO_HELLO_XR;
  ASSERT_FALSE(hello_xr.empty()) << "hello_xr not found: install the Debian package libopenxr-utils";
  set_replay_environment();
  const fs::path dir = fresh_dir("hello_xr");
  const fs::path frames = dir / "frames";
  const auto start = std::chrono::steady_clock::now();
  const int code = run_with_open_stdin(
      {hello_xr, "-g", "Vulkan2"},
      {{"XR_API_LAYER_PATH", HANDLOCO_XR_LAYER_PATH},
       {"XR_ENABLE_API_LAYERS", "XR_APILAYER_LUNARG_core_validation"},
       {"HANDLOCO_REPLAY_VIEW_SIZE", "128x96"},
       {"HANDLOCO_REPLAY_FRAMES_DIR", frames.string()},
       {"HANDLOCO_REPLAY_FRAMES_EVERY", "90"}},
      dir / "hello_xr.log", 100);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string log = slurp(dir / "hello_xr.log");
  std::cout << "hello_xr ran " << seconds << " s\n";
  ASSERT_EQ(code, 0) << log;
  EXPECT_EQ(count_of(log, "VALID_ERROR"), 0u) << log;
  EXPECT_NE(log.find("XR_SESSION_STATE_EXITING"), std::string::npos) << log;
  // hello_xr turns Vulkan's validation layer on where it is installed and logs
  // its findings as "[Error  ] ERROR: (...) [Validation] ...": none of those either
  // (the runtime's copies run on hello_xr's queue, so its layer sees them).
  EXPECT_EQ(count_of(log, "[Validation]"), 0u) << log;
  EXPECT_EQ(count_of(log, "[Error"), 0u) << log;

  // Frames 0, 90, ..., 1260 (the demo's 1350 frames: 0 to 1349), one 256 x 96 PNG each.
  std::set<std::string> want;
  for (int k = 0; k < 1350; k += 90) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%06d.png", k);
    want.insert(name);
  }
  std::set<std::string> got;
  for (const auto& entry : fs::directory_iterator(frames)) got.insert(entry.path().filename().string());
  EXPECT_EQ(got, want);
  for (const std::string& name : want) {
    const RgbImage png = read_png_rgb(frames / name);
    ASSERT_EQ(png.width(), 256) << name;
    ASSERT_EQ(png.height(), 96) << name;
    std::set<unsigned> colours;
    for (int y = 0; y < png.height(); ++y) {
      for (int x = 0; x < png.width(); ++x) colours.insert(packed(png.at(x, y)));
    }
    EXPECT_GT(colours.size(), 2u) << name << ": the cubes should show over the background";
  }
}

}  // namespace
