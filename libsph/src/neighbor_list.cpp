#include "sph/neighbor_list.hpp"

namespace sph {

void NeighborList::build(const CellGrid& grid, std::span<const Vec3> targets, std::span<const Vec3> queries,
                         bool excludeSelf) {
  const Index n = static_cast<Index>(queries.size());
  offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  // Two passes (count, then fill) keep the list independent of the thread schedule.
#pragma omp parallel for schedule(dynamic, 256)
  for (Index i = 0; i < n; ++i) {
    Index count = 0;
    grid.forEachNeighbour(queries[i], targets, [&](Index j, const Vec3&) { count += !(excludeSelf && j == i); });
    offsets[i + 1] = count;
  }
  for (Index i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
  indices.resize(static_cast<std::size_t>(offsets[n]));
#pragma omp parallel for schedule(dynamic, 256)
  for (Index i = 0; i < n; ++i) {
    Index k = offsets[i];
    grid.forEachNeighbour(queries[i], targets, [&](Index j, const Vec3&) {
      if (!(excludeSelf && j == i)) indices[k++] = j;
    });
  }
}

}  // namespace sph
