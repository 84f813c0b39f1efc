#include "ros_node.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <ros/master.h>
#include <ros/names.h>
#include <ros/ros.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "master_probe.hpp"

namespace handloco::ros {
namespace {

::ros::Time time_of(std::int64_t ns) {
  ::ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(std::max<std::int64_t>(0, ns)));
  return t;
}

std::int64_t nanoseconds_of(const ::ros::Time& t) { return static_cast<std::int64_t>(t.toNSec()); }

RigidTransform rigid_of(const geometry_msgs::Transform& t) {
  RigidTransform r;
  r.translation = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  r.rotation = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z).normalized();
  return r;
}

geometry_msgs::Transform transform_of(const RigidTransform& r) {
  geometry_msgs::Transform t;
  t.translation.x = r.translation.x();
  t.translation.y = r.translation.y();
  t.translation.z = r.translation.z();
  t.rotation.x = r.rotation.x();
  t.rotation.y = r.rotation.y();
  t.rotation.z = r.rotation.z();
  t.rotation.w = r.rotation.w();
  return t;
}

// How many nodes the master lists as subscribers of `topic` (resolved).
int registered_subscribers(XmlRpc::XmlRpcValue& payload, const std::string& topic) {
  using V = XmlRpc::XmlRpcValue;
  if (payload.getType() != V::TypeArray || payload.size() < 2 || payload[1].getType() != V::TypeArray) return 0;
  V& subscribers = payload[1];
  for (int i = 0; i < subscribers.size(); ++i) {
    V& entry = subscribers[i];
    if (entry.getType() != V::TypeArray || entry.size() < 2) continue;
    if (entry[0].getType() != V::TypeString || entry[1].getType() != V::TypeArray) continue;
    if (static_cast<std::string&>(entry[0]) == topic) return entry[1].size();
  }
  return 0;
}

}  // namespace

struct RosNode::Impl {
  RosNodeSettings settings;
  std::unique_ptr<::ros::NodeHandle> node;
  std::unique_ptr<::ros::AsyncSpinner> spinner;  // the global queue: /clock, the buffer's ~tf2_frames service
  std::unique_ptr<tf2_ros::Buffer> buffer;
  std::unique_ptr<tf2_ros::TransformListener> listener;
  ::ros::Publisher tf_publisher;
  ::ros::Publisher pose_publisher;
  tf2_msgs::TFMessage tf_message;
  geometry_msgs::PoseStamped pose_message;

  // The nodes the master lists as subscribers of the view's topic and /tf now:
  // wait (bounded) until they are connected, so that they miss no view.
  void wait_for_subscribers() {
    XmlRpc::XmlRpcValue args, result, payload;
    args[0] = ::ros::this_node::getName();
    if (!::ros::master::execute("getSystemState", args, result, payload, false)) return;
    const int want_view = registered_subscribers(payload, ::ros::names::resolve(settings.view_topic));
    const int want_tf = registered_subscribers(payload, "/tf");
    const auto deadline = std::chrono::steady_clock::now() + settings.subscriber_wait;
    while (std::chrono::steady_clock::now() < deadline &&
           (static_cast<int>(pose_publisher.getNumSubscribers()) < want_view ||
            static_cast<int>(tf_publisher.getNumSubscribers()) < want_tf)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
};

RosNode::RosNode(RosNodeSettings settings) : impl_(std::make_unique<Impl>()) {
  impl_->settings = std::move(settings);
  const RosNodeSettings& s = impl_->settings;
  ::ros::init(::ros::M_string{}, "handloco", ::ros::init_options::AnonymousName | ::ros::init_options::NoSigintHandler);
  const std::string uri = ::ros::master::getURI();
  // roscpp's own calls to the master wait as long as a connection attempt takes: probe first.
  const std::string why = probe_tcp(::ros::master::getHost(), static_cast<int>(::ros::master::getPort()), s.master_timeout);
  if (!why.empty()) {
    throw std::runtime_error("robot: no ROS master at " + uri + " (" + why +
                             "): start roscore there, or set ROS_MASTER_URI to the robot's master");
  }
  ::ros::master::setRetryTimeout(::ros::WallDuration(std::chrono::duration<double>(s.master_timeout).count()));
  if (!::ros::master::check()) {
    throw std::runtime_error("robot: " + uri + " accepts connections but does not answer as a ROS master");
  }
  impl_->node = std::make_unique<::ros::NodeHandle>();
  impl_->spinner = std::make_unique<::ros::AsyncSpinner>(1);
  impl_->spinner->start();
  impl_->buffer = std::make_unique<tf2_ros::Buffer>();
  impl_->listener = std::make_unique<tf2_ros::TransformListener>(*impl_->buffer, true);  // its own spinner thread
  const auto queue = static_cast<std::uint32_t>(s.queue);
  impl_->tf_publisher = impl_->node->advertise<tf2_msgs::TFMessage>("/tf", queue);
  impl_->pose_publisher = impl_->node->advertise<geometry_msgs::PoseStamped>(s.view_topic, queue);
  impl_->tf_message.transforms.reserve(2);
  impl_->wait_for_subscribers();
}

RosNode::~RosNode() {
  if (impl_->node) {
    impl_->spinner->stop();
    impl_->tf_publisher.shutdown();
    impl_->pose_publisher.shutdown();
    impl_->listener.reset();
    impl_->buffer.reset();
    impl_->node.reset();
  }
  ::ros::shutdown();
}

std::int64_t RosNode::now_ns() const { return nanoseconds_of(::ros::Time::now()); }

bool RosNode::lookup(const std::string& parent, const std::string& child, std::int64_t stamp_ns, StampedTransform& out,
                     std::string& error) const {
  try {
    // BufferCore's lookup: no timeout, so no wait.
    const geometry_msgs::TransformStamped t =
        impl_->buffer->lookupTransform(parent, child, stamp_ns == 0 ? ::ros::Time(0) : time_of(stamp_ns));
    out.stamp_ns = nanoseconds_of(t.header.stamp);
    out.transform = rigid_of(t.transform);
    return true;
  } catch (const tf2::TransformException& e) {
    error = e.what();
    return false;
  }
}

void RosNode::publish_view(std::int64_t stamp_ns, const RigidTransform& map_from_view, const RigidTransform* view_from_eye) {
  const RosNodeSettings& s = impl_->settings;
  const ::ros::Time stamp = time_of(stamp_ns);
  auto& transforms = impl_->tf_message.transforms;
  transforms.resize(view_from_eye ? 2 : 1);
  transforms[0].header.stamp = stamp;
  transforms[0].header.frame_id = s.map_frame;
  transforms[0].child_frame_id = s.view_frame;
  transforms[0].transform = transform_of(map_from_view);
  if (view_from_eye) {
    transforms[1].header.stamp = stamp;
    transforms[1].header.frame_id = s.view_frame;
    transforms[1].child_frame_id = s.eye_frame;
    transforms[1].transform = transform_of(*view_from_eye);
  }
  impl_->tf_publisher.publish(impl_->tf_message);
  geometry_msgs::PoseStamped& pose = impl_->pose_message;
  pose.header.stamp = stamp;
  pose.header.frame_id = s.map_frame;
  pose.pose.position.x = map_from_view.translation.x();
  pose.pose.position.y = map_from_view.translation.y();
  pose.pose.position.z = map_from_view.translation.z();
  pose.pose.orientation.x = map_from_view.rotation.x();
  pose.pose.orientation.y = map_from_view.rotation.y();
  pose.pose.orientation.z = map_from_view.rotation.z();
  pose.pose.orientation.w = map_from_view.rotation.w();
  impl_->pose_publisher.publish(pose);
}

}  // namespace handloco::ros
