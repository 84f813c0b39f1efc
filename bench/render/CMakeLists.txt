# Point rasterization benchmark (bench/README.md, "Vulkan point rendering"): both raster
# paths on the device Vulkan picks; gpu-check.sh runs it on a real GPU.
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE handloco::vulkan)
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR}/bench)
handloco_warnings(bench_render)
