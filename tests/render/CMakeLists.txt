# render/ tests: loaders against crafted and hostile files and against PCL,
# voxel downsampling, the bundled scene, and the `handloco cloud` command.

function(handloco_render_test name)
  handloco_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE handloco::render handloco::pcl_reference)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endfunction()

handloco_render_test(test_lzf test_lzf.cpp)
handloco_render_test(test_ply_loading test_ply_loading.cpp)
handloco_render_test(test_pcd_loading test_pcd_loading.cpp)
handloco_render_test(test_pcl_agreement test_pcl_agreement.cpp)
handloco_render_test(test_voxel_downsample test_voxel_downsample.cpp)
handloco_render_test(test_warehouse_scene test_warehouse_scene.cpp)
handloco_render_test(test_cloud_corruption test_cloud_corruption.cpp)

# `handloco cloud` as a user meets it (ExpectRun.cmake: exit code, output patterns, files).
set(expect ${PROJECT_SOURCE_DIR}/tests/cli/ExpectRun.cmake)
set(out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
set(scene ${PROJECT_SOURCE_DIR}/assets/scenes/warehouse.ply)
function(cloud_cli_case name)
  cmake_parse_arguments(C "" "EXIT;STDOUT;STDERR" "FILES;ARGS" ${ARGN})
  string(REPLACE ";" "|" joined_args "${C_ARGS}")
  string(REPLACE ";" "|" joined_files "${C_FILES}")
  add_test(NAME cli.cloud_${name} COMMAND ${CMAKE_COMMAND}
    -DPROGRAM=$<TARGET_FILE:handloco> "-DARGS=${joined_args}" -DEXPECT_EXIT=${C_EXIT}
    "-DEXPECT_STDOUT=${C_STDOUT}" "-DEXPECT_STDERR=${C_STDERR}" "-DEXPECT_FILES=${joined_files}"
    -P ${expect})
endfunction()
file(MAKE_DIRECTORY ${out})
cloud_cli_case(help EXIT 0 STDOUT "info.*convert.*scene" ARGS cloud --help)
cloud_cli_case(info_help EXIT 0 STDOUT "--voxel.*--reader" ARGS cloud info --help)
cloud_cli_case(scene_help EXIT 0 STDOUT "--out.*--seed.*--spacing" ARGS cloud scene --help)
cloud_cli_case(info_scene EXIT 0 STDOUT "format: ply binary_little_endian \\(fast path\\).*non-finite dropped: 0.*normals: yes"
  ARGS cloud info ${scene})
cloud_cli_case(info_scene_pcl EXIT 0 STDOUT "reader: pcl.*points: [0-9]+" ARGS cloud info ${scene} --reader pcl)
cloud_cli_case(info_voxel EXIT 0 STDOUT "after voxel 0.1 m: [0-9]+" ARGS cloud info ${scene} --voxel 0.1)
cloud_cli_case(info_missing EXIT 1 STDERR "no_such\\.ply: file does not exist" ARGS cloud info ${out}/no_such.ply)
cloud_cli_case(info_not_a_cloud EXIT 1 STDERR "CMakeLists\\.txt: neither PLY" ARGS cloud info ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
cloud_cli_case(info_bad_voxel EXIT 2 STDERR "--voxel" ARGS cloud info ${scene} --voxel -1)
cloud_cli_case(info_bad_reader EXIT 2 STDERR "--reader" ARGS cloud info ${scene} --reader vtk)
cloud_cli_case(no_action EXIT 2 STDERR "subcommand" ARGS cloud)
cloud_cli_case(convert EXIT 0 STDOUT "-> [0-9]+ points in .*small\\.ply" FILES ${out}/small.ply
  ARGS cloud convert ${scene} ${out}/small.ply --voxel 0.05 --encoding ascii)
cloud_cli_case(scene_small EXIT 0 STDOUT "scene: [0-9]+ points \\(seed 3\\)" FILES ${out}/tiny.ply ${out}/tiny.json
  ARGS cloud scene --out ${out}/tiny.ply --seed 3 --bays 2 --spacing 0.05)
cloud_cli_case(scene_bad_spacing EXIT 2 STDERR "--spacing" ARGS cloud scene --out ${out}/x.ply --spacing 1)

# render/'s include rule, and proof that the check can fail (planted bad files).
set(include_check ${CMAKE_CURRENT_SOURCE_DIR}/CheckRenderIncludes.cmake)
add_test(NAME structure.render_has_no_openxr_and_pcl_in_one_file
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/render -P ${include_check})
set(planted ${CMAKE_CURRENT_BINARY_DIR}/planted_bad_render)
file(WRITE ${planted}/openxr/src/a.cpp "#include <openxr/openxr.h>\n")
file(WRITE ${planted}/pcl/src/point_cloud.cpp "  #  include <pcl/io/ply_io.h>\n")
foreach(case IN ITEMS openxr pcl)
  add_test(NAME structure.render_include_check_catches_${case}
    COMMAND ${CMAKE_COMMAND} -DROOT=${planted}/${case} -P ${include_check})
  set_tests_properties(structure.render_include_check_catches_${case} PROPERTIES WILL_FAIL TRUE)
endforeach()
