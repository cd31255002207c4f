#pragma once
//! Neighbour lists in compressed-row form: the neighbours of query i are
//! indices[offsets[i] .. offsets[i+1]) of the target point set.
#include <span>
#include <vector>

#include "sph/cell_grid.hpp"

namespace sph {

struct NeighborList {
  std::vector<Index> offsets{0};
  std::vector<Index> indices;

  Index queryCount() const { return static_cast<Index>(offsets.size()) - 1; }
  std::span<const Index> of(Index i) const {
    return {indices.data() + offsets[i], static_cast<std::size_t>(offsets[i + 1] - offsets[i])};
  }
  Index totalPairs() const { return static_cast<Index>(indices.size()); }

  //! Neighbours in `grid` (built over `targets`) of each of `queries`, within the grid's radius.
  //! With `excludeSelf`, queries and targets are the same set and i is not its own neighbour.
  //! OpenMP-parallel; the result does not depend on the thread count.
  void build(const CellGrid& grid, std::span<const Vec3> targets, std::span<const Vec3> queries, bool excludeSelf);
};

}  // namespace sph
