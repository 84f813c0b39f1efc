#pragma once
// Classification metrics: a confusion matrix and what follows from it
// (accuracy, per-class precision / recall / F1 / support, macro and weighted
// averages), as `handloco eval` and the trainer report them.
//
// Conventions (as scikit-learn's with zero_division=0): a ratio whose
// denominator is zero is 0 (precision of a class never predicted, recall of a
// class with no support, F1 when precision + recall is 0, accuracy of an empty
// matrix). Macro averages weigh every class equally, also classes without
// support; weighted averages weigh each class by its support.

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace handloco {

// Counts per (true class, predicted class): rows are the truth, columns the prediction.
class ConfusionMatrix {
 public:
  explicit ConfusionMatrix(std::size_t classes);

  // Throws std::out_of_range for a class index outside [0, size()).
  void add(int truth, int predicted, std::int64_t count = 1);

  std::size_t size() const { return size_; }
  std::int64_t at(std::size_t truth, std::size_t predicted) const { return counts_[truth * size_ + predicted]; }
  std::int64_t total() const;
  std::int64_t row_sum(std::size_t truth) const;      // the support of `truth`
  std::int64_t column_sum(std::size_t predicted) const;  // how often `predicted` was predicted
  std::vector<std::vector<std::int64_t>> rows() const;

 private:
  std::size_t size_;
  std::vector<std::int64_t> counts_;  // row-major
};

struct ClassMetrics {
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
  std::int64_t support = 0;  // frames whose true class this is
};

struct AveragedMetrics {
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
};

struct ClassificationReport {
  std::vector<std::string> classes;
  std::vector<std::vector<std::int64_t>> confusion;  // [true][predicted]
  std::int64_t frames = 0;
  double accuracy = 0.0;
  std::vector<ClassMetrics> per_class;  // in the order of `classes`
  AveragedMetrics macro;
  AveragedMetrics weighted;
};

// Throws std::invalid_argument unless there is one class name per row.
ClassificationReport classification_report(const ConfusionMatrix& confusion, std::vector<std::string> classes);

// {"accuracy", "per_class": {name: {precision, recall, f1, support}}, "macro_avg",
//  "weighted_avg", "confusion", "classes", "frames"}
nlohmann::json report_to_json(const ClassificationReport& report);

// A plain-text table: per-class rows, the averages, accuracy and the confusion
// matrix (rows true, columns predicted), for a terminal.
std::string format_report(const ClassificationReport& report);

}  // namespace handloco
