# handloco_warnings(target): the project's warning level on one of its own targets.
# GCC and Clang (every tested build, MinGW included); MSVC (the vcpkg route in
# docs/quest-link.md, not built here) gets its nearest equivalents: /W4 with standard
# conformance, sources read as UTF-8, __cplusplus telling the truth.
function(handloco_warnings target)
  if(MSVC)
    target_compile_options(${target} PRIVATE /W4 /permissive- /utf-8 /Zc:__cplusplus)
    if(HANDLOCO_WERROR)
      target_compile_options(${target} PRIVATE /WX)
    endif()
    return()
  endif()
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
  if(HANDLOCO_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # GCC 12 at -O3 (Release: the bench presets) reports -Wrestrict inside libstdc++'s own string
  # concatenation (GCC bugs 105329, 105651: false positives), which -Werror makes fatal.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-Wno-restrict>)
  endif()
  # GCC 12 with -fsanitize and -O1 reports -Wmaybe-uninitialized inside
  # libstdc++'s own <regex> and <functional> (GCC's manual warns that sanitizers
  # cause false positives in flow-based warnings); the RelWithDebInfo builds keep it.
  if(HANDLOCO_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()
