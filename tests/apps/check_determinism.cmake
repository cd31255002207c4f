# Determinism: a scene run twice, with 1 and with 2 OpenMP threads, gives bit-identical
# snapshots. -DPFSPH=program -DSCENE=scene.yaml -DNAME=scene name -DDIR=scratch -DCOMPARE=scripts/compare_snapshots.py
file(REMOVE_RECURSE ${DIR})
foreach(threads 1 2)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=${threads}
                          ${PFSPH} run ${SCENE} --end-time 4e-4 --snapshot-interval 1e-4 -o ${DIR}/threads_${threads} -q
                  RESULT_VARIABLE ran)
  if(NOT ran EQUAL 0)
    message(FATAL_ERROR "pfsph run with ${threads} threads failed (${ran})")
  endif()
endforeach()
execute_process(COMMAND /usr/bin/python3 ${COMPARE} ${DIR}/threads_1/${NAME}.h5 ${DIR}/threads_2/${NAME}.h5 RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "runs with 1 and 2 threads differ")
endif()
