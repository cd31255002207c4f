#pragma once
//! `pfsph info`: what a scene will cost and whether its resolution suits its physics, before running it.
#include <string>

#include "scene_builder.hpp"

namespace pfsph_scene {

//! A readable report: particle counts per phase and wall, a memory estimate, the time step and the
//! limit that sets it, the droplet's dimensionless numbers, warnings, and what pfsph does not model.
std::string describeScene(const SceneDescription& scene, BuiltScene& built);

}  // namespace pfsph_scene
