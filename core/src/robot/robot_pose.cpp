#include "handloco/robot/robot_pose.hpp"

#include <cmath>
#include <stdexcept>

namespace handloco {

std::string_view map_axes_name(MapAxes axes) { return axes == MapAxes::ZUp ? "z_up" : "y_up"; }

std::optional<MapAxes> map_axes_from_name(std::string_view name) {
  if (name == "y_up") return MapAxes::YUp;
  if (name == "z_up") return MapAxes::ZUp;
  return std::nullopt;
}

Pose world_from_map(MapAxes axes) {
  Pose pose;
  if (axes == MapAxes::ZUp) {
    // Columns: where the map's x (forward), y (left) and z (up) go in the
    // world: forward is −Z, left is −X, up is +Y.
    Eigen::Matrix3d r;
    r << 0, -1, 0,  //
        0, 0, 1,    //
        -1, 0, 0;
    pose.orientation = Eigen::Quaterniond(r);
  }
  return pose;
}

void validate(const RobotParams& params) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("robot: " + what); };
  if (params.map_frame.empty()) fail("map_frame must not be empty");
  if (params.base_frame.empty()) fail("base_frame must not be empty");
  if (params.view_frame.empty()) fail("view_frame must not be empty");
  if (params.view_topic.empty()) fail("view_topic must not be empty");
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(params.stale_ms)) fail("stale_ms must be > 0");
  if (!positive(params.footprint_length_m)) fail("footprint_length_m must be > 0");
  if (!positive(params.footprint_width_m)) fail("footprint_width_m must be > 0");
}

std::optional<Eigen::Vector3d> robot_heading(const Pose& base) {
  Eigen::Vector3d forward = base.orientation * Eigen::Vector3d::UnitX();
  forward.y() = 0.0;
  const double length = forward.norm();
  if (!(length > 1e-6)) return std::nullopt;
  return forward / length;
}

}  // namespace handloco
