#pragma once
// The table of optimised kernels behind handloco/pipe/cpu_kernels.hpp (private).
//
// The kernels take raw column-major float arrays, never Eigen types: the AVX2
// copy compiles Eigen for another instruction set, under another namespace
// (cpu_kernels_avx2.cpp says why), so no Eigen object may cross into it.
// A null table means "the generic path": the callers keep their own Eigen code
// for it, unchanged, so that path stays bit-identical to what it always was.

#include <cstddef>

namespace handloco::kernels {

// A column-major float matrix: element (r, c) at data[r + c * stride].
struct MatrixArg {
  const float* data;
  std::ptrdiff_t rows;
  std::ptrdiff_t cols;
  std::ptrdiff_t stride;
};

struct KernelTable {
  // y = W x + b for W out x in (contiguous, column-major); y must not alias x.
  void (*affine)(const float* weights, std::ptrdiff_t out, std::ptrdiff_t in, const float* bias, const float* x,
                 float* y);
  // c = op(a) * op(b), op = transpose where asked; c is rows x cols of the
  // product, contiguous (stride = rows), already sized, not aliasing a or b.
  void (*multiply)(MatrixArg a, bool transpose_a, MatrixArg b, bool transpose_b, float* c);
};

// The AVX2 + FMA copy (cpu_kernels_avx2.cpp), or null where this build has
// none. Data, not a function: reading it runs no AVX2 code on a CPU without it.
extern const KernelTable* const avx2_fma_table;

// The table in use (cpu_kernels.cpp), or null for the generic path.
const KernelTable* active_table();

}  // namespace handloco::kernels
