# core: the pure library. Eigen and nlohmann-json only; never OpenXR, Vulkan or PCL
# (tests/core_include_check enforces it).
# Folders by stage; headers mirror them under include/handloco/ (docs/architecture.md).
add_library(handloco_core
  # hand/: joints, hand frames and the joint layouts of other formats (the pipe's input), the finger
  # angles the label rule reads, measured from joints
  src/hand/layouts.cpp
  src/hand/measured_pose.cpp
  # pipe/: the per-frame pipe (features -> MLP -> gesture filter -> smoothing -> locomotion -> comfort
  # -> collision with its point index),
  # the model (GestureModel and its file) and the pipe's config file
  src/pipe/features.cpp
  src/pipe/mlp.cpp
  src/pipe/cpu_kernels.cpp
  src/pipe/cpu_kernels_avx2.cpp
  src/pipe/interlock.cpp
  src/pipe/gesture_filter.cpp
  src/pipe/one_euro.cpp
  src/pipe/locomotion.cpp
  src/pipe/comfort.cpp
  src/pipe/point_index.cpp
  src/pipe/collision.cpp
  src/pipe/orbit.cpp
  src/pipe/home.cpp
  src/pipe/floor.cpp
  src/pipe/teleport.cpp
  src/pipe/ground.cpp
  src/pipe/pipeline.cpp
  src/pipe/model_file.cpp
  src/pipe/config_keys.cpp
  src/pipe/config.cpp
  # robot/: the robot in the map (its pose, the trajectory file that gives one, the link a source implements)
  src/robot/robot_pose.cpp
  src/robot/robot_track.cpp
  src/replay/robot_usage.cpp
  # learn/: data sets, backprop and the reference recipe, metrics (argmax, at the filter's threshold,
  # calibration and its diagram), the guided recording's labels
  src/learn/dataset.cpp
  src/learn/backprop.cpp
  src/learn/trainer.cpp
  src/learn/metrics.cpp
  src/learn/operating_point.cpp
  src/learn/calibration.cpp
  src/learn/reliability_diagram.cpp
  src/learn/evaluation.cpp
  src/learn/ood_gate.cpp
  src/learn/label_schedule.cpp
  # io/: capture CSV v1, InputError, reading JSON files, atomic outputs, UTF-8 paths and environment, PNG images and plots (stb, private)
  src/io/capture_reader.cpp
  src/io/text_line_reader.cpp
  src/io/capture_writer.cpp
  src/io/json_document.cpp
  src/io/atomic_file.cpp
  src/io/utf8_path.cpp
  src/io/environment.cpp
  src/io/png.cpp
  src/io/plot.cpp
  # replay/: offline replay of a capture through the pipe, its outputs (trajectory file and plot), its
  # metrics, the gesture filter's measurement and sweep
  src/replay/replay.cpp
  src/replay/replay_metrics.cpp
  src/replay/gesture_metrics.cpp
  src/replay/filter_sweep.cpp
  src/replay/trajectory_writer.cpp
  src/replay/trajectory_plot.cpp
  # import/: other hand-data formats -> capture CSV v1
  src/import/import_source.cpp
  src/import/mediapipe_landmarks.cpp
  src/import/mediapipe2d.cpp
  src/import/mediapipe_asl.cpp
  src/import/handywork_poses.cpp
  src/import/handpose.cpp
  src/import/webxr_csv.cpp
  # synth/: the hand-pose synthesizer (docs/synthesizer.md), and its label rule on recorded hands (handloco label)
  src/synth/random.cpp
  src/synth/reference_hand.cpp
  src/synth/skeleton.cpp
  src/synth/hand_pose.cpp
  src/synth/kinematics.cpp
  src/synth/pose_rule.cpp
  src/synth/measured_hand.cpp
  src/synth/relabel.cpp
  src/synth/gestures.cpp
  src/synth/arm_pose.cpp
  src/synth/tracker_noise.cpp
  src/synth/output.cpp
  src/synth/frames.cpp
  src/synth/sequence.cpp
  src/synth/script.cpp
  src/synth/demo.cpp
  src/synth/locomotion_scripts.cpp
  src/synth/realism.cpp
  src/synth/derived_orientations.cpp
)
add_library(handloco::core ALIAS handloco_core)
set_target_properties(handloco_core PROPERTIES EXPORT_NAME core OUTPUT_NAME handloco_core
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(handloco_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(handloco_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
# nanoflann is header only and stays inside point_index.cpp: nothing to export to users.
target_link_libraries(handloco_core PRIVATE $<BUILD_INTERFACE:nanoflann::nanoflann>)
target_compile_features(handloco_core PUBLIC cxx_std_20)
handloco_warnings(handloco_core)
# The MLP's and the trainer's products in a second copy for AVX2 + FMA, chosen at run time
# (pipe/cpu_kernels.hpp): only this file gets the flags, the rest stays generic x86-64.
# MinGW: GCC cannot align Windows x64 stack slots to 32 bytes (GCC bug 54412) yet spills
# ymm registers with aligned moves; the assembler makes every such move unaligned.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(avx2_flags -mavx2 -mfma)
  if(MINGW)
    list(APPEND avx2_flags -Wa,-muse-unaligned-vector-move)
  endif()
  set_source_files_properties(src/pipe/cpu_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "${avx2_flags}")
elseif(MSVC)
  set_source_files_properties(src/pipe/cpu_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS /arch:AVX2)
endif()
# stb (Debian libstb-dev) is header-only and private: png.cpp and plot.cpp use it,
# no public header includes it, so the installed package does not need it.
# Debian installs them as <stb/...>; vcpkg's port installs them flat: then a folder of
# one-line forwards gives the code its <stb/...> names. HANDLOCO_STB_INCLUDE_DIRS: what a
# target that includes stb adds (tests/support too).
find_path(HANDLOCO_STB_INCLUDE_DIR stb/stb_image_write.h DOC "stb headers (Debian libstb-dev)")
if(HANDLOCO_STB_INCLUDE_DIR)
  set(stb_dirs ${HANDLOCO_STB_INCLUDE_DIR})
else()
  find_path(HANDLOCO_STB_FLAT_INCLUDE_DIR stb_image_write.h DOC "stb headers installed flat (vcpkg's stb)")
  if(NOT HANDLOCO_STB_FLAT_INCLUDE_DIR)
    message(FATAL_ERROR "stb not found: Debian libstb-dev (stb/stb_image_write.h) or vcpkg's stb (stb_image_write.h)")
  endif()
  set(forwards ${CMAKE_BINARY_DIR}/stb-forwards)
  foreach(header IN ITEMS stb_image_write.h stb_easy_font.h stb_image.h)
    file(CONFIGURE OUTPUT ${forwards}/stb/${header} CONTENT "#include <${header}>\n" @ONLY)
  endforeach()
  set(stb_dirs ${forwards} ${HANDLOCO_STB_FLAT_INCLUDE_DIR})
endif()
set(HANDLOCO_STB_INCLUDE_DIRS ${stb_dirs} CACHE INTERNAL "stb's include folders")
target_include_directories(handloco_core SYSTEM PRIVATE ${HANDLOCO_STB_INCLUDE_DIRS})

install(TARGETS handloco_core EXPORT handlocoTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/handloco DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The headers moved into folders by stage (hand/, pipe/, learn/, io/, replay/).
# For one release the installed package also keeps the old flat names as
# one-line forwards, so an application that includes <handloco/locomotion.hpp>
# still builds; the project's own code uses the new paths (these forwards
# exist only in the install, never in the source tree). Remove after 0.2.
set(handloco_moved_headers
  hand:joint hand:hand_frame hand:layouts
  pipe:features pipe:feature_sets pipe:mlp pipe:gesture_filter pipe:one_euro pipe:locomotion pipe:comfort
  pipe:pipeline
  learn:dataset learn:backprop learn:trainer learn:metrics learn:label_schedule
  io:capture io:capture_reader io:capture_writer pipe:model_file pipe:config io:atomic_file io:input_error io:png
  io:plot replay:trajectory_plot replay:trajectory_writer
  replay:replay replay:replay_metrics replay:gesture_metrics replay:filter_sweep)
set(forward_dir ${CMAKE_CURRENT_BINARY_DIR}/forward_headers/handloco)
foreach(entry IN LISTS handloco_moved_headers)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 group)
  list(GET parts 1 name)
  file(CONFIGURE OUTPUT ${forward_dir}/${name}.hpp CONTENT
    "#pragma once\n// Moved to <handloco/${group}/${name}.hpp>; this forward keeps the old path for one release.\n#include \"handloco/${group}/${name}.hpp\"\n")
endforeach()
# import/text_line_reader.hpp moved to io/ (the capture reader reads lines through it too).
file(CONFIGURE OUTPUT ${forward_dir}/import/text_line_reader.hpp CONTENT
  "#pragma once\n// Moved to <handloco/io/text_line_reader.hpp>; this forward keeps the old path for one release.\n#include \"handloco/io/text_line_reader.hpp\"\n")
install(DIRECTORY ${forward_dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
