// handloco_ros without a ROS master (ros/include/handloco/ros): the link refuses to
// start, quickly, where no master answers; the frame arithmetic of what it publishes.
// The link with a master is ros.robot_link's (check_robot_link.sh).
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "handloco/robot/robot_track.hpp"
#include "handloco/ros/ros_robot_link.hpp"
#include "handloco/ros/view_frames.hpp"

namespace handloco {
namespace {

// A local TCP port nothing listens on (bound, then closed again).
int closed_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  EXPECT_GE(fd, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  socklen_t length = sizeof address;
  EXPECT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length), 0);
  ::close(fd);
  return ntohs(address.sin_port);
}

// How long make_ros_robot_link takes to refuse a master URI, and what it says.
// (roscpp reads ROS_MASTER_URI at its first init only: in one process all tests see the first.)
std::string refusal(const std::string& uri, double& seconds) {
  ::setenv("ROS_MASTER_URI", uri.c_str(), 1);
  RobotParams params;
  params.tool_frame = "tool0";
  const auto start = std::chrono::steady_clock::now();
  std::string what;
  try {
    const auto link = ros::make_ros_robot_link(params, MapAxes::ZUp);
    ADD_FAILURE() << "a link started with no master at " << uri;
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return what;
}

TEST(RosRobotLink, RefusesQuicklyWhereNoMasterListens) {
  const std::string uri = "http://127.0.0.1:" + std::to_string(closed_port()) + "/";
  double seconds = 0.0;
  const std::string what = refusal(uri, seconds);
  EXPECT_NE(what.find("robot: no ROS master at http://127.0.0.1:"), std::string::npos) << what;
  EXPECT_NE(what.find("roscore"), std::string::npos) << what;
  EXPECT_LT(seconds, 3.0);
}

TEST(RosRobotLink, GivesUpOnAnUnreachableMasterWithinItsTimeout) {
  // TEST-NET-1 (RFC 5737): never routed; the connection fails at once or times out.
  double seconds = 0.0;
  const std::string what = refusal("http://192.0.2.1:11311/", seconds);
  EXPECT_NE(what.find("robot: no ROS master at "), std::string::npos) << what;
  EXPECT_LT(seconds, 5.0);
}

TEST(RosRobotLink, RefusesBadParametersBeforeTouchingRos) {
  RobotParams params;
  params.base_frame.clear();
  EXPECT_THROW(ros::make_ros_robot_link(params, MapAxes::ZUp), std::invalid_argument);
}

TEST(RosRobotLink, StatsOnlyForItsOwnLinks) {
  const RobotTrackLink file(RobotTrack::from_samples({RobotPose{}}, false), "robot.csv", MapAxes::ZUp, 500.0);
  EXPECT_FALSE(ros::stats_of(file).has_value());
}

void expect_near(const Pose& a, const Pose& b) {
  EXPECT_LT((a.position - b.position).norm(), 1e-12);
  EXPECT_LT(1.0 - std::abs(a.orientation.dot(b.orientation)), 1e-12);
}

TEST(ViewFrames, TheViewInTheMapUndoesTheMapsAxes) {
  // z_up: world = (-y, z, -x) of the map; a view at the world's (-2, 3, -1) stands at the map's (1, 2, 3).
  Pose view;
  view.position = Eigen::Vector3d(-2.0, 3.0, -1.0);
  view.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()));  // a turn about the world's up
  const Pose in_map = ros::view_in_map(view, MapAxes::ZUp);
  EXPECT_LT((in_map.position - Eigen::Vector3d(1.0, 2.0, 3.0)).norm(), 1e-12);
  // The world's up is the map's +Z: the same turn about the map's z, after the axes' change.
  const Eigen::Quaterniond expected =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * world_from_map(MapAxes::ZUp).orientation.conjugate();
  EXPECT_LT(1.0 - std::abs(in_map.orientation.dot(expected)), 1e-12);
  // And back: the robot's map-to-world turns it into the view again.
  RobotPose robot;
  robot.base = in_map;
  expect_near(robot_to_world(robot, MapAxes::ZUp).base, view);
  // y_up: nothing changes.
  expect_near(ros::view_in_map(view, MapAxes::YUp), view);
}

TEST(ViewFrames, MapToViewToEyeIsTheEyeInTheMap) {
  Pose view;
  view.position = Eigen::Vector3d(0.5, 0.0, -3.0);
  view.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitY()));
  Pose head;  // tracking-from-head
  head.position = Eigen::Vector3d(0.1, 1.6, 0.2);
  head.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()));
  const Pose map_from_view = ros::view_in_map(view, MapAxes::ZUp);
  const Pose map_from_eye{map_from_view.position + map_from_view.orientation * head.position,
                          map_from_view.orientation * head.orientation};
  // The eye in the world (the view applied to the head), then in the map.
  const Pose world_from_eye{view.position + view.orientation * head.position, view.orientation * head.orientation};
  expect_near(map_from_eye, ros::view_in_map(world_from_eye, MapAxes::ZUp));
}

TEST(ViewFrames, TheSessionClockIsAnchoredOnce) {
  ros::SessionClock clock;
  EXPECT_FALSE(clock.anchored());
  clock.anchor(1'000'000'000'000, 250'000'000);
  clock.anchor(5'000'000'000'000, 0);  // later calls keep the first anchor
  EXPECT_TRUE(clock.anchored());
  EXPECT_EQ(clock.ros_ns(250'000'000), 1'000'000'000'000);
  EXPECT_EQ(clock.ros_ns(1'250'000'000), 1'001'000'000'000);
  EXPECT_DOUBLE_EQ(ros::age_s(1'001'000'000'000, 1'000'500'000'000), 0.5);
  EXPECT_EQ(ros::age_s(1'000'000'000'000, 1'000'000'000'001), 0.0);  // a stamp after the frame: age 0
}

}  // namespace
}  // namespace handloco
