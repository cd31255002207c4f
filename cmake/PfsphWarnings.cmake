# pfsph_project_options(target): warnings (as errors) and tuning for project code only.
# Dependencies come in as SYSTEM includes through their imported targets, so their warnings stay quiet.
function(pfsph_project_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(PFSPH_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(PFSPH_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
endfunction()
