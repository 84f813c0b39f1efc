// handloco eval: a model's accuracy, per-class precision / recall / F1 and
// confusion matrix on labelled capture files; what it does at the gesture
// filter's enter probability (false motions, misses); how well its
// probabilities are calibrated (ECE, reliability diagram).

#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "command.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/io/plot.hpp"
#include "handloco/learn/dataset.hpp"
#include "handloco/learn/evaluation.hpp"
#include "handloco/learn/reliability_diagram.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/pipe/model_file.hpp"
#include "path_option.hpp"

namespace handloco::app {

namespace {

struct EvalOptions {
  std::filesystem::path model;
  std::vector<std::filesystem::path> data;
  bool json = false;
  bool salvage = false;
  std::optional<std::filesystem::path> confusion_png;
  std::optional<std::filesystem::path> reliability_png;
  double enter_probability = default_config().filter.enter_probability;
};

void write_plot(const RgbImage& image, const std::filesystem::path& path) {
  if (path.has_parent_path()) {
    std::error_code error;
    std::filesystem::create_directories(path.parent_path(), error);
    if (error) throw InputError(path.string(), 0, "cannot create its directory: " + error.message());
  }
  write_png(image, path);
}

int run_eval(const EvalOptions& o) {
  const GestureModel model = load_model(o.model);
  const LabelledDataset data = load_labelled_dataset(o.data, model.feature_set, model.classes, o.salvage);
  if (data.frames() == 0) {
    throw InputError(o.data.front().string(), 0,
                     "no usable labelled frames to evaluate in the " + std::to_string(o.data.size()) + " file(s)");
  }

  const ModelEvaluation evaluation = evaluate_model(model, data, o.enter_probability);
  const ClassificationReport& report = evaluation.report;
  const std::optional<OperatingPoint>& operating_point = evaluation.operating_point;
  const Calibration& calibrated = evaluation.calibration;

  if (o.confusion_png) {
    write_plot(plot::render_confusion_matrix(report.confusion, report.classes,
                                             "confusion: " + o.model.filename().string()),
               *o.confusion_png);
  }
  if (o.reliability_png) {
    write_plot(render_reliability_diagram(calibrated, "reliability: " + o.model.filename().string()),
               *o.reliability_png);
  }

  const nlohmann::json summary = data.summary();
  if (o.json) {
    nlohmann::json out = report_to_json(report);
    out["excluded"] = data.excluded();
    out["unlabelled"] = data.unlabelled();
    out["unusable"] = summary["unusable"];
    out["model"] = o.model.string();
    out["feature_set"] = model.feature_set;
    out["files"] = summary["files"];
    if (operating_point) out["operating_point"] = operating_point_to_json(*operating_point);
    out["calibration"] = calibration_to_json(calibrated);
    std::cout << out.dump() << '\n';
    return kExitOk;
  }
  std::cout << "eval: " << o.model.string() << " (feature set " << model.feature_set << ") on " << describe(data)
            << "\n\n"
            << format_report(report) << '\n'
            << (operating_point ? format_operating_point(*operating_point)
                                : std::string("no operating point: the model has no fist and pointing classes\n"))
            << '\n'
            << format_calibration(calibrated);
  if (o.confusion_png || o.reliability_png) std::cout << '\n';
  for (const auto& png : {o.confusion_png, o.reliability_png}) {
    if (png) std::cout << "eval: wrote " << png->string() << '\n';
  }
  return kExitOk;
}

}  // namespace

void add_eval_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<EvalOptions>();
  auto* cmd = app.add_subcommand("eval", "Evaluate a model on labelled capture files: accuracy, per-class "
                                         "precision/recall/F1/support, averages, confusion matrix; false "
                                         "motions and misses at the filter's enter probability; calibration");
  add_path_option(cmd, "--model", o->model, "model JSON (handloco-model/1)")->option_text("FILE REQUIRED")->required();
  add_path_option(cmd, "--data", o->data, "labelled capture CSV v1 files ('excluded' and unlabelled rows are skipped)")
      ->option_text("FILE... REQUIRED")
      ->required()
      ->expected(1, -1);
  add_salvage_flag(cmd, o->salvage);
  cmd->add_flag("--json", o->json,
                "print one JSON object: accuracy, per_class, macro_avg, weighted_avg, confusion (rows true, "
                "columns predicted), classes, frames, excluded, unlabelled, unusable, operating_point, "
                "calibration");
  add_path_option(cmd, "--confusion-png", o->confusion_png, "also draw the confusion matrix into this PNG")
      ->option_text("FILE");
  add_path_option(cmd, "--reliability-png", o->reliability_png,
                  "also draw the reliability diagram (accuracy against top-class probability) into this PNG")
      ->option_text("FILE");
  cmd->add_option("--enter-probability", o->enter_probability,
                  "the gesture filter's enter probability at which false motions and misses are counted")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->check(CLI::Range(0.0, 1.0));
  cmd->callback([&action, o] { action = [o] { return run_eval(*o); }; });
}

}  // namespace handloco::app
