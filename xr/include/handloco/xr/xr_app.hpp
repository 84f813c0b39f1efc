#pragma once
// `handloco xr`: the live per-frame pipe on an OpenXR runtime (a headset's, or
// xr/replay_runtime serving a recording). Each frame: both hands
// (XR_EXT_hand_tracking) and the head at the predicted display time ->
// Pipeline::step -> one trajectory.csv row, as `handloco replay` writes them;
// at the end summary.json, replay's measures (no labels live: those keys are null).
//
// No OpenXR type shows here: the app links handloco::xr and stays loader-agnostic.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "handloco/learn/label_schedule.hpp"
#include "handloco/pipe/model_file.hpp"
#include "handloco/pipe/pipeline.hpp"
#include "handloco/robot/robot_link.hpp"

namespace handloco::render {
struct PointCloud;
}

namespace handloco::xr {

struct XrAppOptions {
  std::filesystem::path model;   // for messages
  std::filesystem::path out_dir; // DIR/trajectory.csv, DIR/summary.json
  std::filesystem::path record;  // empty: no recording; else a capture CSV v1 of both hands + head
  bool headless = false;         // XR_MND_headless: no graphics, nothing shown (the pipe and outputs only)
  // A headless session to which the runtime gives no frame loop (Monado's) is paced by the app
  // at this rate, on the runtime's clock (xr/src/xr_clock.hpp), unless the runtime reports a period.
  double headless_rate_hz = 90.0;
  PipelineParams pipeline;       // config over default_config()
  // The map the eye collides with (pipeline.collision); null: none. `handloco xr` sets it
  // from an explicit --cloud, headless too.
  std::shared_ptr<const PointIndex> collision_map;
  // Graphics sessions (XR_KHR_vulkan_enable2): the scene and how it is drawn.
  std::filesystem::path cloud;   // PLY or PCD; empty: an empty world (the hands and the vignette only)
  float voxel_m = 0.0f;          // > 0: voxel-downsample the cloud first
  // --watch: `cloud` (a file or a directory) is followed while the session runs and
  // each new complete map replaces the drawn one and the collision map (live_map.hpp);
  // with a directory the session starts with an empty world until the first map.
  bool watch = false;
  float point_radius_m = 0.01f;
  bool edl = true;               // eye-dome lighting
  bool vk_validation = false;    // VK_LAYER_KHRONOS_validation on; every message is printed and counted
  // Guided recording (label_schedule.hpp; needs `record`): prompts shown in the headset
  // (and on stderr), label_hand's rows labelled by the schedule, the other hand's left
  // unlabelled; the session ends when the schedule does.
  bool record_labelled = false;
  LabelScheduleParams labels;
  Hand label_hand = Hand::Right;
  // --robot: observed on every focused frame at its time since the first one (the pipe's
  // StepInput::robot, drawn for each eye), the view published back; trajectory.csv gains
  // the robot columns and summary.json `robot`. Null: none.
  std::shared_ptr<RobotLink> robot;
};

struct XrAppResult {
  std::int64_t frames = 0;       // frames stepped (focused)
  std::string runtime;           // the runtime's name
  // "runtime": frames from xrWaitFrame; "clock": a headless session the runtime gave no frame
  // loop, paced by the app on the runtime's clock; empty: no frame came.
  std::string frame_source;
  bool session_lost = false;     // the session or instance was lost (outputs kept)
  bool interrupted = false;      // SIGINT or SIGTERM ended the session (outputs kept and committed)
  std::int64_t frames_rendered = 0;      // frames submitted with a projection layer
  std::int64_t sessions_begun = 0;       // xrBeginSession calls: > 1 when the runtime restarted the session
  std::int64_t validation_messages = 0;  // Vulkan validation messages (with vk_validation)
  std::string graphics;                  // the Vulkan device drawn on; empty when headless
  bool guided_complete = false;          // --record-labelled ran its whole schedule
  // The app's work per frame (from xrBeginFrame's return to xrEndFrame: step, swap,
  // draw), to show that a map swap (--watch) makes no frame late.
  std::int64_t map_swaps = 0;
  double median_frame_ms = 0.0;
  double worst_frame_ms = 0.0;
  double worst_swap_frame_ms = 0.0;  // over the frames that swapped a map in
  std::vector<double> swap_frame_ms;  // each of those frames, in order
  double worst_loading_frame_ms = 0.0;  // over the frames drawn while the watch thread loaded a map
  double median_after_swap_ms = 0.0;    // over the frames after the last swap (they draw its map)
};

// Runs until the session exits. Throws InputError for bad files and XrError
// (a std::runtime_error naming the call and source location) for a failed XR call.
// `cloud`: options.cloud as the caller already read it (whole, before voxel_m), so a map it
// also collides with is read once; the eye renderer draws it and lets it go (a headless
// session drops it). Null: the eye renderer reads options.cloud itself.
XrAppResult run_xr_app(const GestureModel& model, const XrAppOptions& options,
                       std::shared_ptr<const render::PointCloud> cloud = nullptr);

}  // namespace handloco::xr
