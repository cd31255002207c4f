#pragma once
//! Sizes a checked scene must stay within before anything is allocated for it: a dx far too small for
//! its bodies (a typo, mm for m) would otherwise run for ever or exhaust memory, and coordinates far
//! from the origin in units of dx would overflow the lattice indices.
#include "scene_description.hpp"

namespace pfsph_scene {

inline constexpr double kMaxParticles = 2147483647.0;  // sph::Index is 32-bit
inline constexpr double kMaxLatticeIndex = 1e12;       // |x| / dx, far inside a 64-bit index
inline constexpr double kMaxSnapshots = 1e5;
inline constexpr double kMaxSeriesRows = 1e6;

//! Throws SceneError naming the file, the line and the key of the value that is out of bounds.
void checkSceneLimits(const SceneDescription& scene);

}  // namespace pfsph_scene
