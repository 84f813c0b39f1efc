// Writes the inputs of the stable-gesture and comfort CLI tests (the model is
// make_cli_fixtures' hand-built one):
//   make_comfort_fixtures DIR ->
//     DIR/noisy_fist.capture.csv   a noisy fist, still 2 s then moving +X at 0.2 m/s for 2 s (jitter)
//     DIR/sequences.capture.csv    labelled stick-hand sequences with hard negatives and dropouts
//     DIR/dropout.capture.csv      a fist that is lost for 0.5 s while the hand moves 20 cm
//     DIR/two_hands.capture.csv    both hands; the left makes the fists (for --hand either)
//     DIR/slow.json                a valid partial config
//     DIR/hand_built.json          the defaults with the filter set for the hand-built model (complete)
//     DIR/bad_key.json             a config with a misspelt key on line 3
//     DIR/out_of_range.json        a config with a negative dwell
//     DIR/bad_fist_mode.json       a config with an unknown locomotion.fist_mode on line 3

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "cli/fixture_main.hpp"
#include "core/gesture_sequences.hpp"
#include "core/test_hands.hpp"
#include "handloco/io/capture_writer.hpp"

using namespace handloco;

namespace {



CaptureRow row_of(HandFrame frame, const char* label) {
  CaptureRow row;
  row.frame = std::move(frame);
  row.label = label;
  Pose head;
  head.position = {0, 1.6, 0};
  row.head = head;
  return row;
}

std::vector<CaptureRow> noisy_fist() {
  std::mt19937 rng(11);
  std::vector<CaptureRow> rows;
  for (int i = 0; i < 288; ++i) {
    const double x = i < 144 ? 0.0 : 0.2 * (i - 144) / 72.0;
    HandFrame f = test::stick_hand(test::StickPose::Fist, test::pose_at({0.1 + x, 1.1, -0.3}), i * test::kFrameNs);
    test::add_noise(f, 0.0015, 0.001, rng);
    rows.push_back(row_of(f, "fist"));
  }
  return rows;
}

std::vector<CaptureRow> sequences() {
  std::vector<CaptureRow> rows;
  std::int64_t offset = 0;
  for (unsigned seed = 1; seed <= 2; ++seed) {
    test::SequenceOptions o;
    o.seed = seed;
    o.dropouts = seed == 2;
    for (CaptureRow& r : test::labelled_sequence(o)) {
      r.frame.t_ns += offset;
      rows.push_back(std::move(r));
    }
    offset = rows.back().frame.t_ns + test::kFrameNs;
  }
  return rows;
}

std::vector<CaptureRow> dropout() {
  std::vector<CaptureRow> rows;
  for (int i = 0; i < 180; ++i) {
    const double x = i < 72 ? 0.1 * i / 72.0 : (i < 108 ? 0.1 + 0.2 * (i - 72) / 36.0 : 0.3 + 0.1 * (i - 108) / 72.0);
    HandFrame f = test::stick_hand(test::StickPose::Fist, test::pose_at({0.1 + x, 1.1, -0.3}), i * test::kFrameNs);
    if (i >= 72 && i < 108) {
      f.active = false;
      for (auto& j : f.joints) j.flags = 0;
    }
    rows.push_back(row_of(f, "fist"));
  }
  return rows;
}

std::vector<CaptureRow> two_hands() {
  std::vector<CaptureRow> rows;
  for (int i = 0; i < 144; ++i) {
    const bool fist = i >= 36 && i < 108;
    const double dx = fist ? 0.001 * (i - 36) : 0.0;
    rows.push_back(row_of(test::stick_hand(fist ? test::StickPose::Fist : test::StickPose::Flat,
                                           test::pose_at({-0.2 + dx, 1.0, -0.3}), i * test::kFrameNs, Hand::Left),
                          fist ? "fist" : "unknown"));
    rows.push_back(row_of(test::stick_hand(test::StickPose::Flat, test::pose_at({0.2, 1.0, -0.3}), i * test::kFrameNs, Hand::Right),
                          "unknown"));
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  return handloco::test::fixture_main(argc, argv, "make_comfort_fixtures", [](const std::filesystem::path& dir) {
    CaptureMetadata metadata;
    metadata.source = "make_comfort_fixtures (stick hands)";
    metadata.space = "stage";
    write_capture(dir / "noisy_fist.capture.csv", metadata, noisy_fist());
    write_capture(dir / "sequences.capture.csv", metadata, sequences());
    write_capture(dir / "dropout.capture.csv", metadata, dropout());
    write_capture(dir / "two_hands.capture.csv", metadata, two_hands());
    std::ofstream(dir / "hand_built.json") << config_text(test::hand_built_config());
    std::ofstream(dir / "slow.json") << "{\n  \"comfort\": {\"max_linear_speed_mps\": 0.5},\n  \"hand\": \"right\"\n}\n";
    std::ofstream(dir / "bad_key.json") << "{\n  \"comfort\": {\n    \"max_speed\": 1.0\n  }\n}\n";
    std::ofstream(dir / "out_of_range.json") << "{\n  \"gesture_filter\": {\n    \"dwell_ms\": -5\n  }\n}\n";
    std::ofstream(dir / "bad_fist_mode.json") << "{\n  \"locomotion\": {\n    \"fist_mode\": \"spin\"\n  }\n}\n";
  });
}
