# `pfsph plot` and `pfsph render` refuse what they cannot draw with one line naming the file and the
# fault, exit code 1, and no Python traceback: a device (/dev/zero would be read until memory runs
# out), a missing file, the wrong kind of file, a series with a garbled row, a truncated HDF5 file.
# -DPFSPH=program -DCSV=a good series CSV -DSCENE=scene.yaml -DNAME=its name -DDIR=work directory
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
file(WRITE ${DIR}/garbled.csv "# pfsph\ntime_s,kinetic_energy_J\n1.0,abc\n")
# The first 2,000 bytes of a snapshot file: the HDF5 signature, then nothing. And the run's index
# copied without the folder of snapshot files it links to.
execute_process(COMMAND ${PFSPH} run ${SCENE} --end-time 1e-5 --output ${DIR}/run --quiet RESULT_VARIABLE ran)
if(NOT ran EQUAL 0)
  message(FATAL_ERROR "the run that makes a snapshot file failed (${ran})")
endif()
execute_process(COMMAND /usr/bin/python3 -c "import sys; open(sys.argv[2], 'wb').write(open(sys.argv[1], 'rb').read()[:2000])"
                        ${DIR}/run/${NAME}_snapshots/step_00000000.h5 ${DIR}/truncated.h5)
file(COPY ${DIR}/run/${NAME}.h5 DESTINATION ${DIR}/index_alone)
function(expect_one_line what file pattern)
  execute_process(COMMAND ${PFSPH} ${what} ${file} ${DIR}/picture RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(STRIP "${err}" err)
  if(NOT code EQUAL 1)
    message(FATAL_ERROR "pfsph ${what} ${file}: exit ${code}, not 1:\n${out}\n${err}")
  endif()
  if(err MATCHES "\n" OR err MATCHES "Traceback" OR NOT err MATCHES "^pfsph ${what}: error: .*${pattern}")
    message(FATAL_ERROR "pfsph ${what} ${file}: expected one line 'pfsph ${what}: error: ... ${pattern}', got:\n${err}")
  endif()
endfunction()
expect_one_line(plot /dev/zero "/dev/zero: not a regular file")
expect_one_line(plot ${DIR}/missing.csv "missing\\.csv: no such file")
expect_one_line(plot ${DIR}/truncated.h5 "not a pfsph time series")
expect_one_line(plot ${DIR}/garbled.csv "garbled\\.csv: not a readable pfsph time series")
expect_one_line(render /dev/zero "/dev/zero: not a regular file")
expect_one_line(render ${CSV} "not an HDF5 file")
expect_one_line(render ${DIR}/truncated.h5 "truncated\\.h5: not a readable pfsph snapshot file")
expect_one_line(render ${DIR}/index_alone/${NAME}.h5 "snapshot step_00000000 is missing: ${NAME}_snapshots/step_00000000\\.h5 is not beside the index")
