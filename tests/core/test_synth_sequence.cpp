// Sequences: labels at the documented onsets, wrist motions, dropouts,
// timestamps, determinism, the demo session and the synth capture files.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/test_synth_helpers.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/synth/demo.hpp"
#include "handloco/synth/frames.hpp"
#include "handloco/synth/sequence.hpp"
#include "support/test_output.hpp"

namespace handloco::synth {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// relaxed (0..1 s) -> fist (transition 1.0..1.2 s, held to 3 s), no sway.
HandTrack two_segments() {
  HandTrack t;
  t.skeleton = reference_skeleton();
  t.sway_angle_deg = t.sway_position_m = t.sway_rotation_deg = 0.0f;
  Segment a;
  a.family = Family::Relaxed;
  a.pose = canonical_pose(Family::Relaxed);
  a.label = "unknown";
  a.end_ns = 1000 * kMs;
  Segment b;
  b.family = Family::Fist;
  b.pose = canonical_pose(Family::Fist);
  b.label = "fist";
  b.start_ns = 1000 * kMs;
  b.transition_ns = 200 * kMs;
  b.end_ns = 3000 * kMs;
  t.segments = {a, b};
  return t;
}

TEST(SequenceLabels, SwitchAtTheDocumentedInstantsExactly) {
  const HandTrack t = two_segments();
  const std::int64_t s = 1000 * kMs, T = 200 * kMs;
  EXPECT_EQ(state_at(t, s - 1).label, "unknown");
  EXPECT_EQ(state_at(t, s).label, "unknown");
  EXPECT_EQ(state_at(t, s + T / 4 - 1).label, "unknown");  // first quarter: the old label
  EXPECT_EQ(state_at(t, s + T / 4).label, "excluded");     // middle half: excluded
  EXPECT_EQ(state_at(t, s + T / 2).label, "excluded");     // the onset itself
  EXPECT_EQ(state_at(t, s + 3 * T / 4 - 1).label, "excluded");
  EXPECT_EQ(state_at(t, s + 3 * T / 4).label, "fist");     // last quarter: the new label
  EXPECT_EQ(state_at(t, s + T).label, "fist");
  EXPECT_EQ(t.segments[1].onset_ns(), s + T / 2);
}

TEST(SequenceLabels, TheOnsetIsTheBlendsMidpointWithEaseInAndOut) {
  const HandTrack t = two_segments();
  const Segment& a = t.segments[0];
  const Segment& b = t.segments[1];
  const auto mcp = [&](std::int64_t at) { return state_at(t, at).pose.finger(Finger::Index).mcp_flexion; };
  const float from = a.pose.finger(Finger::Index).mcp_flexion, to = b.pose.finger(Finger::Index).mcp_flexion;
  EXPECT_NEAR(mcp(b.onset_ns()), 0.5f * (from + to), 1e-3f);
  EXPECT_NEAR(mcp(b.start_ns), from, 1e-4f);
  EXPECT_NEAR(mcp(b.hold_start_ns()), to, 1e-4f);
  // Ease in and out: slow at both ends (smoothstep: 15.6 % of the way at a quarter).
  EXPECT_NEAR(mcp(b.start_ns + b.transition_ns / 4), from + 0.15625f * (to - from), 1e-2f);
}

TEST(SequenceLabels, RandomSequencesAgreeWithTheirEvents) {
  SequenceOptions o;
  o.seed = 4;
  o.duration_s = 120.0;
  o.rate_hz = 72.0;
  const Sequence seq = random_sequence(o);
  ASSERT_EQ(seq.hands.size(), 2u);
  for (const HandTrack& track : seq.hands) {
    ASSERT_FALSE(track.segments.empty());
    EXPECT_EQ(track.segments.front().start_ns, 0);
    EXPECT_EQ(track.segments.back().end_ns, seq.duration_ns);
    for (std::size_t i = 0; i < track.segments.size(); ++i) {
      const Segment& s = track.segments[i];
      if (i > 0) {
        EXPECT_EQ(s.start_ns, track.segments[i - 1].end_ns);
        EXPECT_EQ(s.transition_ns % 4, 0);
        EXPECT_GE(s.transition_ns, (track.main ? 100 : 150) * kMs);
        EXPECT_LE(s.transition_ns, (track.main ? 300 : 400) * kMs);
      }
      if (!track.main) {
        EXPECT_EQ(family_info(s.family).target, GestureClass::Unknown);
      }
      // Every frame inside the hold (and clear of dropouts) has the segment's label or excluded.
      for (std::int64_t t = s.hold_start_ns(); t < s.end_ns; t += 37 * kMs) {
        const HandState st = state_at(track, t);
        EXPECT_TRUE(st.label == s.label || st.label == kExcludedLabel);
        if (st.lost) {
          EXPECT_EQ(st.label, kExcludedLabel);
        }
      }
    }
  }
  // The main hand: both active classes, with their wrist motions.
  const HandTrack& main = seq.hands[1];
  ASSERT_TRUE(main.main);
  int fists = 0, points = 0;
  for (const Segment& s : main.segments) {
    const GestureClass c = family_info(s.family).target;
    const double moved = (s.wrist_to.position - s.wrist_from.position).norm();
    const double turned = s.wrist_to.orientation.angularDistance(s.wrist_from.orientation) * 180.0 / 3.14159265;
    if (c == GestureClass::Fist) {
      ++fists;
      EXPECT_EQ(s.motion, WristMotion::Translate);
      EXPECT_LE(turned, 5.0 + 1e-6);
    } else if (c == GestureClass::Pointing) {
      ++points;
      EXPECT_EQ(s.motion, WristMotion::Rotate);
      EXPECT_GE(turned, 25.0 - 1e-6);
      EXPECT_LE(moved, 0.0101);
    }
    EXPECT_NE(s.label, kExcludedLabel) << "the main hand's holds are redrawn until labelled";
  }
  EXPECT_GT(fists, 5);
  EXPECT_GT(points, 5);
}

TEST(SequenceRender, RowsComeInFramesAtTheRateWithBothHands) {
  for (double rate : {72.0, 90.0}) {
    SequenceOptions o;
    o.seed = 8;
    o.duration_s = 20.0;
    o.rate_hz = rate;
    o.noise.dropouts_per_second = 0.5;  // plenty, to see them
    const Sequence seq = random_sequence(o);
    std::vector<CaptureRow> rows;
    render_sequence(seq, o.noise, 8, [&](const CaptureRow& r, std::optional<Family>) { rows.push_back(r); });
    const std::int64_t n = frame_count(seq);
    EXPECT_EQ(n, static_cast<std::int64_t>(std::llround(20.0 * rate)));
    ASSERT_EQ(rows.size(), 2u * static_cast<std::size_t>(n));
    int lost = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const CaptureRow& r = rows[i];
      EXPECT_EQ(r.frame.t_ns, frame_time_ns(static_cast<std::int64_t>(i / 2), rate));
      EXPECT_EQ(r.frame.hand, i % 2 == 0 ? Hand::Left : Hand::Right);
      if (!r.frame.active) {
        ++lost;
        EXPECT_EQ(r.label, kExcludedLabel);
        for (const JointPose& j : r.frame.joints) EXPECT_EQ(j.flags, 0u);
      }
    }
    EXPECT_GT(lost, 0);
    EXPECT_EQ(frame_time_ns(static_cast<std::int64_t>(rate), rate), 1'000'000'000);
  }
}

std::string synth_file_text(const std::filesystem::path& path, std::uint64_t seed, bool sequence) {
  std::filesystem::remove(path);
  if (sequence) {
    SequenceOptions o;
    o.seed = seed;
    o.duration_s = 5.0;
    const Sequence seq = random_sequence(o);
    write_synth_capture(path, synth_metadata("test", {}), [&](const RowSink& sink) { render_sequence(seq, o.noise, seed, sink); });
  } else {
    FrameSynthOptions o;
    o.seed = seed;
    o.frames = 300;
    write_synth_capture(path, synth_metadata("test", {}), [&](const RowSink& sink) { synthesize_frames(o, sink); });
  }
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SynthDeterminism, TheSameSeedGivesIdenticalFiles) {
  const std::filesystem::path dir = handloco::test::output_dir();
  for (bool sequence : {false, true}) {
    const std::string a = synth_file_text(dir / "a.capture.csv", 5, sequence);
    const std::string b = synth_file_text(dir / "b.capture.csv", 5, sequence);
    const std::string c = synth_file_text(dir / "c.capture.csv", 6, sequence);
    EXPECT_GT(a.size(), 10000u);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
  }
}

TEST(SynthCapture, FilesReadBackThroughTheProjectsReader) {
  const std::filesystem::path dir = handloco::test::output_dir();
  const std::filesystem::path path = dir / "read.capture.csv";
  synth_file_text(path, 3, true);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".partial"));
  CaptureReader reader(path);
  EXPECT_EQ(reader.metadata().space, "stage");
  ASSERT_TRUE(reader.metadata().labels.has_value());
  CaptureRow row;
  std::int64_t rows = 0;
  while (reader.next(row)) {  // the reader checks unit quaternions, time order, columns
    ++rows;
    EXPECT_TRUE(row.label == "fist" || row.label == "pointing" || row.label == "unknown" || row.label == "excluded");
    ASSERT_TRUE(row.head.has_value());
    EXPECT_NEAR(row.head->position.y(), 1.6, 0.15);
  }
  EXPECT_EQ(rows, 2 * 450);
}

TEST(SynthCapture, AFailedGenerationLeavesNoFileBehind) {
  const std::filesystem::path dir = handloco::test::output_dir();
  const std::filesystem::path path = dir / "failed.capture.csv";
  std::filesystem::remove(path);
  EXPECT_THROW(write_synth_capture(path, synth_metadata("test", {}),
                                   [](const RowSink&) { throw std::runtime_error("generator failed"); }),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".partial"));
}

// ---------------------------------------------------------------- the demo

TEST(Demo, FollowsItsScript) {
  const Sequence demo = demo_sequence(90.0);
  EXPECT_EQ(demo.duration_ns, 30'000 * kMs);
  ASSERT_EQ(demo.hands.size(), 2u);
  const HandTrack& right = demo.hands[1];
  ASSERT_EQ(right.hand, Hand::Right);
  const std::vector<std::pair<Family, std::string>> script = {
      {Family::Relaxed, "unknown"}, {Family::Fist, "fist"},     {Family::Relaxed, "unknown"},
      {Family::Pointing, "pointing"}, {Family::Relaxed, "unknown"}, {Family::V, "unknown"},
      {Family::L, "unknown"},        {Family::ThumbsUp, "unknown"}, {Family::Horns, "unknown"},
      {Family::Pinch, "unknown"},    {Family::Three, "unknown"},  {Family::HalfCurl, "excluded"},
      {Family::Shaka, "unknown"},    {Family::Relaxed, "unknown"}};
  // The half-curl (an index half out beside half-curled fingers) sits on the
  // pointing boundary since pointing takes folded fingers: `excluded`.
  ASSERT_EQ(right.segments.size(), script.size());
  for (std::size_t i = 0; i < script.size(); ++i) {
    EXPECT_EQ(right.segments[i].family, script[i].first) << i;
    EXPECT_EQ(right.segments[i].label, script[i].second) << i;
  }
  // The fist moves the hand 23 cm; the pointing hand turns it 50 degrees.
  const Segment& fist = right.segments[1];
  EXPECT_EQ(fist.onset_ns(), 2100 * kMs);
  EXPECT_NEAR((fist.wrist_to.position - fist.wrist_from.position).norm(), 0.233, 0.01);
  const Segment& point = right.segments[3];
  EXPECT_EQ(point.onset_ns(), 9100 * kMs);
  EXPECT_NEAR(point.wrist_to.orientation.angularDistance(point.wrist_from.orientation) * 180.0 / 3.14159265, 50.0, 0.5);
  for (const HandTrack& t : demo.hands) {
    for (std::int64_t at = 0; at < demo.duration_ns; at += 50 * kMs) {
      const HandState st = state_at(t, at);
      if (!t.main) {
        EXPECT_NE(st.label, "fist");
        EXPECT_NE(st.label, "pointing");
      }
    }
  }
  // Labelled fist exactly over [2.15 s, 7.0 s) and pointing over [9.15 s, 14.0 s), up to sway.
  EXPECT_EQ(state_at(right, 2150 * kMs).label, "fist");
  EXPECT_EQ(state_at(right, 2149 * kMs).label, "excluded");
  EXPECT_EQ(state_at(right, 9150 * kMs).label, "pointing");
  EXPECT_TRUE(state_at(right, 15100 * kMs).lost);
}

TEST(Demo, TheShippedCaptureIsWhatTheGeneratorMakes) {
  const std::filesystem::path shipped = std::filesystem::path(HANDLOCO_SOURCE_DIR) / "assets/captures/demo.capture.csv";
  if (!std::filesystem::exists(shipped)) GTEST_SKIP() << "assets/captures/demo.capture.csv not generated yet";
  CaptureReader reader(shipped);
  double rate = 0.0;
  for (const auto& [key, value] : reader.metadata().extra) {
    if (key == "synth_rate_hz") rate = std::stod(value);
  }
  ASSERT_GT(rate, 0.0);
  const std::filesystem::path dir = handloco::test::output_dir();
  const std::filesystem::path again = dir / "demo.capture.csv";
  std::filesystem::remove(again);
  const Sequence demo = demo_sequence(rate);
  std::vector<std::pair<std::string, std::string>> settings;
  for (const auto& [key, value] : reader.metadata().extra) {
    if (key.starts_with("synth_")) settings.emplace_back(key.substr(6), value);
  }
  write_synth_capture(again, synth_metadata(demo.description, settings),
                      [&](const RowSink& sink) { render_sequence(demo, TrackerNoise{}, kDemoNoiseSeed, sink); });
  const auto text = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
#ifdef _WIN32
  // The Windows C runtime's sin/cos/exp differ from glibc's in the last bit, so a few cells
  // of the generated file fall on the other side of a rounding boundary: there the file must
  // agree cell by cell to one unit in the last written decimal, in at most 0.1 % of the cells.
  const auto split = [](const std::string& all, char by) {
    std::vector<std::string> parts;
    std::stringstream in(all);
    for (std::string part; std::getline(in, part, by);) parts.push_back(part);
    return parts;
  };
  const auto decimals = [](const std::string& cell) {
    const auto dot = cell.find('.');
    return dot == std::string::npos ? 0 : static_cast<int>(cell.size() - dot - 1);
  };
  const auto shipped_lines = split(text(shipped), '\n');
  const auto again_lines = split(text(again), '\n');
  ASSERT_EQ(shipped_lines.size(), again_lines.size());
  std::size_t cells = 0;
  std::size_t off_by_last_digit = 0;
  for (std::size_t line = 0; line < shipped_lines.size(); ++line) {
    const auto a = split(shipped_lines[line], ',');
    const auto b = split(again_lines[line], ',');
    ASSERT_EQ(a.size(), b.size()) << "line " << line + 1;
    for (std::size_t i = 0; i < a.size(); ++i, ++cells) {
      if (a[i] == b[i]) continue;
      const double unit = std::pow(10.0, -std::max(decimals(a[i]), decimals(b[i])));
      EXPECT_LE(std::abs(std::stod(a[i]) - std::stod(b[i])), unit * 1.0001)
          << "line " << line + 1 << " cell " << i + 1 << ": " << a[i] << " vs " << b[i];
      ++off_by_last_digit;
    }
  }
  EXPECT_LE(off_by_last_digit * 1000, cells) << off_by_last_digit << " of " << cells << " cells differ";
#else
  EXPECT_TRUE(text(shipped) == text(again)) << "regenerate with: handloco synth --demo --rate " << rate
                                            << " --out assets/captures/demo.capture.csv";
#endif
}

}  // namespace
}  // namespace handloco::synth
