#include "particle_clusters.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace pfsph_scene {

namespace {
struct CellHash {
  std::size_t operator()(const std::array<long long, 3>& c) const {
    return static_cast<std::size_t>(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL);
  }
};

std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];  // path halving
  return i;
}
}  // namespace

std::vector<std::size_t> largestCluster(std::span<const sph::Vec3> points, sph::Real link) {
  const std::size_t n = points.size();
  if (n == 0) return {};
  // Cells of side `link`: linked particles lie in the same or a neighbouring cell.
  std::unordered_map<std::array<long long, 3>, std::vector<std::size_t>, CellHash> cells;
  auto cellOf = [&](const sph::Vec3& x) {
    return std::array<long long, 3>{static_cast<long long>(std::floor(x.x() / link)), static_cast<long long>(std::floor(x.y() / link)),
                                    static_cast<long long>(std::floor(x.z() / link))};
  };
  for (std::size_t i = 0; i < n; ++i) cells[cellOf(points[i])].push_back(i);
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  const sph::Real link2 = link * link;
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = cellOf(points[i]);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (const std::size_t j : it->second) {
            if (j <= i || (points[i] - points[j]).squaredNorm() > link2) continue;
            const std::size_t a = findRoot(parent, i), b = findRoot(parent, j);
            if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the root is the lowest index
          }
        }
  }
  std::vector<std::size_t> size(n, 0);
  for (std::size_t i = 0; i < n; ++i) ++size[findRoot(parent, i)];
  const std::size_t best = static_cast<std::size_t>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<std::size_t> members;
  members.reserve(size[best]);
  for (std::size_t i = 0; i < n; ++i)
    if (findRoot(parent, i) == best) members.push_back(i);
  return members;
}

}  // namespace pfsph_scene
