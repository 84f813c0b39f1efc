#!/bin/sh
# Real-GPU check of the Vulkan renderer (bench/README.md, "Vulkan point rendering"):
# stereo at 2 x 1832 x 1920 (Quest 2 per-eye size) with 100 M points, ms per stereo frame
# for both raster paths. Needs a Vulkan GPU driver, glslc, libvulkan-dev, PCL (render/),
# about 1.6 GiB of GPU memory for the cloud and ~4 GiB of host memory.
# Usage: bench/render/gpu-check.sh [BUILD_DIR]   (default build/gpu-check; run from the repo root)
set -eu
build=${1:-build/gpu-check}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHANDLOCO_WITH_RENDER=ON \
  -DHANDLOCO_BUILD_BENCH=ON -DHANDLOCO_BUILD_TESTS=OFF
cmake --build "$build" --target bench_render
vulkaninfo --summary 2>/dev/null | grep -E 'deviceName|driverName' || true
# The renderer prefers a discrete GPU; do not pin lavapipe here.
unset VK_ICD_FILENAMES
"$build/bench/render/bench_render" --points 100000000 --size 1832x1920 --stereo --frames 10 --radius 0.005
