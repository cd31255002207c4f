# The geometry the fluid and the walls both use: the lattice, the domain, the cell grid and the
# neighbour lists. libwall needs this and the header-only coupling interface, nothing of the fluid.
pfsph_add_library(geometry
  src/cell_grid.cpp
  src/neighbour_list.cpp
  src/neighbour_scan_avx2.cpp
  src/lattice.cpp
)
target_link_libraries(pfsph_geometry PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

# libsph: the fluid. Knows nothing of CGAL or files; talks to walls through sph/wall_coupling.hpp.
pfsph_add_library(sph
  src/kernels.cpp
  src/material.cpp
  src/particles.cpp
  src/density_summation.cpp
  src/density_continuity.cpp
  src/wall_boundary_adami.cpp
  src/wall_crossing.cpp
  src/free_surface.cpp
  src/momentum_equation.cpp
  src/fluid_rows_avx2.cpp
  src/time_step.cpp
  src/solver.cpp
  src/model_setup.cpp
  src/diagnostics.cpp
  src/pair_force_law.cpp
  src/pairwise_force.cpp
  src/pairwise_calibration.cpp
  src/surface_tension.cpp
  src/particle_shifting.cpp
  src/continuum_surface_force.cpp
  src/virial.cpp
  src/pairwise_energy.cpp
  src/droplet_shape.cpp
)
target_link_libraries(pfsph_sph PUBLIC pfsph::geometry Eigen3::Eigen OpenMP::OpenMP_CXX)
# The force pass's AVX2 row sums: only this file is built for AVX2 + FMA, and the library enters it
# only on a processor that has both (sph::simd::fluidRowsAvailable), so the build runs on any x86-64.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set_source_files_properties(src/fluid_rows_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  # The list build's distance tests: AVX2 without FMA, so that they round as the scalar scan does.
  set_source_files_properties(src/neighbour_scan_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
endif()

install(TARGETS pfsph_geometry pfsph_sph EXPORT pfsphTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/sph DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
