# dist/handloco-windows-x64.zip (scripts/package-windows): CPack's ZIP generator over the
# `package` component only (handloco.exe, openxr_loader.dll, the replay runtime, the shipped
# models, the demo capture, the bundled scene, the quick start); the library, headers and
# CMake package stay out of it.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/models/ DESTINATION assets/models COMPONENT package
  FILES_MATCHING PATTERN "gesture-*.json" PATTERN "evaluation" EXCLUDE)
install(FILES ${PROJECT_SOURCE_DIR}/assets/captures/demo.capture.csv ${PROJECT_SOURCE_DIR}/assets/captures/demo.events.csv
  DESTINATION assets/captures COMPONENT package)
install(FILES ${PROJECT_SOURCE_DIR}/assets/scenes/warehouse.ply ${PROJECT_SOURCE_DIR}/assets/scenes/warehouse.json
  DESTINATION assets/scenes COMPONENT package)
install(FILES ${CMAKE_CURRENT_LIST_DIR}/QUICKSTART.txt DESTINATION . COMPONENT package)
if(HANDLOCO_WITH_XR)
  # `handloco xr`: the OpenXR loader beside handloco.exe (Windows looks there first), and the
  # replay runtime in a folder of its own, its manifest naming the DLL beside it, so the
  # package tries the live path without a headset from wherever it is unpacked.
  install(FILES ${HANDLOCO_WINDOWS_OPENXR_LOADER_DLL} DESTINATION . COMPONENT package)
  # CPACK_STRIP_FILES strips only what install(TARGETS) installs; the loader is a file built
  # by its own project (OpenXRLoader.cmake) with its debug info: 3.7 MB, 1.6 MB stripped.
  install(CODE "if(CMAKE_INSTALL_DO_STRIP)
      execute_process(COMMAND \"${CMAKE_STRIP}\" \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/openxr_loader.dll\"
        RESULT_VARIABLE code)
      if(NOT code EQUAL 0)
        message(FATAL_ERROR \"cannot strip openxr_loader.dll\")
      endif()
    endif()" COMPONENT package)
  install(TARGETS handloco_replay_runtime LIBRARY DESTINATION replay-runtime COMPONENT package)  # a MODULE: LIBRARY
  install(FILES ${PROJECT_BINARY_DIR}/xr/replay_runtime/handloco_replay_runtime.json DESTINATION replay-runtime
    COMPONENT package)
endif()

set(CPACK_GENERATOR ZIP)
set(CPACK_STRIP_FILES ON)  # the debug info (RelWithDebInfo) stays in the build tree
set(CPACK_PACKAGE_NAME handloco)
set(CPACK_PACKAGE_FILE_NAME handloco-windows-x64)
set(CPACK_INCLUDE_TOPLEVEL_DIRECTORY OFF)
set(CPACK_COMPONENTS_ALL package)
set(CPACK_ARCHIVE_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/package)
include(CPack)
