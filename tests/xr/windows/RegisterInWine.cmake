# Registers a runtime manifest (RUNTIME_JSON) as the active OpenXR runtime, and with LAYER_JSON
# the core validation layer as an explicit API layer, in a Wine prefix (PREFIX), in HKLM as a Windows runtime installer does:
# under Wine every program runs elevated, and the loader then reads no environment override
# (XR_RUNTIME_JSON, XR_API_LAYER_PATH; cmake/windows/OpenXRLoader.cmake). XR_ENABLE_API_LAYERS
# it still reads, so each run enables the layer itself. EMULATOR: cmake/windows/wine-run.
set(ENV{HANDLOCO_WINEPREFIX} "${PREFIX}")
function(windows_path unix out)
  execute_process(COMMAND ${EMULATOR} winepath -w "${unix}" RESULT_VARIABLE code OUTPUT_VARIABLE path
    ERROR_VARIABLE err OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT code EQUAL 0 OR path STREQUAL "")
    message(FATAL_ERROR "winepath -w ${unix} failed (exit ${code}): ${err}")
  endif()
  set(${out} "${path}" PARENT_SCOPE)
endfunction()
function(reg_add)
  execute_process(COMMAND ${EMULATOR} reg add ${ARGN} /f RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "reg add ${ARGN} failed (exit ${code}): ${out}${err}")
  endif()
endfunction()
windows_path("${RUNTIME_JSON}" runtime)
reg_add("HKLM\\Software\\Khronos\\OpenXR\\1" /v ActiveRuntime /d "${runtime}")
set(layer "none")
if(DEFINED LAYER_JSON)
  windows_path("${LAYER_JSON}" layer)
  reg_add("HKLM\\Software\\Khronos\\OpenXR\\1\\ApiLayers\\Explicit" /v "${layer}" /t REG_DWORD /d 0)
endif()
message("registered in ${PREFIX}: runtime ${runtime}, layer ${layer}")
