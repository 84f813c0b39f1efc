// trajectory.csv read back (and its errors), and the replay plot: each mode's
// stretch is drawn in its mode's colour, collision frames and homes in theirs.

#include <gtest/gtest.h>

#include <algorithm>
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

// A row of kTrajectoryHeader; `events` is its collision,home pair, the orbit target empty.
std::string row(std::int64_t t_ns, const char* mode, double x, double z, double qy = 0.0, double qw = 1.0,
                const char* events = "0,0") {
  return std::to_string(t_ns) + ",right,fist,1,0,0," + mode + "," + std::to_string(x) + ",0," + std::to_string(z) +
         ",0," + std::to_string(qy) + ",0," + std::to_string(qw) + "," + events + ",,,,0,0\n";
}

// Pixels of `color` in rows [y0, y1) (default: the whole image).
std::size_t count_color(const RgbImage& image, Rgb color, int y0 = 0, int y1 = 1 << 30) {
  std::size_t n = 0;
  for (int y = y0; y < std::min(y1, image.height()); ++y)
    for (int x = 0; x < image.width(); ++x) n += image.at(x, y) == color ? 1 : 0;
  return n;
}

// 90 samples at 90 Hz: fixed for the first `fixed` frames, then translating
// by `dx` to the side and 0.02 m forward a frame.
std::vector<TrajectorySample> straight_run(int fixed, double dx) {
  std::vector<TrajectorySample> samples;
  for (int i = 0; i < 90; ++i) {
    TrajectorySample s;
    s.t_ns = i * 11'111'111LL;
    s.mode = i < fixed ? Mode::Fixed : Mode::Translation;
    const int moved = std::max(0, i - fixed);
    s.view.position = {dx * moved, 0.0, -0.02 * moved};
    samples.push_back(s);
  }
  return samples;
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
                           row(11'000'000, "translation", 0.25, -0.5, 0.0, 1.0, "1,0") +
                           row(22'000'000, "rotation", 0.25, -0.5, 0.38268343, 0.92387953, "0,1");
  const auto samples = read_trajectory(write_text("good.trajectory.csv", text));
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_FALSE(samples[0].collision || samples[0].home);
  EXPECT_TRUE(samples[1].collision);
  EXPECT_FALSE(samples[1].home);
  EXPECT_FALSE(samples[2].collision);
  EXPECT_TRUE(samples[2].home);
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
                .find(":3: 2 fields, the header has 21"),
            std::string::npos);
  EXPECT_NE(expect_input_error(write_text("mode.csv", header + "\n" + row(0, "flying", 0, 0))).find(":2: unknown mode 'flying'"),
            std::string::npos);
  // A trajectory.csv from before the collision and home columns.
  const std::string old_header = "t_ns,hand,gesture,p_fist,p_pointing,p_unknown,mode,view_px,view_py,view_pz,view_qx,"
                                 "view_qy,view_qz,view_qw";
  EXPECT_NE(expect_input_error(write_text("old.csv", old_header + "\n0,right,fist,1,0,0,fixed,0,0,0,0,0,0,1\n"))
                .find(":1: no column 'collision' in the header"),
            std::string::npos);
  EXPECT_NE(expect_input_error(write_text("flag.csv", header + "\n" + row(0, "fixed", 0, 0, 0.0, 1.0, "0,2")))
                .find(":2: column home: '2' is not 0 or 1"),
            std::string::npos);
  const std::string bad = "0,right,fist,1,0,0,fixed,0,abc,0,0,0,0,1,0,0,,,,0,0\n";  // view_py
  EXPECT_NE(expect_input_error(write_text("number.csv", header + "\n" + bad)).find(":2: column view_py: 'abc' is not a number"), std::string::npos);
  EXPECT_NE(expect_input_error(handloco::test::output_dir() / "no_such.csv").find("cannot open"),
            std::string::npos);
}

TEST(TrajectoryPlot, EachModeIsDrawnInItsColourAndOnlyModesThatOccur) {
  std::vector<TrajectorySample> samples = straight_run(30, 0.01);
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

TEST(TrajectoryPlot, CollisionFramesAndHomesAreMarkedAndOnlyWhenThereAreAny) {
  std::vector<TrajectorySample> samples = straight_run(20, -0.01);  // to the upper left, away from the legend
  const RgbImage plain = render_trajectory_plot(samples, "test");
  EXPECT_EQ(count_color(plain, collision_color()), 0u);
  EXPECT_EQ(count_color(plain, home_color()), 0u);

  for (int i = 40; i < 46; ++i) samples[static_cast<std::size_t>(i)].collision = true;
  samples[70].home = true;
  const RgbImage marked = render_trajectory_plot(samples, "test");
  // The panels' rows: the path 0-520, position 520-880, turn 880-1240, mode 1240-1500.
  EXPECT_GT(count_color(marked, collision_color(), 0, 520), 6u * 16);  // a dot per frame, and the legend
  EXPECT_GT(count_color(marked, collision_color(), 1240, 1500), 6u * 16);
  EXPECT_GT(count_color(marked, home_color(), 0, 520), 100u);     // one large dot and the legend
  EXPECT_GT(count_color(marked, home_color(), 520, 880), 100u);   // a dashed line across the panel
  EXPECT_GT(count_color(marked, home_color(), 880, 1240), 100u);
}

TEST(TrajectoryPlot, TeleportsAreMarkedOnThePathAndAcrossTheTimePanels) {
  std::vector<TrajectorySample> samples = straight_run(20, -0.01);
  EXPECT_EQ(count_color(render_trajectory_plot(samples, "test"), teleport_color()), 0u);
  samples[60].teleport = true;
  const RgbImage marked = render_trajectory_plot(samples, "test");
  EXPECT_GT(count_color(marked, teleport_color(), 0, 520), 100u);
  EXPECT_GT(count_color(marked, teleport_color(), 520, 880), 100u);
  EXPECT_GT(count_color(marked, teleport_color(), 1240, 1500), 100u);
}

TEST(TrajectoryRead, TheTeleportColumnIsReadWherePresent) {
  const std::string header(kTrajectoryHeader);
  std::string text = header + "\n" + row(0, "fixed", 0, 0) + row(11'000'000, "fixed", 0, 0);
  text.replace(text.rfind(",0,0\n"), 5, ",1,0\n");  // the second row landed a teleport
  const auto samples = read_trajectory(write_text("teleport.csv", text));
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_FALSE(samples[0].teleport);
  EXPECT_TRUE(samples[1].teleport);
  std::string bad = row(0, "fixed", 0, 0);
  bad.replace(bad.rfind(",0,0"), 4, ",2,0");
  EXPECT_NE(expect_input_error(write_text("teleport_bad.csv", header + "\n" + bad)).find(":2: column teleport: '2' is not 0 or 1"),
            std::string::npos);
}

TEST(TrajectoryPlot, NeedsTwoSamples) {
  EXPECT_THROW((void)render_trajectory_plot({TrajectorySample{}}, "one"), std::invalid_argument);
}
