// Capture CSV v1 reader and writer against the contract (docs/capture-format.md).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include "core/shared_data.hpp"
#include "handloco/io/capture.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/io/capture_writer.hpp"
#include "handloco/io/input_error.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

using test::kQuestPoses;

// ---------------------------------------------------------------- helpers

std::string header_line() {
  std::string header;
  for (const auto& column : capture_columns()) {
    if (!header.empty()) header.push_back(',');
    header += column;
  }
  return header;
}

std::string join(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i != 0) line.push_back(',');
    line += cells[i];
  }
  return line;
}

std::size_t column_index(const std::string& name) {
  const auto& columns = capture_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// The cells of a valid, fully tracked row: every joint at (0.01 j, 0.5, -0.25),
// identity orientation, radius 0.01, flags 15; no head.
std::vector<std::string> valid_cells(std::int64_t t_ns, const std::string& hand = "left") {
  std::vector<std::string> cells = {std::to_string(t_ns), hand, "1", "fist"};
  cells.resize(kCaptureJointFirstColumn);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    cells.push_back("0.0" + std::to_string(j));  // px
    for (const char* cell : {"0.5", "-0.25", "0", "0", "0", "1", "0.01", "15"}) cells.push_back(cell);
  }
  return cells;
}

// Cells of a row for an untracked hand: every joint cell empty.
std::vector<std::string> inactive_cells(std::int64_t t_ns, const std::string& hand = "right") {
  std::vector<std::string> cells(kCaptureColumnCount);
  cells[0] = std::to_string(t_ns);
  cells[1] = hand;
  cells[2] = "0";
  return cells;
}

std::vector<std::string>& set(std::vector<std::string>& cells, const std::string& column, const std::string& value) {
  cells[column_index(column)] = value;
  return cells;
}

// A capture text: format line (line 1), header (line 2), then the rows from line 3.
std::string capture_text(const std::vector<std::vector<std::string>>& rows) {
  std::string text = "# format: handloco-capture/1\n" + header_line() + "\n";
  for (const auto& row : rows) text += join(row) + "\n";
  return text;
}

// Reads `text` to the end as "bad.csv"; returns the InputError message (fails the test if none).
std::string read_error(const std::string& text) {
  std::istringstream in(text);
  try {
    CaptureReader reader(in, "bad.csv");
    CaptureRow row;
    while (reader.next(row)) {
    }
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

std::vector<CaptureRow> read_all(const std::string& text, CaptureMetadata* metadata = nullptr) {
  std::istringstream in(text);
  CaptureReader reader(in, "good.csv");
  std::vector<CaptureRow> rows;
  CaptureRow row;
  while (reader.next(row)) rows.push_back(row);
  if (metadata) *metadata = reader.metadata();
  return rows;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }
std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// Exact (bitwise) equality of the fields a row's valid bits make meaningful.
void expect_same_row(const CaptureRow& expected, const CaptureRow& actual, std::size_t index) {
  SCOPED_TRACE("row " + std::to_string(index));
  EXPECT_EQ(expected.frame.t_ns, actual.frame.t_ns);
  EXPECT_EQ(expected.frame.hand, actual.frame.hand);
  EXPECT_EQ(expected.frame.active, actual.frame.active);
  EXPECT_EQ(expected.label, actual.label);
  ASSERT_EQ(expected.head.has_value(), actual.head.has_value());
  if (expected.head) {
    for (int i = 0; i < 3; ++i) EXPECT_EQ(bits(expected.head->position[i]), bits(actual.head->position[i]));
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(bits(expected.head->orientation.coeffs()[i]), bits(actual.head->orientation.coeffs()[i]));
    }
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    SCOPED_TRACE(std::string(kJointNames[j]));
    const JointPose& e = expected.frame.joints[j];
    const JointPose& a = actual.frame.joints[j];
    EXPECT_EQ(e.flags, a.flags);
    if (std::isnan(e.radius)) {
      EXPECT_TRUE(std::isnan(a.radius));
    } else {
      EXPECT_EQ(bits(e.radius), bits(a.radius));
    }
    if (e.position_valid()) {
      for (int i = 0; i < 3; ++i) EXPECT_EQ(bits(e.position[i]), bits(a.position[i]));
    } else {
      EXPECT_EQ(a.position, Eigen::Vector3f::Zero());  // ignored cells: left at zero
    }
    if (e.orientation_valid()) {
      for (int i = 0; i < 4; ++i) EXPECT_EQ(bits(e.orientation.coeffs()[i]), bits(a.orientation.coeffs()[i]));
    } else {
      EXPECT_EQ(a.orientation.coeffs(), Eigen::Quaternionf::Identity().coeffs());
    }
  }
}

// The capture at `path`, read back, holds exactly `rows`.
void expect_reads_back(const std::filesystem::path& path, const std::vector<CaptureRow>& rows) {
  const auto back = read_capture(path);
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) expect_same_row(rows[i], back[i], i);
}

// Random-ish rows: both hands per frame sharing t_ns, every label kind, head
// present and absent, random flags (so invalid joints), NaN and real radii,
// values from tiny to large so the shortest float form is exercised.
std::vector<CaptureRow> random_rows(std::size_t frames) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_int_distribution<int> flags_dist(0, 15);
  std::uniform_int_distribution<int> exponent(-30, 10);
  const std::vector<std::string> labels = {"fist", "pointing", "unknown", "excluded", ""};
  std::vector<CaptureRow> rows;
  std::int64_t t_ns = 1'700'000'000'123'456'789;
  for (std::size_t f = 0; f < frames; ++f) {
    t_ns += 11'111'111 + static_cast<std::int64_t>(f % 3);
    for (Hand hand : {Hand::Left, Hand::Right}) {
      CaptureRow row;
      row.frame.t_ns = t_ns;
      row.frame.hand = hand;
      row.frame.active = (f % 7) != 3;
      row.label = labels[(f + static_cast<std::size_t>(hand)) % labels.size()];
      if (f % 3 != 0) {
        Pose head;
        head.position = Eigen::Vector3d(1.0 / 3.0 + static_cast<double>(f), -std::sqrt(2.0), 1e-9 * static_cast<double>(f));
        head.orientation = Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), 0.5).normalized();
        row.head = head;
      }
      for (auto& joint : row.frame.joints) {
        joint.flags = static_cast<std::uint32_t>(flags_dist(rng));
        joint.position = Eigen::Vector3f(unit(rng), unit(rng) * std::ldexp(1.0f, exponent(rng)), unit(rng) * 1e-3f);
        joint.orientation = Eigen::Quaternionf(unit(rng), unit(rng), unit(rng), unit(rng) + 2.0f).normalized();
        joint.radius = (flags_dist(rng) % 4 == 0) ? std::numeric_limits<float>::quiet_NaN() : 0.005f + unit(rng) * 1e-3f;
        // What a reader gives back for cells the flags say to ignore.
        if (!joint.position_valid()) joint.position = Eigen::Vector3f::Zero();
        if (!joint.orientation_valid()) joint.orientation = Eigen::Quaternionf::Identity();
      }
      rows.push_back(row);
    }
  }
  return rows;
}

CaptureMetadata sample_metadata() {
  CaptureMetadata metadata;
  metadata.source = "unit test, synthetic";
  metadata.space = "stage";
  metadata.units = "m";
  metadata.labels = std::vector<std::string>{"fist", "pointing", "unknown", "excluded"};
  metadata.extra = {{"device", "Quest 3"}, {"operator", "test"}};
  return metadata;
}

// ---------------------------------------------------------------- columns

TEST(CaptureColumns, Are245InContractOrder) {
  const auto& columns = capture_columns();
  ASSERT_EQ(columns.size(), 245u);
  EXPECT_EQ(columns[0], "t_ns");
  EXPECT_EQ(columns[3], "label");
  EXPECT_EQ(columns[4], "head_px");
  EXPECT_EQ(columns[10], "head_qw");
  EXPECT_EQ(columns[11], "palm_px");
  EXPECT_EQ(columns[19], "palm_flags");
  EXPECT_EQ(columns[20], "wrist_px");
  EXPECT_EQ(columns[capture_joint_first_column(Joint::ThumbMetacarpal) + capture_joint_cell::kQw],
            "thumb_metacarpal_qw");
  EXPECT_EQ(columns[244], "little_tip_flags");
}

// ---------------------------------------------------------------- round trip

TEST(CaptureRoundTrip, WriteThenReadGivesBackExactValues) {
  const fs::path dir = handloco::test::output_dir();
  const auto path = dir / "round.capture.csv";
  const auto rows = random_rows(150);
  const auto metadata = sample_metadata();
  write_capture(path, metadata, rows);

  CaptureReader reader(path);
  EXPECT_EQ(reader.metadata().format_version, 1);
  EXPECT_EQ(reader.metadata().source, metadata.source);
  EXPECT_EQ(reader.metadata().space, metadata.space);
  EXPECT_EQ(reader.metadata().units, metadata.units);
  EXPECT_EQ(reader.metadata().labels, metadata.labels);
  EXPECT_EQ(reader.metadata().extra, metadata.extra);

  CaptureRow row;
  std::size_t count = 0;
  std::map<std::string, int> labels;
  int with_head = 0;
  while (reader.next(row)) {
    ASSERT_LT(count, rows.size());
    expect_same_row(rows[count], row, count);
    ++labels[row.label];
    with_head += row.head ? 1 : 0;
    ++count;
  }
  EXPECT_EQ(count, rows.size());
  EXPECT_EQ(reader.line(), static_cast<std::int64_t>(8 + rows.size()));  // 7 metadata lines + header + rows
  // The sample really covers what it claims to.
  EXPECT_GT(labels["excluded"], 0);
  EXPECT_GT(labels[""], 0);
  EXPECT_GT(with_head, 0);
  EXPECT_LT(with_head, static_cast<int>(rows.size()));
}

TEST(CaptureRoundTrip, ReadAllMatchesStreaming) {
  const fs::path dir = handloco::test::output_dir();
  const auto path = dir / "small.capture.csv";
  const auto rows = random_rows(5);
  write_capture(path, CaptureMetadata{}, rows);
  expect_reads_back(path, rows);
}

TEST(CaptureWriter, WritesInvalidCellsNanRadiusAndAbsentHeadEmpty) {
  const fs::path dir = handloco::test::output_dir();
  const auto path = dir / "cells.capture.csv";
  CaptureRow row;
  row.frame.t_ns = 42;
  row.frame.hand = Hand::Left;
  row.frame.active = true;
  row.label = "pointing";
  for (auto& joint : row.frame.joints) {
    joint.flags = location_flags::kAll;
    joint.position = Eigen::Vector3f(0.25f, -0.5f, 0.1f);
    joint.radius = 0.0125f;
  }
  // Palm: values present in memory but flags 0, so they must not reach the file.
  row.frame[Joint::Palm].flags = 0;
  row.frame[Joint::Palm].position = Eigen::Vector3f(9, 9, 9);
  // Thumb tip: position only, unknown radius.
  row.frame[Joint::ThumbTip].flags = location_flags::kPositionValid | location_flags::kPositionTracked;
  row.frame[Joint::ThumbTip].radius = std::numeric_limits<float>::quiet_NaN();
  write_capture(path, CaptureMetadata{}, {row});

  std::istringstream text(read_text(path));
  std::string format, header, data, extra;
  ASSERT_TRUE(std::getline(text, format));
  ASSERT_TRUE(std::getline(text, header));
  ASSERT_TRUE(std::getline(text, data));
  EXPECT_FALSE(std::getline(text, extra));
  EXPECT_EQ(format, "# format: handloco-capture/1");
  EXPECT_EQ(header, header_line());
  // Palm: 7 head + 7 pose cells empty; the radius has no valid bit, so it is kept.
  EXPECT_THAT(data, StartsWith("42,left,1,pointing,,,,,,,,,,,,,,,0.0125,0,0.25,-0.5,0.1,0,0,0,1,0.0125,15,"));
  EXPECT_THAT(data, HasSubstr(",0.25,-0.5,0.1,,,,,,10,"));  // thumb_tip: q and r empty, flags 10
}

// ---------------------------------------------------------------- the real Quest file

TEST(CaptureQuest, ReadsRealFileWithSpotCheckedValues) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  const auto path = test::shared_path(kQuestPoses);
  CaptureReader reader(path);
  ASSERT_TRUE(reader.metadata().source.has_value());
  EXPECT_THAT(*reader.metadata().source, HasSubstr("handy-work"));
  EXPECT_EQ(reader.metadata().space, "wrist");
  EXPECT_EQ(reader.metadata().units, "m");
  EXPECT_FALSE(reader.metadata().labels.has_value());

  std::vector<CaptureRow> rows;
  CaptureRow row;
  while (reader.next(row)) rows.push_back(row);
  ASSERT_EQ(rows.size(), 14u);

  const CaptureRow& first = rows[0];
  EXPECT_EQ(first.frame.t_ns, 0);
  EXPECT_EQ(first.frame.hand, Hand::Left);
  EXPECT_TRUE(first.frame.active);
  EXPECT_EQ(first.label, "fist");
  EXPECT_FALSE(first.head.has_value());
  const JointPose& wrist = first.frame[Joint::Wrist];
  EXPECT_EQ(wrist.flags, 15u);
  EXPECT_EQ(wrist.position, Eigen::Vector3f::Zero());
  EXPECT_EQ(wrist.orientation.coeffs(), Eigen::Quaternionf::Identity().coeffs());
  const JointPose& thumb = first.frame[Joint::ThumbMetacarpal];
  EXPECT_EQ(thumb.flags, 15u);
  EXPECT_EQ(thumb.position, Eigen::Vector3f(0.020971f, -0.024765f, -0.038329f));
  EXPECT_EQ(thumb.orientation.x(), -0.148573f);
  EXPECT_EQ(thumb.orientation.y(), -0.329845f);
  EXPECT_EQ(thumb.orientation.z(), -0.726142f);
  EXPECT_EQ(thumb.orientation.w(), 0.584676f);
  EXPECT_EQ(rows[1].frame.hand, Hand::Right);
  EXPECT_EQ(rows[1].frame.t_ns, 11111111);

  std::map<std::string, int> labels;
  for (const auto& r : rows) {
    ++labels[r.label];
    EXPECT_EQ(r.frame[Joint::Palm].flags, 0u);
    EXPECT_EQ(r.frame[Joint::Palm].position, Eigen::Vector3f::Zero());
    for (const auto& joint : r.frame.joints) EXPECT_TRUE(std::isnan(joint.radius));
    for (std::size_t j = 1; j < kJointCount; ++j) EXPECT_EQ(r.frame.joints[j].flags, 15u);
  }
  EXPECT_EQ(labels, (std::map<std::string, int>{{"fist", 2}, {"pointing", 2}, {"unknown", 10}}));
}

TEST(CaptureQuest, RewritingTheRealFileKeepsEveryValue) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  CaptureReader reader(test::shared_path(kQuestPoses));
  std::vector<CaptureRow> rows;
  CaptureRow row;
  while (reader.next(row)) rows.push_back(row);

  const fs::path dir = handloco::test::output_dir();
  const auto copy = dir / "copy.capture.csv";
  write_capture(copy, reader.metadata(), rows);
  expect_reads_back(copy, rows);
}

// ---------------------------------------------------------------- accepted variants

TEST(CaptureReader, AcceptsCrLfLineEnds) {
  std::string text = capture_text({valid_cells(1), valid_cells(2, "right")});
  std::string crlf;
  for (char c : text) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  CaptureMetadata metadata;
  const auto rows = read_all("# format: handloco-capture/1\r\n# space: local\r\n" + crlf.substr(crlf.find('\n') + 1),
                             &metadata);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(metadata.space, "local");
  EXPECT_EQ(rows[1].frame.hand, Hand::Right);
  EXPECT_EQ(rows[1].frame[Joint::LittleTip].flags, 15u);  // the last cell lost its \r
}

TEST(CaptureReader, ToleratesTrailingEmptyLines) {
  const std::string text = capture_text({valid_cells(1)});
  EXPECT_EQ(read_all(text + "\n").size(), 1u);
  EXPECT_EQ(read_all(text + "\r\n\n").size(), 1u);
}

// The contract ends every line with a line end and the writer always does, so
// a last line without one was cut short — by a crash, a kill, a full disk —
// even when what is left of it happens to parse (a number cut after a digit).
TEST(CaptureReader, ALastLineWithoutLineEndIsACutShortRecording) {
  const std::string text = capture_text({valid_cells(1), valid_cells(2), valid_cells(3)});
  const std::string cut_inside_a_row = text.substr(0, text.size() - 40);
  const std::string cut_at_the_line_end = text.substr(0, text.size() - 1);
  for (const std::string& cut : {cut_inside_a_row, cut_at_the_line_end}) {
    const std::string message = read_error(cut);
    EXPECT_NE(message.find("bad.csv:5: the last line has no line end: the file was cut short"), std::string::npos)
        << message;
    EXPECT_NE(message.find("--salvage"), std::string::npos) << message;
  }
}

TEST(CaptureReader, SalvageKeepsEveryCompleteRowAndCountsTheDroppedOne) {
  const std::string text = capture_text({valid_cells(1), valid_cells(2), valid_cells(3)});
  for (const std::size_t cut : {std::size_t{1}, std::size_t{40}, std::size_t{400}}) {
    std::istringstream in(text.substr(0, text.size() - cut));
    CaptureReader reader(in, "cut.csv");
    reader.set_salvage(true);
    std::vector<CaptureRow> rows;
    CaptureRow row;
    while (reader.next(row)) rows.push_back(row);
    ASSERT_EQ(rows.size(), 2u) << "cut " << cut;
    EXPECT_EQ(rows[1].frame.t_ns, 2);
    EXPECT_EQ(reader.dropped_rows(), 1);
  }
  // A whole file salvages to itself and drops nothing.
  std::istringstream whole(text);
  CaptureReader reader(whole, "whole.csv");
  reader.set_salvage(true);
  std::size_t rows = 0;
  CaptureRow row;
  while (reader.next(row)) ++rows;
  EXPECT_EQ(rows, 3u);
  EXPECT_EQ(reader.dropped_rows(), 0);
}

TEST(CaptureReader, EmptyLineInsideTheDataIsAnError) {
  const std::string text = "# format: handloco-capture/1\n" + header_line() + "\n" + join(valid_cells(1)) + "\n\n" +
                           join(valid_cells(2)) + "\n";
  EXPECT_THAT(read_error(text), AllOf(HasSubstr("bad.csv:4:"), HasSubstr("empty line")));
}

TEST(CaptureReader, KeepsUnknownMetadataKeysInOrder) {
  CaptureMetadata metadata;
  read_all("# format: handloco-capture/1\n# zeta: last letter\n# source: s\n# alpha: a: b\n# labels: fist, "
           "pointing ,unknown\n" +
               header_line() + "\n",
           &metadata);
  EXPECT_EQ(metadata.source, "s");
  EXPECT_FALSE(metadata.space.has_value());
  EXPECT_FALSE(metadata.units.has_value());
  EXPECT_EQ(metadata.labels, (std::vector<std::string>{"fist", "pointing", "unknown"}));
  EXPECT_EQ(metadata.extra,
            (std::vector<std::pair<std::string, std::string>>{{"zeta", "last letter"}, {"alpha", "a: b"}}));
}

TEST(CaptureReader, IgnoresCellsWhoseValidBitIsClear) {
  auto cells = valid_cells(5);
  set(cells, "index_tip_flags", "2");  // position valid only: junk orientation must not be read
  set(cells, "index_tip_qx", "junk");
  set(cells, "index_tip_qw", "7");
  set(cells, "ring_tip_flags", "1");  // orientation valid only: empty position is fine
  set(cells, "ring_tip_px", "");
  set(cells, "ring_tip_py", "");
  set(cells, "ring_tip_pz", "");
  set(cells, "ring_tip_r", "");
  const auto rows = read_all(capture_text({cells}));
  ASSERT_EQ(rows.size(), 1u);
  const auto& index_tip = rows[0].frame[Joint::IndexTip];
  EXPECT_EQ(index_tip.flags, 2u);
  EXPECT_EQ(index_tip.orientation.coeffs(), Eigen::Quaternionf::Identity().coeffs());
  EXPECT_EQ(index_tip.position, Eigen::Vector3f(0.010f, 0.5f, -0.25f));
  const auto& ring_tip = rows[0].frame[Joint::RingTip];
  EXPECT_EQ(ring_tip.position, Eigen::Vector3f::Zero());
  EXPECT_TRUE(std::isnan(ring_tip.radius));
  EXPECT_FLOAT_EQ(rows[0].frame[Joint::Wrist].radius, 0.01f);
}

TEST(CaptureReader, InactiveHandMayLeaveEveryJointCellEmpty) {
  const auto rows = read_all(capture_text({inactive_cells(3)}));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_FALSE(rows[0].frame.active);
  EXPECT_EQ(rows[0].label, "");
  for (const auto& joint : rows[0].frame.joints) EXPECT_EQ(joint.flags, 0u);
}

TEST(CaptureReader, ReusedRowIsFullyOverwritten) {
  auto with_head = valid_cells(1);
  for (const char* c : {"head_px", "head_py", "head_pz", "head_qx", "head_qy", "head_qz"}) set(with_head, c, "0");
  set(with_head, "head_qw", "1");
  std::istringstream in(capture_text({with_head, inactive_cells(2, "left")}));
  CaptureReader reader(in, "reuse.csv");
  CaptureRow row;
  ASSERT_TRUE(reader.next(row));
  EXPECT_TRUE(row.head.has_value());
  EXPECT_EQ(row.label, "fist");
  ASSERT_TRUE(reader.next(row));
  EXPECT_EQ(reader.line(), 4);
  EXPECT_FALSE(row.head.has_value());
  EXPECT_EQ(row.label, "");
  EXPECT_EQ(row.frame[Joint::IndexTip].position, Eigen::Vector3f::Zero());
  EXPECT_TRUE(std::isnan(row.frame[Joint::IndexTip].radius));
  EXPECT_FALSE(reader.next(row));
}

TEST(CaptureReader, EqualTimesWithinAHandAreAllowed) {
  const auto rows = read_all(capture_text({valid_cells(100), valid_cells(100), valid_cells(50, "right")}));
  EXPECT_EQ(rows.size(), 3u);
}

// ---------------------------------------------------------------- errors: file and metadata

TEST(CaptureReaderErrors, UnopenableFileNamesTheFile) {
  const fs::path dir = handloco::test::output_dir();
  const auto path = dir / "nope.capture.csv";
  try {
    CaptureReader reader(path);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(path.string()), HasSubstr("does not exist")));
    EXPECT_EQ(e.line(), 0);
  }
}

TEST(CaptureReaderErrors, EmptyFile) {
  EXPECT_THAT(read_error(""), AllOf(StartsWith("bad.csv: "), HasSubstr("missing `# format")));
}

TEST(CaptureReaderErrors, MissingFormatLine) {
  EXPECT_THAT(read_error(header_line() + "\n"), AllOf(StartsWith("bad.csv:1: "), HasSubstr("missing `# format")));
  EXPECT_THAT(read_error("# source: x\n# format: handloco-capture/1\n" + header_line() + "\n"),
              AllOf(StartsWith("bad.csv:1: "), HasSubstr("missing `# format")));
}

TEST(CaptureReaderErrors, UnknownFormatVersion) {
  EXPECT_THAT(read_error("# format: handloco-capture/2\n" + header_line() + "\n"),
              AllOf(StartsWith("bad.csv:1: "), HasSubstr("unknown format version"), HasSubstr("handloco-capture/2")));
}

TEST(CaptureReaderErrors, MalformedOrContradictoryMetadata) {
  const std::string header = header_line() + "\n";
  EXPECT_THAT(read_error("# format: handloco-capture/1\n# just a comment\n" + header),
              AllOf(StartsWith("bad.csv:2: "), HasSubstr("`# key: value`")));
  EXPECT_THAT(read_error("# format: handloco-capture/1\n# units: cm\n" + header),
              AllOf(StartsWith("bad.csv:2: "), HasSubstr("unknown units `cm`")));
  EXPECT_THAT(read_error("# format: handloco-capture/1\n# space: world\n" + header),
              AllOf(StartsWith("bad.csv:2: "), HasSubstr("unknown space `world`")));
  EXPECT_THAT(read_error("# format: handloco-capture/1\n# source: a\n# source: b\n" + header),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("duplicate"), HasSubstr("source")));
  EXPECT_THAT(read_error("# format: handloco-capture/1\n# source: a\n"),
              AllOf(StartsWith("bad.csv:2: "), HasSubstr("no header row")));
}

TEST(CaptureReaderErrors, HeaderColumnDiffers) {
  std::string header = header_line();
  header.replace(header.find("palm_py"), 7, "palm_y");
  EXPECT_THAT(read_error("# format: handloco-capture/1\n" + header + "\n"),
              AllOf(StartsWith("bad.csv:2: "), HasSubstr("header column 13"), HasSubstr("`palm_y`"),
                    HasSubstr("expected `palm_py`")));
}

TEST(CaptureReaderErrors, HeaderColumnCountWrong) {
  const std::string header = header_line();
  const std::string short_header = header.substr(0, header.rfind(','));
  EXPECT_THAT(read_error("# format: handloco-capture/1\n" + short_header + "\n"),
              AllOf(StartsWith("bad.csv:2: "), HasSubstr("244 columns, expected 245"), HasSubstr("little_tip_flags")));
  EXPECT_THAT(read_error("# format: handloco-capture/1\n" + header + ",extra\n"),
              AllOf(StartsWith("bad.csv:2: "), HasSubstr("246 columns, expected 245")));
}

// ---------------------------------------------------------------- errors: rows

TEST(CaptureReaderErrors, WrongColumnCount) {
  auto short_row = valid_cells(2);
  short_row.pop_back();
  EXPECT_THAT(read_error(capture_text({valid_cells(1), short_row})),
              AllOf(StartsWith("bad.csv:4: "), HasSubstr("244 columns, expected 245")));
  auto long_row = valid_cells(2);
  long_row.push_back("1");
  EXPECT_THAT(read_error(capture_text({long_row})), AllOf(StartsWith("bad.csv:3: "), HasSubstr("246 columns")));
}

TEST(CaptureReaderErrors, NonNumberShowsCellText) {
  auto cells = valid_cells(1);
  EXPECT_THAT(read_error(capture_text({set(cells, "thumb_tip_py", "0.1x")})),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("thumb_tip_py"), HasSubstr("`0.1x`"), HasSubstr("not a number")));
  cells = valid_cells(1);
  EXPECT_THAT(read_error(capture_text({set(cells, "wrist_r", "abc")})),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("wrist_r"), HasSubstr("`abc`")));
}

TEST(CaptureReaderErrors, NonFiniteInValidCell) {
  for (const char* text : {"nan", "inf", "-inf"}) {
    auto cells = valid_cells(1);
    EXPECT_THAT(read_error(capture_text({set(cells, "index_distal_pz", text)})),
                AllOf(StartsWith("bad.csv:3: "), HasSubstr("index_distal_pz"), HasSubstr("not finite")));
  }
  auto cells = valid_cells(1);
  EXPECT_THAT(read_error(capture_text({set(cells, "palm_r", "nan")})),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("palm_r"), HasSubstr("not finite")));
}

TEST(CaptureReaderErrors, ActiveNotZeroOrOne) {
  auto cells = valid_cells(1);
  EXPECT_THAT(read_error(capture_text({set(cells, "active", "2")})),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("column active"), HasSubstr("`2`"), HasSubstr("0 or 1")));
}

TEST(CaptureReaderErrors, FlagsNotAnIntegerInRange) {
  for (const char* text : {"16", "-1", "1.5", "x", "0x3"}) {
    auto cells = valid_cells(1);
    EXPECT_THAT(read_error(capture_text({set(cells, "middle_tip_flags", text)})),
                AllOf(StartsWith("bad.csv:3: "), HasSubstr("middle_tip_flags"), HasSubstr("0..15")))
        << text;
  }
  auto cells = valid_cells(1);  // empty flags is only allowed for an inactive hand
  EXPECT_THAT(read_error(capture_text({set(cells, "palm_flags", "")})),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("palm_flags"), HasSubstr("empty")));
}

TEST(CaptureReaderErrors, TimeNotInt64) {
  for (const char* text : {"12.5", "t", "", "99999999999999999999"}) {
    auto cells = valid_cells(1);
    EXPECT_THAT(read_error(capture_text({valid_cells(0), set(cells, "t_ns", text)})),
                AllOf(StartsWith("bad.csv:4: "), HasSubstr("t_ns"), HasSubstr("int")))
        << text;
  }
}

TEST(CaptureReaderErrors, NonUnitJointQuaternion) {
  auto cells = valid_cells(1);
  set(cells, "index_tip_qw", "1.002");
  EXPECT_THAT(read_error(capture_text({cells})),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("index_tip_qx"), HasSubstr("unit length")));
  // Within 1e-3 is accepted and kept as written (not renormalized).
  cells = valid_cells(1);
  set(cells, "index_tip_qw", "1.0009");
  const auto rows = read_all(capture_text({cells}));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].frame[Joint::IndexTip].orientation.w(), 1.0009f);
}

TEST(CaptureReaderErrors, NonUnitHeadQuaternion) {
  auto cells = valid_cells(1);
  for (const char* c : {"head_px", "head_py", "head_pz", "head_qx", "head_qy", "head_qz"}) set(cells, c, "0.5");
  set(cells, "head_qw", "0.5");
  ASSERT_EQ(read_all(capture_text({cells})).size(), 1u);  // 0.5^4 x 4 = unit
  set(cells, "head_qw", "0.6");
  EXPECT_THAT(read_error(capture_text({cells})),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("head_qx"), HasSubstr("unit length")));
}

TEST(CaptureReaderErrors, TimeGoingBackwardsWithinAHand) {
  // The right hand's earlier time is fine: monotonic is per hand.
  EXPECT_THAT(read_error(capture_text({valid_cells(100, "left"), valid_cells(50, "right"), valid_cells(99, "left")})),
              AllOf(StartsWith("bad.csv:5: "), HasSubstr("backwards"), HasSubstr("left"), HasSubstr("line 3")));
}

TEST(CaptureReaderErrors, UnknownHand) {
  EXPECT_THAT(read_error(capture_text({valid_cells(1, "both")})),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("column hand"), HasSubstr("`both`")));
  EXPECT_THAT(read_error(capture_text({valid_cells(1, "Left")})), HasSubstr("unknown hand `Left`"));
}

TEST(CaptureReaderErrors, ValidBitSetButCellEmpty) {
  auto cells = valid_cells(1);
  EXPECT_THAT(read_error(capture_text({set(cells, "ring_distal_py", "")})),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("ring_distal_py is empty"), HasSubstr("position-valid")));
  cells = valid_cells(1);
  EXPECT_THAT(read_error(capture_text({set(cells, "ring_distal_qz", "")})),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("ring_distal_qz is empty"), HasSubstr("orientation-valid")));
}

TEST(CaptureReaderErrors, HeadPartlyEmpty) {
  auto cells = valid_cells(1);
  for (const char* c : {"head_px", "head_py", "head_pz", "head_qx", "head_qy", "head_qz"}) set(cells, c, "0");
  EXPECT_THAT(read_error(capture_text({cells})),
              AllOf(StartsWith("bad.csv:3: "), HasSubstr("head_qw"), HasSubstr("empty"), HasSubstr("all 7")));
}

TEST(CaptureReaderErrors, StopsAtFirstBadRow) {
  std::istringstream in(capture_text({valid_cells(1), valid_cells(2, "north"), valid_cells(3)}));
  CaptureReader reader(in, "bad.csv");
  CaptureRow row;
  ASSERT_TRUE(reader.next(row));
  EXPECT_EQ(row.frame.t_ns, 1);
  EXPECT_THROW(reader.next(row), InputError);
}

// ---------------------------------------------------------------- streaming

// Hands out a capture one line per underflow(), generating rows on demand, and
// counts the bytes the reader has pulled.
class LazyCaptureBuffer : public std::streambuf {
 public:
  explicit LazyCaptureBuffer(std::int64_t rows) : rows_available_(rows) {
    chunk_ = "# format: handloco-capture/1\n# source: lazy\n" + header_line() + "\n";
    preamble_size_ = chunk_.size();
    setg(nullptr, nullptr, nullptr);
  }
  std::size_t bytes_served() const { return bytes_served_; }
  std::size_t preamble_size() const { return preamble_size_; }
  std::size_t row_size_bound() const { return join(inactive_cells(rows_available_, "right")).size() + 1; }

 protected:
  int_type underflow() override {
    if (gptr() != nullptr && gptr() < egptr()) return traits_type::to_int_type(*gptr());
    if (started_) {
      if (next_row_ >= rows_available_) return traits_type::eof();
      // Untracked rows keep the pulled-bytes bound tight; they still take the full split path.
      chunk_ = join(inactive_cells(next_row_, next_row_ % 2 == 0 ? "left" : "right")) + "\n";
      ++next_row_;
    }
    started_ = true;
    bytes_served_ += chunk_.size();
    setg(chunk_.data(), chunk_.data(), chunk_.data() + chunk_.size());
    return traits_type::to_int_type(*gptr());
  }

 private:
  std::int64_t rows_available_;
  std::int64_t next_row_ = 0;
  bool started_ = false;
  std::string chunk_;
  std::size_t preamble_size_ = 0;
  std::size_t bytes_served_ = 0;
};

TEST(CaptureReaderStreaming, PullsOnlyWhatItReads) {
  LazyCaptureBuffer buffer(1'000'000);  // about 250 MB if it were all pulled
  std::istream in(&buffer);
  CaptureReader reader(in, "lazy");
  EXPECT_EQ(reader.metadata().source, "lazy");
  EXPECT_EQ(buffer.bytes_served(), buffer.preamble_size());  // construction read nothing past the header

  CaptureRow row;
  for (std::int64_t i = 0; i < 10; ++i) {
    ASSERT_TRUE(reader.next(row));
    EXPECT_EQ(row.frame.t_ns, i);
  }
  EXPECT_EQ(reader.line(), 13);
  EXPECT_LE(buffer.bytes_served(), buffer.preamble_size() + 11 * buffer.row_size_bound());
  EXPECT_LT(buffer.bytes_served(), 10'000u) << "only a few kB for 10 rows";
}

// ---------------------------------------------------------------- writer: .partial and commit

TEST(CaptureWriter, WritesToPartialAndCommitRenames) {
  const fs::path dir = handloco::test::output_dir();
  const auto path = dir / "rec.capture.csv";
  const auto rows = random_rows(3);
  CaptureWriter writer(path, sample_metadata());
  EXPECT_EQ(writer.partial_path(), dir / "rec.capture.csv.partial");
  for (const auto& row : rows) writer.write(row);
  writer.flush();
  EXPECT_FALSE(fs::exists(path)) << "nothing at the final path before commit()";
  EXPECT_TRUE(fs::exists(writer.partial_path()));
  EXPECT_EQ(writer.rows_written(), static_cast<std::int64_t>(rows.size()));

  writer.commit();
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(writer.partial_path()));
  EXPECT_EQ(read_capture(path).size(), rows.size());
  EXPECT_THROW(writer.write(rows[0]), std::logic_error);
}

TEST(CaptureWriter, PartialIsKeptWithItsRowsWhenNotCommitted) {
  const fs::path dir = handloco::test::output_dir();
  const auto path = dir / "crash.capture.csv";
  const auto partial = CaptureWriter::partial_path_for(path);
  const auto rows = random_rows(4);
  {
    CaptureWriter writer(path, CaptureMetadata{});
    for (const auto& row : rows) writer.write(row);
  }  // destroyed without commit()
  EXPECT_FALSE(fs::exists(path));
  ASSERT_TRUE(fs::exists(partial));
  expect_reads_back(partial, rows);
}

TEST(CaptureWriter, RefusesToTruncateAnExistingPartial) {
  const fs::path dir = handloco::test::output_dir();
  const auto path = dir / "again.capture.csv";
  const auto partial = CaptureWriter::partial_path_for(path);
  { std::ofstream(partial, std::ios::binary) << "rows of an earlier recording\n"; }
  try {
    CaptureWriter writer(path, CaptureMetadata{});
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(partial.string()), HasSubstr("exists")));
  }
  EXPECT_EQ(read_text(partial), "rows of an earlier recording\n");
}

TEST(CaptureWriter, CommitReplacesAnExistingCapture) {
  const fs::path dir = handloco::test::output_dir();
  const auto path = dir / "replace.capture.csv";
  write_capture(path, CaptureMetadata{}, random_rows(2));
  write_capture(path, CaptureMetadata{}, random_rows(5));
  EXPECT_EQ(read_capture(path).size(), 10u);
}

TEST(CaptureWriter, RejectsWhatTheFormatCannotCarry) {
  const fs::path dir = handloco::test::output_dir();
  CaptureRow row;
  row.label = "a,b";
  CaptureWriter writer(dir / "labels.capture.csv", CaptureMetadata{});
  EXPECT_THROW(writer.write(row), std::invalid_argument);
  row.label = "ok";
  row.frame[Joint::Wrist].flags = 16;
  EXPECT_THROW(writer.write(row), std::invalid_argument);

  CaptureMetadata newline;
  newline.source = "two\nlines";
  EXPECT_THROW(CaptureWriter(dir / "meta.capture.csv", newline), std::invalid_argument);
  CaptureMetadata reserved;
  reserved.extra = {{"format", "x"}};
  EXPECT_THROW(CaptureWriter(dir / "meta.capture.csv", reserved), std::invalid_argument);
  EXPECT_FALSE(fs::exists(CaptureWriter::partial_path_for(dir / "meta.capture.csv")));
}

TEST(CaptureWriter, UncreatableFileNamesTheFile) {
  const fs::path dir = handloco::test::output_dir();
  const auto path = dir / "no_such_dir" / "x.capture.csv";
  try {
    CaptureWriter writer(path, CaptureMetadata{});
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("x.capture.csv.partial"));
  }
}

}  // namespace
}  // namespace handloco
