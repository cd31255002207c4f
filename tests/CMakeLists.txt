find_package(GTest 1.12 REQUIRED)
include(GoogleTest)

# pfsph_add_test(NAME name LABEL label SOURCES ... [LIBS ...] [TIMEOUT seconds] [KNOWN_MISSES Suite.Test ...])
#   Labels: unit (fast, also run under the sanitizers), physics (default suite: validation cases
#   that take seconds), validation (long runs, `ctest -L validation`, not in the default suite).
#   KNOWN_MISSES: tests that miss their tolerance today, each listed in docs/validation.md ("Known
#   misses"); they run as expected failures (WILL_FAIL), so the label stays green while a miss is a
#   miss, and one that starts to pass (or is renamed away) shows as a failure to be looked at.
function(pfsph_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS;KNOWN_MISSES" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE pfsph::sph pfsph::wall GTest::gtest_main ${T_LIBS})
  target_include_directories(${T_NAME} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  pfsph_project_options(${T_NAME})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  # ctest runs one test per core (-j$(nproc)): one OpenMP thread each, or the threads of two tests
  # oversubscribe the cores and OpenMP's spin-waiting makes each 5-10x slower.
  set(exclude "")
  if(T_KNOWN_MISSES)
    list(JOIN T_KNOWN_MISSES ":" misses)
    set(exclude TEST_FILTER "-${misses}")
  endif()
  gtest_discover_tests(${T_NAME} ${exclude} PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT} ENVIRONMENT OMP_NUM_THREADS=1
                       DISCOVERY_TIMEOUT 60)
  foreach(miss IN LISTS T_KNOWN_MISSES)
    add_test(NAME ${miss} COMMAND ${T_NAME} --gtest_filter=${miss})
    set_tests_properties(${miss} PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT} ENVIRONMENT OMP_NUM_THREADS=1 WILL_FAIL TRUE)
  endforeach()
endfunction()

pfsph_add_test(NAME sph_unit_tests LABEL unit SOURCES
  sph/kernel_test.cpp
  sph/neighbour_search_test.cpp
  sph/equations_test.cpp
  sph/integrator_test.cpp
  sph/time_step_test.cpp
  sph/particles_test.cpp
  sph/vectorised_rows_test.cpp
  sph/wall_pressure_test.cpp
  sph/wall_crossing_test.cpp
  sph/conservation_test.cpp
  sph/pairwise_force_test.cpp
  sph/pair_force_law_test.cpp
  sph/continuum_surface_force_test.cpp
  sph/surface_tension_test.cpp
  sph/particle_shifting_test.cpp
  sph/solver_features_test.cpp
  sph/droplet_shape_test.cpp
  sph/mirrored_drop_test.cpp
  sph/multiphase_density_test.cpp
  sph/continuity_density_test.cpp
  sph/checkpoint_test.cpp
  sph/model_setup_test.cpp
  KNOWN_MISSES
    ContinuumSurfaceForce.CurvatureOfADiscIsOneOverItsRadius
    ContinuumSurfaceForce.RaisedSurfaceParticleIsPulledBack
)
pfsph_add_test(NAME wall_unit_tests LABEL unit SOURCES
  wall/primitives_test.cpp
  wall/stl_mesh_test.cpp
  wall/mesh_wall_test.cpp
  wall/wall_motion_test.cpp
  wall/face_loads_test.cpp
  wall/ridge_on_tube_test.cpp
  wall/rigid_body_test.cpp
  wall/elastic_body_test.cpp
)
target_compile_definitions(wall_unit_tests PRIVATE PFSPH_MESH_DIR="${PROJECT_SOURCE_DIR}/meshes")
pfsph_add_test(NAME physics_tests LABEL physics TIMEOUT 900 SOURCES
  validation/hydrostatic_test.cpp
  validation/hydrostatic_3d_test.cpp
  validation/poiseuille_test.cpp
  validation/static_droplet_reduced_test.cpp
  validation/flat_slab_reduced_test.cpp
  validation/sessile_drop_reduced_test.cpp
  validation/contact_line_balance_test.cpp
  wall/coupling_test.cpp
  wall/cantilever_test.cpp
  wall/leak_test.cpp
  wall/wettability_reduced_test.cpp
  validation/capillary_wave_reduced_test.cpp
  validation/shear_creep_test.cpp
  KNOWN_MISSES
    CapillaryWaveReduced.FollowsProsperettiAtThirtyTwoParticlesPerWavelength
    ShearCreep.CosineAtFourSpacingsFlowsAtEveryStress
    SessileDropReduced.NinetyDegreeWall
)
target_compile_definitions(physics_tests PRIVATE PFSPH_MESH_DIR="${PROJECT_SOURCE_DIR}/meshes")
# 3 h per test: the longest, the 30° cap at R0/dx = 16 with H_pf = 8 dx, takes 1.8 h on one core.
pfsph_add_test(NAME validation_tests LABEL validation TIMEOUT 10800 SOURCES
  validation/static_droplet_test.cpp
  validation/flat_slab_test.cpp
  validation/sessile_drop_test.cpp
  validation/floating_box_test.cpp
  validation/soft_plate_test.cpp
  wall/leak_scan_test.cpp
  wall/wettability_test.cpp
  validation/capillary_wave_test.cpp
  validation/shear_creep_3d_test.cpp
  KNOWN_MISSES
    ShearCreep3D.CosineAtFourSpacingsFlows
    CapillaryWave.FollowsProsperettiAtTwoResolutions
    EllipticDrop.RelaxesToACircleAtSixteenParticlesPerRadius
    StaticDroplet.FreeSurfaceOctantFollowsLaplace
    StaticDroplet.InteriorPressureAgainstCurvatureOverThreeRadii
    SessileDrop.ContactAnglesFollowYoungAtReducedResolution
    SessileDrop.HundredFiftyDegreeDropAtFullResolution
    SessileDrop.NinetyDegreeDropSettlesAlikeFromWiderAndNarrowerStarts
    PartWettability.DropsOnATwoSurfacePlateTakeEachSurfaceAngleReduced
)
target_compile_definitions(validation_tests PRIVATE PFSPH_MESH_DIR="${PROJECT_SOURCE_DIR}/meshes")
# The standing capillary wave's reference (Prosperetti 1981): the script checks its closed form
# against a direct solve of the linearised problem and an independent inversion.
add_test(NAME capillary_wave_reference_self_test
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/validation/capillary_wave.py --self-test)
set_tests_properties(capillary_wave_reference_self_test PROPERTIES LABELS unit TIMEOUT 120)
# docs/validation.md and docs/performance.md are what their scripts render from the data committed under
# docs/validation/data/ and docs/performance/data/ (no campaign, no measurement).
add_test(NAME docs_report_is_current COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/report_is_current.py
         scripts/validation/report.py docs/validation.md)
add_test(NAME docs_performance_report_is_current COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/report_is_current.py
         scripts/performance_report.py docs/performance.md)
set_tests_properties(docs_report_is_current docs_performance_report_is_current PROPERTIES LABELS unit TIMEOUT 60)
# The static-droplet points of the stability maps (scripts/validation/stability.py): one run per call.
add_executable(static_droplet_scan validation/static_droplet_scan.cpp)
target_link_libraries(static_droplet_scan PRIVATE pfsph::sph)
pfsph_project_options(static_droplet_scan)
add_test(NAME static_droplet_scan_reports_blow_up
         COMMAND ${CMAKE_COMMAND} -DSCAN=$<TARGET_FILE:static_droplet_scan> -P ${CMAKE_CURRENT_SOURCE_DIR}/validation/check_droplet_scan.cmake)
set_tests_properties(static_droplet_scan_reports_blow_up PROPERTIES LABELS unit TIMEOUT 120 ENVIRONMENT OMP_NUM_THREADS=1)
# The contact-angle points of the validation report (scripts/validation/static.py): one drop per call.
add_executable(contact_angle_scan validation/contact_angle_scan.cpp)
target_link_libraries(contact_angle_scan PRIVATE pfsph::sph pfsph::wall)
target_include_directories(contact_angle_scan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
pfsph_project_options(contact_angle_scan)
add_test(NAME contact_angle_scan_writes_a_row
         COMMAND ${CMAKE_COMMAND} -DSCAN=$<TARGET_FILE:contact_angle_scan> -P ${CMAKE_CURRENT_SOURCE_DIR}/validation/check_contact_angle_scan.cmake)
set_tests_properties(contact_angle_scan_writes_a_row PROPERTIES LABELS unit TIMEOUT 120 ENVIRONMENT OMP_NUM_THREADS=1)
# Research driver for the contact-angle cases (one drop per call, model switches on the command line).
add_executable(sessile_scan EXCLUDE_FROM_ALL validation/sessile_scan.cpp)
target_link_libraries(sessile_scan PRIVATE pfsph::sph pfsph::wall GTest::gtest)
target_compile_definitions(sessile_scan PRIVATE PFSPH_MESH_DIR="${PROJECT_SOURCE_DIR}/meshes")
target_include_directories(sessile_scan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
pfsph_project_options(sessile_scan)
if(PFSPH_BUILD_APPS)
  pfsph_add_test(NAME io_tests LABEL unit SOURCES io/snapshot_test.cpp io/checkpoint_file_test.cpp io/checkpoint_integrity_test.cpp
                 io/run_files_test.cpp
                 LIBS pfsph_io pfsph_run)
  pfsph_add_test(NAME scene_tests LABEL unit SOURCES apps/scene_file_test.cpp apps/particle_clusters_test.cpp LIBS pfsph_scene)
  target_compile_definitions(scene_tests PRIVATE PFSPH_MESH_DIR="${PROJECT_SOURCE_DIR}/meshes")
  # Whole scenes built from scene text and stepped, checked against the validation criteria.
  pfsph_add_test(NAME scene_physics_tests LABEL physics SOURCES apps/wall_face_impact_reduced_test.cpp LIBS pfsph_scene)
  target_compile_definitions(scene_physics_tests PRIVATE PFSPH_MESH_DIR="${PROJECT_SOURCE_DIR}/meshes"
                                                         PFSPH_SCENE_DIR="${PROJECT_SOURCE_DIR}/apps/scenes")
  pfsph_add_test(NAME scene_validation_tests LABEL validation TIMEOUT 3600 SOURCES apps/wall_face_impact_test.cpp LIBS pfsph_scene)
  target_compile_definitions(scene_validation_tests PRIVATE PFSPH_MESH_DIR="${PROJECT_SOURCE_DIR}/meshes"
                                                            PFSPH_SCENE_DIR="${PROJECT_SOURCE_DIR}/apps/scenes")
  # End-to-end checks of the pfsph program, each a CMake script in tests/apps/ given -D definitions.
  function(pfsph_add_program_test name label timeout script)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DPFSPH=$<TARGET_FILE:pfsph> ${ARGN}
                                  -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/${script})
    set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout} ENVIRONMENT OMP_NUM_THREADS=1)
  endfunction()
  set(scenes ${PROJECT_SOURCE_DIR}/apps/scenes)
  set(check_png -DCHECK=${PROJECT_SOURCE_DIR}/scripts/check_png.py)
  pfsph_add_program_test(pfsph_plot_series unit 120 check_plot.cmake ${check_png}
    -DCSV=${CMAKE_CURRENT_SOURCE_DIR}/apps/data/series_example.csv -DPNG=${CMAKE_CURRENT_BINARY_DIR}/series_example.png)
  pfsph_add_program_test(pfsph_figure_errors unit 120 check_figure_errors.cmake
    -DCSV=${CMAKE_CURRENT_SOURCE_DIR}/apps/data/series_example.csv -DSCENE=${scenes}/static_droplet.yaml -DNAME=static_droplet
    -DDIR=${CMAKE_CURRENT_BINARY_DIR}/figure_errors)
  pfsph_add_program_test(pfsph_render_impact unit 300 check_render.cmake ${check_png}
    -DSCENE=${scenes}/impact_on_tube.yaml -DNAME=impact_on_tube -DDIR=${CMAKE_CURRENT_BINARY_DIR}/render_impact)
  pfsph_add_program_test(pfsph_wait_policy unit 120 check_wait_policy.cmake)
  pfsph_add_program_test(pfsph_example_scenes unit 300 check_scenes.cmake -DSCENES=${scenes})
  # The demo's impact on the tube, run to its end, needs no guard bounce.
  pfsph_add_program_test(pfsph_demo_without_guard physics 600 check_guard.cmake -DSCENE=${scenes}/impact_on_tube.yaml
    -DDIR=${CMAKE_CURRENT_BINARY_DIR}/demo_without_guard)
  # Every example scene run to its end (label validation: the soft plate and the scenes in air take
  # longest, more than ten minutes each on one core).
  pfsph_add_program_test(pfsph_examples_without_guard validation 10800 check_guard.cmake -DSCENES=${scenes}
    -DDIR=${CMAKE_CURRENT_BINARY_DIR}/examples_without_guard)
  pfsph_add_program_test(pfsph_outputs_spare_inputs unit 120 check_outputs.cmake -DSCENE=${scenes}/static_droplet.yaml
    -DNAME=static_droplet -DDIR=${CMAKE_CURRENT_BINARY_DIR}/outputs_spare_inputs)
  pfsph_add_program_test(pfsph_run_limits unit 120 check_run_limits.cmake -DSCENE=${scenes}/static_droplet.yaml
    -DDIR=${CMAKE_CURRENT_BINARY_DIR}/run_limits)
  pfsph_add_program_test(pfsph_end_state_kept unit 120 check_end_state.cmake -DSCENE=${scenes}/static_droplet.yaml
    -DNAME=static_droplet -DDIR=${CMAKE_CURRENT_BINARY_DIR}/end_state)
  pfsph_add_program_test(pfsph_restart_refuses_other_scenes unit 120 check_restart_refusals.cmake -DSCENE=${scenes}/static_droplet.yaml
    -DOTHER=${scenes}/impact_on_tube.yaml -DDIR=${CMAKE_CURRENT_BINARY_DIR}/restart_refusals)
  # A full disk at each write call of a short run in turn (an LD_PRELOAD shim fails the call).
  add_library(failing_writes MODULE support/failing_writes.c)
  target_link_libraries(failing_writes PRIVATE ${CMAKE_DL_LIBS})
  add_test(NAME pfsph_full_disk COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/apps/full_disk_every_write.py
           $<TARGET_FILE:pfsph> $<TARGET_FILE:failing_writes> ${scenes}/static_droplet.yaml static_droplet
           ${CMAKE_CURRENT_BINARY_DIR}/full_disk)
  set_tests_properties(pfsph_full_disk PROPERTIES LABELS unit TIMEOUT 300)
  # Release only (label physics): under the sanitizers the two runs take minutes.
  pfsph_add_program_test(pfsph_determinism_threads physics 600 check_determinism.cmake
    -DSCENE=${scenes}/impact_on_tube.yaml -DNAME=impact_on_tube -DDIR=${CMAKE_CURRENT_BINARY_DIR}/determinism
    -DCOMPARE=${PROJECT_SOURCE_DIR}/scripts/compare_snapshots.py)
  set_tests_properties(pfsph_determinism_threads PROPERTIES PROCESSORS 2)  # its second run uses 2 threads
  # Water with surface tension falling on a free block that rests on the tank floor: fluid, body and
  # open contact springs, every kind of restart state.
  pfsph_add_program_test(pfsph_restart_bit_identical unit 300 check_restart.cmake
    -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/apps/data/block_in_tank.yaml -DDIR=${CMAKE_CURRENT_BINARY_DIR}/restart -DEND=2.0e-3 -DHALF=1.0e-3
    -DCOMPARE=${PROJECT_SOURCE_DIR}/scripts/compare_snapshots.py)
  # The memory estimate a run is checked against, within 30 % of its peak resident memory across the
  # smoothing and cutoff ratios (label memory: release only, a sanitizer's shadow memory is no measure).
  add_test(NAME pfsph_memory_estimate COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/apps/memory_estimate.py
           $<TARGET_FILE:pfsph> ${PROJECT_SOURCE_DIR}/meshes/flat_plate.stl ${CMAKE_CURRENT_BINARY_DIR}/memory_estimate)
  set_tests_properties(pfsph_memory_estimate PROPERTIES LABELS memory TIMEOUT 600)
  # Stopped by SIGINT at random steps and restarted: bit for bit as the run that went through. The
  # block in the tank (free body, contact springs) and the impact on the tube (STL wall, PF-SPH,
  # symmetry planes: mirror images in the lists).
  set(restart_check ${CMAKE_CURRENT_SOURCE_DIR}/apps/restart_after_interrupt.py)
  add_test(NAME pfsph_restart_after_interrupt COMMAND /usr/bin/python3 ${restart_check} $<TARGET_FILE:pfsph>
           ${CMAKE_CURRENT_SOURCE_DIR}/apps/data/block_in_tank.yaml ${PROJECT_SOURCE_DIR}/scripts/compare_snapshots.py
           ${CMAKE_CURRENT_BINARY_DIR}/restart_after_interrupt 2.0e-3 2.0e-4 3)
  set_tests_properties(pfsph_restart_after_interrupt PROPERTIES LABELS unit TIMEOUT 300)
  add_test(NAME pfsph_restart_after_interrupt_impact COMMAND /usr/bin/python3 ${restart_check} $<TARGET_FILE:pfsph>
           ${scenes}/impact_on_tube.yaml ${PROJECT_SOURCE_DIR}/scripts/compare_snapshots.py
           ${CMAKE_CURRENT_BINARY_DIR}/restart_after_interrupt_impact 1.0e-3 2.0e-4 3)
  set_tests_properties(pfsph_restart_after_interrupt_impact PROPERTIES LABELS physics TIMEOUT 300)
  # The spreading case (scripts/validation/spreading.py) reduced to R/dx = 8 and two walls:
  # alpha falls from 30 to 150 deg and is 0.5 +- 0.15 at 30 deg (full case: R/dx >= 20, five walls, 0.1).
  add_test(NAME validation_spreading_reduced
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/validation/spreading.py --resolutions 8 --angles 30 150
                   --check 0.15 --no-plots --out ${CMAKE_CURRENT_BINARY_DIR}/validation_spreading)
  set_tests_properties(validation_spreading_reduced PROPERTIES LABELS physics TIMEOUT 300
                       ENVIRONMENT "PFSPH=$<TARGET_FILE:pfsph>;OMP_NUM_THREADS=1" PROCESSORS 2)
  # The low-We impact (scripts/validation/impact.py) reduced to one We (20) at R/dx = 8: beta_max
  # in the Pasandideh-Fard-Laan band widened by 25 % (full case: R/dx 8 and 10, three We, 15 %), the drop
  # rebounds from the 160 deg wall and stays on the 120 deg one. (At R/dx = 6 the 160 deg drop has not
  # left the wall by 3.5 tau.)
  add_test(NAME validation_impact_reduced
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/validation/impact.py --resolutions 8 --weber 20
                   --angles 120 160 --check 0.25 --no-plots --out ${CMAKE_CURRENT_BINARY_DIR}/validation_impact)
  set_tests_properties(validation_impact_reduced PROPERTIES LABELS physics TIMEOUT 300
                       ENVIRONMENT "PFSPH=$<TARGET_FILE:pfsph>;OMP_NUM_THREADS=1" PROCESSORS 2)
  # The crown on a wet wall (scripts/validation/crown.py) reduced to R/dx = 8, both films: a crown
  # stands on each and C(0.2)/C(0.4) is within 15 % of 2^(1/4) (full case: R/dx = 20, 10 %). The
  # exponent n misses 0.5 at every resolution (docs/validation.md, section 3): it is asserted by the
  # validation-labelled test below (n within 0.5 +- 0.1), on the same runs, which fails on the thin film
  # (R/dx = 8: n = 0.30 at H/D = 0.2; 0.42 at 0.4 is inside).
  add_test(NAME validation_crown_reduced
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/validation/crown.py --resolutions 8 --films 0.2 0.4
                   --jobs 2 --threads 1 --check-scaling 0.15 --no-plots --out ${CMAKE_CURRENT_BINARY_DIR}/validation_crown)
  set_tests_properties(validation_crown_reduced PROPERTIES LABELS physics TIMEOUT 1200 RESOURCE_LOCK validation_crown
                       ENVIRONMENT "PFSPH=$<TARGET_FILE:pfsph>;OMP_NUM_THREADS=1" PROCESSORS 2)
  add_test(NAME validation_crown_exponent_reduced
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/validation/crown.py --resolutions 8 --films 0.2 0.4
                   --jobs 2 --threads 1 --check-exponent 0.1 --no-plots --out ${CMAKE_CURRENT_BINARY_DIR}/validation_crown)
  # A known miss (docs/validation.md, "Known misses"): an expected failure.
  set_tests_properties(validation_crown_exponent_reduced PROPERTIES LABELS validation TIMEOUT 1200 RESOURCE_LOCK validation_crown
                       ENVIRONMENT "PFSPH=$<TARGET_FILE:pfsph>;OMP_NUM_THREADS=1" PROCESSORS 2 WILL_FAIL TRUE)
  # Crafted bad inputs (tests/reliability/corpus, written by make_corpus.py), one test each.
  pfsph_add_test(NAME reliability_tests LABEL unit SOURCES
    reliability/allocation_probe.cpp
    reliability/stl_corpus_test.cpp
    reliability/scene_corpus_test.cpp
    reliability/checkpoint_corpus_test.cpp
    reliability/seed_replay_test.cpp
    LIBS pfsph_scene pfsph_io)
  target_compile_definitions(reliability_tests PRIVATE PFSPH_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reliability/corpus"
                                                       PFSPH_FUZZ_SEED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds")
endif()

# An outside CMake project finds the installed package and links pfsph::sph.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DPFSPH_BUILD_DIR=${CMAKE_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 600)
