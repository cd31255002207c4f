# libwall: walls as particles, implementing sph::WallCoupling. CGAL (STL repair, distance and inside
# queries) is private to this library and appears in no public header.
pfsph_add_library(wall
  src/particle_wall.cpp
  src/primitives.cpp
  src/stl_file.cpp
  src/stl_parse.cpp
  src/wall_mesh.cpp
  src/mesh_wall.cpp
  src/wall_motion.cpp
  src/face_loads.cpp
  src/mass_properties.cpp
  src/rigid_body.cpp
  src/dem_contact.cpp
  src/rigid_body_system.cpp
  src/rigid_body_system_state.cpp
  src/tet_mesh.cpp
  src/elastic_body.cpp
  src/deformable_body_system.cpp
  src/tet_mesher.cpp
)
# The fluid's geometry and the coupling interface (header-only), not the fluid model.
target_link_libraries(pfsph_wall PUBLIC pfsph::geometry PRIVATE CGAL::CGAL)

install(TARGETS pfsph_wall EXPORT pfsphTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/wall DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
