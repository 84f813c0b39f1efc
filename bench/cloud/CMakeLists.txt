# Point-cloud loading benchmark (bench/README.md, "Point-cloud loading"): built with render/.
add_executable(bench_cloud_load bench_cloud_load.cpp)
target_link_libraries(bench_cloud_load PRIVATE handloco::render handloco::pcl_reference)
target_include_directories(bench_cloud_load PRIVATE ${PROJECT_SOURCE_DIR}/bench)
handloco_warnings(bench_cloud_load)
