// The filter's threshold per frame: outcomes, false motions and misses on frames
// worked out by hand.

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "handloco/learn/operating_point.hpp"

using namespace handloco;

namespace {

const std::vector<std::string> kClasses{"fist", "pointing", "unknown"};

OperatingPointCounter counter(double enter = 0.9) { return OperatingPointCounter(kClasses, 0, 1, enter); }

void add(OperatingPointCounter& c, int truth, std::vector<float> p) { c.add(truth, p); }

}  // namespace

TEST(OperatingPoint, CountsWhatTheThresholdStarts) {
  OperatingPointCounter c = counter();
  add(c, 0, {0.95f, 0.03f, 0.02f});  // fist engaged
  add(c, 0, {0.85f, 0.10f, 0.05f});  // fist argmax but below 0.9: a miss with no motion
  add(c, 0, {0.02f, 0.97f, 0.01f});  // fist read as pointing: a miss and a wrong motion
  add(c, 1, {0.00f, 0.91f, 0.09f});  // pointing above the threshold: engaged
  add(c, 2, {0.60f, 0.10f, 0.30f});  // unknown, argmax fist, below the threshold: still
  add(c, 2, {0.05f, 0.92f, 0.03f});  // unknown read as pointing: a false motion
  add(c, 2, {0.01f, 0.01f, 0.98f});
  const OperatingPoint& r = c.result();
  EXPECT_EQ(r.outcomes[0], (std::array<std::int64_t, 3>{1, 1, 1}));
  EXPECT_EQ(r.outcomes[1], (std::array<std::int64_t, 3>{0, 1, 0}));
  EXPECT_EQ(r.outcomes[2], (std::array<std::int64_t, 3>{0, 1, 2}));
  EXPECT_EQ(r.motion_frames, 4);
  EXPECT_EQ(r.misses, 2);
  EXPECT_EQ(r.wrong_motions, 1);
  EXPECT_EQ(r.still_frames, 3);
  EXPECT_EQ(r.false_motions, 1);
  EXPECT_DOUBLE_EQ(r.miss_rate(), 0.5);
  EXPECT_DOUBLE_EQ(r.false_motion_rate(), 1.0 / 3.0);
}

TEST(OperatingPoint, ALowerThresholdTradesMissesForFalseMotions) {
  const std::vector<std::pair<int, std::vector<float>>> frames{
      {0, {0.85f, 0.10f, 0.05f}}, {2, {0.60f, 0.10f, 0.30f}}, {2, {0.10f, 0.10f, 0.80f}}};
  OperatingPointCounter strict = counter(0.9), loose = counter(0.5);
  for (const auto& [truth, p] : frames) {
    strict.add(truth, p);
    loose.add(truth, p);
  }
  EXPECT_EQ(strict.result().misses, 1);
  EXPECT_EQ(strict.result().false_motions, 0);
  EXPECT_EQ(loose.result().misses, 0);
  EXPECT_EQ(loose.result().false_motions, 1);
}

TEST(OperatingPoint, BelowOneHalfTheLargerMotionClassWins) {
  OperatingPointCounter c = counter(0.3);
  add(c, 2, {0.35f, 0.45f, 0.20f});
  EXPECT_EQ(c.result().outcomes[2], (std::array<std::int64_t, 3>{0, 1, 0}));
}

TEST(OperatingPoint, ExtraClassesAreStillClasses) {
  OperatingPointCounter c({"unknown", "pointing", "wave", "fist"}, 3, 1, 0.9);
  add(c, 2, {0.0f, 0.0f, 0.05f, 0.95f});  // a wave read as fist: a false motion
  add(c, 3, {0.0f, 0.0f, 0.0f, 1.0f});
  EXPECT_EQ(c.result().still_frames, 1);
  EXPECT_EQ(c.result().false_motions, 1);
  EXPECT_EQ(c.result().motion_frames, 1);
  EXPECT_EQ(c.result().misses, 0);
}

TEST(OperatingPoint, JsonCarriesTheRatesAndTheTable) {
  OperatingPointCounter c = counter();
  add(c, 2, {0.05f, 0.92f, 0.03f});
  add(c, 1, {0.05f, 0.92f, 0.03f});
  const nlohmann::json j = operating_point_to_json(c.result());
  EXPECT_DOUBLE_EQ(j["enter_probability"].get<double>(), 0.9);
  EXPECT_EQ(j["false_motions"], 1);
  EXPECT_EQ(j["false_motion_rate"], 1.0);
  EXPECT_EQ(j["miss_rate"], 0.0);
  EXPECT_EQ(j["outcomes"]["columns"], (nlohmann::json{"fist", "pointing", "none"}));
  EXPECT_EQ(j["outcomes"]["rows"]["unknown"], (nlohmann::json{0, 1, 0}));
  EXPECT_NE(format_operating_point(c.result()).find("false motions 1 of 1 still frames (100.00 %)"),
            std::string::npos);
}

TEST(OperatingPoint, RefusesWhatItCannotCount) {
  EXPECT_THROW(OperatingPointCounter(kClasses, 0, 0, 0.9), std::invalid_argument);
  EXPECT_THROW(OperatingPointCounter(kClasses, 0, 3, 0.9), std::invalid_argument);
  EXPECT_THROW(OperatingPointCounter(kClasses, 0, 1, 0.0), std::invalid_argument);
  EXPECT_THROW(OperatingPointCounter(kClasses, 0, 1, 1.5), std::invalid_argument);
  OperatingPointCounter c = counter();
  const std::vector<float> two{0.5f, 0.5f};
  EXPECT_THROW(c.add(0, two), std::invalid_argument);
  const std::vector<float> three{0.5f, 0.3f, 0.2f};
  EXPECT_THROW(c.add(3, three), std::invalid_argument);
  EXPECT_THROW(c.add(-1, three), std::invalid_argument);
}
