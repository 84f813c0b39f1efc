// The frame: cull, upload uniforms, record the passes, submit, read back (renderer.hpp).
//
//   compute path:  fill words with ~0 -> raster.comp -> post_words.comp (reads the words) ─┐
//   points path:   render pass (POINT_LIST, depth test) -> post.comp (reads the images) ───┴─>
//   output (background, EDL) -> overlay pass (hand, vignette) -> copy to host
// Timestamps bracket the same spans on both paths: from the first command to the points
// being drawn into what the post pass reads (FrameStats::points_gpu_ms), and on to the end
// of the post pass (scene_gpu_ms).
//
// Every image stays in VK_IMAGE_LAYOUT_GENERAL; global memory barriers order the passes.

#include "handloco/vulkan/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "frame_uniforms.hpp"
#include "handloco/vulkan/batches.hpp"
#include "handloco/vulkan/external_device.hpp"
#include "vk_context.hpp"
#include "vk_pipelines.hpp"
#include "vk_resources.hpp"

namespace handloco::vulkan {

using namespace detail;

std::string_view path_name(RasterPath path) { return path == RasterPath::Compute ? "compute" : "points"; }

namespace {

// Both hands (26 joints, 24 bones each) and a prompt's text dots, with room to spare.
constexpr std::uint32_t kHandVertexCapacity = 4096;

void barrier(VkCommandBuffer cmd, VkPipelineStageFlags src_stage, VkAccessFlags src, VkPipelineStageFlags dst_stage,
             VkAccessFlags dst) {
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = src;
  b.dstAccessMask = dst;
  vkCmdPipelineBarrier(cmd, src_stage, dst_stage, 0, 1, &b, 0, nullptr, 0, nullptr);
}

void check_desc(const FrameDesc& d) {
  const auto fail = [](const char* what) { throw std::invalid_argument(std::string("render: ") + what); };
  if (d.width < 1 || d.height < 1 || d.width > 8192 || d.height > 8192) fail("image size must be 1..8192 pixels each way");
  if (!d.view.position.allFinite() || !d.view.orientation.coeffs().allFinite()) fail("the view pose is not finite");
  if (d.view.orientation.norm() < 1e-6f) fail("the view quaternion is zero");
  if (!(d.lens.vertical_fov_rad > 0.0f && d.lens.vertical_fov_rad < 3.1f)) fail("the vertical field of view must be in (0, 3.1) rad");
  if (!(d.lens.near_m > 0.0f && d.lens.far_m > d.lens.near_m)) fail("the lens needs 0 < near < far");
  if (!(d.point_radius_m >= 0.0f) || !(d.min_point_px >= 1.0f) || !(d.max_point_px >= d.min_point_px)) {
    fail("point size: radius >= 0 and 1 <= min <= max pixels");
  }
  if (!(d.vignette >= 0.0f && d.vignette <= 1.0f)) fail("the vignette strength must be in 0..1");
  if (!(d.fade >= 0.0f && d.fade <= 1.0f)) fail("the fade must be in 0..1");
  if (!(d.ipd_m >= 0.0f && d.ipd_m < 1.0f)) fail("the IPD must be in 0..1 m");
  if (!(d.edl_strength >= 0.0f) || !(d.edl_radius_px >= 0.0f)) fail("EDL strength and radius must be >= 0");
  if (d.eyes.size() > 2) fail("at most two eyes");
  for (const EyeView& eye : d.eyes) {
    if (!eye.pose.position.allFinite() || !eye.pose.orientation.coeffs().allFinite()) fail("an eye's pose is not finite");
    if (eye.pose.orientation.norm() < 1e-6f) fail("an eye's quaternion is zero");
    if (!valid_fov(eye.fov)) fail("an eye's field of view must have left < right, down < up, each within 89 degrees");
  }
}

// The views a frame is drawn from, each with its projection: the explicit eyes, or the
// lens with one view or the two eyes of the head.
struct FrameViews {
  std::vector<ViewPose> poses;
  std::vector<Eigen::Matrix4f> projections;
  float focal_px = 0.0f;  // vertical, for the perspective point size (the eyes' mean)
};

FrameViews frame_views(const FrameDesc& desc) {
  FrameViews v;
  if (!desc.eyes.empty()) {
    for (const EyeView& eye : desc.eyes) {
      v.poses.push_back(eye.pose);
      v.projections.push_back(clip_from_fov(eye.fov, desc.lens.near_m, desc.lens.far_m));
      v.focal_px += focal_length_px(eye.fov, desc.height) / static_cast<float>(desc.eyes.size());
    }
    return v;
  }
  if (desc.stereo) {
    const auto eyes = stereo_eyes(desc.view, desc.ipd_m);
    v.poses.assign(eyes.begin(), eyes.end());
  } else {
    v.poses.push_back(desc.view);
  }
  v.projections.assign(v.poses.size(), clip_from_eye(desc.lens, desc.width, desc.height));
  v.focal_px = focal_length_px(desc.lens, desc.height);
  return v;
}

}  // namespace

struct Targets {
  std::uint32_t width = 0, height = 0, layers = 0;
  Image scene_color, scene_depth, depth, output;
  Buffer words;     // the compute path's 64-bit per-pixel words
  Buffer readback;  // RGBA8 of every layer, host-visible
  VkFramebuffer points_framebuffer = VK_NULL_HANDLE;
  // The overlay pass draws one layer at a time: a view and a framebuffer per layer.
  std::array<VkImageView, 2> output_layers{VK_NULL_HANDLE, VK_NULL_HANDLE};
  std::array<VkFramebuffer, 2> overlay_framebuffers{VK_NULL_HANDLE, VK_NULL_HANDLE};
};

struct Renderer::Impl {
  std::unique_ptr<VkContext> context;
  Pipelines pipelines;
  std::array<LayeredPipelines, 2> layered;  // [layers - 1], made on first use
  Buffer uniforms, hand_vertices, dummy;
  Buffer vertices, visible;  // the cloud, reordered into batches; the visible batch list
  std::vector<render::Aabb> boxes;
  std::uint32_t batch_size = kBatchSize;
  std::size_t points = 0;
  Targets targets;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  VkQueryPool queries = VK_NULL_HANDLE;
  bool descriptors_dirty = true;
  std::uint32_t last_layers = 0;

  explicit Impl(const RendererOptions& options) : context(std::make_unique<VkContext>(options)) {
    try {
      pipelines = create_pipelines(*context);
      uniforms = create_buffer(*context, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
      hand_vertices = create_buffer(*context, kHandVertexCapacity * sizeof(render::CloudVertex),
                                    VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, true);
      dummy = create_buffer(*context, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, false);
      VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
      alloc.commandPool = context->pool;
      alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
      alloc.commandBufferCount = 1;
      vk_check(vkAllocateCommandBuffers(context->device, &alloc, &cmd), "vkAllocateCommandBuffers");
      VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
      vk_check(vkCreateFence(context->device, &fence_info, nullptr, &fence), "vkCreateFence");
      if (context->timestamps) {
        VkQueryPoolCreateInfo query_info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        query_info.queryType = VK_QUERY_TYPE_TIMESTAMP;
        query_info.queryCount = 3;
        vk_check(vkCreateQueryPool(context->device, &query_info, nullptr, &queries), "vkCreateQueryPool");
      }
    } catch (...) {
      release();
      throw;
    }
  }
  ~Impl() { release(); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void release() {
    if (!context || context->device == VK_NULL_HANDLE) return;
    vkDeviceWaitIdle(context->device);
    destroy_targets();
    for (LayeredPipelines& l : layered) destroy(*context, l);
    destroy(*context, pipelines);
    for (Buffer* b : {&uniforms, &hand_vertices, &dummy, &vertices, &visible}) destroy(*context, *b);
    if (queries != VK_NULL_HANDLE) vkDestroyQueryPool(context->device, queries, nullptr);
    if (fence != VK_NULL_HANDLE) vkDestroyFence(context->device, fence, nullptr);
    queries = VK_NULL_HANDLE;
    fence = VK_NULL_HANDLE;
    context.reset();
  }

  void destroy_targets() {
    for (Image* i : {&targets.scene_color, &targets.scene_depth, &targets.depth, &targets.output}) destroy(*context, *i);
    destroy(*context, targets.words);
    destroy(*context, targets.readback);
    for (VkFramebuffer f : {targets.points_framebuffer, targets.overlay_framebuffers[0], targets.overlay_framebuffers[1]}) {
      if (f != VK_NULL_HANDLE) vkDestroyFramebuffer(context->device, f, nullptr);
    }
    for (VkImageView v : targets.output_layers) {
      if (v != VK_NULL_HANDLE) vkDestroyImageView(context->device, v, nullptr);
    }
    targets = Targets{};
  }

  LayeredPipelines& layered_for(std::uint32_t layers) {
    LayeredPipelines& l = layered[layers - 1];
    if (l.layers == 0) l = create_layered_pipelines(*context, pipelines, layers);
    return l;
  }

  VkFramebuffer make_framebuffer(VkRenderPass pass, std::initializer_list<VkImageView> views) {
    const std::vector<VkImageView> list(views);
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = pass;
    info.attachmentCount = static_cast<std::uint32_t>(list.size());
    info.pAttachments = list.data();
    info.width = targets.width;
    info.height = targets.height;
    info.layers = 1;  // multiview: the views pick the layers
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    vk_check(vkCreateFramebuffer(context->device, &info, nullptr, &framebuffer), "vkCreateFramebuffer");
    return framebuffer;
  }

  void ensure_targets(std::uint32_t width, std::uint32_t height, std::uint32_t layers) {
    if (targets.width == width && targets.height == height && targets.layers == layers) return;
    vkDeviceWaitIdle(context->device);
    destroy_targets();
    targets.width = width;
    targets.height = height;
    targets.layers = layers;
    const VkImageUsageFlags storage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    targets.scene_color = create_image(*context, kColorFormat, width, height, layers, storage, VK_IMAGE_ASPECT_COLOR_BIT);
    targets.scene_depth = create_image(*context, kEyeDepthFormat, width, height, layers, storage, VK_IMAGE_ASPECT_COLOR_BIT);
    targets.depth = create_image(*context, kDepthFormat, width, height, layers, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                 VK_IMAGE_ASPECT_DEPTH_BIT);
    targets.output = create_image(*context, kColorFormat, width, height, layers, storage | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                  VK_IMAGE_ASPECT_COLOR_BIT);
    const VkDeviceSize pixels = VkDeviceSize{width} * height * layers;
    if (context->int64_atomics) {
      targets.words = create_buffer(*context, pixels * 8, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
    }
    targets.readback = create_buffer(*context, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    LayeredPipelines& l = layered_for(layers);
    targets.points_framebuffer = make_framebuffer(l.points_pass, {targets.scene_color.view, targets.scene_depth.view, targets.depth.view});
    for (std::uint32_t layer = 0; layer < layers; ++layer) {
      VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
      view.image = targets.output.image;
      view.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
      view.format = kColorFormat;
      view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, layer, 1};
      vk_check(vkCreateImageView(context->device, &view, nullptr, &targets.output_layers[layer]), "vkCreateImageView");
      targets.overlay_framebuffers[layer] = make_framebuffer(l.overlay_pass, {targets.output_layers[layer]});
    }
    descriptors_dirty = true;
  }

  void write_descriptors() {
    if (!descriptors_dirty) return;
    const VkDescriptorBufferInfo frame{uniforms.buffer, 0, VK_WHOLE_SIZE};
    const VkDescriptorBufferInfo verts{vertices.buffer ? vertices.buffer : dummy.buffer, 0, VK_WHOLE_SIZE};
    const VkDescriptorBufferInfo vis{visible.buffer ? visible.buffer : dummy.buffer, 0, VK_WHOLE_SIZE};
    const VkDescriptorBufferInfo words{targets.words.buffer ? targets.words.buffer : dummy.buffer, 0, VK_WHOLE_SIZE};
    const VkDescriptorImageInfo color{VK_NULL_HANDLE, targets.scene_color.view, VK_IMAGE_LAYOUT_GENERAL};
    const VkDescriptorImageInfo depth{VK_NULL_HANDLE, targets.scene_depth.view, VK_IMAGE_LAYOUT_GENERAL};
    const VkDescriptorImageInfo output{VK_NULL_HANDLE, targets.output.view, VK_IMAGE_LAYOUT_GENERAL};
    std::array<VkWriteDescriptorSet, kBindingCount> writes{};
    const auto buffer_write = [&](std::uint32_t binding, VkDescriptorType type, const VkDescriptorBufferInfo* info) {
      writes[binding] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, pipelines.set, binding, 0, 1, type, nullptr, info, nullptr};
    };
    const auto image_write = [&](std::uint32_t binding, const VkDescriptorImageInfo* info) {
      writes[binding] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, pipelines.set, binding, 0, 1,
                         VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, info, nullptr, nullptr};
    };
    buffer_write(kFrameUniforms, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &frame);
    buffer_write(kVertices, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &verts);
    buffer_write(kVisibleBatches, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &vis);
    buffer_write(kTargetWords, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &words);
    image_write(kSceneColor, &color);
    image_write(kSceneDepth, &depth);
    image_write(kOutputImage, &output);
    vkUpdateDescriptorSets(context->device, static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);
    descriptors_dirty = false;
  }

  void set_cloud(const render::PointCloud& cloud) {
    PointBatches batches = make_batches(cloud.vertices);
    vkDeviceWaitIdle(context->device);
    destroy(*context, vertices);
    destroy(*context, visible);
    boxes.clear();
    points = 0;
    descriptors_dirty = true;
    if (batches.vertices.empty()) return;
    const std::size_t bytes = batches.vertices.size() * sizeof(render::CloudVertex);
    vertices = create_buffer(*context, bytes,
                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             false);
    upload(*context, vertices, batches.vertices.data(), bytes);
    visible = create_buffer(*context, batches.boxes.size() * sizeof(std::uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    boxes = std::move(batches.boxes);
    batch_size = batches.batch_size;
    points = batches.vertices.size();
  }

  // target: copy the frame into it (and skip the host read-back), else to the read-back buffer.
  FrameStats draw(const FrameDesc& desc, const ImageTarget* target);
  void record(const FrameDesc& desc, RasterPath path, const std::vector<std::uint32_t>& visible_list, std::uint32_t hand_joints,
              std::uint32_t hand_line_vertices, const ImageTarget* target);
  void record_copy_out(const ImageTarget* target);
  std::uint32_t put_hands(const FrameDesc& desc, std::uint32_t& line_vertices);
};

FrameStats Renderer::Impl::draw(const FrameDesc& desc, const ImageTarget* target) {
  check_desc(desc);
  const auto start = std::chrono::steady_clock::now();
  const FrameViews views = frame_views(desc);
  const auto layers = static_cast<std::uint32_t>(views.poses.size());
  const auto width = static_cast<std::uint32_t>(desc.width);
  const auto height = static_cast<std::uint32_t>(desc.height);
  ensure_targets(width, height, layers);
  write_descriptors();

  FrameStats stats;
  stats.path = desc.path == RasterPath::Compute && context->int64_atomics ? RasterPath::Compute : RasterPath::Points;
  stats.batches_total = static_cast<std::uint32_t>(boxes.size());

  FrameUniforms u{};
  for (std::size_t i = 0; i < views.poses.size(); ++i) {
    store(u.views[i].eye_from_world, eye_from_world(views.poses[i]));
    store(u.views[i].clip_from_eye, views.projections[i]);
  }
  const float device_max = context->large_points ? context->properties.limits.pointSizeRange[1] : 1.0f;
  const float max_px = std::min(desc.max_point_px, device_max);
  u.point[0] = views.focal_px;
  u.point[1] = desc.point_radius_m;
  u.point[2] = std::min(desc.min_point_px, max_px);
  u.point[3] = max_px;
  u.size[0] = width;
  u.size[1] = height;
  u.size[2] = layers;
  u.size[3] = static_cast<std::uint32_t>(points);
  u.post[0] = desc.edl ? desc.edl_strength : 0.0f;
  u.post[1] = desc.edl_radius_px;
  u.post[2] = desc.vignette;
  u.post[3] = std::min(desc.joint_px, device_max);
  u.background[0] = desc.background.r / 255.0f;
  u.background[1] = desc.background.g / 255.0f;
  u.background[2] = desc.background.b / 255.0f;
  u.background[3] = 1.0f;
  u.effects[0] = desc.fade;
  std::memcpy(uniforms.mapped, &u, sizeof(u));

  // Cull the batches against the frustum of every view (or the frozen one).
  std::vector<Frustum> frustums;
  if (desc.cull_view) {
    frustums.push_back(Frustum::from_clip_from_world(views.projections[0] * eye_from_world(*desc.cull_view)));
  } else {
    for (std::size_t i = 0; i < views.poses.size(); ++i) {
      frustums.push_back(Frustum::from_clip_from_world(views.projections[i] * eye_from_world(views.poses[i])));
    }
  }
  const std::vector<std::uint32_t> visible_list = visible_batches(boxes, frustums);
  if (!visible_list.empty()) std::memcpy(visible.mapped, visible_list.data(), visible_list.size() * sizeof(std::uint32_t));
  stats.batches_drawn = static_cast<std::uint32_t>(visible_list.size());
  for (std::uint32_t b : visible_list) {
    stats.points_submitted += std::min<std::uint64_t>(batch_size, points - std::uint64_t{b} * batch_size);
  }

  std::uint32_t line_vertices = 0;
  const std::uint32_t joints = put_hands(desc, line_vertices);

  record(desc, stats.path, visible_list, joints, line_vertices, target);

  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  vk_check(vkResetFences(context->device, 1, &fence), "vkResetFences");
  vk_check(vkQueueSubmit(context->queue, 1, &submit, fence), "vkQueueSubmit");
  vk_check(vkWaitForFences(context->device, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  if (queries != VK_NULL_HANDLE) {
    std::array<std::uint64_t, 3> ticks{};
    if (vkGetQueryPoolResults(context->device, queries, 0, 3, sizeof(ticks), ticks.data(), sizeof(std::uint64_t),
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT) == VK_SUCCESS) {
      const double ms_per_tick = context->properties.limits.timestampPeriod * 1e-6;
      stats.points_gpu_ms = static_cast<double>(ticks[1] - ticks[0]) * ms_per_tick;
      stats.scene_gpu_ms = static_cast<double>(ticks[2] - ticks[0]) * ms_per_tick;
    }
  }
  last_layers = target != nullptr ? 0 : layers;  // nothing for read_back() after drawing elsewhere
  stats.frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

// The hands' vertices: every joint of both hands first (drawn as dots), then the bones'
// end points (drawn as lines). Returns the joint count.
std::uint32_t Renderer::Impl::put_hands(const FrameDesc& desc, std::uint32_t& line_vertices) {
  std::vector<const HandOverlay*> hands;
  for (const auto* hand : {&desc.hand, &desc.other_hand, &desc.text, &desc.marker, &desc.landing}) {
    if (*hand) hands.push_back(&**hand);
  }
  for (const HandOverlay& part : desc.robot) hands.push_back(&part);
  auto* out = static_cast<render::CloudVertex*>(hand_vertices.mapped);
  const auto put = [&](const Eigen::Vector3f& p, Rgb c, std::uint8_t size = 255) {
    *out++ = render::CloudVertex(p.x(), p.y(), p.z(), c.r, c.g, c.b, size);
  };
  // An overlay's own dot size rides in the vertex alpha (hand.vert): 1..254 pixels, 255 = joint_px.
  const float device_max = context->large_points ? context->properties.limits.pointSizeRange[1] : 1.0f;
  const auto dot_size = [&](const HandOverlay& overlay) -> std::uint8_t {
    if (!(overlay.dot_px > 0.0f)) return 255;
    return static_cast<std::uint8_t>(std::clamp(std::lround(std::min(overlay.dot_px, device_max)), 1L, 254L));
  };
  // Each overlay may use a quarter of the buffer for dots, the rest is shared by the bones.
  std::uint32_t joints = 0;
  for (const HandOverlay* hand : hands) {
    const std::size_t n = std::min<std::size_t>(hand->joints.size(), kHandVertexCapacity / 4);
    const std::uint8_t size = dot_size(*hand);
    for (std::size_t i = 0; i < n; ++i) put(hand->joints[i], hand->color, size);
    joints += static_cast<std::uint32_t>(n);
  }
  line_vertices = 0;
  for (const HandOverlay* hand : hands) {
    const std::size_t bones = std::min<std::size_t>(hand->bones.size(), (kHandVertexCapacity - joints - line_vertices) / 2);
    for (std::size_t i = 0; i < bones; ++i) {
      put(hand->bones[i].first, hand->color);
      put(hand->bones[i].second, hand->color);
    }
    line_vertices += static_cast<std::uint32_t>(bones * 2);
  }
  return joints;
}

void Renderer::Impl::record(const FrameDesc& desc, RasterPath path, const std::vector<std::uint32_t>& visible_list,
                            std::uint32_t hand_joints, std::uint32_t hand_line_vertices, const ImageTarget* target) {
  const LayeredPipelines& l = layered_for(targets.layers);
  vk_check(vkResetCommandBuffer(cmd, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vk_check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
  if (queries != VK_NULL_HANDLE) vkCmdResetQueryPool(cmd, queries, 0, 3);

  const VkExtent2D extent{targets.width, targets.height};
  const VkViewport viewport{0.0f, 0.0f, static_cast<float>(extent.width), static_cast<float>(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  const auto groups = [](std::uint32_t n, std::uint32_t size) { return (n + size - 1) / size; };
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines.layout, 0, 1, &pipelines.set, 0, nullptr);

  // The previous frame's readback copy and host reads are done (fence); earlier passes of
  // this frame are ordered by the barriers below.
  if (queries != VK_NULL_HANDLE) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries, 0);
  if (path == RasterPath::Compute) {
    // A transfer fill, not a shader: on lavapipe it is a memset (~0.4 ms for 1280 x 720).
    vkCmdFillBuffer(cmd, targets.words.buffer, 0, VK_WHOLE_SIZE, 0xFFFFFFFFu);
    barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
            VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
    const auto n = static_cast<std::uint32_t>(visible_list.size());
    if (n > 0) {
      const RasterPush push{n, batch_size};
      const std::uint32_t x = std::min<std::uint32_t>(n, 65535);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines.raster);
      vkCmdPushConstants(cmd, pipelines.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
      vkCmdDispatch(cmd, x, groups(n, x), 1);
    }
  } else {
    std::array<VkClearValue, 3> clears{};
    clears[2].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    pass.renderPass = l.points_pass;
    pass.framebuffer = targets.points_framebuffer;
    pass.renderArea = scissor;
    pass.clearValueCount = static_cast<std::uint32_t>(clears.size());
    pass.pClearValues = clears.data();
    vkCmdBeginRenderPass(cmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
    if (!visible_list.empty()) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, l.points);
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout, 0, 1, &pipelines.set, 0, nullptr);
      vkCmdSetViewport(cmd, 0, 1, &viewport);
      vkCmdSetScissor(cmd, 0, 1, &scissor);
      const VkDeviceSize offset = 0;
      vkCmdBindVertexBuffers(cmd, 0, 1, &vertices.buffer, &offset);
      // One draw per run of consecutive visible batches.
      for (std::size_t i = 0; i < visible_list.size();) {
        std::size_t j = i + 1;
        while (j < visible_list.size() && visible_list[j] == visible_list[j - 1] + 1) ++j;
        const std::uint64_t first = std::uint64_t{visible_list[i]} * batch_size;
        const std::uint64_t last = std::min<std::uint64_t>(std::uint64_t{visible_list[j - 1] + 1} * batch_size, points);
        vkCmdDraw(cmd, static_cast<std::uint32_t>(last - first), 1, static_cast<std::uint32_t>(first), 0);
        i = j;
      }
    }
    vkCmdEndRenderPass(cmd);
  }
  if (queries != VK_NULL_HANDLE) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries, 1);
  // The points (the fill too, on a frame with nothing visible) before the post pass reads them.
  barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
          VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
          VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);

  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, path == RasterPath::Compute ? pipelines.post_words : pipelines.post);
  vkCmdDispatch(cmd, groups(extent.width, 16), groups(extent.height, 16), targets.layers);
  if (queries != VK_NULL_HANDLE) vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries, 2);
  barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
          VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);

  for (std::uint32_t layer = 0; layer < targets.layers; ++layer) {
    VkRenderPassBeginInfo overlay{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    overlay.renderPass = l.overlay_pass;
    overlay.framebuffer = targets.overlay_framebuffers[layer];
    overlay.renderArea = scissor;
    vkCmdBeginRenderPass(cmd, &overlay, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout, 0, 1, &pipelines.set, 0, nullptr);
    vkCmdPushConstants(cmd, pipelines.layout, VK_SHADER_STAGE_VERTEX_BIT, kOverlayPushOffset, sizeof(layer), &layer);
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    if (hand_joints + hand_line_vertices > 0) {
      const VkDeviceSize offset = 0;
      vkCmdBindVertexBuffers(cmd, 0, 1, &hand_vertices.buffer, &offset);
      if (hand_line_vertices > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, l.hand_lines);
        vkCmdDraw(cmd, hand_line_vertices, 1, hand_joints, 0);
      }
      if (hand_joints > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, l.hand_points);
        vkCmdDraw(cmd, hand_joints, 1, 0, 0);
      }
    }
    if (desc.vignette > 0.0f || desc.fade > 0.0f) {  // the vignette's pass also blinks
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, l.vignette);
      vkCmdDraw(cmd, 3, 1, 0, 0);
    }
    vkCmdEndRenderPass(cmd);
  }
  record_copy_out(target);
  vk_check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
}

// The output leaves through a copy in TRANSFER_SRC_OPTIMAL (what drivers copy fastest),
// then goes back to GENERAL for the next frame: to the host's read-back buffer, or into
// the target image (taken from its layout into TRANSFER_DST_OPTIMAL and back).
void Renderer::Impl::record_copy_out(const ImageTarget* target) {
  const VkExtent3D extent{targets.width, targets.height, 1};
  const VkImageMemoryBarrier to_copy =
      layout_barrier(targets.output.image, VK_IMAGE_ASPECT_COLOR_BIT, targets.layers, VK_IMAGE_LAYOUT_GENERAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  if (target == nullptr) {
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                         nullptr, 1, &to_copy);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, targets.layers};
    copy.imageExtent = extent;
    vkCmdCopyImageToBuffer(cmd, targets.output.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, targets.readback.buffer, 1, &copy);
  } else {
    VkImageMemoryBarrier to_receive = to_copy;
    // Whatever the owner did with its image last (it was released to us in `layout`).
    to_receive.srcAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
    to_receive.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    to_receive.oldLayout = target->layout;
    to_receive.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    to_receive.image = target->image;
    const std::array<VkImageMemoryBarrier, 2> before{to_copy, to_receive};
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 2, before.data());
    VkImageCopy copy{};
    copy.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, targets.layers};
    copy.dstSubresource = copy.srcSubresource;
    copy.extent = extent;
    vkCmdCopyImage(cmd, targets.output.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target->image,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
    VkImageMemoryBarrier handed_back = to_receive;
    handed_back.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    handed_back.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
    handed_back.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    handed_back.newLayout = target->layout;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0, nullptr, 1,
                         &handed_back);
  }

  VkImageMemoryBarrier back = to_copy;
  back.srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  back.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  back.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  back.newLayout = VK_IMAGE_LAYOUT_GENERAL;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0, nullptr, 1, &back);
  if (target == nullptr) {
    barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
  }
}

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

std::string Renderer::device_name() const { return impl_->context->name; }
bool Renderer::compute_path_supported() const { return impl_->context->int64_atomics; }
void Renderer::set_cloud(const render::PointCloud& cloud) { impl_->set_cloud(cloud); }

struct PreparedCloud::Data {
  const VkContext* context = nullptr;
  Buffer vertices;
  std::vector<render::Aabb> boxes;
  std::uint32_t batch_size = kBatchSize;
  std::size_t points = 0;
  ~Data() {
    if (context != nullptr) destroy(*context, vertices);
  }
};

PreparedCloud::PreparedCloud() = default;
PreparedCloud::PreparedCloud(PreparedCloud&&) noexcept = default;
PreparedCloud& PreparedCloud::operator=(PreparedCloud&&) noexcept = default;
PreparedCloud::~PreparedCloud() = default;
std::size_t PreparedCloud::point_count() const { return data_ ? data_->points : 0; }

PreparedCloud Renderer::prepare_cloud(const render::PointCloud& cloud) const {
  PointBatches batches = make_batches(cloud.vertices);
  PreparedCloud out;
  out.data_ = std::make_unique<PreparedCloud::Data>();
  PreparedCloud::Data& d = *out.data_;
  d.context = impl_->context.get();
  if (batches.vertices.empty()) return out;
  const std::size_t bytes = batches.vertices.size() * sizeof(render::CloudVertex);
  d.vertices = create_mapped_buffer(*d.context, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  std::memcpy(d.vertices.mapped, batches.vertices.data(), bytes);
  d.boxes = std::move(batches.boxes);
  d.batch_size = batches.batch_size;
  d.points = batches.vertices.size();
  return out;
}

void Renderer::swap_cloud(PreparedCloud cloud) {
  Impl& i = *impl_;
  if (!cloud.data_ || cloud.data_->context != i.context.get()) {
    throw std::invalid_argument("swap_cloud: a cloud prepared by another renderer, or moved from");
  }
  // draw() waited for its frame, so nothing in flight reads the old buffers.
  destroy(*i.context, i.vertices);
  destroy(*i.context, i.visible);
  PreparedCloud::Data& d = *cloud.data_;
  i.vertices = d.vertices;
  d.vertices = Buffer{};  // the renderer owns it now
  i.boxes = std::move(d.boxes);
  i.batch_size = d.batch_size;
  i.points = d.points;
  i.descriptors_dirty = true;
  if (!i.boxes.empty()) {
    i.visible = create_buffer(*i.context, i.boxes.size() * sizeof(std::uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  }
}
std::size_t Renderer::point_count() const { return impl_->points; }
FrameStats Renderer::draw(const FrameDesc& desc) { return impl_->draw(desc, nullptr); }

std::vector<RgbImage> Renderer::read_back() {
  const Targets& t = impl_->targets;
  std::vector<RgbImage> images;
  if (impl_->last_layers == 0) return images;
  const auto* rgba = static_cast<const std::uint8_t*>(t.readback.mapped);
  for (std::uint32_t layer = 0; layer < t.layers; ++layer) {
    RgbImage image(static_cast<int>(t.width), static_cast<int>(t.height));
    for (std::uint32_t y = 0; y < t.height; ++y) {
      for (std::uint32_t x = 0; x < t.width; ++x) {
        const std::uint8_t* p = rgba + ((std::size_t{layer} * t.height + y) * t.width + x) * 4;
        image.set(static_cast<int>(x), static_cast<int>(y), Rgb{p[0], p[1], p[2]});
      }
    }
    images.push_back(std::move(image));
  }
  return images;
}

// external_device.hpp: the renderer's own Impl is reachable from here only.
struct ExternalAccess {
  static const Renderer::Impl& impl(const Renderer& renderer) { return *renderer.impl_; }
  static Renderer::Impl& impl(Renderer& renderer) { return *renderer.impl_; }
};

DeviceHandles device_handles(const Renderer& renderer) {
  const VkContext& c = *ExternalAccess::impl(renderer).context;
  return DeviceHandles{c.instance, c.physical, c.device, c.queue_family, 0};
}

FrameStats draw_to_image(Renderer& renderer, const FrameDesc& desc, const ImageTarget& target) {
  if (target.image == VK_NULL_HANDLE) throw std::invalid_argument("render: no target image");
  return ExternalAccess::impl(renderer).draw(desc, &target);
}

}  // namespace handloco::vulkan
