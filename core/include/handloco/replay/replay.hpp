#pragma once
// Offline replay: a captured session through the same per-frame pipe as the
// headset, writing DIR/trajectory.csv and DIR/summary.json.
//
// Rows of the two hands that share a t_ns form one step (the capture writes
// both hands of a frame with the same t_ns). With a single locomotion hand, a
// step without a row of that hand is skipped; with `either` every step runs.
// The row's head pose (if any) is the head in tracking space.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/pipe/pipeline.hpp"
#include "handloco/robot/robot_link.hpp"

namespace handloco {

// What ReplayOptions::on_step sees after each step; the pointers and the
// reference live only for the call.
struct ReplayStep {
  std::int64_t t_ns = 0;
  const HandFrame* hand = nullptr;  // the locomotion hand's (step.hand's) frame; null: no row of it this step
  const Pose* head = nullptr;       // the head in tracking space, as the pipe got it; null: unknown
  const StepResult& step;           // step.view is world-from-tracking: a tracking point p is step.view * p in the world
};

struct ReplayOptions {
  std::filesystem::path capture;
  std::filesystem::path model;  // for the summary and error messages
  std::filesystem::path out_dir;
  // Optional `handloco synth --events` file: activation latencies from its exact onsets.
  std::filesystem::path events;
  HandChoice hand = Hand::Right;  // the locomotion hand; replaces pipeline.hand
  PipelineParams pipeline;        // {}: the bare reference pipe; config.hpp's default_config(): recommended
  Pose initial_view;
  // Optional: the map the eye may not enter or leave (collision.hpp), built once;
  // null: no collision. pipeline.collision says how (and whether) it acts.
  std::shared_ptr<const PointIndex> collision_map;
  // A capture whose last line was cut short (an interrupted recording) is an
  // error unless salvage is on: then its complete rows are replayed and the
  // summary's `dropped_cut_short` counts the dropped line.
  bool salvage = false;
  // Optional: called after every step, in capture order (e.g. to render frames along the
  // trajectory without core knowing about rendering). An exception from it ends the
  // replay as any error does: no trajectory or summary is committed.
  std::function<void(const ReplayStep&)> on_step;
  // Optional: called before every step with the pipe (e.g. to swap in a new map from a
  // watched directory: Pipeline::set_map). Exceptions end the replay as on_step's do.
  std::function<void(Pipeline&)> before_step;
  // Step the capture at its own pace (each frame at its recorded time after the first),
  // for a replay that follows something outside it in real time (a live map).
  bool realtime = false;
  // Optional: the robot (--robot): each step observes it at the step's time since the
  // capture's first step, gets it as StepInput::robot and sends its view back
  // (RobotLink::publish_view); trajectory.csv gains the robot columns, summary.json `robot`.
  std::shared_ptr<RobotLink> robot;
};

// Runs every step through the pipe. Throws InputError for a bad capture
// (file:line: what). Outputs appear only when complete.
// Returns the summary that was written.
nlohmann::json run_replay(const GestureModel& model, const ReplayOptions& options);

}  // namespace handloco
