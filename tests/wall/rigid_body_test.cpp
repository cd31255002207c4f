// Free rigid bodies and DEM contact without fluid: mass properties from a closed mesh,
// torque-free motion, the pendulum on a hinge and on a fixed point, a sphere's rebound, a body at
// rest on a plate, and the angle at which a block starts to slide.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "wall/mass_properties.hpp"
#include "wall/mesh_wall.hpp"
#include "wall/rigid_body_system.hpp"

using namespace wall;

namespace {

constexpr Real kDx = 1e-3;
constexpr Real kSteel = 7800;

// A body's particles from its closed mesh, filled through (the path a scene takes).
ParticleWall particlesOf(const WallMesh& mesh, Real dx) {
  ParticleWall shape("body");
  MeshWallOptions o;
  o.spacing = dx;
  // Enough layers to fill the solid (the lattice is searched that far outside it too).
  o.layers = static_cast<int>(std::ceil(0.5 * mesh.bounds().sizes().minCoeff() / dx)) + 1;
  addMeshWall(shape, mesh, o);
  return shape;
}

// A lattice sphere (points (i + ½) dx from the centre would miss it: the centre sits on a lattice
// point so that the lowest particle is right below it), normals radial.
ParticleWall latticeSphere(const Vec3& centre, Real radius, Real dx) {
  ParticleWall shape("sphere");
  const int n = static_cast<int>(radius / dx);
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -n; k <= n; ++k) {
        const Vec3 r(i * dx, j * dx, k * dx);
        if (r.norm() > radius - 0.5 * dx) continue;
        shape.add(centre + r, r.norm() > 0 ? Vec3(r.normalized()) : Vec3::UnitZ(), dx * dx * dx, 0);
      }
  return shape;
}

ContactLaw law(Real stiffness, Real restitution, Real friction) {
  ContactLaw c;
  c.normalStiffness = stiffness;
  c.restitution = restitution;
  c.friction = friction;
  c.radius = 0.5 * kDx;
  return c;
}

}  // namespace

TEST(MassProperties, ClosedMeshMatchesTheBoxFormulaAndMovesWithThePlacement) {
  const Vec3 lo(0.1, -0.2, 0.3), hi(0.5, 0.4, 0.5);
  const MassProperties exact = boxMassProperties(lo, hi, kSteel);
  const MassProperties p = massPropertiesOf(WallMesh(boxSoup(lo, hi), {}, "box"), kSteel);
  EXPECT_NEAR(p.mass / exact.mass, 1.0, 1e-12);
  EXPECT_LT((p.centre - exact.centre).norm(), 1e-12);
  EXPECT_LT((p.inertia - exact.inertia).norm(), 1e-12 * exact.inertia.norm());
  // Turned by 30° about x: the inertia turns with it, R I Rᵀ.
  Placement turned;
  turned.rotation = Eigen::AngleAxisd(std::numbers::pi / 6, Vec3::UnitX()).toRotationMatrix();
  const MassProperties q = massPropertiesOf(WallMesh(boxSoup(lo, hi), turned, "box"), kSteel);
  EXPECT_LT((q.centre - turned.rotation * exact.centre).norm(), 1e-12);
  const Eigen::Matrix3d expected = turned.rotation * exact.inertia * turned.rotation.transpose();
  EXPECT_LT((q.inertia - expected).norm(), 1e-12 * exact.inertia.norm());
  // A 256-sided prism against the cylinder: I_axis = m R²/2 to the prism's (1 − ...) within 1e-3.
  const Real R = 0.05, L = 0.2;
  const MassProperties c = massPropertiesOf(WallMesh(cylinderSoup(Vec3::Zero(), Vec3(0, 0, L), R, 256), {}, "tube"), 1000);
  const Real m = 1000 * std::numbers::pi * R * R * L;
  EXPECT_NEAR(c.mass / m, 1.0, 1e-3);
  EXPECT_NEAR(c.inertia(2, 2) / (0.5 * m * R * R), 1.0, 1e-3);
  EXPECT_NEAR(c.inertia(0, 0) / (m * (3 * R * R + L * L) / 12), 1.0, 1e-3);
  EXPECT_NEAR(c.centre.z(), 0.5 * L, 1e-12);
  EXPECT_THROW(massPropertiesOf(WallMesh(boxSoup(lo, hi), {}, "box"), 0), std::invalid_argument);
}

TEST(RigidBody, TorqueFreeTopKeepsItsAngularMomentumAndEnergy) {
  // An asymmetric box spinning near its intermediate axis: the unstable case that tumbles.
  RigidBody body(boxMassProperties(Vec3::Zero(), Vec3(0.1, 0.2, 0.3), 1000));
  body.setVelocity(Vec3(0.1, 0, 0), Vec3(0.01, 3.0, 0.02));
  const Vec3 L0 = body.state().angularMomentum;
  const Real E0 = body.kineticEnergy();
  Real worstEnergy = 0;
  for (int s = 0; s < 20000; ++s) {
    body.kick(0.5e-3, Vec3::Zero(), Vec3::Zero());
    body.drift(1e-3);
    body.kick(0.5e-3, Vec3::Zero(), Vec3::Zero());
    worstEnergy = std::max(worstEnergy, std::abs(body.kineticEnergy() / E0 - 1));
  }
  EXPECT_LT((body.state().angularMomentum - L0).norm(), 1e-14);
  EXPECT_LT(worstEnergy, 1e-3);
  EXPECT_NEAR(body.state().orientation.norm(), 1.0, 1e-12);
  EXPECT_NEAR(body.state().centre.x(), 0.05 + 0.1 * 20, 1e-12);
}

// The compound pendulum: T = 4 √(I_p / (m g d)) K(sin(θ0/2)) for an amplitude θ0.
namespace {
Real pendulumPeriod(const Joint& joint) {
  const Vec3 lo(-0.01, -0.08, -0.01), hi(0.01, 0.0, 0.01);
  const WallMesh rod(boxSoup(lo, hi), {}, "rod");
  const MassProperties m = massPropertiesOf(rod, kSteel);
  const Vec3 g(0, -9.81, 0);
  ParticleWall shape = particlesOf(rod, 0.01);
  RigidBodySystem system(law(1e6, 0.5, 0.5), g);
  system.addBody(m, shape, joint);
  // Swing it out by 10° about z through the pivot, then let it go from rest.
  RigidBodyState s = system.body(0).state();
  const Real theta0 = 10 * std::numbers::pi / 180;
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(theta0, Vec3::UnitZ()));
  s.centre = joint.point + s.orientation.toRotationMatrix() * (m.centre - joint.point);
  system.body(0).setState(s);
  const Real dt = 1e-4;
  Real t = 0, previousX = s.centre.x(), firstCrossing = -1;
  int crossings = 0;
  while (crossings < 5 && t < 10) {
    system.advance(t, dt);
    t += dt;
    const Real x = system.body(0).state().centre.x();
    if ((x > 0) != (previousX > 0)) {
      const Real crossing = t - dt * x / (x - previousX);  // linear interpolation of the zero
      if (crossings == 0) firstCrossing = crossing;
      ++crossings;
      if (crossings == 5) return (crossing - firstCrossing) / 2;  // four half periods
    }
    previousX = x;
  }
  return -1;
}

Real exactPendulumPeriod() {
  const Vec3 lo(-0.01, -0.08, -0.01), hi(0.01, 0.0, 0.01);
  const MassProperties m = boxMassProperties(lo, hi, kSteel);
  const Vec3 pivot(0, -0.005, 0);
  const Real ip = m.inertiaAbout(pivot)(2, 2), d = (m.centre - pivot).norm();
  return 4 * std::sqrt(ip / (m.mass * 9.81 * d)) * std::comp_ellint_1(std::sin(5 * std::numbers::pi / 180));
}
}  // namespace

TEST(RigidBody, PendulumOnAHingeKeepsItsPeriod) {
  Joint hinge;
  hinge.kind = Joint::Kind::Hinge;
  hinge.point = Vec3(0, -0.005, 0);
  hinge.axis = Vec3::UnitZ();
  const Real exact = exactPendulumPeriod(), measured = pendulumPeriod(hinge);
  std::cout << "hinge pendulum: period " << measured << " s against " << exact << " s\n";
  EXPECT_NEAR(measured / exact, 1.0, 0.01);  // the required 1 %
}

TEST(RigidBody, PendulumOnAFixedPointSwingsInItsPlaneWithTheSamePeriod) {
  Joint point;
  point.kind = Joint::Kind::FixedPoint;
  point.point = Vec3(0, -0.005, 0);
  const Real exact = exactPendulumPeriod(), measured = pendulumPeriod(point);
  std::cout << "fixed-point pendulum: period " << measured << " s against " << exact << " s\n";
  EXPECT_NEAR(measured / exact, 1.0, 0.01);
}

TEST(DemContact, SphereDroppedOnAPlateReboundsWithTheSetRestitution) {
  for (const Real e : {0.3, 0.6, 0.9}) {
    const Real radius = 5 * kDx;
    const Vec3 centre(0, 0, radius + 2 * kDx);
    ParticleWall sphere = latticeSphere(centre, radius, kDx);
    MassProperties m;
    m.mass = kSteel * 4.0 / 3 * std::numbers::pi * std::pow(radius, 3);
    m.centre = centre;
    m.inertia = 0.4 * m.mass * radius * radius * Eigen::Matrix3d::Identity();
    // Stiff enough that a 0.5 m/s impact on one particle compresses it by 1 % of dx.
    const Real v = 0.5, stiffness = m.mass * std::pow(v / (0.01 * kDx), 2);
    RigidBodySystem system(law(stiffness, e, 0.3), Vec3(0, 0, -9.81));
    system.addBody(m, sphere);
    system.addSurface(std::make_shared<PlaneSurface>(Vec3::Zero(), Vec3::UnitZ()));
    system.body(0).setVelocity(Vec3(0, 0, -v), Vec3::Zero());
    Real t = 0, before = 0, after = 0;
    bool touched = false;
    const Real dt = 2e-5;
    while (t < 0.05) {
      const Real vz = system.body(0).centreVelocity().z();
      system.advance(t, dt);
      t += dt;
      if (!touched && system.openContacts() > 0) {
        touched = true;
        before = vz;
      } else if (touched && system.openContacts() == 0) {
        after = system.body(0).centreVelocity().z();
        break;
      }
    }
    ASSERT_TRUE(touched);
    const Real measured = -after / before;
    std::cout << "restitution set " << e << ", measured " << measured << " (" << system.lastSubsteps()
              << " sub-steps per step)\n";
    EXPECT_NEAR(measured / e, 1.0, 0.05);  // the required 5 %
  }
}

namespace {
struct SlidingBlock {
  std::unique_ptr<ParticleWall> shape;
  std::unique_ptr<RigidBodySystem> system;
  Real dt = 1e-4;
};

// A flat steel block (8 × 8 × 2 dx) resting on the plane z = 0 with gravity tilted by `angle` in x–z.
SlidingBlock blockOnSlope(Real angleDeg, Real friction) {
  const Real a = angleDeg * std::numbers::pi / 180;
  const Vec3 g = 9.81 * Vec3(std::sin(a), 0, -std::cos(a));
  const Vec3 lo(0, 0, 0), hi(8 * kDx, 8 * kDx, 2 * kDx);
  const WallMesh block(boxSoup(lo, hi), {}, "block");
  const MassProperties m = massPropertiesOf(block, kSteel);
  // Resting on 64 particles, the weight compresses each by 1e-3 dx.
  const Real stiffness = m.mass * 9.81 / (64 * 1e-3 * kDx);
  SlidingBlock s;
  s.system = std::make_unique<RigidBodySystem>(law(stiffness, 0.3, friction), g);
  s.shape = std::make_unique<ParticleWall>(particlesOf(block, kDx));
  s.system->addBody(m, *s.shape);
  s.system->addSurface(std::make_shared<PlaneSurface>(Vec3::Zero(), Vec3::UnitZ()));
  return s;
}

// Lets the block settle on the slope for 0.02 s, then returns how far it moves in the next 0.1 s and
// its mean acceleration along the slope over that time.
struct Slide {
  Real distance, acceleration;
};
Slide slideOnSlope(Real angleDeg, Real friction) {
  SlidingBlock s = blockOnSlope(angleDeg, friction);
  Real t = 0;
  for (int k = 0; k < 200; ++k, t += s.dt) s.system->advance(t, s.dt);
  const Real x0 = s.system->body(0).state().centre.x(), v0 = s.system->body(0).centreVelocity().x();
  for (int k = 0; k < 1000; ++k, t += s.dt) s.system->advance(t, s.dt);
  const Real v1 = s.system->body(0).centreVelocity().x();
  return {s.system->body(0).state().centre.x() - x0, (v1 - v0) / (1000 * s.dt)};
}
}  // namespace

TEST(DemContact, BodyRestingOnAPlateDoesNotCreep) {
  SlidingBlock s = blockOnSlope(0, 0.5);
  Real t = 0;
  for (int k = 0; k < 2000; ++k, t += s.dt) s.system->advance(t, s.dt);
  const Vec3 settled = s.system->body(0).state().centre;
  for (int k = 0; k < 1000; ++k, t += s.dt) s.system->advance(t, s.dt);
  const Real creep = (s.system->body(0).state().centre - settled).norm();
  std::cout << "resting block: moved " << creep / kDx << " dx over 1000 steps, "
            << s.system->openContacts() << " contacts\n";
  EXPECT_LT(creep, 0.01 * kDx);  // the required 0.01 dx per 1000 steps
  EXPECT_EQ(s.system->openContacts(), 64u);
}

TEST(DemContact, BlockStartsToSlideAtTheFrictionAngle) {
  const Real friction = 0.5, angle = std::atan(friction) * 180 / std::numbers::pi;  // 26.57°
  // Below the friction angle by 2° the block holds; above it by 2° it slides as a block under
  // Coulomb friction, with acceleration g (sin α − μ cos α).
  const Slide below = slideOnSlope(angle - 2, friction), above = slideOnSlope(angle + 2, friction);
  const Real a = (angle + 2) * std::numbers::pi / 180;
  const Real expected = 9.81 * (std::sin(a) - friction * std::cos(a));
  std::cout << "block on a slope: moved " << below.distance / kDx << " dx in 0.1 s at " << angle - 2 << " deg; at "
            << angle + 2 << " deg it slides at " << above.acceleration << " m/s² (Coulomb " << expected << ")\n";
  EXPECT_LT(std::abs(below.distance), 0.01 * kDx);
  EXPECT_GT(above.distance, 1 * kDx);
  EXPECT_NEAR(above.acceleration / expected, 1.0, 0.05);
}

TEST(RigidBodySystem, RestartResumesBitForBitWithTheContactSprings) {
  SlidingBlock a = blockOnSlope(20, 0.5);
  Real t = 0;
  for (int k = 0; k < 300; ++k, t += a.dt) a.system->advance(t, a.dt);
  const RigidBodySystem::Snapshot saved = a.system->snapshot();
  EXPECT_GT(saved.springs.size(), 0u);
  SlidingBlock b = blockOnSlope(20, 0.5);
  b.system->restore(saved);
  for (int k = 0; k < 300; ++k, t += a.dt) {
    a.system->advance(t, a.dt);
    b.system->advance(t, b.dt);
  }
  EXPECT_EQ(a.system->body(0).state().centre, b.system->body(0).state().centre);
  EXPECT_EQ(a.system->body(0).state().angularMomentum, b.system->body(0).state().angularMomentum);
}

TEST(RigidBodySystem, SavedStateArraysResumeBitForBitAndMisfitsAreNamed) {
  // The checkpoint file's path: the state as named arrays (sph::WallState), not the Snapshot.
  SlidingBlock a = blockOnSlope(20, 0.5);
  Real t = 0;
  for (int k = 0; k < 300; ++k, t += a.dt) a.system->advance(t, a.dt);
  const sph::WallState saved = a.system->saveState();
  ASSERT_GT(saved.arrays.at("spring").size(), 0u);
  EXPECT_EQ(saved.arrays.at("state").size(), 13u);
  SlidingBlock b = blockOnSlope(20, 0.5);
  b.system->restoreState(saved);
  EXPECT_EQ(b.system->openContacts(), a.system->openContacts());
  for (int k = 0; k < 300; ++k, t += a.dt) {
    a.system->advance(t, a.dt);
    b.system->advance(t, b.dt);
  }
  EXPECT_EQ(a.system->body(0).state().centre, b.system->body(0).state().centre);
  EXPECT_EQ(a.system->body(0).state().velocity, b.system->body(0).state().velocity);
  EXPECT_EQ(a.system->body(0).state().angularMomentum, b.system->body(0).state().angularMomentum);

  const auto refusal = [&](sph::WallState state) {
    try {
      blockOnSlope(20, 0.5).system->restoreState(state);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal({}).find("no state of the 1 free bodies"), std::string::npos);
  sph::WallState shortened = saved;
  shortened.arrays["state"].pop_back();
  EXPECT_NE(refusal(shortened).find("array 'state' holds 12 numbers"), std::string::npos);
  sph::WallState missing = saved;
  missing.arrays.erase("fluid_torque");
  EXPECT_NE(refusal(missing).find("no array 'fluid_torque'"), std::string::npos);
  sph::WallState badKey = saved;
  badKey.arrays["spring_key_low"][0] = 0.5;
  EXPECT_NE(refusal(badKey).find("is no 32-bit index"), std::string::npos);
  sph::WallState badTurn = saved;
  badTurn.arrays["state"][6] = 2;
  EXPECT_NE(refusal(badTurn).find("no unit quaternion"), std::string::npos);
}

TEST(DemContact, TwoFreeSpheresCollideWithTheSetRestitutionAndKeepTheirMomentum) {
  // Head-on, no gravity, the second sphere twice as dense: the contact forces are equal and opposite,
  // so momentum and angular momentum about the origin are kept, and the relative speed reverses by e.
  const Real radius = 4 * kDx, e = 0.7;
  std::vector<std::unique_ptr<ParticleWall>> shapes;
  RigidBodySystem system(law(1e5, e, 0.3), Vec3::Zero());
  for (const Real side : {-1.0, 1.0}) {
    // Off-centre by dx/2 in y, so that the contact also turns them.
    const Vec3 centre(side * (radius + kDx), side * 0.25 * kDx, 0);
    MassProperties m;
    m.mass = (side > 0 ? 2 : 1) * kSteel * 4.0 / 3 * std::numbers::pi * std::pow(radius, 3);
    m.centre = centre;
    m.inertia = 0.4 * m.mass * radius * radius * Eigen::Matrix3d::Identity();
    shapes.push_back(std::make_unique<ParticleWall>(latticeSphere(centre, radius, kDx)));
    system.addBody(m, *shapes.back());
  }
  system.body(0).setVelocity(Vec3(0.4, 0, 0), Vec3::Zero());
  system.body(1).setVelocity(Vec3(-0.1, 0, 0), Vec3::Zero());
  const auto momentum = [&]() -> Vec3 { return system.body(0).momentum() + system.body(1).momentum(); };
  const auto angularMomentum = [&]() -> Vec3 {
    Vec3 total = Vec3::Zero();
    for (std::size_t b = 0; b < 2; ++b) {
      const RigidBody& body = system.body(b);
      total += body.state().centre.cross(body.momentum()) + body.state().angularMomentum;
    }
    return total;
  };
  const Vec3 p0 = momentum(), l0 = angularMomentum();
  const Real approach = 0.5;
  Real t = 0;
  bool touched = false;
  for (int k = 0; k < 20000; ++k, t += 2e-5) {
    system.advance(t, 2e-5);
    if (system.openContacts() > 0) touched = true;
    if (touched && system.openContacts() == 0) break;
  }
  ASSERT_TRUE(touched);
  const Real separation = system.body(1).centreVelocity().x() - system.body(0).centreVelocity().x();
  std::cout << "two spheres: restitution " << separation / approach << " (set " << e << "), momentum change "
            << (momentum() - p0).norm() / p0.norm() << ", angular momentum change " << (angularMomentum() - l0).norm() << "\n";
  EXPECT_LT((momentum() - p0).norm(), 1e-12 * p0.norm());
  EXPECT_LT((angularMomentum() - l0).norm(), 1e-12 * (l0.norm() + p0.norm() * radius));
  EXPECT_NEAR(separation / approach / e, 1.0, 0.05);
}
