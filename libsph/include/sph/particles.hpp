#pragma once
//! Fluid particle storage: a structure of arrays, one entry per particle.
//!
//! The first ownedCount() entries are the particles this object owns and advances in time; entries
//! after them are halo copies of another owner's particles (filled by a halo exchange, later by MPI),
//! read by the force loops but never integrated. With no halo, ownedCount() == size().
#include <span>
#include <vector>

#include "sph/types.hpp"

namespace sph {

class FluidParticles {
 public:
  //! Appends one owned particle (before any halo entry) and returns its index.
  Index add(const Vec3& position, const Vec3& velocity, Real mass, int phase, GlobalId id);

  Index size() const { return static_cast<Index>(position.size()); }
  Index ownedCount() const { return owned_; }
  //! Drops all halo entries, keeping the owned particles.
  void clearHalo();
  //! Appends a halo copy (not integrated); position/velocity/density/pressure come from the owner.
  Index addHalo(const Vec3& position, const Vec3& velocity, Real mass, int phase, GlobalId id);

  //! Reorders the owned particles so that new index k holds old index order[k] (a permutation of
  //! 0..ownedCount()-1). Every per-particle array moves together.
  void permute(std::span<const Index> order);
  //! Removes the owned particles whose `keep` entry is 0 (one entry per owned particle), keeping the
  //! order of the rest; the halo must be empty. Returns how many were removed.
  Index removeOwned(std::span<const char> keep);

  // Per-particle fields (SoA). Public so that force loops read them without accessor noise; the
  // sizes are kept equal by add/addHalo/permute, the only functions that change them.
  std::vector<Vec3> position;      //!< x [m]
  std::vector<Vec3> velocity;      //!< u [m/s]
  std::vector<Vec3> acceleration;  //!< du/dt [m/s²] from the latest force evaluation
  std::vector<Real> density;       //!< ρ [kg/m³], by summation (seed eq. 4) or integrated (continuity)
  std::vector<Real> densityRate;   //!< dρ/dt [kg/m³/s] of the continuity equation (0 with summation)
  std::vector<Real> pressure;      //!< p [Pa], Tait (seed eq. 8)
  std::vector<Real> mass;          //!< m [kg] (per unit depth in 2D)
  std::vector<int> phase;          //!< index into the MaterialTable
  std::vector<GlobalId> id;        //!< identity, unchanged by reordering

 private:
  void resizeAll(std::size_t n);
  Index owned_ = 0;
};

}  // namespace sph
