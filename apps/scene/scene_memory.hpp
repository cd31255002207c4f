#pragma once
// How much memory a scene's run takes, estimated before the memory is taken: the particle counts
// from the scene's shapes before a particle is placed (to refuse the impossible at once), then the
// neighbour-list entries counted over the placed particles before a list is built. The per-item
// sizes are measured (tests/apps/memory_estimate.py checks the estimate against peak resident memory).
#include <string>

#include "scene_description.hpp"

namespace sph {
class Solver;
}
namespace wall {
class WallMesh;
}

namespace pfsph_scene {

//! Resident bytes of the program before a scene (code, libraries, HDF5 and CGAL state).
inline constexpr double kProcessBytes = 18e6;
//! Per fluid particle: its fields, the integrator's copies, the grid, its list row, the snapshot and
//! checkpoint images at output time; per mirror image: its fields and list row.
inline constexpr double kBytesPerFluidParticle = 700, kBytesPerMirrorImage = 150;
//! Per wall particle: its fields, the wall values, its grid and the list rows of the transpose.
inline constexpr double kBytesPerWallParticle = 340;
//! Per fluid-list entry: an index, with the room a list keeps as the particles rearrange.
inline constexpr double kBytesPerListEntry = 4 * 1.15;
//! Per fluid-to-wall entry: its index, its pair acceleration (3 doubles) and its place in the force
//! pass's grouping by wall particle (two indices); a near one is also an index of the transpose.
inline constexpr double kBytesPerFluidWallEntry = 4 + 24 + 8, kBytesPerNearFluidWallEntry = 4;

struct MemoryEstimate {
  double fluidRows = 0, mirrorRows = 0, wallParticles = 0, listEntries = 0, fluidWallEntries = 0, fluidWallNearEntries = 0;
  double bytes = 0;
};

//! Before any particle is placed: fluid particles from the bodies' volumes (a film's from its wall's
//! area), wall particles from the parts' areas; no list entries (so a lower bound).
MemoryEstimate estimateMemoryFromShapes(const SceneDescription& scene, double dx, int wallLayers,
                                        const std::vector<const wall::WallMesh*>& meshes);

//! Once the scene's particles and walls are in `solver`: its first lists counted (Solver::countListEntries).
MemoryEstimate estimateMemory(sph::Solver& solver, double wallParticles);

//! The memory this process could still take [bytes]: MemAvailable of /proc/meminfo, plus free swap
//! when `withSwap`; a negative value when that is unknown (then nothing is refused).
double availableMemory(bool withSwap);

}  // namespace pfsph_scene
