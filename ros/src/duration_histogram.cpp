#include "duration_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace handloco::ros {

void DurationHistogram::add(double us) {
  if (!(us >= 0.0)) us = 0.0;
  const double bin = std::floor(us);
  const std::size_t index = bin >= static_cast<double>(kBins) ? kBins : static_cast<std::size_t>(bin);
  ++bins_[index];
  ++count_;
  worst_us_ = std::max(worst_us_, us);
}

double DurationHistogram::median_us() const {
  if (count_ == 0) return 0.0;
  const std::uint64_t middle = (count_ + 1) / 2;  // the lower median's rank
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += bins_[i];
    if (seen >= middle) return static_cast<double>(i) + 0.5;
  }
  return worst_us_;
}

}  // namespace handloco::ros
