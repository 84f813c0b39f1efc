// Writes the CLI tests' inputs: the hand-built model and a short scripted capture.
//   make_cli_fixtures DIR  ->  DIR/model.json, DIR/session.capture.csv, DIR/bad_quaternion.capture.csv
//   and, for train / eval, DIR/train.capture.csv, heldout, positions_only, unknown_label (below)
//   and, for replay --cloud, DIR/wall.ply (tests/core/wall_map.hpp), DIR/truncated.ply, DIR/gain5.json,
//   DIR/gain4.json (the ramp walk's), DIR/gain5_no_collision.json, DIR/bad_collision.json

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/fixture_main.hpp"
#include "core/noisy_stick_hands.hpp"
#include "core/test_hands.hpp"
#include "core/wall_map.hpp"
#include "handloco/io/capture_writer.hpp"
#include "handloco/pipe/model_file.hpp"

using namespace handloco;

int main(int argc, char** argv) {
  return handloco::test::fixture_main(argc, argv, "make_cli_fixtures", [](const std::filesystem::path& dir) {
    save_model(test::hand_built_model(), dir / "model.json");

    std::vector<CaptureRow> rows;
    for (int i = 0; i < 144; ++i) {
      Pose wrist;
      wrist.position = {i < 72 ? 0.001 * i : 0.072, 1.0, -0.3};
      CaptureRow row;
      row.frame = test::stick_hand(i < 72 ? test::StickPose::Fist : test::StickPose::Flat, wrist, i * 13'888'889LL);
      row.label = i < 72 ? "fist" : "unknown";
      rows.push_back(row);
    }
    CaptureMetadata metadata;
    metadata.source = "make_cli_fixtures (stick hands)";
    metadata.space = "stage";
    write_capture(dir / "session.capture.csv", metadata, rows);

    // The same capture with one quaternion scaled off unit length on data row 3.
    std::ifstream in(dir / "session.capture.csv");
    std::ofstream bad(dir / "bad_quaternion.capture.csv");
    int data_row = 0;
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line[0] != '#' && line.rfind("t_ns", 0) != 0 && ++data_row == 3) {
        // wrist_qw is the 27th column (index 26): replace the line's wrist quaternion w.
        std::size_t pos = 0;
        for (int c = 0; c < 26; ++c) pos = line.find(',', pos) + 1;
        const std::size_t end = line.find(',', pos);
        line.replace(pos, end - pos, "1.5");
      }
      bad << line << '\n';
    }

    // train / eval: labelled noisy stick hands with the rows training must skip.
    //   train.capture.csv           60 per class + 4 excluded, 3 unlabelled, 2 inactive labelled
    //   heldout.capture.csv         30 per class, another seed
    //   positions_only.capture.csv  the held-out rows without orientations (flags 2 | 8)
    //   unknown_label.capture.csv   a row labelled "wave" (data row 5)
    //   other_classes_model.json, other_classes.capture.csv: classes fist / open / unknown
    {
      std::vector<CaptureRow> train = test::noisy_stick_rows(60, 11);
      for (int i = 0; i < 9; ++i) {
        CaptureRow extra = train[static_cast<std::size_t>(i)];
        extra.label = i < 4 ? "excluded" : i < 7 ? "" : "fist";
        if (i >= 7) {
          extra.frame.active = false;
          for (JointPose& joint : extra.frame.joints) joint.flags = 0;
        }
        train.push_back(extra);
      }
      for (std::size_t i = 0; i < train.size(); ++i) train[i].frame.t_ns = static_cast<std::int64_t>(i) * 10'000'000LL;
      CaptureMetadata training_metadata;
      training_metadata.source = "make_cli_fixtures (noisy stick hands)";
      training_metadata.space = "stage";
      write_capture(dir / "train.capture.csv", training_metadata, train);

      std::vector<CaptureRow> heldout = test::noisy_stick_rows(30, 12);
      write_capture(dir / "heldout.capture.csv", training_metadata, heldout);
      for (CaptureRow& row : heldout) {
        for (JointPose& joint : row.frame.joints) joint.flags = location_flags::kPositionValid | location_flags::kPositionTracked;
      }
      write_capture(dir / "positions_only.capture.csv", training_metadata, heldout);

      // A model whose classes are not the locomotion's (no "pointing": "open" instead), and
      // held-out rows labelled to match: eval still evaluates it, without an operating point.
      GestureModel other = test::hand_built_model();
      other.classes[static_cast<std::size_t>(other.class_index("pointing"))] = "open";
      save_model(other, dir / "other_classes_model.json");
      std::vector<CaptureRow> other_rows = test::noisy_stick_rows(10, 14);
      for (CaptureRow& row : other_rows) row.label = row.label == "pointing" ? "open" : row.label;
      CaptureMetadata other_metadata = training_metadata;
      other_metadata.labels = std::vector<std::string>{"fist", "open", "unknown"};
      write_capture(dir / "other_classes.capture.csv", other_metadata, other_rows);

      std::vector<CaptureRow> unknown_label = test::noisy_stick_rows(3, 13);
      unknown_label[4].label = "wave";
      write_capture(dir / "unknown_label.capture.csv", training_metadata, unknown_label);
    }
    {
      // replay --cloud: the wall across the demo's way as an ASCII PLY, one that ends before its
      // declared points, and the demo's config with a 5x translation gain (collision on and off).
      const auto points = test::wall_map_points();
      std::ofstream ply(dir / "wall.ply");
      ply << "ply\nformat ascii 1.0\ncomment make_cli_fixtures: tests/core/wall_map.hpp\nelement vertex "
          << points.size() << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
      for (const auto& p : points) ply << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
      std::ofstream(dir / "truncated.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                              "property float y\nproperty float z\nend_header\n0 0 0\n";
      std::ofstream(dir / "gain5.json") << R"({"locomotion": {"translation_gain": 5}})" << '\n';
      std::ofstream(dir / "gain4.json") << R"({"locomotion": {"translation_gain": 4}})" << '\n';
      std::ofstream(dir / "gain5_no_collision.json")
          << R"({"locomotion": {"translation_gain": 5, "collision": {"enabled": false}}})" << '\n';
      std::ofstream(dir / "bad_collision.json") << "{\"locomotion\": {\n  \"collision\": {\n    \"radius_m\": -1}}}\n";
    }
  });
}
