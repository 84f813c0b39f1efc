#include "handloco/replay/replay.hpp"

#include <array>
#include <chrono>
#include <thread>

#include "handloco/io/atomic_file.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/replay/gesture_metrics.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/replay/replay_metrics.hpp"
#include "handloco/replay/trajectory_writer.hpp"
#include "handloco/replay/robot_usage.hpp"

namespace handloco {
namespace {

constexpr std::string_view kExcludedLabel = "excluded";

// The true class of a row: nullopt when unlabelled; an InputError for a label
// the model does not know (a silent guess would corrupt the accuracy).
std::optional<int> label_index(const std::string& label, const GestureModel& model, std::int64_t line,
                               const std::filesystem::path& capture) {
  if (label.empty()) return std::nullopt;
  const int index = model.class_index(label);
  if (index < 0) {
    throw InputError(capture.string(), line,
                     "label '" + label + "' is neither one of the model's classes nor 'excluded'");
  }
  return index;
}

// For the gesture measures, a model class other than fist and pointing acts as unknown.
LabelKind kind_of(const std::string& label) {
  if (auto kind = label_kind_from_name(label)) return *kind;
  return LabelKind::Unknown;
}

// One step's rows: at most one per hand, sharing t_ns.
struct StepRows {
  std::array<CaptureRow, 2> rows;
  std::array<bool, 2> present{};
  std::array<std::int64_t, 2> line{};
  std::int64_t t_ns = 0;

  bool any() const { return present[0] || present[1]; }
  bool has(Hand h) const { return present[static_cast<std::size_t>(h)]; }
  const CaptureRow& row(Hand h) const { return rows[static_cast<std::size_t>(h)]; }
};

// With `either`, the step's label is the holder's; with nobody holding, a
// gesture label of either hand wins over unknown (the right hand's if they
// differ), unknown over excluded, excluded over none.
Hand label_hand(const StepRows& s, const StepResult& step) {
  if (step.holder && s.has(*step.holder)) return *step.holder;
  const auto rank = [&](Hand h) {
    if (!s.has(h)) return -1;
    const LabelKind k = kind_of(s.row(h).label);
    if (s.row(h).label.empty()) return 0;
    if (k == LabelKind::Excluded) return 1;
    if (k == LabelKind::Unknown) return 2;
    return 3;
  };
  return rank(Hand::Left) > rank(Hand::Right) ? Hand::Left : Hand::Right;
}

}  // namespace

nlohmann::json run_replay(const GestureModel& model, const ReplayOptions& options) {
  CaptureReader reader(options.capture);
  reader.set_salvage(options.salvage);
  PipelineParams params = options.pipeline;
  params.hand = options.hand;
  Pipeline pipeline(model, options.model.string(), params, options.initial_view, options.collision_map);

  std::error_code error;
  std::filesystem::create_directories(options.out_dir, error);
  if (error) throw InputError(options.out_dir.string(), 0, "cannot create output directory: " + error.message());

  TrajectoryWriter trajectory(options.out_dir / "trajectory.csv", model.classes, options.robot != nullptr);
  std::optional<RobotSession> robot;
  if (options.robot) robot.emplace(options.robot);
  ReplayMetrics metrics(model.classes);
  const std::optional<Hand> only = options.hand.only();
  if (!options.events.empty()) metrics.set_onsets(read_gesture_onsets(options.events, only));

  StepRows pending;
  std::optional<std::int64_t> first_t_ns;  // realtime: the capture's first frame time
  std::chrono::steady_clock::time_point started;
  const auto flush = [&] {
    if (!pending.any()) return;
    if (only && !pending.has(*only)) {
      pending.present = {};
      return;
    }
    // The labels of the hands this replay looks at (a label the model does not know is an error).
    std::array<std::optional<int>, 2> labels{};
    for (Hand h : {Hand::Left, Hand::Right}) {
      const auto i = static_cast<std::size_t>(h);
      if (!pending.has(h) || (only && *only != h) || pending.rows[i].label == kExcludedLabel) continue;
      labels[i] = label_index(pending.rows[i].label, model, pending.line[i], options.capture);
    }
    // The head: the locomotion hand's row's, else the other row's.
    const Pose* head = nullptr;
    for (Hand h : {only.value_or(Hand::Right), only.value_or(Hand::Left)}) {
      if (head == nullptr && pending.has(h) && pending.row(h).head) head = &*pending.row(h).head;
    }
    if (options.realtime) {
      // The capture's clock: frame t at start + (t - t0).
      if (!first_t_ns) {
        first_t_ns = pending.t_ns;
        started = std::chrono::steady_clock::now();
      }
      std::this_thread::sleep_until(started + std::chrono::nanoseconds(pending.t_ns - *first_t_ns));
    }
    if (options.before_step) options.before_step(pipeline);
    StepInput input;
    if (pending.has(Hand::Left)) input.left.frame = &pending.row(Hand::Left).frame;
    if (pending.has(Hand::Right)) input.right.frame = &pending.row(Hand::Right).frame;
    input.head = head;
    if (robot) input.robot = robot->observe(pending.t_ns);
    const StepResult& step = pipeline.step(input);
    if (robot) robot->stepped(step, head);

    const Hand labelled = only ? *only : label_hand(pending, step);
    const std::string label = pending.has(labelled) ? pending.row(labelled).label : std::string();
    trajectory.write(pending.t_ns, step.hand, step);
    if (options.on_step) {
      const HandFrame* frame = pending.has(step.hand) ? &pending.row(step.hand).frame : nullptr;
      options.on_step(ReplayStep{pending.t_ns, frame, head, step});
    }
    if (label == kExcludedLabel) metrics.add_excluded();
    // Accuracy scores the reported hand's classification against its own label.
    metrics.add(pending.t_ns, step, labels[static_cast<std::size_t>(step.hand)], kind_of(label));
    pending.present = {};
  };

  CaptureRow row;
  while (reader.next(row)) {
    const auto h = static_cast<std::size_t>(row.frame.hand);
    if (pending.any() && (row.frame.t_ns != pending.t_ns || pending.present[h])) flush();
    pending.rows[h] = row;
    pending.present[h] = true;
    pending.line[h] = reader.line();
    pending.t_ns = row.frame.t_ns;
  }
  flush();

  nlohmann::json summary = metrics.summary();
  summary["capture"] = options.capture.string();
  summary["model"] = options.model.string();
  summary["feature_set"] = model.feature_set;
  summary["hand"] = std::string(hand_choice_name(options.hand));
  if (!options.events.empty()) summary["events"] = options.events.string();
  if (options.salvage) summary["dropped_cut_short"] = reader.dropped_rows();
  summary["stages"] = {{"gesture_filter", params.filter.enabled},
                       {"smoothing", params.smoothing.enabled},
                       {"comfort", params.comfort.enabled}};
  summary["config"] = nlohmann::json::parse(config_to_json(params).dump());
  if (robot) summary["robot"] = robot->summary();
  if (summary["frames"].get<std::size_t>() == 0) {
    throw InputError(options.capture.string(), 0,
                     std::string("no frames of the ") + std::string(hand_choice_name(options.hand)) +
                         " hand (choose the other with --hand)");
  }
  trajectory.commit();
  write_file_atomically(options.out_dir / "summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace handloco
