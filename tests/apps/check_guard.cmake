# The walls (their pressure and their faces' repulsion), not the no-penetration guard, keep the liquid
# out of the parts: a whole run of an example scene ends with "0 put back out of a wall"
# (sph/wall_crossing.hpp counts the guard's bounces; it stays as a counted safety net). -DPFSPH=program -DSCENE=scene.yaml -DDIR=output directory
file(REMOVE_RECURSE ${DIR})
execute_process(COMMAND ${PFSPH} run ${SCENE} -o ${DIR} --snapshot-interval 1 RESULT_VARIABLE ran OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT ran EQUAL 0)
  message(FATAL_ERROR "pfsph run ${SCENE} failed (${ran}):\n${out}${err}")
endif()
string(REGEX MATCH "([0-9]+) put back out of a wall" found "${out}")
if(NOT found)
  message(FATAL_ERROR "pfsph run printed no guard count:\n${out}")
endif()
if(NOT CMAKE_MATCH_1 EQUAL 0)
  message(FATAL_ERROR "${SCENE}: the guard put ${CMAKE_MATCH_1} particles back out of a wall")
endif()
message(STATUS "${SCENE}: the guard did not fire")
