// The wall keeps an impacting drop in front of its face (issue criterion: no liquid particle more than
// 0.25 dx behind a wall face, and no guard bounce), reduced: R/dx = 8 through the impact and the start
// of the spreading (0.8 ms, the drop flattened to a film a few particles thick).
#include <gtest/gtest.h>

#include <iostream>

#include "wall_face_impact.hpp"

TEST(WallFaceImpact, ReducedDropStaysInFrontOfThePlate) {
  const auto r = face_impact::impactOnPlate(8, 0.8e-3);
  std::cout << r.particles << " particles: deepest " << r.deepestBehindFace << " dx behind the face, at most "
            << r.mostBehindFace << " behind it at once, " << r.guardBounces << " guard bounces\n";
  EXPECT_LE(r.deepestBehindFace, 0.25);
  EXPECT_EQ(r.guardBounces, 0);
}
