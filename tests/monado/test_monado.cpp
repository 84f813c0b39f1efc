// `handloco xr` on Monado 25.0.0 (service, null compositor, remote driver), graphics and
// headless, each in a service of its own, with a scripted session of Monado's own hand
// model (driven by finger curls; a hand no one here wrote):
//   still:     the right hand open, relaxed and in a V, moving about: not a millimetre;
//   fist:      a right fist moves along d: the view translates along d;
//   pointing:  a right point turns the wrist 45 degrees about up: the view turns so;
//   left fist: the hand that does not steer (config: right) moves nothing.
// The session ends by Ctrl-C, which must commit the outputs; no XR_ERROR in either log.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "handloco/io/capture_reader.hpp"
#include "monado_run.hpp"
#include "xr_app_support.hpp"

namespace handloco::monado_test {
namespace {

using xr_test::read_csv;
using xr_test::read_json;
using xr_test::work_dir;

// Curls in Monado's order: little, ring, middle, index, thumb (0 open .. 1 curled).
constexpr const char* kOpen = "0,0,0,0,0";
constexpr const char* kRelaxed = "0.3,0.3,0.3,0.2,0.2";
constexpr const char* kVee = "1,1,0,0,1";
constexpr const char* kFist = "1,1,1,1,1";
constexpr const char* kPoint = "1,1,1,0,1";

const Eigen::Vector3d kRight0(0.2, 1.3, -0.5);  // Monado's resting controllers
const Eigen::Vector3d kLeft0(-0.2, 1.3, -0.5);
const Eigen::Vector3d kFistPath(0.15, 0.1, -0.2);  // the fist's displacement (0.269 m)
constexpr double kTurnDeg = 45.0;                   // the point's wrist turn about +Y (up)

struct Key {
  double t;
  const char* hand;
  Eigen::Vector3d p;
  double yaw_deg;
  const char* curls;
  double pitch_deg = 0.0;  // about +X after the yaw: negative tips the fingers down
};

// The session's keyframes (the hands hold between keys of equal pose; curls change over 0.3 s).
std::vector<Key> session_keys() {
  const Eigen::Vector3d r1 = kRight0 + kFistPath;
  return {
      // still: open, relaxed and V hands moving about
      {0.0, "right", kRight0, 0, kOpen},
      {1.0, "right", kRight0 + Eigen::Vector3d(0.1, 0.05, -0.1), 0, kOpen},
      {1.3, "right", kRight0, 0, kRelaxed},
      {2.3, "right", kRight0 + Eigen::Vector3d(-0.1, 0.0, 0.05), 0, kRelaxed},
      {2.6, "right", kRight0, 0, kVee},
      {3.4, "right", kRight0 + Eigen::Vector3d(0.0, 0.1, 0.0), 0, kVee},
      {3.7, "right", kRight0, 0, kOpen},
      // fist: made at rest, moved along the path, held, released at rest
      {4.0, "right", kRight0, 0, kOpen},
      {4.3, "right", kRight0, 0, kFist},
      {5.0, "right", kRight0, 0, kFist},
      {7.0, "right", r1, 0, kFist},
      {7.6, "right", r1, 0, kFist},
      {7.9, "right", r1, 0, kOpen},
      // pointing: made at rest, the wrist turned about up, released
      {8.5, "right", r1, 0, kOpen},
      {8.8, "right", r1, 0, kPoint},
      {9.5, "right", r1, 0, kPoint},
      {11.5, "right", r1, kTurnDeg, kPoint},
      {12.1, "right", r1, kTurnDeg, kPoint},
      {12.4, "right", r1, kTurnDeg, kOpen},
      // the left hand (which does not steer) makes a fist and moves
      {0.0, "left", kLeft0, 0, kOpen},
      {13.0, "left", kLeft0, 0, kOpen},
      {13.3, "left", kLeft0, 0, kFist},
      {15.0, "left", kLeft0 + Eigen::Vector3d(0.2, 0.0, -0.2), 0, kFist},
      {15.5, "left", kLeft0 + Eigen::Vector3d(0.2, 0.0, -0.2), 0, kOpen},
      {16.0, "left", kLeft0, 0, kOpen},
  };
}

fs::path write_timeline(const fs::path& path, std::vector<Key> keys = session_keys()) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path);
  out << "t,hand,px,py,pz,qx,qy,qz,qw,little,ring,middle,index,thumb\n";
  std::stable_sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.t < b.t; });
  for (const Key& k : keys) {
    const Eigen::Quaterniond q = Eigen::AngleAxisd(k.yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(k.pitch_deg * M_PI / 180.0, Eigen::Vector3d::UnitX());
    out << k.t << ',' << k.hand << ',' << k.p.x() << ',' << k.p.y() << ',' << k.p.z() << ',' << q.x() << ',' << q.y()
        << ',' << q.z() << ',' << q.w() << ',' << k.curls << '\n';
  }
  return path;
}

// The config: the right hand steers (as the session's script says).
fs::path write_config(const fs::path& path) {
  std::ofstream(path) << "{\"format\": \"handloco-config/1\", \"hand\": \"right\"}\n";
  return path;
}

struct Row {
  std::string mode;
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
};

std::vector<Row> read_trajectory(const fs::path& path) {
  std::vector<Row> rows;
  for (const auto& c : read_csv(path)) {
    rows.push_back({c.at(6), Eigen::Vector3d(std::stod(c.at(7)), std::stod(c.at(8)), std::stod(c.at(9))),
                    Eigen::Quaterniond(std::stod(c.at(13)), std::stod(c.at(10)), std::stod(c.at(11)), std::stod(c.at(12)))});
  }
  return rows;
}

// [begin, end) of each run of `mode`.
std::vector<std::pair<std::size_t, std::size_t>> runs_of(const std::vector<Row>& rows, const std::string& mode) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].mode != mode) continue;
    if (runs.empty() || runs.back().second != i) runs.emplace_back(i, i + 1);
    else runs.back().second = i + 1;
  }
  return runs;
}

bool same_pose(const Row& a, const Row& b) { return a.p == b.p && a.q.coeffs() == b.q.coeffs(); }

// The first row in [begin, end) whose view is not bit for bit `still`'s (end: none).
std::size_t first_moved(const std::vector<Row>& rows, std::size_t begin, std::size_t end, const Row& still) {
  for (std::size_t i = begin; i < end; ++i) {
    if (!same_pose(rows[i], still)) return i;
  }
  return end;
}

void expect_no_xr_error(const SessionRun& run) {
  EXPECT_EQ(run.handloco_err.find("XR_ERROR"), std::string::npos) << run.handloco_err;
  EXPECT_EQ(run.service_log.find("XR_ERROR"), std::string::npos) << run.service_log;
}

// The steering (right) hand's wrist on each frame, from the session's recording: its rows are
// the trajectory's frames, in order.
struct Wrist {
  std::int64_t t_ns;
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
};

std::vector<Wrist> read_right_wrist(const fs::path& recording) {
  std::vector<Wrist> wrist;
  for (const CaptureRow& row : read_capture(recording)) {
    if (row.frame.hand != Hand::Right) continue;
    const JointPose& w = row.frame[Joint::Wrist];
    wrist.push_back({row.frame.t_ns, w.position.cast<double>(), w.orientation.cast<double>()});
  }
  return wrist;
}

// What the view must follow over the rows [first, end) of a mode: the wrist's motion from the
// onset, except across a frame gap over the pipe's max_frame_gap_ms (100 ms by default: a
// tracking loss to it, after which locomotion re-anchors; an app stalled on a loaded machine
// makes one). Translation: the sum of the wrist's steps; rotation: the view is right-multiplied
// by each segment's turn D = q_wt q_w0^-1 (docs/locomotion.md), so the segments compose in order.
struct Followed {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond turn = Eigen::Quaterniond::Identity();
  double dropped_m = 0.0;  // the wrist's motion across the gaps, which the view does not follow
  int gaps = 0;
};

Followed followed(const std::vector<Wrist>& wrist, std::size_t first, std::size_t end) {
  constexpr std::int64_t kMaxGapNs = 100'000'000;
  Followed f;
  Eigen::Quaterniond segment = Eigen::Quaterniond::Identity();
  for (std::size_t i = first + 1; i < end; ++i) {
    const Eigen::Vector3d step = wrist[i].p - wrist[i - 1].p;
    if (wrist[i].t_ns - wrist[i - 1].t_ns > kMaxGapNs) {
      f.dropped_m += step.norm();
      ++f.gaps;
      f.turn = f.turn * segment;
      segment = Eigen::Quaterniond::Identity();
      continue;
    }
    f.translation += step;
    segment = wrist[i].q * wrist[i - 1].q.conjugate() * segment;
  }
  f.turn = (f.turn * segment).normalized();
  return f;
}

// The four parts of the session, checked on its trajectory against its recording.
void check_session(const fs::path& trajectory, const fs::path& recording) {
  const std::vector<Row> rows = read_trajectory(trajectory);
  const std::vector<Wrist> wrist = read_right_wrist(recording);
  ASSERT_EQ(wrist.size(), rows.size()) << "a recording row of the right hand for every frame";
  EXPECT_GT(rows.size(), 100u);
  const auto fists = runs_of(rows, "translation");
  const auto points = runs_of(rows, "rotation");
  EXPECT_EQ(fists.size(), 1u) << "one translation, not split or repeated";
  EXPECT_EQ(points.size(), 1u) << "one rotation";
  if (fists.size() != 1 || points.size() != 1 || fists[0].first == 0) return;
  EXPECT_LT(fists[0].second, points[0].first);

  // still: the open, relaxed and V hands moved nothing, bit for bit
  const std::size_t moved_early = first_moved(rows, 1, fists[0].first, rows[0]);
  EXPECT_EQ(moved_early, fists[0].first) << "row " << moved_early << " moved before the fist";
  // fist: the view moved as the wrist did (the viewpoint follows the hand), along the script's path
  const Row& before_fist = rows[fists[0].first - 1];
  const Row& after_fist = rows[fists[0].second - 1];
  const Eigen::Vector3d moved = after_fist.p - before_fist.p;
  const Followed hand = followed(wrist, fists[0].first, fists[0].second);
  const double error_m = (moved - hand.translation).norm();
  const double off_path_deg =
      std::acos(std::clamp(moved.normalized().dot(kFistPath.normalized()), -1.0, 1.0)) * 180 / M_PI;
  // Each gap also drops what the smoothing lagged behind the wrist at that moment (it restarts
  // there): 2.8 mm at this speed in the one clean-clone run that had a 161 ms stall.
  EXPECT_LT(error_m, 0.002 + 0.005 * hand.gaps) << "moved " << moved.transpose() << ", the wrist "
                                                << hand.translation.transpose();
  EXPECT_LT(off_path_deg, 2.0);
  EXPECT_NEAR(hand.translation.norm() + hand.dropped_m, kFistPath.norm(), 0.01) << "the script's path, all told";
  EXPECT_LT(before_fist.q.angularDistance(after_fist.q), 1e-9) << "a translation does not turn";
  const std::size_t moved_between = first_moved(rows, fists[0].second, points[0].first, after_fist);
  EXPECT_EQ(moved_between, points[0].first) << "row " << moved_between << " moved between the fist and the point";
  // pointing: the view turned as the wrist did, about up, the same way (q_v = q_v0 · D)
  const Row& before_point = rows[points[0].first - 1];
  const Row& after_point = rows[points[0].second - 1];
  const Eigen::Quaterniond turn = before_point.q.conjugate() * after_point.q;
  const Followed point_hand = followed(wrist, points[0].first, points[0].second);
  const Eigen::AngleAxisd turned(turn);
  const Eigen::Vector3d axis = turned.angle() < 0 ? -turned.axis() : turned.axis();
  const double turn_error_deg = turn.angularDistance(point_hand.turn) * 180 / M_PI;
  const double axis_deg = std::acos(std::clamp(axis.dot(Eigen::Vector3d::UnitY()), -1.0, 1.0)) * 180 / M_PI;
  EXPECT_LT(turn_error_deg, 0.5 + 1.0 * point_hand.gaps) << "turned " << turned.angle() * 180 / M_PI << " deg, the wrist "
                                 << Eigen::AngleAxisd(point_hand.turn).angle() * 180 / M_PI;
  EXPECT_LT(axis_deg, 2.0) << "axis " << axis.transpose();
  EXPECT_GT(turned.angle() * 180 / M_PI, point_hand.gaps == 0 ? kTurnDeg - 3.0 : kTurnDeg / 2) << "most of the turn";
  // the left fist (not the steering hand) moved nothing to the end
  const std::size_t moved_late = first_moved(rows, points[0].second, rows.size(), after_point);
  EXPECT_EQ(moved_late, rows.size()) << "row " << moved_late << " moved after the point (the left fist)";
  std::cout << "measured: translation " << moved.norm() << " m, the script's path " << kFistPath.norm()
            << " m, error against the wrist " << error_m << " m (" << hand.gaps << " frame gaps over 100 ms dropped "
            << hand.dropped_m << " m), " << off_path_deg << " deg off the path; rotation " << turned.angle() * 180 / M_PI
            << " deg of " << kTurnDeg << ", error against the wrist " << turn_error_deg << " deg (" << point_hand.gaps
            << " gaps), axis " << axis_deg << " deg off up\n";
}

std::optional<MonadoBuild> monado_or_skip() {
  std::string why;
  std::optional<MonadoBuild> build = find_monado(why);
  if (!build) std::cout << "skipped: " << why << '\n';
  return build;
}

TEST(Monado, HeadlessSessionSteersAndItsRecordingReplaysTheSame) {
  const auto build = monado_or_skip();
  if (!build) GTEST_SKIP() << "Monado is not built (scripts/build-monado)";
  const fs::path dir = work_dir();
  SessionSpec spec;
  spec.dir = dir / "session";
  spec.timeline = write_timeline(dir / "hands.csv");
  spec.xr_args = {"--headless", "--config", write_config(dir / "config.json").string(), "--record",
                  (dir / "recorded.capture.csv").string()};
  const SessionRun run = run_session(*build, spec);
  ASSERT_EQ(run.exit_code, 0) << run.handloco_err;
  expect_no_xr_error(run);
  const nlohmann::json summary = read_json(run.out / "summary.json");
  EXPECT_EQ(summary["frame_source"], "clock") << "Monado gives a headless session no frame loop";
  EXPECT_TRUE(summary["interrupted"].get<bool>()) << "Ctrl-C ended it";
  check_session(run.out / "trajectory.csv", dir / "recorded.capture.csv");

  // The recording, replayed: the same modes frame by frame and the same views.
  const fs::path replayed = xr_test::replay("replayed", (dir / "recorded.capture.csv").string(),
                                            {"--config", (dir / "config.json").string()});
  const auto live = read_trajectory(run.out / "trajectory.csv");
  const auto again = read_trajectory(replayed);
  ASSERT_EQ(live.size(), again.size());
  double worst_m = 0, worst_deg = 0;
  for (std::size_t i = 0; i < live.size(); ++i) {
    ASSERT_EQ(live[i].mode, again[i].mode) << "row " << i;
    worst_m = std::max(worst_m, (live[i].p - again[i].p).norm());
    worst_deg = std::max(worst_deg, live[i].q.angularDistance(again[i].q) * 180 / M_PI);
  }
  std::cout << "measured: live vs replay of its recording over " << live.size() << " frames: " << worst_m
            << " m, " << worst_deg << " deg at worst\n";
  EXPECT_LT(worst_m, 1e-4);
  EXPECT_LT(worst_deg, 1e-3);
}

// Teleport (docs/locomotion.md) on Monado, headless: Monado's right hand points at a floor
// 4 m ahead (the wrist tipped 20 degrees down: its pointing index runs level and a little to
// the left with the wrist level), holds still, squeezes a short fist and opens. Monado's own
// hand, a model no one here wrote, through the shipped model: one jump, along where the
// index aimed, facing as before, the eye's height kept; the recording replays to the same.
constexpr double kAimPitchDeg = -20.0;

std::vector<Key> teleport_keys() {
  return {
      {0.0, "right", kRight0, 0, kOpen},
      {1.0, "right", kRight0, 0, kOpen},
      {1.3, "right", kRight0, 0, kPoint, kAimPitchDeg},
      {3.0, "right", kRight0, 0, kPoint, kAimPitchDeg},
      {3.3, "right", kRight0, 0, kFist, kAimPitchDeg},
      {3.6, "right", kRight0, 0, kOpen, kAimPitchDeg},
      {5.0, "right", kRight0, 0, kOpen, kAimPitchDeg},
      {0.0, "left", kLeft0, 0, kOpen},
      {5.0, "left", kLeft0, 0, kOpen},
  };
}

TEST(Monado, HeadlessTeleportLandsWhereMonadosHandPointsAndReplaysTheSame) {
  const auto build = monado_or_skip();
  if (!build) GTEST_SKIP() << "Monado is not built (scripts/build-monado)";
  const fs::path dir = work_dir();
  const fs::path floor = xr_test::write_floor(dir / "floor.ply");
  SessionSpec spec;
  spec.dir = dir / "session";
  spec.timeline = write_timeline(dir / "hands.csv", teleport_keys());
  spec.timeline_s = 5.0;
  const std::vector<std::string> args = {"--config", write_config(dir / "config.json").string(), "--cloud",
                                         floor.string(), "--teleport"};
  spec.xr_args = args;
  spec.xr_args.insert(spec.xr_args.begin(), "--headless");
  spec.xr_args.insert(spec.xr_args.end(), {"--record", (dir / "recorded.capture.csv").string()});
  const SessionRun run = run_session(*build, spec);
  ASSERT_EQ(run.exit_code, 0) << run.handloco_err;
  expect_no_xr_error(run);
  EXPECT_EQ(read_json(run.out / "summary.json")["teleports"], 1);
  // The jump: the one row whose view moved by more than a hand can in a frame.
  const std::vector<Row> rows = read_trajectory(run.out / "trajectory.csv");
  std::size_t jumps = 0, at = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if ((rows[i].p - rows[i - 1].p).norm() > 0.5) {
      ++jumps;
      at = i;
    }
  }
  ASSERT_EQ(jumps, 1u);
  const Eigen::Vector3d moved = rows[at].p - rows[at - 1].p;
  const Eigen::Vector2d ahead(-0.20, -0.98);  // Monado's pointing index, level, from the recording
  const double off_deg = std::acos(std::clamp(Eigen::Vector2d(moved.x(), moved.z()).normalized().dot(ahead.normalized()),
                                              -1.0, 1.0)) * 180 / M_PI;
  EXPECT_GT(moved.norm(), 2.5);
  EXPECT_LT(moved.norm(), 5.0);
  EXPECT_LT(off_deg, 10.0) << moved.transpose();
  EXPECT_LT(std::abs(moved.y()), 0.02) << "the eye's height over the level floor kept";
  EXPECT_LT(rows[at].q.angularDistance(rows[at - 1].q), 1e-9) << "facing as before";
  std::cout << "measured: Monado teleport " << moved.norm() << " m, " << off_deg << " deg off the index's heading, "
            << moved.y() << " m of height\n";
  // The recording, replayed: the same jump on the same frame.
  const fs::path replayed = xr_test::replay("replayed", (dir / "recorded.capture.csv").string(), args);
  const std::vector<Row> again = read_trajectory(replayed);
  ASSERT_EQ(again.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(again[i].mode, rows[i].mode) << "row " << i;
    EXPECT_LT((again[i].p - rows[i].p).norm(), 1e-4) << "row " << i;
  }
}

// A small map (1,000 points on a 10 m sphere about the operator: far from every wall, so
// the collision map it becomes changes no view) written into the watched folder mid-session.
void write_map(const fs::path& dir) {
  const fs::path partial = dir / "map.ply.partial";
  {
    std::ofstream out(partial);
    out << "ply\nformat ascii 1.0\nelement vertex 1000\nproperty float x\nproperty float y\nproperty float z\n"
           "end_header\n";
    for (int i = 0; i < 1000; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / 1000.0, r = std::sqrt(1 - z * z), a = i * 2.399963;
      out << 10 * r * std::cos(a) << ' ' << 10 * z + 1.5 << ' ' << 10 * r * std::sin(a) << '\n';
    }
  }
  fs::rename(partial, dir / "map.ply");
}

TEST(Monado, GraphicsSessionSteersSwapsAWatchedMapAndIsValidationClean) {
  const auto build = monado_or_skip();
  if (!build) GTEST_SKIP() << "Monado is not built (scripts/build-monado)";
  const fs::path dir = work_dir();
  const fs::path maps = dir / "maps";
  fs::create_directories(maps);
  SessionSpec spec;
  spec.dir = dir / "session";
  spec.timeline = write_timeline(dir / "hands.csv");
  spec.xr_args = {"--config", write_config(dir / "config.json").string(), "--cloud", maps.string(), "--watch",
                  "--vk-validation", "--record", (dir / "recorded.capture.csv").string()};
  spec.during = [&] { write_map(maps); };
  spec.during_s = 1.0;  // while the hands are still (the map is far from every wall anyway)
  const SessionRun run = run_session(*build, spec);
  ASSERT_EQ(run.exit_code, 0) << "exit 1 with --vk-validation: a validation message\n" << run.handloco_err;
  expect_no_xr_error(run);
  EXPECT_NE(run.handloco_err.find("cloud: 1000 points from"), std::string::npos) << run.handloco_err;
  const nlohmann::json summary = read_json(run.out / "summary.json");
  EXPECT_EQ(summary["frame_source"], "runtime");
  EXPECT_TRUE(summary["interrupted"].get<bool>());
  check_session(run.out / "trajectory.csv", dir / "recorded.capture.csv");
}

}  // namespace
}  // namespace handloco::monado_test
