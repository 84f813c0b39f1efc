#pragma once
// Which CPU kernels run Mlp::forward and the trainer's matrix products.
//
// A release package is built for generic x86-64 (SSE2: 4-wide, no fused
// multiply-add), yet nearly every PC it runs on has AVX2 + FMA, with which the
// same products take about a third less time (bench/README.md). So the library
// carries two copies of the hot kernels: the generic ones (Eigen compiled like
// the rest of the library) and, where the compiler targets x86-64, a copy
// compiled for AVX2 + FMA (src/pipe/cpu_kernels_avx2.cpp). The choice is made
// once, at first use, from the CPU: AVX2 + FMA when it has both.
//
//   HANDLOCO_CPU_KERNELS=generic   in the environment forces the generic kernels
//                                  (to compare, or to rule the fast copy out);
//                                  any other value, or none, picks the best one.
//
// The two agree to rounding, not to the bit: FMA rounds a * b + c once instead
// of twice, and 8-wide blocks sum some products in another order. The generic
// kernels are the code that ran before the choice existed, bit for bit.

#include <string_view>

namespace handloco {

enum class CpuKernels {
  Generic,  // whatever the library was compiled for (SSE2 on plain x86-64)
  Avx2Fma,  // x86-64 with AVX2 and FMA (x86-64-v3's vector units)
};

// "generic", "avx2-fma".
std::string_view cpu_kernels_name(CpuKernels kernels);

// Whether this build carries the kernels and this CPU runs them (Generic: always).
bool cpu_kernels_available(CpuKernels kernels);

// The kernels in use; the first call makes the choice described at the top.
CpuKernels active_cpu_kernels();

// Switches the whole process to `kernels` and returns the previous choice: for
// tests and benchmarks that compare the two. Throws std::invalid_argument unless
// cpu_kernels_available(kernels). Do not call it while another thread runs a
// forward pass or a training step: it would mix kernels within one result.
CpuKernels use_cpu_kernels(CpuKernels kernels);

}  // namespace handloco
