# contact_angle_scan, the program behind the contact-angle table of docs/validation.md,
# writes one CSV row a script can read: a short coarse run completes with every column filled, also
# with no profile ("-") and a wider pairwise cutoff, and a bad argument is rejected with the usage.
# -DSCAN=program
execute_process(COMMAND ${SCAN} 90 5 0.0005 OUTPUT_VARIABLE out RESULT_VARIABLE rc)
string(REGEX MATCH "^[^\n]*\n" header "${out}")
string(REGEX MATCH "\ncompleted,[^\n]*" row "${out}")
string(REGEX MATCHALL "," header_commas "${header}")
string(REGEX MATCHALL "," row_commas "${row}")
list(LENGTH header_commas header_count)
list(LENGTH row_commas row_count)
if(NOT rc EQUAL 0 OR NOT header MATCHES "^outcome,.*,target_deg,fit_deg," OR row STREQUAL "" OR NOT header_count EQUAL row_count
   OR NOT row MATCHES "^\ncompleted,[0-9]+,,\"\",90,[0-9.e+-]+,[0-9.e+-]+,")
  message(FATAL_ERROR "a completed run did not give one full row (${rc}):\n${out}")
endif()
execute_process(COMMAND ${SCAN} 190 8 0.01 RESULT_VARIABLE bad ERROR_VARIABLE usage)
if(NOT bad EQUAL 2 OR NOT usage MATCHES "usage")
  message(FATAL_ERROR "an angle beyond 180 degrees was not rejected with the usage (${bad})")
endif()
execute_process(COMMAND ${SCAN} 120 5 0.0005 - 5 OUTPUT_VARIABLE wide RESULT_VARIABLE rc_wide)
string(REGEX MATCH "\ncompleted,[^\n]*" wide_row "${wide}")
# "-" is no profile: the row's last field (profile_csv) stays empty.
if(NOT rc_wide EQUAL 0 OR NOT wide_row MATCHES "^\ncompleted,[0-9]+,,\"\",120,[0-9.e+-]+,.*,$")
  message(FATAL_ERROR "a run with H_pf = 5 dx and no profile did not complete (${rc_wide}):\n${wide}")
endif()
execute_process(COMMAND ${SCAN} 90 8 0.01 - 1 RESULT_VARIABLE bad_cutoff ERROR_VARIABLE cutoff_usage)
if(NOT bad_cutoff EQUAL 2 OR NOT cutoff_usage MATCHES "H_PF/dx >= 2")
  message(FATAL_ERROR "a pairwise cutoff of 1 dx was not rejected with the usage (${bad_cutoff})")
endif()
