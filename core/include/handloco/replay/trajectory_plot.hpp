#pragma once
// A replay's trajectory as a picture: the viewpoint's path seen from above,
// its position and its turn over time, and the locomotion mode over time, each
// coloured by mode. `handloco replay --plot` draws it from trajectory.csv.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/pipe/locomotion.hpp"
#include "handloco/io/png.hpp"

namespace handloco {

struct TrajectorySample {
  std::int64_t t_ns = 0;
  Mode mode = Mode::Fixed;
  Pose view;
};

// Reads a trajectory.csv as TrajectoryWriter writes it (kTrajectoryHeader).
// Throws InputError (file:line: what) for a different header, a short row, a
// number that does not parse or an unknown mode.
std::vector<TrajectorySample> read_trajectory(const std::filesystem::path& path);

// Mode colours shared by every picture of the project: fixed grey,
// translation blue, rotation orange.
Rgb mode_color(Mode mode);

// Four panels stacked: the path from above (x right, -z up: "forward" is up),
// position x/y/z against time, the view's turn from its first orientation
// (degrees) against time, and the mode against time. Throws
// std::invalid_argument for fewer than two samples.
RgbImage render_trajectory_plot(const std::vector<TrajectorySample>& samples, const std::string& title);

}  // namespace handloco
