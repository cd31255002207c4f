#include "wall/tet_mesh.hpp"

#include <map>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

namespace wall {

Real TetMesh::volume() const {
  Real total = 0;
  for (const auto& e : elements) {
    const Vec3& x0 = nodes[static_cast<std::size_t>(e[0])];
    total += (nodes[static_cast<std::size_t>(e[1])] - x0).dot((nodes[static_cast<std::size_t>(e[2])] - x0).cross(nodes[static_cast<std::size_t>(e[3])] - x0)) / 6;
  }
  return total;
}

TetMesh boxTetMesh(const Vec3& lower, const Vec3& upper, const std::array<int, 3>& n) {
  if (n[0] < 1 || n[1] < 1 || n[2] < 1) throw std::invalid_argument("box tetrahedra: each count must be at least 1");
  if (!((upper - lower).minCoeff() > 0)) throw std::invalid_argument("box tetrahedra: the box is empty");
  TetMesh mesh;
  const auto node = [&](int i, int j, int k) { return (k * (n[1] + 1) + j) * (n[0] + 1) + i; };
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i)
        mesh.nodes.push_back(lower + (upper - lower).cwiseProduct(Vec3(Real(i) / n[0], Real(j) / n[1], Real(k) / n[2])));
  // Kuhn split: the six paths from corner 000 to 111 along the axes, one tetrahedron each.
  constexpr std::array<std::array<int, 3>, 6> orders{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (const auto& order : orders) {
          std::array<int, 3> at{i, j, k};
          std::array<int, 10> e{};
          e[0] = node(at[0], at[1], at[2]);
          for (int s = 0; s < 3; ++s) {
            ++at[static_cast<std::size_t>(order[static_cast<std::size_t>(s)])];
            e[static_cast<std::size_t>(s + 1)] = node(at[0], at[1], at[2]);
          }
          // Odd permutations of the axes give a negative volume: swap two corners.
          const Vec3 &x0 = mesh.nodes[static_cast<std::size_t>(e[0])], &x1 = mesh.nodes[static_cast<std::size_t>(e[1])],
                     &x2 = mesh.nodes[static_cast<std::size_t>(e[2])], &x3 = mesh.nodes[static_cast<std::size_t>(e[3])];
          if ((x1 - x0).dot((x2 - x0).cross(x3 - x0)) < 0) std::swap(e[1], e[2]);
          mesh.elements.push_back(e);
        }
  return mesh;
}

TetMesh quadraticTetMesh(const TetMesh& linear) {
  if (linear.quadratic) return linear;
  TetMesh mesh = linear;
  mesh.quadratic = true;
  std::map<std::pair<int, int>, int> midNode;
  for (auto& e : mesh.elements)
    for (std::size_t m = 0; m < kTetEdges.size(); ++m) {
      int a = e[static_cast<std::size_t>(kTetEdges[m][0])], b = e[static_cast<std::size_t>(kTetEdges[m][1])];
      const auto key = std::minmax(a, b);
      const auto [it, added] = midNode.try_emplace(key, static_cast<int>(mesh.nodes.size()));
      if (added) mesh.nodes.push_back(0.5 * (mesh.nodes[static_cast<std::size_t>(a)] + mesh.nodes[static_cast<std::size_t>(b)]));
      e[4 + m] = it->second;
    }
  return mesh;
}

}  // namespace wall
