cmake_minimum_required(VERSION 3.25)
project(handloco VERSION 0.1.0 DESCRIPTION "Gesture-driven viewpoint control for VR telemanipulation" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HANDLOCO_WITH_RENDER "Build render/ (Vulkan, PCL point-cloud loading)" OFF)
option(HANDLOCO_WITH_XR "Build xr/ (OpenXR session, replay runtime); needs HANDLOCO_WITH_RENDER" OFF)
option(HANDLOCO_BUILD_TESTS "Build the test suite" ON)
option(HANDLOCO_BUILD_BENCH "Build bench/ (Google Benchmark)" OFF)
option(HANDLOCO_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(HANDLOCO_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(HANDLOCO_WITH_ROS "Add the ROS 1 live-map test (tests/ros; Debian's ROS: scripts/setup --ros); needs HANDLOCO_WITH_RENDER" OFF)
option(HANDLOCO_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; needs HANDLOCO_WITH_RENDER for the cloud loaders)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(HandlocoWarnings)
include(GNUInstallDirs)

if(HANDLOCO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HANDLOCO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HANDLOCO_FUZZ needs clang (libFuzzer): configure with the `fuzz` preset")
  endif()
  if(NOT HANDLOCO_WITH_RENDER)
    message(FATAL_ERROR "HANDLOCO_FUZZ needs HANDLOCO_WITH_RENDER=ON (the PLY and PCD loaders are fuzzed too)")
  endif()
  # Everything the fuzzers reach is instrumented for coverage and checked by ASan + UBSan.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency comes from Debian bookworm packages; nothing is vendored or downloaded.
# The Windows cross build finds the header-only ones in a staged copy (cmake/windows).
if(WIN32 AND CMAKE_CROSSCOMPILING)
  include(windows/StageHostHeaders)
  if(HANDLOCO_WITH_RENDER)
    include(windows/VulkanImportLibrary)  # libvulkan-1.a for the driver's vulkan-1.dll
  endif()
  if(HANDLOCO_WITH_XR)
    include(windows/OpenXRLoader)  # openxr_loader.dll + core validation layer, built from Debian's sources
  endif()
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(nanoflann 1.4 REQUIRED)  # core/pipe/point_index.cpp: the map's k-d tree (header only)
find_package(CLI11 2.0 REQUIRED)

add_subdirectory(core)

if(HANDLOCO_WITH_XR AND NOT HANDLOCO_WITH_RENDER)
  message(FATAL_ERROR "HANDLOCO_WITH_XR needs HANDLOCO_WITH_RENDER=ON (the XR app renders through render/)")
endif()
if(HANDLOCO_WITH_ROS AND NOT HANDLOCO_WITH_RENDER)
  message(FATAL_ERROR "HANDLOCO_WITH_ROS needs HANDLOCO_WITH_RENDER=ON (its test reads the PCDs with `handloco cloud info`)")
endif()
foreach(module IN ITEMS render xr ros)  # ros: handloco_ros, `--robot ros` (ros/CMakeLists.txt)
  string(TOUPPER ${module} upper)
  if(HANDLOCO_WITH_${upper})
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
      message(FATAL_ERROR "HANDLOCO_WITH_${upper}=ON but ${module}/ is not implemented in this revision")
    endif()
    add_subdirectory(${module})
  endif()
endforeach()

add_subdirectory(app)

if(HANDLOCO_BUILD_TESTS)
  enable_testing()
  if(WIN32 AND CMAKE_CROSSCOMPILING)
    # No Windows GoogleTest package exists on Debian: build Debian's sources (googletest) for it.
    set(HANDLOCO_GOOGLETEST_SOURCE /usr/src/googletest CACHE PATH "GoogleTest sources for the cross build")
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    add_subdirectory(${HANDLOCO_GOOGLETEST_SOURCE} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL SYSTEM)
  else()
    find_package(GTest REQUIRED)
  endif()
  add_subdirectory(tests)
endif()

if(HANDLOCO_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(HANDLOCO_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

# --- install: the handloco command, handloco::core and its CMake package ---
include(CMakePackageConfigHelpers)
set(HANDLOCO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/handloco)
install(EXPORT handlocoTargets NAMESPACE handloco:: DESTINATION ${HANDLOCO_CMAKE_DIR})
configure_package_config_file(cmake/handlocoConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/handlocoConfig.cmake INSTALL_DESTINATION ${HANDLOCO_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/handlocoConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/handlocoConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/handlocoConfigVersion.cmake DESTINATION ${HANDLOCO_CMAKE_DIR})

# --- the Windows package: scripts/package-windows (CPack ZIP of the `package` component) ---
if(WIN32)
  include(windows/Package)
endif()
