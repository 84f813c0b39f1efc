#pragma once
// The headless Vulkan point-cloud renderer (docs/rendering.md). Renders a cloud into
// offscreen colour + depth targets, one layer per eye (VK_KHR_multiview for the graphics
// passes), and reads the result back as RgbImages. Two ways to draw points:
//   Compute - a compute-shader rasterizer (Schuetz, Kerbl, Wimmer 2021: 64-bit atomicMin
//             of depth << 32 | colour); needs shaderBufferInt64Atomics;
//   Points  - a conventional POINT_LIST pipeline: the baseline, and the fallback.
// No Vulkan type shows through this header (Vulkan is a private dependency).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "handloco/io/png.hpp"
#include "handloco/render/point_cloud.hpp"
#include "handloco/vulkan/camera.hpp"
#include "handloco/vulkan/hand_overlay.hpp"

namespace handloco::vulkan {

// Vulkan could not be used at all: no loader, no device, a requested layer missing.
class VulkanUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// A Vulkan call failed after setup.
class VulkanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DeviceHooks;  // external_device.hpp

enum class RasterPath : std::uint8_t { Compute, Points };
std::string_view path_name(RasterPath path);  // "compute", "points"

struct RendererOptions {
  // Enables VK_LAYER_KHRONOS_validation and a VK_EXT_debug_utils messenger that passes
  // every warning and error to on_message (throws VulkanUnavailable if the layer is absent).
  bool validation = false;
  std::function<void(std::string_view)> on_message;
  // Among several devices: discrete GPU first, then integrated, virtual, CPU (lavapipe).
  bool prefer_discrete = true;
  // false: behave as on a device without 64-bit atomics (the POINT_LIST fallback), for tests.
  bool allow_compute_path = true;
  // Who creates the Vulkan instance and device (external_device.hpp): unset, the renderer
  // does; an XR app hands them to its runtime (XR_KHR_vulkan_enable2).
  std::shared_ptr<const DeviceHooks> device_hooks;
};

struct FrameDesc {
  int width = 640;
  int height = 480;
  ViewPose view;  // world-from-eye; in stereo the head, with the eyes at -+ipd/2 along its X
  Lens lens;
  bool stereo = false;
  float ipd_m = 0.063f;
  RasterPath path = RasterPath::Compute;  // falls back to Points without 64-bit atomics
  float point_radius_m = 0.01f;           // world-space radius of a point
  float min_point_px = 1.0f;              // diameter clamp
  float max_point_px = 16.0f;
  bool edl = false;
  float edl_strength = 0.1f;  // Potree's response scale (300 x strength); 0.1 outlines depth edges, shades slopes lightly
  float edl_radius_px = 1.4f;
  float vignette = 0.0f;  // 0..1: how much the corners darken
  float fade = 0.0f;      // 0..1: how dark the whole frame is (a teleport's blink; 1: black)
  Rgb background{0, 0, 0};
  std::optional<HandOverlay> hand;
  std::optional<HandOverlay> other_hand;  // XR shows both hands: the one not steering, in its own colour
  // Dots drawn like a hand's joints, no bones: a prompt's dot-matrix text (text_dots.hpp).
  std::optional<HandOverlay> text;
  // The orbit target (target_marker.hpp), drawn like a hand: a dot and its cross.
  std::optional<HandOverlay> marker;
  // The armed teleport's landing spot (landing_marker.hpp): a ring on the floor.
  std::optional<HandOverlay> landing;
  // The robot (robot_marker.hpp): its footprint and heading, its tool's axes; empty: none.
  std::vector<HandOverlay> robot;
  float joint_px = 7.0f;  // diameter of a hand joint's dot
  // XR: each eye's pose and field of view as the runtime locates them (one entry: mono; two:
  // stereo, left then right). When set, they replace view, stereo, ipd_m and the lens's field
  // of view (its near and far planes still apply).
  std::vector<EyeView> eyes;
  // Culls with this view instead of the rendered one ("frozen" culling, for debugging and tests).
  std::optional<ViewPose> cull_view;
};

struct FrameStats {
  RasterPath path = RasterPath::Compute;  // the path that actually drew
  std::uint32_t batches_total = 0;
  std::uint32_t batches_drawn = 0;
  std::uint64_t points_submitted = 0;  // points in the drawn batches
  // GPU times (timestamps), -1 if unavailable; the same spans on both paths. The point pass:
  // from the first command until the points are drawn into what the post pass reads
  // (compute: fill + raster into the words; POINT_LIST: the render pass with its clears).
  double points_gpu_ms = -1.0;
  // From the first command to the end of the post pass (background, EDL): the scene image.
  double scene_gpu_ms = -1.0;
  double frame_ms = 0.0;               // CPU wall time: record, submit, wait
};

// A cloud made ready to draw off the frame thread (Renderer::prepare_cloud): batched and
// copied into a buffer of its own; Renderer::swap_cloud shows it between two frames. It
// holds a buffer of its renderer's device: it must not outlive that renderer.
class PreparedCloud {
 public:
  PreparedCloud();
  PreparedCloud(PreparedCloud&&) noexcept;
  PreparedCloud& operator=(PreparedCloud&&) noexcept;
  ~PreparedCloud();  // frees its buffer unless it was swapped in
  std::size_t point_count() const;

 private:
  friend class Renderer;
  struct Data;
  std::unique_ptr<Data> data_;
};

class Renderer {
 public:
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  std::string device_name() const;
  bool compute_path_supported() const;  // shaderBufferInt64Atomics

  // Batches (make_batches) and uploads the cloud; replaces the previous one.
  void set_cloud(const render::PointCloud& cloud);
  // The live map (--watch): prepare_cloud may run on another thread while draw()
  // runs (it creates a buffer and fills it by memcpy, with no queue submission);
  // swap_cloud, on the frame thread between frames, shows it and frees the
  // previous cloud (draw() has waited for the last frame). The buffer is in mapped
  // memory, device-local where the device has such memory (create_mapped_buffer).
  PreparedCloud prepare_cloud(const render::PointCloud& cloud) const;
  void swap_cloud(PreparedCloud cloud);
  std::size_t point_count() const;

  // Renders one frame and waits for it. Throws std::invalid_argument on a bad desc
  // (size outside 1..8192, non-finite pose, zero quaternion, bad lens).
  FrameStats draw(const FrameDesc& desc);
  // The last frame: one image, or two in stereo (left, right).
  std::vector<RgbImage> read_back();

 private:
  friend struct ExternalAccess;  // external_device.hpp: the Vulkan handles, drawing into an outside image
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace handloco::vulkan
