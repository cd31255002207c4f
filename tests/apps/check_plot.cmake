# `pfsph plot` on a series CSV gives a PNG that is not a blank frame.
# -DPFSPH=program -DCSV=input -DPNG=output -DCHECK=scripts/check_png.py
file(REMOVE ${PNG})
execute_process(COMMAND ${PFSPH} plot ${CSV} ${PNG} RESULT_VARIABLE plotted)
if(NOT plotted EQUAL 0)
  message(FATAL_ERROR "pfsph plot failed (${plotted})")
endif()
if(NOT EXISTS ${PNG})
  message(FATAL_ERROR "pfsph plot wrote no ${PNG}")
endif()
execute_process(COMMAND /usr/bin/python3 ${CHECK} ${PNG} 0.02 RESULT_VARIABLE checked)
if(NOT checked EQUAL 0)
  message(FATAL_ERROR "${PNG} is a blank frame")
endif()
