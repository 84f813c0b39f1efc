// handloco eval: a model's accuracy, per-class precision / recall / F1 and
// confusion matrix on labelled capture files; what it does at the gesture
// filter's enter probability (false motions, misses); how well its
// probabilities are calibrated (ECE, reliability diagram). The figures are
// those of the pipe's decision: the MLP and the safeguard that checks its
// motions (the interlock by default, as in default_config()); the MLP's own
// figures are printed beside them.

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "command.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/io/plot.hpp"
#include "handloco/learn/dataset.hpp"
#include "handloco/learn/evaluation.hpp"
#include "handloco/learn/ood_gate.hpp"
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
  std::optional<double> enter_probability;  // unset: the config's
  std::filesystem::path config;             // empty: default_config()
  std::string safeguard;                    // empty: the config's (interlock when enabled)
  std::vector<std::filesystem::path> ood_reference;
  double ood_keep = 0.995;
};

nlohmann::json figures_to_json(const DecisionFigures& figures) {
  nlohmann::json out = report_to_json(figures.report);
  if (figures.operating_point) out["operating_point"] = operating_point_to_json(*figures.operating_point);
  out["calibration"] = calibration_to_json(figures.calibration);
  return out;
}

std::string percent_of(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f %%", 100.0 * fraction);
  return buffer;
}

std::string percent(std::int64_t part, std::int64_t whole) {
  return whole == 0 ? "-" : percent_of(static_cast<double>(part) / static_cast<double>(whole));
}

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

  const PipelineParams params = o.config.empty() ? default_config() : load_config(o.config);
  const double enter_probability = o.enter_probability.value_or(params.filter.enter_probability);
  // A safeguard stands in front of the motions: a model without them (train
  // --classes) is evaluated bare unless one is asked for by name.
  const bool motion_classes =
      model.class_index("fist") >= 0 && model.class_index("pointing") >= 0 && model.class_index("unknown") >= 0;
  const std::string safeguard_name =
      !o.safeguard.empty() ? o.safeguard : (params.interlock.enabled && motion_classes ? "interlock" : "none");
  if (safeguard_name != "none" && !motion_classes) {
    throw InputError(o.model.string(), 0,
                     "--safeguard " + safeguard_name + " needs a model with fist, pointing and unknown classes");
  }
  if (!o.ood_reference.empty() && safeguard_name != "ood-gate") {
    throw InputError(o.ood_reference.front().string(), 0, "--ood-reference is for --safeguard ood-gate only");
  }
  Safeguard safeguard;
  std::optional<OodGate> gate;
  if (safeguard_name == "interlock") safeguard.interlock = params.interlock;
  if (safeguard_name == "ood-gate") {
    if (o.ood_reference.empty()) {
      throw InputError(o.model.string(), 0, "--safeguard ood-gate needs --ood-reference (the model's training captures)");
    }
    const LabelledDataset reference = load_labelled_dataset(o.ood_reference, model.feature_set, model.classes, o.salvage);
    gate.emplace(model, reference, o.ood_keep);
    safeguard.ood_gate = &*gate;
  }
  const ModelEvaluation evaluation = evaluate_model(model, data, enter_probability, safeguard);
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
    out["safeguard"] = std::string(evaluation.safeguard);
    if (evaluation.mlp) {
      out["safeguard_vetoes"] = {{"frames", evaluation.vetoed}, {"still_frames", evaluation.vetoed_still}};
      out["mlp"] = figures_to_json(*evaluation.mlp);
    }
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
  std::cout << "\nsafeguard: " << evaluation.safeguard;
  if (evaluation.mlp) {
    const DecisionFigures& raw = *evaluation.mlp;
    std::cout << " (the figures above): it turned the MLP's motion into unknown on " << evaluation.vetoed
              << " frames, " << evaluation.vetoed_still << " of them of a still class\n"
              << "the MLP alone: accuracy " << percent_of(raw.report.accuracy);
    if (raw.operating_point) {
      const OperatingPoint& op = *raw.operating_point;
      std::cout << "; at " << enter_probability << ": false motions " << op.false_motions << " of "
                << op.still_frames << " (" << percent(op.false_motions, op.still_frames) << "), misses "
                << op.misses << " of " << op.motion_frames << " (" << percent(op.misses, op.motion_frames) << ")";
    }
  }
  std::cout << '\n';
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
                "calibration (all of the pipe's decision, safeguard included), safeguard, and with one "
                "safeguard_vetoes and mlp (the MLP alone: the same figures)");
  add_path_option(cmd, "--confusion-png", o->confusion_png, "also draw the confusion matrix into this PNG")
      ->option_text("FILE");
  add_path_option(cmd, "--reliability-png", o->reliability_png,
                  "also draw the reliability diagram (accuracy against top-class probability) into this PNG")
      ->option_text("FILE");
  cmd->add_option("--enter-probability", o->enter_probability,
                  "the gesture filter's enter probability at which false motions and misses are counted "
                  "(default: the config's, 0.9)")
      ->check(CLI::PositiveNumber)
      ->check(CLI::Range(0.0, 1.0));
  add_path_option(cmd, "--config", o->config,
                  "config file (handloco-config/1) whose interlock and enter probability to evaluate "
                  "(default: the defaults)")
      ->option_text("FILE");
  cmd->add_option("--safeguard", o->safeguard,
                  "what checks the MLP's motions before they start: interlock (finger states, the default config's), "
                  "ood-gate (distance to the training data, needs --ood-reference) or none")
      ->check(CLI::IsMember({"interlock", "ood-gate", "none"}));
  add_path_option(cmd, "--ood-reference", o->ood_reference,
                  "with --safeguard ood-gate: the labelled captures the model was trained on")
      ->option_text("FILE...")
      ->expected(1, -1);
  cmd->add_option("--ood-keep", o->ood_keep,
                  "with --safeguard ood-gate: the share of the reference frames of each class the gate lets through")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 1.0));
  cmd->callback([&action, o] { action = [o] { return run_eval(*o); }; });
}

}  // namespace handloco::app
