# `pfsph run` on a small scene, then `pfsph render` on its snapshots, gives pictures that are not
# blank frames (issue #5). -DPFSPH=program -DSCENE=scene.yaml -DNAME=scene name -DDIR=output
# directory -DCHECK=scripts/check_png.py
file(REMOVE_RECURSE ${DIR})
execute_process(COMMAND ${PFSPH} run ${SCENE} --end-time 2e-5 --snapshot-interval 1e-5 -o ${DIR} -q RESULT_VARIABLE ran)
if(NOT ran EQUAL 0)
  message(FATAL_ERROR "pfsph run failed (${ran})")
endif()
execute_process(COMMAND ${PFSPH} render ${DIR}/${NAME}.h5 RESULT_VARIABLE rendered)
if(NOT rendered EQUAL 0)
  message(FATAL_ERROR "pfsph render failed (${rendered})")
endif()
foreach(picture ${NAME}_0000.png ${NAME}_sequence.png)
  execute_process(COMMAND /usr/bin/python3 ${CHECK} ${DIR}/pictures/${picture} 0.02 RESULT_VARIABLE checked)
  if(NOT checked EQUAL 0)
    message(FATAL_ERROR "${DIR}/pictures/${picture} is missing or a blank frame")
  endif()
endforeach()
