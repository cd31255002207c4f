#include "sph/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sph {

namespace {
// Beyond this many cells per point, sparse clouds (a splash far from the bulk) would waste memory
// on empty cells; the cells are then widened, which stays correct since only width >= radius matters.
constexpr double kMaxCellsPerPoint = 8.0;
constexpr double kMinCells = 4096.0;
}  // namespace

void CellGrid::build(std::span<const Vec3> points, Real radius, const Domain& domain, int dimension) {
  if (!(radius > 0)) throw std::invalid_argument("CellGrid: interaction radius must be positive");
  domain_ = domain;
  radius_ = radius;
  radius2_ = radius * radius;

  Vec3 lo = Vec3::Constant(0), hi = Vec3::Constant(0);
  if (!points.empty()) {
    lo = points[0];
    hi = points[0];
    for (const auto& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  const int axes = dimension == 2 ? 2 : 3;
  Vec3 extent = Vec3::Zero();
  for (int k = 0; k < axes; ++k) {
    if (domain.periodic[k]) {
      lo[k] = domain.lower[k];
      hi[k] = domain.upper[k];
    }
    extent[k] = hi[k] - lo[k];
  }
  // Widen the cells if the bounding box is sparse (see kMaxCellsPerPoint).
  halfCells_ = !(domain.periodic[0] || domain.periodic[1] || domain.periodic[2]);
  Real cell = halfCells_ ? radius / 2 : radius;
  const double budget = std::max(kMinCells, kMaxCellsPerPoint * static_cast<double>(points.size()));
  auto cellsFor = [&](Real width) {
    double total = 1;
    for (int k = 0; k < axes; ++k) total *= std::max(1.0, std::floor(extent[k] / width));
    return total;
  };
  while (cellsFor(cell) > budget) cell *= 1.25;

  for (int k = 0; k < 3; ++k) {
    if (k >= axes) {
      n_[k] = 1;
      origin_[k] = lo[k];
      invCell_[k] = 0;
      cellWidth_[k] = 0;
      continue;
    }
    n_[k] = std::max(1, static_cast<int>(std::floor(extent[k] / cell)));
    if (domain.periodic[k]) {
      // Periodic cells must tile the domain exactly and there must be three of them, or the
      // 27-cell stencil would visit one cell twice.
      if (n_[k] < 3)
        throw std::invalid_argument("periodic axis " + std::string(1, "xyz"[k]) + " is " + std::to_string(extent[k]) +
                                    " m long; it must be at least 3 interaction radii (" + std::to_string(3 * radius) + " m)");
    }
    origin_[k] = lo[k];
    invCell_[k] = extent[k] > 0 ? n_[k] / extent[k] : 0;
    cellWidth_[k] = extent[k] > 0 ? extent[k] / n_[k] : 0;
  }

  const std::size_t cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  // Counting sort without a second per-point array: count each cell into its own entry, turn the
  // counts into each cell's end, then place the points from the last down, which leaves each entry
  // at its cell's start and the points of a cell in ascending order. A rebuild allocates nothing once
  // the arrays have their size.
  cellStart_.assign(cells + 1, 0);
  auto cellIndex = [&](const Vec3& x) {
    const auto c = cellOf(x);
    return static_cast<std::size_t>(flatten(c[0], c[1], c[2]));
  };
  for (const Vec3& x : points) ++cellStart_[cellIndex(x)];
  for (std::size_t c = 1; c <= cells; ++c) cellStart_[c] += cellStart_[c - 1];
  sorted_.resize(points.size());
  for (std::size_t i = points.size(); i-- > 0;) sorted_[static_cast<std::size_t>(--cellStart_[cellIndex(points[i])])] = static_cast<Index>(i);
  for (int k = 0; k < 3; ++k) {
    auto& coordinate = sortedCoordinates_[static_cast<std::size_t>(k)];
    coordinate.resize(points.size());
    for (std::size_t c = 0; c < points.size(); ++c) coordinate[c] = points[static_cast<std::size_t>(sorted_[c])][k];
  }
}

}  // namespace sph
