// What every importer shares: format names, options, the line reader, and
// import_capture's all-or-nothing output.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/test_import_files.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/io/capture_writer.hpp"
#include "handloco/import/import_source.hpp"
#include "handloco/io/text_line_reader.hpp"

namespace handloco {
namespace {

using ::testing::HasSubstr;

std::string kazuhito_row(int label) {
  std::string row = std::to_string(label);
  for (int i = 0; i < 21; ++i) {
    row += "," + std::to_string(i == 0 ? 0.0 : 0.1 * (i % 5) - 0.2) + "," + std::to_string(i == 0 ? 0.0 : -0.15 * (1 + i / 5));
  }
  return row;
}

TEST(ImportFormats, NamesRoundTrip) {
  for (auto f : {ImportFormat::MediaPipe2d, ImportFormat::MediaPipeAsl, ImportFormat::HandPose, ImportFormat::WebXrCsv}) {
    EXPECT_EQ(import_format_from_name(import_format_name(f)), f);
  }
  EXPECT_EQ(import_format_name(ImportFormat::MediaPipeAsl), "mediapipe-asl");
  EXPECT_EQ(import_format_from_name("mediapipe"), std::nullopt);
}

TEST(ImportFormats, OptionsAFormatDoesNotTakeAreRefused) {
  const auto dir = test::output_dir();
  ImportOptions hand;
  hand.hand = Hand::Left;
  EXPECT_THROW(open_import_source(ImportFormat::HandPose, dir, hand), std::invalid_argument);
  EXPECT_THROW(open_import_source(ImportFormat::WebXrCsv, dir, hand), std::invalid_argument);
  ImportOptions aspect;
  aspect.aspect = 0.75;
  EXPECT_THROW(open_import_source(ImportFormat::MediaPipe2d, dir, aspect), std::invalid_argument);
}

// Two rows, t_ns 1 and 2, from a source of its own.
class TwoRows final : public ImportSource {
 public:
  TwoRows() { metadata_.source = "two rows"; }
  const CaptureMetadata& metadata() const override { return metadata_; }
  bool next(CaptureRow& row) override {
    if (given_ == 2) return false;
    row = CaptureRow{};
    row.frame.t_ns = ++given_;
    return true;
  }

 private:
  CaptureMetadata metadata_;
  int given_ = 0;
};

TEST(ImportFormats, AFrameTransformSeesEveryRowAndIsNoted) {
  std::vector<std::int64_t> seen;
  std::unique_ptr<ImportSource> source = with_frame_transform(
      std::make_unique<TwoRows>(),
      [&](HandFrame& frame) {
        seen.push_back(frame.t_ns);
        frame.active = true;
      },
      "made active");
  EXPECT_EQ(source->metadata().source, "two rows; made active");
  CaptureRow row;
  ASSERT_TRUE(source->next(row));
  EXPECT_TRUE(row.frame.active);
  ASSERT_TRUE(source->next(row));
  EXPECT_FALSE(source->next(row));
  EXPECT_EQ(seen, (std::vector<std::int64_t>{1, 2}));
}

TEST(TextLineReader, LineNumbersLineEndsAndByteOrderMark) {
  std::istringstream in("\xEF\xBB\xBF" "a,b\r\nc\n\n\n");
  TextLineReader lines(in, "t.csv");
  ASSERT_TRUE(lines.next());
  EXPECT_EQ(lines.line(), "a,b");
  EXPECT_EQ(lines.line_number(), 1);
  ASSERT_TRUE(lines.next());
  EXPECT_EQ(lines.line(), "c");
  EXPECT_EQ(lines.line_number(), 2);
  EXPECT_FALSE(lines.next()) << "trailing empty lines end the data";
}

TEST(TextLineReader, EmptyLineInsideTheDataIsAnError) {
  std::istringstream in("a\n\nb\n");
  TextLineReader lines(in, "t.csv");
  ASSERT_TRUE(lines.next());
  EXPECT_THAT(test::input_error_of([&] { lines.next(); }), HasSubstr("t.csv:2: empty line inside the data"));
}

TEST(TextLineReader, CellsAndNumbers) {
  std::array<std::string_view, 3> cells;
  EXPECT_EQ(split_csv_cells("a,,c", cells), 3u);
  EXPECT_EQ(cells[1], "");
  EXPECT_EQ(split_csv_cells("1,2,3,4,5", cells), 5u) << "counts past the capacity";
  EXPECT_EQ(cells[2], "3");
  EXPECT_EQ(parse_finite_number("-1.5e-3"), -1.5e-3);
  for (const char* bad : {"", " 1", "1 ", "1,5", "nan", "inf", "-inf", "1e999", "0x10", "one"}) {
    EXPECT_EQ(parse_finite_number(bad), std::nullopt) << bad;
  }
}

TEST(ImportCapture, WritesAValidCaptureAndCounts) {
  const auto dir = test::output_dir();
  const auto in = test::write_text(dir / "k.csv", kazuhito_row(1) + "\n" + kazuhito_row(1) + "\n" + kazuhito_row(0) + "\n");
  auto source = open_import_source(ImportFormat::MediaPipe2d, in, {});
  const ImportSummary summary = import_capture(*source, dir / "out.capture.csv", in.string());
  EXPECT_EQ(summary.rows, 3);
  EXPECT_EQ(summary.rows_per_label, (std::map<std::string, std::int64_t>{{"fist", 2}, {"unknown", 1}}));
  CaptureReader reader(dir / "out.capture.csv");
  EXPECT_EQ(reader.metadata().labels, (std::vector<std::string>{"fist", "pointing", "unknown"}));
  EXPECT_THAT(*reader.metadata().source, HasSubstr("Kazuhito00"));
  CaptureRow row;
  int n = 0;
  while (reader.next(row)) {
    ++n;
    EXPECT_FALSE(row.frame[Joint::Wrist].orientation_valid());
  }
  EXPECT_EQ(n, 3);
  EXPECT_FALSE(std::filesystem::exists(CaptureWriter::partial_path_for(dir / "out.capture.csv")));
}

TEST(ImportCapture, BadRowLeavesNoOutputAndNoPartial) {
  const auto dir = test::output_dir();
  const auto out = dir / "out.capture.csv";
  test::write_text(out, "previous contents\n");
  const auto in = test::write_text(dir / "k.csv", kazuhito_row(1) + "\n" + kazuhito_row(2) + "\n9,1,2\n");
  auto source = open_import_source(ImportFormat::MediaPipe2d, in, {});
  EXPECT_THAT(test::input_error_of([&] { import_capture(*source, out, in.string()); }), HasSubstr("k.csv:3: row has 3 fields"));
  EXPECT_FALSE(std::filesystem::exists(CaptureWriter::partial_path_for(out)));
  std::ifstream kept(out);
  std::string line;
  std::getline(kept, line);
  EXPECT_EQ(line, "previous contents") << "the old output is untouched";
}

TEST(ImportCapture, NoRowsIsAnError) {
  const auto dir = test::output_dir();
  const auto in = test::write_text(dir / "k.csv", "");
  auto source = open_import_source(ImportFormat::MediaPipe2d, in, {});
  EXPECT_THAT(test::input_error_of([&] { import_capture(*source, dir / "out.capture.csv", in.string()); }),
              HasSubstr("k.csv: no data rows"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out.capture.csv"));
  EXPECT_FALSE(std::filesystem::exists(CaptureWriter::partial_path_for(dir / "out.capture.csv")));
}

TEST(ImportCapture, SomeoneElsesPartialIsNotTouched) {
  // A .partial left by an unfinished recording: the writer refuses to start,
  // and the importer must not delete that recording's rows.
  const auto dir = test::output_dir();
  const auto out = dir / "out.capture.csv";
  test::write_text(CaptureWriter::partial_path_for(out), "rows of an unfinished recording\n");
  const auto in = test::write_text(dir / "k.csv", kazuhito_row(1) + "\n");
  auto source = open_import_source(ImportFormat::MediaPipe2d, in, {});
  EXPECT_THROW(import_capture(*source, out, in.string()), InputError);
  EXPECT_TRUE(std::filesystem::exists(CaptureWriter::partial_path_for(out)));
}

}  // namespace
}  // namespace handloco
