# handloco_replay_runtime: an OpenXR runtime that replays a capture CSV v1
# (docs/xr.md). The loader finds it through the manifest written next to the
# library: XR_RUNTIME_JSON=<build>/xr/replay_runtime/handloco_replay_runtime.json.

# The capture served on a timeline (interpolation): no OpenXR, so its gtest
# needs no loader. PIC: it goes into the shared runtime.
add_library(handloco_replay_timeline STATIC capture_timeline.cpp)
set_target_properties(handloco_replay_timeline PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(handloco_replay_timeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handloco_replay_timeline PUBLIC handloco::core)
handloco_warnings(handloco_replay_timeline)

# XR_KHR_vulkan_enable2: the runtime makes the swapchain images on the app's
# VkDevice and reads frames back from them, through the Vulkan loader.
find_package(Vulkan REQUIRED)
add_library(handloco_replay_runtime MODULE
  negotiate.cpp
  runtime.cpp
  entry_points.cpp
  spaces.cpp
  views.cpp
  actions.cpp
  vulkan_graphics.cpp
  vulkan_context.cpp
  swapchains.cpp
  frame_layers.cpp
  frame_readback.cpp
)
target_link_libraries(handloco_replay_runtime PRIVATE handloco_replay_timeline handloco_openxr_headers Vulkan::Vulkan)
# Only xrNegotiateLoaderRuntimeInterface leaves the library: everything else the
# loader reaches through xrGetInstanceProcAddr. ELF: a version script; Windows: a .def
# (GNU ld exports only what it lists once a .def is given).
set_target_properties(handloco_replay_runtime PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
if(WIN32)
  target_sources(handloco_replay_runtime PRIVATE exports.def)
  set_target_properties(handloco_replay_runtime PROPERTIES PREFIX "")
  if(MINGW)
    target_link_options(handloco_replay_runtime PRIVATE -Wl,--no-undefined)
  endif()
else()
  set_target_properties(handloco_replay_runtime PROPERTIES PREFIX "lib")
  target_link_options(handloco_replay_runtime PRIVATE
    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map -Wl,--no-undefined)
  set_property(TARGET handloco_replay_runtime APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
endif()
handloco_warnings(handloco_replay_runtime)

# The manifest, next to the library. Linux: the library's absolute path (it works from any
# directory). Windows: the file name alone with ".\\", which the loader takes relative
# to the manifest's own folder, so the manifest works wherever the package is unpacked.
if(WIN32)
  set(library_path ".\\\\$<TARGET_FILE_NAME:handloco_replay_runtime>")
else()
  set(library_path "$<TARGET_FILE:handloco_replay_runtime>")
endif()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/handloco_replay_runtime.json CONTENT
"{
    \"file_format_version\": \"1.0.0\",
    \"runtime\": {
        \"name\": \"handloco replay runtime\",
        \"library_path\": \"${library_path}\"
    }
}
")
