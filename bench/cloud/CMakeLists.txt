# Point-cloud loading benchmark (bench/README.md, "Point-cloud loading"): built with render/.
add_executable(bench_cloud_load bench_cloud_load.cpp)
target_link_libraries(bench_cloud_load PRIVATE handloco::render handloco::pcl_reference)
handloco_warnings(bench_cloud_load)
