// The configuration file's keys; config_keys.hpp says why they are one table.
// Ranges: docs/comfort.md lists each with its unit and default.

#include "config_keys.hpp"

#include <algorithm>

namespace handloco::config_keys {
namespace {

constexpr double kMaxMs = 60'000.0;
constexpr double kMaxDps = 36'000.0;

// An enum read and written by its name functions.
template <typename T>
Choice choice(T& (*of)(PipelineParams&), std::string_view (*name)(T), std::optional<T> (*parse)(std::string_view),
              std::string choices) {
  return Choice{[of, name](PipelineParams& p) { return std::string(name(of(p))); },
                [of, parse](PipelineParams& p, std::string_view text) {
                  const std::optional<T> value = parse(text);
                  if (value) of(p) = *value;
                  return value.has_value();
                },
                std::move(choices)};
}

using P = PipelineParams;

// A ROS name (a frame or a topic): letters, digits, '_' and '/', not starting
// with a digit; `optional` also takes "" (none).
bool ros_name(std::string_view text, bool optional) {
  if (text.empty()) return optional;
  if (text.front() >= '0' && text.front() <= '9') return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '/';
  });
}

Choice name_key(std::string& (*of)(P&), bool optional) {
  return Choice{[of](P& p) { return of(p); },
                [of, optional](P& p, std::string_view text) {
                  if (!ros_name(text, optional)) return false;
                  of(p) = std::string(text);
                  return true;
                },
                optional ? "\"\" (none) or a ROS name (letters, digits, '_', '/'; not starting with a digit)"
                         : "a ROS name (letters, digits, '_', '/'; not starting with a digit)"};
}

std::vector<Key> one_euro_keys(const std::string& which, double& (*min_cutoff)(P&), double& (*beta)(P&),
                               double& (*derivative_cutoff)(P&)) {
  return {{{"smoothing", which, "min_cutoff_hz"}, Number{min_cutoff, 0.0, 1000.0, true}},
          {{"smoothing", which, "beta"}, Number{beta, 0.0, 1e6}},
          {{"smoothing", which, "derivative_cutoff_hz"}, Number{derivative_cutoff, 0.0, 1000.0, true}}};
}

std::vector<Key> make_keys() {
  std::vector<Key> keys{
      {{"hand"},
       choice<HandChoice>([](P& p) -> HandChoice& { return p.hand; }, hand_choice_name, hand_choice_from_name,
                          "\"left\", \"right\", \"either\"")},
      {{"handover_ms"}, Number{[](P& p) -> double& { return p.handover_ms; }, 0.0, kMaxMs}},
      {{"timing", "max_frame_gap_ms"},
       Number{[](P& p) -> double& { return p.timing.max_frame_gap_ms; }, 0.0, 10'000.0, true}},
      {{"quality", "untracked_wrist_is_low_confidence"},
       Boolean{[](P& p) -> bool& { return p.untracked_wrist_is_low_confidence; }}},

      {{"interlock", "enabled"}, Boolean{[](P& p) -> bool& { return p.interlock.enabled; }}},
      {{"interlock", "fist_min_flexion_deg"},
       Number{[](P& p) -> double& { return p.interlock.fist_min_flexion_deg; }, 0.0, 360.0}},
      {{"interlock", "fist_min_middle_joint_deg"},
       Number{[](P& p) -> double& { return p.interlock.fist_min_middle_joint_deg; }, 0.0, 360.0}},
      {{"interlock", "pointing_index_max_flexion_deg"},
       Number{[](P& p) -> double& { return p.interlock.pointing_index_max_flexion_deg; }, 0.0, 360.0}},
      {{"interlock", "pointing_others_min_flexion_deg"},
       Number{[](P& p) -> double& { return p.interlock.pointing_others_min_flexion_deg; }, 0.0, 360.0}},
      {{"interlock", "pointing_others_min_knuckle_deg"},
       Number{[](P& p) -> double& { return p.interlock.pointing_others_min_knuckle_deg; }, -180.0, 180.0}},
      {{"interlock", "pointing_others_min_middle_joint_deg"},
       Number{[](P& p) -> double& { return p.interlock.pointing_others_min_middle_joint_deg; }, 0.0, 360.0}},
      {{"interlock", "dwell_ms"}, Number{[](P& p) -> double& { return p.interlock.dwell_ms; }, 0.0, 10'000.0}},

      {{"gesture_filter", "enabled"}, Boolean{[](P& p) -> bool& { return p.filter.enabled; }}},
      {{"gesture_filter", "enter_probability"},
       Number{[](P& p) -> double& { return p.filter.enter_probability; }, 0.0, 1.0, true}},
      {{"gesture_filter", "exit_probability"},
       Number{[](P& p) -> double& { return p.filter.exit_probability; }, 0.0, 1.0}},
      {{"gesture_filter", "dwell_ms"}, Number{[](P& p) -> double& { return p.filter.dwell_ms; }, 0.0, 10'000.0}},
      {{"gesture_filter", "exit_dwell_ms"},
       Number{[](P& p) -> double& { return p.filter.exit_dwell_ms; }, 0.0, 10'000.0}},
      {{"gesture_filter", "resume_window_ms"},
       Number{[](P& p) -> double& { return p.filter.resume_window_ms; }, 0.0, kMaxMs}},
      {{"gesture_filter", "probability_time_constant_ms"},
       Number{[](P& p) -> double& { return p.filter.probability_time_constant_ms; }, 0.0, 1000.0}},

      {{"smoothing", "enabled"}, Boolean{[](P& p) -> bool& { return p.smoothing.enabled; }}},
  };
  const auto append = [&keys](std::vector<Key> more) {
    for (Key& key : more) keys.push_back(std::move(key));
  };
  append(one_euro_keys(
      "position", [](P& p) -> double& { return p.smoothing.position.min_cutoff_hz; },
      [](P& p) -> double& { return p.smoothing.position.beta; },
      [](P& p) -> double& { return p.smoothing.position.derivative_cutoff_hz; }));
  append(one_euro_keys(
      "orientation", [](P& p) -> double& { return p.smoothing.orientation.min_cutoff_hz; },
      [](P& p) -> double& { return p.smoothing.orientation.beta; },
      [](P& p) -> double& { return p.smoothing.orientation.derivative_cutoff_hz; }));

  append({
      {{"locomotion", "direction"},
       choice<Direction>([](P& p) -> Direction& { return p.locomotion.direction; }, direction_name,
                         direction_from_name, "\"viewpoint\", \"world\"")},
      {{"locomotion", "rotation_frame"},
       choice<RotationFrame>([](P& p) -> RotationFrame& { return p.locomotion.rotation_frame; }, rotation_frame_name,
                             rotation_frame_from_name, "\"tracking\", \"reference\"")},
      {{"locomotion", "rotation_axes"},
       choice<RotationAxes>([](P& p) -> RotationAxes& { return p.locomotion.rotation_axes; }, rotation_axes_name,
                            rotation_axes_from_name, "\"full\", \"yaw\", \"yaw_pitch\"")},
      {{"locomotion", "fist_mode"},
       choice<FistMode>([](P& p) -> FistMode& { return p.locomotion.fist_mode; }, fist_mode_name, fist_mode_from_name,
                        "\"translate\", \"translate_yaw\"")},
      {{"locomotion", "translation_gain"},
       Number{[](P& p) -> double& { return p.locomotion.translation_gain; }, 0.0, 100.0, true}},
      {{"locomotion", "rotation_gain"},
       Number{[](P& p) -> double& { return p.locomotion.rotation_gain; }, 0.0, 100.0, true}},

      {{"locomotion", "speed_gain", "enabled"}, Boolean{[](P& p) -> bool& { return p.locomotion.speed_gain.enabled; }}},
      {{"locomotion", "speed_gain", "slow_speed_mps"},
       Number{[](P& p) -> double& { return p.locomotion.speed_gain.slow_speed_mps; }, 0.0, 100.0}},
      {{"locomotion", "speed_gain", "fast_speed_mps"},
       Number{[](P& p) -> double& { return p.locomotion.speed_gain.fast_speed_mps; }, 0.0, 100.0, true}},
      {{"locomotion", "speed_gain", "slow_factor"},
       Number{[](P& p) -> double& { return p.locomotion.speed_gain.slow_factor; }, 0.0, 100.0, true}},
      {{"locomotion", "speed_gain", "fast_factor"},
       Number{[](P& p) -> double& { return p.locomotion.speed_gain.fast_factor; }, 0.0, 100.0, true}},
      {{"locomotion", "speed_gain", "slow_angular_speed_dps"},
       Number{[](P& p) -> double& { return p.locomotion.speed_gain.slow_angular_speed_dps; }, 0.0, kMaxDps}},
      {{"locomotion", "speed_gain", "fast_angular_speed_dps"},
       Number{[](P& p) -> double& { return p.locomotion.speed_gain.fast_angular_speed_dps; }, 0.0, kMaxDps, true}},
      {{"locomotion", "speed_gain", "slow_angular_factor"},
       Number{[](P& p) -> double& { return p.locomotion.speed_gain.slow_angular_factor; }, 0.0, 100.0, true}},
      {{"locomotion", "speed_gain", "fast_angular_factor"},
       Number{[](P& p) -> double& { return p.locomotion.speed_gain.fast_angular_factor; }, 0.0, 100.0, true}},

      {{"locomotion", "pivot_about_head"}, Boolean{[](P& p) -> bool& { return p.locomotion.pivot_about_head; }}},
      {{"locomotion", "level_horizon"}, Boolean{[](P& p) -> bool& { return p.locomotion.level_horizon; }}},

      {{"locomotion", "collision", "enabled"}, Boolean{[](P& p) -> bool& { return p.collision.enabled; }}},
      {{"locomotion", "collision", "radius_m"},
       Number{[](P& p) -> double& { return p.collision.radius_m; }, 0.0, 10.0, true}},
      {{"locomotion", "collision", "margin_m"},
       Number{[](P& p) -> double& { return p.collision.margin_m; }, 0.0, 1000.0}},

      {{"locomotion", "rotation_pivot"},
       choice<RotationPivot>([](P& p) -> RotationPivot& { return p.orbit.pivot; }, rotation_pivot_name,
                             rotation_pivot_from_name, "\"head\", \"pointed\"")},
      {{"locomotion", "orbit", "cone_half_angle_deg"},
       Number{[](P& p) -> double& { return p.orbit.cone_half_angle_deg; }, 0.0, 45.0, true}},
      {{"locomotion", "orbit", "max_range_m"},
       Number{[](P& p) -> double& { return p.orbit.max_range_m; }, 0.0, 1000.0, true}},

      {{"locomotion", "home", "enabled"}, Boolean{[](P& p) -> bool& { return p.home.enabled; }}},
      {{"locomotion", "home", "max_fist_ms"},
       Number{[](P& p) -> double& { return p.home.max_fist_ms; }, 0.0, 10'000.0, true}},
      {{"locomotion", "home", "window_ms"},
       Number{[](P& p) -> double& { return p.home.window_ms; }, 0.0, 10'000.0, true}},
      {{"locomotion", "home", "max_wrist_travel_m"},
       Number{[](P& p) -> double& { return p.home.max_wrist_travel_m; }, 0.0, 1.0, true}},
      {{"locomotion", "home", "glide_ms"},
       Number{[](P& p) -> double& { return p.home.glide_ms; }, 0.0, 60'000.0, true}},
      {{"locomotion", "home", "min_median_fist_probability"},
       Number{[](P& p) -> double& { return p.home.min_median_fist_probability; }, 0.0, 1.0, true}},
      {{"locomotion", "home", "view"}, OptionalPose{[](P& p) -> std::optional<Pose>& { return p.home.view; }}},
      {{"locomotion", "home", "target"},
       choice<HomeTarget>([](P& p) -> HomeTarget& { return p.home.target; }, home_target_name, home_target_from_name,
                          "\"view\", \"robot\"")},
      {{"locomotion", "home", "robot_behind_m"},
       Number{[](P& p) -> double& { return p.home.robot_behind_m; }, 0.0, 100.0}},
      {{"locomotion", "home", "robot_above_m"},
       Number{[](P& p) -> double& { return p.home.robot_above_m; }, 0.0, 100.0}},

      {{"locomotion", "floor", "patch_radius_m"},
       Number{[](P& p) -> double& { return p.floor.patch_radius_m; }, 0.0, 2.0, true}},
      {{"locomotion", "floor", "min_points"}, Number{[](P& p) -> double& { return p.floor.min_points; }, 3.0, 1e6}},
      {{"locomotion", "floor", "max_slope_deg"},
       Number{[](P& p) -> double& { return p.floor.max_slope_deg; }, 0.0, 89.0}},
      {{"locomotion", "floor", "plane_tolerance_m"},
       Number{[](P& p) -> double& { return p.floor.plane_tolerance_m; }, 0.0, 1.0, true}},
      {{"locomotion", "floor", "head_room_m"},
       Number{[](P& p) -> double& { return p.floor.head_room_m; }, 0.0, 10.0, true}},

      {{"locomotion", "teleport", "enabled"}, Boolean{[](P& p) -> bool& { return p.teleport.enabled; }}},
      {{"locomotion", "teleport", "dwell_ms"},
       Number{[](P& p) -> double& { return p.teleport.dwell_ms; }, 0.0, 10'000.0, true}},
      {{"locomotion", "teleport", "max_aim_turn_deg"},
       Number{[](P& p) -> double& { return p.teleport.max_aim_turn_deg; }, 0.0, 180.0, true}},
      {{"locomotion", "teleport", "max_aim_travel_m"},
       Number{[](P& p) -> double& { return p.teleport.max_aim_travel_m; }, 0.0, 1.0, true}},
      {{"locomotion", "teleport", "commit_window_ms"},
       Number{[](P& p) -> double& { return p.teleport.commit_window_ms; }, 0.0, 10'000.0, true}},
      {{"locomotion", "teleport", "max_fist_ms"},
       Number{[](P& p) -> double& { return p.teleport.max_fist_ms; }, 0.0, 10'000.0, true}},
      {{"locomotion", "teleport", "max_fist_travel_m"},
       Number{[](P& p) -> double& { return p.teleport.max_fist_travel_m; }, 0.0, 1.0, true}},
      {{"locomotion", "teleport", "max_range_m"},
       Number{[](P& p) -> double& { return p.teleport.max_range_m; }, 0.0, 1000.0, true}},
      {{"locomotion", "teleport", "max_slope_deg"},
       Number{[](P& p) -> double& { return p.teleport.max_slope_deg; }, 0.0, 89.0}},
      {{"locomotion", "teleport", "fade_ms"}, Number{[](P& p) -> double& { return p.teleport.fade_ms; }, 0.0, 5000.0}},
      {{"locomotion", "teleport", "fade_vignette"},
       Number{[](P& p) -> double& { return p.teleport.fade_vignette; }, 0.0, 1.0}},

      {{"locomotion", "ground", "enabled"}, Boolean{[](P& p) -> bool& { return p.ground.enabled; }}},
      {{"locomotion", "ground", "eye_height_m"},
       Number{[](P& p) -> double& { return p.ground.eye_height_m; }, 0.0, 3.0, true}},
      {{"locomotion", "ground", "max_step_m"}, Number{[](P& p) -> double& { return p.ground.max_step_m; }, 0.0, 2.0}},
      {{"locomotion", "ground", "max_drop_m"},
       Number{[](P& p) -> double& { return p.ground.max_drop_m; }, 0.0, 10.0, true}},
      {{"locomotion", "ground", "rise_rate_mps"},
       Number{[](P& p) -> double& { return p.ground.rise_rate_mps; }, 0.0, 100.0, true}},
      {{"locomotion", "ground", "descend_rate_mps"},
       Number{[](P& p) -> double& { return p.ground.descend_rate_mps; }, 0.0, 100.0, true}},

      {{"comfort", "enabled"}, Boolean{[](P& p) -> bool& { return p.comfort.enabled; }}},
      {{"comfort", "max_linear_speed_mps"},
       Number{[](P& p) -> double& { return p.comfort.max_linear_speed_mps; }, 0.0, 100.0, true}},
      {{"comfort", "max_linear_acceleration_mps2"},
       Number{[](P& p) -> double& { return p.comfort.max_linear_acceleration_mps2; }, 0.0, 1000.0, true}},
      {{"comfort", "max_angular_speed_dps"},
       Number{[](P& p) -> double& { return p.comfort.max_angular_speed_dps; }, 0.0, kMaxDps, true}},
      {{"comfort", "decelerate_on_stop"}, Boolean{[](P& p) -> bool& { return p.comfort.decelerate_on_stop; }}},
      {{"comfort", "vignette", "enabled"}, Boolean{[](P& p) -> bool& { return p.comfort.vignette.enabled; }}},
      {{"comfort", "vignette", "start_linear_speed_mps"},
       Number{[](P& p) -> double& { return p.comfort.vignette.start_linear_speed_mps; }, 0.0, 100.0}},
      {{"comfort", "vignette", "full_linear_speed_mps"},
       Number{[](P& p) -> double& { return p.comfort.vignette.full_linear_speed_mps; }, 0.0, 100.0, true}},
      {{"comfort", "vignette", "start_angular_speed_dps"},
       Number{[](P& p) -> double& { return p.comfort.vignette.start_angular_speed_dps; }, 0.0, kMaxDps}},
      {{"comfort", "vignette", "full_angular_speed_dps"},
       Number{[](P& p) -> double& { return p.comfort.vignette.full_angular_speed_dps; }, 0.0, kMaxDps, true}},
  });
  keys.insert(keys.end(), {
      {{"map", "axes"}, choice<MapAxes>([](P& p) -> MapAxes& { return p.map_axes; }, map_axes_name,
                                        map_axes_from_name, "\"y_up\", \"z_up\"")},
      {{"robot", "map_frame"}, name_key([](P& p) -> std::string& { return p.robot.map_frame; }, false)},
      {{"robot", "base_frame"}, name_key([](P& p) -> std::string& { return p.robot.base_frame; }, false)},
      {{"robot", "tool_frame"}, name_key([](P& p) -> std::string& { return p.robot.tool_frame; }, true)},
      {{"robot", "stale_ms"}, Number{[](P& p) -> double& { return p.robot.stale_ms; }, 0.0, kMaxMs, true}},
      {{"robot", "footprint_length_m"},
       Number{[](P& p) -> double& { return p.robot.footprint_length_m; }, 0.0, 100.0, true}},
      {{"robot", "footprint_width_m"},
       Number{[](P& p) -> double& { return p.robot.footprint_width_m; }, 0.0, 100.0, true}},
      {{"robot", "view_frame"}, name_key([](P& p) -> std::string& { return p.robot.view_frame; }, false)},
      {{"robot", "view_topic"}, name_key([](P& p) -> std::string& { return p.robot.view_topic; }, false)},
  });
  return keys;
}

}  // namespace

const std::vector<Key>& all() {
  static const std::vector<Key> keys = make_keys();
  return keys;
}

const std::vector<Ordering>& orderings() {
  static const std::vector<Ordering> pairs{
      {{"gesture_filter", "exit_probability"}, "<=", {"gesture_filter", "enter_probability"}},
      {{"locomotion", "speed_gain", "fast_speed_mps"}, ">", {"locomotion", "speed_gain", "slow_speed_mps"}},
      {{"locomotion", "speed_gain", "fast_angular_speed_dps"}, ">", {"locomotion", "speed_gain", "slow_angular_speed_dps"}},
      {{"comfort", "vignette", "full_linear_speed_mps"}, ">", {"comfort", "vignette", "start_linear_speed_mps"}},
      {{"comfort", "vignette", "full_angular_speed_dps"}, ">", {"comfort", "vignette", "start_angular_speed_dps"}},
  };
  return pairs;
}

const Key* find(const std::vector<std::string>& path) {
  const std::vector<Key>& keys = all();
  const auto it = std::find_if(keys.begin(), keys.end(), [&path](const Key& key) { return key.path == path; });
  return it == keys.end() ? nullptr : &*it;
}

}  // namespace handloco::config_keys
