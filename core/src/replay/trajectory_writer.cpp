#include "handloco/replay/trajectory_writer.hpp"

#include <charconv>

namespace handloco {
namespace {

template <typename T>
void append_number(std::string& line, T value) {
  char buffer[32];
  // Shortest representation that reads back to the same value.
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  line.append(buffer, error == std::errc{} ? end : buffer);
}

void append_pose(std::string& line, const Pose* pose) {
  for (int i = 0; i < 7; ++i) {
    line += ',';
    if (!pose) continue;
    const double x = i < 3 ? pose->position[i] : pose->orientation.coeffs()[i - 3];  // coeffs: x y z w
    append_number(line, x);
  }
}

void append_robot(std::string& line, const std::optional<RobotObservation>& robot) {
  line += ',';
  if (robot) append_number(line, robot->pose.stamp_ns);
  line += ',';
  if (robot) append_number(line, robot->age_s);
  line += ',';
  if (robot) line += robot->stale ? '1' : '0';
  append_pose(line, robot ? &robot->pose.base : nullptr);
  append_pose(line, robot && robot->pose.tool ? &*robot->pose.tool : nullptr);
}

}  // namespace

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& path, std::vector<std::string> class_names,
                                   bool with_robot)
    : file_(path), class_names_(std::move(class_names)), with_robot_(with_robot) {
  file_.stream() << kTrajectoryHeader;
  if (with_robot_) file_.stream() << ',' << kTrajectoryRobotColumns;
  file_.stream() << '\n';
  line_.reserve(256);
}

void TrajectoryWriter::write(std::int64_t t_ns, Hand hand, const StepResult& step) {
  line_.clear();
  append_number(line_, t_ns);
  line_ += ',';
  line_ += hand_name(hand);
  line_ += ',';
  if (step.classified) line_ += class_names_[static_cast<std::size_t>(step.gesture)];
  for (float p : step.probabilities) {
    line_ += ',';
    if (step.classified) append_number(line_, p);
  }
  line_ += ',';
  line_ += mode_name(step.mode);
  const Pose& v = step.view;
  for (double x : {v.position.x(), v.position.y(), v.position.z(), v.orientation.x(), v.orientation.y(),
                   v.orientation.z(), v.orientation.w()}) {
    line_ += ',';
    append_number(line_, x);
  }
  line_ += step.collision_limited ? ",1" : ",0";
  line_ += step.homed ? ",1" : ",0";
  for (int axis = 0; axis < 3; ++axis) {
    line_ += ',';
    if (step.orbit_target) append_number(line_, (*step.orbit_target)[axis]);
  }
  line_ += step.teleported ? ",1" : ",0";
  line_ += step.ground_followed ? ",1" : ",0";
  if (with_robot_) append_robot(line_, step.robot);
  line_ += '\n';
  file_.stream() << line_;
}

}  // namespace handloco
