// Neighbour search: the cell-linked list finds exactly the brute-force neighbour sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "sph/lattice.hpp"
#include "sph/neighbour_list.hpp"

using namespace sph;

namespace {

std::vector<std::vector<Index>> bruteForce(std::span<const Vec3> targets, std::span<const Vec3> queries, Real radius,
                                           const Domain& domain, bool excludeSelf) {
  std::vector<std::vector<Index>> out(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i)
    for (std::size_t j = 0; j < targets.size(); ++j) {
      if (excludeSelf && i == j) continue;
      if (domain.displacement(queries[i], targets[j]).squaredNorm() < radius * radius) out[i].push_back(static_cast<Index>(j));
    }
  return out;
}

void expectSameSets(const NeighbourList& list, const std::vector<std::vector<Index>>& reference) {
  ASSERT_EQ(list.queryCount(), static_cast<Index>(reference.size()));
  std::size_t pairs = 0;
  for (Index i = 0; i < list.queryCount(); ++i) {
    auto found = std::vector<Index>(list.of(i).begin(), list.of(i).end());
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, reference[i]) << "query " << i;
    EXPECT_EQ(std::set<Index>(found.begin(), found.end()).size(), found.size()) << "duplicate neighbour of " << i;
    pairs += found.size();
  }
  EXPECT_GT(pairs, 0u);
}

std::vector<Vec3> randomPoints(int n, const Vec3& lo, const Vec3& hi, unsigned seed, int dim) {
  std::mt19937 rng(seed);
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) {
    Vec3 x;
    for (int k = 0; k < 3; ++k) x[k] = std::uniform_real_distribution<Real>(lo[k], hi[k])(rng);
    if (dim == 2) x[2] = 0;
    p.push_back(x);
  }
  return p;
}

struct SearchCase {
  int dim;
  std::array<bool, 3> periodic;
  bool lattice;
};

class NeighbourSearchTest : public testing::TestWithParam<SearchCase> {};

TEST_P(NeighbourSearchTest, MatchesBruteForce) {
  const auto c = GetParam();
  Domain domain;
  domain.lower = Vec3(0, 0, 0);
  domain.upper = Vec3(1.0, 0.8, c.dim == 3 ? 0.9 : 0.0);
  domain.periodic = c.periodic;
  const Real dx = 0.05, radius = 2.6 * dx;
  auto points = c.lattice ? latticePoints(domain.lower, domain.upper, dx, c.dim)
                          : randomPoints(c.dim == 3 ? 3000 : 800, domain.lower, domain.upper, 11, c.dim);
  if (c.lattice) {  // lattice with a small jitter, so distances are not all exactly the radius-ish set
    std::mt19937 rng(3);
    std::uniform_real_distribution<Real> jitter(-0.05 * dx, 0.05 * dx);
    for (auto& p : points) {
      for (int k = 0; k < c.dim; ++k) p[k] += jitter(rng);
      p = domain.wrap(p);
    }
  }
  CellGrid grid;
  grid.build(points, radius, domain, c.dim);
  NeighbourList self;
  self.build(grid, points, points, true);
  expectSameSets(self, bruteForce(points, points, radius, domain, true));

  // Queries from another set, partly outside the grid's bounds (as wall particles are).
  Vec3 qlo = domain.lower - Vec3::Constant(0.2), qhi = domain.upper + Vec3::Constant(0.2);
  auto queries = randomPoints(500, qlo, qhi, 5, c.dim);
  for (auto& q : queries) q = domain.wrap(q);
  NeighbourList cross;
  cross.build(grid, points, queries, false);
  expectSameSets(cross, bruteForce(points, queries, radius, domain, false));
}

std::string searchCaseName(const testing::TestParamInfo<SearchCase>& info) {
  std::string name = std::to_string(info.param.dim) + "d_" + (info.param.lattice ? "lattice" : "random");
  for (int k = 0; k < 3; ++k)
    if (info.param.periodic[k]) name += std::string("_periodic") + "xyz"[k];
  return name;
}

INSTANTIATE_TEST_SUITE_P(
    RandomLatticePeriodic, NeighbourSearchTest,
    testing::Values(SearchCase{3, {false, false, false}, false}, SearchCase{3, {false, false, false}, true},
                    SearchCase{3, {true, false, true}, false}, SearchCase{3, {true, true, true}, true},
                    SearchCase{2, {false, false, false}, false}, SearchCase{2, {true, true, false}, true},
                    SearchCase{2, {true, false, false}, false}),
    searchCaseName);

// The rows exactly as the grid's per-neighbour visit makes them: near part first, each part in
// visiting order. NeighbourList::build scans runs of cell-ordered coordinates instead; its rows must
// hold the same entries in the same order, or sums over them would change in the last bits.
NeighbourList visitOrderReference(const CellGrid& grid, std::span<const Vec3> targets, std::span<const Vec3> queries,
                                 bool excludeSelf, Real nearRadius) {
  NeighbourList ref;
  ref.offsets.assign(queries.size() + 1, 0);
  std::vector<Index> entries;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    std::vector<Index> nearPart, farPart;
    grid.forEachNeighbour(queries[i], targets, [&](Index j, const Vec3& d) {
      if (excludeSelf && j == static_cast<Index>(i)) return;
      (d.squaredNorm() < nearRadius * nearRadius ? nearPart : farPart).push_back(j);
    });
    entries.insert(entries.end(), nearPart.begin(), nearPart.end());
    entries.insert(entries.end(), farPart.begin(), farPart.end());
    ref.nearCount.push_back(static_cast<Index>(nearPart.size()));
    ref.offsets[i + 1] = static_cast<Index>(entries.size());
  }
  ref.indices.assign(entries.begin(), entries.end());
  return ref;
}

TEST(NeighbourList, RunScanKeepsTheVisitOrderAndTheNearSplit) {
  // A jittered lattice at the PF-SPH list radius (H_pf + skin = 4.42 dx) with the near part at the
  // kernel support + skin (3.22 dx), and queries partly outside the grid (as wall particles are); open
  // (half cells, pruned columns) and with periodic axes (the wrapped 27-cell stencil, minimum image).
  const Real dx = 0.01, radius = 4.42 * dx, nearRadius = 3.22 * dx;
  for (const std::array<bool, 3> periodic : {std::array<bool, 3>{false, false, false}, std::array<bool, 3>{true, false, true},
                                              std::array<bool, 3>{true, true, true}}) {
    Domain domain;
    domain.upper = Vec3(0.16, 0.14, 0.14);
    domain.periodic = periodic;
    auto points = latticePoints(Vec3::Zero(), domain.upper, dx, 3);
    std::mt19937 rng(7);
    std::uniform_real_distribution<Real> jitter(-0.2 * dx, 0.2 * dx);
    for (auto& p : points) {
      for (int k = 0; k < 3; ++k) p[k] += jitter(rng);
      p = domain.wrap(p);
    }
    CellGrid grid;
    grid.build(points, radius, domain, 3);
    auto queries = randomPoints(400, Vec3(-0.03, -0.03, -0.03), Vec3(0.19, 0.17, 0.17), 9, 3);
    for (auto& q : queries) q = domain.wrap(q);
    for (const bool excludeSelf : {true, false}) {
      const std::span<const Vec3> q = excludeSelf ? std::span<const Vec3>(points) : std::span<const Vec3>(queries);
      for (const Real split : {nearRadius, Real(0)})
        for (const ListScan kind : {ListScan::Fastest, ListScan::Scalar}) {
          NeighbourList list;
          list.build(grid, points, q, excludeSelf, split, kind);
          const auto ref = visitOrderReference(grid, points, q, excludeSelf, split > 0 ? split : radius);
          ASSERT_EQ(list.offsets, ref.offsets) << "periodic x " << periodic[0] << ", self " << excludeSelf << ", split "
                                               << split << ", scalar " << (kind == ListScan::Scalar);
          EXPECT_TRUE(std::equal(list.indices.begin(), list.indices.end(), ref.indices.begin()));
          if (split > 0) EXPECT_EQ(list.nearCount, ref.nearCount);
          else EXPECT_TRUE(list.nearCount.empty());
          EXPECT_GT(list.totalPairs(), 100 * static_cast<Index>(q.size()));
        }
    }
  }
}

TEST(NeighbourList, TransposeOfTheNearPartsListsEachTargetsQueriesInOrder) {
  // Wall-like targets (a slab) and fluid-like queries above it, rows split at a near radius: row t
  // of the transpose must be exactly the queries whose near part holds t, ascending.
  Domain domain;
  const Real dx = 0.01, radius = 4.42 * dx, nearRadius = 3.22 * dx;
  const auto wall = latticePoints(Vec3(0, 0, -0.05), Vec3(0.12, 0.1, 0), dx, 3);
  auto fluid = randomPoints(1500, Vec3(-0.01, -0.01, 0), Vec3(0.13, 0.11, 0.06), 4, 3);
  CellGrid grid;
  grid.build(wall, radius, domain, 3);
  for (const Real split : {nearRadius, Real(0)}) {
    NeighbourList fluidToWall, wallToFluid;
    fluidToWall.build(grid, wall, fluid, false, split);
    wallToFluid.transposeNear(fluidToWall, static_cast<Index>(wall.size()));
    std::vector<std::vector<Index>> expected(wall.size());
    for (Index i = 0; i < fluidToWall.queryCount(); ++i)
      for (const Index t : fluidToWall.near(i)) expected[static_cast<std::size_t>(t)].push_back(i);
    ASSERT_EQ(wallToFluid.queryCount(), static_cast<Index>(wall.size()));
    EXPECT_TRUE(wallToFluid.nearCount.empty());
    std::size_t entries = 0;
    for (std::size_t t = 0; t < wall.size(); ++t) {
      const auto row = wallToFluid.near(static_cast<Index>(t));
      EXPECT_TRUE(std::equal(row.begin(), row.end(), expected[t].begin(), expected[t].end())) << "target " << t;
      // The rows hold the targets' neighbours within the near radius (within the radius unsplit).
      const Real reach = split > 0 ? split : radius;
      for (const Index i : row) EXPECT_LT((fluid[static_cast<std::size_t>(i)] - wall[t]).norm(), reach);
      entries += row.size();
    }
    EXPECT_GT(entries, 10 * wall.size());
  }
}

TEST(NeighbourList, RejectsTargetsThatAreNotTheGridsPoints) {
  Domain domain;
  auto points = latticePoints(Vec3::Zero(), Vec3(0.1, 0.1, 0.1), 0.01, 3);
  CellGrid grid;
  grid.build(points, 0.03, domain, 3);
  const std::vector<Vec3> fewer(points.begin(), points.begin() + 10);
  NeighbourList list;
  EXPECT_THROW(list.build(grid, fewer, fewer, true), std::invalid_argument);
}

TEST(CellGrid, RejectsPeriodicAxisShorterThanThreeRadii) {
  Domain domain;
  domain.upper = Vec3(0.2, 1, 1);
  domain.periodic = {true, false, false};
  std::vector<Vec3> points{Vec3(0.1, 0.5, 0.5)};
  CellGrid grid;
  EXPECT_THROW(grid.build(points, 0.1, domain, 3), std::invalid_argument);
}

TEST(CellGrid, SparseCloudStaysCorrectWithWidenedCells) {
  // Two clusters 1000 radii apart: the grid widens its cells instead of allocating ~1e9 of them.
  Domain domain;
  std::vector<Vec3> points = randomPoints(200, Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1), 1, 3);
  auto far = randomPoints(200, Vec3(50, 50, 50), Vec3(50.1, 50.1, 50.1), 2, 3);
  points.insert(points.end(), far.begin(), far.end());
  CellGrid grid;
  grid.build(points, 0.05, domain, 3);
  NeighbourList list;
  list.build(grid, points, points, true);
  expectSameSets(list, bruteForce(points, points, 0.05, domain, true));
}

}  // namespace
