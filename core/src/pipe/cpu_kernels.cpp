#include "handloco/pipe/cpu_kernels.hpp"

#include <atomic>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "cpu_kernel_table.hpp"

#if defined(_MSC_VER) && !defined(__clang__)
#include <intrin.h>
#endif

namespace handloco {

namespace {

bool cpu_runs_avx2_fma() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  // libgcc's answer includes the OS's part (XGETBV: the OS saves the ymm
  // registers), not only CPUID's bits. It works on MinGW too (no ifunc needed).
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#elif defined(_MSC_VER) && defined(_M_X64)
  // MSVC (the vcpkg route, not built here): CPUID for FMA, OSXSAVE, AVX and AVX2, and XGETBV
  // for the OS saving the ymm registers, which is what libgcc checks above.
  int info[4];
  __cpuid(info, 0);
  if (info[0] < 7) return false;
  __cpuid(info, 1);
  const bool fma = (info[2] & (1 << 12)) != 0, osxsave = (info[2] & (1 << 27)) != 0, avx = (info[2] & (1 << 28)) != 0;
  if (!fma || !osxsave || !avx || (_xgetbv(0) & 0x6) != 0x6) return false;
  __cpuidex(info, 7, 0);
  return (info[1] & (1 << 5)) != 0;
#else
  return false;
#endif
}

const kernels::KernelTable* table_of(CpuKernels kernels) {
  return kernels == CpuKernels::Avx2Fma ? kernels::avx2_fma_table : nullptr;
}

// Chosen once, at first use (thread-safe: a function-local static); an atomic
// only so that use_cpu_kernels() may switch it later.
std::atomic<const kernels::KernelTable*>& active() {
  static std::atomic<const kernels::KernelTable*> table{[] {
    const char* forced = std::getenv("HANDLOCO_CPU_KERNELS");
    if (forced != nullptr && std::string_view(forced) == cpu_kernels_name(CpuKernels::Generic)) {
      return table_of(CpuKernels::Generic);
    }
    return table_of(cpu_kernels_available(CpuKernels::Avx2Fma) ? CpuKernels::Avx2Fma : CpuKernels::Generic);
  }()};
  return table;
}

}  // namespace

std::string_view cpu_kernels_name(CpuKernels kernels) {
  switch (kernels) {
    case CpuKernels::Generic:
      return "generic";
    case CpuKernels::Avx2Fma:
      return "avx2-fma";
  }
  return "?";
}

bool cpu_kernels_available(CpuKernels kernels) {
  switch (kernels) {
    case CpuKernels::Generic:
      return true;
    case CpuKernels::Avx2Fma:
      // The table first: where this build has none, the CPU is not asked.
      return kernels::avx2_fma_table != nullptr && cpu_runs_avx2_fma();
  }
  return false;
}

CpuKernels active_cpu_kernels() {
  return active().load(std::memory_order_relaxed) == nullptr ? CpuKernels::Generic : CpuKernels::Avx2Fma;
}

CpuKernels use_cpu_kernels(CpuKernels kernels) {
  if (!cpu_kernels_available(kernels)) {
    throw std::invalid_argument("use_cpu_kernels: the " + std::string(cpu_kernels_name(kernels)) +
                                " kernels are not available in this build on this CPU");
  }
  const CpuKernels previous = active_cpu_kernels();
  active().store(table_of(kernels), std::memory_order_relaxed);
  return previous;
}

namespace kernels {

// Relaxed is enough: the tables are constants, initialised before main().
const KernelTable* active_table() { return active().load(std::memory_order_relaxed); }

}  // namespace kernels

}  // namespace handloco
