#include "sph/particles.hpp"

#include <stdexcept>

namespace sph {

namespace {
// field[k] <- field[order[k]] for k < order.size(), in place, cycle by cycle: a reorder then needs
// no second copy of each array (a copy per field, freed again, left the heap fragmented).
template <class T>
void permuteInPlace(std::vector<T>& field, std::span<const Index> order, std::vector<bool>& placed) {
  placed.assign(order.size(), false);
  for (std::size_t start = 0; start < order.size(); ++start) {
    if (placed[start]) continue;
    const T carried = field[start];
    for (std::size_t k = start;;) {
      placed[k] = true;
      const auto from = static_cast<std::size_t>(order[k]);
      if (from == start) {
        field[k] = carried;
        break;
      }
      field[k] = field[from];
      k = from;
    }
  }
}
}  // namespace

Index FluidParticles::add(const Vec3& x, const Vec3& u, Real m, int ph, GlobalId pid) {
  if (size() != owned_) throw std::logic_error("FluidParticles::add: owned particles must be added before halo copies");
  const Index i = addHalo(x, u, m, ph, pid);
  ++owned_;
  return i;
}

Index FluidParticles::addHalo(const Vec3& x, const Vec3& u, Real m, int ph, GlobalId pid) {
  position.push_back(x);
  velocity.push_back(u);
  acceleration.push_back(Vec3::Zero());
  density.push_back(0);
  densityRate.push_back(0);
  pressure.push_back(0);
  mass.push_back(m);
  phase.push_back(ph);
  id.push_back(pid);
  return size() - 1;
}

void FluidParticles::clearHalo() { resizeAll(static_cast<std::size_t>(owned_)); }

void FluidParticles::resizeAll(std::size_t n) {
  position.resize(n);
  velocity.resize(n);
  acceleration.resize(n);
  density.resize(n);
  densityRate.resize(n);
  pressure.resize(n);
  mass.resize(n);
  phase.resize(n);
  id.resize(n);
}

void FluidParticles::permute(std::span<const Index> order) {
  if (order.size() != static_cast<std::size_t>(owned_))
    throw std::invalid_argument("FluidParticles::permute: order must cover every owned particle");
  std::vector<bool> placed(order.size(), false);
  for (const Index from : order) {  // a repeated or missing index would break the cycles
    if (from < 0 || from >= owned_ || placed[static_cast<std::size_t>(from)])
      throw std::invalid_argument("FluidParticles::permute: order is not a permutation of the owned particles");
    placed[static_cast<std::size_t>(from)] = true;
  }
  permuteInPlace(position, order, placed);
  permuteInPlace(velocity, order, placed);
  permuteInPlace(acceleration, order, placed);
  permuteInPlace(density, order, placed);
  permuteInPlace(densityRate, order, placed);
  permuteInPlace(pressure, order, placed);
  permuteInPlace(mass, order, placed);
  permuteInPlace(phase, order, placed);
  permuteInPlace(id, order, placed);
}

Index FluidParticles::removeOwned(std::span<const char> keep) {
  if (size() != owned_) throw std::logic_error("FluidParticles::removeOwned: clear the halo first");
  if (keep.size() != static_cast<std::size_t>(owned_))
    throw std::invalid_argument("FluidParticles::removeOwned: one keep flag per owned particle");
  std::vector<Index> kept;
  for (Index i = 0; i < owned_; ++i)
    if (keep[static_cast<std::size_t>(i)]) kept.push_back(i);
  const Index removed = owned_ - static_cast<Index>(kept.size());
  if (removed == 0) return 0;
  std::vector<Index> order = kept;  // kept first, in order, then the removed ones
  for (Index i = 0; i < owned_; ++i)
    if (!keep[static_cast<std::size_t>(i)]) order.push_back(i);
  permute(order);
  owned_ = static_cast<Index>(kept.size());
  resizeAll(static_cast<std::size_t>(owned_));
  return removed;
}

}  // namespace sph
