// libFuzzer harness: STL parsing followed by the CGAL repair path (wall::WallMesh) and one distance and
// inside query. Slow per input, so it runs with small inputs; outcomes other than a mesh, an StlError
// or a MeshError are findings.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "wall/stl_file.hpp"
#include "wall/wall_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const wall::TriangleSoup soup = wall::parseStl(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.stl");
    const wall::WallMesh mesh(soup, {}, "fuzz.stl");
    const auto box = mesh.bounds();
    const wall::Vec3 probe = box.center() + 0.1 * box.sizes();
    (void)mesh.nearest(probe);
    if (mesh.isClosed()) (void)mesh.inside(probe);
  } catch (const wall::StlError&) {
  } catch (const wall::MeshError&) {
  }
  return 0;
}
