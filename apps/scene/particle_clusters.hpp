#pragma once
//! Groups particles into clusters: two particles belong to one cluster when a chain of particles
//! joins them with no link longer than `link`. The time series measures a droplet by its largest
//! cluster, so that satellites and stray particles thrown off a rim do not count as its extent.
#include <span>
#include <vector>

#include "sph/types.hpp"

namespace pfsph_scene {

//! The indices (into `points`) of the largest cluster, in increasing order; empty for no points.
//! Ties go to the cluster holding the lowest index.
std::vector<std::size_t> largestCluster(std::span<const sph::Vec3> points, sph::Real link);

}  // namespace pfsph_scene
