#pragma once
//! The last line of defence of a particle wall: a fluid particle found to have gone through the
//! wall's first layer is put back by an elastic bounce, like AQUAgpusph's "elastic bounce"
//! boundary. (Only removing the approaching velocity, an inelastic constraint, leaves the particle
//! on the surface, where a wetting wall's pull takes it across again next step: forty times the
//! bounces, and a faster-spreading drop.)
//!
//! The wall's pressure (Adami, Hu & Adams 2012) and the pairwise force's short-range repulsion keep
//! the fluid out, but neither is a hard barrier: wall particles are fixed, so a fluid particle that
//! squeezes through a gap of the first layer sits among them with no net force pushing it back, and
//! a wetting wall's adhesion pulls it further in. At θ0 = 30° and R/dx = 10 a spreading drop had
//! lost 5 % of its particles into the plate by t = 1.2 τ, some of them through all four layers.
#include <span>

#include "sph/domain.hpp"
#include "sph/types.hpp"
#include "sph/wall_neighbourhood.hpp"

namespace sph {

//! For each of the particles `position[i]` with a wall neighbour in `wall.fluidToWall.near(i)`: the
//! nearest wall particle k stands for the surface point s = x_k + depth_k n_k and its tangent
//! plane; the guard plane lies one spacing Δ_k = V_k^(1/dim) behind it, between the first layer's
//! centres and the second's. If the particle lies behind the guard plane (n·(x − s) < −Δ_k) and
//! within the wall particle's own patch (tangential offset below 0.75 Δ_k, so that fluid beside a
//! convex edge, whose nearest wall particle stands for the other face, is left alone), its position
//! is mirrored across the guard plane and its velocity's normal part relative to the wall, if
//! approaching, reversed.
//!
//! Why not nearer the surface: on a wetting wall the contact line's particles settle in the hollows
//! over the first layer and in its holes (sessile drops at R0/dx = 8 without the guard: at 90°, 8
//! of 544 particles up to 0.42 dx behind the surface; at 60°, 10 in the first layer's plane,
//! 0.50–0.58 dx behind it), and that is where they rest. A guard at the surface bounced the 90°
//! drop's contact line 6866 times in 30 ms and spread it to 77.6° instead of 79.9°; one at the
//! first layer's centres made the 60° drop's resting particles chatter (4574 bounces, max |u| 0.46
//! √(σ/ρR0) against 0.03). With the plane one spacing deep, none of these drops is touched (0
//! bounces at 30°, 60°, 90°), while a particle that has gone through the first layer, as in a fast
//! spreading or impact, is put back. The momentum it loses, m Δu, goes to that wall particle as the
//! force m Δu / dt added to `wall.force` (the force the wall receives for this step), so fluid and
//! wall still balance. Does nothing for a wall without depths. Returns how many particles were put
//! back.
long long reflectOutOfWall(std::span<Vec3> position, std::span<Vec3> velocity, std::span<const Real> mass,
                           WallNeighbourhood& wall, const Domain& domain, int dimension, Real dt);

}  // namespace sph
