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

}  // namespace

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& path, std::vector<std::string> class_names)
    : file_(path), class_names_(std::move(class_names)) {
  file_.stream() << kTrajectoryHeader << '\n';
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
  line_ += '\n';
  file_.stream() << line_;
}

}  // namespace handloco
