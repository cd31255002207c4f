// Prescribed wall motion: the velocity and acceleration a moving wall reports are the time
// derivatives of its particles' places, normals turn with the wall, and the wall is placed at the half
// and the full step of the coupling order.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "wall/particle_wall.hpp"

using namespace wall;

namespace {

// Central differences of the places at t ± δ against the reported velocity and acceleration.
void expectConsistentKinematics(std::shared_ptr<const WallMotion> motion) {
  ParticleWall w;
  w.add(Vec3(0.3, -0.2, 0.1), Vec3(0, 0, 1), 1e-9, 0);
  w.add(Vec3(-0.5, 0.4, 0.2), Vec3(1, 0, 0), 1e-9, 0);
  w.setMotion(motion);
  const Real t = 0.37, d = 1e-4;
  for (std::size_t k = 0; k < w.size(); ++k) {
    w.moveTo(t - d);
    const Vec3 before = w.positions()[k];
    w.moveTo(t + d);
    const Vec3 after = w.positions()[k];
    w.moveTo(t);
    const Vec3 now = w.positions()[k];
    const auto view = w.wallParticles();
    const Vec3 velocity = (after - before) / (2 * d), acceleration = (after - 2 * now + before) / (d * d);
    EXPECT_LT((view.velocity[k] - velocity).norm(), 1e-6 * (1 + velocity.norm())) << k;
    EXPECT_LT((view.acceleration[k] - acceleration).norm(), 1e-4 * (1 + acceleration.norm())) << k;
    EXPECT_NEAR(view.normal[k].norm(), 1.0, 1e-12);
  }
}

TEST(WallMotion, ReportedVelocityAndAccelerationAreTheDerivativesOfPosition) {
  expectConsistentKinematics(std::make_shared<ConstantVelocity>(Vec3(0.2, 0, -0.1)));
  expectConsistentKinematics(std::make_shared<HarmonicTranslation>(Vec3(0.01, 0.02, 0), 3.0));
  expectConsistentKinematics(std::make_shared<SteadyRotation>(Vec3(0.1, 0.1, 0), Vec3(0, 0, 1), 2.0));
}

TEST(WallMotion, RotationTurnsNormalsAndCouplingPlacesTheWallAtHalfAndFullStep) {
  ParticleWall w;
  w.add(Vec3(1, 0, 0), Vec3(1, 0, 0), 1e-9, 0);
  w.setMotion(std::make_shared<SteadyRotation>(Vec3::Zero(), Vec3::UnitZ(), std::numbers::pi));  // half a turn per second
  w.advanceToHalfStep(0.0, 1.0);  // t = 0.5: a quarter turn
  EXPECT_LT((w.positions()[0] - Vec3(0, 1, 0)).norm(), 1e-12);
  EXPECT_LT((w.normals()[0] - Vec3(0, 1, 0)).norm(), 1e-12);
  EXPECT_LT((w.velocities()[0] - Vec3(-std::numbers::pi, 0, 0)).norm(), 1e-12);
  const std::vector<Vec3> force{Vec3(0, -2, 0)};
  w.completeStep(0.0, 1.0, force);  // t = 1: half a turn
  EXPECT_LT((w.positions()[0] - Vec3(-1, 0, 0)).norm(), 1e-12);
  // Mean normal stress from the force of the half step: −F·n over the area, n now (−1, 0, 0).
  EXPECT_NEAR(w.meanNormalStress(0, 0.5), 0.0, 1e-12);
  EXPECT_TRUE(w.consumeMovedFlag());
}

TEST(WallMotion, PeriodicWrapKeepsASlidingPlateInTheBox) {
  sph::Domain box;
  box.upper = Vec3(1, 1, 1);
  box.periodic = {true, false, false};
  ParticleWall w;
  w.add(Vec3(0.9, 0.5, 0.5), Vec3(0, 0, 1), 1e-9, 0);
  w.wrapInto(box);
  w.setMotion(std::make_shared<ConstantVelocity>(Vec3(1, 0, 0)));
  w.moveTo(0.25);
  EXPECT_NEAR(w.positions()[0].x(), 0.15, 1e-12);
  EXPECT_NEAR(w.velocities()[0].x(), 1.0, 1e-12);
}

TEST(ParticleWall, MeanNormalStressPerSurface) {
  ParticleWall w;
  w.add(Vec3(0, 0, 0), Vec3(0, 0, 1), 1e-9, 0);
  w.add(Vec3(1, 0, 0), Vec3(0, 0, 1), 1e-9, 0);
  w.add(Vec3(2, 0, 0), Vec3(1, 0, 0), 1e-9, 1);
  const std::vector<Vec3> force{Vec3(0.3, 0, -2), Vec3(0, 0, -4), Vec3(-5, 1, 0)};
  w.receiveForces(force);
  EXPECT_NEAR(w.meanNormalStress(0, 3.0), 2.0, 1e-12);
  EXPECT_NEAR(w.meanNormalStress(1, 2.5), 2.0, 1e-12);
  EXPECT_THROW(w.meanNormalStress(0, 0.0), std::invalid_argument);
}

}  // namespace
