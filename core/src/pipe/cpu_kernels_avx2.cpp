// The AVX2 + FMA copy of the hot kernels (cpu_kernel_table.hpp): this file alone
// is compiled with -mavx2 -mfma (core/CMakeLists.txt), and cpu_kernels.cpp calls
// it only on a CPU that has both.
//
// Why a translation unit of its own, not __attribute__((target)) or target_clones
// on the callers: Eigen picks its packet type from the preprocessor (__AVX__,
// __FMA__), once per translation unit, and its product kernels are noinline
// functions, so a function-level target leaves Eigen's products at SSE2 (checked:
// a target_clones("arch=x86-64-v3") clone of y = W * x has no ymm instruction).
//
// Why Eigen is renamed here: the templates this file instantiates (the matrix-
// vector product's run(), GEMM's packing and micro-kernel, ...) would have the
// same names as those mlp.cpp and backprop.cpp instantiate, with other code
// inside, and the linker keeps one copy of each for the whole program: the
// generic path could then run AVX2 code (a crash on an older CPU), or this one
// SSE2 code. Under its own namespace nothing compiled here is shared with them.
// So: Eigen first, renamed; no header that includes Eigen itself (mlp.hpp
// does); and no Eigen type in or out, only raw arrays.

#include "cpu_kernel_table.hpp"

// Only where the file really is compiled for AVX2 + FMA, and optimised: at -O0
// even the standard library's inline helpers are emitted out of line here, with
// AVX2 code, and would be shared with the rest of the library (a debug build
// gets the generic path).
#if defined(__AVX2__) && defined(__FMA__) && defined(__OPTIMIZE__)

#define Eigen handloco_eigen_avx2
#include <Eigen/Core>
#undef Eigen

namespace handloco::kernels {
namespace {

namespace E = handloco_eigen_avx2;
using ConstMap = E::Map<const E::MatrixXf, 0, E::OuterStride<>>;

// The same expression as Mlp::forward's generic path, so the two differ only
// by what the instruction set changes (vector width, fused multiply-add).
void affine(const float* weights, std::ptrdiff_t out, std::ptrdiff_t in, const float* bias, const float* x,
            float* y) {
  E::Map<E::VectorXf> result(y, out);
  result.noalias() = E::Map<const E::MatrixXf>(weights, out, in) * E::Map<const E::VectorXf>(x, in);
  result += E::Map<const E::VectorXf>(bias, out);
}

ConstMap map(MatrixArg m) { return ConstMap(m.data, m.rows, m.cols, E::OuterStride<>(m.stride)); }

void multiply(MatrixArg a, bool transpose_a, MatrixArg b, bool transpose_b, float* c) {
  const ConstMap lhs = map(a);
  const ConstMap rhs = map(b);
  E::Map<E::MatrixXf> product(c, transpose_a ? a.cols : a.rows, transpose_b ? b.rows : b.cols);
  if (transpose_a && transpose_b) {
    product.noalias() = lhs.transpose() * rhs.transpose();
  } else if (transpose_a) {
    product.noalias() = lhs.transpose() * rhs;
  } else if (transpose_b) {
    product.noalias() = lhs * rhs.transpose();
  } else {
    product.noalias() = lhs * rhs;
  }
}

constexpr KernelTable table{&affine, &multiply};

}  // namespace

constinit const KernelTable* const avx2_fma_table = &table;

}  // namespace handloco::kernels

#else

namespace handloco::kernels {
constinit const KernelTable* const avx2_fma_table = nullptr;
}  // namespace handloco::kernels

#endif
