// Particle storage: permutation keeps every field together; halo copies sit after owned particles.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "sph/particles.hpp"

using namespace sph;

TEST(FluidParticles, PermuteMovesAllFieldsTogether) {
  FluidParticles p;
  for (int i = 0; i < 5; ++i) p.add(Vec3(i, 0, 0), Vec3(0, i, 0), 1.0 + i, i % 2, 100 + i);
  for (int i = 0; i < 5; ++i) {
    p.density[i] = 10.0 * i;
    p.pressure[i] = -1.0 * i;
    p.acceleration[i] = Vec3(0, 0, i);
  }
  std::vector<Index> order{3, 0, 4, 1, 2};
  p.permute(order);
  for (int k = 0; k < 5; ++k) {
    const int old = order[k];
    EXPECT_EQ(p.id[k], 100 + old);
    EXPECT_EQ(p.position[k].x(), old);
    EXPECT_EQ(p.velocity[k].y(), old);
    EXPECT_EQ(p.acceleration[k].z(), old);
    EXPECT_EQ(p.mass[k], 1.0 + old);
    EXPECT_EQ(p.phase[k], old % 2);
    EXPECT_EQ(p.density[k], 10.0 * old);
    EXPECT_EQ(p.pressure[k], -1.0 * old);
  }
}

// The permutation is applied in place cycle by cycle: a shuffled order has many cycles, fixed points
// among them, and the halo copies after the owned particles stay where they are.
TEST(FluidParticles, PermuteInPlaceFollowsEveryCycle) {
  FluidParticles p;
  const int owned = 200;
  for (int i = 0; i < owned; ++i) p.add(Vec3(i, 0, 0), Vec3::Zero(), 1, 0, i);
  p.addHalo(Vec3(-1, 0, 0), Vec3::Zero(), 1, 0, 999);
  std::vector<Index> order(owned);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin() + 20, order.end(), std::mt19937(7));  // the first 20 stay fixed
  p.permute(order);
  for (int k = 0; k < owned; ++k) {
    EXPECT_EQ(p.id[k], static_cast<GlobalId>(order[k])) << k;
    EXPECT_EQ(p.position[k].x(), order[k]) << k;
  }
  EXPECT_EQ(p.id[owned], 999);
}

TEST(FluidParticles, PermuteRefusesAnOrderThatIsNoPermutation) {
  FluidParticles p;
  for (int i = 0; i < 4; ++i) p.add(Vec3(i, 0, 0), Vec3::Zero(), 1, 0, i);
  EXPECT_THROW(p.permute(std::vector<Index>{0, 1, 1, 3}), std::invalid_argument);
  EXPECT_THROW(p.permute(std::vector<Index>{0, 1, 2, 4}), std::invalid_argument);
  EXPECT_THROW(p.permute(std::vector<Index>{0, 1, 2}), std::invalid_argument);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(p.id[k], static_cast<GlobalId>(k));  // refused before any move
}

TEST(FluidParticles, HaloCopiesFollowOwnedParticles) {
  FluidParticles p;
  p.add(Vec3::Zero(), Vec3::Zero(), 1, 0, 0);
  p.addHalo(Vec3::Ones(), Vec3::Zero(), 1, 0, 7);
  EXPECT_EQ(p.size(), 2);
  EXPECT_EQ(p.ownedCount(), 1);
  EXPECT_THROW(p.add(Vec3::Zero(), Vec3::Zero(), 1, 0, 1), std::logic_error);
  p.clearHalo();
  EXPECT_EQ(p.size(), 1);
  p.add(Vec3::Zero(), Vec3::Zero(), 1, 0, 1);
  EXPECT_EQ(p.ownedCount(), 2);
}
