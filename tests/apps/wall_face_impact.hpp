#pragma once
// A water drop (R = 1 mm) hitting meshes/flat_plate.stl at 2.5 m/s on a 90° wall, a quarter by
// symmetry, at the scene defaults: how far its particles get behind the plate's face, and how often
// the no-penetration guard has to put one back (sph/wall_crossing.hpp). The drop's particles are
// checked every 10 steps until `endTime`.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>

#include "scene_builder.hpp"
#include "scene_file.hpp"

namespace face_impact {

struct FaceImpactResult {
  double deepestBehindFace = 0;  //!< [dx], over the run
  int mostBehindFace = 0;        //!< most particles behind the face at one check
  long long guardBounces = 0;
  std::size_t particles = 0;
};

inline std::string plateImpactScene(int particlesPerRadius, double endTime) {
  return std::string(R"(name: plate_impact_90
fluids:
  - {name: water, preset: water_20C}
bodies:
  - {shape: sphere, fluid: water, diameter: 2.0e-3, centre: [0.0, 0.0, 1.1e-3], velocity: [0.0, 0.0, -2.5]}
walls:
  - {name: plate, stl: )") + PFSPH_MESH_DIR + R"(/flat_plate.stl, contact_angle: 90}
symmetry:
  - {axis: x, at: 0.0, fluid_side: "+"}
  - {axis: y, at: 0.0, fluid_side: "+"}
resolution:
  particles_per_radius: )" + std::to_string(particlesPerRadius) + R"(
gravity: [0.0, 0.0, -9.81]
end_time: )" + std::to_string(endTime) + R"(
output: {directory: plate_impact_90, interval: 1.0}
domain:
  lower: [0.0, 0.0, -0.6e-3]
  upper: [5.0e-3, 5.0e-3, 3.0e-3]
)";
}

inline FaceImpactResult impactOnPlate(int particlesPerRadius, double endTime) {
  const auto scene = pfsph_scene::loadSceneText(plateImpactScene(particlesPerRadius, endTime), "plate_impact_90.yaml");
  auto built = pfsph_scene::buildScene(scene);
  auto& solver = *built.solver;
  const wall::WallMesh& plate = *built.meshes.at(0);
  const double dx = scene.dx;
  FaceImpactResult r;
  r.particles = static_cast<std::size_t>(solver.fluid().ownedCount());
  while (solver.time() < endTime) {
    for (int n = 0; n < 10; ++n) solver.step();
    int behind = 0;
    for (sph::Index i = 0; i < solver.fluid().ownedCount(); ++i) {
      const auto& x = solver.fluid().position[i];
      if (!plate.inside(x)) continue;
      ++behind;
      r.deepestBehindFace = std::max(r.deepestBehindFace, plate.nearest(x).distance / dx);
    }
    r.mostBehindFace = std::max(r.mostBehindFace, behind);
  }
  r.guardBounces = solver.wallReflections();
  return r;
}

//! The issue's criterion: no liquid particle more than 0.25 dx behind the face, and no guard bounce.
inline void expectDropStaysInFrontOfThePlate(int particlesPerRadius, double endTime) {
  const auto r = impactOnPlate(particlesPerRadius, endTime);
  std::cout << r.particles << " particles: deepest " << r.deepestBehindFace << " dx behind the face, at most "
            << r.mostBehindFace << " behind it at once, " << r.guardBounces << " guard bounces\n";
  EXPECT_LE(r.deepestBehindFace, 0.25);
  EXPECT_EQ(r.guardBounces, 0);
}

}  // namespace face_impact
