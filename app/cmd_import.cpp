// handloco import: other hand-data formats -> capture CSV v1.

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "command.hpp"
#include "handloco/import/import_source.hpp"
#include "handloco/synth/derived_orientations.hpp"
#include "path_option.hpp"

namespace handloco::app {

namespace {

struct ImportCommandOptions {
  ImportFormat format = ImportFormat::MediaPipe2d;
  std::filesystem::path in;
  std::filesystem::path out;
  std::optional<Hand> hand;
  std::optional<double> aspect;
  std::optional<double> depth_scale;
  bool derive_orientations = false;
};

std::string counts_text(const ImportSummary& summary) {
  std::string text;
  for (const auto& [label, count] : summary.rows_per_label) {
    text += (text.empty() ? "" : ", ") + (label.empty() ? std::string("unlabeled") : label) + " " + std::to_string(count);
  }
  return text;
}

}  // namespace

void add_import_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<ImportCommandOptions>();
  auto* cmd = app.add_subcommand("import",
                                 "Convert another hand-data format into a capture CSV v1 (positions only where the "
                                 "source has no orientations); see docs/importers.md");
  const std::map<std::string, ImportFormat> formats{{"mediapipe2d", ImportFormat::MediaPipe2d},
                                                    {"mediapipe-asl", ImportFormat::MediaPipeAsl},
                                                    {"handpose", ImportFormat::HandPose},
                                                    {"webxr-csv", ImportFormat::WebXrCsv}};
  cmd->add_option("--from", options->format,
                  "input format: mediapipe2d (Kazuhito00 keypoint.csv, 2-D), mediapipe-asl (graudt "
                  "asl_landmarks_all.csv), handpose (handy-work *.handpose file or directory), webxr-csv (one row "
                  "per WebXR joint, handywork_poses_joints.csv)")
      ->transform(CLI::CheckedTransformer(formats))
      ->option_text("FORMAT REQUIRED")
      ->required();
  add_path_option(cmd, "IN", options->in, "input file (handpose: a file or a directory of *.handpose)")->required();
  add_path_option(cmd, "OUT", options->out, "capture CSV v1 to write (replaced if it exists)")->required();
  const std::map<std::string, Hand> hands{{"left", Hand::Left}, {"right", Hand::Right}};
  cmd->add_option("--hand", options->hand,
                  "MediaPipe formats: the hand the landmarks depict (default: mediapipe2d right, mediapipe-asl left)")
      ->transform(CLI::CheckedTransformer(hands, CLI::ignore_case))
      ->option_text("left|right");
  cmd->add_option("--aspect", options->aspect,
                  "mediapipe-asl: image height / width, undoing MediaPipe's per-axis normalisation (default 0.5625, "
                  "1280 x 720)")
      ->check(CLI::PositiveNumber)
      ->option_text("H/W");
  cmd->add_option("--depth-scale", options->depth_scale,
                  "mediapipe-asl: multiply MediaPipe's relative depth by this (default 1; the set's bones are most "
                  "rigid near 1.5: scripts/asl-depth-scale)")
      ->check(CLI::PositiveNumber)
      ->option_text("S");
  cmd->add_flag("--derive-orientations", options->derive_orientations,
                "give joints without orientations those their positions imply (bone directions, the palm's "
                "normal, the reference hand's twists: docs/importers.md), so the pose model can read a "
                "position-only source");

  cmd->callback([&action, options] {
    action = [options] {
      std::error_code same_error;
      if (std::filesystem::equivalent(options->in, options->out, same_error)) {
        std::cerr << "handloco import: OUT is the input file " << options->in.string()
                  << "; write the capture elsewhere\nRun with --help for usage.\n";
        return kExitUsage;
      }
      ImportOptions import_options;
      import_options.hand = options->hand;
      import_options.aspect = options->aspect;
      import_options.depth_scale = options->depth_scale;
      std::unique_ptr<ImportSource> source;
      try {
        source = open_import_source(options->format, options->in, import_options);
        // A frame the conversion cannot take keeps positions only (the pose model reports it unusable).
        if (options->derive_orientations) {
          source = with_frame_transform(std::move(source), [](HandFrame& frame) { derive_orientations(frame); },
                                        "orientations derived from positions (docs/importers.md)");
        }
      } catch (const std::invalid_argument& error) {
        std::cerr << "handloco import: " << error.what() << "\nRun with --help for usage.\n";
        return kExitUsage;
      }
      const ImportSummary summary = import_capture(*source, options->out, options->in.string());
      std::cout << "import: " << summary.rows << " rows (" << counts_text(summary) << ") -> " << options->out.string()
                << "\nsource: " << summary.metadata.source.value_or("") << '\n';
      return kExitOk;
    };
  });
}

}  // namespace handloco::app
