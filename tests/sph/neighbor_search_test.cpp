// Neighbour search: the cell-linked list finds exactly the brute-force neighbour sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "sph/lattice.hpp"
#include "sph/neighbor_list.hpp"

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

void expectSameSets(const NeighborList& list, const std::vector<std::vector<Index>>& reference) {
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
  NeighborList self;
  self.build(grid, points, points, true);
  expectSameSets(self, bruteForce(points, points, radius, domain, true));

  // Queries from another set, partly outside the grid's bounds (as wall particles are).
  Vec3 qlo = domain.lower - Vec3::Constant(0.2), qhi = domain.upper + Vec3::Constant(0.2);
  auto queries = randomPoints(500, qlo, qhi, 5, c.dim);
  for (auto& q : queries) q = domain.wrap(q);
  NeighborList cross;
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
  NeighborList list;
  list.build(grid, points, points, true);
  expectSameSets(list, bruteForce(points, points, 0.05, domain, true));
}

}  // namespace
