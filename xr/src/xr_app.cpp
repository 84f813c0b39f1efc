// The frame loop of `handloco xr`: the OpenXR session state machine driving
// core's Pipeline, one step per focused frame at its predicted display time.
//
//   IDLE -> READY (xrBeginSession) -> SYNCHRONIZED -> VISIBLE -> FOCUSED
//   ... -> STOPPING (xrEndSession) -> IDLE -> EXITING (done)
//   LOSS_PENDING, INSTANCE_LOSS_PENDING, *_LOST: stop, keep what was written.
//
// Hands are read only while FOCUSED (OpenXR gives input to the focused app
// only); a frame outside focus is still waited, begun and ended, so the
// runtime's compositor keeps its cadence. With graphics, every frame the
// runtime wants rendered (shouldRender) gets both eyes drawn from the last
// step's view into the swapchain, submitted as one projection layer.
// A headless session to which the runtime gives no frame loop (its first xrWaitFrame
// predicts no display time: Monado's) is paced by the app on the runtime's clock, and
// calls no xrBeginFrame / xrEndFrame (FrameSource below, xr_clock.hpp).
// STOPPING -> IDLE -> READY (the headset taken off and put back on) begins the
// session again; the pipe carries on (the gap is a tracking loss to it).
// trajectory.csv and summary.json are committed however the loop ends
// (the capture's end, SIGINT/SIGTERM, a lost session).

#include "handloco/xr/xr_app.hpp"

#include <openxr/openxr_reflection.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "handloco/io/atomic_file.hpp"
#include "handloco/io/capture_writer.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/replay/replay_metrics.hpp"
#include "handloco/replay/trajectory_writer.hpp"
#include "handloco/replay/robot_usage.hpp"
#include "handloco/vulkan/live_map.hpp"
#include "xr_check.hpp"
#include "xr_clock.hpp"
#include "xr_frame_pacer.hpp"
#include "xr_eye_renderer.hpp"
#include "xr_swapchain.hpp"
#include "xr_hands.hpp"
#include "xr_instance.hpp"
#include "stop_signals.hpp"
#include "xr_session.hpp"

namespace handloco::xr {
namespace {

struct LoopState {
  XrSessionState state = XR_SESSION_STATE_UNKNOWN;
  bool quit = false;
  bool lost = false;
  bool exit_requested = false;  // after SIGINT/SIGTERM: xrRequestExitSession was called
  std::int64_t sessions_begun = 0;  // READY -> xrBeginSession, again after each restart
};

const char* state_name(XrSessionState state) {
  switch (state) {
#define HANDLOCO_STATE_CASE(name, value) \
  case name:                            \
    return #name + sizeof("XR_SESSION_STATE_") - 1;
    XR_LIST_ENUM_XrSessionState(HANDLOCO_STATE_CASE)
#undef HANDLOCO_STATE_CASE
    default:
      return "(unknown state)";
  }
}

// Drains the event queue; begins and ends the session as its state says.
// Returns whether any event came.
bool handle_events(const Instance& instance, Session& session, LoopState& loop) {
  bool any = false;
  while (true) {
    auto event = xr_struct<XrEventDataBuffer>(XR_TYPE_EVENT_DATA_BUFFER);
    const XrResult result = HANDLOCO_XR_CHECK(xrPollEvent(instance.handle(), &event));
    if (result == XR_EVENT_UNAVAILABLE) return any;
    any = true;
    switch (event.type) {
      case XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED: {
        const auto& changed = *reinterpret_cast<const XrEventDataSessionStateChanged*>(&event);
        loop.state = changed.state;
        // One line per transition: the lifecycle is what an operator (and the tests) check first.
        std::cerr << "handloco xr: session " << state_name(changed.state) << '\n';
        if (changed.state == XR_SESSION_STATE_READY) {
          session.begin();  // the first time, or a restart after STOPPING -> IDLE -> READY
          ++loop.sessions_begun;
        }
        if (changed.state == XR_SESSION_STATE_STOPPING) session.end();
        if (changed.state == XR_SESSION_STATE_EXITING) loop.quit = true;
        if (changed.state == XR_SESSION_STATE_LOSS_PENDING) {
          std::cerr << "handloco xr: the runtime is losing the session (LOSS_PENDING): stopping\n";
          loop.quit = loop.lost = true;
        }
        break;
      }
      case XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING:
        std::cerr << "handloco xr: the runtime is going away (INSTANCE_LOSS_PENDING): stopping\n";
        loop.quit = loop.lost = true;
        break;
      case XR_TYPE_EVENT_DATA_EVENTS_LOST:
        std::cerr << "handloco xr: the runtime dropped "
                  << reinterpret_cast<const XrEventDataEventsLost*>(&event)->lostEventCount << " events\n";
        break;
      default:
        break;  // events of extensions this app does not use
    }
    if (loop.quit) return any;
  }
}

CaptureMetadata recording_metadata(const std::string& runtime, const char* space, bool guided) {
  CaptureMetadata metadata;
  metadata.source = "handloco xr" + std::string(guided ? " --record-labelled" : "") + " (OpenXR runtime: " + runtime + ")";
  metadata.space = space;
  metadata.units = "m";
  if (guided) metadata.labels = std::vector<std::string>{"fist", "pointing", "unknown"};
  return metadata;
}

// A guided recording: the schedule started at the first focused frame; labels the
// label hand's rows, and ends the session when the schedule is over.
struct GuidedRecording {
  LabelSchedule schedule;
  Hand hand;
  std::optional<XrTime> origin;
  int shown = -1;  // the prompt last announced

  // The cue for this frame (nullopt: the schedule is over).
  std::optional<LabelCue> cue(XrTime time) {
    if (!origin) origin = time;
    std::optional<LabelCue> c = schedule.at(static_cast<double>(time - *origin) * 1e-9);
    if (c && c->index != shown) {
      shown = c->index;
      // The prompts on stderr too: a desktop run (or the person beside the operator) follows them.
      std::cerr << "handloco xr: prompt " << shown + 1 << "/" << schedule.prompts().size() << ": " << c->prompt->text
                << " (" << c->prompt->seconds << " s)\n";
    }
    return c;
  }
};

// The middle value (the upper of the two middle ones for an even count); values is a copy.
double median_of(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// The app's work per frame, for the result's frame-time figures.
struct FrameTimes {
  std::vector<double> ms;
  std::vector<double> swap_ms;
  double worst_loading_ms = 0.0;
  std::size_t last_swap = 0;  // index into ms of the last swap frame
  void add(double frame_ms, bool swapped, bool loading) {
    if (swapped) {
      swap_ms.push_back(frame_ms);
      last_swap = ms.size();
    }
    ms.push_back(frame_ms);
    if (loading) worst_loading_ms = std::max(worst_loading_ms, frame_ms);
  }
  void report(XrAppResult& result) const {
    if (ms.empty()) return;
    result.worst_frame_ms = *std::max_element(ms.begin(), ms.end());
    result.median_frame_ms = median_of(ms);
    result.swap_frame_ms = swap_ms;
    if (!swap_ms.empty()) result.worst_swap_frame_ms = *std::max_element(swap_ms.begin(), swap_ms.end());
    result.worst_loading_frame_ms = worst_loading_ms;
    if (!swap_ms.empty() && last_swap + 1 < ms.size()) {
      // The frames after the last swap draw the new map: what its swap frame compares with.
      result.median_after_swap_ms = median_of({ms.begin() + static_cast<std::ptrdiff_t>(last_swap) + 1, ms.end()});
    }
  }
};

// Where the frames' times come from: the runtime's frame loop (xrWaitFrame, xrBeginFrame,
// xrEndFrame), or, for a headless session whose first xrWaitFrame predicts no display time
// (XR_MND_headless lets a runtime give none: Monado), the runtime's clock at the app's
// own pace (xr_clock.hpp). Decided once, at the first frame.
struct FrameSource {
  bool decided = false;
  std::optional<RuntimeClock> clock;
  std::optional<FramePacer> pacer;

  bool clock_paced() const { return clock.has_value(); }
  void decide(const Instance& instance, const XrFrameState& first, double headless_rate_hz, XrAppResult& result) {
    decided = true;
    result.frame_source = "runtime";
    if (!instance.headless() || first.predictedDisplayTime > 0) return;
    // The display period where the runtime reports one, else the documented rate.
    const double rate = first.predictedDisplayPeriod > 0 ? 1e9 / static_cast<double>(first.predictedDisplayPeriod)
                                                        : headless_rate_hz;
    clock.emplace(instance.handle(), instance.clock_extension());
    pacer.emplace(rate);
    result.frame_source = "clock";
    std::cerr << "handloco xr: the runtime gives this headless session no frame loop (xrWaitFrame predicted no "
                 "display time, as XR_MND_headless allows): "
              << rate << " Hz on the runtime's clock (" << clock_extension_name() << ")\n";
  }
  // The clock-paced frame's time: its beat, read on the runtime's clock.
  XrTime next_time() {
    pacer->wait();
    return clock->now();
  }
};

}  // namespace

XrAppResult run_xr_app(const GestureModel& model, const XrAppOptions& options,
                       std::shared_ptr<const render::PointCloud> cloud) {
  Pipeline pipeline(model, options.model.string(), options.pipeline, Pose{}, options.collision_map);
  std::error_code error;
  std::filesystem::create_directories(options.out_dir, error);
  if (error) throw InputError(options.out_dir.string(), 0, "cannot create output directory: " + error.message());
  TrajectoryWriter trajectory(options.out_dir / "trajectory.csv", model.classes, options.robot != nullptr);
  std::optional<RobotSession> robot;  // its clock starts at the first stepped frame
  if (options.robot) robot.emplace(options.robot);
  // summary.json as replay's: live frames carry no labels, so the label-based keys are null.
  ReplayMetrics metrics(model.classes);

  Instance instance(options.headless);
  XrAppResult result;
  result.runtime = instance.runtime_name();
  // The renderer's Vulkan device comes before the session (the binding names it) and is
  // destroyed after it (declared outside the session's scope).
  std::optional<EyeRenderer> graphics;
  if (!instance.headless()) {
    graphics.emplace(instance, options, std::move(cloud));  // drawn, then let go
    result.graphics = graphics->device_name();
    std::cerr << "handloco xr: drawing " << graphics->points() << " points on " << result.graphics << '\n';
  }
  cloud.reset();  // headless: nothing draws it
  std::optional<CaptureWriter> recording;
  // --watch: the map follows the file or directory (live_map.hpp); a watched file is
  // loaded already (the renderer's and the collision map), a directory starts empty.
  std::optional<vulkan::LiveMap> live;
  if (options.watch) {
    live.emplace(vulkan::LiveMapOptions{options.cloud, options.voxel_m, options.pipeline.collision.enabled, options.pipeline.map_axes},
                 graphics ? &graphics->renderer() : nullptr);
  }
  FrameTimes frame_times;

  LoopState loop;
  install_stop_signals();
  try {
    XrGraphicsBindingVulkan2KHR binding{};
    if (graphics) binding = graphics->binding();
    Session session(instance, graphics ? &binding : nullptr);
    std::optional<EyeSwapchain> swapchain;  // destroyed before the session
    ProjectionLayer projection;             // the frame's layer, read by xrEndFrame
    if (graphics) {
      const EyeImageSize size = recommended_eye_size(instance);
      swapchain.emplace(session.handle(), size.width, size.height, 2);
      std::cerr << "handloco xr: eye images " << size.width << "x" << size.height << " x 2 layers, VkFormat "
                << swapchain->format() << '\n';
    }
    if (!options.record.empty()) {
      recording.emplace(options.record, recording_metadata(result.runtime, session.tracking_name(), options.record_labelled));
    }
    std::optional<GuidedRecording> guided;
    if (options.record_labelled) guided.emplace(GuidedRecording{LabelSchedule(options.labels), options.label_hand, {}, -1});
    std::optional<LabelCue> cue;  // this frame's, while guided
    HandTrackers hands(instance, session);
    std::array<CaptureRow, 2> rows;  // by Hand; reused every frame
    StepResult last_step;            // drawn on frames that are visible but not focused
    FrameSource frames;
    while (!loop.quit) {
      const bool any = handle_events(instance, session, loop);
      if (loop.quit) break;
      if (stop_requested() && !loop.exit_requested) {
        // Ctrl-C or SIGTERM: end like the runtime ending the session, so the
        // outputs are committed (stop_signals.hpp).
        loop.exit_requested = true;
        result.interrupted = true;
        std::cerr << "handloco xr: interrupted: ending the session\n";
        if (!session.running()) break;
        HANDLOCO_XR_CHECK(xrRequestExitSession(session.handle()));
        continue;
      }
      if (!session.running()) {
        // Not running (IDLE, waiting for READY; or between a STOPPING and a restart):
        // a real runtime takes its time.
        if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(5));
        continue;
      }
      XrTime time = 0;
      bool should_render = false;
      if (!frames.clock_paced()) {
        auto wait_info = xr_struct<XrFrameWaitInfo>(XR_TYPE_FRAME_WAIT_INFO);
        auto frame_state = xr_struct<XrFrameState>(XR_TYPE_FRAME_STATE);
        if (HANDLOCO_XR_CHECK(xrWaitFrame(session.handle(), &wait_info, &frame_state)) == XR_SESSION_LOSS_PENDING) {
          loop.lost = true;
          break;
        }
        if (!frames.decided) frames.decide(instance, frame_state, options.headless_rate_hz, result);
        if (!frames.clock_paced()) {
          auto begin_info = xr_struct<XrFrameBeginInfo>(XR_TYPE_FRAME_BEGIN_INFO);
          HANDLOCO_XR_CHECK(xrBeginFrame(session.handle(), &begin_info));
          time = frame_state.predictedDisplayTime;
          should_render = frame_state.shouldRender == XR_TRUE;
        }
      }
      if (frames.clock_paced()) time = frames.next_time();
      // The app's own work on this frame, from xrBeginFrame (or the paced beat) to xrEndFrame
      // (the runtime's pacing and compositing are not the app's).
      const auto work_start = std::chrono::steady_clock::now();
      // A new map goes in between two frames, before this frame's step and draw.
      const bool swapped = live && live->swap_into(pipeline);
      result.map_swaps += swapped ? 1 : 0;

      if (loop.state == XR_SESSION_STATE_FOCUSED) {
        std::array<bool, 2> system_gesture{};
        for (Hand hand : {Hand::Left, Hand::Right}) {
          const auto h = static_cast<std::size_t>(hand);
          system_gesture[h] = hands.locate(hand, session.tracking(), time, rows[h].frame);
        }
        const std::optional<Pose> head = session.head(time);
        StepInput input;
        input.left = {&rows[0].frame, system_gesture[0]};
        input.right = {&rows[1].frame, system_gesture[1]};
        input.head = head ? &*head : nullptr;
        if (robot) input.robot = robot->observe(time);
        last_step = pipeline.step(input);
        if (robot) robot->stepped(last_step, input.head);
        trajectory.write(time, last_step.hand, last_step);
        metrics.add(time, last_step, std::nullopt);
        ++result.frames;
        if (guided) {
          cue = guided->cue(time);
          if (!cue && !loop.exit_requested) {
            loop.exit_requested = true;
            result.guided_complete = true;
            std::cerr << "handloco xr: guided recording complete: ending the session\n";
            HANDLOCO_XR_CHECK(xrRequestExitSession(session.handle()));
          }
          for (Hand hand : {Hand::Left, Hand::Right}) {
            rows[static_cast<std::size_t>(hand)].label = cue && hand == guided->hand ? cue->label : std::string();
          }
        }
        if (recording && (!guided || cue)) {  // after the schedule nothing more is recorded
          for (CaptureRow& row : rows) {
            row.head = head;
            recording->write(row);
          }
          recording->flush();  // a crash loses at most this frame
        }
      } else {
        // No input out of focus: the hands are not drawn.
        for (CaptureRow& row : rows) row.frame.active = false;
      }

      auto end_info = xr_struct<XrFrameEndInfo>(XR_TYPE_FRAME_END_INFO);
      end_info.displayTime = time;
      end_info.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
      std::array<const XrCompositionLayerBaseHeader*, 1> layers{};
      if (swapchain && should_render) {
        const LocatedEyes eyes = locate_eyes(session.handle(), session.tracking(), time);
        if (eyes.valid) {
          graphics->render(*swapchain, session.tracking(), eyes, last_step, rows[0].frame, rows[1].frame,
                           cue ? &*cue : nullptr, projection);
          layers[0] = reinterpret_cast<const XrCompositionLayerBaseHeader*>(&projection.layer);
          end_info.layerCount = 1;
          end_info.layers = layers.data();
          ++result.frames_rendered;
        }
      }
      frame_times.add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - work_start).count(),
                      swapped, live && live->loading());
      if (!frames.clock_paced()) HANDLOCO_XR_CHECK(xrEndFrame(session.handle(), &end_info));  // else none was begun
    }
    result.sessions_begun = loop.sessions_begun;
  } catch (const XrLost& lost) {
    std::cerr << "handloco xr: " << lost.what() << ": stopping\n";
    if (lost.result() == XR_ERROR_INSTANCE_LOST) instance.mark_lost();
    loop.lost = true;
    result.sessions_begun = loop.sessions_begun;
  }

  // Outputs up to the end (or the loss) are kept.
  frame_times.report(result);
  result.session_lost = loop.lost;
  if (graphics) result.validation_messages = graphics->validation_messages();
  trajectory.commit();
  nlohmann::json summary = metrics.summary();
  summary["runtime"] = result.runtime;
  summary["model"] = options.model.string();
  summary["feature_set"] = model.feature_set;
  summary["interrupted"] = result.interrupted;
  summary["session_lost"] = result.session_lost;
  summary["frame_source"] = result.frame_source;
  if (robot) summary["robot"] = robot->summary();
  summary["frame_work_ms"] = {{"median", result.median_frame_ms}, {"worst", result.worst_frame_ms}};
  write_file_atomically(options.out_dir / "summary.json", summary.dump(2) + "\n");
  if (recording) recording->commit();
  return result;
}

}  // namespace handloco::xr
