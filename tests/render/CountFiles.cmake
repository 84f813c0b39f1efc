# Fails unless DIR holds exactly COUNT files matching GLOB (e.g. frame_*.png).
file(GLOB found "${DIR}/${GLOB}")
list(LENGTH found n)
if(NOT n EQUAL COUNT)
  message(FATAL_ERROR "expected ${COUNT} files ${DIR}/${GLOB}, found ${n}: ${found}")
endif()
