# The OpenXR loader 1.0.20 and the core validation API layer for the Windows build
# (`handloco.exe xr`): Debian ships them for Linux only, so they are built here from
# Debian's source packages (scripts/fetch-windows-sources, run by scripts/setup --windows)
# with the same MinGW toolchain. Included when WIN32 AND CMAKE_CROSSCOMPILING AND HANDLOCO_WITH_XR.
#
# Provides:
#   handloco::openxr_loader               IMPORTED SHARED: openxr_loader.dll + its import library
#   HANDLOCO_WINDOWS_OPENXR_LOADER_DLL    the loader DLL (copy it beside handloco.exe)
#   HANDLOCO_WINDOWS_XR_LAYER_DIR         folder with XrApiLayer_core_validation.{json,dll} (and api_dump's);
#                                         the manifests' library_path is "./<name>.dll", relative to themselves
#   HANDLOCO_WINDOWS_OPENXR_INCLUDE_DIR   the OpenXR headers (Debian's, staged by StageHostHeaders)
# The built files land in ${CMAKE_BINARY_DIR}/openxr-windows/{bin,lib} (bin/api_layers for the layers).
#
# Under Wine (8.0) every process is high-integrity, even with __COMPAT_LAYER=RunAsInvoker or a
# limited token, so this loader ignores XR_RUNTIME_JSON, XR_API_LAYER_PATH and HKCU, as Windows'
# loader does for elevated programs. It reads HKLM, as for a Windows user's installed runtime:
#   wine64 reg add 'HKLM\Software\Khronos\OpenXR\1' /v ActiveRuntime /d 'Z:\...\runtime.json' /f
#   wine64 reg add 'HKLM\Software\Khronos\OpenXR\1\ApiLayers\Explicit' /v 'Z:\...\XrApiLayer_core_validation.json' /t REG_DWORD /d 0 /f
# XR_ENABLE_API_LAYERS (and XR_LOADER_DEBUG) it does read: a registered layer is enabled by it
# or by name in xrCreateInstance. A library_path with a slash ("./x.dll", ".\\x.dll") is relative
# to the manifest's folder; a bare name ("x.dll") goes to LoadLibrary's search (exe folder, cwd, PATH).
include(ExternalProject)

set(HANDLOCO_WINDOWS_SOURCES /usr/local/src/handloco-windows CACHE PATH
  "Debian source packages for the Windows build (scripts/fetch-windows-sources)")
set(handloco_openxr_sdk ${HANDLOCO_WINDOWS_SOURCES}/openxr-sdk-source)
set(handloco_openxr_jsoncpp ${HANDLOCO_WINDOWS_SOURCES}/jsoncpp)
foreach(dir IN ITEMS ${handloco_openxr_sdk} ${handloco_openxr_jsoncpp})
  if(NOT EXISTS ${dir}/CMakeLists.txt)
    message(FATAL_ERROR "${dir} is missing: the Windows OpenXR loader is built from Debian's sources "
      "(scripts/setup --windows fetches them; HANDLOCO_WINDOWS_SOURCES names another folder)")
  endif()
endforeach()
find_program(HANDLOCO_PATCH_EXECUTABLE patch REQUIRED)
# The SDK enables its Vulkan parts only if it finds Vulkan: without them the core validation
# layer rejects XrGraphicsBindingVulkanKHR in xrCreateSession's next chain (an unknown
# struct: XR_ERROR_VALIDATION_FAILURE). Nothing there links Vulkan; the headers suffice.
if(NOT Vulkan_LIBRARY OR NOT Vulkan_INCLUDE_DIR)
  message(FATAL_ERROR "OpenXRLoader.cmake needs Vulkan_INCLUDE_DIR and Vulkan_LIBRARY (windows/VulkanImportLibrary, HANDLOCO_WITH_RENDER)")
endif()

# The fixes MinGW needs (the sources are made for MSVC on Windows); applied to a copy.
# (No -lstdc++fs is needed: with GCC 12 the SDK's own check builds filesystem_utils.cpp as
# C++17 <filesystem>, in libstdc++ itself.)
set(handloco_openxr_patches
  ${CMAKE_CURRENT_LIST_DIR}/openxr-patches/0001-loader-install-the-PDB-only-for-MSVC.patch
  ${CMAKE_CURRENT_LIST_DIR}/openxr-patches/0002-loader-export-through-the-.def-file-with-GNU-ld-too.patch
  ${CMAKE_CURRENT_LIST_DIR}/openxr-patches/0003-MinGW-name-the-loader-and-the-layers-as-the-MSVC-bui.patch)
set(handloco_openxr_patch_command)
foreach(patch IN LISTS handloco_openxr_patches)
  list(APPEND handloco_openxr_patch_command
    COMMAND ${HANDLOCO_PATCH_EXECUTABLE} -p1 --batch --forward --no-backup-if-mismatch --quiet -i ${patch})
endforeach()

# Same compiler cache as the rest of the build (the C launcher falls back to the C++ one:
# this project enables no C, the loader has a C file).
set(handloco_openxr_launchers)
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(JOIN CMAKE_CXX_COMPILER_LAUNCHER "|" launcher)  # "|": LIST_SEPARATOR below
  list(APPEND handloco_openxr_launchers -DCMAKE_CXX_COMPILER_LAUNCHER=${launcher})
  if(CMAKE_C_COMPILER_LAUNCHER)
    list(JOIN CMAKE_C_COMPILER_LAUNCHER "|" launcher)
  endif()
  list(APPEND handloco_openxr_launchers -DCMAKE_C_COMPILER_LAUNCHER=${launcher})
endif()

set(handloco_openxr_dir ${CMAKE_BINARY_DIR}/openxr-windows)
set(handloco_openxr_dll ${handloco_openxr_dir}/bin/openxr_loader.dll)
set(handloco_openxr_implib ${handloco_openxr_dir}/lib/libopenxr_loader.dll.a)
set(handloco_openxr_layer_dir ${handloco_openxr_dir}/bin/api_layers)
ExternalProject_Add(handloco_openxr_windows
  PREFIX ${handloco_openxr_dir}/ep
  INSTALL_DIR ${handloco_openxr_dir}
  # "Download" = a fresh copy of Debian's tree (never patched in place) with jsoncpp where
  # the SDK expects its bundled copy (Debian's tarball strips it); the patches then apply.
  DOWNLOAD_COMMAND ${CMAKE_COMMAND} -E rm -rf <SOURCE_DIR>
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${handloco_openxr_sdk}/ <SOURCE_DIR>
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${handloco_openxr_jsoncpp}/ <SOURCE_DIR>/src/external/jsoncpp
  UPDATE_COMMAND ""
  LIST_SEPARATOR |
  PATCH_COMMAND ${handloco_openxr_patch_command}
  CMAKE_ARGS
    -DCMAKE_TOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}
    -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_INSTALL_PREFIX=<INSTALL_DIR>
    ${handloco_openxr_launchers}
    -DDYNAMIC_LOADER=ON
    -DBUILD_TESTS=OFF
    -DBUILD_CONFORMANCE_TESTS=OFF
    -DBUILD_WITH_SYSTEM_JSONCPP=OFF
    -DVulkan_INCLUDE_DIR=${Vulkan_INCLUDE_DIR}
    -DVulkan_LIBRARY=${Vulkan_LIBRARY}
    # Header generation needs jinja2, which Debian's python3 has (python3-jinja2), not
    # necessarily the python3 first on PATH.
    -DPYTHON_EXECUTABLE=/usr/bin/python3
  # The install step writes these; Ninja must know a rule makes them (3.25 has no INSTALL_BYPRODUCTS).
  BUILD_BYPRODUCTS ${handloco_openxr_dll} ${handloco_openxr_implib}
  # The inner build runs at cmake --build's default parallelism: set CMAKE_BUILD_PARALLEL_LEVEL
  # in the environment to limit it (an outer -j does not reach it).
  USES_TERMINAL_BUILD ON)
# A re-fetched source tree (scripts/fetch-windows-sources' stamp) or a changed patch starts
# over from a fresh copy.
set(handloco_openxr_inputs ${handloco_openxr_patches})
if(EXISTS ${HANDLOCO_WINDOWS_SOURCES}/.fetched)
  list(APPEND handloco_openxr_inputs ${HANDLOCO_WINDOWS_SOURCES}/.fetched)
endif()
ExternalProject_Add_StepDependencies(handloco_openxr_windows download ${handloco_openxr_inputs})

# Debian's headers (libopenxr-dev, 1.0.20 like the loader; staged by StageHostHeaders):
# they exist at configure time, which an imported target's include directory must.
set(handloco_openxr_include ${HANDLOCO_WINDOWS_STAGE}/include)
if(NOT EXISTS ${handloco_openxr_include}/openxr/openxr.h)
  message(FATAL_ERROR "${handloco_openxr_include}/openxr/openxr.h is missing: include OpenXRLoader after StageHostHeaders, with HANDLOCO_WITH_XR")
endif()

add_library(handloco::openxr_loader SHARED IMPORTED GLOBAL)
set_target_properties(handloco::openxr_loader PROPERTIES
  IMPORTED_LOCATION ${handloco_openxr_dll}
  IMPORTED_IMPLIB ${handloco_openxr_implib}
  INTERFACE_INCLUDE_DIRECTORIES ${handloco_openxr_include})
add_dependencies(handloco::openxr_loader handloco_openxr_windows)

set(HANDLOCO_WINDOWS_OPENXR_LOADER_DLL ${handloco_openxr_dll} CACHE INTERNAL "openxr_loader.dll built for Windows")
set(HANDLOCO_WINDOWS_XR_LAYER_DIR ${handloco_openxr_layer_dir} CACHE INTERNAL
  "Windows API layers: XrApiLayer_core_validation.json + .dll")
set(HANDLOCO_WINDOWS_OPENXR_INCLUDE_DIR ${handloco_openxr_include} CACHE INTERNAL "OpenXR headers for the Windows build")
