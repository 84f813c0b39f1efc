// The guided recording's schedule: prompt order, timing, and the labels frames get.

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <stdexcept>

#include "handloco/learn/label_schedule.hpp"

namespace handloco {
namespace {

TEST(LabelSchedule, CyclesFistPointAnythingElseWithRelaxBetween) {
  const LabelSchedule schedule(LabelScheduleParams{2, 4.0, 2.0, 0.5});
  ASSERT_EQ(schedule.prompts().size(), 12u);
  EXPECT_DOUBLE_EQ(schedule.total_seconds(), 2 * (3 * 4.0 + 3 * 2.0));
  const std::vector<std::string> texts = {"MAKE A FIST", "RELAX", "POINT", "RELAX", "ANYTHING ELSE", "RELAX"};
  for (std::size_t i = 0; i < schedule.prompts().size(); ++i) EXPECT_EQ(schedule.prompts()[i].text, texts[i % 6]) << i;
  EXPECT_EQ(schedule.at(1.0)->prompt->text, "MAKE A FIST");
  EXPECT_EQ(schedule.at(5.0)->prompt->text, "RELAX");
  EXPECT_EQ(schedule.at(6.0)->prompt->text, "POINT");  // a prompt starts exactly at its time
  EXPECT_EQ(schedule.at(18.0)->prompt->text, "MAKE A FIST");  // round two
  EXPECT_EQ(schedule.at(18.0)->index, 6);
}

TEST(LabelSchedule, LabelsExcludeTheSettlingStartAndTheRelaxedHand) {
  const LabelSchedule schedule(LabelScheduleParams{1, 4.0, 2.0, 0.5});
  EXPECT_EQ(schedule.at(0.0)->label, "excluded");
  EXPECT_EQ(schedule.at(0.49)->label, "excluded");
  EXPECT_EQ(schedule.at(0.5)->label, "fist");
  EXPECT_EQ(schedule.at(3.99)->label, "fist");
  EXPECT_EQ(schedule.at(4.7)->label, "excluded");  // relax, past its own settle time
  EXPECT_EQ(schedule.at(6.2)->label, "excluded");
  EXPECT_EQ(schedule.at(6.6)->label, "pointing");
  EXPECT_EQ(schedule.at(12.6)->label, "unknown");
  EXPECT_NEAR(schedule.at(13.0)->remaining_s, 3.0, 1e-12);
}

TEST(LabelSchedule, OutsideTheRecordingThereIsNoCue) {
  const LabelSchedule schedule(LabelScheduleParams{1, 4.0, 2.0, 0.5});
  EXPECT_FALSE(schedule.at(-0.01));
  EXPECT_FALSE(schedule.at(18.0));
  EXPECT_FALSE(schedule.at(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_TRUE(schedule.at(17.999));
}

TEST(LabelSchedule, TheDefaultGivesAboutTheReferencesFrameCountAt72Hz) {
  // 6 rounds x 3 gestures x (4 - 0.5) s labelled = 63 s: 4,536 frames at 72 Hz (the
  // reference design trained on 4,312).
  const LabelSchedule schedule;
  std::map<std::string, int> frames;
  for (int k = 0; k < static_cast<int>(schedule.total_seconds() * 72.0); ++k) ++frames[schedule.at(k / 72.0)->label];
  EXPECT_EQ(frames["fist"] + frames["pointing"] + frames["unknown"], 4536);
  EXPECT_EQ(frames["fist"], frames["pointing"]);
  EXPECT_EQ(frames["fist"], frames["unknown"]);
}

TEST(LabelSchedule, BadParametersAreRefused) {
  EXPECT_THROW(LabelSchedule(LabelScheduleParams{0, 4.0, 2.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(LabelSchedule(LabelScheduleParams{1, 0.0, 2.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(LabelSchedule(LabelScheduleParams{1, 4.0, -1.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(LabelSchedule(LabelScheduleParams{1, 4.0, 2.0, 4.0}), std::invalid_argument);
}

}  // namespace
}  // namespace handloco
