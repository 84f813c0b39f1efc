# Vulkan for the Windows build: the headers are staged from Debian's libvulkan-dev
# (StageHostHeaders.cmake); the library is the GPU driver's vulkan-1.dll at run time, and
# no import library for it exists on Debian. One is made here: a .def listing what the
# Vulkan loader exports, the core API 1.0-1.3 declared in the staged vulkan_core.h (the
# loader exports those and the WSI functions; extensions come through vkGet*ProcAddr, as
# on Linux), turned into libvulkan-1.a by MinGW's dlltool. FindVulkan then finds it.
set(vulkan_core_h ${HANDLOCO_WINDOWS_STAGE}/include/vulkan/vulkan_core.h)
set(vulkan_import_dir ${CMAKE_BINARY_DIR}/vulkan-import)
set(vulkan_def ${vulkan_import_dir}/vulkan-1.def)
set(vulkan_import_lib ${vulkan_import_dir}/libvulkan-1.a)
if(NOT EXISTS ${vulkan_import_lib} OR ${vulkan_core_h} IS_NEWER_THAN ${vulkan_import_lib})
  file(STRINGS ${vulkan_core_h} lines REGEX "^#define VK_[A-Za-z0-9_]+ 1$|^VKAPI_ATTR .* VKAPI_CALL vk[A-Za-z0-9]+\\(")
  set(section "")
  set(exports "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^#define (VK_[A-Za-z0-9_]+) 1$")
      set(section ${CMAKE_MATCH_1})
    elseif(section MATCHES "^VK_VERSION_1_[0-3]$" AND line MATCHES "VKAPI_CALL (vk[A-Za-z0-9]+)\\(")
      string(APPEND exports "    ${CMAKE_MATCH_1}\n")
    endif()
  endforeach()
  if(exports STREQUAL "")
    message(FATAL_ERROR "${vulkan_core_h}: no core Vulkan functions found for the import library")
  endif()
  file(MAKE_DIRECTORY ${vulkan_import_dir})
  file(WRITE ${vulkan_def} "LIBRARY vulkan-1.dll\nEXPORTS\n${exports}")
  execute_process(COMMAND ${CMAKE_DLLTOOL} -d ${vulkan_def} -l ${vulkan_import_lib}.tmp -D vulkan-1.dll
    RESULT_VARIABLE status ERROR_VARIABLE error)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "dlltool could not make ${vulkan_import_lib}: ${error}")
  endif()
  file(RENAME ${vulkan_import_lib}.tmp ${vulkan_import_lib})
endif()
set(Vulkan_INCLUDE_DIR ${HANDLOCO_WINDOWS_STAGE}/include CACHE PATH "Vulkan headers (staged)")
set(Vulkan_LIBRARY ${vulkan_import_lib} CACHE FILEPATH "Import library for vulkan-1.dll (made by dlltool)")
