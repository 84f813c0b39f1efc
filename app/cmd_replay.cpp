// handloco replay: a captured session through classifier, gesture filter,
// smoothing, locomotion, comfort and, with --cloud, collision with the map.

#include <algorithm>
#include <filesystem>
#include <initializer_list>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

#include "command.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/pipe/model_file.hpp"
#include "handloco/replay/replay.hpp"
#include "handloco/replay/trajectory_plot.hpp"
#include "path_option.hpp"
#include "robot_source.hpp"
#ifdef HANDLOCO_HAS_RENDER
#include "collision_map.hpp"
#include "replay_render.hpp"
#endif

namespace handloco::app {
namespace {

// The largest turn of the view, in degrees, from the first frame of a fist
// (a run of translation frames) to a later frame of the same fist: what grab
// the world (fist_mode translate_yaw) did, 0 for translate.
double largest_fist_turn_deg(const std::vector<TrajectorySample>& samples) {
  double largest = 0.0;
  const TrajectorySample* onset = nullptr;
  for (const TrajectorySample& s : samples) {
    if (s.mode != Mode::Translation) {
      onset = nullptr;
      continue;
    }
    if (onset == nullptr) onset = &s;
    largest = std::max(largest, s.view.orientation.angularDistance(onset->view.orientation));
  }
  return largest * 180.0 / std::numbers::pi;
}

// What the command line says; applied over the config file after parsing.
struct ReplayFlags {
  ReplayOptions options;
  std::filesystem::path config;
  std::optional<std::string> hand;
  std::optional<Direction> direction;
  std::optional<RotationFrame> rotation_frame;
  std::optional<RotationAxes> rotation_axes;
  std::optional<FistMode> fist_mode;
  std::optional<RotationPivot> rotation_pivot;
  bool no_filter = false;
  bool no_smoothing = false;
  bool teleport = false;
  bool ground = false;
  bool no_comfort = false;
  bool plot = false;
  bool realtime = false;
  bool watch = false;
  std::filesystem::path cloud;  // empty: no collision map
  std::string robot;            // empty: none; "ros" or a robot trajectory file
#ifdef HANDLOCO_HAS_RENDER
  ReplayRenderFlags render;
#endif
};


// An option over an enum's values by their names (any case), shown as
// "a|b (default: config, a)": the first value is the built-in default.
template <typename Enum>
void add_choice_option(CLI::App* cmd, const std::string& flag, std::optional<Enum>& target,
                       std::initializer_list<Enum> values, std::string_view (*name_of)(Enum),
                       const std::string& help) {
  std::map<std::string, Enum> by_name;
  std::string names;
  for (Enum value : values) {
    by_name.emplace(std::string(name_of(value)), value);
    names += (names.empty() ? "" : "|") + std::string(name_of(value));
  }
  cmd->add_option(flag, target, help)
      ->transform(CLI::CheckedTransformer(by_name, CLI::ignore_case))
      ->option_text(names + " (default: config, " + std::string(name_of(*values.begin())) + ")");
}
}  // namespace

void add_replay_command(CLI::App& app, Action& action) {
  auto flags = std::make_shared<ReplayFlags>();
  ReplayOptions& options = flags->options;
  auto* cmd = app.add_subcommand("replay",
                                 "Replay a capture CSV through features -> MLP -> gesture filter -> smoothing -> "
                                 "locomotion -> comfort; writes DIR/trajectory.csv and DIR/summary.json");
  add_path_option(cmd, "--capture", options.capture, "capture CSV v1 file")->option_text("FILE REQUIRED")->required();
  add_path_option(cmd, "--model", options.model, "model JSON (handloco-model/1)")->option_text("FILE REQUIRED")->required();
  add_path_option(cmd, "--out", options.out_dir, "output directory")->option_text("DIR REQUIRED")->required();
  add_path_option(cmd, "--events", options.events,
                  "`handloco synth --events` file of this capture: activation latencies from its exact onsets")
      ->option_text("FILE");
  add_path_option(cmd, "--config", flags->config,
                  "config JSON (handloco-config/1; see `handloco config --print-defaults`); the flags below "
                  "override it")
      ->option_text("FILE (default: the built-in defaults)");
  cmd->add_option("--hand", flags->hand,
                  "the locomotion hand: left, right, or either (the first to engage holds it)")
      ->check(CLI::IsMember({"left", "right", "either"}, CLI::ignore_case))
      ->option_text("left|right|either (default: config, right)");
  add_choice_option(cmd, "--direction", flags->direction, {Direction::ViewpointFollowsHand, Direction::WorldFollowsHand},
                    direction_name,
                    "viewpoint: the view follows the hand (the reference); world: the world follows the hand");
  add_choice_option(cmd, "--rotation-frame", flags->rotation_frame,
                    {RotationFrame::Tracking, RotationFrame::Reference}, rotation_frame_name,
                    "tracking: the view turns as the hand turned in tracking space; reference: the "
                    "paper's (q_w0^-1 q_wt) q_v0");
  add_choice_option(cmd, "--rotation-axes", flags->rotation_axes,
                    {RotationAxes::Full, RotationAxes::Yaw, RotationAxes::YawPitch}, rotation_axes_name,
                    "full: the hand's whole 3-D turn (the reference); yaw: only about up; yaw_pitch: no roll");
  add_choice_option(cmd, "--fist-mode", flags->fist_mode, {FistMode::Translate, FistMode::TranslateYaw},
                    fist_mode_name,
                    "translate: the fist moves the view (the reference); translate_yaw: it also turns the view "
                    "about up as the wrist yaws (grab the world)");
  add_choice_option(cmd, "--rotation-pivot", flags->rotation_pivot, {RotationPivot::Head, RotationPivot::Pointed},
                    rotation_pivot_name,
                    "head: pointing turns the view about the head (the reference); pointed: about the map point "
                    "the index finger aims at when pointing begins (orbit; needs --cloud)");
  cmd->add_flag("--teleport", flags->teleport,
                "teleport: point the index at the floor, hold the aim (locomotion.teleport.dwell_ms), squeeze a "
                "short fist: the eye lands there behind a blink (locomotion.teleport; needs --cloud)");
  cmd->add_flag("--ground", flags->ground,
                "ground following: the eye stays a standing height above the map's floor under it and a fist "
                "moves it along the floor (locomotion.ground; needs --cloud)");
  cmd->add_flag("--no-filter", flags->no_filter,
                "skip the gesture filter: the per-frame argmax decides the mode (the reference design)");
  cmd->add_flag("--no-smoothing", flags->no_smoothing, "skip the One Euro filter on the wrist");
  cmd->add_flag("--no-comfort", flags->no_comfort, "skip the speed/acceleration caps and the vignette");
  add_salvage_flag(cmd, options.salvage,
                   "replay its complete rows and drop that line (default: an error); the summary counts it");
  cmd->add_flag("--plot", flags->plot,
                "also draw DIR/trajectory.png: the viewpoint's path from above, its position and turn over time, "
                "and the mode over time");

  [[maybe_unused]] auto* cloud = add_path_option(cmd, "--cloud", flags->cloud,
                                "the map (PLY or PCD): the eye, a sphere of locomotion.collision.radius_m about the "
                                "head, slides along its points instead of entering them and stays inside its bounds "
                                "plus locomotion.collision.margin_m (off with locomotion.collision.enabled false); "
                                "with --render also the scene drawn")
                    ->option_text("FILE (default: no collision; --render draws assets/scenes/warehouse.ply)");
  cmd->add_option("--robot", flags->robot, kRobotOptionHelp)->type_name("ros|FILE");
  cmd->add_flag("--realtime", flags->realtime,
                "step the capture at its own pace (each frame at its recorded time), e.g. with --watch to "
                "follow a map that a robot is building");
  [[maybe_unused]] auto* watch =
      cmd->add_flag("--watch", flags->watch,
                    "follow --cloud while replaying: a file is reloaded when it is replaced; a directory's newest "
                    "complete .ply/.pcd is the map (files still being written are skipped); each new map is "
                    "collided with, and drawn with --render, from the next step (docs/live-map.md)")
          ->needs(cloud);
#ifdef HANDLOCO_HAS_RENDER
  add_replay_render_options(cmd, flags->render);
#else
  cloud->check(CLI::Validator(
      [](const std::string&) {
        return std::string("this handloco was built without point-cloud support (render/, HANDLOCO_WITH_RENDER): "
                           "it cannot read a map");
      },
      "FILE"));
#endif

  cmd->callback([&action, flags] {
    action = [flags] {
      ReplayOptions& o = flags->options;
      // The config (file or defaults) first, then the flags over it.
      o.pipeline = flags->config.empty() ? default_config() : load_config(flags->config);
      o.hand = o.pipeline.hand;
      if (flags->hand) o.hand = *hand_choice_from_name(CLI::detail::to_lower(*flags->hand));
      if (flags->direction) o.pipeline.locomotion.direction = *flags->direction;
      if (flags->rotation_frame) o.pipeline.locomotion.rotation_frame = *flags->rotation_frame;
      if (flags->rotation_axes) o.pipeline.locomotion.rotation_axes = *flags->rotation_axes;
      if (flags->fist_mode) o.pipeline.locomotion.fist_mode = *flags->fist_mode;
      if (flags->rotation_pivot) o.pipeline.orbit.pivot = *flags->rotation_pivot;
      if (o.pipeline.orbit.pivot == RotationPivot::Pointed && flags->cloud.empty()) {
        std::cerr << "replay: rotation pivot 'pointed' needs a map (--cloud) to pick targets in; without one "
                     "pointing turns the view about the head\n";
      }
      if (flags->teleport) o.pipeline.teleport.enabled = true;
      if (flags->ground) o.pipeline.ground.enabled = true;
      for (auto [on, what] : {std::pair{o.pipeline.teleport.enabled, "teleport"}, std::pair{o.pipeline.ground.enabled, "ground following"}}) {
        if (on && flags->cloud.empty()) std::cerr << "replay: " << what << " needs a map (--cloud); without one it does nothing\n";
      }
      if (flags->no_filter) o.pipeline.filter.enabled = false;
      if (flags->no_smoothing) o.pipeline.smoothing.enabled = false;
      if (flags->no_comfort) o.pipeline.comfort.enabled = false;
      o.realtime = flags->realtime;
      if (!flags->robot.empty()) o.robot = open_robot_source(flags->robot, o.pipeline);
#ifdef HANDLOCO_HAS_RENDER
      flags->render.robot = o.pipeline.robot;
      flags->render.axes = o.pipeline.map_axes;
#endif

      const GestureModel model = load_model(o.model);
#ifdef HANDLOCO_HAS_RENDER
      // The map before anything is written: a bad file leaves no output behind. A watched
      // directory has none yet: the watch brings each one (handloco/vulkan/live_map.hpp).
      const bool watched_dir = watched_directory(flags->cloud, flags->watch);
      if (!flags->cloud.empty()) {
        flags->render.cloud = flags->cloud;
        flags->render.watched_dir = watched_dir;
      }
      // Read once: the collision index and, with --render, the renderer take it; the
      // renderer lets it go once uploaded, and without --render it goes with this block.
      std::shared_ptr<const render::PointCloud> map_for_render;
      if (!flags->cloud.empty() && !watched_dir) {
        auto map_cloud = std::make_shared<const render::PointCloud>(render::load_point_cloud(flags->cloud, {0.0f, o.pipeline.map_axes}));
        const CollisionMap map = index_collision_map(*map_cloud, flags->cloud);
        if (!flags->render.dir.empty()) map_for_render = std::move(map_cloud);
        o.collision_map = map.index;
        std::cout << "replay: " << describe(map, flags->cloud, o.pipeline.collision.enabled) << '\n';
      }
      // Set up (ffmpeg, cloud, Vulkan) before the replay, so a missing piece fails fast.
      std::optional<ReplayRender> render;
      if (!flags->render.dir.empty()) {
        render.emplace(flags->render, std::move(map_for_render));
        o.on_step = render->hook();
      }
      std::optional<vulkan::LiveMap> live;
      if (flags->watch) {
        live.emplace(vulkan::LiveMapOptions{flags->cloud, flags->render.voxel, o.pipeline.collision.enabled, o.pipeline.map_axes},
                     render ? &render->renderer() : nullptr);
        o.before_step = [&live](Pipeline& pipeline) { live->swap_into(pipeline); };
      }
#endif
      const nlohmann::json summary = run_replay(model, o);
      const std::string hand = summary["hand"].get<std::string>();
      std::cout << "replay: " << summary["frames"].get<std::size_t>() << " frames of "
                << (hand == "either" ? "either hand" : "the " + hand + " hand") << " -> "
                << (o.out_dir / "trajectory.csv").string()
                << ", " << (o.out_dir / "summary.json").string() << '\n';
      // The operator's measures at a glance (docs/comfort.md; all in summary.json).
      std::cout << "replay: operator: " << summary["arm_raised_s"].get<double>() << " s arm raised, "
                << summary["homes"].get<std::size_t>() << " homes, " << summary["collisions"].get<std::size_t>()
                << " collisions\n";
      if (o.pipeline.orbit.pivot == RotationPivot::Pointed && o.collision_map) {
        std::cout << "replay: orbit: " << summary["orbit_targets"].get<std::size_t>()
                  << " picked target(s) turned about\n";
      }
      if (o.pipeline.teleport.enabled && o.collision_map) {
        std::cout << "replay: teleport: " << summary["teleports"].get<std::size_t>() << " teleport(s)\n";
      }
      if (o.pipeline.ground.enabled && o.collision_map) {
        std::cout << "replay: ground: " << summary["ground_followed_frames"].get<std::size_t>() << " of "
                  << summary["frames"].get<std::size_t>() << " frames followed the floor\n";
      }
      if (o.robot) {
        const nlohmann::json& robot = summary["robot"];
        std::cout << "replay: robot (" << robot["source"].get<std::string>() << "): "
                  << robot["frames_with_pose"].get<std::int64_t>() << " of " << robot["frames"].get<std::int64_t>()
                  << " frames with a pose, " << robot["stale_frames"].get<std::int64_t>() << " stale\n";
      }
      if (o.collision_map && o.pipeline.collision.enabled) {
        std::cout << "replay: collision: " << summary["collision_limited_frames"].get<std::size_t>()
                  << " frames limited, min clearance " << summary["min_clearance_m"].get<double>() << " m\n";
      }
      if (o.salvage && summary["dropped_cut_short"].get<std::int64_t>() > 0) {
        std::cout << "replay: --salvage dropped the cut-short last line of " << o.capture.string() << '\n';
      }
      if (o.pipeline.locomotion.fist_mode == FistMode::TranslateYaw) {
        std::cout << "replay: fist mode translate_yaw: the largest turn of one fist was "
                  << largest_fist_turn_deg(read_trajectory(o.out_dir / "trajectory.csv")) << " deg\n";
      }
      if (flags->plot) {
        const auto samples = read_trajectory(o.out_dir / "trajectory.csv");
        if (samples.size() < 2) {
          throw InputError(o.capture.string(), 0, "--plot needs at least two frames of the locomotion hand");
        }
        write_png(render_trajectory_plot(samples, o.capture.filename().string()), o.out_dir / "trajectory.png");
        std::cout << "replay: plot -> " << (o.out_dir / "trajectory.png").string() << '\n';
      }
#ifdef HANDLOCO_HAS_RENDER
      if (render) render->finish();
#endif
      return kExitOk;
    };
  });
}

}  // namespace handloco::app
