#pragma once
// Durations in 1 µs bins up to 65.536 ms (one bin above for the rest), with the
// worst kept exactly: a median over a session of any length in fixed memory.

#include <array>
#include <cstdint>

namespace handloco::ros {

class DurationHistogram {
 public:
  void add(double us);
  std::uint64_t count() const { return count_; }
  double worst_us() const { return worst_us_; }
  // The median's bin (its lower edge + 0.5 µs); 0 when empty; the worst when it lies above the bins.
  double median_us() const;

 private:
  static constexpr std::size_t kBins = 65536;
  std::array<std::uint32_t, kBins + 1> bins_{};
  std::uint64_t count_ = 0;
  double worst_us_ = 0.0;
};

}  // namespace handloco::ros
