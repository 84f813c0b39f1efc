#pragma once
// Offline replay: a captured session through the same per-frame pipe as the
// headset, writing DIR/trajectory.csv and DIR/summary.json.
//
// Rows of the two hands that share a t_ns form one step (the capture writes
// both hands of a frame with the same t_ns). With a single locomotion hand, a
// step without a row of that hand is skipped; with `either` every step runs.
// The row's head pose (if any) is the head in tracking space.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "handloco/hand_frame.hpp"
#include "handloco/pipeline.hpp"

namespace handloco {

struct ReplayOptions {
  std::filesystem::path capture;
  std::filesystem::path model;  // for the summary and error messages
  std::filesystem::path out_dir;
  // Optional `handloco synth --events` file: activation latencies from its exact onsets.
  std::filesystem::path events;
  HandChoice hand = Hand::Right;  // the locomotion hand; replaces pipeline.hand
  PipelineParams pipeline;        // {}: the bare reference pipe; config.hpp's default_config(): recommended
  Pose initial_view;
};

// Runs every step through the pipe. Throws InputError for a bad capture
// (file:line: what). Outputs appear only when complete.
// Returns the summary that was written.
nlohmann::json run_replay(const GestureModel& model, const ReplayOptions& options);

}  // namespace handloco
