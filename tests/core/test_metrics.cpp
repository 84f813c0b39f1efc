// Classification metrics against values worked out by hand.

#include <gtest/gtest.h>

#include <regex>
#include <stdexcept>

#include "handloco/learn/metrics.hpp"

using namespace handloco;

namespace {

// rows true, columns predicted:
//             fist pointing unknown   support
//   fist        5      1       0         6
//   pointing    2      3       1         6
//   unknown     0      0       4         4
// predicted:    7      4       5        16
ConfusionMatrix worked_example() {
  ConfusionMatrix m(3);
  const int counts[3][3] = {{5, 1, 0}, {2, 3, 1}, {0, 0, 4}};
  for (int t = 0; t < 3; ++t) {
    for (int p = 0; p < 3; ++p) m.add(t, p, counts[t][p]);
  }
  return m;
}

const std::vector<std::string> kClasses{"fist", "pointing", "unknown"};

}  // namespace

TEST(ConfusionMatrix, CountsRowsAndColumns) {
  const ConfusionMatrix m = worked_example();
  EXPECT_EQ(m.total(), 16);
  EXPECT_EQ(m.at(1, 0), 2);
  EXPECT_EQ(m.row_sum(1), 6);
  EXPECT_EQ(m.column_sum(0), 7);
  EXPECT_EQ(m.rows(), (std::vector<std::vector<std::int64_t>>{{5, 1, 0}, {2, 3, 1}, {0, 0, 4}}));
}

TEST(ConfusionMatrix, RejectsClassesOutsideIt) {
  ConfusionMatrix m(3);
  EXPECT_THROW(m.add(3, 0), std::out_of_range);
  EXPECT_THROW(m.add(0, -1), std::out_of_range);
}

TEST(ClassificationReport, MatchesTheHandWorkedExample) {
  const ClassificationReport r = classification_report(worked_example(), kClasses);
  EXPECT_EQ(r.frames, 16);
  EXPECT_DOUBLE_EQ(r.accuracy, 12.0 / 16.0);

  // fist: P 5/7, R 5/6, F1 = 2PR/(P+R) = 10/13
  EXPECT_DOUBLE_EQ(r.per_class[0].precision, 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(r.per_class[0].recall, 5.0 / 6.0);
  EXPECT_NEAR(r.per_class[0].f1, 10.0 / 13.0, 1e-15);
  EXPECT_EQ(r.per_class[0].support, 6);
  // pointing: P 3/4, R 1/2, F1 3/5
  EXPECT_DOUBLE_EQ(r.per_class[1].precision, 0.75);
  EXPECT_DOUBLE_EQ(r.per_class[1].recall, 0.5);
  EXPECT_NEAR(r.per_class[1].f1, 0.6, 1e-15);
  // unknown: P 4/5, R 1, F1 8/9
  EXPECT_DOUBLE_EQ(r.per_class[2].precision, 0.8);
  EXPECT_DOUBLE_EQ(r.per_class[2].recall, 1.0);
  EXPECT_NEAR(r.per_class[2].f1, 8.0 / 9.0, 1e-15);
  EXPECT_EQ(r.per_class[2].support, 4);

  EXPECT_NEAR(r.macro.precision, (5.0 / 7.0 + 0.75 + 0.8) / 3.0, 1e-15);
  EXPECT_NEAR(r.macro.recall, 7.0 / 9.0, 1e-15);
  EXPECT_NEAR(r.macro.f1, (10.0 / 13.0 + 0.6 + 8.0 / 9.0) / 3.0, 1e-15);
  EXPECT_NEAR(r.weighted.precision, (6 * 5.0 / 7.0 + 6 * 0.75 + 4 * 0.8) / 16.0, 1e-15);
  EXPECT_NEAR(r.weighted.recall, 0.75, 1e-15);  // weighted recall is the accuracy
  EXPECT_NEAR(r.weighted.f1, (6 * 10.0 / 13.0 + 6 * 0.6 + 4 * 8.0 / 9.0) / 16.0, 1e-15);
}

TEST(ClassificationReport, ZeroDenominatorsGiveZero) {
  // "pointing" never predicted and never true; "unknown" predicted but never true.
  ConfusionMatrix m(3);
  m.add(0, 0, 3);
  m.add(0, 2, 1);
  const ClassificationReport r = classification_report(m, kClasses);
  EXPECT_DOUBLE_EQ(r.per_class[1].precision, 0.0);
  EXPECT_DOUBLE_EQ(r.per_class[1].recall, 0.0);
  EXPECT_DOUBLE_EQ(r.per_class[1].f1, 0.0);
  EXPECT_DOUBLE_EQ(r.per_class[2].precision, 0.0);
  EXPECT_DOUBLE_EQ(r.per_class[2].recall, 0.0);
  EXPECT_DOUBLE_EQ(r.per_class[0].precision, 1.0);
  EXPECT_DOUBLE_EQ(r.per_class[0].recall, 0.75);
  // Macro counts every class, also those without support.
  EXPECT_NEAR(r.macro.recall, 0.75 / 3.0, 1e-15);
  EXPECT_NEAR(r.weighted.recall, 0.75, 1e-15);

  const ClassificationReport empty = classification_report(ConfusionMatrix(3), kClasses);
  EXPECT_EQ(empty.frames, 0);
  EXPECT_DOUBLE_EQ(empty.accuracy, 0.0);
  EXPECT_DOUBLE_EQ(empty.weighted.f1, 0.0);
}

TEST(ClassificationReport, NeedsOneNamePerClass) {
  EXPECT_THROW(classification_report(ConfusionMatrix(3), {"a", "b"}), std::invalid_argument);
}

TEST(ClassificationReport, JsonHasTheDocumentedShape) {
  const nlohmann::json j = report_to_json(classification_report(worked_example(), kClasses));
  EXPECT_DOUBLE_EQ(j["accuracy"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(j["per_class"]["pointing"]["recall"].get<double>(), 0.5);
  EXPECT_EQ(j["per_class"]["unknown"]["support"].get<int>(), 4);
  EXPECT_EQ(j["confusion"][1], (nlohmann::json{2, 3, 1}));
  EXPECT_EQ(j["classes"], (nlohmann::json{"fist", "pointing", "unknown"}));
  EXPECT_EQ(j["frames"].get<int>(), 16);
  EXPECT_NEAR(j["macro_avg"]["recall"].get<double>(), 7.0 / 9.0, 1e-15);
  EXPECT_TRUE(j.contains("weighted_avg"));
}

TEST(ClassificationReport, TextShowsEveryClassAndTheMatrix) {
  const std::string text = format_report(classification_report(worked_example(), kClasses));
  EXPECT_TRUE(std::regex_search(text, std::regex("pointing +0\\.7500 +0\\.5000 +0\\.6000 +6\n"))) << text;
  EXPECT_NE(text.find("accuracy"), std::string::npos);
  EXPECT_NE(text.find("macro avg"), std::string::npos);
  EXPECT_NE(text.find("weighted avg"), std::string::npos);
  EXPECT_NE(text.find("rows: true class, columns: predicted"), std::string::npos);
  // The matrix row of "pointing": 2 3 1.
  EXPECT_TRUE(std::regex_search(text, std::regex("\npointing +2 +3 +1\n"))) << text;
}
