// The wall keeps an impacting drop in front of its face at the validation resolution: a 2.5 m/s impact on
// a 90° plate at R/dx = 16 through the spreading to 1.5 ms; no liquid particle more than 0.25 dx behind
// the face and no guard bounce (label validation).
#include "wall_face_impact.hpp"

TEST(WallFaceImpact, DropAtSixteenPerRadiusStaysInFrontOfThePlate) { face_impact::expectDropStaysInFrontOfThePlate(16, 1.5e-3); }
