// Mesh_3 on a closed Surface_mesh with its sharp edges as features (CGAL 5.5's
// Polyhedral_mesh_domain_with_features_3 over Surface_mesh), then the cells of the complex as
// tetrahedra with positive volume. Meshing is sequential and without perturbation or exudation
// passes, so a scene meshes the same way on every run.
#include "wall/tet_mesher.hpp"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

namespace wall {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
using Domain = CGAL::Polyhedral_mesh_domain_with_features_3<K, Surface>;
using Triangulation = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using Complex = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation, Domain::Corner_index, Domain::Curve_index>;
using Criteria = CGAL::Mesh_criteria_3<Triangulation>;
}  // namespace

TetMesh tetMeshOf(const WallMesh& part, const TetMeshOptions& options) {
  if (!(options.size > 0) || !std::isfinite(options.size))
    throw std::invalid_argument("tetrahedral mesh of '" + part.name() + "': the element size must be positive");
  if (!part.isClosed())
    throw MeshError("tetrahedral mesh of '" + part.name() + "': the part is open; only a closed part bounds a solid");
  // The repaired soup, its shared vertices merged again (they are exact copies), as a Surface_mesh.
  const TriangleSoup soup = part.toSoup();
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> polygons;
  std::map<std::array<double, 3>, std::size_t> index;
  const auto vertex = [&](const Vec3& v) {
    const auto [it, added] = index.try_emplace({v.x(), v.y(), v.z()}, points.size());
    if (added) points.emplace_back(v.x(), v.y(), v.z());
    return it->second;
  };
  for (const auto& t : soup.triangles) polygons.push_back({vertex(soup.vertices[t[0]]), vertex(soup.vertices[t[1]]), vertex(soup.vertices[t[2]])});
  Surface surface;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, surface);
  Domain domain(surface);
  domain.detect_features(options.featureAngle);
  namespace params = CGAL::parameters;
  const Criteria criteria(params::edge_size = options.size, params::facet_angle = 25, params::facet_size = options.size,
                          params::facet_distance = 0.1 * options.size, params::cell_radius_edge_ratio = 3,
                          params::cell_size = options.size);
  const Complex complex = CGAL::make_mesh_3<Complex>(domain, criteria, params::no_perturb(), params::exude(params::time_limit = 0, params::sliver_bound = 0));

  TetMesh mesh;
  const Real flat = std::pow(options.size, 3) / (6 * std::numbers::sqrt2);  // a regular tetrahedron's volume
  std::map<Triangulation::Vertex_handle, int> node;
  for (auto cell = complex.cells_in_complex_begin(); cell != complex.cells_in_complex_end(); ++cell) {
    std::array<int, 10> e{};
    for (int c = 0; c < 4; ++c) {
      const auto v = cell->vertex(c);
      const auto [it, added] = node.try_emplace(v, static_cast<int>(mesh.nodes.size()));
      if (added) {
        const auto& p = v->point().point();
        mesh.nodes.emplace_back(p.x(), p.y(), p.z());
      }
      e[static_cast<std::size_t>(c)] = it->second;
    }
    const auto at = [&](int c) { return mesh.nodes[static_cast<std::size_t>(e[static_cast<std::size_t>(c)])]; };
    const Real volume = (at(1) - at(0)).dot((at(2) - at(0)).cross(at(3) - at(0))) / 6;
    // Four points of one flat face of the part can form a cell of the complex with no volume (to
    // round-off); it carries no mass and no stiffness, so it is left out.
    if (std::abs(volume) <= 1e-9 * flat) continue;
    if (volume < 0) std::swap(e[1], e[2]);
    mesh.elements.push_back(e);
  }
  if (mesh.elements.empty())
    throw MeshError("tetrahedral mesh of '" + part.name() + "': no elements (the element size " + std::to_string(options.size) +
                    " m may exceed the part)");
  return options.quadratic ? quadraticTetMesh(mesh) : mesh;
}

std::vector<std::size_t> nodesOnSurface(const TetMesh& mesh, const WallMesh& part, int surface, Real tolerance) {
  std::vector<std::size_t> on;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const auto near = part.nearest(mesh.nodes[i]);
    if (near.distance <= tolerance && near.surface == surface) on.push_back(i);
  }
  return on;
}

}  // namespace wall
