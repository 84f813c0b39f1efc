#include "handloco/learn/metrics.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace handloco {

ConfusionMatrix::ConfusionMatrix(std::size_t classes) : size_(classes), counts_(classes * classes, 0) {}

void ConfusionMatrix::add(int truth, int predicted, std::int64_t count) {
  const auto n = static_cast<int>(size_);
  if (truth < 0 || truth >= n || predicted < 0 || predicted >= n) {
    throw std::out_of_range("ConfusionMatrix::add: class (" + std::to_string(truth) + ", " +
                            std::to_string(predicted) + ") outside 0.." + std::to_string(n - 1));
  }
  counts_[static_cast<std::size_t>(truth) * size_ + static_cast<std::size_t>(predicted)] += count;
}

std::int64_t ConfusionMatrix::total() const { return std::accumulate(counts_.begin(), counts_.end(), std::int64_t{0}); }

std::int64_t ConfusionMatrix::row_sum(std::size_t truth) const {
  std::int64_t sum = 0;
  for (std::size_t p = 0; p < size_; ++p) sum += at(truth, p);
  return sum;
}

std::int64_t ConfusionMatrix::column_sum(std::size_t predicted) const {
  std::int64_t sum = 0;
  for (std::size_t t = 0; t < size_; ++t) sum += at(t, predicted);
  return sum;
}

std::vector<std::vector<std::int64_t>> ConfusionMatrix::rows() const {
  std::vector<std::vector<std::int64_t>> out(size_, std::vector<std::int64_t>(size_));
  for (std::size_t t = 0; t < size_; ++t) {
    for (std::size_t p = 0; p < size_; ++p) out[t][p] = at(t, p);
  }
  return out;
}

namespace {

double ratio(std::int64_t numerator, std::int64_t denominator) {
  return denominator == 0 ? 0.0 : static_cast<double>(numerator) / static_cast<double>(denominator);
}

double harmonic_mean(double a, double b) { return a + b == 0.0 ? 0.0 : 2.0 * a * b / (a + b); }

nlohmann::json averages_json(const AveragedMetrics& m) {
  return {{"precision", m.precision}, {"recall", m.recall}, {"f1", m.f1}};
}

}  // namespace

ClassificationReport classification_report(const ConfusionMatrix& confusion, std::vector<std::string> classes) {
  if (classes.size() != confusion.size()) {
    throw std::invalid_argument("classification_report: " + std::to_string(classes.size()) + " class names for a " +
                                std::to_string(confusion.size()) + "-class confusion matrix");
  }
  ClassificationReport r;
  r.classes = std::move(classes);
  r.confusion = confusion.rows();
  r.frames = confusion.total();
  std::int64_t correct = 0;
  const std::size_t n = confusion.size();
  for (std::size_t c = 0; c < n; ++c) {
    const std::int64_t true_positives = confusion.at(c, c);
    correct += true_positives;
    ClassMetrics m;
    m.support = confusion.row_sum(c);
    m.precision = ratio(true_positives, confusion.column_sum(c));
    m.recall = ratio(true_positives, m.support);
    m.f1 = harmonic_mean(m.precision, m.recall);
    r.per_class.push_back(m);
  }
  r.accuracy = ratio(correct, r.frames);
  if (n > 0) {
    for (const ClassMetrics& m : r.per_class) {
      r.macro.precision += m.precision / static_cast<double>(n);
      r.macro.recall += m.recall / static_cast<double>(n);
      r.macro.f1 += m.f1 / static_cast<double>(n);
      const double weight = ratio(m.support, r.frames);
      r.weighted.precision += weight * m.precision;
      r.weighted.recall += weight * m.recall;
      r.weighted.f1 += weight * m.f1;
    }
  }
  return r;
}

nlohmann::json report_to_json(const ClassificationReport& report) {
  nlohmann::json per_class = nlohmann::json::object();
  for (std::size_t c = 0; c < report.classes.size(); ++c) {
    const ClassMetrics& m = report.per_class[c];
    per_class[report.classes[c]] = {
        {"precision", m.precision}, {"recall", m.recall}, {"f1", m.f1}, {"support", m.support}};
  }
  return {{"accuracy", report.accuracy},
          {"per_class", per_class},
          {"macro_avg", averages_json(report.macro)},
          {"weighted_avg", averages_json(report.weighted)},
          {"confusion", report.confusion},
          {"classes", report.classes},
          {"frames", report.frames}};
}

std::string format_report(const ClassificationReport& report) {
  std::size_t name_width = std::string("weighted avg").size();
  for (const std::string& name : report.classes) name_width = std::max(name_width, name.size());
  const int w = static_cast<int>(name_width);
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-*s %9s %9s %9s %9s\n", w, "", "precision", "recall", "f1", "support");
  out += line;
  for (std::size_t c = 0; c < report.classes.size(); ++c) {
    const ClassMetrics& m = report.per_class[c];
    std::snprintf(line, sizeof line, "%-*s %9.4f %9.4f %9.4f %9lld\n", w, report.classes[c].c_str(), m.precision,
                  m.recall, m.f1, static_cast<long long>(m.support));
    out += line;
  }
  out += "\n";
  for (const auto& [name, m] : {std::pair{"macro avg", report.macro}, std::pair{"weighted avg", report.weighted}}) {
    std::snprintf(line, sizeof line, "%-*s %9.4f %9.4f %9.4f %9lld\n", w, name, m.precision, m.recall, m.f1,
                  static_cast<long long>(report.frames));
    out += line;
  }
  std::snprintf(line, sizeof line, "%-*s %9s %9s %9.4f %9lld\n", w, "accuracy", "", "", report.accuracy,
                static_cast<long long>(report.frames));
  out += line;

  // Confusion matrix: a column per predicted class, wide enough for name and counts.
  std::size_t cell = 8;
  for (const std::string& name : report.classes) cell = std::max(cell, name.size() + 1);
  for (const auto& row : report.confusion) {
    for (std::int64_t v : row) cell = std::max(cell, std::to_string(v).size() + 1);
  }
  const int cw = static_cast<int>(cell);
  out += "\nconfusion (rows: true class, columns: predicted)\n";
  std::snprintf(line, sizeof line, "%-*s", w, "");
  out += line;
  for (const std::string& name : report.classes) {
    std::snprintf(line, sizeof line, " %*s", cw, name.c_str());
    out += line;
  }
  out += "\n";
  for (std::size_t t = 0; t < report.classes.size(); ++t) {
    std::snprintf(line, sizeof line, "%-*s", w, report.classes[t].c_str());
    out += line;
    for (std::int64_t v : report.confusion[t]) {
      std::snprintf(line, sizeof line, " %*lld", cw, static_cast<long long>(v));
      out += line;
    }
    out += "\n";
  }
  return out;
}

}  // namespace handloco
