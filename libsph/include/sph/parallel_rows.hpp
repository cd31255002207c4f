#pragma once
//! Static, cost-balanced OpenMP split of a neighbour pass over the rows of its list.
//!
//! Why not `omp for schedule(static)`: that gives each thread the same number of rows, but rows differ
//! in cost. Wall particles are stored in lattice order and most of a tank's have no fluid neighbour at
//! all, so an even split of a wall pass gave one thread nearly all the work. Here each thread takes a
//! block of consecutive rows of about equal cost (list entries + a fixed cost per row). The blocks
//! depend only on the list and the thread count, and each row is computed by one thread in its list
//! order, so results do not depend on the thread count.
#include <omp.h>

#include "sph/neighbour_list.hpp"

namespace sph {

struct RowBlock {
  Index begin = 0, end = 0;
};

//! Rows [begin, end) of rows 0..rows−1 for thread `thread` of `threads`, where `costBefore(i)` is the
//! cost of rows 0..i−1 (non-decreasing in i).
template <class CostBefore>
RowBlock balancedRowBlock(CostBefore&& costBefore, Index rows, int thread, int threads) {
  const long long total = costBefore(rows);
  auto boundary = [&](int k) -> Index {
    if (k <= 0) return 0;
    if (k >= threads) return rows;
    const long long target = total * k / threads;
    Index lo = 0, hi = rows;  // the first row whose starting cost reaches the target
    while (lo < hi) {
      const Index mid = lo + (hi - lo) / 2;
      if (costBefore(mid) < target) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  };
  return {boundary(thread), boundary(thread + 1)};
}

//! A row of `list` costs its entries plus `rowCost` (the per-row work outside the pair loop, in pairs).
inline RowBlock balancedRowBlock(const NeighbourList& list, Index rows, int thread, int threads, Index rowCost = 4) {
  auto costBefore = [&](Index i) {
    return static_cast<long long>(list.offsets[static_cast<std::size_t>(i)]) + static_cast<long long>(rowCost) * i;
  };
  return balancedRowBlock(costBefore, rows, thread, threads);
}

//! Calls body(i) for rows i = 0..rows−1 in parallel blocks of equal cost, `costBefore` as above.
template <class CostBefore, class Body>
void forEachRowBalancedBy(CostBefore&& costBefore, Index rows, Body&& body) {
#pragma omp parallel
  {
    const RowBlock block = balancedRowBlock(costBefore, rows, omp_get_thread_num(), omp_get_num_threads());
    for (Index i = block.begin; i < block.end; ++i) body(i);
  }
}

//! Calls body(i) for rows i = 0..rows−1 of `list` (rows ≤ list.queryCount()), in parallel blocks of
//! equal cost.
template <class Body>
void forEachRowBalanced(const NeighbourList& list, Index rows, Body&& body) {
#pragma omp parallel
  {
    const RowBlock block = balancedRowBlock(list, rows, omp_get_thread_num(), omp_get_num_threads());
    for (Index i = block.begin; i < block.end; ++i) body(i);
  }
}

}  // namespace sph
