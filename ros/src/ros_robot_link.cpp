// The ROS 1 robot link (ros_robot_link.hpp): tf2 in, the view out, one worker
// thread. ROS itself is behind RosNode (ros_node.hpp, compiled as C++17).
#include "handloco/ros/ros_robot_link.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "duration_histogram.hpp"
#include "handloco/robot/robot_track.hpp"
#include "handloco/ros/view_frames.hpp"
#include "ros_node.hpp"

namespace handloco::ros {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::size_t kViewQueue = 1024;
constexpr std::chrono::microseconds kLookupPeriod{5000};  // ~200 Hz
constexpr std::chrono::milliseconds kStartGrace{1000};    // before a first transform still missing is reported
constexpr std::chrono::milliseconds kLinger{250};         // after the last view, before ros::shutdown()
constexpr std::int64_t kConsistentToolNs = 100'000'000;   // how much older a base + tool pair may be than the base
constexpr std::size_t kMaxMessages = 16;

std::atomic<bool> g_link_alive{false};

double micros_since(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

void raise_to(std::atomic<double>& worst, double value) {
  double seen = worst.load(std::memory_order_relaxed);
  while (value > seen && !worst.compare_exchange_weak(seen, value, std::memory_order_relaxed)) {
  }
}

Pose pose_of(const RigidTransform& t) { return Pose{t.translation, t.rotation}; }
RigidTransform rigid_of(const Pose& p) { return RigidTransform{p.position, p.orientation}; }

// tf2's reason on one line, without its trailing full stop.
std::string one_line(std::string what) {
  std::replace(what.begin(), what.end(), '\n', ' ');
  while (!what.empty() && (what.back() == ' ' || what.back() == '.')) what.pop_back();
  return what;
}

// Whether a transform is there, as the user is told: once when it goes (or,
// before it was ever there, once the start's grace is over), once when it is back.
class Presence {
 public:
  explicit Presence(std::string what) : what_(std::move(what)) {}
  std::string failed(const std::string& why, bool grace_over, const std::string& consequence) {
    if (said_absent_ || (!ever_present_ && !grace_over)) return {};
    said_absent_ = true;
    return "robot: no transform " + what_ + " (tf2: " + one_line(why) + "); " + consequence;
  }
  std::string found() {
    ever_present_ = true;
    if (!said_absent_) return {};
    said_absent_ = false;
    return "robot: transform " + what_ + " back";
  }

 private:
  std::string what_;
  bool ever_present_ = false;
  bool said_absent_ = false;
};

struct ViewItem {
  std::int64_t stamp_ns = 0;  // ROS time
  Pose view;                  // world-from-tracking
  bool has_head = false;
  Pose head;                  // tracking-from-head
};

class RosRobotLink final : public RobotLink {
 public:
  RosRobotLink(const RobotParams& params, MapAxes axes);
  ~RosRobotLink() override;
  RosRobotLink(const RosRobotLink&) = delete;
  RosRobotLink& operator=(const RosRobotLink&) = delete;

  std::optional<RobotObservation> observe(std::int64_t session_ns) override;
  void publish_view(std::int64_t session_ns, const Pose& view, const Pose* head) override;
  std::string take_message() override;
  std::string name() const override { return "ros"; }
  nlohmann::json costs() const override;

  RosRobotLinkStats stats() const;

 private:
  void anchor(std::int64_t session_ns);
  void run();
  std::optional<RobotPose> look_up(bool& tool_missing, std::string& base_error, std::string& tool_error);
  void lookup_round();
  void publish(const ViewItem& item);
  void say(std::string line);

  RobotParams params_;
  MapAxes axes_;
  Clock::time_point started_ = Clock::now();  // construction, then the worker's start
  std::unique_ptr<RosNode> node_;

  // The session clock (frame thread).
  std::once_flag anchored_;
  SessionClock clock_;
  std::optional<std::int64_t> last_view_stamp_ns_;  // publish_view's

  // The latest lookup (worker -> frame thread), in the map's frame.
  mutable std::mutex slot_mutex_;
  std::optional<RobotPose> slot_;

  // Views to publish (frame thread -> worker); both vectors keep kViewQueue's capacity.
  std::mutex queue_mutex_;
  std::condition_variable queue_wake_;
  std::vector<ViewItem> queue_;
  std::vector<ViewItem> batch_;  // the worker's
  bool stop_ = false;

  std::mutex message_mutex_;
  std::deque<std::string> messages_;

  // The worker's.
  Presence base_presence_;
  Presence tool_presence_;

  // Stats.
  mutable std::mutex histogram_mutex_;
  DurationHistogram lookup_us_;
  std::atomic<std::uint64_t> lookups_{0}, lookup_failures_{0}, tool_failures_{0}, tool_mismatches_{0};
  std::atomic<std::uint64_t> observes_{0}, views_queued_{0}, views_published_{0}, views_dropped_{0}, views_repeated_{0};
  double connect_ms_ = 0.0;
  std::atomic<double> worst_observe_us_{0.0}, worst_publish_view_us_{0.0};

  std::thread worker_;
};

RosNodeSettings settings_for(const RobotParams& params) {
  RosNodeSettings s;
  s.map_frame = params.map_frame;
  s.view_frame = params.view_frame;
  s.eye_frame = params.view_frame + "_eye";
  s.view_topic = params.view_topic;
  s.queue = kViewQueue;
  return s;
}

RosRobotLink::RosRobotLink(const RobotParams& params, MapAxes axes)
    : params_(params),
      axes_(axes),
      node_(std::make_unique<RosNode>(settings_for(params))),
      base_presence_(params.map_frame + " -> " + params.base_frame),
      tool_presence_(params.map_frame + " -> " + params.tool_frame) {
  connect_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - started_).count();
  started_ = Clock::now();  // the start's grace counts from here
  queue_.reserve(kViewQueue);
  batch_.reserve(kViewQueue);
  worker_ = std::thread([this] { run(); });
}

RosRobotLink::~RosRobotLink() {
  {
    const std::lock_guard lock(queue_mutex_);
    stop_ = true;
  }
  queue_wake_.notify_one();
  worker_.join();  // it publishes every view still queued first
  // roscpp writes them to the subscribers' sockets on its own thread.
  if (views_published_.load() > 0) std::this_thread::sleep_for(kLinger);
  node_.reset();  // ros::shutdown()
  g_link_alive = false;
}

void RosRobotLink::anchor(std::int64_t session_ns) {
  std::call_once(anchored_, [&] { clock_.anchor(node_->now_ns(), session_ns); });
}

std::optional<RobotObservation> RosRobotLink::observe(std::int64_t session_ns) {
  const auto start = Clock::now();
  anchor(session_ns);
  std::optional<RobotPose> in_map;
  {
    const std::lock_guard lock(slot_mutex_);
    in_map = slot_;
  }
  std::optional<RobotObservation> seen;
  if (in_map) {
    seen.emplace();
    seen->pose = robot_to_world(*in_map, axes_);
    seen->age_s = age_s(clock_.ros_ns(session_ns), in_map->stamp_ns);
    seen->stale = seen->age_s * 1e3 > params_.stale_ms;
  }
  observes_.fetch_add(1, std::memory_order_relaxed);
  raise_to(worst_observe_us_, micros_since(start));
  return seen;
}

void RosRobotLink::publish_view(std::int64_t session_ns, const Pose& view, const Pose* head) {
  const auto start = Clock::now();
  anchor(session_ns);
  ViewItem item;
  item.stamp_ns = clock_.ros_ns(session_ns);
  item.view = view;
  if (head) {
    item.has_head = true;
    item.head = *head;
  }
  // A second view of one stamp: tf2 would refuse its TF (and every listener warn of it).
  if (last_view_stamp_ns_ && *last_view_stamp_ns_ == item.stamp_ns) {
    views_repeated_.fetch_add(1, std::memory_order_relaxed);
    raise_to(worst_publish_view_us_, micros_since(start));
    return;
  }
  last_view_stamp_ns_ = item.stamp_ns;
  bool queued = false;
  {
    const std::lock_guard lock(queue_mutex_);
    if (queue_.size() < kViewQueue) {
      queue_.push_back(item);
      queued = true;
    }
  }
  if (queued) {
    views_queued_.fetch_add(1, std::memory_order_relaxed);
    queue_wake_.notify_one();
  } else {
    views_dropped_.fetch_add(1, std::memory_order_relaxed);
  }
  raise_to(worst_publish_view_us_, micros_since(start));
}

std::string RosRobotLink::take_message() {
  const std::lock_guard lock(message_mutex_);
  if (messages_.empty()) return {};
  std::string line = std::move(messages_.front());
  messages_.pop_front();
  return line;
}

void RosRobotLink::say(std::string line) {
  if (line.empty()) return;
  const std::lock_guard lock(message_mutex_);
  if (messages_.size() < kMaxMessages) messages_.push_back(std::move(line));
}

void RosRobotLink::run() {
  auto next_lookup = Clock::now();
  for (;;) {
    bool stopping = false;
    {
      std::unique_lock lock(queue_mutex_);
      queue_wake_.wait_until(lock, next_lookup, [this] { return stop_ || !queue_.empty(); });
      batch_.swap(queue_);
      stopping = stop_;
    }
    for (const ViewItem& item : batch_) publish(item);
    batch_.clear();
    if (stopping) return;
    const auto now = Clock::now();
    if (now >= next_lookup) {
      lookup_round();
      next_lookup += kLookupPeriod;
      if (next_lookup <= now) next_lookup = now + kLookupPeriod;
    }
  }
}

// The base at the latest time tf2 has and the tool at the base's stamp. Where
// the tool is not there at that stamp (its transform of it not in yet, or a
// tool published more slowly), the pair at the tool's latest stamp when that is
// at most kConsistentToolNs older, else the latest of each (counted).
std::optional<RobotPose> RosRobotLink::look_up(bool& tool_missing, std::string& base_error, std::string& tool_error) {
  StampedTransform base, tool;
  if (!node_->lookup(params_.map_frame, params_.base_frame, 0, base, base_error)) return std::nullopt;
  RobotPose pose;
  pose.stamp_ns = base.stamp_ns;
  pose.base = pose_of(base.transform);
  if (params_.tool_frame.empty()) return pose;
  std::string ignored;
  if (node_->lookup(params_.map_frame, params_.tool_frame, base.stamp_ns, tool, ignored)) {
    pose.tool = pose_of(tool.transform);
    return pose;
  }
  if (!node_->lookup(params_.map_frame, params_.tool_frame, 0, tool, tool_error)) {
    tool_missing = true;
    return pose;
  }
  pose.tool = pose_of(tool.transform);
  StampedTransform older;
  if (base.stamp_ns - tool.stamp_ns <= kConsistentToolNs &&
      node_->lookup(params_.map_frame, params_.base_frame, tool.stamp_ns, older, ignored)) {
    pose.stamp_ns = older.stamp_ns;
    pose.base = pose_of(older.transform);
  } else {
    tool_mismatches_.fetch_add(1, std::memory_order_relaxed);
  }
  return pose;
}

void RosRobotLink::lookup_round() {
  const auto start = Clock::now();
  bool tool_missing = false;
  std::string base_error, tool_error;
  const std::optional<RobotPose> found = look_up(tool_missing, base_error, tool_error);
  {
    const std::lock_guard lock(slot_mutex_);
    slot_ = found;
  }
  const double us = micros_since(start);
  {
    const std::lock_guard lock(histogram_mutex_);
    lookup_us_.add(us);
  }
  lookups_.fetch_add(1, std::memory_order_relaxed);
  const bool grace_over = Clock::now() - started_ >= kStartGrace;
  if (!found) {
    lookup_failures_.fetch_add(1, std::memory_order_relaxed);
    say(base_presence_.failed(base_error, grace_over, "the robot is not drawn"));
    return;
  }
  say(base_presence_.found());
  if (params_.tool_frame.empty()) return;
  if (tool_missing) {
    tool_failures_.fetch_add(1, std::memory_order_relaxed);
    say(tool_presence_.failed(tool_error, grace_over, "the tool is not drawn"));
  } else {
    say(tool_presence_.found());
  }
}

void RosRobotLink::publish(const ViewItem& item) {
  const RigidTransform map_from_view = rigid_of(view_in_map(item.view, axes_));
  const RigidTransform view_from_eye = rigid_of(item.head);
  node_->publish_view(item.stamp_ns, map_from_view, item.has_head ? &view_from_eye : nullptr);
  views_published_.fetch_add(1, std::memory_order_relaxed);
}

RosRobotLinkStats RosRobotLink::stats() const {
  RosRobotLinkStats s;
  s.lookups = lookups_.load();
  s.lookup_failures = lookup_failures_.load();
  s.tool_failures = tool_failures_.load();
  s.tool_stamp_mismatches = tool_mismatches_.load();
  {
    const std::lock_guard lock(histogram_mutex_);
    s.median_lookup_us = lookup_us_.median_us();
    s.worst_lookup_us = lookup_us_.worst_us();
  }
  s.observes = observes_.load();
  s.worst_observe_us = worst_observe_us_.load();
  s.worst_publish_view_us = worst_publish_view_us_.load();
  s.views_queued = views_queued_.load();
  s.views_published = views_published_.load();
  s.views_dropped = views_dropped_.load();
  s.views_repeated = views_repeated_.load();
  s.connect_ms = connect_ms_;
  return s;
}

}  // namespace

std::unique_ptr<RobotLink> make_ros_robot_link(const RobotParams& params, MapAxes axes) {
  validate(params);
  if (g_link_alive.exchange(true)) {
    throw std::runtime_error("robot: a ROS link already exists in this process (roscpp runs one node per process)");
  }
  try {
    return std::make_unique<RosRobotLink>(params, axes);
  } catch (...) {
    g_link_alive = false;
    throw;
  }
}

nlohmann::json RosRobotLink::costs() const {
  const RosRobotLinkStats s = stats();
  return {{"lookups", s.lookups},
          {"lookup_failures", s.lookup_failures},
          {"tool_failures", s.tool_failures},
          {"tool_stamp_mismatches", s.tool_stamp_mismatches},
          {"median_lookup_us", s.median_lookup_us},
          {"worst_lookup_us", s.worst_lookup_us},
          {"observes", s.observes},
          {"worst_observe_us", s.worst_observe_us},
          {"worst_publish_view_us", s.worst_publish_view_us},
          {"views_queued", s.views_queued},
          {"views_published", s.views_published},
          {"views_dropped", s.views_dropped},
          {"views_repeated", s.views_repeated},
          {"connect_ms", s.connect_ms}};
}

std::optional<RosRobotLinkStats> stats_of(const RobotLink& link) {
  const auto* ros_link = dynamic_cast<const RosRobotLink*>(&link);
  if (!ros_link) return std::nullopt;
  return ros_link->stats();
}

}  // namespace handloco::ros
