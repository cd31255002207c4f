# pfsph_add_library(NAME SOURCES ...): the installed library pfsph_NAME with the alias and export name
# pfsph::NAME, its headers from include/ (build tree) or the install's include directory, C++20 and
# the project's warnings. The caller adds its links and installs it with the export set.
function(pfsph_add_library name)
  set(target pfsph_${name})
  add_library(${target} ${ARGN})
  add_library(pfsph::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  pfsph_project_options(${target})
endfunction()
