// handloco eval: a model's accuracy, per-class precision / recall / F1 and
// confusion matrix on labelled capture files.

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "command.hpp"
#include "handloco/learn/dataset.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/learn/metrics.hpp"
#include "handloco/pipe/model_file.hpp"
#include "handloco/io/plot.hpp"

namespace handloco::app {

namespace {

struct EvalOptions {
  std::filesystem::path model;
  std::vector<std::filesystem::path> data;
  bool json = false;
  bool salvage = false;
  std::optional<std::filesystem::path> confusion_png;
};

int run_eval(const EvalOptions& o) {
  const GestureModel model = load_model(o.model);
  const LabelledDataset data = load_labelled_dataset(o.data, model.feature_set, model.classes, o.salvage);
  if (data.frames() == 0) {
    throw InputError(o.data.front().string(), 0,
                     "no usable labelled frames to evaluate in the " + std::to_string(o.data.size()) + " file(s)");
  }

  ConfusionMatrix confusion(model.classes.size());
  std::vector<float> probabilities(model.classes.size());
  for (std::size_t i = 0; i < data.frames(); ++i) {
    model.predict(data.features.col(static_cast<Eigen::Index>(i)).data(), probabilities.data());
    const auto predicted =
        static_cast<int>(std::max_element(probabilities.begin(), probabilities.end()) - probabilities.begin());
    confusion.add(data.labels[i], predicted);
  }
  const ClassificationReport report = classification_report(confusion, model.classes);

  if (o.confusion_png) {
    if (o.confusion_png->has_parent_path()) {
      std::error_code error;
      std::filesystem::create_directories(o.confusion_png->parent_path(), error);
      if (error) throw InputError(o.confusion_png->string(), 0, "cannot create its directory: " + error.message());
    }
    write_png(plot::render_confusion_matrix(report.confusion, report.classes,
                                            "confusion: " + o.model.filename().string()),
              *o.confusion_png);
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
    std::cout << out.dump() << '\n';
    return kExitOk;
  }
  std::cout << "eval: " << o.model.string() << " (feature set " << model.feature_set << ") on " << describe(data)
            << "\n\n"
            << format_report(report);
  if (o.confusion_png) std::cout << "\neval: wrote " << o.confusion_png->string() << '\n';
  return kExitOk;
}

}  // namespace

void add_eval_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<EvalOptions>();
  auto* cmd = app.add_subcommand("eval", "Evaluate a model on labelled capture files: accuracy, per-class "
                                         "precision/recall/F1/support, averages, confusion matrix");
  cmd->add_option("--model", o->model, "model JSON (handloco-model/1)")->option_text("FILE REQUIRED")->required();
  cmd->add_option("--data", o->data, "labelled capture CSV v1 files ('excluded' and unlabelled rows are skipped)")
      ->option_text("FILE... REQUIRED")
      ->required()
      ->expected(1, -1);
  add_salvage_flag(cmd, o->salvage);
  cmd->add_flag("--json", o->json,
                "print one JSON object: accuracy, per_class, macro_avg, weighted_avg, confusion (rows true, "
                "columns predicted), classes, frames, excluded, unlabelled, unusable");
  cmd->add_option("--confusion-png", o->confusion_png, "also draw the confusion matrix into this PNG")
      ->option_text("FILE");
  cmd->callback([&action, o] { action = [o] { return run_eval(*o); }; });
}

}  // namespace handloco::app
