# The Windows zip as an operator gets it: CPack makes it into OUT_DIR, it is unpacked into an
# empty folder, and the unpacked handloco.exe (under EMULATOR) prints its help and replays the
# bundled demo from that folder with the paths the quick start gives, and (with xr) runs
# `xr --headless` against the packaged replay runtime. The programs may import only Windows'
# own DLLs, the driver's vulkan-1.dll and what the zip holds: a MinGW runtime DLL would be
# missing on a clean Windows.
file(REMOVE_RECURSE "${OUT_DIR}")
execute_process(COMMAND ${CPACK} --config ${BUILD_DIR}/CPackConfig.cmake -B ${OUT_DIR}/cpack
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(zip ${OUT_DIR}/cpack/handloco-windows-x64.zip)
if(NOT code EQUAL 0 OR NOT EXISTS ${zip})
  message(FATAL_ERROR "cpack failed (exit ${code}):\n${out}\n${err}")
endif()
set(unpacked ${OUT_DIR}/unpacked)
file(MAKE_DIRECTORY ${unpacked})
execute_process(COMMAND ${CMAKE_COMMAND} -E tar xf ${zip} WORKING_DIRECTORY ${unpacked} RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "cannot unpack ${zip}")
endif()
foreach(expected handloco.exe QUICKSTART.txt assets/models/gesture-pose.json assets/models/gesture-position.json
        assets/captures/demo.capture.csv assets/captures/demo.events.csv assets/scenes/warehouse.ply)
  if(NOT EXISTS ${unpacked}/${expected})
    message(FATAL_ERROR "the zip lacks ${expected}")
  endif()
endforeach()

# What a binary imports: Windows' own DLLs, the GPU driver's vulkan-1.dll, and DLLs the zip
# itself holds beside it (openxr_loader.dll); a MinGW runtime DLL would be missing.
function(check_imports binary)
  execute_process(COMMAND ${OBJDUMP} -p ${binary} OUTPUT_VARIABLE headers RESULT_VARIABLE code)
  string(REGEX MATCHALL "DLL Name: [^\n]+" imports "${headers}")
  if(NOT imports)
    message(FATAL_ERROR "objdump found no imports in ${binary}:\n${headers}")
  endif()
  get_filename_component(folder ${binary} DIRECTORY)
  set(dlls "")
  foreach(import IN LISTS imports)
    string(REPLACE "DLL Name: " "" dll "${import}")
    list(APPEND dlls ${dll})
    string(TOLOWER "${dll}" lower)
    if(NOT lower MATCHES "^(kernel32|msvcrt|user32|advapi32|shell32|ole32|ws2_32|vulkan-1)\\.dll$"
       AND NOT EXISTS ${folder}/${dll})
      message(FATAL_ERROR "${binary} imports ${dll}, which a clean Windows lacks and the zip does not hold beside it")
    endif()
  endforeach()
  set(imports_of_${ARGV1} "${dlls}" PARENT_SCOPE)
  set(headers_of_${ARGV1} "${headers}" PARENT_SCOPE)
endfunction()
check_imports(${unpacked}/handloco.exe handloco)
set(dlls ${imports_of_handloco})
# Shipped stripped: the debug info stays in the build tree (CPACK_STRIP_FILES, and the loader's
# own step in Package.cmake).
file(GLOB_RECURSE binaries ${unpacked}/*.exe ${unpacked}/*.dll)
foreach(binary IN LISTS binaries)
  execute_process(COMMAND ${OBJDUMP} -h ${binary} OUTPUT_VARIABLE sections RESULT_VARIABLE code)
  if(NOT code EQUAL 0 OR sections MATCHES "[.]debug_")
    message(FATAL_ERROR "${binary} is not stripped (objdump -h, exit ${code}):\n${sections}")
  endif()
endforeach()

execute_process(COMMAND ${EMULATOR} handloco.exe --help WORKING_DIRECTORY ${unpacked}
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "replay")
  message(FATAL_ERROR "handloco.exe --help (exit ${code}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${EMULATOR} handloco.exe replay --capture assets/captures/demo.capture.csv
    --model assets/models/gesture-pose.json --out out/demo --plot
  WORKING_DIRECTORY ${unpacked} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "1350 frames of the right hand")
  message(FATAL_ERROR "the demo replay from the unpacked folder (exit ${code}):\n${out}\n${err}")
endif()
foreach(written trajectory.csv summary.json trajectory.png)
  if(NOT EXISTS ${unpacked}/out/demo/${written})
    message(FATAL_ERROR "the demo replay wrote no out/demo/${written}")
  endif()
endforeach()

# `xr --headless` against the packaged replay runtime, as the quick start says, in a Wine prefix
# of this test's own: the runtime is registered there (RegisterInWine.cmake says why), which
# would change the build prefix's runtime under the other xr tests.
set(runtime ${unpacked}/replay-runtime/handloco_replay_runtime.json)
set(xr_note "")
if(EXISTS ${unpacked}/openxr_loader.dll)
  foreach(expected openxr_loader.dll replay-runtime/handloco_replay_runtime.dll replay-runtime/handloco_replay_runtime.json)
    if(NOT EXISTS ${unpacked}/${expected})
      message(FATAL_ERROR "the zip lacks ${expected}")
    endif()
  endforeach()
  check_imports(${unpacked}/replay-runtime/handloco_replay_runtime.dll runtime)
  # Only the negotiation function leaves the runtime DLL.
  # objdump lists the names as "[   0] name" lines under "[Ordinal/Name Pointer] Table".
  string(REGEX MATCH "\n\\[Ordinal/Name Pointer\\] Table\n([^\n]+\n)+" exports "${headers_of_runtime}")
  string(REGEX MATCHALL "\\[ *[0-9]+\\] [A-Za-z_][A-Za-z0-9_]*" names "${exports}")
  list(TRANSFORM names REPLACE "^\\[ *[0-9]+\\] " "")
  if(NOT names STREQUAL "xrNegotiateLoaderRuntimeInterface")
    message(FATAL_ERROR "the runtime DLL exports ${names}, expected only xrNegotiateLoaderRuntimeInterface")
  endif()
  set(prefix ${OUT_DIR}/wineprefix)
  execute_process(COMMAND ${CMAKE_COMMAND} -DEMULATOR=${EMULATOR} -DPREFIX=${prefix} -DRUNTIME_JSON=${runtime}
      -P ${REGISTER} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "registering the packaged runtime failed:\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env HANDLOCO_WINEPREFIX=${prefix}
      HANDLOCO_REPLAY_CAPTURE=assets/captures/demo.capture.csv HANDLOCO_REPLAY_RATE=45
      ${EMULATOR} handloco.exe xr --headless --model assets/models/gesture-pose.json --out out/xr
    WORKING_DIRECTORY ${unpacked} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0 OR NOT out MATCHES "xr: 1350 frames")
    message(FATAL_ERROR "xr --headless against the packaged runtime (exit ${code}):\n${out}\n${err}")
  endif()
  foreach(written trajectory.csv summary.json)
    if(NOT EXISTS ${unpacked}/out/xr/${written})
      message(FATAL_ERROR "xr --headless wrote no out/xr/${written}")
    endif()
  endforeach()
  set(xr_note "; xr --headless ran 1350 frames against the packaged runtime (imports ${imports_of_runtime})")
endif()
file(SIZE ${zip} bytes)
message("${zip}: ${bytes} bytes; handloco.exe imports ${dlls}; the demo replay ran from the unpacked folder${xr_note}")
