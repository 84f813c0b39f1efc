#pragma once
// The roscpp side of the link (ros_robot_link.cpp): ros::init, the master, the
// tf2 buffer and its listener, the view's publishers. Its .cpp is compiled as
// C++17: Debian's generated message headers name std::allocator<void>::rebind,
// which C++20 removed. This header holds no ROS type, so the C++20 code around
// it includes it.

#include <Eigen/Geometry>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace handloco::ros {

struct RigidTransform {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

struct StampedTransform {
  std::int64_t stamp_ns = 0;  // ROS time
  RigidTransform transform;   // parent-from-child
};

struct RosNodeSettings {
  std::string map_frame, view_frame, eye_frame, view_topic;
  std::size_t queue = 1024;                              // the publishers' outgoing queues
  std::chrono::milliseconds master_timeout{2000};        // the probe, and roscpp's retries
  std::chrono::milliseconds subscriber_wait{1500};       // for subscribers registered at the start
};

class RosNode {
 public:
  // ros::init (anonymous "handloco", no SIGINT handler), the master checked,
  // the node started. Throws std::runtime_error when no master answers.
  explicit RosNode(RosNodeSettings settings);
  ~RosNode();  // ros::shutdown()
  RosNode(const RosNode&) = delete;
  RosNode& operator=(const RosNode&) = delete;

  std::int64_t now_ns() const;  // ros::Time::now()
  // parent-from-child at stamp_ns (0: the latest tf2 has), never waiting;
  // false with tf2's reason in `error`.
  bool lookup(const std::string& parent, const std::string& child, std::int64_t stamp_ns, StampedTransform& out,
              std::string& error) const;
  // TF map -> view (and view -> eye where given) in one message, and the PoseStamped of map -> view.
  void publish_view(std::int64_t stamp_ns, const RigidTransform& map_from_view, const RigidTransform* view_from_eye);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace handloco::ros
