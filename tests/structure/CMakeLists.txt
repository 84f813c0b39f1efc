# Structure checks: the dependency rule and the installed package.

set(check_script ${PROJECT_SOURCE_DIR}/cmake/CheckCoreIncludes.cmake)
add_test(NAME structure.core_has_no_xr_vulkan_pcl_includes
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/core -P ${check_script})

# The check itself must be able to fail: run it on planted bad files.
set(bad_dir ${HANDLOCO_TEST_INPUT_ROOT}/planted_bad_core)
foreach(header IN ITEMS "openxr/openxr.h" "vulkan/vulkan.h" "pcl/io/pcd_io.h")
  string(MAKE_C_IDENTIFIER "${header}" id)
  file(WRITE ${bad_dir}/${id}/src/bad.cpp "#include <Eigen/Core>\n  #  include <${header}>\n")
  add_test(NAME structure.include_check_catches_${id}
    COMMAND ${CMAKE_COMMAND} -DROOT=${bad_dir}/${id} -P ${check_script})
  set_tests_properties(structure.include_check_catches_${id} PROPERTIES WILL_FAIL TRUE)
endforeach()

# core/'s stage folders use only the stages before them (docs/architecture.md),
# and the check fails on a planted hand/ -> pipe/ include.
# (structure.core_has_no_xr_vulkan_pcl_includes runs both checks on core/.)
set(planted_layers ${HANDLOCO_TEST_INPUT_ROOT}/planted_bad_layers)
file(WRITE ${planted_layers}/include/handloco/hand/joint.hpp "#pragma once\n#include \"handloco/pipe/pipeline.hpp\"\n")
add_test(NAME structure.core_stage_check_catches_a_backward_include
  COMMAND ${CMAKE_COMMAND} -DROOT=${planted_layers} -P ${check_script})
set_tests_properties(structure.core_stage_check_catches_a_backward_include PROPERTIES
  PASS_REGULAR_EXPRESSION "hand/ uses pipe/")

# core's link interface must not name OpenXR, Vulkan or PCL either.
get_target_property(core_links handloco_core LINK_LIBRARIES)
foreach(lib IN LISTS core_links)
  if(lib MATCHES "(openxr|OpenXR|vulkan|Vulkan|pcl|PCL)")
    message(FATAL_ERROR "handloco_core links ${lib}: core/ must stay free of OpenXR, Vulkan and PCL")
  endif()
endforeach()

# Install into a scratch prefix, then build and run a tiny consumer that uses
# find_package(handloco) and handloco::core.
set(consumer_flags "")
if(HANDLOCO_SANITIZE)
  set(consumer_flags "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
handloco_test_output(consumer_dir structure.installed_package_consumer)
add_test(NAME structure.installed_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${consumer_dir}
    -DCONSUMER_SOURCE=${PROJECT_SOURCE_DIR}/tests/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    "-DEXTRA_ARGS=${consumer_flags}"
    -P ${PROJECT_SOURCE_DIR}/tests/consumer/RunConsumer.cmake)
set_tests_properties(structure.installed_package_consumer PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# Tests stay apart under ctest -j (tests/TestCases.cmake): every test writes only
# into its own folder. One check reads every registered test's command line, one
# the test sources; both must be able to fail (planted cases).
add_executable(check_test_outputs check_test_outputs.cpp)
target_link_libraries(check_test_outputs PRIVATE nlohmann_json::nlohmann_json)
handloco_warnings(check_test_outputs)
handloco_test_output(outputs_dir structure.tests_own_their_outputs)
add_test(NAME structure.tests_own_their_outputs
  COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DCHECKER=$<TARGET_FILE:check_test_outputs>
    -DBINARY_DIR=${PROJECT_BINARY_DIR} -DOUT_DIR=${outputs_dir} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckTestOutputs.cmake)
# The checker on planted test lists (tests/structure/planted, build tree /planted/build):
# the two import cases that once shared out/import/bad.capture.csv, a case that names
# another's folder without its fixture, and a fixture reader, which is allowed.
function(handloco_test_case_of_checker name exit stdout)
  handloco_cli_case(structure.test_output_check_on_${name} PROGRAM $<TARGET_FILE:check_test_outputs>
    EXIT ${exit} STDOUT "${stdout}" ARGS ${CMAKE_CURRENT_SOURCE_DIR}/planted/${name}.json /planted/build)
endfunction()
handloco_test_case_of_checker(shared_folder 1
  "cli\\.import_bad_label: names /planted/build/tests/cli/out/import/bad\\.capture\\.csv, outside its own folder.*cli\\.import_short_row: names /planted/build/tests/cli/out/import/bad\\.capture\\.csv.* 2 outside the rule")
handloco_test_case_of_checker(foreign_folder 1
  "cli\\.render_replay_video: names /planted/build/test-output/cli\\.render_replay_frames/replay, the folder of cli\\.render_replay_frames, without requiring a fixture.* 1 outside the rule")
handloco_test_case_of_checker(fixture_reader 0 "2 tests, 7 paths in the build tree, 0 outside the rule")

add_test(NAME structure.test_sources_use_output_dir
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/tests -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckTestSources.cmake)
set(planted_source ${HANDLOCO_TEST_INPUT_ROOT}/planted_bad_test_source)
file(WRITE ${planted_source}/core/test_shared_tmp.cpp
  "const auto dir = std::filesystem::temp_directory_path() / \"handloco_test_out\";\n")
add_test(NAME structure.test_source_check_catches_shared_tmp
  COMMAND ${CMAKE_COMMAND} -DROOT=${planted_source} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckTestSources.cmake)
set_tests_properties(structure.test_source_check_catches_shared_tmp PROPERTIES
  PASS_REGULAR_EXPRESSION "core/test_shared_tmp\\.cpp: const auto dir = std::filesystem::temp_directory_path")
