// The two MediaPipe importers: Kazuhito00 keypoint.csv (2-D) and graudt
// asl_landmarks_all.csv (3-D ASL letters). Axis conventions, the nominal
// scale, labels, malformed rows, and the real files' counts.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/shared_data.hpp"
#include "core/test_import_files.hpp"
#include "handloco/hand/finger_chains.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/pipe/features.hpp"
#include "handloco/import/mediapipe2d.hpp"
#include "handloco/import/mediapipe_asl.hpp"
#include "handloco/import/mediapipe_landmarks.hpp"

namespace handloco {
namespace {

using ::testing::HasSubstr;
using Eigen::Vector3d;
using Eigen::Vector3f;

constexpr const char* kKazuhito = "data/hands/mediapipe_kazuhito00/keypoint.csv";
constexpr const char* kAsl = "data/hands/mediapipe_asl_graudt/asl_landmarks_all.csv";

// Splits a line at commas, independently of the importers' own parser.
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

std::string nth_line(const std::filesystem::path& path, int n) {
  std::ifstream in(path);
  std::string line;
  for (int i = 0; i < n; ++i) std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

// A keypoint.csv row: label, then 21 (x, y), a hand-like 2-D shape.
std::string kazuhito_row(int label) {
  std::string row = std::to_string(label);
  for (int i = 0; i < 21; ++i) {
    const double x = i == 0 ? 0.0 : 0.1 * (i % 5) - 0.2;
    const double y = i == 0 ? 0.0 : -0.15 * (1 + i / 5);
    row += "," + std::to_string(x) + "," + std::to_string(y);
  }
  return row;
}

std::string asl_header() {
  std::string h = "label,file";
  for (int i = 0; i < 21; ++i) h += ",x" + std::to_string(i) + ",y" + std::to_string(i) + ",z" + std::to_string(i);
  return h;
}

std::string asl_row(const std::string& letter) {
  std::string row = letter + ",frame_0.npy";
  for (int i = 0; i < 21; ++i) {
    const double x = 0.5 + (i == 0 ? 0.0 : 0.02 * (i % 5) - 0.04);
    const double y = 0.7 - (i == 0 ? 0.0 : 0.05 * (1 + i / 5));
    const double z = -0.002 * i;
    row += "," + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(z);
  }
  return row;
}

// ------------------------------------------------------------ label rules

TEST(ImportMediaPipe, KazuhitoLabels) {
  EXPECT_EQ(kazuhito_label_class("0"), "unknown");   // Open
  EXPECT_EQ(kazuhito_label_class("1"), "fist");      // Close
  EXPECT_EQ(kazuhito_label_class("2"), "pointing");  // Pointer
  EXPECT_EQ(kazuhito_label_class("3"), std::nullopt);
  EXPECT_EQ(kazuhito_label_class(""), std::nullopt);
  EXPECT_EQ(kazuhito_label_class("01"), std::nullopt);
}

TEST(ImportMediaPipe, AslLetterRuleOfSharedReadme) {
  // ../shared/README.md: fist A M N S T; pointing D Z; excluded E G L Q X;
  // unknown every other letter.
  std::map<std::string, std::string> expected;
  for (char c = 'A'; c <= 'Z'; ++c) expected[std::string(1, c)] = "unknown";
  for (const char* l : {"A", "M", "N", "S", "T"}) expected[l] = "fist";
  for (const char* l : {"D", "Z"}) expected[l] = "pointing";
  for (const char* l : {"E", "G", "L", "Q", "X"}) expected[l] = "excluded";
  for (const auto& [letter, cls] : expected) EXPECT_EQ(asl_letter_class(letter), cls) << letter;
  for (const char* bad : {"a", "", "AB", "1", "?", " A"}) EXPECT_EQ(asl_letter_class(bad), std::nullopt) << bad;
}

// ----------------------------------------------------------- conversions

TEST(ImportMediaPipe, KazuhitoRowBecomesAPositionOnlyFrame) {
  std::istringstream in(kazuhito_row(1) + "\n" + kazuhito_row(2) + "\r\n" + kazuhito_row(0) + "\n\n");
  MediaPipe2dSource source(in, "k.csv");
  const auto rows = test::all_rows(source);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].label, "fist");
  EXPECT_EQ(rows[1].label, "pointing");
  EXPECT_EQ(rows[2].label, "unknown");
  EXPECT_EQ(rows[1].frame.t_ns, MediaPipe2dSource::kFramePeriodNs);
  const HandFrame& f = rows[0].frame;
  EXPECT_TRUE(f.active);
  EXPECT_EQ(f.hand, Hand::Right);
  EXPECT_FALSE(f[Joint::Palm].position_valid());
  EXPECT_FALSE(f[Joint::IndexMetacarpal].position_valid());
  for (Joint j : kMediaPipeJoint) {
    EXPECT_EQ(f[j].flags, location_flags::kPositionValid | location_flags::kPositionTracked) << joint_name(j);
    EXPECT_EQ(f[j].position.z(), 0.0f) << "2-D: z = 0";
  }
  EXPECT_EQ(f[Joint::Wrist].position, Vector3f::Zero());
  EXPECT_NEAR(f[Joint::MiddleProximal].position.norm(), kImportedHandSize, 1e-7);
  // Image y points down: fingers above the wrist in the image (y < 0) come out +Y.
  EXPECT_GT(f[Joint::MiddleTip].position.y(), 0.0f);
  EXPECT_EQ(source.metadata().extra.size(), 1u);
  EXPECT_EQ(source.metadata().extra[0], (std::pair<std::string, std::string>("dimensions", "2")));
  EXPECT_THAT(*source.metadata().source, HasSubstr("z = 0"));
}

TEST(ImportMediaPipe, KazuhitoHandOption) {
  std::istringstream in(kazuhito_row(1) + "\n");
  MediaPipe2dSource source(in, "k.csv", Hand::Left);
  CaptureRow row;
  ASSERT_TRUE(source.next(row));
  EXPECT_EQ(row.frame.hand, Hand::Left);
}

TEST(ImportMediaPipe, AslAxesAspectAndScale) {
  // x right, y down, z away from the camera -> X = x, Y = -y * aspect, Z = -z,
  // then wrist at the origin and |middle_proximal| = kImportedHandSize.
  std::istringstream in(asl_header() + "\r\n" + asl_row("B") + "\r\n");
  MediaPipeAslSource source(in, "asl.csv", Hand::Left, 0.5);
  CaptureRow row;
  ASSERT_TRUE(source.next(row));
  const auto cells = fields_of(asl_row("B"));
  const auto raw = [&](int landmark) {
    return Vector3d(std::stod(cells[2 + 3 * landmark]), std::stod(cells[3 + 3 * landmark]), std::stod(cells[4 + 3 * landmark]));
  };
  const auto converted = [&](int landmark) {
    const Vector3d d = raw(landmark) - raw(0);
    return Vector3d(d.x(), -d.y() * 0.5, -d.z());
  };
  const double scale = kImportedHandSize / converted(9).norm();
  for (int i = 0; i < 21; ++i) {
    const Vector3f expected = (converted(i) * scale).cast<float>();
    EXPECT_LT((row.frame[kMediaPipeJoint[static_cast<std::size_t>(i)]].position - expected).norm(), 1e-7f) << i;
  }
  EXPECT_EQ(row.frame.hand, Hand::Left);
  EXPECT_EQ(row.label, "unknown");
  EXPECT_THAT(*source.metadata().source, HasSubstr("-y * 0.5"));
  EXPECT_FALSE(source.next(row));
}

TEST(ImportMediaPipe, AslDepthScaleMultipliesOnlyTheDepth) {
  // Z = -z * depth scale before the hand is scaled; x and y are as at scale 1.
  const auto import_row = [](double depth_scale) {
    std::istringstream in(asl_header() + "\n" + asl_row("B") + "\n");
    MediaPipeAslSource source(in, "asl.csv", Hand::Left, 0.5, depth_scale);
    CaptureRow row;
    EXPECT_TRUE(source.next(row));
    return std::pair(row, *source.metadata().source);
  };
  const auto [plain, plain_source] = import_row(1.0);
  const auto [deep, deep_source] = import_row(2.0);
  // Each is scaled to the same wrist-middle_proximal length, by its own factor
  // c: x and y change by c alone, z by 2 c.
  for (Joint j : {Joint::IndexTip, Joint::LittleTip, Joint::ThumbTip, Joint::MiddleProximal}) {
    const Vector3f a = plain.frame[j].position;
    const Vector3f b = deep.frame[j].position;
    ASSERT_GT(a.cwiseAbs().minCoeff(), 1e-3f) << static_cast<int>(j);
    const float c = b.x() / a.x();
    EXPECT_NEAR(b.y() / a.y(), c, 1e-4f) << static_cast<int>(j);
    EXPECT_NEAR(b.z() / a.z(), 2.0f * c, 1e-4f) << static_cast<int>(j);
  }
  EXPECT_THAT(plain_source, HasSubstr("Z = -z (relative depth)"));
  EXPECT_THAT(deep_source, HasSubstr("Z = -z * 2 (relative depth, rescaled)"));
}

TEST(ImportMediaPipe, AslBadDepthScaleIsRefused) {
  std::istringstream in(asl_header() + "\n");
  EXPECT_THROW(MediaPipeAslSource(in, "asl.csv", Hand::Left, kAslDefaultAspect, 0.0), std::invalid_argument);
  std::istringstream in2(asl_header() + "\n");
  EXPECT_THROW(MediaPipeAslSource(in2, "asl.csv", Hand::Left, kAslDefaultAspect, -1.5), std::invalid_argument);
  ImportOptions options;
  options.depth_scale = 1.5;
  EXPECT_THROW(open_import_source(ImportFormat::MediaPipe2d, "k.csv", options), std::invalid_argument);
}

TEST(ImportMediaPipe, AslBadAspectIsRefused) {
  std::istringstream in(asl_header() + "\n");
  EXPECT_THROW(MediaPipeAslSource(in, "asl.csv", Hand::Left, 0.0), std::invalid_argument);
  std::istringstream in2(asl_header() + "\n");
  EXPECT_THROW(MediaPipeAslSource(in2, "asl.csv", Hand::Left, std::nan("")), std::invalid_argument);
}

// ------------------------------------------------------------ malformed

std::string kazuhito_error(const std::string& text) { return test::import_error_of<MediaPipe2dSource>(text, "k.csv"); }

std::string asl_error(const std::string& text) { return test::import_error_of<MediaPipeAslSource>(text, "asl.csv"); }

TEST(ImportMediaPipe, KazuhitoMalformedRows) {
  const std::string good = kazuhito_row(0) + "\n" + kazuhito_row(1) + "\n";
  EXPECT_THAT(kazuhito_error(good + "1,0.5,0.5\n"), HasSubstr("k.csv:3: row has 3 fields, expected 43"));
  EXPECT_THAT(kazuhito_error(good + kazuhito_row(1) + ",0.1\n"), HasSubstr("k.csv:3: row has 44 fields"));
  EXPECT_THAT(kazuhito_error(good + "3" + kazuhito_row(1).substr(1) + "\n"),
              HasSubstr("k.csv:3: field 1 (label): `3` is not a label"));
  std::string text_cell = kazuhito_row(2);
  text_cell.replace(text_cell.find(",0.000000,"), 10, ",zero,");  // the wrist's x
  EXPECT_THAT(kazuhito_error(good + text_cell + "\n"), HasSubstr("k.csv:3: field 2 (x0): `zero` is not a finite number"));
  std::string inf_cell = kazuhito_row(2);
  inf_cell.replace(inf_cell.rfind(','), std::string::npos, ",inf");
  EXPECT_THAT(kazuhito_error(good + inf_cell + "\n"), HasSubstr("k.csv:3: field 43 (y20): `inf` is not a finite number"));
  EXPECT_THAT(kazuhito_error(kazuhito_row(0) + "\n\n" + kazuhito_row(1) + "\n"), HasSubstr("k.csv:2: empty line"));
  // All landmarks at the wrist: no hand size.
  std::string collapsed = "1";
  for (int i = 0; i < 42; ++i) collapsed += ",0";
  EXPECT_THAT(kazuhito_error(good + collapsed + "\n"), HasSubstr("k.csv:3: degenerate hand"));
}

TEST(ImportMediaPipe, AslMalformedHeaderAndRows) {
  EXPECT_THAT(asl_error(""), HasSubstr("asl.csv: empty file"));
  std::string header = asl_header();
  EXPECT_THAT(asl_error("letter" + header.substr(5) + "\n"), HasSubstr("asl.csv:1: header field 1 is `letter`"));
  EXPECT_THAT(asl_error(header + ",extra\n"), HasSubstr("asl.csv:1: header has 66 fields, expected 65"));
  const std::string good = header + "\n" + asl_row("A") + "\n";
  EXPECT_THAT(asl_error(good + asl_row("a") + "\n"), HasSubstr("asl.csv:3: field 1 (label): `a` is not a letter A-Z"));
  EXPECT_THAT(asl_error(good + "A,f.npy,0.5\n"), HasSubstr("asl.csv:3: row has 3 fields, expected 65"));
  std::string bad_number = asl_row("S");
  bad_number.replace(bad_number.find(",0.700000,"), 10, ",0.7x,");  // the wrist's y
  EXPECT_THAT(asl_error(good + bad_number + "\n"), HasSubstr("asl.csv:3: field 4 (y0): `0.7x` is not a finite number"));
}

TEST(ImportMediaPipe, MissingFileIsAnInputError) {
  EXPECT_THAT(test::input_error_of([] { MediaPipe2dSource("/nonexistent/keypoint.csv"); }),
              HasSubstr("/nonexistent/keypoint.csv: file does not exist"));
  EXPECT_THAT(test::input_error_of([] { MediaPipeAslSource("/nonexistent/asl.csv"); }),
              HasSubstr("/nonexistent/asl.csv: file does not exist"));
}

// ------------------------------------------------------------- real files

std::map<std::string, std::int64_t> labels_after_import(ImportFormat format, const char* shared, const std::string& out_name) {
  const auto out = test::output_dir() / out_name;
  auto source = open_import_source(format, test::shared_path(shared), {});
  const ImportSummary summary = import_capture(*source, out, shared);
  // Read back with the capture reader: the written file is valid capture CSV v1.
  std::map<std::string, std::int64_t> read_back;
  CaptureReader reader(out);
  CaptureRow row;
  while (reader.next(row)) ++read_back[row.label];
  EXPECT_EQ(read_back, summary.rows_per_label);
  return read_back;
}

TEST(ImportMediaPipeReal, KazuhitoCountsPerClass) {
  HANDLOCO_REQUIRE_SHARED(kKazuhito);
  // Counted independently: awk -F, '{c[$1]++} END{for(k in c) print k, c[k]}' keypoint.csv
  //   -> 0: 1522, 1: 1572, 2: 1356 (4,450 rows).
  const auto counts = labels_after_import(ImportFormat::MediaPipe2d, kKazuhito, "kazuhito.capture.csv");
  EXPECT_EQ(counts, (std::map<std::string, std::int64_t>{{"unknown", 1522}, {"fist", 1572}, {"pointing", 1356}}));
}

TEST(ImportMediaPipeReal, AslCountsPerClass) {
  HANDLOCO_REQUIRE_SHARED(kAsl);
  // Counted independently:
  //   awk -F, 'NR>1{l=$1; c=(l~/^[AMNST]$/)?"fist":(l~/^[DZ]$/)?"pointing":
  //            (l~/^[EGLQX]$/)?"excluded":"unknown"; n[c]++} END{for(k in n) print k, n[k]}'
  //   -> fist 2015, pointing 807, excluded 2028, unknown 5658 (10,508 rows);
  // the per-letter counts (cut -d, -f1 | sort | uniq -c) agree: A 404 + M 404 +
  // N 404 + S 400 + T 403 = 2015, D 404 + Z 403 = 807, E 403 + G 404 + L 405 +
  // Q 411 + X 405 = 2028.
  const auto counts = labels_after_import(ImportFormat::MediaPipeAsl, kAsl, "asl.capture.csv");
  EXPECT_EQ(counts, (std::map<std::string, std::int64_t>{
                        {"fist", 2015}, {"pointing", 807}, {"excluded", 2028}, {"unknown", 5658}}));
}

TEST(ImportMediaPipeReal, KazuhitoSpotCheckFirstRow) {
  HANDLOCO_REQUIRE_SHARED(kKazuhito);
  const auto path = test::shared_path(kKazuhito);
  const auto cells = fields_of(nth_line(path, 1));
  ASSERT_EQ(cells.size(), 43u);
  MediaPipe2dSource source(path);
  CaptureRow row;
  ASSERT_TRUE(source.next(row));
  EXPECT_EQ(row.label, cells[0] == "0" ? "unknown" : cells[0] == "1" ? "fist" : "pointing");
  const auto raw = [&](int i) { return Vector3d(std::stod(cells[1 + 2 * i]), -std::stod(cells[2 + 2 * i]), 0.0); };
  const double scale = kImportedHandSize / (raw(9) - raw(0)).norm();
  for (int i : {1, 4, 8, 12, 20}) {
    const Vector3f expected = ((raw(i) - raw(0)) * scale).cast<float>();
    EXPECT_LT((row.frame[kMediaPipeJoint[static_cast<std::size_t>(i)]].position - expected).norm(), 1e-7f) << i;
  }
}

TEST(ImportMediaPipeReal, AslSpotCheckFirstRow) {
  HANDLOCO_REQUIRE_SHARED(kAsl);
  const auto path = test::shared_path(kAsl);
  const auto cells = fields_of(nth_line(path, 2));
  ASSERT_EQ(cells.size(), 65u);
  ASSERT_EQ(cells[0], "A");
  MediaPipeAslSource source(path);
  CaptureRow row;
  ASSERT_TRUE(source.next(row));
  EXPECT_EQ(row.label, "fist");
  EXPECT_EQ(row.frame.hand, Hand::Left);
  const double aspect = 720.0 / 1280.0;
  const auto raw = [&](int i) {
    return Vector3d(std::stod(cells[2 + 3 * i]), -std::stod(cells[3 + 3 * i]) * aspect, -std::stod(cells[4 + 3 * i]));
  };
  const double scale = kImportedHandSize / (raw(9) - raw(0)).norm();
  for (int i : {0, 4, 5, 9, 17, 20}) {
    const Vector3f expected = ((raw(i) - raw(0)) * scale).cast<float>();
    EXPECT_LT((row.frame[kMediaPipeJoint[static_cast<std::size_t>(i)]].position - expected).norm(), 1e-7f) << i;
  }
}

TEST(ImportMediaPipeReal, AslGeometryIsALeftHand) {
  // The reason for the `left` default: in the fist letters the curled
  // fingertips must lie on the palm side (-Y of the position frame). Imported
  // as left they do; the same frames declared right put them on the back.
  HANDLOCO_REQUIRE_SHARED(kAsl);
  const FeatureExtractor fx("position");
  std::array<float, 63> f{};
  for (const Hand hand : {Hand::Left, Hand::Right}) {
    MediaPipeAslSource source(test::shared_path(kAsl), hand);
    CaptureRow row;
    std::int64_t fists = 0, palm_side = 0;
    while (source.next(row)) {
      if (row.label != "fist") continue;
      ASSERT_EQ(fx.extract(row.frame, f.data()), FeatureStatus::Ok);
      double tips_y = 0.0;
      for (Joint tip : {Joint::IndexTip, Joint::MiddleTip, Joint::RingTip, Joint::LittleTip}) {
        tips_y += f[*position_feature_offset(tip) + 1];
      }
      ++fists;
      palm_side += tips_y < 0.0;
    }
    ASSERT_EQ(fists, 2015);
    const double fraction = static_cast<double>(palm_side) / static_cast<double>(fists);
    std::printf("ASL fist letters as %s hand: %.1f %% with the fingertips on the palm side\n",
                std::string(hand_name(hand)).c_str(), 100.0 * fraction);
    if (hand == Hand::Left) {
      EXPECT_GT(fraction, 0.9);
    } else {
      EXPECT_LT(fraction, 0.1);
    }
  }
}

// How far the palms of all frames are from one rigid shape, when imported
// with this aspect: generalised Procrustes over the six palm landmarks (wrist,
// thumb CMC, the four MCPs), which no gesture moves much. A wrong aspect
// stretches the palm differently for each hand orientation in the image.
double palm_shape_spread(const std::filesystem::path& path, double aspect) {
  constexpr std::array<Joint, 6> kPalm = {Joint::Wrist, Joint::ThumbMetacarpal, Joint::IndexProximal,
                                          Joint::MiddleProximal, Joint::RingProximal, Joint::LittleProximal};
  using Palm = Eigen::Matrix<double, 3, 6>;
  std::vector<Palm> palms;
  MediaPipeAslSource source(path, Hand::Left, aspect);
  CaptureRow row;
  while (source.next(row)) {
    Palm p;
    for (std::size_t k = 0; k < kPalm.size(); ++k) p.col(static_cast<Eigen::Index>(k)) = row.frame[kPalm[k]].position.cast<double>();
    p.colwise() -= p.rowwise().mean();
    palms.push_back(p / p.norm());
  }
  const auto count = static_cast<double>(palms.size());
  Palm reference = palms.front();
  double spread = 0.0;
  for (int iteration = 0; iteration < 5; ++iteration) {
    Palm mean = Palm::Zero();
    spread = 0.0;
    for (const Palm& p : palms) {
      const Eigen::Matrix3d h = p * reference.transpose();
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
      d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
      const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();  // a proper rotation
      const Palm aligned = r * p;
      mean += aligned;
      spread += (aligned - reference).squaredNorm();
    }
    reference = mean / mean.norm();
    spread /= count;
  }
  return spread;
}

TEST(ImportMediaPipeReal, AslAspectDefaultFitsTheDataBetterThanFourByThree) {
  // The default aspect (9/16) rests on how the set was recorded; the data must
  // agree: palms are more nearly one rigid shape at 9/16 than at 4:3 or 1.
  HANDLOCO_REQUIRE_SHARED(kAsl);
  const auto path = test::shared_path(kAsl);
  const double wide = palm_shape_spread(path, kAslDefaultAspect);
  const double four_three = palm_shape_spread(path, 0.75);
  const double square = palm_shape_spread(path, 1.0);
  std::printf("ASL palm shape spread (Procrustes, lower = more rigid): aspect 0.5625 %.5f, 0.75 %.5f, 1.0 %.5f\n",
              wide, four_three, square);
  EXPECT_LT(wide, four_three);
  EXPECT_LT(four_three, square);
}

// How much the finger bones' lengths vary over all frames, when imported with
// this depth scale: the mean coefficient of variation of each bone's length
// relative to the palm's summed edges. A real hand's bones keep their length,
// so a depth scale that is off lengthens and shortens them as they turn
// toward the camera and away (scripts/asl-depth-scale prints the whole scan).
double bone_length_spread(const std::filesystem::path& path, double depth_scale) {
  using J = Joint;
  constexpr std::array<std::array<J, 2>, 8> kPalmEdges = {{{J::Wrist, J::ThumbMetacarpal},
                                                           {J::Wrist, J::IndexProximal},
                                                           {J::Wrist, J::MiddleProximal},
                                                           {J::Wrist, J::RingProximal},
                                                           {J::Wrist, J::LittleProximal},
                                                           {J::IndexProximal, J::MiddleProximal},
                                                           {J::MiddleProximal, J::RingProximal},
                                                           {J::RingProximal, J::LittleProximal}}};
  std::array<double, 15> sum{}, sum_sq{};
  double frames = 0.0;
  MediaPipeAslSource source(path, Hand::Left, kAslDefaultAspect, depth_scale);
  CaptureRow row;
  const auto length = [&](J a, J b) { return static_cast<double>((row.frame[a].position - row.frame[b].position).norm()); };
  while (source.next(row)) {
    double palm = 0.0;
    for (const auto& [a, b] : kPalmEdges) palm += length(a, b);
    std::size_t bone = 0;
    for (const auto& finger : kFingerChains) {
      for (std::size_t k = 0; k + 1 < finger.size(); ++k, ++bone) {
        const double relative = length(finger[k], finger[k + 1]) / palm;
        sum[bone] += relative;
        sum_sq[bone] += relative * relative;
      }
    }
    frames += 1.0;
  }
  double spread = 0.0;
  for (std::size_t bone = 0; bone < sum.size(); ++bone) {
    const double mean = sum[bone] / frames;
    spread += std::sqrt(std::max(0.0, sum_sq[bone] / frames - mean * mean)) / mean;
  }
  return spread / static_cast<double>(sum.size());
}

TEST(ImportMediaPipeReal, AslDepthIsCompressedAgainstTheImageAxes) {
  // What the card's "Z" and scripts/asl-depth-scale rest on: the set's bones
  // are more nearly constant in length with MediaPipe's depth stretched by 1.5
  // than as given, and stretching it by 3 is too far.
  HANDLOCO_REQUIRE_SHARED(kAsl);
  const auto path = test::shared_path(kAsl);
  const double as_given = bone_length_spread(path, 1.0);
  const double stretched = bone_length_spread(path, 1.5);
  const double too_far = bone_length_spread(path, 3.0);
  std::printf("ASL finger bone length spread (mean CV): depth scale 1 %.4f, 1.5 %.4f, 3 %.4f\n", as_given, stretched,
              too_far);
  EXPECT_LT(stretched, 0.9 * as_given);
  EXPECT_LT(stretched, too_far);
}

TEST(ImportMediaPipeReal, EveryImportedFrameHasPositionFeatures) {
  HANDLOCO_REQUIRE_SHARED(kKazuhito);
  HANDLOCO_REQUIRE_SHARED(kAsl);
  const FeatureExtractor fx("position");
  std::array<float, 63> f{};
  for (const char* file : {kKazuhito, kAsl}) {
    auto source = open_import_source(file == kAsl ? ImportFormat::MediaPipeAsl : ImportFormat::MediaPipe2d,
                                     test::shared_path(file), {});
    CaptureRow row;
    std::int64_t frames = 0, ok = 0;
    while (source->next(row)) {
      ++frames;
      ok += fx.extract(row.frame, f.data()) == FeatureStatus::Ok;
    }
    EXPECT_EQ(ok, frames) << file;
  }
}

}  // namespace
}  // namespace handloco
