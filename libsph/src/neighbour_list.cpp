#include "sph/neighbour_list.hpp"

#include <algorithm>
#include <stdexcept>

#include "neighbour_scan_simd.hpp"

namespace sph {

namespace {

//! The distance tests of one query: each run of candidates (CellGrid::forEachRun) is read from the
//! grid's coordinate arrays in cell order, consecutive in memory, and classified without a branch on
//! the outcome (about half the candidates are hits, which a branch mispredicts; a gather of each
//! candidate's point by index was the other half of the cost). The displacement is Domain's (minimum
//! image on periodic axes) and the distance is formed as Eigen's squaredNorm forms it, (dx² + dy²) +
//! dz², so that the lists hold the same pairs in the same order as those of `forEachNeighbour`.
class RunScan {
 public:
  RunScan(const CellGrid& grid, Real nearRadius, ListScan scan)
      : x_(grid.sortedCoordinates(0).data()), y_(grid.sortedCoordinates(1).data()), z_(grid.sortedCoordinates(2).data()),
        order_(grid.pointsInCellOrder().data()), radius2_(grid.radius() * grid.radius()),
        near2_(nearRadius > 0 ? nearRadius * nearRadius : radius2_),
        vectorised_(scan == ListScan::Fastest && simd::neighbourScanAvailable()) {
    const Domain& domain = grid.domain();
    for (int k = 0; k < 3; ++k) {
      length_[k] = domain.periodic[k] ? domain.upper[k] - domain.lower[k] : 0;
      periodic_ = periodic_ || domain.periodic[k];
    }
  }

  //! Counts the candidates of run [k0, k1) within the radius (all) and within the near radius (near),
  //! leaving out the point `self` (an index, or −1 for none).
  void count(const Vec3& q, Index self, Index k0, Index k1, Index& all, Index& near) const {
    // The vector scan takes the whole blocks of four; the loop below, the rest (or all of it).
    if (vectorised_) k0 = simd::countRun(arrays(), q.data(), self, k0, k1, all, near);
    Index a = 0, n = 0;
    for (Index k = k0; k < k1; ++k) {
      const Real d2 = squaredDistance(q, k);
      const Index in = (d2 < radius2_) & (order_[k] != self);
      a += in;
      n += in & (d2 < near2_);
    }
    all += a;
    near += n;
  }

  //! Writes the candidates of run [k0, k1) within the near radius at nearAt and the other hits at
  //! farAt, each in run order; advances both. Hits go through two small buffers first, written on
  //! every candidate and advanced only on a hit, so the row's own end is never overrun.
  void fill(const Vec3& q, Index self, Index k0, Index k1, Index* out, Index& nearAt, Index& farAt) const {
    if (vectorised_) k0 = simd::fillRun(arrays(), q.data(), self, k0, k1, out, nearAt, farAt);
    constexpr Index kChunk = 64;
    Index nearHits[kChunk], farHits[kChunk];
    for (Index start = k0; start < k1; start += kChunk) {
      const Index stop = std::min(k1, start + kChunk);
      Index n = 0, f = 0;
      for (Index k = start; k < stop; ++k) {
        const Real d2 = squaredDistance(q, k);
        const Index j = order_[k];
        const Index in = (d2 < radius2_) & (j != self);
        const Index isNear = in & (d2 < near2_);
        nearHits[n] = j;
        farHits[f] = j;
        n += isNear;
        f += in & (1 - isNear);
      }
      std::copy_n(nearHits, n, out + nearAt);
      std::copy_n(farHits, f, out + farAt);
      nearAt += n;
      farAt += f;
    }
  }

 private:
  simd::RunScanArrays arrays() const {
    return {x_, y_, z_, order_, radius2_, near2_, {length_[0], length_[1], length_[2]}, periodic_};
  }

  // Domain::displacement on one axis of length L (0: open).
  static Real minimumImage(Real d, Real L) {
    if (!(L > 0)) return d;
    if (d > Real(0.5) * L) return d - L;
    if (d < Real(-0.5) * L) return d + L;
    return d;
  }

  Real squaredDistance(const Vec3& q, Index k) const {
    Real dx = q[0] - x_[k], dy = q[1] - y_[k], dz = q[2] - z_[k];
    if (periodic_) {
      dx = minimumImage(dx, length_[0]);
      dy = minimumImage(dy, length_[1]);
      dz = minimumImage(dz, length_[2]);
    }
    return dx * dx + dy * dy + dz * dz;
  }

  const Real *x_, *y_, *z_;
  const Index* order_;
  Real radius2_, near2_;
  bool vectorised_;
  Real length_[3] = {0, 0, 0};
  bool periodic_ = false;
};

}  // namespace

void NeighbourList::build(const CellGrid& grid, std::span<const Vec3> targets, std::span<const Vec3> queries,
                         bool excludeSelf, Real nearRadius, ListScan scanKind) {
  const Index n = static_cast<Index>(queries.size());
  const bool split = nearRadius > 0 && nearRadius < grid.radius();
  offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  if (split) nearCount.assign(static_cast<std::size_t>(n), 0);
  else nearCount.clear();
  if (targets.size() != grid.pointsInCellOrder().size())
    throw std::invalid_argument("NeighbourList::build: the targets are not the points the grid was built over");
  const RunScan scan(grid, split ? nearRadius : 0, scanKind);
  // Two passes, count then fill, each query on its own: the list is written once, in place, so a
  // rebuild needs no second copy of it (a per-thread buffer concatenated afterwards held every list
  // twice at its peak), and the rows do not depend on the thread count or the schedule.
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Index count = 0, nearPart = 0;
    const Index self = excludeSelf ? i : -1;
    grid.forEachRun(queries[i], [&](Index k0, Index k1) { scan.count(queries[i], self, k0, k1, count, nearPart); });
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
    const Index self = excludeSelf ? i : -1;
    grid.forEachRun(queries[i], [&](Index k0, Index k1) { scan.fill(queries[i], self, k0, k1, indices.data(), nearAt, farAt); });
  }
}

std::pair<long long, long long> NeighbourList::countEntries(const CellGrid& grid, std::span<const Vec3> targets,
                                                           std::span<const Vec3> queries, bool excludeSelf, Real nearRadius) {
  if (targets.size() != grid.pointsInCellOrder().size())
    throw std::invalid_argument("NeighbourList::countEntries: the targets are not the points the grid was built over");
  const bool split = nearRadius > 0 && nearRadius < grid.radius();
  const RunScan scan(grid, split ? nearRadius : 0, ListScan::Fastest);
  const Index n = static_cast<Index>(queries.size());
  long long total = 0, near = 0;
#pragma omp parallel for schedule(static) reduction(+ : total, near)
  for (Index i = 0; i < n; ++i) {
    Index count = 0, nearPart = 0;
    const Index self = excludeSelf ? i : -1;
    grid.forEachRun(queries[i], [&](Index k0, Index k1) { scan.count(queries[i], self, k0, k1, count, nearPart); });
    total += count;
    near += split ? nearPart : count;
  }
  return {total, near};
}

void NeighbourList::transposeNear(const NeighbourList& source, Index targetCount) {
  // A counting sort by target: serial, so the rows come out in ascending query order whatever the
  // thread count, and it streams the source once to count and once to place (O(entries), no search).
  offsets.assign(static_cast<std::size_t>(targetCount) + 1, 0);
  nearCount.clear();
  const Index queries = source.queryCount();
  for (Index i = 0; i < queries; ++i)
    for (const Index t : source.near(i)) ++offsets[static_cast<std::size_t>(t) + 1];
  for (Index t = 0; t < targetCount; ++t) offsets[t + 1] += offsets[t];
  const auto total = static_cast<std::size_t>(offsets[targetCount]);
  if (total > indices.capacity()) indices = decltype(indices)();  // free the old list before the new one
  indices.resize(total);
  std::vector<Index> at(offsets.begin(), offsets.end() - 1);
  for (Index i = 0; i < queries; ++i)
    for (const Index t : source.near(i)) indices[static_cast<std::size_t>(at[static_cast<std::size_t>(t)]++)] = i;
}

}  // namespace sph
