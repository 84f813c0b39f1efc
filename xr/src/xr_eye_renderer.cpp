#include "xr_eye_renderer.hpp"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "handloco/render/cloud_loader.hpp"
#include "handloco/render/point_cloud.hpp"
#include "handloco/render/voxel_downsample.hpp"
#include "handloco/vulkan/external_device.hpp"
#include "handloco/vulkan/hand_overlay.hpp"
#include "handloco/vulkan/landing_marker.hpp"
#include "handloco/vulkan/robot_marker.hpp"
#include "handloco/vulkan/target_marker.hpp"
#include "handloco/vulkan/replay_frames.hpp"  // isometry
#include "handloco/vulkan/text_dots.hpp"
#include "xr_check.hpp"
#include "xr_vulkan_device.hpp"

namespace handloco::xr {
namespace {

using vulkan::HandOverlay;

// The hand not steering: the fixed mode's grey, darker, so the steering one stands out.
constexpr Rgb kOtherHandColor{95, 95, 105};

// The prompt's dots in the world: head-locked (placed from the eyes, so it stays in view
// wherever the operator looks), then carried by V like everything tracked.
HandOverlay prompt_overlay(const LabelCue& cue, const LocatedEyes& eyes, const Eigen::Isometry3f& world_from_tracking,
                           int image_height) {
  const auto position = [](const XrPosef& p) { return Eigen::Vector3f(p.position.x, p.position.y, p.position.z); };
  const XrQuaternionf& o = eyes.views[0].pose.orientation;
  const Eigen::Quaternionf eye_orientation = Eigen::Quaternionf(o.w, o.x, o.y, o.z).normalized();
  const Eigen::Vector3f between = (position(eyes.views[0].pose) + position(eyes.views[1].pose)) / 2.0f;
  const Eigen::Vector3f centre = between + eye_orientation * Eigen::Vector3f(0.0f, kPromptRaiseM, -kPromptDistanceM);
  HandOverlay overlay;
  overlay.color = cue.prompt->label == "excluded" ? kRelaxPromptColor : kPromptColor;
  for (const Eigen::Vector3f& dot : vulkan::text_dots(prompt_text(cue), centre, eye_orientation * Eigen::Vector3f::UnitX(),
                                                       eye_orientation * Eigen::Vector3f::UnitY(), kPromptPitchM)) {
    overlay.joints.push_back(world_from_tracking * dot);
  }
  // Dots 80 % of their pitch as seen from the eye: letters, not bars.
  const XrFovf& fov = eyes.views[0].fov;
  const float focal = vulkan::focal_length_px(vulkan::Fov{fov.angleLeft, fov.angleRight, fov.angleUp, fov.angleDown}, image_height);
  overlay.dot_px = std::max(1.0f, 0.8f * focal * kPromptPitchM / kPromptDistanceM);
  return overlay;
}

}  // namespace

std::string prompt_text(const LabelCue& cue) {
  return cue.prompt->text + " " + std::to_string(static_cast<int>(std::ceil(cue.remaining_s - 1e-9)));
}

EyeImageSize recommended_eye_size(const Instance& instance) {
  std::uint32_t count = 0;
  HANDLOCO_XR_CHECK(xrEnumerateViewConfigurations(instance.handle(), instance.system(), 0, &count, nullptr));
  std::vector<XrViewConfigurationType> types(count);
  HANDLOCO_XR_CHECK(xrEnumerateViewConfigurations(instance.handle(), instance.system(), count, &count, types.data()));
  if (std::find(types.begin(), types.end(), XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) == types.end()) {
    throw std::runtime_error("the OpenXR system has no stereo view configuration (PRIMARY_STEREO): handloco xr "
                             "draws for a headset's two eyes; use --headless for no display");
  }
  HANDLOCO_XR_CHECK(xrEnumerateViewConfigurationViews(instance.handle(), instance.system(),
                                                      XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 0, &count, nullptr));
  std::vector<XrViewConfigurationView> views(count, xr_struct<XrViewConfigurationView>(XR_TYPE_VIEW_CONFIGURATION_VIEW));
  HANDLOCO_XR_CHECK(xrEnumerateViewConfigurationViews(instance.handle(), instance.system(),
                                                      XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, count, &count,
                                                      views.data()));
  if (count != 2) throw std::runtime_error("the stereo view configuration has " + std::to_string(count) + " views, not 2");
  EyeImageSize size;
  for (const XrViewConfigurationView& view : views) {
    size.width = std::max(size.width, view.recommendedImageRectWidth);
    size.height = std::max(size.height, view.recommendedImageRectHeight);
  }
  if (size.width == 0 || size.height == 0 || size.width > 8192 || size.height > 8192) {
    throw std::runtime_error("the runtime recommends an eye image of " + std::to_string(size.width) + "x" +
                             std::to_string(size.height) + ": not 1..8192 pixels each way");
  }
  return size;
}

EyeRenderer::EyeRenderer(const Instance& instance, const XrAppOptions& options,
                         std::shared_ptr<const render::PointCloud> cloud)
    : options_(options) {
  vulkan::RendererOptions renderer_options;
  renderer_options.device_hooks = runtime_device_hooks(instance);
  renderer_options.validation = options.vk_validation;
  renderer_options.on_message = [messages = messages_](std::string_view message) {
    // The runtime's own Vulkan work on this device is checked here too.
    std::cerr << "handloco xr: Vulkan validation: " << message << '\n';
    ++*messages;
  };
  renderer_ = std::make_unique<vulkan::Renderer>(renderer_options);
  // A watched directory starts as an empty world: its maps come from the watch (live_map.hpp).
  const bool watched_dir = options.watch && std::filesystem::is_directory(options.cloud);
  if (cloud) {
    renderer_->set_cloud(*render::voxel_downsampled(std::move(cloud), options.voxel_m));
  } else if (!options.cloud.empty() && !watched_dir) {
    renderer_->set_cloud(render::load_point_cloud(options.cloud, {options.voxel_m, options.pipeline.map_axes}));
  }
}

XrGraphicsBindingVulkan2KHR EyeRenderer::binding() const { return graphics_binding(vulkan::device_handles(*renderer_)); }

void EyeRenderer::render(EyeSwapchain& swapchain, XrSpace tracking, const LocatedEyes& eyes, const StepResult& step,
                         const HandFrame& left, const HandFrame& right, const LabelCue* prompt,
                         ProjectionLayer& out) {
  vulkan::FrameDesc desc;
  desc.width = static_cast<int>(swapchain.width());
  desc.height = static_cast<int>(swapchain.height());
  desc.eyes = eyes_in_world(eyes, step.view);
  desc.point_radius_m = options_.point_radius_m;
  desc.edl = options_.edl;
  desc.vignette = static_cast<float>(std::clamp(step.vignette, 0.0, 1.0));
  desc.background = Rgb{24, 26, 32};
  // Both hands where the operator holds them: V * joint, like the eyes.
  const Eigen::Isometry3f world_from_tracking = vulkan::isometry(step.view);
  const HandFrame& steering = step.hand == Hand::Left ? left : right;
  const HandFrame& other = step.hand == Hand::Left ? right : left;
  desc.hand = vulkan::make_hand_overlay(steering, step.mode, world_from_tracking);
  desc.other_hand = vulkan::make_hand_overlay(other, Mode::Fixed, world_from_tracking);
  desc.other_hand->color = kOtherHandColor;
  if (prompt != nullptr) desc.text = prompt_overlay(*prompt, eyes, world_from_tracking, desc.height);
  if (step.orbit_target) desc.marker = vulkan::make_target_marker(step.orbit_target->cast<float>());
  if (step.teleport_marker) desc.landing = vulkan::make_landing_marker(step.teleport_marker->cast<float>());
  if (step.robot) desc.robot = vulkan::make_robot_marker(*step.robot, options_.pipeline.robot);
  desc.fade = static_cast<float>(std::clamp(step.fade, 0.0, 1.0));

  const VkImage image = swapchain.acquire();
  try {
    vulkan::draw_to_image(*renderer_, desc, vulkan::ImageTarget{image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
  } catch (...) {
    swapchain.release();  // an acquired image must go back, or the next acquire fails
    throw;
  }
  swapchain.release();

  for (std::size_t i = 0; i < out.views.size(); ++i) {
    XrCompositionLayerProjectionView& view = out.views[i];
    view = xr_struct<XrCompositionLayerProjectionView>(XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW);
    // What was rendered: the located pose and fov, in the tracking space the layer names.
    view.pose = eyes.views[i].pose;
    view.fov = eyes.views[i].fov;
    view.subImage.swapchain = swapchain.handle();
    view.subImage.imageRect = {{0, 0}, {desc.width, desc.height}};
    view.subImage.imageArrayIndex = static_cast<std::uint32_t>(i);
  }
  out.layer = xr_struct<XrCompositionLayerProjection>(XR_TYPE_COMPOSITION_LAYER_PROJECTION);
  out.layer.space = tracking;
  out.layer.viewCount = static_cast<std::uint32_t>(out.views.size());
  out.layer.views = out.views.data();
}

}  // namespace handloco::xr
