#include "sph/particles.hpp"

#include <stdexcept>

namespace sph {

namespace {
template <class T>
void permuteInPlace(std::vector<T>& field, std::span<const Index> order) {
  std::vector<T> moved(field.size());
  for (std::size_t k = 0; k < order.size(); ++k) moved[k] = field[static_cast<std::size_t>(order[k])];
  for (std::size_t k = order.size(); k < field.size(); ++k) moved[k] = field[k];
  field.swap(moved);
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
  permuteInPlace(position, order);
  permuteInPlace(velocity, order);
  permuteInPlace(acceleration, order);
  permuteInPlace(density, order);
  permuteInPlace(densityRate, order);
  permuteInPlace(pressure, order);
  permuteInPlace(mass, order);
  permuteInPlace(phase, order);
  permuteInPlace(id, order);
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
