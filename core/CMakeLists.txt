# core: the pure library. Eigen and nlohmann-json only; never OpenXR, Vulkan or PCL
# (tests/core_include_check enforces it).
add_library(handloco_core
  # capture CSV v1
  src/capture_reader.cpp
  src/capture_writer.cpp
  # joint layouts and features
  src/layouts.cpp
  src/label_schedule.cpp
  src/features.cpp
  # MLP inference and the model file
  src/mlp.cpp
  src/model_file.cpp
  # reading a JSON file (the model, the config)
  src/json_document.cpp
  # locomotion
  src/locomotion.cpp
  # stable gestures and comfort (issue 4)
  src/gesture_filter.cpp
  src/one_euro.cpp
  src/comfort.cpp
  src/config.cpp
  src/gesture_metrics.cpp
  src/filter_sweep.cpp
  # the per-frame pipe and offline replay
  src/pipeline.cpp
  src/replay.cpp
  src/replay_metrics.cpp
  src/trajectory_writer.cpp
  src/atomic_file.cpp
  # importers: other hand-data formats -> capture CSV v1
  src/import/import_source.cpp
  src/import/text_line_reader.cpp
  src/import/mediapipe_landmarks.cpp
  src/import/mediapipe2d.cpp
  src/import/mediapipe_asl.cpp
  src/import/handywork_poses.cpp
  src/import/handpose.cpp
  src/import/webxr_csv.cpp
  # the hand-pose synthesizer (docs/synthesizer.md)
  src/synth/random.cpp
  src/synth/reference_hand.cpp
  src/synth/skeleton.cpp
  src/synth/hand_pose.cpp
  src/synth/kinematics.cpp
  src/synth/pose_rule.cpp
  src/synth/gestures.cpp
  src/synth/arm_pose.cpp
  src/synth/tracker_noise.cpp
  src/synth/output.cpp
  src/synth/frames.cpp
  src/synth/sequence.cpp
  src/synth/demo.cpp
  src/synth/realism.cpp
  # training and evaluation: data sets, backprop + the reference recipe, metrics
  src/dataset.cpp
  src/backprop.cpp
  src/trainer.cpp
  src/metrics.cpp
  # reports: PNG images and plots (stb, private)
  src/png.cpp
  src/plot.cpp
  src/trajectory_plot.cpp
)
add_library(handloco::core ALIAS handloco_core)
set_target_properties(handloco_core PROPERTIES EXPORT_NAME core OUTPUT_NAME handloco_core
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(handloco_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(handloco_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_features(handloco_core PUBLIC cxx_std_20)
handloco_warnings(handloco_core)
# stb (Debian libstb-dev) is header-only and private: png.cpp and plot.cpp use it,
# no public header includes it, so the installed package does not need it.
find_path(HANDLOCO_STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED DOC "stb headers (Debian libstb-dev)")
target_include_directories(handloco_core SYSTEM PRIVATE ${HANDLOCO_STB_INCLUDE_DIR})

install(TARGETS handloco_core EXPORT handlocoTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/handloco DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
