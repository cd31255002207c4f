find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)

# Output library: HDF5 snapshots with an XDMF index (files stay out of libsph).
add_library(pfsph_io io/src/snapshot_writer.cpp io/src/checkpoint_file.cpp io/src/checkpoint_frame.cpp io/src/run_files.cpp io/src/durable_file.cpp io/src/memory_file.cpp)
target_include_directories(pfsph_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io/include)
target_link_libraries(pfsph_io PUBLIC pfsph::sph PRIVATE hdf5::hdf5)
pfsph_project_options(pfsph_io)

# Scene files (YAML): reading, checking, building the solver and its walls, the info report.
add_library(pfsph_scene scene/scene_file.cpp scene/scene_limits.cpp scene/scene_memory.cpp scene/scene_builder.cpp scene/scene_walls.cpp scene/scene_seeding.cpp scene/scene_model.cpp scene/scene_bodies.cpp scene/motion_kinds.cpp scene/scene_info.cpp scene/run_series.cpp scene/particle_clusters.cpp)
target_include_directories(pfsph_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scene)
target_link_libraries(pfsph_scene PUBLIC pfsph::sph pfsph::wall fmt::fmt PRIVATE yaml-cpp)
pfsph_project_options(pfsph_scene)
# Provenance: the git commit the program was built from goes into every time series, read at each
# build (cmake/write_git_version.cmake), not once at configure time.
set(PFSPH_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/pfsph_version.hpp)
add_custom_target(pfsph_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${PFSPH_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/write_git_version.cmake
  BYPRODUCTS ${PFSPH_VERSION_HEADER}
  COMMENT "pfsph: the commit of this build")
add_dependencies(pfsph_scene pfsph_version)
target_include_directories(pfsph_scene PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The run loop (progress, snapshots, checkpoints, signals), shared by the program and its tests.
add_library(pfsph_run pfsph/run_loop.cpp)
target_include_directories(pfsph_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/pfsph)
target_link_libraries(pfsph_run PUBLIC pfsph::sph pfsph_io PRIVATE fmt::fmt)
pfsph_project_options(pfsph_run)

add_executable(pfsph pfsph/main.cpp pfsph/bench.cpp pfsph/dam_break_scene.cpp pfsph/python_figure.cpp pfsph/face_output.cpp pfsph/omp_wait_policy.cpp)
target_link_libraries(pfsph PRIVATE pfsph::sph pfsph::wall pfsph_io pfsph_scene pfsph_run CLI11::CLI11 fmt::fmt)
target_compile_definitions(pfsph PRIVATE PFSPH_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/scripts")
pfsph_project_options(pfsph)
install(TARGETS pfsph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
