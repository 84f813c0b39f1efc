#pragma once
// The point cloud and both hands drawn for each eye into the runtime's swapchain: the
// renderer (render/vulkan) on the Vulkan device the runtime made (xr_vulkan_device.hpp),
// both eyes in one multiview pass, copied into the swapchain's two layers, submitted as
// one projection layer.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "handloco/learn/label_schedule.hpp"
#include "handloco/pipe/pipeline.hpp"
#include "handloco/vulkan/renderer.hpp"
#include "handloco/xr/xr_app.hpp"
#include "openxr_vulkan.hpp"
#include "xr_eye_views.hpp"
#include "xr_instance.hpp"
#include "xr_swapchain.hpp"

namespace handloco::xr {

// The swapchain size for the system's stereo views: the runtime's recommended image rect
// (the larger of the two eyes'). Throws std::runtime_error for a system without
// PRIMARY_STEREO.
struct EyeImageSize {
  std::uint32_t width = 0, height = 0;
};
EyeImageSize recommended_eye_size(const Instance& instance);

// A projection layer and its two views, filled by EyeRenderer::render (the layer points
// at the views: keep the struct where it is until xrEndFrame).
struct ProjectionLayer {
  XrCompositionLayerProjection layer{};
  std::array<XrCompositionLayerProjectionView, 2> views{};
};

// A guided recording's prompt as it is drawn: "MAKE A FIST 3" (whole seconds left),
// yellow for a gesture to make, blue for "RELAX"; 1.5 m ahead of the eyes, 0.15 m above
// their axis, 1 cm between dots (a 13-letter line spans about 29 degrees; on a Quest 2
// the dots are about 4 px apart).
inline constexpr float kPromptDistanceM = 1.5f;
inline constexpr float kPromptRaiseM = 0.15f;
inline constexpr float kPromptPitchM = 0.01f;
inline constexpr Rgb kPromptColor{255, 235, 60};
inline constexpr Rgb kRelaxPromptColor{120, 170, 255};
std::string prompt_text(const LabelCue& cue);

class EyeRenderer {
 public:
  // Creates the renderer through the runtime and draws `cloud`, voxel-downsampled in memory
  // as the loader would, or, when null, loads options.cloud (if any). Throws InputError
  // for a bad cloud file, vulkan::VulkanUnavailable, XrError.
  EyeRenderer(const Instance& instance, const XrAppOptions& options,
              std::shared_ptr<const render::PointCloud> cloud = nullptr);

  XrGraphicsBindingVulkan2KHR binding() const;
  std::string device_name() const { return renderer_->device_name(); }
  std::size_t points() const { return renderer_->point_count(); }
  // For the live map (handloco/vulkan/live_map.hpp), which prepares and swaps its clouds.
  vulkan::Renderer& renderer() { return *renderer_; }
  std::int64_t validation_messages() const { return messages_->load(); }

  // Draws this frame's eyes (the locomotion hand in its mode's colour, the other hand
  // dimmed, the comfort vignette) into the next swapchain image and fills `out`.
  // `prompt`: a guided recording's cue, drawn head-locked above the view axis.
  void render(EyeSwapchain& swapchain, XrSpace tracking, const LocatedEyes& eyes, const StepResult& step,
              const HandFrame& left, const HandFrame& right, const LabelCue* prompt, ProjectionLayer& out);

 private:
  const XrAppOptions& options_;
  std::shared_ptr<std::atomic<std::int64_t>> messages_ = std::make_shared<std::atomic<std::int64_t>>(0);
  std::unique_ptr<vulkan::Renderer> renderer_;
};

}  // namespace handloco::xr
