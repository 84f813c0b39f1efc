// Face sampling with line-of-sight tests against the scene's solids.

#include "handloco/render/scan_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "handloco/synth/random.hpp"

namespace handloco::render {

namespace {

// Solids bucketed by z (the aisle's direction), so a sight line only meets the
// solids of the slabs it crosses.
class SolidIndex {
 public:
  SolidIndex(std::span<const SceneSolid> solids, float bin) : solids_(solids), bin_(bin), stamp_(solids.size(), 0) {
    z0_ = std::numeric_limits<float>::infinity();
    float z1 = -z0_;
    for (const SceneSolid& s : solids) {
      z0_ = std::min(z0_, s.box.min.z());
      z1 = std::max(z1, s.box.max.z());
    }
    bins_.resize(static_cast<std::size_t>(std::max(1.0f, std::ceil((z1 - z0_) / bin_) + 1)));
    for (std::size_t i = 0; i < solids.size(); ++i) {
      for (std::size_t b = bin_of(solids[i].box.min.z()); b <= bin_of(solids[i].box.max.z()); ++b) bins_[b].push_back(i);
    }
  }

  // True if the segment from `from` to `to` passes through any solid.
  bool blocked(const Eigen::Vector3f& from, const Eigen::Vector3f& to) {
    ++query_;
    const std::size_t b0 = bin_of(std::min(from.z(), to.z()));
    const std::size_t b1 = bin_of(std::max(from.z(), to.z()));
    for (std::size_t b = b0; b <= b1; ++b) {
      for (std::size_t i : bins_[b]) {
        if (stamp_[i] == query_) continue;
        stamp_[i] = query_;
        if (segment_hits(from, to, solids_[i].box)) return true;
      }
    }
    return false;
  }

 private:
  std::size_t bin_of(float z) const {
    const float t = std::floor((z - z0_) / bin_);
    return std::min(bins_.size() - 1, static_cast<std::size_t>(std::max(0.0f, t)));
  }

  static bool segment_hits(const Eigen::Vector3f& from, const Eigen::Vector3f& to, const Aabb& box) {
    float t0 = 0.0f, t1 = 1.0f;
    for (int axis = 0; axis < 3; ++axis) {
      const float d = to[axis] - from[axis];
      if (std::abs(d) < 1e-9f) {
        if (from[axis] < box.min[axis] || from[axis] > box.max[axis]) return false;
        continue;
      }
      float a = (box.min[axis] - from[axis]) / d;
      float b = (box.max[axis] - from[axis]) / d;
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
      if (t0 > t1) return false;
    }
    return true;
  }

  std::span<const SceneSolid> solids_;
  float bin_;
  float z0_ = 0.0f;
  std::vector<std::vector<std::size_t>> bins_;
  std::vector<std::uint64_t> stamp_;
  std::uint64_t query_ = 0;
};

std::uint8_t to_channel(double value) { return static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L)); }

struct Hole {
  float u, v, radius;
};

}  // namespace

PointCloud simulate_scan(std::span<const SceneSolid> solids, const ScanParams& params, std::uint64_t seed) {
  if (!(params.spacing > 0.0f)) throw std::invalid_argument("simulate_scan: spacing must be positive");
  if (params.viewpoints.empty()) throw std::invalid_argument("simulate_scan: no viewpoints");
  std::vector<Eigen::Vector3f> viewpoints = params.viewpoints;
  std::stable_sort(viewpoints.begin(), viewpoints.end(), [](const auto& a, const auto& b) { return a.z() < b.z(); });

  SolidIndex index(solids, 0.25f);
  PointCloud cloud;
  std::uint64_t face_number = 0;
  for (const SceneSolid& solid : solids) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int side = 0; side < 2; ++side, ++face_number) {
        synth::Rng rng = synth::Rng::derived(seed, face_number);
        const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
        Eigen::Vector3f normal = Eigen::Vector3f::Zero();
        normal[axis] = side == 0 ? -1.0f : 1.0f;
        const float plane = side == 0 ? solid.box.min[axis] : solid.box.max[axis];
        const float u0 = solid.box.min[ua], u1 = solid.box.max[ua];
        const float v0 = solid.box.min[va], v1 = solid.box.max[va];
        const float lu = u1 - u0, lv = v1 - v0;
        if (lu <= 0.0f || lv <= 0.0f) continue;

        std::vector<Hole> holes(static_cast<std::size_t>(std::floor(lu * lv * params.holes_per_square_metre + rng.uniform())));
        for (Hole& hole : holes) {
          hole = {rng.uniformf(u0, u1), rng.uniformf(v0, v1), rng.uniformf(params.hole_radius_min, params.hole_radius_max)};
        }
        // A face's own shade: lit from above, slightly different per face.
        const float shade = (0.86f + 0.14f * normal.y()) * rng.uniformf(0.92f, 1.04f);

        const auto nu = static_cast<std::size_t>(std::ceil(lu / params.spacing));
        const auto nv = static_cast<std::size_t>(std::ceil(lv / params.spacing));
        const float du = lu / static_cast<float>(nu), dv = lv / static_cast<float>(nv);
        for (std::size_t iu = 0; iu < nu; ++iu) {
          for (std::size_t iv = 0; iv < nv; ++iv) {
            const float u = u0 + (static_cast<float>(iu) + rng.uniformf(0.15f, 0.85f)) * du;
            const float v = v0 + (static_cast<float>(iv) + rng.uniformf(0.15f, 0.85f)) * dv;
            if (rng.chance(params.dropout)) continue;
            bool in_hole = false;
            for (const Hole& hole : holes) {
              in_hole = in_hole || (u - hole.u) * (u - hole.u) + (v - hole.v) * (v - hole.v) < hole.radius * hole.radius;
            }
            if (in_hole) continue;
            Eigen::Vector3f p;
            p[axis] = plane;
            p[ua] = u;
            p[va] = v;
            const Eigen::Vector3f lifted = p + normal * 0.004f;  // off the surface, so its own solid does not block

            // Nearest viewpoints along the path first: most samples are seen by the first.
            const auto nearest = std::lower_bound(viewpoints.begin(), viewpoints.end(), p.z(),
                                                  [](const Eigen::Vector3f& a, float z) { return a.z() < z; });
            std::ptrdiff_t lo = nearest - viewpoints.begin() - 1, hi = nearest - viewpoints.begin();
            const Eigen::Vector3f* seen_from = nullptr;
            while (seen_from == nullptr && (lo >= 0 || hi < static_cast<std::ptrdiff_t>(viewpoints.size()))) {
              std::ptrdiff_t pick;
              if (lo < 0) {
                pick = hi++;
              } else if (hi >= static_cast<std::ptrdiff_t>(viewpoints.size())) {
                pick = lo--;
              } else {
                pick = (p.z() - viewpoints[lo].z() <= viewpoints[hi].z() - p.z()) ? lo-- : hi++;
              }
              const Eigen::Vector3f& eye = viewpoints[static_cast<std::size_t>(pick)];
              if (std::abs(eye.z() - p.z()) > params.max_range) break;
              const Eigen::Vector3f to_eye = eye - p;
              if (normal.dot(to_eye) <= 0.1f * to_eye.norm()) continue;  // grazing or behind: not sensed
              if (!index.blocked(lifted, eye)) seen_from = &eye;
            }
            if (seen_from == nullptr) continue;

            const float range = (*seen_from - p).norm();
            const float sigma = 0.001f + params.noise_at_1m * range * range;
            // Depth noise along the line of sight, as an RGB-D sensor makes it.
            const Eigen::Vector3f ray = (p - *seen_from) / range;
            const Eigen::Vector3f noisy = p + ray * static_cast<float>(rng.normal(0.0, sigma));
            Eigen::Vector3f n = normal;
            for (int k = 0; k < 3; ++k) n[k] += static_cast<float>(rng.normal(0.0, params.normal_noise));
            n.normalize();
            const double r = solid.colour.x() * shade + rng.normal(0.0, solid.colour_noise);
            const double g = solid.colour.y() * shade + rng.normal(0.0, solid.colour_noise);
            const double b = solid.colour.z() * shade + rng.normal(0.0, solid.colour_noise);
            cloud.vertices.emplace_back(noisy.x(), noisy.y(), noisy.z(), to_channel(r), to_channel(g), to_channel(b));
            cloud.normals.push_back(n);
            cloud.curvature.push_back(static_cast<float>(std::abs(rng.normal(0.0, 0.004))));
          }
        }
      }
    }
  }
  return cloud;
}

}  // namespace handloco::render
