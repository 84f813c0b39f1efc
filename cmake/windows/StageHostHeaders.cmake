# Copies the host's header-only packages (Debian's -dev packages) into the build folder,
# keeping their /usr layout, so the Windows build finds them (and their CMake package
# files, which locate everything relative to themselves) without /usr/include on its
# include path. file(COPY) skips files that are already there, so a reconfigure is quick.
set(handloco_host_header_paths
  include/eigen3 share/eigen3/cmake                         # libeigen3-dev
  include/nlohmann share/cmake/nlohmann_json                # nlohmann-json3-dev
  include/nanoflann.hpp share/nanoflann/cmake               # libnanoflann-dev
  include/CLI share/cmake/CLI11                             # libcli11-dev
  include/stb)                                              # libstb-dev
if(HANDLOCO_WITH_RENDER)
  list(APPEND handloco_host_header_paths include/vulkan include/vk_video)  # libvulkan-dev (headers only)
endif()
if(HANDLOCO_WITH_XR)
  list(APPEND handloco_host_header_paths include/openxr)                   # libopenxr-dev (headers only)
endif()
foreach(relative IN LISTS handloco_host_header_paths)
  if(NOT EXISTS /usr/${relative})
    message(FATAL_ERROR "/usr/${relative} is missing: the Windows build stages it (scripts/setup --windows, and --full for render and xr)")
  endif()
  get_filename_component(parent ${HANDLOCO_WINDOWS_STAGE}/${relative} DIRECTORY)
  file(COPY /usr/${relative} DESTINATION ${parent})
endforeach()
