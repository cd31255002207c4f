#pragma once
// How far a scene's liquid gets behind its walls' faces (measured to each wall's mesh), and how often
// the no-penetration guard has to put a particle back (sph/wall_crossing.hpp), checked every 10 steps
// to the end time: a water drop (R = 1 mm) hitting meshes/flat_plate.stl at 2.5 m/s on a 90° wall, a
// quarter by symmetry, at the scene defaults, and the example scenes on curved parts.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>

#include "scene_builder.hpp"
#include "scene_file.hpp"

namespace face_impact {

struct FaceImpactResult {
  double deepestBehindFace = 0;  //!< [dx], over the run
  sph::Vec3 deepestAt = sph::Vec3::Zero();  //!< where [m]
  double deepestTime = 0;         //!< and when [s]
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

//! Steps a built scene to `endTime`, checking its liquid against every fixed wall's mesh every 10 steps.
inline FaceImpactResult runAndMeasure(const pfsph_scene::SceneDescription& scene, pfsph_scene::BuiltScene& built,
                                      double endTime) {
  auto& solver = *built.solver;
  FaceImpactResult r;
  r.particles = static_cast<std::size_t>(solver.fluid().ownedCount());
  while (solver.time() < endTime) {
    for (int n = 0; n < 10; ++n) solver.step();
    int behind = 0;
    for (sph::Index i = 0; i < solver.fluid().ownedCount(); ++i) {
      const auto& x = solver.fluid().position[i];
      for (std::size_t k = 0; k < built.meshes.size(); ++k) {
        // A vessel's fluid is inside its mesh: behind its face is outside.
        if (built.meshes[k]->inside(x) == scene.walls[k].fluidInside) continue;
        ++behind;
        const double depth = built.meshes[k]->nearest(x).distance / scene.dx;
        if (depth > r.deepestBehindFace) r.deepestBehindFace = depth, r.deepestAt = x, r.deepestTime = solver.time();
      }
    }
    r.mostBehindFace = std::max(r.mostBehindFace, behind);
  }
  r.guardBounces = solver.wallReflections();
  return r;
}

inline FaceImpactResult impactOnPlate(int particlesPerRadius, double endTime) {
  const auto scene = pfsph_scene::loadSceneText(plateImpactScene(particlesPerRadius, endTime), "plate_impact_90.yaml");
  auto built = pfsph_scene::buildScene(scene);
  return runAndMeasure(scene, built, endTime);
}

//! An example scene (apps/scenes/NAME.yaml) run to its end time.
inline FaceImpactResult runExampleScene(const std::string& name) {
  const auto scene = pfsph_scene::loadScene(std::string(PFSPH_SCENE_DIR) + "/" + name + ".yaml");
  auto built = pfsph_scene::buildScene(scene);
  return runAndMeasure(scene, built, scene.endTime);
}

inline void expectInFrontOfTheWalls(const FaceImpactResult& r) {
  std::cout << r.particles << " particles: deepest " << r.deepestBehindFace << " dx behind a face (at "
            << r.deepestAt.transpose() << " m, t = " << r.deepestTime << " s), at most "
            << r.mostBehindFace << " behind one at once, " << r.guardBounces << " guard bounces\n";
  EXPECT_LE(r.deepestBehindFace, 0.25);
  EXPECT_EQ(r.guardBounces, 0);
}

//! The criterion: no liquid particle more than 0.25 dx behind the face, and no guard bounce.
inline void expectDropStaysInFrontOfThePlate(int particlesPerRadius, double endTime) {
  expectInFrontOfTheWalls(impactOnPlate(particlesPerRadius, endTime));
}

}  // namespace face_impact
