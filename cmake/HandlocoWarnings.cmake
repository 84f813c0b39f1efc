# handloco_warnings(target): the project's warning level on one of its own targets.
function(handloco_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
  if(HANDLOCO_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # GCC 12 with -fsanitize and -O1 reports -Wmaybe-uninitialized inside
  # libstdc++'s own <regex> and <functional> (GCC's manual warns that sanitizers
  # cause false positives in flow-based warnings); the RelWithDebInfo builds keep it.
  if(HANDLOCO_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()
