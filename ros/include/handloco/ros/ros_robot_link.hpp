#pragma once
// The robot from ROS 1 (`--robot ros`, docs/robot.md): its pose from tf2, the
// operator's view back to the robot's stack. Built where Debian's ROS is found
// (HANDLOCO_WITH_ROS, target handloco_ros); no ROS header is included here, so
// the app that links it needs none of ROS's include folders.
//
// One worker thread does all the ROS work; the frame thread only copies.
//
// In. At about 200 Hz the worker looks up map_frame -> base_frame (and
// map_frame -> tool_frame where one is named) at the latest time tf2 has
// (ros::Time(0)), never waiting, and keeps {stamp, base, tool} in a slot. The
// tool is looked up at the base's stamp; where tf2 does not have it there (its
// transform of that stamp not in yet, or a tool published more slowly), the
// pair is taken at the tool's latest stamp when that is at most 0.1 s older
// (the base looked up there), else the latest of each (counted:
// tool_stamp_mismatches; the pose's stamp is the base's). observe() copies the slot
// under a mutex held for the copy alone and turns it into the world (map.axes,
// robot_to_world). While lookups fail the slot is empty: observe() says
// nullopt ("not drawn"), and take_message() says so once per absence, and once
// when the transform is back. A publisher that stalls leaves tf2 its last
// transform: the pose stays, its age grows, and it turns stale after
// robot.stale_ms.
//
// Time. The first observe() or publish_view() anchors the session clock to
// ROS time: anchor = ros::Time::now() - session_ns; a frame's ROS time is then
// anchor + session_ns. A pose's age is that minus its stamp (never below 0).
//
// Out. publish_view() queues the view (bounded, 1024; a full queue drops the
// view and counts it; a view of the same stamp as the one before is not published either,
// as tf2 takes one transform per stamp); the worker publishes each, all stamped anchor + session_ns:
//   - TF map_frame -> view_frame: map-from-tracking, i.e. the view
//     (world-from-tracking) with map-from-world in front
//     (view_in_map(view, axes), view_frames.hpp). view_frame IS the tracking
//     space (OpenXR's stage: +Y up, as the headset's runtime lays it out), placed in
//     the map where the operator's view has put it;
//   - geometry_msgs/PoseStamped on view_topic, header.frame_id = map_frame: the same pose;
//   - with a head: TF view_frame -> view_frame + "_eye": the head pose in
//     tracking space as it is (tracking-from-head). So map -> view_frame ->
//     view_frame_eye composes to map-from-head: where the operator's eye is in
//     the robot's map, its axes OpenXR's view axes (-Z forward, +Y up).
// Subscribers registered with the master when the link starts (within 1.5 s)
// are waited for, so they get the views from the first one on; the destructor
// publishes every view still queued and lingers 0.25 s so that they go out.
//
// One link at a time per process (roscpp is process-wide): ros::init with an
// anonymous name ("handloco_" + its start time) and no SIGINT handler (the app
// handles it), a one-thread spinner for roscpp's global queue (/clock where
// /use_sim_time is set: then ROS time, the anchor's too, is the robot's sim
// clock), and ros::shutdown() in the destructor, which does not wait for a
// master that has gone. A missing transform is said only after the first second
// (the listener needs a moment to fill its buffer).

#include <cstdint>
#include <memory>
#include <optional>

#include "handloco/robot/robot_link.hpp"
#include "handloco/robot/robot_pose.hpp"

namespace handloco::ros {

// The link's costs so far (stats_of).
struct RosRobotLinkStats {
  std::uint64_t lookups = 0;          // lookup rounds on the worker (base, and the tool where one is named)
  std::uint64_t lookup_failures = 0;  // rounds whose base lookup failed
  std::uint64_t tool_failures = 0;    // rounds with a base whose tool lookup failed (no tool given)
  std::uint64_t tool_stamp_mismatches = 0;  // rounds whose tool is not of the base's stamp
  double median_lookup_us = 0.0;      // one round's wall time on the worker (1 µs bins)
  double worst_lookup_us = 0.0;
  std::uint64_t observes = 0;         // observe() calls
  double worst_observe_us = 0.0;      // the longest observe() on the frame thread
  double worst_publish_view_us = 0.0; // the longest publish_view() on the frame thread (queueing only)
  std::uint64_t views_queued = 0;
  std::uint64_t views_published = 0;  // each: a TF message (view, eye) and a PoseStamped
  std::uint64_t views_dropped = 0;    // the queue was full
  std::uint64_t views_repeated = 0;   // not published: the stamp of the view before (tf2 takes one per stamp)
  double connect_ms = 0.0;            // make_ros_robot_link: the master, the node, waiting for subscribers
};

// Connects to the master at $ROS_MASTER_URI (or the __master remapping) and
// starts the worker. Throws std::runtime_error, naming the URI, when no master
// answers there within about 2 s, or when a link already exists in this
// process; std::invalid_argument for bad params (validate(RobotParams)).
std::unique_ptr<RobotLink> make_ros_robot_link(const RobotParams& params, MapAxes axes);

// The stats of a link make_ros_robot_link made; nullopt for any other RobotLink.
std::optional<RosRobotLinkStats> stats_of(const RobotLink& link);

}  // namespace handloco::ros
