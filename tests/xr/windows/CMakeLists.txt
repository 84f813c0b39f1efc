# xr/ in the Windows build, under Wine: the replay runtime's timeline (no OpenXR), and the real
# handloco.exe xr, headless and with graphics, through the Windows OpenXR loader built from
# Debian's sources (cmake/windows/OpenXRLoader.cmake) with its core validation layer, against
# the Windows replay runtime DLL, each compared with the native build's `handloco xr` on the
# same capture (RunXrAgainstNative.cmake). The native side needs HANDLOCO_NATIVE_HANDLOCO
# (scripts/test passes the full build's); without it those cases are absent.

handloco_test(test_replay_timeline ../test_replay_timeline.cpp)
target_link_libraries(test_replay_timeline PRIVATE handloco_replay_timeline)
target_include_directories(test_replay_timeline PRIVATE ${PROJECT_SOURCE_DIR}/tests)

add_executable(compare_images compare_images.cpp ${PROJECT_SOURCE_DIR}/app/utf8_arguments.cpp)
target_link_libraries(compare_images PRIVATE handloco_test_support shell32)  # CommandLineToArgvW
target_include_directories(compare_images PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/app)
handloco_warnings(compare_images)

# Windows: the loader finds the runtime and the layer in the registry, where Windows' own runtime
# installers put them (RegisterInWine.cmake says why); a fixture registers them in the build's
# Wine prefix once per ctest run.
add_test(NAME xr.windows_register_replay_runtime COMMAND ${CMAKE_COMMAND}
  "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" -DPREFIX=${PROJECT_BINARY_DIR}/wineprefix
  -DRUNTIME_JSON=${PROJECT_BINARY_DIR}/xr/replay_runtime/handloco_replay_runtime.json
  -DLAYER_JSON=${HANDLOCO_WINDOWS_XR_LAYER_DIR}/XrApiLayer_core_validation.json
  -P ${CMAKE_CURRENT_SOURCE_DIR}/RegisterInWine.cmake)
set_tests_properties(xr.windows_register_replay_runtime PROPERTIES FIXTURES_SETUP xr_windows_registry TIMEOUT 120
  LABELS xr)

# Ctrl-C in the console (xr/src/stop_signals_win32.cpp): the live session ends and its outputs
# are committed. It runs on a pseudo-terminal, not through wine-run (ctrl-c-under-wine says why).
handloco_test_output(ctrl_c_dir xr.windows_ctrl_c_ends_the_session_and_commits)
add_test(NAME xr.windows_ctrl_c_ends_the_session_and_commits
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ctrl-c-under-wine ${PROJECT_BINARY_DIR}/wineprefix $<TARGET_FILE:handloco>
          ${PROJECT_SOURCE_DIR}/assets/models/gesture-pose.json ${PROJECT_SOURCE_DIR}/assets/captures/demo.capture.csv
          ${ctrl_c_dir})
set_tests_properties(xr.windows_ctrl_c_ends_the_session_and_commits PROPERTIES TIMEOUT 180 LABELS xr
  FIXTURES_REQUIRED xr_windows_registry)

if(NOT HANDLOCO_NATIVE_HANDLOCO)
  return()
endif()
# The native build that made HANDLOCO_NATIVE_HANDLOCO holds its own runtime next to it.
get_filename_component(native_build ${HANDLOCO_NATIVE_HANDLOCO} DIRECTORY)
get_filename_component(native_build ${native_build} DIRECTORY)
set(HANDLOCO_NATIVE_REPLAY_RUNTIME_JSON ${native_build}/xr/replay_runtime/handloco_replay_runtime.json CACHE FILEPATH
  "The native build's replay runtime manifest, for the Windows xr tests' reference runs")
set(native_layer_dir /usr/share/openxr/1/api_layers/explicit.d)

# The demo, read from the folder with a non-ASCII name that tests/cli makes (the runtime takes
# its paths from the environment through handloco/io/environment.hpp on Windows too).
set(demo "${HANDLOCO_TEST_INPUT_ROOT}/ünïcødé-手/démo.capture.csv")
set(model ${PROJECT_SOURCE_DIR}/assets/models/gesture-pose.json)
set(scene ${PROJECT_SOURCE_DIR}/assets/scenes/warehouse.ply)
# The same replay on both sides: the demo at its own rate (45 Hz), every frame a recorded row.
set(replay_env HANDLOCO_REPLAY_CAPTURE=${demo} HANDLOCO_REPLAY_RATE=45 XR_ENABLE_API_LAYERS=XR_APILAYER_LUNARG_core_validation)
# Windows: the registry says where the runtime and the layer are (the fixture above).
set(windows_env ${replay_env})
set(native_env ${replay_env} XR_RUNTIME_JSON=${HANDLOCO_NATIVE_REPLAY_RUNTIME_JSON} XR_API_LAYER_PATH=${native_layer_dir})
set(headless_args xr --headless --model ${model} --out <run>)

function(xr_windows_case name)
  cmake_parse_arguments(C "" "EXPECT;GOLDEN;FRAME;OTHER_FRAME" "NATIVE_ARGS;WINDOWS_ARGS;WINDOWS_ENV" ${ARGN})
  handloco_test_output(dir xr.windows_${name})
  foreach(list IN ITEMS C_NATIVE_ARGS C_WINDOWS_ARGS C_WINDOWS_ENV native_env)
    string(REPLACE ";" "|" ${list}_joined "${${list}}")
  endforeach()
  set(optional "")
  foreach(key IN ITEMS EXPECT GOLDEN FRAME OTHER_FRAME)
    if(DEFINED C_${key})
      list(APPEND optional "-D${key}=${C_${key}}")
    endif()
  endforeach()
  add_test(NAME xr.windows_${name} COMMAND ${CMAKE_COMMAND}
    -DNATIVE=${HANDLOCO_NATIVE_HANDLOCO} -DPROGRAM=$<TARGET_FILE:handloco> "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
    -DCOMPARE=$<TARGET_FILE:compare_trajectories> -DCOMPARE_IMAGES=$<TARGET_FILE:compare_images> -DOUT_DIR=${dir}
    "-DNATIVE_ENV=${native_env_joined}" "-DWINDOWS_ENV=${C_WINDOWS_ENV_joined}"
    "-DNATIVE_ARGS=${C_NATIVE_ARGS_joined}" "-DWINDOWS_ARGS=${C_WINDOWS_ARGS_joined}" ${optional}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunXrAgainstNative.cmake)
  set_tests_properties(xr.windows_${name} PROPERTIES TIMEOUT 300 LABELS xr FIXTURES_REQUIRED xr_windows_registry)
endfunction()

# Headless: the pipe alone, frame for frame.
xr_windows_case(headless_equals_native
  NATIVE_ARGS ${headless_args} WINDOWS_ARGS ${headless_args} WINDOWS_ENV ${windows_env}
  EXPECT "xr: 1350 frames")
# With graphics: the renderer on the Vulkan device the runtime makes (Wine's vulkan-1.dll onto
# lavapipe, cmake/windows/wine-run); the trajectory is the native headless one (drawing changes
# nothing in the pipe) and frame 600 is the Linux test's golden (tests/xr/test_xr_graphics.cpp).
xr_windows_case(graphics_matches_native_and_golden
  NATIVE_ARGS ${headless_args}
  WINDOWS_ARGS xr --model ${model} --out <run> --cloud ${scene} --voxel 0.05
  WINDOWS_ENV ${windows_env} HANDLOCO_REPLAY_VIEW_SIZE=96x64 "HANDLOCO_REPLAY_FRAMES_DIR=<run>/bilder-é手"
    HANDLOCO_REPLAY_FRAMES_EVERY=300
  EXPECT "xr: 1350 frames drawn on llvmpipe"
  GOLDEN ${PROJECT_SOURCE_DIR}/tests/xr/golden/xr_demo_frame_000600.png
  FRAME bilder-é手/frame_000600.png OTHER_FRAME bilder-é手/frame_000000.png)

