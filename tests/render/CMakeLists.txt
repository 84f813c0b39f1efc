# render/ tests: loaders against crafted and hostile files and against PCL,
# voxel downsampling, the bundled scene, and the `handloco cloud` command.

# The Windows build has no PCL: there the comparisons with it are left out (HANDLOCO_HAS_PCL),
# and the Linux builds keep them.
function(handloco_render_test name)
  handloco_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE handloco::render)
  if(TARGET handloco::pcl_reference)
    target_link_libraries(${name} PRIVATE handloco::pcl_reference)
    target_compile_definitions(${name} PRIVATE HANDLOCO_HAS_PCL=1)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endfunction()

handloco_render_test(test_lzf test_lzf.cpp)
handloco_render_test(test_ply_loading test_ply_loading.cpp)
handloco_render_test(test_pcd_loading test_pcd_loading.cpp)
if(TARGET handloco::pcl_reference)
  handloco_render_test(test_pcl_agreement test_pcl_agreement.cpp)
endif()
handloco_render_test(test_voxel_downsample test_voxel_downsample.cpp)
handloco_render_test(test_warehouse_scene test_warehouse_scene.cpp)
handloco_render_test(test_terrain_scene test_terrain_scene.cpp)
handloco_render_test(test_cloud_corruption test_cloud_corruption.cpp)
handloco_render_test(test_cloud_watch test_cloud_watch.cpp)
# The PLY/PCD fuzz seeds and saved crashes (tests/fuzz), replayed without libFuzzer.
handloco_render_test(test_fuzz_regressions_cloud ../fuzz/test_fuzz_regressions.cpp ../fuzz/fuzz_cloud_entries.cpp ../fuzz/fuzz_scratch_file.cpp)
target_include_directories(test_fuzz_regressions_cloud PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
target_compile_definitions(test_fuzz_regressions_cloud PRIVATE HANDLOCO_FUZZ_CLOUD=1)

# `handloco cloud` as a user meets it (tests/TestCases.cmake: exit code, output patterns,
# files; `<out>` is the case's own output folder).
set(scene ${PROJECT_SOURCE_DIR}/assets/scenes/warehouse.ply)
function(cloud_cli_case name)
  handloco_cli_case(cli.cloud_${name} ${ARGN})
endfunction()
cloud_cli_case(help EXIT 0 STDOUT "info.*convert.*scene" ARGS cloud --help)
cloud_cli_case(info_help EXIT 0 STDOUT "--voxel.*--reader" ARGS cloud info --help)
cloud_cli_case(scene_help EXIT 0 STDOUT "--out.*--seed.*--spacing" ARGS cloud scene --help)
cloud_cli_case(info_scene EXIT 0 STDOUT "format: ply binary_little_endian \\(fast path\\).*non-finite dropped: 0.*normals: yes"
  ARGS cloud info ${scene})
if(TARGET handloco::pcl_reference)
  cloud_cli_case(info_scene_pcl EXIT 0 STDOUT "reader: pcl.*points: [0-9]+" ARGS cloud info ${scene} --reader pcl)
else()
  cloud_cli_case(info_scene_pcl_not_in_build EXIT 2 STDERR "--reader.*pcl not in \\{fast\\}" ARGS cloud info ${scene} --reader pcl)
endif()
cloud_cli_case(info_voxel EXIT 0 STDOUT "after voxel 0.1 m: [0-9]+" ARGS cloud info ${scene} --voxel 0.1)
cloud_cli_case(info_missing EXIT 1 STDERR "no_such\\.ply: file does not exist" ARGS cloud info <out>/no_such.ply)
cloud_cli_case(info_not_a_cloud EXIT 1 STDERR "CMakeLists\\.txt: neither PLY" ARGS cloud info ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
cloud_cli_case(info_bad_voxel EXIT 2 STDERR "--voxel" ARGS cloud info ${scene} --voxel -1)
cloud_cli_case(info_bad_reader EXIT 2 STDERR "--reader" ARGS cloud info ${scene} --reader vtk)
cloud_cli_case(no_action EXIT 2 STDERR "subcommand" ARGS cloud)
cloud_cli_case(convert EXIT 0 STDOUT "-> [0-9]+ points in .*small\\.ply" FILES <out>/small.ply
  ARGS cloud convert ${scene} <out>/small.ply --voxel 0.05 --encoding ascii)
cloud_cli_case(scene_small EXIT 0 STDOUT "scene: [0-9]+ points \\(seed 3\\)" FILES <out>/tiny.ply <out>/tiny.json
  ARGS cloud scene --out <out>/tiny.ply --seed 3 --bays 2 --spacing 0.05)
cloud_cli_case(scene_bad_spacing EXIT 2 STDERR "--spacing" ARGS cloud scene --out <out>/x.ply --spacing 1)

# render/'s include rule, and proof that the check can fail (planted bad files).
set(include_check ${CMAKE_CURRENT_SOURCE_DIR}/CheckRenderIncludes.cmake)
add_test(NAME structure.render_has_no_openxr_and_pcl_in_one_file
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/render -P ${include_check})
set(planted ${HANDLOCO_TEST_INPUT_ROOT}/planted_bad_render)
file(WRITE ${planted}/openxr/src/a.cpp "#include <openxr/openxr.h>\n")
file(WRITE ${planted}/pcl/src/point_cloud.cpp "  #  include <pcl/io/ply_io.h>\n")
foreach(case IN ITEMS openxr pcl)
  add_test(NAME structure.render_include_check_catches_${case}
    COMMAND ${CMAKE_COMMAND} -DROOT=${planted}/${case} -P ${include_check})
  set_tests_properties(structure.render_include_check_catches_${case} PROPERTIES WILL_FAIL TRUE)
endforeach()

# The Vulkan renderer (render/vulkan): CPU-side math without a GPU, then lavapipe with the
# validation layer on (any message fails; no lavapipe or layer: the tests skip).
function(handloco_vk_test name)
  handloco_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE handloco::vulkan handloco_test_support)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endfunction()
handloco_vk_test(test_vk_camera test_vk_camera.cpp)
handloco_vk_test(test_vk_geometry test_vk_geometry.cpp vk_test_support.cpp)
handloco_vk_test(test_vk_swap test_vk_swap.cpp vk_test_support.cpp)
handloco_vk_test(test_vk_golden test_vk_golden.cpp vk_test_support.cpp)
handloco_vk_test(test_vk_replay_frames test_vk_replay_frames.cpp vk_test_support.cpp)
handloco_vk_test(test_vk_eyes test_vk_eyes.cpp vk_test_support.cpp)
find_package(Vulkan REQUIRED)  # external_device.hpp shows Vulkan types
target_link_libraries(test_vk_eyes PRIVATE Vulkan::Vulkan)

# `handloco render` as a user meets it, on lavapipe when it is installed.
set(lavapipe /usr/share/vulkan/icd.d/lvp_icd.x86_64.json)
set(render_env "")
if(EXISTS ${lavapipe})
  set(render_env VK_ICD_FILENAMES=${lavapipe})
endif()
function(render_cli_case name)
  handloco_cli_case(cli.render_${name} ${ARGN} ENVIRONMENT ${render_env})
endfunction()
set(view 0,1.6,-3,0,0,0,1)
render_cli_case(help EXIT 0 STDOUT "--cloud.*--view.*--out.*--size.*--path.*--edl.*--stereo" ARGS render --help)
render_cli_case(compute EXIT 0 STDOUT "render: [0-9]+ points on .*path compute, 64x48, batches drawn [0-9]+/[0-9]+" FILES <out>/render.png
  ARGS render --cloud ${scene} --voxel 0.1 --view ${view} --size 64x48 --out <out>/render.png)
render_cli_case(points_stereo_edl EXIT 0 STDOUT "path points, 64x48 x2 \\(stereo" FILES <out>/render_stereo.png
  ARGS render --cloud ${scene} --voxel 0.1 --view ${view} --size 64x48 --path points --stereo --edl --vignette 0.5
  --out <out>/render_stereo.png)
render_cli_case(view_six_numbers EXIT 2 STDERR "--view.*7 comma-separated numbers" ARGS render --cloud ${scene} --view 0,1,2,0,0,0 --out <out>/x.png)
render_cli_case(view_not_a_number EXIT 2 STDERR "--view.*'abc' is not a finite number"
  ARGS render --cloud ${scene} --view 0,1,abc,0,0,0,1 --out <out>/x.png)
render_cli_case(view_zero_quaternion EXIT 2 STDERR "--view.*quaternion.*is zero" ARGS render --cloud ${scene} --view 0,1,2,0,0,0,0 --out <out>/x.png)
render_cli_case(missing_cloud EXIT 1 STDERR "no_such\\.ply: file does not exist" ARGS render --cloud <out>/no_such.ply --view ${view} --out <out>/x.png)
render_cli_case(bad_size EXIT 2 STDERR "--size.*WxH" ARGS render --cloud ${scene} --view ${view} --size 64by48 --out <out>/x.png)
render_cli_case(tiny_size EXIT 2 STDERR "--size.*16\\.\\.8192" ARGS render --cloud ${scene} --view ${view} --size 8x8 --out <out>/x.png)
render_cli_case(bad_path EXIT 2 STDERR "--path" ARGS render --cloud ${scene} --view ${view} --path raytrace --out <out>/x.png)
render_cli_case(no_view EXIT 2 STDERR "--view is required" ARGS render --cloud ${scene} --out <out>/x.png)

# `handloco replay --render`: frames along a synthesized 3 s session (270 steps of the right
# hand) on a coarse warehouse, and the flags' error cases.
handloco_test_output(replay_capture_dir cli.render_replay_capture)
set(replay_capture ${replay_capture_dir}/replay_render.capture.csv)
set(replay_model ${PROJECT_SOURCE_DIR}/assets/models/gesture-pose.json)
handloco_cli_case(cli.render_replay_capture EXIT 0 FILES ${replay_capture}
  ARGS synth --sequence 3 --seed 5 --out ${replay_capture})
set_tests_properties(cli.render_replay_capture PROPERTIES FIXTURES_SETUP render_replay)
# Each case replays into its own folder (`<out>`, tests/TestCases.cmake).
set(replay_args replay --capture ${replay_capture} --model ${replay_model} --out <out>/replay)
function(replay_render_case name)
  render_cli_case(${name} ${ARGN} FIXTURES render_replay)
endfunction()
replay_render_case(replay_frames EXIT 0
  STDOUT "270 frames of the right hand.*rendered 14 frames \\(every 20, 96x64, [0-9]+ points.*frames"
  FILES <out>/frames/frame_000000.png <out>/frames/frame_000260.png <out>/replay/trajectory.csv
  ARGS ${replay_args} --render <out>/frames --every 20 --size 96x64 --cloud ${scene} --voxel 0.1)
set_tests_properties(cli.render_replay_frames PROPERTIES FIXTURES_SETUP render_replay_frames)
handloco_test_output(replay_frames cli.render_replay_frames)
# Steps 0, 20, ..., 260 and no others.
add_test(NAME cli.render_replay_frame_count COMMAND ${CMAKE_COMMAND} -DDIR=${replay_frames}/frames -DGLOB=frame_*.png -DCOUNT=14
  -P ${CMAKE_CURRENT_SOURCE_DIR}/CountFiles.cmake)
set_tests_properties(cli.render_replay_frame_count PROPERTIES FIXTURES_REQUIRED render_replay_frames)
replay_render_case(replay_bad_every EXIT 2 STDERR "--every" ARGS ${replay_args} --render <out>/x --every 0)
replay_render_case(replay_every_not_a_number EXIT 2 STDERR "--every" ARGS ${replay_args} --render <out>/x --every often)
replay_render_case(replay_bad_size EXIT 2 STDERR "--size.*WxH" ARGS ${replay_args} --render <out>/x --size 96by64)
replay_render_case(replay_tiny_size EXIT 2 STDERR "--size.*16\\.\\.8192" ARGS ${replay_args} --render <out>/x --size 8x8)
replay_render_case(replay_every_needs_render EXIT 2 STDERR "--every requires --render" ARGS ${replay_args} --every 5)
replay_render_case(replay_missing_cloud EXIT 1 STDERR "no_such\\.ply: file does not exist"
  ARGS ${replay_args} --render <out>/x --cloud <out>/no_such.ply)
# No ffmpeg on PATH (PATH emptied for this test): a clear error before any work.
replay_render_case(replay_video_needs_ffmpeg EXIT 1 STDERR "--video needs ffmpeg on PATH"
  ARGS ${replay_args} --render <out>/x --video <out>/replay.mp4)
# (Under Wine the Windows PATH never holds the host's ffmpeg, and the emulator needs the host's PATH.)
if(NOT CMAKE_CROSSCOMPILING)
  handloco_test_output(no_ffmpeg cli.render_replay_video_needs_ffmpeg)
  set_property(TEST cli.render_replay_video_needs_ffmpeg APPEND PROPERTY ENVIRONMENT PATH=${no_ffmpeg}/no_such_dir)
  find_program(HANDLOCO_FFMPEG ffmpeg)
endif()
# The video needs an ffmpeg of the build's platform: the host's, in the native builds (the Windows
# build's spawning is tested by test_run_program with a program of its own).
if(HANDLOCO_FFMPEG AND NOT CMAKE_CROSSCOMPILING)
  replay_render_case(replay_video EXIT 0 STDOUT "video -> .*replay\\.mp4" FILES <out>/replay.mp4
    ARGS ${replay_args} --render <out>/frames --every 30 --size 96x64 --cloud ${scene} --voxel 0.1
    --video <out>/replay.mp4)
  set_tests_properties(cli.render_replay_video PROPERTIES FIXTURES_SETUP render_replay_video)
  handloco_test_output(replay_video cli.render_replay_video)
  # The video holds every rendered frame (9: steps 0, 30, ..., 240), H.264 at the frames' size.
  find_program(HANDLOCO_FFPROBE ffprobe)
  if(HANDLOCO_FFPROBE)
    add_test(NAME cli.render_replay_video_frames
      COMMAND ${HANDLOCO_FFPROBE} -v error -count_frames -select_streams v:0
              -show_entries stream=codec_name,width,height,nb_read_frames -of csv=p=0 ${replay_video}/replay.mp4)
    set_tests_properties(cli.render_replay_video_frames PROPERTIES FIXTURES_REQUIRED render_replay_video
      PASS_REGULAR_EXPRESSION "^h264,96,64,9[\r\n]")
  endif()
endif()
