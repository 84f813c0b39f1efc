#pragma once
// The synthesizer's only source of randomness: std::mt19937_64 (whose output
// sequence the C++ standard fixes) with the distributions written here, so a
// seed gives the same hands with any standard library. (std::normal_distribution
// and friends are implementation-defined and differ between libstdc++, libc++
// and MSVC.)

#include <cstddef>
#include <cstdint>
#include <random>

namespace handloco::synth {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // An independent stream derived from this one's seed and `stream`, without
  // drawing from this one: hands, noise and scripts each take their own, so
  // changing how many numbers one consumes does not shift the others.
  static Rng derived(std::uint64_t seed, std::uint64_t stream);

  // A degenerate source that answers every draw with its distribution's
  // centre: uniform 0.5 (the middle of any range), normal the mean, chance(p)
  // p > 0.5, index 0, weighted the heaviest. A sampler run on it returns its
  // canonical, middle-of-the-range result (gestures.hpp canonical_pose).
  static Rng centred() {
    Rng r(0);
    r.centred_ = true;
    return r;
  }
  bool is_centred() const { return centred_; }

  std::uint64_t bits() { return engine_(); }
  // Uniform in [0, 1), 53 random bits.
  double uniform();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  float uniformf(float lo, float hi) { return static_cast<float>(uniform(lo, hi)); }
  // Standard normal (Marsaglia's polar method).
  double normal();
  double normal(double mean, double sd) { return mean + sd * normal(); }
  // Normal, redrawn until inside [lo, hi] (clamped after 32 tries).
  double truncated_normal(double mean, double sd, double lo, double hi);
  float truncated_normalf(float mean, float sd, float lo, float hi) {
    return static_cast<float>(truncated_normal(mean, sd, lo, hi));
  }
  bool chance(double p) { return centred_ ? p > 0.5 : uniform() < p; }
  // Uniform integer in [0, n), unbiased (rejection); n > 0.
  std::size_t index(std::size_t n);
  // An index drawn with probability proportional to weights[i] (>= 0, not all 0).
  template <typename Weights>
  std::size_t weighted(const Weights& weights) {
    if (centred_) {
      std::size_t i = 0, best = 0;
      double heaviest = -1.0;
      for (double w : weights) {
        if (w > heaviest) heaviest = w, best = i;
        ++i;
      }
      return best;
    }
    double total = 0.0;
    for (double w : weights) total += w;
    double x = uniform() * total;
    std::size_t i = 0;
    for (double w : weights) {
      if (x < w) return i;
      x -= w;
      ++i;
    }
    return i - 1;  // rounding at the top end
  }

 private:
  std::mt19937_64 engine_;
  double spare_normal_ = 0.0;
  bool has_spare_normal_ = false;
  bool centred_ = false;
};

}  // namespace handloco::synth
