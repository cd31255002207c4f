# static_droplet_scan, the program behind two stability maps, reports a run that goes
# unstable as such instead of writing numbers: seed eq. 3 at density ratio 1000 blows up within a few
# steps (docs/validation.md, "Density ratio against density formulation"), and eq. 4 runs.
# -DSCAN=program
execute_process(COMMAND ${SCAN} 2 8 0.001 1000 eq3 1 4 OUTPUT_VARIABLE eq3 RESULT_VARIABLE rc3)
if(NOT rc3 EQUAL 0 OR NOT eq3 MATCHES "\nunstable,[^\n]*kinetic-energy blow-up")
  message(FATAL_ERROR "eq. 3 at density ratio 1000 was not reported unstable (${rc3}):\n${eq3}")
endif()
execute_process(COMMAND ${SCAN} 2 8 0.001 1000 eq4 1 4 OUTPUT_VARIABLE eq4 RESULT_VARIABLE rc4)
if(NOT rc4 EQUAL 0 OR NOT eq4 MATCHES "\ncompleted,[0-9.e+-]+,")
  message(FATAL_ERROR "eq. 4 at density ratio 1000 did not complete (${rc4}):\n${eq4}")
endif()
execute_process(COMMAND ${SCAN} 2 8 0.001 1000 eq5 1 4 RESULT_VARIABLE bad ERROR_VARIABLE usage)
if(NOT bad EQUAL 2 OR NOT usage MATCHES "usage")
  message(FATAL_ERROR "a bad argument was not rejected with the usage (${bad})")
endif()
# The optional drop radius (for the interior pressure against 1/R at one dx) must be positive.
execute_process(COMMAND ${SCAN} 2 8 0.001 0 eq4 1 4 continuity - 3 -1e-3 RESULT_VARIABLE badRadius ERROR_VARIABLE radiusMessage)
if(NOT badRadius EQUAL 2 OR NOT radiusMessage MATCHES "RADIUS > 0")
  message(FATAL_ERROR "a negative radius was not rejected (${badRadius}): ${radiusMessage}")
endif()
