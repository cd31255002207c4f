# pfsph runs with a short OpenMP barrier spin (GOMP_SPINCOUNT=1000) unless the user chose a wait policy
# or a spin count (docs/performance.md, "Two threads on a loaded machine"); what the user gives is kept.
# -DPFSPH=program
function(bench_wait_policy expected)  # ARGN: the environment changes for the run
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${ARGN}
                          ${PFSPH} bench --scene droplet_free_R10 --steps 1 --warmup 0 --no-passes
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "pfsph bench failed (${status}): ${err}")
  endif()
  if(NOT out MATCHES "wait_policy=${expected}[ \n]")
    message(FATAL_ERROR "expected wait_policy=${expected} with '${ARGN}', got: ${out}")
  endif()
endfunction()
bench_wait_policy(spin1000 --unset=OMP_WAIT_POLICY --unset=GOMP_SPINCOUNT)
bench_wait_policy(active --unset=GOMP_SPINCOUNT OMP_WAIT_POLICY=active)
bench_wait_policy(spin5 --unset=OMP_WAIT_POLICY GOMP_SPINCOUNT=5)
