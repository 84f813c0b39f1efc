// Writes the CLI tests' inputs: the hand-built model and a short scripted capture.
//   make_cli_fixtures DIR  ->  DIR/model.json, DIR/session.capture.csv, DIR/bad_quaternion.capture.csv
//   and, for train / eval, DIR/train.capture.csv, heldout, positions_only, unknown_label (below)

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/fixture_main.hpp"
#include "core/noisy_stick_hands.hpp"
#include "core/test_hands.hpp"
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

      std::vector<CaptureRow> unknown_label = test::noisy_stick_rows(3, 13);
      unknown_label[4].label = "wave";
      write_capture(dir / "unknown_label.capture.csv", training_metadata, unknown_label);
    }
  });
}
