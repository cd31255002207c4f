# libFuzzer harnesses (PFSPH_BUILD_FUZZERS, clang only; scripts/fuzz.sh builds and runs them). The
# top-level CMakeLists instruments all project code with -fsanitize=fuzzer-no-link,address,undefined;
# each harness links libFuzzer's main.
function(pfsph_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  pfsph_project_options(${name})
endfunction()

pfsph_add_fuzzer(fuzz_stl_parse stl_parse_fuzzer.cpp pfsph::wall)
pfsph_add_fuzzer(fuzz_wall_mesh wall_mesh_fuzzer.cpp pfsph::wall)
pfsph_add_fuzzer(fuzz_checkpoint_frame checkpoint_frame_fuzzer.cpp pfsph_io)
pfsph_add_fuzzer(fuzz_scene_parse scene_parse_fuzzer.cpp pfsph_scene)
