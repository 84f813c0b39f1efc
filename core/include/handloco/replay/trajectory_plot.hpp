#pragma once
// A replay's trajectory as a picture: the viewpoint's path seen from above,
// its position and its turn over time, and the locomotion mode over time, each
// coloured by mode, with the frames the view was held by the collision map and
// the home gestures marked. `handloco replay --plot` draws it from trajectory.csv.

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
  bool collision = false;  // the collision map or tether changed this frame's view
  bool home = false;       // the home gesture fired on this frame
  bool teleport = false;   // a teleport landed on this frame (a file from before the column: never)
};

// Reads a trajectory.csv as TrajectoryWriter writes it (kTrajectoryHeader).
// Throws InputError (file:line: what) for a header without a column it reads,
// a short row, a number that does not parse, an unknown mode or a collision /
// home flag other than 0 or 1. The teleport column is read where present.

std::vector<TrajectorySample> read_trajectory(const std::filesystem::path& path);

// Mode colours shared by every picture of the project: fixed grey,
// translation blue, rotation orange.
Rgb mode_color(Mode mode);
// The event colours: collision frames red, home events pink (no curve uses either).
Rgb collision_color();
Rgb home_color();
Rgb teleport_color();

// Four panels stacked: the path from above (x right, -z up: "forward" is up),
// position x/y/z against time, the view's turn from its first orientation
// (degrees) against time, and the mode against time. Collision frames are dots
// on the path and on the mode curve, home events dots on the path and dashed
// vertical lines across the time panels. Throws std::invalid_argument for
// fewer than two samples.
RgbImage render_trajectory_plot(const std::vector<TrajectorySample>& samples, const std::string& title);

}  // namespace handloco
