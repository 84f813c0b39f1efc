// trajectory.csv read back (and its errors), and the replay plot: each mode's
// stretch is drawn in its mode's colour.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "handloco/io/input_error.hpp"
#include "handloco/replay/trajectory_plot.hpp"
#include "handloco/replay/trajectory_writer.hpp"
#include "support/test_output.hpp"

using namespace handloco;

namespace {

std::filesystem::path write_text(const std::string& name, const std::string& text) {
  const auto path = handloco::test::output_dir() / name;
  std::ofstream(path) << text;
  return path;
}

std::string row(std::int64_t t_ns, const char* mode, double x, double z, double qy = 0.0, double qw = 1.0) {
  return std::to_string(t_ns) + ",right,fist,1,0,0," + mode + "," + std::to_string(x) + ",0," + std::to_string(z) +
         ",0," + std::to_string(qy) + ",0," + std::to_string(qw) + "\n";
}

std::size_t count_color(const RgbImage& image, Rgb color) {
  std::size_t n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) n += image.at(x, y) == color ? 1 : 0;
  return n;
}

std::string expect_input_error(const std::filesystem::path& path) {
  try {
    (void)read_trajectory(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return {};
}

}  // namespace

TEST(TrajectoryRead, ReadsWhatTheWriterWrites) {
  const std::string text = std::string(kTrajectoryHeader) + "\n" + row(0, "fixed", 0, 0) +
                           row(11'000'000, "translation", 0.25, -0.5) + row(22'000'000, "rotation", 0.25, -0.5, 0.38268343, 0.92387953);
  const auto samples = read_trajectory(write_text("good.trajectory.csv", text));
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_EQ(samples[1].t_ns, 11'000'000);
  EXPECT_EQ(samples[1].mode, Mode::Translation);
  EXPECT_DOUBLE_EQ(samples[1].view.position.x(), 0.25);
  EXPECT_DOUBLE_EQ(samples[1].view.position.z(), -0.5);
  EXPECT_EQ(samples[2].mode, Mode::Rotation);
  EXPECT_NEAR(samples[2].view.orientation.angularDistance(Eigen::Quaterniond::Identity()), 0.7853981634, 1e-5);
}

TEST(TrajectoryRead, BadFilesNameTheLineAndTheProblem) {
  const std::string header(kTrajectoryHeader);
  EXPECT_NE(expect_input_error(write_text("empty.csv", "")).find("empty file"), std::string::npos);
  EXPECT_NE(expect_input_error(write_text("nomode.csv", "t_ns,view_px\n1,2\n")).find(":1: no column 'mode'"),
            std::string::npos);
  EXPECT_NE(expect_input_error(write_text("short.csv", header + "\n" + row(0, "fixed", 0, 0) + "5,right\n"))
                .find(":3: 2 fields, the header has 14"),
            std::string::npos);
  EXPECT_NE(expect_input_error(write_text("mode.csv", header + "\n" + row(0, "flying", 0, 0))).find(":2: unknown mode 'flying'"),
            std::string::npos);
  const std::string bad = "0,right,fist,1,0,0,fixed,0,abc,0,0,0,0,1\n";  // view_py
  EXPECT_NE(expect_input_error(write_text("number.csv", header + "\n" + bad)).find(":2: column view_py: 'abc' is not a number"), std::string::npos);
  EXPECT_NE(expect_input_error(handloco::test::output_dir() / "no_such.csv").find("cannot open"),
            std::string::npos);
}

TEST(TrajectoryPlot, EachModeIsDrawnInItsColourAndOnlyModesThatOccur) {
  std::vector<TrajectorySample> samples;
  for (int i = 0; i < 90; ++i) {
    TrajectorySample s;
    s.t_ns = i * 11'111'111LL;
    s.mode = i < 30 ? Mode::Fixed : Mode::Translation;
    s.view.position = {i < 30 ? 0.0 : 0.01 * (i - 30), 0.0, i < 30 ? 0.0 : -0.02 * (i - 30)};
    samples.push_back(s);
  }
  const RgbImage only_fixed_and_translation = render_trajectory_plot(samples, "test");
  EXPECT_GT(count_color(only_fixed_and_translation, mode_color(Mode::Translation)), 500u);
  EXPECT_GT(count_color(only_fixed_and_translation, mode_color(Mode::Fixed)), 100u);
  EXPECT_EQ(count_color(only_fixed_and_translation, mode_color(Mode::Rotation)), 0u);

  for (int i = 60; i < 90; ++i) {
    samples[static_cast<std::size_t>(i)].mode = Mode::Rotation;
    samples[static_cast<std::size_t>(i)].view.orientation =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.02 * (i - 60), Eigen::Vector3d::UnitY()));
  }
  const RgbImage with_rotation = render_trajectory_plot(samples, "test");
  EXPECT_GT(count_color(with_rotation, mode_color(Mode::Rotation)), 500u);
  EXPECT_EQ(with_rotation.width(), 900);
  EXPECT_EQ(with_rotation.height(), 520 + 360 + 360 + 260);
}

TEST(TrajectoryPlot, NeedsTwoSamples) {
  EXPECT_THROW((void)render_trajectory_plot({TrajectorySample{}}, "one"), std::invalid_argument);
}
