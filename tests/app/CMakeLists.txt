# app/'s platform seams, tested on their own (the commands themselves are tested as a user meets
# them, in tests/cli): starting another program (run_program.hpp), with a child of its own.
add_executable(echo_arguments echo_arguments.cpp ${PROJECT_SOURCE_DIR}/app/utf8_arguments.cpp)
target_include_directories(echo_arguments PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(echo_arguments PRIVATE handloco::core)
if(WIN32)
  target_link_libraries(echo_arguments PRIVATE shell32)  # CommandLineToArgvW
endif()
handloco_warnings(echo_arguments)

handloco_test(test_run_program test_run_program.cpp
  ${PROJECT_SOURCE_DIR}/app/$<IF:$<BOOL:${WIN32}>,run_program_win32.cpp,run_program_posix.cpp>)
target_include_directories(test_run_program PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_run_program PRIVATE HANDLOCO_ECHO_ARGUMENTS="$<TARGET_FILE:echo_arguments>")
add_dependencies(test_run_program echo_arguments)
