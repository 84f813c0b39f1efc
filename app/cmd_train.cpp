// handloco train: the reference recipe (core/include/handloco/learn/trainer.hpp) on capture files.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "handloco/io/atomic_file.hpp"
#include "handloco/learn/dataset.hpp"
#include "handloco/pipe/feature_sets.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/pipe/model_file.hpp"
#include "handloco/io/plot.hpp"
#include "handloco/learn/trainer.hpp"
#include "path_option.hpp"

namespace handloco::app {

namespace {

struct TrainOptions {
  std::vector<std::filesystem::path> data;
  std::filesystem::path out;
  std::string feature_set = "paper168";
  std::vector<std::string> classes = default_gesture_classes();
  std::optional<std::filesystem::path> init;
  std::optional<std::filesystem::path> history_dir;
  bool salvage = false;
  TrainRecipe recipe;
  // Set when the option was given, to tell "the default" from "asked for" with --init.
  CLI::Option* feature_set_option = nullptr;
  CLI::Option* classes_option = nullptr;
  CLI::Option* hidden_option = nullptr;
};

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%6.2f%%", 100.0 * fraction);
  return text;
}

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& item : items) s += (s.empty() ? "" : ",") + item;
  return s;
}

std::vector<int> hidden_of(const GestureModel& model) {
  std::vector<int> hidden;
  for (std::size_t i = 0; i + 1 < model.mlp.layers().size(); ++i) {
    hidden.push_back(static_cast<int>(model.mlp.layers()[i].out()));
  }
  return hidden;
}

// --init: the model fixes feature set, classes and layer sizes; a conflicting option is an error.
void check_init_model(const GestureModel& model, const TrainOptions& o) {
  const std::string file = o.init->string();
  if (o.feature_set_option->count() > 0 && o.feature_set != model.feature_set) {
    throw InputError(file, 0, "the model's feature set is '" + model.feature_set + "' but --feature-set is '" +
                                  o.feature_set + "' (fine-tuning keeps the model's)");
  }
  if (o.classes_option->count() > 0 && o.classes != model.classes) {
    throw InputError(file, 0, "the model's classes are " + join(model.classes) + " but --classes is " +
                                  join(o.classes) + " (fine-tuning keeps the model's)");
  }
  if (o.hidden_option->count() > 0 && o.recipe.hidden != hidden_of(model)) {
    std::string sizes;
    for (int h : hidden_of(model)) sizes += (sizes.empty() ? "" : ",") + std::to_string(h);
    throw InputError(file, 0, "the model's hidden layers are " + sizes + "; --hidden cannot change them when fine-tuning");
  }
  const auto& layers = model.mlp.layers();
  if (layers.back().activation != Activation::Softmax) {
    throw InputError(file, 0, "cannot fine-tune: the last layer is not softmax");
  }
  for (std::size_t i = 0; i + 1 < layers.size(); ++i) {
    if (layers[i].activation == Activation::Softmax) throw InputError(file, 0, "cannot fine-tune: softmax inside");
  }
}

void write_history_csv(const std::vector<EpochRecord>& history, const std::filesystem::path& path) {
  std::string text = "epoch,train_loss,train_acc,val_loss,val_acc,seconds\n";
  char line[256];
  for (const EpochRecord& r : history) {
    std::snprintf(line, sizeof line, "%d,%.9g,%.9g,%.9g,%.9g,%.4f\n", r.epoch, r.train_loss, r.train_accuracy,
                  r.validation_loss, r.validation_accuracy, r.seconds);
    text += line;
  }
  write_file_atomically(path, text);
}

// Loss over accuracy, both against the epoch, with the kept epoch marked.
RgbImage history_plot(const TrainingResult& result, const std::string& title) {
  std::vector<double> epoch, train_loss, val_loss, train_acc, val_acc;
  for (const EpochRecord& r : result.history) {
    epoch.push_back(r.epoch);
    train_loss.push_back(r.train_loss);
    val_loss.push_back(r.validation_loss);
    train_acc.push_back(100.0 * r.train_accuracy);
    val_acc.push_back(100.0 * r.validation_accuracy);
  }
  const double last = std::max(2.0, epoch.empty() ? 2.0 : epoch.back());
  const plot::Marker best{static_cast<double>(result.best_epoch), "kept: epoch " + std::to_string(result.best_epoch),
                          colors::kGrey};
  plot::LineChart loss;
  loss.title = title;
  loss.x_label = "epoch";
  loss.y_label = "cross-entropy loss";
  loss.series = {{"train", epoch, train_loss}, {"validation", epoch, val_loss}};
  loss.markers = {best};
  loss.x_min = 1;
  loss.x_max = last;
  loss.y_min = 0;
  plot::LineChart accuracy = loss;
  accuracy.title = "";
  accuracy.y_label = "accuracy (%)";
  accuracy.series = {{"train", epoch, train_acc}, {"validation", epoch, val_acc}};
  accuracy.y_min.reset();
  accuracy.y_max = 100;
  const RgbImage top = plot::render_line_chart(loss);
  const RgbImage bottom = plot::render_line_chart(accuracy);
  RgbImage image(top.width(), top.height() + bottom.height());
  plot::blit(image, top, 0, 0);
  plot::blit(image, bottom, 0, top.height());
  return image;
}

int run_train(TrainOptions& o) {
  TrainRecipe& recipe = o.recipe;
  try {
    recipe.validate();
  } catch (const std::invalid_argument& error) {
    std::cerr << "handloco train: " << error.what() << "\nRun with --help for usage.\n";
    return kExitUsage;
  }
  if (find_feature_set(o.feature_set) == nullptr) {
    std::cerr << "handloco train: unknown --feature-set '" << o.feature_set << "'\n";
    return kExitUsage;
  }

  std::optional<GestureModel> init;
  if (o.init) {
    init = load_model(*o.init);
    check_init_model(*init, o);
    o.feature_set = init->feature_set;
    o.classes = init->classes;
  }

  const LabelledDataset data = load_labelled_dataset(o.data, o.feature_set, o.classes, o.salvage);
  std::cout << "train: " << describe(data) << '\n';
  if (data.frames() == 0) {
    throw InputError(o.data.front().string(), 0,
                     "no usable labelled frames in the " + std::to_string(o.data.size()) + " data file(s)");
  }
  const std::vector<std::int64_t> counts = data.frames_per_class();
  for (std::size_t c = 0; c < counts.size(); ++c) {
    if (counts[c] == 0) std::cout << "train: warning: no frames of class '" << data.classes[c] << "'\n";
  }
  std::cout << "train: feature set " << data.feature_set << ", " << (init ? "fine-tuning " + o.init->string() : "fresh")
            << ", seed " << recipe.seed << '\n';

  double best_so_far = INFINITY;
  const auto progress = [&](const EpochRecord& r) {
    const bool best = r.validation_loss < best_so_far;
    if (best) best_so_far = r.validation_loss;
    char line[256];
    std::snprintf(line, sizeof line, "epoch %3d/%d  train loss %.4f acc %s  val loss %.4f acc %s  %7.2f s%s\n",
                  r.epoch, recipe.epochs, r.train_loss, percent(r.train_accuracy).c_str(), r.validation_loss,
                  percent(r.validation_accuracy).c_str(), r.seconds, best ? "  *" : "");
    std::cout << line << std::flush;
  };
  TrainingResult result = [&] {
    try {
      return train_gesture_model(data, recipe, init ? &*init : nullptr, progress);
    } catch (const std::invalid_argument& error) {  // too few frames, divergence: about the data
      throw InputError(o.data.front().string(), 0, error.what());
    }
  }();
  if (o.init) result.model.metadata["init"] = o.init->string();

  const std::filesystem::path history_dir =
      o.history_dir ? *o.history_dir : std::filesystem::path(o.out).replace_extension(".history");
  std::error_code error;
  std::filesystem::create_directories(history_dir, error);
  if (error) throw InputError(history_dir.string(), 0, "cannot create the history directory: " + error.message());
  if (o.out.has_parent_path()) std::filesystem::create_directories(o.out.parent_path(), error);
  if (error) throw InputError(o.out.string(), 0, "cannot create its directory: " + error.message());
  write_history_csv(result.history, history_dir / "history.csv");
  write_png(history_plot(result, "training: " + o.out.filename().string()), history_dir / "history.png");
  write_png(plot::render_confusion_matrix(result.validation.confusion, result.validation.classes,
                                          "validation split, epoch " + std::to_string(result.best_epoch)),
            history_dir / "validation-confusion.png");
  save_model(result.model, o.out);

  const EpochRecord& kept = result.history[static_cast<std::size_t>(result.best_epoch - 1)];
  std::cout << "train: kept epoch " << result.best_epoch << " of " << result.history.size()
            << (result.stopped_early ? " (early stop)" : "") << (result.diverged ? " (diverged after it)" : "")
            << ": val loss " << kept.validation_loss << ", val accuracy " << percent(result.validation.accuracy)
            << " on " << result.validation_frames << " frames (" << result.train_frames << " trained)\n"
            << "train: wrote " << o.out.string() << ", " << (history_dir / "history.csv").string() << ", "
            << (history_dir / "history.png").string() << ", " << (history_dir / "validation-confusion.png").string()
            << '\n';
  return kExitOk;
}

}  // namespace

void add_train_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<TrainOptions>();
  TrainRecipe& r = o->recipe;
  auto* cmd = app.add_subcommand(
      "train", "Train a gesture MLP on labelled capture files with the reference recipe (stratified split, "
               "Adam, early stopping); writes the model, history.csv, history.png and validation-confusion.png");
  add_path_option(cmd, "--data", o->data, "labelled capture CSV v1 files ('excluded' and unlabelled rows are skipped)")
      ->option_text("FILE... REQUIRED")
      ->required()
      ->expected(1, -1);
  add_path_option(cmd, "--out", o->out, "the model file to write (handloco-model/1 JSON)")
      ->option_text("FILE REQUIRED")
      ->required();
  o->feature_set_option =
      cmd->add_option("--feature-set", o->feature_set, "the features the model reads")->option_text("NAME (default: paper168)");
  o->classes_option = cmd->add_option("--classes", o->classes, "output classes, in order")
                          ->delimiter(',')
                          ->option_text("A,B,... (default: fist,pointing,unknown)");
  o->hidden_option = cmd->add_option("--hidden", r.hidden, "hidden layer sizes")
                         ->delimiter(',')
                         ->option_text("N,N,... (default: 128,64)");
  cmd->add_option("--epochs", r.epochs, "most epochs")->option_text("N (default: 100)");
  cmd->add_option("--batch", r.batch_size, "mini-batch size")->option_text("N (default: 32)");
  cmd->add_option("--lr", r.learning_rate, "Adam learning rate")->option_text("X (default: 1e-3)");
  cmd->add_option("--beta1", r.beta1, "Adam beta1")->option_text("X (default: 0.9)");
  cmd->add_option("--beta2", r.beta2, "Adam beta2")->option_text("X (default: 0.999)");
  cmd->add_option("--epsilon", r.epsilon, "Adam epsilon")->option_text("X (default: 1e-8)");
  cmd->add_option("--patience", r.patience, "early stopping: epochs without a lower validation loss (0: off)")
      ->option_text("N (default: 10)");
  cmd->add_option("--val-fraction", r.validation_fraction, "share of each class held out for validation")
      ->option_text("X (default: 0.2)");
  cmd->add_option("--seed", r.seed, "seed of split, init and shuffles (same seed + data on the same CPU kernels: same model bytes)")
      ->option_text("N (default: 1)");
  cmd->add_option("--std-floor", r.std_floor, "smallest std used to normalise an input (constant inputs become 0)")
      ->option_text("X (default: 1e-3)");
  add_path_option(cmd, "--init", o->init, "fine-tune this model (same feature set and classes) instead of starting fresh")
      ->option_text("MODEL");
  add_salvage_flag(cmd, o->salvage);
  add_path_option(cmd, "--history", o->history_dir, "where history.csv and the plots go")
      ->option_text("DIR (default: the --out path with extension .history)");
  cmd->callback([&action, o] { action = [o] { return run_train(*o); }; });
}

}  // namespace handloco::app
