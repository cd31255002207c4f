// Deformable walls: a clamped cantilever of quadratic tetrahedra against Euler–Bernoulli,
// its tip deflection under its own weight (converging under refinement) and its first bending
// frequency. Label physics: the three sags take ~25 s.
#include <gtest/gtest.h>

#include <iostream>
#include <vector>

#include "cantilever.hpp"
#include "wall/tet_mesher.hpp"

using namespace wall;
using namespace pfsph_test;

TEST(ElasticBody, CantileverSagsLikeEulerBernoulliAndConvergesUnderRefinement) {
  const Real expected = eulerBernoulliSag(rubber(), 9.81);
  const Real coarse = sagOf(beamMesh(5, 1)), medium = sagOf(beamMesh(10, 1)), fine = sagOf(beamMesh(20, 2));
  std::cout << "cantilever sag / Euler-Bernoulli (" << expected * 1e3 << " mm): " << coarse / expected << " (5x1x1 cubes), "
            << medium / expected << " (10x1x1), " << fine / expected << " (20x2x2)\n";
  EXPECT_NEAR(fine / expected, 1.0, 0.10);
  // Converging: each refinement moves the answer less than the one before.
  EXPECT_LT(std::abs(fine - medium), std::abs(medium - coarse));
}

TEST(ElasticBody, CantileverSwingsAtTheEulerBernoulliFrequency) {
  // Released from its static sag (gravity and damping then off), the beam swings almost purely in
  // its first mode; the period is timed over two swings by the tip's passages through zero (a passage
  // counts once the tip has been beyond half the sag since the last one, so higher modes cannot add any).
  const ElasticMaterial m = rubber();
  ElasticBody beam(beamMesh(10, 1), m);
  beam.clamp(atTheWall);
  beam.setGravity(Vec3(0, 0, -9.81));
  beam.setDamping(2 * 2 * std::numbers::pi * eulerBernoulliFrequency(m));
  beam.advance(0.15);
  const Real sag = -tipDeflection(beam);
  beam.setGravity(Vec3::Zero());
  beam.setDamping(0);
  const Real h = beam.stableTimeStep();
  Real previous = tipDeflection(beam), t = 0;
  bool armed = true;
  std::vector<Real> passages;
  while (passages.size() < 5 && t < 1) {
    beam.step(h);
    t += h;
    const Real now = tipDeflection(beam);
    if (std::abs(now) > 0.5 * sag) armed = true;
    if (armed && (previous > 0) != (now > 0)) {
      passages.push_back(t - h * now / (now - previous));
      armed = false;
    }
    previous = now;
  }
  ASSERT_EQ(passages.size(), 5u);
  const Real frequency = 2 / (passages[4] - passages[0]);
  std::cout << "cantilever: first bending frequency " << frequency << " Hz, Euler-Bernoulli " << eulerBernoulliFrequency(m) << " Hz\n";
  EXPECT_NEAR(frequency / eulerBernoulliFrequency(m), 1.0, 0.10);
}

TEST(ElasticBody, CantileverMeshedByMesh3FromItsClosedPartSagsLikeEulerBernoulli) {
  // The path a deformable STL part takes: Mesh_3 on the closed part (unstructured quadratic
  // tetrahedra of size t/2), clamped by the nodes on its x = 0 face.
  const WallMesh part(boxSoup(Vec3::Zero(), Vec3(kLength, kThickness, kThickness)), {}, "beam");
  TetMeshOptions o;
  o.size = 0.5 * kThickness;
  const TetMesh mesh = tetMeshOf(part, o);
  const Real expected = eulerBernoulliSag(rubber(), 9.81), sag = sagOf(mesh);
  std::cout << "Mesh_3 cantilever (" << mesh.elements.size() << " quadratic tetrahedra): sag / Euler-Bernoulli " << sag / expected << "\n";
  EXPECT_NEAR(sag / expected, 1.0, 0.10);
}
