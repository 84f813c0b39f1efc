// handloco xr: the live pipe on an OpenXR runtime (a headset, or
// xr/replay_runtime replaying a recording: docs/xr.md).

#include <filesystem>
#include <iostream>
#include <memory>

#include "collision_map.hpp"
#include "command.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/pipe/model_file.hpp"
#include "handloco/xr/xr_app.hpp"
#include "path_option.hpp"
#include "robot_source.hpp"

namespace handloco::app {

void add_xr_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<xr::XrAppOptions>();
  auto config = std::make_shared<std::filesystem::path>();
  auto* cmd = app.add_subcommand("xr",
                                 "Run the per-frame pipe live on the active OpenXR runtime (XR_EXT_hand_tracking): "
                                 "both hands -> MLP -> gesture filter -> locomotion -> comfort; writes "
                                 "DIR/trajectory.csv and DIR/summary.json");
  add_path_option(cmd, "--model", options->model, "model JSON (handloco-model/1)")->option_text("FILE REQUIRED")->required();
  add_path_option(cmd, "--out", options->out_dir, "output directory for trajectory.csv and summary.json")
      ->option_text("DIR REQUIRED")
      ->required();
  add_path_option(cmd, "--config", *config, "config JSON (handloco-config/1)")
      ->option_text("FILE (default: the built-in defaults)");
  auto* record = add_path_option(cmd, "--record", options->record,
                  "also record both hands and the head as a capture CSV v1 (written as it goes to FILE.partial)")
      ->option_text("OUT.capture.csv");
  cmd->add_flag("--headless", options->headless,
                "no graphics (XR_MND_headless): the pipe and its outputs only, nothing drawn");
  cmd->add_option("--headless-rate", options->headless_rate_hz,
                  "with --headless, where the runtime gives the session no frame loop (Monado): frames per second "
                  "the app paces itself at, on the runtime's clock (a runtime's own frame loop keeps its rate)")
      ->check(CLI::Range(1.0, 1000.0))
      ->option_text("HZ (default: 90)");
  options->cloud = "assets/scenes/warehouse.ply";
  auto* cloud = add_path_option(cmd, "--cloud", options->cloud,
                                "the scene drawn around the operator (PLY or PCD); given, also the map the eye "
                                "collides with and is tethered to (locomotion.collision; headless too)")
                    ->option_text("FILE (default: assets/scenes/warehouse.ply, drawn only)");
  cmd->add_flag("--watch", options->watch,
                "follow --cloud while the session runs: a file is reloaded when it is replaced; a directory's "
                "newest complete .ply/.pcd is the map (files still being written are skipped; a bad file is "
                "reported and the map stays); each new map is drawn and collided with from the next frame")
      ->needs(cloud);
  cmd->add_option("--voxel", options->voxel_m, "voxel-downsample the cloud first (metres), for speed")
      ->check(CLI::PositiveNumber)
      ->option_text("M");
  cmd->add_option("--point-radius", options->point_radius_m, "world-space radius of a drawn point (metres)")
      ->check(CLI::Range(0.0f, 1.0f))
      ->option_text("M (default: 0.01)");
  cmd->add_flag("--record-labelled", options->record_labelled,
                "guided recording: prompts in the headset (and on stderr) - MAKE A FIST, POINT, ANYTHING ELSE, "
                "RELAX - label the --label-hand's rows; the session ends with the schedule (for handloco train --init)")
      ->needs(record);
  cmd->add_option("--label-rounds", options->labels.rounds, "with --record-labelled: rounds of the three prompts")
      ->check(CLI::Range(1, 100))
      ->option_text("N (default: 6, 108 s)");
  auto label_hand = std::make_shared<std::string>("right");
  cmd->add_option("--label-hand", *label_hand, "with --record-labelled: the hand that makes the gestures")
      ->check(CLI::IsMember({"left", "right"}))
      ->option_text("left|right (default: right)");
  // Over the config: the aids that need the map (--cloud given).
  auto aids = std::make_shared<std::pair<bool, bool>>(false, false);  // teleport, ground
  cmd->add_flag("--teleport", aids->first,
                "teleport: point at the floor, hold, squeeze a short fist; the landing marker is drawn for each eye "
                "(locomotion.teleport; needs --cloud)");
  cmd->add_flag("--ground", aids->second,
                "ground following: the eye a standing height above the map's floor (locomotion.ground; needs --cloud)");
  auto robot = std::make_shared<std::string>();
  cmd->add_option("--robot", *robot, kRobotOptionHelp)->type_name("ros|FILE");
  auto no_edl = std::make_shared<bool>(false);
  cmd->add_flag("--no-edl", *no_edl, "no eye-dome lighting");
  cmd->add_flag("--vk-validation", options->vk_validation,
                "VK_LAYER_KHRONOS_validation on (Debian: vulkan-validationlayers); any message makes the exit code 1");
  cmd->callback([&action, options, config, no_edl, label_hand, cloud, aids, robot] {
    const bool map_given = cloud->count() > 0 && !options->cloud.empty();  // --cloud "": an empty world
    const std::filesystem::path map = options->cloud;
    options->edl = !*no_edl;
    options->label_hand = *label_hand == "left" ? Hand::Left : Hand::Right;
    if (options->headless && !options->watch) options->cloud.clear();  // nothing is drawn (a watch still collides)
    action = [options, config, map_given, map, aids, robot] {
      options->pipeline = config->empty() ? default_config() : load_config(*config);
      if (aids->first) options->pipeline.teleport.enabled = true;
      if (aids->second) options->pipeline.ground.enabled = true;
      for (auto [on, what] : {std::pair{options->pipeline.teleport.enabled, "teleport"},
                              std::pair{options->pipeline.ground.enabled, "ground following"}}) {
        if (on && !map_given) std::cerr << "xr: " << what << " needs a map (--cloud); without one it does nothing\n";
      }
      const GestureModel model = load_model(options->model);
      if (!robot->empty()) options->robot = open_robot_source(*robot, options->pipeline);
      // A watched directory has no map yet: the watch brings each one (handloco/vulkan/live_map.hpp).
      const bool watched_dir = watched_directory(map, options->watch);
      std::shared_ptr<const render::PointCloud> map_cloud;
      if (map_given && !watched_dir) {
        // Read once: the collision index and, with graphics, the eye renderer share it.
        map_cloud = std::make_shared<const render::PointCloud>(render::load_point_cloud(map, {0.0f, options->pipeline.map_axes}));
        const CollisionMap collision = index_collision_map(*map_cloud, map);
        options->collision_map = collision.index;
        std::cout << "xr: " << describe(collision, map, options->pipeline.collision.enabled) << '\n';
      }
      const xr::XrAppResult result = xr::run_xr_app(model, *options, std::move(map_cloud));
      std::cout << "xr: " << result.frames << " frames from '" << result.runtime << "' -> "
                << (options->out_dir / "trajectory.csv").string() << ", "
                << (options->out_dir / "summary.json").string() << '\n';
      if (!options->record.empty()) std::cout << "xr: recording -> " << options->record.string() << '\n';
      if (!result.graphics.empty()) {
        std::cout << "xr: " << result.frames_rendered << " frames drawn on " << result.graphics << '\n';
      }
      if (result.sessions_begun > 1) {
        std::cout << "xr: the runtime restarted the session " << result.sessions_begun - 1 << " time(s)\n";
      }
      if (result.guided_complete) std::cout << "xr: guided recording complete\n";
      if (options->watch) {
        std::cout << "xr: " << result.map_swaps << " map swap(s); frame work median " << result.median_frame_ms
                  << " ms, worst " << result.worst_frame_ms << " ms, worst at a swap " << result.worst_swap_frame_ms
                  << " ms (swap frames:";
        for (double ms : result.swap_frame_ms) std::cout << ' ' << ms;
        std::cout << " ms), median after the last swap " << result.median_after_swap_ms << " ms, worst while a map "
                  << "loaded " << result.worst_loading_frame_ms << " ms\n";
      }
      if (options->robot) {
        std::cout << "xr: robot (" << options->robot->name() << "); frame work median " << result.median_frame_ms
                  << " ms, worst " << result.worst_frame_ms << " ms\n";
      }
      if (result.interrupted) std::cout << "xr: interrupted (Ctrl-C, SIGTERM); every frame up to it is kept\n";
      if (result.session_lost) {
        std::cerr << "handloco xr: the session was lost before it ended; outputs hold the frames up to the loss\n";
        return kExitBadInput;
      }
      if (result.validation_messages > 0) {
        std::cerr << "handloco xr: " << result.validation_messages << " Vulkan validation message(s) (above)\n";
        return kExitBadInput;
      }
      return kExitOk;
    };
  });
}

}  // namespace handloco::app
