#pragma once
// Feature vectors in tests: one fixed-size array per feature set, compared by
// their largest element-wise difference.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace handloco::test {

template <std::size_t N>
float max_abs_diff(const std::array<float, N>& a, const std::array<float, N>& b) {
  float m = 0.0f;
  for (std::size_t i = 0; i < N; ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace handloco::test
