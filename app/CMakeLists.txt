# The handloco command: one small file per subcommand.
add_executable(handloco main.cpp utf8_arguments.cpp cmd_replay.cpp cmd_config.cpp cmd_tune_filter.cpp cmd_train.cpp cmd_eval.cpp cmd_import.cpp cmd_synth.cpp)
target_link_libraries(handloco PRIVATE handloco::core CLI11::CLI11)
if(WIN32)
  target_link_libraries(handloco PRIVATE shell32)  # CommandLineToArgvW (utf8_arguments.cpp)
endif()
handloco_warnings(handloco)
if(WIN32)
  # The Windows package (CPack ZIP, cmake/windows/Package.cmake): handloco.exe at the top of the folder,
  # beside the assets its default paths name, so it runs from the unpacked folder.
  install(TARGETS handloco RUNTIME DESTINATION . COMPONENT package)
else()
  install(TARGETS handloco EXPORT handlocoTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# `handloco cloud` (point-cloud files, the bundled scene) needs render/.
if(HANDLOCO_WITH_RENDER)
  target_sources(handloco PRIVATE cmd_cloud.cpp cmd_render.cpp)
  target_link_libraries(handloco PRIVATE handloco::render handloco::pcl_reference handloco::vulkan)
  target_compile_definitions(handloco PRIVATE HANDLOCO_HAS_RENDER=1)
endif()
# `handloco xr` (the live pipe on an OpenXR runtime) needs xr/.
if(HANDLOCO_WITH_XR)
  target_sources(handloco PRIVATE cmd_xr.cpp)
  target_link_libraries(handloco PRIVATE handloco::xr)
  target_compile_definitions(handloco PRIVATE HANDLOCO_HAS_XR=1)
endif()
