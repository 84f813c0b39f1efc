# Point-cloud loading benchmark (bench/README.md, "Point-cloud loading"): built with render/,
# on Linux and Windows (the platform's calls: bench_platform.hpp).
add_executable(bench_cloud_load bench_cloud_load.cpp
  $<IF:$<BOOL:${WIN32}>,bench_platform_win32.cpp,bench_platform_posix.cpp>)
target_link_libraries(bench_cloud_load PRIVATE handloco::render)
target_include_directories(bench_cloud_load PRIVATE ${PROJECT_SOURCE_DIR}/bench)
if(WIN32)
  target_link_libraries(bench_cloud_load PRIVATE psapi)  # GetProcessMemoryInfo
endif()
# PCL's reader, the --pcl comparison, where the build has it (render/: not on Windows).
if(TARGET handloco::pcl_reference)
  target_link_libraries(bench_cloud_load PRIVATE handloco::pcl_reference)
  target_compile_definitions(bench_cloud_load PRIVATE HANDLOCO_HAS_PCL)
endif()
handloco_warnings(bench_cloud_load)
