#include "sph/neighbor_list.hpp"

namespace sph {

void NeighborList::build(const CellGrid& grid, std::span<const Vec3> targets, std::span<const Vec3> queries,
                         bool excludeSelf, Real nearRadius) {
  const Index n = static_cast<Index>(queries.size());
  const bool split = nearRadius > 0 && nearRadius < grid.radius();
  const Real near2 = nearRadius * nearRadius;
  offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  if (split) nearCount.assign(static_cast<std::size_t>(n), 0);
  else nearCount.clear();
  // Two passes, count then fill, each query on its own: the list is written once, in place, so a
  // rebuild needs no second copy of it (a per-thread buffer concatenated afterwards held every list
  // twice at its peak), and the rows do not depend on the thread count or the schedule.
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Index count = 0, nearPart = 0;
    grid.forEachNeighbour(queries[i], targets, [&](Index j, const Vec3& d) {
      if (excludeSelf && j == i) return;
      ++count;
      if (split && d.squaredNorm() < near2) ++nearPart;
    });
    offsets[i + 1] = count;
    if (split) nearCount[i] = nearPart;
  }
  for (Index i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
  const auto total = static_cast<std::size_t>(offsets[n]);
  if (total > indices.capacity()) indices = decltype(indices)();  // free the old list before the new one
  indices.resize(total);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Index nearAt = offsets[i], farAt = offsets[i] + (split ? nearCount[i] : 0);
    grid.forEachNeighbour(queries[i], targets, [&](Index j, const Vec3& d) {
      if (excludeSelf && j == i) return;
      if (!split || d.squaredNorm() < near2) indices[static_cast<std::size_t>(nearAt++)] = j;
      else indices[static_cast<std::size_t>(farAt++)] = j;
    });
  }
}

}  // namespace sph
