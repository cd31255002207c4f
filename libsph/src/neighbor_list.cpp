#include "sph/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>

namespace sph {

void NeighborList::build(const CellGrid& grid, std::span<const Vec3> targets, std::span<const Vec3> queries,
                         bool excludeSelf) {
  const Index n = static_cast<Index>(queries.size());
  offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  // One pass: each thread fills its own buffer for a contiguous block of queries (static
  // schedule), then the blocks are concatenated in order, so the list does not depend on the
  // thread count or timing.
  const int threads = std::max(1, std::min<int>(omp_get_max_threads(), n / 64 + 1));
  std::vector<std::vector<Index>> buffers(static_cast<std::size_t>(threads));
  std::vector<Index> blockStart(static_cast<std::size_t>(threads) + 1);
  for (int t = 0; t <= threads; ++t) blockStart[t] = static_cast<Index>(static_cast<long long>(n) * t / threads);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    auto& buffer = buffers[t];
    buffer.reserve(static_cast<std::size_t>(blockStart[t + 1] - blockStart[t]) * 64);
    for (Index i = blockStart[t]; i < blockStart[t + 1]; ++i) {
      const std::size_t before = buffer.size();
      grid.forEachNeighbour(queries[i], targets, [&](Index j, const Vec3&) {
        if (!(excludeSelf && j == i)) buffer.push_back(j);
      });
      offsets[i + 1] = static_cast<Index>(buffer.size() - before);
    }
  }
  for (Index i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
  indices.resize(static_cast<std::size_t>(offsets[n]));
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int t = 0; t < threads; ++t)
    std::copy(buffers[t].begin(), buffers[t].end(), indices.begin() + offsets[blockStart[t]]);
}

}  // namespace sph
