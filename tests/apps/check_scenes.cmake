# Every example scene in apps/scenes/ reads, builds and describes itself (`pfsph info`) without an
# error (the examples must stay runnable). -DPFSPH=program -DSCENES=directory
file(GLOB scenes ${SCENES}/*.yaml)
list(LENGTH scenes count)
if(count LESS 10)
  message(FATAL_ERROR "expected at least 10 example scenes in ${SCENES}, found ${count}")
endif()
foreach(scene ${scenes})
  execute_process(COMMAND ${PFSPH} info ${scene} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "pfsph info ${scene} failed (${status}):\n${out}${err}")
  endif()
  message(STATUS "${scene}: ok")
endforeach()
