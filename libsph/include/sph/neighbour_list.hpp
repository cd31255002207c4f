#pragma once
//! Neighbour lists in compressed-row form: the neighbours of query i are
//! indices[offsets[i] .. offsets[i+1]) of the target point set.
//!
//! A row may be split in two (`nearRadius` in build): first the neighbours that were within the near
//! radius when the list was built, then the others, each part in the grid's visiting order. Passes
//! whose range is the kernel support read only the near part (`near(i)`) when the list also has to
//! reach the longer pairwise-force cutoff (PF-SPH: 2.8 dx against 4 dx, a quarter of the entries).
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "sph/cell_grid.hpp"

namespace sph {

//! An allocator whose resize leaves new elements uninitialised (default-initialised) instead of
//! zeroing them. A list's entries are all written by the parallel fill of `build`; zeroing them first
//! was a serial pass over fresh pages (5 % memset and 4 % page faults of droplet_free_R15 at 2 threads,
//! docs/performance.md), which the fill's threads now touch first, each its own rows.
template <class T>
struct UninitialisedOnResize : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitialisedOnResize<U>;
  };
  using std::allocator<T>::allocator;
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

//! How `NeighbourList::build` tests the candidates of a grid that visits runs: four at a time with
//! AVX2 where the processor has it (the default), or the scalar loop (the reference, for tests).
//! Both give the same lists.
enum class ListScan { Fastest, Scalar };

struct NeighbourList {
  std::vector<Index> offsets{0};
  std::vector<Index, UninitialisedOnResize<Index>> indices;
  //! Entries of each row in its near part; empty when the list was built without a near radius.
  std::vector<Index> nearCount;

  Index queryCount() const { return static_cast<Index>(offsets.size()) - 1; }
  std::span<const Index> of(Index i) const {
    return {indices.data() + offsets[i], static_cast<std::size_t>(offsets[i + 1] - offsets[i])};
  }
  //! The near part of row i (the whole row for a list built without a near radius).
  std::span<const Index> near(Index i) const {
    const auto count = nearCount.empty() ? offsets[i + 1] - offsets[i] : nearCount[i];
    return {indices.data() + offsets[i], static_cast<std::size_t>(count)};
  }
  Index totalPairs() const { return static_cast<Index>(indices.size()); }
  //! Memory the list holds [bytes] (capacities, which a rebuild keeps when the list shrinks).
  std::size_t bytes() const { return (offsets.capacity() + indices.capacity() + nearCount.capacity()) * sizeof(Index); }

  //! Neighbours in `grid` (built over `targets`; their coordinates are read from the grid, in cell
  //! order) of each of `queries`, within the grid's radius.
  //! With `excludeSelf`, queries and targets are the same set and i is not its own neighbour. With
  //! `nearRadius` > 0 (below the grid's radius) each row is split as described above.
  //! OpenMP-parallel; the result does not depend on the thread count.
  void build(const CellGrid& grid, std::span<const Vec3> targets, std::span<const Vec3> queries, bool excludeSelf,
             Real nearRadius = 0, ListScan scan = ListScan::Fastest);

  //! The entries `build` would make, and of those within `nearRadius` (0: none counted): its count
  //! pass alone, which allocates nothing (a memory estimate before the lists exist).
  static std::pair<long long, long long> countEntries(const CellGrid& grid, std::span<const Vec3> targets,
                                                      std::span<const Vec3> queries, bool excludeSelf, Real nearRadius = 0);

  //! The transpose of `source`'s near parts: row t lists, in ascending order, each query i of `source`
  //! whose near part holds t (`targetCount` rows, one per target point). The result has no split of
  //! its own (near(t) is the whole row). A wall's fluid neighbours come so from the fluid's wall rows,
  //! without a second search; the wall passes read only the near part.
  void transposeNear(const NeighbourList& source, Index targetCount);
};

}  // namespace sph
