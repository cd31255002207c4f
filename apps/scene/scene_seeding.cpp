// The fluid of a scene: the liquid bodies and the gas on the global lattice, and the domain
// (scene_assembly.hpp).
#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/core.h>

#include "scene_assembly.hpp"

namespace pfsph_scene {

namespace {

// What a film lies on: its wall's mesh, which side the fluid is on, and the box it is cut to.
struct FilmSupport {
  const wall::WallMesh* mesh = nullptr;
  bool fluidInside = false;
  Vec3 lower = Vec3::Zero(), upper = Vec3::Zero();
};

// Points of the global lattice (i + ½) dx inside a body. A film keeps the points of its box that lie
// on the fluid side of its wall (the side the nearest face's outward normal points to, or the other
// side for a vessel) at a distance from dx/2 up to its thickness.
std::vector<std::array<long, 3>> bodyLattice(const BodySpec& b, Real dx, const FilmSupport& film = {}) {
  const bool isFilm = b.shape == BodySpec::Shape::Film;
  const Vec3 lo = b.shape == BodySpec::Shape::Sphere ? Vec3(b.centre.array() - 0.5 * b.diameter) : isFilm ? film.lower : b.lower;
  const Vec3 hi = b.shape == BodySpec::Shape::Sphere ? Vec3(b.centre.array() + 0.5 * b.diameter) : isFilm ? film.upper : b.upper;
  std::array<long, 3> first{}, last{};
  for (int k = 0; k < 3; ++k) {
    first[k] = static_cast<long>(std::ceil(lo[k] / dx - 0.5));
    last[k] = static_cast<long>(std::floor(hi[k] / dx - 0.5));
  }
  std::vector<std::array<long, 3>> out;
  for (long i = first[0]; i <= last[0]; ++i)
    for (long j = first[1]; j <= last[1]; ++j)
      for (long k = first[2]; k <= last[2]; ++k) {
        const Vec3 p = dx * Vec3(i + 0.5, j + 0.5, k + 0.5);
        if (b.shape == BodySpec::Shape::Sphere && (p - b.centre).norm() >= 0.5 * b.diameter) continue;
        if (b.shape == BodySpec::Shape::Box && !((p.array() > b.lower.array()).all() && (p.array() < b.upper.array()).all())) continue;
        if (isFilm) {
          if (!((p.array() > lo.array()).all() && (p.array() < hi.array()).all())) continue;
          const auto near = film.mesh->nearest(p);
          const bool fluidSide = ((p - near.point).dot(near.normal) > 0) != film.fluidInside;
          if (!fluidSide || near.distance < 0.5 * dx || near.distance > b.thickness) continue;
        }
        out.push_back({i, j, k});
      }
  return out;
}

// Where the fluid may not be placed: inside a wall's solid or within dx/2 of its faces, behind an
// open sheet's faces, or behind a symmetry plane.
class WallRegions {
 public:
  WallRegions(const SceneDescription& s, const BuiltScene& built) : s_(s), built_(built) {}

  // The wall whose solid holds p, or that lies within dx/2 of p; −1 if none.
  int wallAt(const Vec3& p) const {
    for (std::size_t k = 0; k < s_.walls.size(); ++k) {
      const auto& mesh = *built_.meshes[k];
      const bool solid = mesh.isClosed() ? mesh.inside(p) != s_.walls[k].fluidInside : false;
      // A lattice point dx/2 from a wall face is where the first fluid layer belongs: allow for round-off.
      if (solid || mesh.nearest(p).distance < 0.5 * s_.dx * (1 - 1e-9)) return static_cast<int>(k);
    }
    return -1;
  }
  // The open sheet whose solid (its thickness behind the faces, against their normals) holds p; −1
  // if none. A sheet whose normals point away from the drop puts its wall particles there.
  int openSheetAt(const Vec3& p) const {
    for (std::size_t k = 0; k < s_.walls.size(); ++k) {
      const auto& mesh = *built_.meshes[k];
      if (mesh.isClosed()) continue;
      const auto near = mesh.nearest(p);
      if (near.distance < s_.walls[k].thickness && (p - near.point).dot(near.normal) < -0.5 * s_.dx) return static_cast<int>(k);
    }
    return -1;
  }
  bool behindSymmetryPlane(const Vec3& p) const {
    return std::any_of(s_.symmetry.begin(), s_.symmetry.end(), [&](const SymmetrySpec& q) { return q.fluidSide * (p[q.axis] - q.position) <= 0; });
  }

 private:
  const SceneDescription& s_;
  const BuiltScene& built_;
};

}  // namespace

SeededLiquid seedLiquid(const SceneDescription& s, BuiltScene& built) {
  const Real dx = s.dx;
  const WallRegions regions(s, built);
  SeededLiquid liquid;
  std::map<std::array<long, 3>, std::size_t> takenBy;  // which body a shared lattice point went to
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    std::size_t count = 0, inWall = 0, inSheet = 0, lattice = 0, behindPlanes = 0;
    std::map<std::size_t, std::size_t> sharedWith;  // earlier body -> points this one shares with it
    std::string wallName;
    FilmSupport film;
    if (s.bodies[b].shape == BodySpec::Shape::Film) {
      const auto it = std::find_if(s.walls.begin(), s.walls.end(), [&](const WallSpec& w) { return w.name == s.bodies[b].wall; });
      if (it == s.walls.end()) failAt(s, s.bodies[b].line, "bodies[" + std::to_string(b) + "].wall", "no wall named '" + s.bodies[b].wall + "' in 'walls'");
      const auto k = static_cast<std::size_t>(it - s.walls.begin());
      film.mesh = built.meshes[k].get();
      film.fluidInside = it->fluidInside;
      if (s.bodies[b].hasRegion) {
        film.lower = s.bodies[b].lower;
        film.upper = s.bodies[b].upper;
      } else if (s.domainLower && s.domainUpper) {
        film.lower = *s.domainLower;
        film.upper = *s.domainUpper;
      } else {
        film.lower = Vec3(film.mesh->bounds().min().array() - s.bodies[b].thickness);
        film.upper = Vec3(film.mesh->bounds().max().array() + s.bodies[b].thickness);
      }
    }
    for (const auto& idx : bodyLattice(s.bodies[b], dx, film)) {
      const Vec3 p = dx * Vec3(idx[0] + 0.5, idx[1] + 0.5, idx[2] + 0.5);
      ++lattice;
      // Symmetry planes: the mirror images stand for the other side.
      if (regions.behindSymmetryPlane(p)) {
        ++behindPlanes;
        continue;
      }
      if (!liquid.taken.insert(idx).second) {
        ++sharedWith[takenBy[idx]];
        continue;
      }
      takenBy[idx] = b;
      if (const int k = regions.wallAt(p); k >= 0) {
        ++inWall;
        wallName = s.walls[k].name;
      } else if (const int sheet = regions.openSheetAt(p); sheet >= 0) {
        ++inSheet;
        wallName = s.walls[sheet].name;
      }
      liquid.seeds.push_back({p, s.bodies[b].velocity, static_cast<int>(b)});
      ++count;
    }
    const std::string key = "bodies[" + std::to_string(b) + "]";
    if (inWall > 0)
      failAt(s, s.bodies[b].line, key, std::to_string(inWall) + " of its " + std::to_string(count) +
                                      " particles lie inside wall '" + wallName + "' or within dx/2 of its surface; move it clear");
    if (inSheet > 0)
      failAt(s, s.bodies[b].line, key, std::to_string(inSheet) + " of its " + std::to_string(count) +
                                      " particles lie behind the open sheet '" + wallName + "', within its thickness, where its "
                                      "wall particles go (against the faces' normals): the sheet's normals point away from this "
                                      "body; flip the triangles' orientation in the STL, or move the body to the side they point to");
    if (count == 0 && lattice > 0 && behindPlanes == lattice)
      failAt(s, s.bodies[b].line, key, "lies entirely behind the symmetry planes (on their mirrored side): move it to the fluid side");
    // Two liquid bodies that overlap would double the liquid there; a film under a drop may share its
    // top layer with the drop.
    for (const auto& [other, shared] : sharedWith) {
      const bool withFilm = s.bodies[b].shape == BodySpec::Shape::Film || s.bodies[other].shape == BodySpec::Shape::Film;
      if (!withFilm || count == 0)
        failAt(s, s.bodies[b].line, key, fmt::format("overlaps bodies[{}] (line {}) in {} of its {} lattice points; move them apart", other,
                                                s.bodies[other].line, shared, lattice));
    }
    if (count == 0) failAt(s, s.bodies[b].line, key, "holds no particle at dx = " + std::to_string(dx) + " m (too small for the resolution)");
    built.fluidParticlesPerBody.push_back(count);
  }

  return liquid;
}

sph::Domain sceneDomain(const SceneDescription& s, const BuiltScene& built, const std::vector<FluidSeed>& seeds) {
  const Real dx = s.dx;
  sph::Domain domain;
  Eigen::AlignedBox3d box;
  for (const auto& seed : seeds) box.extend(seed.x);
  for (const auto& m : built.meshes) box.extend(m->bounds());
  domain.lower = s.domainLower ? *s.domainLower : Vec3(box.min().array() - 10 * dx);
  domain.upper = s.domainUpper ? *s.domainUpper : Vec3(box.max().array() + 10 * dx);
  domain.removeOutside = true;
  for (const auto& p : s.symmetry) domain.symmetryPlanes.push_back({p.axis, p.position, p.fluidSide});
  // A body outside the given domain would be removed at the first step, without a word.
  std::vector<std::size_t> outside(s.bodies.size(), 0);
  for (const auto& seed : seeds)
    if (!((seed.x.array() > domain.lower.array()).all() && (seed.x.array() < domain.upper.array()).all())) ++outside[seed.body];
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    const bool film = s.bodies[b].shape == BodySpec::Shape::Film;  // a film's region may reach past the domain
    if (outside[b] > 0 && (!film || outside[b] == built.fluidParticlesPerBody[b]))
      failAt(s, s.bodies[b].line, "bodies[" + std::to_string(b) + "]",
           fmt::format("{} of its {} particles lie outside the domain [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m, where they "
                       "would be removed at the first step; move it inside or widen 'domain'",
                       outside[b], built.fluidParticlesPerBody[b], domain.lower.x(), domain.upper.x(), domain.lower.y(),
                       domain.upper.y(), domain.lower.z(), domain.upper.z()));
  }

  return domain;
}

std::vector<Vec3> seedGas(const SceneDescription& s, const SeededLiquid& liquid, sph::Domain& domain, BuiltScene& built) {
  // The gas fills the domain's lattice outside the liquid and the walls. The domain's faces become
  // mirror planes (free-slip walls), except where the scene has a symmetry plane facing the same way:
  // a gas must be held in, or it would stream out of the box (it has no cohesion).
  // Such a face is moved inwards to the next lattice face (a multiple of dx, midway between the
  // lattice's points at (i + ½) dx): off the lattice, the gas particles next to it would meet their
  // mirror images closer than dx, read a density far above their own and start at tens of m/s (a
  // face 0.4 dx off gave 50 m/s gas in the first five steps of a 0.85 m/s impact, measured). Inwards,
  // so that a wall that reaches the face still does.
  const Real dx = s.dx;
  const WallRegions regions(s, built);
  std::vector<Vec3> gasSeeds;
  for (int axis = 0; axis < 3; ++axis)
    for (const int side : {+1, -1}) {
      const bool covered = std::any_of(s.symmetry.begin(), s.symmetry.end(), [&](const SymmetrySpec& q) { return q.axis == axis && q.fluidSide == side; });
      if (covered) continue;
      Real& face = side > 0 ? domain.lower[axis] : domain.upper[axis];
      const Real cells = face / dx;
      const Real onLattice = dx * (side > 0 ? std::ceil(cells - 1e-9) : std::floor(cells + 1e-9));
      if (std::abs(onLattice - face) > 1e-6 * dx)
        built.warnings.push_back(fmt::format("the gas is held in by the domain's {} {} face, moved from {:.6g} m to the lattice at {:.6g} m",
                                             side > 0 ? "lower" : "upper", "xyz"[axis], face, onLattice));
      face = onLattice;
      domain.symmetryPlanes.push_back({axis, face, side});
    }
  std::array<long, 3> first{}, last{};
  for (int k = 0; k < 3; ++k) {
    first[k] = static_cast<long>(std::ceil(domain.lower[k] / dx - 0.5));
    last[k] = static_cast<long>(std::floor(domain.upper[k] / dx - 0.5));
  }
  const double points = double(last[0] - first[0] + 1) * double(last[1] - first[1] + 1) * double(last[2] - first[2] + 1);
  if (points > 2e8)
    failAt(s, s.gasLine, "gas", fmt::format("the domain holds {:.3g} lattice points at dx = {} m; give a smaller 'domain' for the gas", points, dx));
  for (long i = first[0]; i <= last[0]; ++i)
    for (long j = first[1]; j <= last[1]; ++j)
      for (long k = first[2]; k <= last[2]; ++k) {
        const Vec3 p = dx * Vec3(i + 0.5, j + 0.5, k + 0.5);
        // Mirror planes need the particle strictly on their fluid side.
        if (!((p.array() > domain.lower.array()).all() && (p.array() < domain.upper.array()).all())) continue;
        if (regions.behindSymmetryPlane(p) || liquid.taken.count({i, j, k}) || regions.wallAt(p) >= 0) continue;
        gasSeeds.push_back(p);
      }
  built.gasParticles = gasSeeds.size();

  return gasSeeds;
}

}  // namespace pfsph_scene
