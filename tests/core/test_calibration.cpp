// Calibration against values worked out by hand, and its reliability diagram.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "handloco/learn/calibration.hpp"
#include "handloco/learn/reliability_diagram.hpp"
#include "handloco/io/plot.hpp"

using namespace handloco;

TEST(Calibration, ExpectedAndMaximumErrorByHand) {
  CalibrationCounter c(10);
  // bin [0.9, 1.0]: confidences 0.95, 0.95, 1.0, 0.9 (mean 0.95), 3 of 4 right: gap 0.2
  c.add(0.95, true);
  c.add(0.95, true);
  c.add(1.0, true);
  c.add(0.9, false);
  // bin [0.5, 0.6): 0.55 twice (mean 0.55), 1 of 2 right: gap 0.05
  c.add(0.55, true);
  c.add(0.55, false);
  const Calibration r = c.result();
  ASSERT_EQ(r.bins.size(), 10u);
  EXPECT_EQ(r.frames, 6);
  EXPECT_EQ(r.bins[9].frames, 4);
  EXPECT_NEAR(r.bins[9].mean_confidence, 0.95, 1e-12);
  EXPECT_NEAR(r.bins[9].accuracy, 0.75, 1e-12);
  EXPECT_EQ(r.bins[5].frames, 2);
  EXPECT_NEAR(r.bins[5].accuracy, 0.5, 1e-12);
  EXPECT_EQ(r.bins[0].frames, 0);
  EXPECT_NEAR(r.ece, (4 * 0.2 + 2 * 0.05) / 6, 1e-12);
  EXPECT_NEAR(r.mce, 0.2, 1e-12);
  EXPECT_NEAR(r.bins[3].lower, 0.3, 1e-12);
  EXPECT_NEAR(r.bins[3].upper, 0.4, 1e-12);
}

TEST(Calibration, ACalibratedModelScoresZero) {
  CalibrationCounter c(4);
  for (int i = 0; i < 4; ++i) c.add(0.75, i != 0);  // 75 % sure, 75 % right
  c.add(1.0, true);
  EXPECT_NEAR(c.result().ece, 0.0, 1e-12);
  EXPECT_NEAR(c.result().mce, 0.0, 1e-12);
}

TEST(Calibration, RefusesOutOfRangeConfidences) {
  EXPECT_THROW(CalibrationCounter(0), std::invalid_argument);
  CalibrationCounter c;
  EXPECT_THROW(c.add(-0.01, true), std::invalid_argument);
  EXPECT_THROW(c.add(1.01, true), std::invalid_argument);
  EXPECT_THROW(c.add(std::numeric_limits<double>::quiet_NaN(), true), std::invalid_argument);
  EXPECT_EQ(c.result().frames, 0);
  EXPECT_EQ(c.result().ece, 0.0);
}

TEST(Calibration, JsonAndTextNameTheFigures) {
  CalibrationCounter c(10);
  c.add(0.95, false);
  const Calibration r = c.result();
  const nlohmann::json j = calibration_to_json(r);
  EXPECT_NEAR(j["ece"].get<double>(), 0.95, 1e-12);
  EXPECT_EQ(j["bins"].size(), 10u);
  EXPECT_EQ(j["bins"][9]["frames"], 1);
  const std::string text = format_calibration(r);
  EXPECT_NE(text.find("ECE 0.9500"), std::string::npos) << text;
  EXPECT_NE(text.find("[0.90, 1.00]"), std::string::npos) << text;
  EXPECT_EQ(text.find("[0.00, 0.10)"), std::string::npos) << "empty bins are left out:\n" << text;
}

namespace {

std::size_t pixels_of(const RgbImage& image, Rgb color) {
  std::size_t n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) n += image.at(x, y) == color ? 1 : 0;
  }
  return n;
}

}  // namespace

TEST(ReliabilityDiagram, DrawsTheBinsItHas) {
  CalibrationCounter over_confident(10), empty(10);
  for (int i = 0; i < 10; ++i) over_confident.add(0.97, i < 6);
  const RgbImage drawn = render_reliability_diagram(over_confident.result(), "reliability");
  const RgbImage nothing = render_reliability_diagram(empty.result(), "reliability");
  EXPECT_EQ(drawn.width(), 900);
  EXPECT_EQ(drawn.height(), 620);
  // the accuracy step and its dot appear only where a bin has frames
  EXPECT_GT(pixels_of(drawn, plot::kPalette[0]), 20u);
  EXPECT_GT(pixels_of(drawn, plot::kPalette[3]), 10u);
  EXPECT_LT(pixels_of(nothing, plot::kPalette[3]), pixels_of(drawn, plot::kPalette[3]));
  EXPECT_EQ(render_reliability_diagram(over_confident.result(), "reliability").bytes(), drawn.bytes());
}
