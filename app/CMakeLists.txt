# The handloco command: one small file per subcommand.
add_executable(handloco main.cpp utf8_arguments.cpp cmd_replay.cpp cmd_config.cpp cmd_tune_filter.cpp cmd_train.cpp cmd_eval.cpp cmd_import.cpp cmd_synth.cpp cmd_label.cpp)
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
  target_sources(handloco PRIVATE cmd_cloud.cpp cmd_render.cpp $<IF:$<BOOL:${WIN32}>,run_program_win32.cpp,run_program_posix.cpp>)
  target_link_libraries(handloco PRIVATE handloco::render handloco::vulkan)
  target_compile_definitions(handloco PRIVATE HANDLOCO_HAS_RENDER=1)
  if(TARGET handloco::pcl_reference)  # not in the Windows build: `cloud info --reader pcl` is refused there
    target_link_libraries(handloco PRIVATE handloco::pcl_reference)
    target_compile_definitions(handloco PRIVATE HANDLOCO_HAS_PCL=1)
  endif()
endif()
# `handloco xr` (the live pipe on an OpenXR runtime) needs xr/.
if(HANDLOCO_WITH_XR)
  target_sources(handloco PRIVATE cmd_xr.cpp)
  target_link_libraries(handloco PRIVATE handloco::xr)
  target_compile_definitions(handloco PRIVATE HANDLOCO_HAS_XR=1)
  if(WIN32)
    # handloco.exe imports openxr_loader.dll, which Windows looks for beside the program first:
    # put it there in the build tree too, as the package does.
    add_custom_command(TARGET handloco POST_BUILD
      COMMAND ${CMAKE_COMMAND} -E copy_if_different ${HANDLOCO_WINDOWS_OPENXR_LOADER_DLL} $<TARGET_FILE_DIR:handloco>
      VERBATIM)
  endif()
endif()
# `--robot ros` (ROS 1 tf2: ros/) where Debian's ROS is found (HANDLOCO_WITH_ROS); elsewhere a clear refusal.
if(TARGET handloco_ros)
  target_link_libraries(handloco PRIVATE handloco_ros)
  target_compile_definitions(handloco PRIVATE HANDLOCO_HAVE_ROS=1)
endif()
