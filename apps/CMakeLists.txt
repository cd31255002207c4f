find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

# Output library: HDF5 snapshots with an XDMF index (files stay out of libsph).
add_library(pfsph_io io/src/snapshot_writer.cpp)
target_include_directories(pfsph_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io/include)
target_link_libraries(pfsph_io PUBLIC pfsph::sph PRIVATE hdf5::hdf5)
pfsph_project_options(pfsph_io)

add_executable(pfsph pfsph/main.cpp pfsph/dam_break_scene.cpp pfsph/run_loop.cpp)
target_link_libraries(pfsph PRIVATE pfsph::sph pfsph::wall pfsph_io CLI11::CLI11 fmt::fmt)
pfsph_project_options(pfsph)
install(TARGETS pfsph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
