// Collision with a map (core/include/handloco/pipe/collision.hpp): building the
// point index once per map and the per-frame work, on a synthetic 10 M-point
// warehouse, with brute force on a small map as the baseline of the query.
//
//   handloco_bench_collision [--benchmark_filter=...]
//
// The map: a 40 x 10 x 40 m hall scanned as surfaces (floor, four walls and
// 200 shelf boxes, points uniform on each face), the way a scan's points lie
// on surfaces rather than fill space. Target (issue 14): the per-frame query
// well inside 1 ms.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "handloco/pipe/collision.hpp"
#include "handloco/pipe/floor.hpp"
#include "handloco/pipe/orbit.hpp"
#include "handloco/pipe/point_index.hpp"

namespace {

using handloco::CollisionConstraint;
using handloco::PointIndex;

// `n` points on the faces of a hall with shelves (seeded: the same map every run).
std::vector<Eigen::Vector3f> warehouse(std::size_t n) {
  struct Box {
    Eigen::Vector3f lo, hi;
  };
  std::mt19937 rng(14);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<Box> boxes = {{{-20, 0, -20}, {20, 10, 20}}};  // the hall itself: floor, ceiling, walls
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3f corner(-18.0f + 36.0f * unit(rng), 0.0f, -18.0f + 36.0f * unit(rng));
    boxes.push_back({corner, corner + Eigen::Vector3f(2.0f + 2.0f * unit(rng), 2.0f + 2.0f * unit(rng), 1.0f)});
  }
  std::vector<Eigen::Vector3f> points;
  points.reserve(n);
  std::uniform_int_distribution<std::size_t> pick_box(0, boxes.size() - 1);
  std::uniform_int_distribution<int> pick_face(0, 5);
  while (points.size() < n) {
    const Box& b = boxes[points.size() % 2 == 0 ? 0 : pick_box(rng)];
    const int face = pick_face(rng);
    const int axis = face / 2;
    Eigen::Vector3f p = b.lo + Eigen::Vector3f(unit(rng), unit(rng), unit(rng)).cwiseProduct(b.hi - b.lo);
    p[axis] = face % 2 == 0 ? b.lo[axis] : b.hi[axis];
    points.push_back(p);
  }
  return points;
}

const std::shared_ptr<const PointIndex>& big_map() {
  static const auto map = std::make_shared<const PointIndex>(warehouse(10'000'000));
  return map;
}

// Eyes along a walk at eye height through the shelves, 2 cm a frame (a 1.4 m/s walk at 72 Hz).
std::vector<handloco::Pose> walk(std::size_t frames) {
  std::vector<handloco::Pose> views(frames);
  for (std::size_t i = 0; i < frames; ++i) {
    const double s = 0.02 * static_cast<double>(i);
    views[i].position = Eigen::Vector3d(-15.0 + std::fmod(s, 30.0), 1.6, 3.0 * std::sin(0.2 * s));
  }
  return views;
}

// The walk's heading at frame i, 2 cm long: what locomotion adds to the shown view each frame.
Eigen::Vector3d walk_step(std::size_t i) {
  const double s = 0.02 * static_cast<double>(i);
  return 0.02 * Eigen::Vector3d(1.0, 0.0, 0.6 * std::cos(0.2 * s)).normalized();
}

void BM_PointIndexBuild10M(benchmark::State& state) {
  const std::vector<Eigen::Vector3f> points = warehouse(10'000'000);
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<Eigen::Vector3f> copy = points;  // the index takes its points: copy outside the timing
    state.ResumeTiming();
    const PointIndex index(std::move(copy));
    benchmark::DoNotOptimize(index.size());
  }
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_PointIndexBuild10M)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);

// One frame of the collision stage on the 10 M map (tether, sweep with slides, clearance), as
// the pipe drives it: each frame's target is the shown view moved by the frame's step, so the
// eye runs into shelves and slides along them (limited_fraction: the frames in contact).
void BM_CollisionFrame10M(benchmark::State& state) {
  CollisionConstraint constraint({true, 0.25, 1.0}, big_map());
  handloco::Pose target;
  target.position = Eigen::Vector3d(-15.0, 1.6, 0.0);
  std::size_t i = 0, limited = 0;
  double heading = 1.0;  // along +x, turning back at either end of the hall
  for (auto _ : state) {
    const auto& out = constraint.update(target, nullptr);
    limited += out.limited ? 1 : 0;
    benchmark::DoNotOptimize(out.clearance_m);
    if (out.eye.x() > 15.0) heading = -1.0;
    if (out.eye.x() < -15.0) heading = 1.0;
    target = out.view;
    target.position += heading * walk_step(i++);
  }
  state.counters["limited_fraction"] = static_cast<double>(limited) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CollisionFrame10M)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// The clearance query alone: the exact nearest point to each eye of the walk.
void time_nearest(benchmark::State& state, const PointIndex& index) {
  const auto views = walk(20'000);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(index.nearest(views[i].position));
    i = (i + 1) % views.size();
  }
}

void BM_NearestPoint10M(benchmark::State& state) { time_nearest(state, *big_map()); }
BENCHMARK(BM_NearestPoint10M)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// Baseline on a map small enough for brute force (100 k points): the tree against a scan of every point.
const std::vector<Eigen::Vector3f>& small_points() {
  static const auto points = warehouse(100'000);
  return points;
}

void BM_NearestPoint100kTree(benchmark::State& state) { time_nearest(state, PointIndex(small_points())); }
BENCHMARK(BM_NearestPoint100kTree)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_NearestPoint100kBruteForce(benchmark::State& state) {
  const auto& points = small_points();
  const auto views = walk(20'000);
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector3f q = views[i].position.cast<float>();
    float best = std::numeric_limits<float>::infinity();
    for (const auto& p : points) best = std::min(best, (p - q).squaredNorm());
    benchmark::DoNotOptimize(best);
    i = (i + 1) % views.size();
  }
}
BENCHMARK(BM_NearestPoint100kBruteForce)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// Orbit (orbit.hpp): picking the pointed-at target, once per pointing onset, from eyes along
// the walk aiming level in turning directions, 5 degree cone, 10 m range.
void BM_OrbitPick10M(benchmark::State& state) {
  const PointIndex& map = *big_map();
  const auto views = walk(20'000);
  std::size_t i = 0, hits = 0, picks = 0;
  for (auto _ : state) {
    const double heading = 0.37 * static_cast<double>(i);
    const handloco::Ray ray{views[i].position, Eigen::Vector3d(std::cos(heading), -0.1, std::sin(heading)).normalized()};
    const auto target = handloco::pick_target(map, ray, handloco::OrbitParams{});
    hits += target ? 1 : 0;
    ++picks;
    benchmark::DoNotOptimize(target);
    i = (i + 1) % views.size();
  }
  state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(std::max<std::size_t>(picks, 1));
}
BENCHMARK(BM_OrbitPick10M)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// Teleport (teleport.hpp, floor.hpp): the aim, cast every frame the hand points, from eyes
// along the walk aiming 5-25 degrees below level in turning directions, 20 m range: the
// first hit, the floor's plane there, the ray met with it, the floor and head room checked.
void BM_TeleportAim10M(benchmark::State& state) {
  const PointIndex& map = *big_map();
  const auto views = walk(20'000);
  std::size_t i = 0, landed = 0, aims = 0;
  for (auto _ : state) {
    const double heading = 0.37 * static_cast<double>(i);
    const double down = -std::tan((5.0 + 20.0 * static_cast<double>(i % 11) / 10.0) * 3.14159265358979 / 180.0);
    const handloco::Ray ray{views[i].position, Eigen::Vector3d(std::cos(heading), down, std::sin(heading)).normalized()};
    const auto spot = handloco::landing_spot(map, ray, 20.0, handloco::FloorParams{});
    landed += spot ? 1 : 0;
    ++aims;
    benchmark::DoNotOptimize(spot);
    i = (i + 1) % views.size();
  }
  state.counters["landed_fraction"] = static_cast<double>(landed) / static_cast<double>(std::max<std::size_t>(aims, 1));
}
BENCHMARK(BM_TeleportAim10M)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// Ground following (ground.hpp): the floor under the eye, every frame it is on.
void BM_GroundFloor10M(benchmark::State& state) {
  const PointIndex& map = *big_map();
  const auto views = walk(20'000);
  std::size_t i = 0, floors = 0, steps = 0;
  for (auto _ : state) {
    const Eigen::Vector3d eye = views[i].position;
    const auto floor = handloco::floor_below(map, eye.x(), eye.z(), 0.3, 1.3, handloco::FloorParams{});
    floors += floor.kind == handloco::FloorKind::Floor ? 1 : 0;
    ++steps;
    benchmark::DoNotOptimize(floor);
    i = (i + 1) % views.size();
  }
  state.counters["floor_fraction"] = static_cast<double>(floors) / static_cast<double>(std::max<std::size_t>(steps, 1));
}
BENCHMARK(BM_GroundFloor10M)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
