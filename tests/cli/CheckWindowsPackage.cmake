# The Windows zip as an operator gets it: CPack makes it into OUT_DIR, it is unpacked into an
# empty folder, and the unpacked handloco.exe (under EMULATOR) prints its help and replays the
# bundled demo from that folder with the paths the quick start gives. The program may import
# only Windows' own DLLs: a MinGW runtime DLL would be missing on a clean Windows.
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

execute_process(COMMAND ${OBJDUMP} -p ${unpacked}/handloco.exe OUTPUT_VARIABLE headers RESULT_VARIABLE code)
string(REGEX MATCHALL "DLL Name: [^\n]+" imports "${headers}")
foreach(import IN LISTS imports)
  string(REPLACE "DLL Name: " "" dll "${import}")
  list(APPEND dlls ${dll})
  string(TOLOWER "${dll}" dll)
  if(NOT dll MATCHES "^(kernel32|msvcrt|user32|advapi32|shell32|ole32|ws2_32)\\.dll$")
    message(FATAL_ERROR "handloco.exe imports ${dll}, which a clean Windows lacks")
  endif()
endforeach()
if(NOT imports)
  message(FATAL_ERROR "objdump found no imports in handloco.exe:\n${headers}")
endif()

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
file(SIZE ${zip} bytes)
message("${zip}: ${bytes} bytes; handloco.exe imports ${dlls}; the demo replay ran from the unpacked folder")
