// The wall keeps an impacting drop in front of its face (issue criterion: no liquid particle more than
// 0.25 dx behind a wall face, and no guard bounce), reduced: R/dx = 8 through the impact and the start
// of the spreading (0.8 ms, the drop flattened to a film a few particles thick), and the example
// scenes on the curved parts of meshes/ at their own settings.
#include "wall_face_impact.hpp"

TEST(WallFaceImpact, ReducedDropStaysInFrontOfThePlate) { face_impact::expectDropStaysInFrontOfThePlate(8, 0.8e-3); }

// The demo: a drop falling at 1 m/s on the outside of a tube (meshes/pipe_straight.stl, 60°), 4 ms.
TEST(WallFaceImpact, TubeDemoStaysInFrontOfTheTube) { face_impact::expectInFrontOfTheWalls(face_impact::runExampleScene("impact_on_tube")); }

// The curved parts of the other examples: a drop inside the bore of meshes/pipe_elbow_90.stl, and one
// on the tube sheet and tubes of meshes/sg_tube_bundle.stl, each run to its end.
TEST(WallFaceImpact, ElbowSceneStaysInFrontOfTheElbow) {
  face_impact::expectInFrontOfTheWalls(face_impact::runExampleScene("droplet_on_elbow"));
}
TEST(WallFaceImpact, TubeBundleSceneStaysInFrontOfTheTubes) {
  face_impact::expectInFrontOfTheWalls(face_impact::runExampleScene("droplet_on_tube_bundle"));
}
