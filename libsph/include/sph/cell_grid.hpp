#pragma once
//! Cell-linked list. With a periodic axis the cells are at least as wide as the interaction radius,
//! so every neighbour of a point lies in its own or an adjacent cell (27 cells in 3D, 9 in 2D).
//! Without one they are half as wide, and a query visits only the cells its sphere reaches (per
//! column of cells, the z-run the sphere spans): by volume about 40 % of the candidates of the 27-cell
//! stencil, whose cube holds 6.4 times the sphere's volume.
#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include "sph/domain.hpp"
#include "sph/types.hpp"

namespace sph {

class CellGrid {
 public:
  //! Bins `points` for neighbour queries within `radius`. Open axes span the points' bounding box;
  //! periodic axes span the domain and need at least 3 cells (the domain at least 3 radii long).
  //! `dimension` 2 means all points have z = 0 and there is one cell layer.
  void build(std::span<const Vec3> points, Real radius, const Domain& domain, int dimension);

  //! Visits every point j with |domain.displacement(x, p_j)| < radius as f(j, displacement).
  template <class F>
  void forEachNeighbour(const Vec3& x, std::span<const Vec3> points, F&& f) const;

  //! Points in cell order: binning order, used to reorder particles for cache locality.
  std::span<const Index> pointsInCellOrder() const { return sorted_; }

  //! The candidates of a query at x, as runs [k0, k1) of positions in cell order (`pointsInCellOrder`,
  //! `sortedCoordinates`), visited in the order `forEachNeighbour` visits them. A run may hold points
  //! beyond the radius; the caller tests the distance (`domain().displacement` on periodic axes).
  template <class F>
  void forEachRun(const Vec3& x, F&& f) const;
  //! Coordinate `axis` of the points in cell order: one contiguous array per axis, so that a run's
  //! distance tests read consecutive memory instead of gathering the points by index.
  std::span<const Real> sortedCoordinates(int axis) const { return sortedCoordinates_[static_cast<std::size_t>(axis)]; }
  Real radius() const { return radius_; }
  const Domain& domain() const { return domain_; }

 private:
  int cellCoordinate(Real x, int axis) const;
  std::array<int, 3> cellOf(const Vec3& x) const;
  //! Distance along `axis` from coordinate v to the slab of cells g (0 inside it), widened by a
  //! rounding margin so that a point binned by rounding into a neighbouring cell is never pruned.
  Real slabGap(Real v, int g, int axis) const;
  int flatten(int cx, int cy, int cz) const { return (cx * n_[1] + cy) * n_[2] + cz; }

  Domain domain_;
  Real radius_ = 0, radius2_ = 0;
  Vec3 origin_ = Vec3::Zero();
  Vec3 invCell_ = Vec3::Ones();
  std::array<int, 3> n_{1, 1, 1};
  Vec3 cellWidth_ = Vec3::Zero();
  bool halfCells_ = false;  //!< no periodic axis: cells of half the radius, pruned by reach
  std::vector<Index> cellStart_;  //!< size cells+1; points of cell c are sorted_[cellStart_[c] .. cellStart_[c+1])
  std::vector<Index> sorted_;
  std::array<std::vector<Real>, 3> sortedCoordinates_;
};

inline int CellGrid::cellCoordinate(Real x, int axis) const {
  // floor, then clamped to the grid: the clamp comes first, so the truncation that stands for floor
  // sees only [0, n) (baseline x86-64 has no rounding instruction, and std::floor was a library call
  // on each of the ~40 column bounds of a query: 7 % of a film impact's run time).
  const Real v = (x - origin_[axis]) * invCell_[axis];
  if (!(v >= 0)) return 0;
  const int last = n_[axis] - 1;
  return v >= last ? last : static_cast<int>(v);
}

inline std::array<int, 3> CellGrid::cellOf(const Vec3& x) const {
  return {cellCoordinate(x[0], 0), cellCoordinate(x[1], 1), cellCoordinate(x[2], 2)};
}

inline Real CellGrid::slabGap(Real v, int g, int axis) const {
  if (invCell_[axis] == 0) return 0;  // a flat axis: one cell holds everything
  const Real margin = 1e-9 * cellWidth_[axis];
  const Real lower = origin_[axis] + g * cellWidth_[axis] - margin, upper = lower + cellWidth_[axis] + 2 * margin;
  return v < lower ? lower - v : (v > upper ? v - upper : 0);
}

template <class F>
void CellGrid::forEachRun(const Vec3& x, F&& f) const {
  auto run = [&](Index begin, Index end) {
    if (begin < end) f(begin, end);
  };
  if (!halfCells_) {
    // The 27-cell stencil of forEachNeighbour, wrapped on periodic axes; on an open z axis the
    // column's three cells are one run.
    const auto c = cellOf(x);
    for (int ox = -1; ox <= 1; ++ox) {
      int gx = c[0] + ox;
      if (gx < 0 || gx >= n_[0]) {
        if (!domain_.periodic[0]) continue;
        gx = (gx + n_[0]) % n_[0];
      }
      for (int oy = -1; oy <= 1; ++oy) {
        int gy = c[1] + oy;
        if (gy < 0 || gy >= n_[1]) {
          if (!domain_.periodic[1]) continue;
          gy = (gy + n_[1]) % n_[1];
        }
        if (!domain_.periodic[2]) {
          const int z0 = std::max(0, c[2] - 1), z1 = std::min(n_[2] - 1, c[2] + 1);
          run(cellStart_[flatten(gx, gy, z0)], cellStart_[flatten(gx, gy, z1) + 1]);
          continue;
        }
        for (int oz = -1; oz <= 1; ++oz) {
          const int gz = (c[2] + oz + n_[2]) % n_[2];
          const int cell = flatten(gx, gy, gz);
          run(cellStart_[cell], cellStart_[cell + 1]);
        }
      }
    }
    return;
  }
  // Cells outside the box are clamped to its edge cells, which hold only points inside the box; the
  // gaps are measured to the cells' own slabs, so a query outside the box finds what is in reach.
  const int x0 = cellCoordinate(x[0] - radius_, 0), x1 = cellCoordinate(x[0] + radius_, 0);
  const int y0 = cellCoordinate(x[1] - radius_, 1), y1 = cellCoordinate(x[1] + radius_, 1);
  for (int gx = x0; gx <= x1; ++gx) {
    const Real ax = slabGap(x[0], gx, 0);
    if (ax >= radius_) continue;
    for (int gy = y0; gy <= y1; ++gy) {
      const Real ay = slabGap(x[1], gy, 1);
      const Real left = radius2_ - ax * ax - ay * ay;
      if (left <= 0) continue;
      // The sphere's z-span over this column; cells (gx, gy, z0 .. z1) are one run in binning order.
      const Real reach = std::sqrt(left) + 1e-9 * cellWidth_[2];
      const int z0 = cellCoordinate(x[2] - reach, 2), z1 = cellCoordinate(x[2] + reach, 2);
      run(cellStart_[flatten(gx, gy, z0)], cellStart_[flatten(gx, gy, z1) + 1]);
    }
  }
}

template <class F>
void CellGrid::forEachNeighbour(const Vec3& x, std::span<const Vec3> points, F&& f) const {
  // The runs of forEachRun, each candidate tested by the minimum-image displacement (the plain
  // difference on a grid without periodic axes).
  forEachRun(x, [&](Index begin, Index end) {
    for (Index k = begin; k < end; ++k) {
      const Index j = sorted_[k];
      const Vec3 d = domain_.displacement(x, points[j]);
      if (d.squaredNorm() < radius2_) f(j, d);
    }
  });
}

}  // namespace sph
