# Restart: a run to T that checkpoints at T/2, restarted from that checkpoint,
# ends at T in the same state, bit for bit, as the run that went through: the fluid and the free
# bodies with their contact springs (both checkpoints at T compared, their provenance aside).
# -DPFSPH=program -DSCENE=scene.yaml -DDIR=scratch -DCOMPARE=scripts/compare_snapshots.py -DEND=T
file(REMOVE_RECURSE ${DIR})
set(common --end-time ${END} --snapshot-interval ${HALF} --checkpoint-interval ${HALF} -q)
execute_process(COMMAND ${PFSPH} run ${SCENE} ${common} -o ${DIR}/straight --checkpoint ${DIR}/straight.h5 RESULT_VARIABLE ran)
if(NOT ran EQUAL 0)
  message(FATAL_ERROR "the uninterrupted run failed (${ran})")
endif()
# straight.h5 holds the state at T, straight.h5.prev the one at T/2, which must hold open contacts.
execute_process(COMMAND /usr/bin/python3 -c
                        "import h5py,sys; w=h5py.File(sys.argv[1],'r')['walls']; sys.exit(0 if any(len(w[k]['spring']) for k in w if 'spring' in w[k]) else 1)"
                        ${DIR}/straight.h5.prev RESULT_VARIABLE springs)
if(NOT springs EQUAL 0)
  message(FATAL_ERROR "the checkpoint at T/2 holds no open contact spring: the scene tests less than it should")
endif()
execute_process(COMMAND ${PFSPH} run ${SCENE} ${common} -o ${DIR}/restarted --restart ${DIR}/straight.h5.prev
                        --checkpoint ${DIR}/restarted.h5 RESULT_VARIABLE ran)
if(NOT ran EQUAL 0)
  message(FATAL_ERROR "the restarted run failed (${ran})")
endif()
execute_process(COMMAND /usr/bin/python3 ${COMPARE} ${DIR}/straight.h5 ${DIR}/restarted.h5 --skip-attribute provenance
                RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "the restarted run ends in another state than the uninterrupted one")
endif()
