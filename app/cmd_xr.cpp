// handloco xr: the live pipe on an OpenXR runtime (a headset, or
// xr/replay_runtime replaying a recording: docs/xr.md).

#include <iostream>
#include <memory>

#include "command.hpp"
#include "handloco/config.hpp"
#include "handloco/model_file.hpp"
#include "handloco/xr/xr_app.hpp"

namespace handloco::app {

void add_xr_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<xr::XrAppOptions>();
  auto config = std::make_shared<std::filesystem::path>();
  auto* cmd = app.add_subcommand("xr",
                                 "Run the per-frame pipe live on the active OpenXR runtime (XR_EXT_hand_tracking): "
                                 "both hands -> MLP -> gesture filter -> locomotion -> comfort; writes "
                                 "DIR/trajectory.csv");
  cmd->add_option("--model", options->model, "model JSON (handloco-model/1)")->option_text("FILE REQUIRED")->required();
  cmd->add_option("--out", options->out_dir, "output directory for trajectory.csv")
      ->option_text("DIR REQUIRED")
      ->required();
  cmd->add_option("--config", *config, "config JSON (handloco-config/1)")
      ->option_text("FILE (default: the built-in defaults)");
  cmd->add_option("--record", options->record,
                  "also record both hands and the head as a capture CSV v1 (written as it goes to FILE.partial)")
      ->option_text("OUT.capture.csv");
  cmd->add_flag("--headless", options->headless,
                "no graphics (XR_MND_headless); this build has no graphics path yet, so it always runs headless");
  cmd->callback([&action, options, config] {
    action = [options, config] {
      options->pipeline = config->empty() ? default_config() : load_config(*config);
      const GestureModel model = load_model(options->model);
      const xr::XrAppResult result = xr::run_xr_app(model, *options);
      std::cout << "xr: " << result.frames << " frames from '" << result.runtime << "' -> "
                << (options->out_dir / "trajectory.csv").string() << '\n';
      if (!options->record.empty()) std::cout << "xr: recording -> " << options->record.string() << '\n';
      if (result.interrupted) std::cout << "xr: ended by SIGINT/SIGTERM; every frame up to it is kept\n";
      if (result.session_lost) {
        std::cerr << "handloco xr: the session was lost before it ended; outputs hold the frames up to the loss\n";
        return kExitBadInput;
      }
      return kExitOk;
    };
  });
}

}  // namespace handloco::app
