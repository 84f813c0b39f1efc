#pragma once
// The renderer's SPIR-V, compiled from render/shaders/ by glslc at build time
// (render/vulkan/CMakeLists.txt) and embedded: the library needs no files at run time.

#include <cstdint>
#include <span>

namespace handloco::vulkan::detail::spirv {

// clang-format off
inline constexpr std::uint32_t kRaster[] =
#include "raster.comp.inc"
;
inline constexpr std::uint32_t kPost[] =
#include "post.comp.inc"
;
inline constexpr std::uint32_t kPostWords[] =
#include "post_words.comp.inc"
;
inline constexpr std::uint32_t kPointsVert[] =
#include "points.vert.inc"
;
inline constexpr std::uint32_t kPointsFrag[] =
#include "points.frag.inc"
;
inline constexpr std::uint32_t kHandVert[] =
#include "hand.vert.inc"
;
inline constexpr std::uint32_t kHandFrag[] =
#include "hand.frag.inc"
;
inline constexpr std::uint32_t kVignetteVert[] =
#include "vignette.vert.inc"
;
inline constexpr std::uint32_t kVignetteFrag[] =
#include "vignette.frag.inc"
;
// clang-format on

}  // namespace handloco::vulkan::detail::spirv
