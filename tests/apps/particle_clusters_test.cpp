// largestCluster: the time series' main drop (apps/scene/particle_clusters.hpp).
#include <gtest/gtest.h>

#include "particle_clusters.hpp"

namespace {

using pfsph_scene::largestCluster;
using sph::Vec3;

TEST(ParticleClusters, LargestClusterLeavesSatellitesOut) {
  std::vector<Vec3> points;
  points.push_back(Vec3(10, 0, 0));  // a satellite pair, listed first
  points.push_back(Vec3(11, 0, 0));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) points.push_back(Vec3(i, j, k));
  points.push_back(Vec3(-5, -5, -5));  // a lone particle
  const auto main = largestCluster(points, 1.5);
  ASSERT_EQ(main.size(), 27u);
  EXPECT_EQ(main.front(), 2u);
  EXPECT_EQ(main.back(), 28u);
  EXPECT_TRUE(largestCluster({}, 1.5).empty());
}

TEST(ParticleClusters, ChainHoldsBelowTheLinkAndBreaksAboveIt) {
  // Links across cell boundaries: a chain along a diagonal at spacing just under the link is one
  // cluster; one gap just over it splits the chain, and the larger part wins.
  std::vector<Vec3> chain;
  const Vec3 step = Vec3(1, 1, 1).normalized() * 1.49;
  for (int i = 0; i < 30; ++i) chain.push_back(Vec3(-3.2, 0.7, 2.1) + i * step);
  EXPECT_EQ(largestCluster(chain, 1.5).size(), 30u);
  for (int i = 20; i < 30; ++i) chain[static_cast<std::size_t>(i)] += Vec3(1, 1, 1).normalized() * 0.02;
  const auto main = largestCluster(chain, 1.5);
  ASSERT_EQ(main.size(), 20u);
  EXPECT_EQ(main.back(), 19u);
  // A tie goes to the cluster with the lowest index.
  chain.resize(40);
  for (int i = 30; i < 40; ++i) chain[static_cast<std::size_t>(i)] = Vec3(100, 0, 0) + (i - 30) * step;
  for (int i = 10; i < 20; ++i) chain[static_cast<std::size_t>(i)] += Vec3(50, 0, 0);  // 0-9, 10-19, 20-29, 30-39
  EXPECT_EQ(largestCluster(chain, 1.5).front(), 0u);
}

}  // namespace
