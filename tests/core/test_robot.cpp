// The robot in the map (robot_pose.hpp, robot_track.hpp, home's robot target):
// the trajectory file and each of its faults (file:line), the latest-sample
// rule and staleness, the map's axes, the view behind the robot, and the pipe
// gliding there bit for bit under the comfort caps (and not moving without a
// robot), the config keys.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/gesture_sequences.hpp"
#include "core/test_hands.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/pipe/pipeline.hpp"
#include "handloco/robot/robot_track.hpp"
#include "handloco/replay/robot_usage.hpp"

namespace handloco {
namespace {

constexpr double kHz = 90.0;
constexpr std::int64_t kMs = 1'000'000;

RobotTrack track_of(const std::string& text) {
  std::istringstream in(text);
  return RobotTrack::read(in, "robot.csv");
}

// The message a bad file gives (empty: it read).
std::string fault_of(const std::string& text) {
  try {
    track_of(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

Eigen::Quaterniond yaw_about(const Eigen::Vector3d& axis, double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, axis));
}

TEST(RobotTrack, ReadsBaseAndToolAndSeesTheLatestSampleAtOrBeforeAFrame) {
  const RobotTrack track = track_of(
      "# a comment\n"
      "t_s,x,y,z,qx,qy,qz,qw,tool_x,tool_y,tool_z,tool_qx,tool_qy,tool_qz,tool_qw\n"
      "0.5,1,2,0,0,0,0,1,1.5,2,0.4,0,0,0,1\n"
      "1.0,1.25,2,0,0,0,0.7071068,0.7071068,1.75,2,0.4,0,0,0,1\n");
  ASSERT_EQ(track.samples().size(), 2u);
  EXPECT_TRUE(track.has_tool());
  EXPECT_EQ(track.at(499 * kMs), nullptr);  // before the first sample: no robot
  ASSERT_NE(track.at(500 * kMs), nullptr);
  EXPECT_EQ(track.at(500 * kMs)->stamp_ns, 500 * kMs);
  EXPECT_EQ(track.at(999 * kMs)->stamp_ns, 500 * kMs);  // held, not interpolated
  EXPECT_EQ(track.at(5000 * kMs)->stamp_ns, 1000 * kMs);
  EXPECT_DOUBLE_EQ(track.at(1000 * kMs)->base.position.x(), 1.25);
  EXPECT_NEAR(track.at(1000 * kMs)->base.orientation.norm(), 1.0, 1e-15);  // normalised
  ASSERT_TRUE(track.at(1000 * kMs)->tool.has_value());
  EXPECT_DOUBLE_EQ(track.at(1000 * kMs)->tool->position.z(), 0.4);

  const RobotTrack base_only = track_of("t_s,x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,0,1\n");
  EXPECT_FALSE(base_only.has_tool());
  EXPECT_FALSE(base_only.at(0)->tool.has_value());
}

TEST(RobotTrack, EachFaultNamesTheFileTheLineAndWhatIsWrong) {
  const std::string header = "t_s,x,y,z,qx,qy,qz,qw\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "robot.csv: no header line"},
      {header, "robot.csv: no samples after the header"},
      {"t,x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,0,1\n", "robot.csv:1: header column 1 is"},
      {"t_s,x,y,z\n", "robot.csv:1: header has 4 columns, expected 8 or 15"},
      {header + "0,0,0,0,0,0,0,1\n0.1,0,0\n", "robot.csv:3: row has 3 fields, expected 8"},
      {header + "0,0,zero,0,0,0,0,1\n", "robot.csv:2: column y: `zero` is not a finite number"},
      {header + "0,0,0,nan,0,0,0,1\n", "robot.csv:2: column z: `nan` is not a finite number"},
      {header + "0,0,0,0,0,0,0,2\n", "robot.csv:2: column qx..: the quaternion's length is 2"},
      {header + "0.2,0,0,0,0,0,0,1\n0.2,0,0,0,0,0,0,1\n", "robot.csv:3: column t_s: `0.2` does not come after"},
      {header + "-1,0,0,0,0,0,0,1\n", "robot.csv:2: column t_s: `-1` is not a time >= 0"},
      {header + "0,0,0,0,0,0,0,1", "robot.csv:2: the last line ends without a line end"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = fault_of(text);
    EXPECT_NE(message.find(expected), std::string::npos) << "file:\n" << text << "\ngave: " << message;
  }
}

TEST(RobotTrackLink, AgesAndStalesByTheSampleTimeAndTurnsAZUpMapIntoTheWorld) {
  // A z-up (ROS) map: the robot 2 m along the map's x (forward), facing its y (left).
  std::vector<RobotPose> samples(1);
  samples[0].stamp_ns = 1000 * kMs;
  samples[0].base = Pose{Eigen::Vector3d(2.0, 1.0, 0.5), yaw_about(Eigen::Vector3d::UnitZ(), 90.0)};
  RobotTrackLink link(RobotTrack::from_samples(samples, false), "robot.csv", MapAxes::ZUp, 500.0);
  EXPECT_FALSE(link.observe(999 * kMs).has_value());
  const auto fresh = link.observe(1400 * kMs);
  ASSERT_TRUE(fresh.has_value());
  EXPECT_NEAR(fresh->age_s, 0.4, 1e-12);
  EXPECT_FALSE(fresh->stale);
  EXPECT_TRUE(link.observe(1501 * kMs)->stale);
  // World: map x (forward) is −Z, map y (left) is −X, map z (up) is +Y.
  EXPECT_LT((fresh->pose.base.position - Eigen::Vector3d(-1.0, 0.5, -2.0)).norm(), 1e-12);
  // Facing the map's left: the world's −X, laid flat.
  const auto heading = robot_heading(fresh->pose.base);
  ASSERT_TRUE(heading.has_value());
  EXPECT_LT((*heading - Eigen::Vector3d(-1.0, 0.0, 0.0)).norm(), 1e-12);
  // The base's own up (its z) is the world's up.
  EXPECT_LT((fresh->pose.base.orientation * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_EQ(link.name(), "file:robot.csv");
  // y_up: the poses are the world's as they are.
  RobotTrackLink same(RobotTrack::from_samples(samples, false), "robot.csv", MapAxes::YUp, 500.0);
  EXPECT_EQ(same.observe(1000 * kMs)->pose.base.position, samples[0].base.position);
}

TEST(ViewBehindRobot, PutsTheEyeBehindAndAboveLookingAlongTheHeadingLevel) {
  HomeParams params;
  params.robot_behind_m = 1.5;
  params.robot_above_m = 1.6;
  // A robot at (3, 0, −4) facing the world's −X (turned 180° about up), pitched a little: laid flat.
  const Pose base{Eigen::Vector3d(3.0, 0.0, -4.0),
                  yaw_about(Eigen::Vector3d::UnitY(), 180.0) * yaw_about(Eigen::Vector3d::UnitZ(), 10.0)};
  // A head turned 30° to the left and tilted down, off the tracking origin.
  const Pose head{Eigen::Vector3d(0.2, 1.7, 0.3),
                  yaw_about(Eigen::Vector3d::UnitY(), 30.0) * yaw_about(Eigen::Vector3d::UnitX(), -20.0)};
  for (const Pose* h : {&head, static_cast<const Pose*>(nullptr)}) {
    const std::optional<Pose> view = view_behind_robot(base, h, params);
    ASSERT_TRUE(view.has_value());
    const Eigen::Vector3d eye = view->orientation * (h ? h->position : Eigen::Vector3d::Zero()) + view->position;
    EXPECT_LT((eye - Eigen::Vector3d(3.0 + 1.5, 1.6, -4.0)).norm(), 1e-12);
    Eigen::Vector3d gaze = view->orientation * ((h ? h->orientation : Eigen::Quaterniond::Identity()) * -Eigen::Vector3d::UnitZ());
    gaze.y() = 0.0;
    EXPECT_LT((gaze.normalized() - Eigen::Vector3d(-1.0, 0.0, 0.0)).norm(), 1e-12);
    // Level: the view turns about up only.
    EXPECT_LT((view->orientation * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  }
  // A base pointing straight up has no heading.
  const Pose upright{Eigen::Vector3d::Zero(), yaw_about(Eigen::Vector3d::UnitZ(), 90.0)};
  EXPECT_FALSE(view_behind_robot(upright, nullptr, params).has_value());
}

// ---- home to the robot in the pipe (stick hands, the hand-built model)

struct Beat {
  bool fist;
  double ms;
  double travel_m = 0.0;
};

// The double fist after a working fist that carried the view away (as test_home's).
const std::vector<Beat> kAwayThenHome = {{false, 300}, {true, 1500, 0.3}, {false, 500}, {true, 250},
                                         {false, 150},  {true, 250},       {false, 9000}};

std::vector<StepResult> run_with_robot(Pipeline& pipeline, const RobotObservation* robot) {
  const Pose head = test::pose_at({0.1, 1.6, 0.2}, yaw_about(Eigen::Vector3d::UnitY(), 20.0));
  std::vector<StepResult> steps;
  double t_ms = 0.0, z = -0.3;
  for (const Beat& b : kAwayThenHome) {
    const int frames = static_cast<int>(std::lround(b.ms * kHz / 1000.0));
    for (int i = 0; i < frames; ++i) {
      const Pose wrist = test::pose_at({0.1, 1.2, z - b.travel_m * i / frames});
      const HandFrame hand = test::stick_hand(b.fist ? test::StickPose::Fist : test::StickPose::Flat, wrist,
                                              static_cast<std::int64_t>(t_ms * kMs));
      StepInput input;
      input.right.frame = &hand;
      input.head = &head;
      input.robot = robot;
      steps.push_back(pipeline.step(input));
      t_ms += 1000.0 / kHz;
    }
    z -= b.travel_m;
  }
  return steps;
}

PipelineParams robot_home_config() {
  PipelineParams p = test::hand_built_config();
  p.home.min_median_fist_probability = 0.75;  // the stick fist's p is 0.79 at most (test_hands.hpp)
  p.home.target = HomeTarget::Robot;
  p.comfort.enabled = true;
  return p;
}

TEST(HomeToRobot, TheGlideEndsBitForBitBehindTheRobotUnderTheComfortCaps) {
  RobotObservation robot;
  robot.pose.base = Pose{Eigen::Vector3d(1.5, 0.0, -2.5), yaw_about(Eigen::Vector3d::UnitY(), -60.0)};
  robot.age_s = 0.02;
  const PipelineParams params = robot_home_config();
  Pipeline pipeline(test::hand_built_model(), "hand-built", params);
  const std::vector<StepResult> steps = run_with_robot(pipeline, &robot);
  std::size_t fired = 0;
  while (fired < steps.size() && !steps[fired].homed) ++fired;
  ASSERT_LT(fired, steps.size()) << "the double fist did not fire";
  // The head as the pipe uses it: its quaternion's coefficients divided by their norm.
  Pose head = test::pose_at({0.1, 1.6, 0.2}, yaw_about(Eigen::Vector3d::UnitY(), 20.0));
  head.orientation.coeffs() /= head.orientation.norm();
  const std::optional<Pose> behind = view_behind_robot(robot.pose.base, &head, params.home);
  ASSERT_TRUE(behind.has_value());
  const std::optional<Pose> target = checked_view(*behind);  // as the pipe shows a view
  const Pose& end = steps.back().view;
  EXPECT_FALSE(steps.back().homing);
  EXPECT_EQ(end.position, target->position);  // bit for bit
  EXPECT_EQ(end.orientation.coeffs(), target->orientation.coeffs());
  // The eye: 1.5 m behind and 1.6 m above the base, along its heading.
  const Eigen::Vector3d eye = end.orientation * head.position + end.position;
  const Eigen::Vector3d heading = *robot_heading(robot.pose.base);
  EXPECT_LT((eye - (robot.pose.base.position - 1.5 * heading + 1.6 * Eigen::Vector3d::UnitY())).norm(), 1e-9);

  for (std::size_t i = fired; i < steps.size(); ++i) {
    EXPECT_LE(steps[i].linear_speed_mps, params.comfort.max_linear_speed_mps + 1e-9) << i;
    EXPECT_FALSE(steps[i].comfort_limited) << i;
    ASSERT_TRUE(steps[i].robot.has_value());
    EXPECT_EQ(steps[i].robot->pose.base.position, robot.pose.base.position);  // carried for the outputs
  }
  RobotUsage usage("test");
  for (const StepResult& s : steps) usage.add(s);
  EXPECT_EQ(usage.summary()["homes"], 1);
  EXPECT_EQ(usage.summary()["frames_with_pose"], static_cast<std::int64_t>(steps.size()));
}

TEST(HomeToRobot, WithoutARobotTheGestureMovesNothingAndSaysSo) {
  Pipeline pipeline(test::hand_built_model(), "hand-built", robot_home_config());
  const std::vector<StepResult> steps = run_with_robot(pipeline, nullptr);
  int missed = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_FALSE(steps[i].homed) << i;
    EXPECT_FALSE(steps[i].homing) << i;
    EXPECT_FALSE(steps[i].robot.has_value()) << i;
    if (steps[i].home_missed_robot) {
      ++missed;
      at = i;
    }
  }
  ASSERT_EQ(missed, 1);
  // From the missed gesture on, the view stays where the working fist left it.
  for (std::size_t i = at; i < steps.size(); ++i) {
    EXPECT_EQ(steps[i].view.position, steps[at].view.position) << i;
  }
}

TEST(RobotConfig, KeysReadBackAndBadNamesAreRefused) {
  PipelineParams p = default_config();
  EXPECT_EQ(p.home.target, HomeTarget::View);
  EXPECT_EQ(p.map_axes, MapAxes::YUp);
  p.home.target = HomeTarget::Robot;
  p.home.robot_behind_m = 2.5;
  p.map_axes = MapAxes::ZUp;
  p.robot.tool_frame = "tool0";
  p.robot.view_topic = "/operator/view";
  const PipelineParams back = parse_config(nlohmann::json::parse(config_to_json(p).dump()), "round.json");
  EXPECT_EQ(back.home.target, HomeTarget::Robot);
  EXPECT_EQ(back.home.robot_behind_m, 2.5);
  EXPECT_EQ(back.map_axes, MapAxes::ZUp);
  EXPECT_EQ(back.robot.tool_frame, "tool0");
  EXPECT_EQ(back.robot.view_topic, "/operator/view");
  EXPECT_EQ(back.robot.base_frame, "base_link");
  for (const auto& [text, expected] : std::vector<std::pair<std::string, std::string>>{
           {R"({"robot": {"base_frame": ""}})", "robot.base_frame: must be a ROS name"},
           {R"({"robot": {"map_frame": "my map"}})", "robot.map_frame: must be a ROS name"},
           {R"({"robot": {"stale_ms": 0}})", "robot.stale_ms"},
           {R"({"map": {"axes": "x_up"}})", "map.axes: must be one of \"y_up\", \"z_up\""},
           {R"({"locomotion": {"home": {"target": "dock"}}})", "locomotion.home.target: must be one of"}}) {
    try {
      parse_config(nlohmann::json::parse(text), "bad.json", text);
      ADD_FAILURE() << text << " was taken";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace handloco
