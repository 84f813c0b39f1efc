#pragma once
// The statistic the stand-alone bench programs report: the median of repeated runs
// (robust to the odd run that a busy machine slows down).

#include <algorithm>
#include <cstddef>
#include <vector>

namespace handloco::bench {

// The upper median of a non-empty sample.
inline double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace handloco::bench
