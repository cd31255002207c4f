#pragma once
// The cantilever of the deformable-wall tests and its Euler–Bernoulli answers.
#include <cmath>
#include <numbers>

#include "wall/elastic_body.hpp"

namespace pfsph_test {

using namespace wall;

// A rubber-like cantilever 100 × 10 × 10 mm, clamped at x = 0: slender (L/t = 10) and soft enough
// that its sag under gravity, 1.5 mm, stays in the linear range.
inline constexpr Real kLength = 0.1, kThickness = 0.01;
inline ElasticMaterial rubber() {
  ElasticMaterial m;
  m.density = 1000;
  m.youngModulus = 1e7;
  m.poissonRatio = 0.3;
  return m;
}
inline TetMesh beamMesh(int alongLength, int acrossThickness) {
  return quadraticTetMesh(boxTetMesh(Vec3(0, 0, 0), Vec3(kLength, kThickness, kThickness),
                                     {alongLength, acrossThickness, acrossThickness}));
}
// Euler–Bernoulli: tip deflection q L⁴/(8 E I) under the weight q = ρ g A per length, and the first
// bending frequency (β1 L)²/(2π) √(E I/(ρ A L⁴)), β1 L = 1.8751.
inline Real eulerBernoulliSag(const ElasticMaterial& m, Real g) {
  const Real area = kThickness * kThickness, inertia = std::pow(kThickness, 4) / 12;
  return m.density * g * area * std::pow(kLength, 4) / (8 * m.youngModulus * inertia);
}
inline Real eulerBernoulliFrequency(const ElasticMaterial& m) {
  const Real area = kThickness * kThickness, inertia = std::pow(kThickness, 4) / 12;
  return 1.8751 * 1.8751 / (2 * std::numbers::pi) * std::sqrt(m.youngModulus * inertia / (m.density * area * std::pow(kLength, 4)));
}
inline Real tipDeflection(const ElasticBody& body) {
  Real sum = 0;
  int count = 0;
  for (std::size_t i = 0; i < body.nodeCount(); ++i)
    if (body.mesh().nodes[i].x() > kLength - 1e-9) {
      sum += body.displacement(i).z();
      ++count;
    }
  return sum / count;
}
inline bool atTheWall(const Vec3& x) { return x.x() < 1e-9; }

// The static sag under gravity by dynamic relaxation: damping 2 ω1 takes the first mode critically.
inline Real sagOf(const TetMesh& mesh) {
  ElasticMaterial m = rubber();
  m.massDamping = 2 * 2 * std::numbers::pi * eulerBernoulliFrequency(m);
  ElasticBody beam(mesh, m);
  beam.clamp(atTheWall);
  beam.setGravity(Vec3(0, 0, -9.81));
  beam.advance(0.15);
  return -tipDeflection(beam);
}

}  // namespace pfsph_test
