# render/: point clouds for the renderer (loading PLY/PCD, voxel downsampling,
# the bundled warehouse scene) and, in a later step, the Vulkan renderer.
# Depends on core, never on OpenXR. PCL stays behind one .cpp in its own
# library, handloco_pcl_reference: the loaders themselves do not use it.

add_library(handloco_render
  src/point_cloud.cpp
  # loading: headers, the shared decoder, formats
  src/binary_file.cpp
  $<IF:$<BOOL:${WIN32}>,src/binary_file_win32.cpp,src/binary_file_posix.cpp>  # the platform's positioned reads
  src/header_text.cpp
  src/cloud_fields.cpp
  src/point_decoder.cpp
  src/ascii_records.cpp
  src/lzf.cpp
  src/ply_header.cpp
  src/ply_loader.cpp
  src/pcd_header.cpp
  src/pcd_loader.cpp
  src/cloud_loader.cpp
  src/voxel_downsample.cpp
  src/ply_writer.cpp
  # following a map as it grows (--watch)
  src/cloud_watch.cpp
  # the bundled scene
  src/scan_simulator.cpp
  src/warehouse_scene.cpp
  src/terrain_scene.cpp
)
add_library(handloco::render ALIAS handloco_render)
set_target_properties(handloco_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(handloco_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)  # cloud_watch.cpp's watch thread
target_link_libraries(handloco_render PUBLIC handloco::core Threads::Threads)
handloco_warnings(handloco_render)

# PCL 1.13, the reference reader: its imported targets make its headers SYSTEM
# (they do not pass -Wpedantic). One translation unit; ~10 s to compile.
# PCL's io pulls in VTK, whose MPI target needs the C language enabled.
# The Windows build has no PCL (Debian has none for MinGW): the reader is only a
# test and benchmark reference, and those comparisons run in the Linux builds.
if(NOT WIN32)
  enable_language(C)
  find_package(PCL 1.13 REQUIRED COMPONENTS common io)
  add_library(handloco_pcl_reference src/pcl_reference.cpp)
  add_library(handloco::pcl_reference ALIAS handloco_pcl_reference)
  target_link_libraries(handloco_pcl_reference PUBLIC handloco::render PRIVATE pcl_common pcl_io)
  handloco_warnings(handloco_pcl_reference)
endif()

# The Vulkan renderer: its own library, handloco_vulkan (render/vulkan/CMakeLists.txt).
add_subdirectory(vulkan)

# The loading benchmark lives in bench/cloud but needs these targets (PCL's only where it exists).
add_subdirectory(${PROJECT_SOURCE_DIR}/bench/cloud ${PROJECT_BINARY_DIR}/bench/cloud)
# The Vulkan rendering benchmark (bench/render), with the other benchmarks only.
if(HANDLOCO_BUILD_BENCH)
  add_subdirectory(${PROJECT_SOURCE_DIR}/bench/render ${PROJECT_BINARY_DIR}/bench/render)
endif()
