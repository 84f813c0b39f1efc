# handloco_vulkan: the headless Vulkan point-cloud renderer (docs/rendering.md).
# Vulkan is private: no Vulkan type shows through include/handloco/vulkan/.
# Shaders (render/shaders/*.glsl) are compiled at build time with glslc and embedded
# as SPIR-V word arrays, so the library needs no shader files at run time.

find_package(Vulkan REQUIRED)
find_program(HANDLOCO_GLSLC glslc DOC "GLSL -> SPIR-V compiler (Debian package glslc)")
if(NOT HANDLOCO_GLSLC)
  message(FATAL_ERROR "glslc not found: the Vulkan renderer compiles its shaders with it. "
                      "Install the Debian package glslc (scripts/setup --render), or set HANDLOCO_GLSLC.")
endif()

set(shader_dir ${CMAKE_CURRENT_SOURCE_DIR}/../shaders)
set(shader_out ${CMAKE_CURRENT_BINARY_DIR}/shaders)
file(MAKE_DIRECTORY ${shader_out})
set(shader_incs)
foreach(shader IN ITEMS raster.comp post.comp post_words.comp points.vert points.frag hand.vert hand.frag
                        vignette.vert vignette.frag)
  set(inc ${shader_out}/${shader}.inc)
  # -mfmt=c: a C initializer list of SPIR-V words; -MD: Ninja learns the #includes.
  add_custom_command(OUTPUT ${inc}
    COMMAND ${HANDLOCO_GLSLC} --target-env=vulkan1.2 -O -Werror -I ${shader_dir} -mfmt=c
            -MD -MF ${inc}.d -o ${inc} ${shader_dir}/${shader}
    DEPENDS ${shader_dir}/${shader}
    DEPFILE ${inc}.d
    COMMENT "glslc ${shader}"
    VERBATIM)
  list(APPEND shader_incs ${inc})
endforeach()
add_custom_target(handloco_vulkan_shaders DEPENDS ${shader_incs})

add_library(handloco_vulkan
  src/camera.cpp
  src/batches.cpp
  src/hand_overlay.cpp
  src/target_marker.cpp
  src/landing_marker.cpp
  src/robot_marker.cpp
  src/live_map.cpp
  src/text_dots.cpp
  src/replay_frames.cpp
  src/vk_context.cpp
  src/vk_resources.cpp
  src/vk_pipelines.cpp
  src/renderer.cpp
)
add_library(handloco::vulkan ALIAS handloco_vulkan)
add_dependencies(handloco_vulkan handloco_vulkan_shaders)
set_target_properties(handloco_vulkan PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(handloco_vulkan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${shader_out})
target_link_libraries(handloco_vulkan PUBLIC handloco::render PRIVATE Vulkan::Vulkan)
handloco_warnings(handloco_vulkan)
# Vulkan's C idiom `VkFooCreateInfo info{VK_STRUCTURE_TYPE_FOO_CREATE_INFO};` sets sType and
# value-initialises (zeroes) the rest, which is what is meant; -Wextra calls it a missing initializer.
if(NOT MSVC)
  target_compile_options(handloco_vulkan PRIVATE -Wno-missing-field-initializers)
endif()
