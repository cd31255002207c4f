// Scene builder (scene_builder.hpp).
#include "scene_builder.hpp"
#include "scene_memory.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <numbers>
#include <map>
#include <set>
#include <tuple>

#include <fmt/core.h>

#include "scene_file.hpp"
#include "sph/lattice.hpp"
#include "sph/model_setup.hpp"
#include "sph/pairwise_calibration.hpp"
#include "sph/pairwise_force.hpp"
#include "wall/mass_properties.hpp"
#include "wall/tet_mesher.hpp"

namespace pfsph_scene {

namespace {

// The drop radius over H_pf beyond which the packing's yield holds a resting drop short of its
// contact angle: at H_pf = 4 dx, R0/dx = 10 reads within 10° (the reduced validation), 12 leaves the
// 90° drop at 82.0° and 16 the 30° cap at 40.1° (docs/ARCHITECTURE.md, "A wide cutoff with the default kernel").
constexpr Real kYieldFreeRadiusOverCutoff = 2.5;

std::string wallKey(std::size_t k) { return "walls[" + std::to_string(k) + "]"; }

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

// Wall k as a deformable body: its closed part meshed by Mesh_3 (quadratic tetrahedra), clamped by
// the nodes on the surfaces its `clamp` names, and its particles made to follow the solid.
void addDeformableBody(BuiltScene& built, const SceneDescription& s, std::size_t k, wall::ParticleWall& particles) {
  const WallSpec& w = s.walls[k];
  const MotionSpec& m = w.motion;
  const std::string key = wallKey(k) + ".motion";
  const wall::WallMesh& part = *built.meshes[k];
  wall::TetMeshOptions o;
  // By default the part's smallest extent, kept within [dx, 10 dx]: one quadratic element through a
  // plate or a strip, which bends it well (tests/wall/cantilever_test.cpp) at a solid step that is
  // not needlessly small.
  const Real smallest = part.bounds().sizes().minCoeff();
  o.size = m.elementSize > 0 ? m.elementSize : std::clamp(smallest, s.dx, 10 * s.dx);
  wall::ElasticMaterial material;
  material.density = m.density;
  material.youngModulus = m.youngModulus;
  material.poissonRatio = m.poissonRatio;
  material.massDamping = m.damping;
  try {
    wall::ElasticBody body(wall::tetMeshOf(part, o), material);
    const auto& names = part.surfaceNames();
    for (const auto& surface : m.clampSurfaces) {
      const auto found = std::find(names.begin(), names.end(), surface);
      if (found == names.end()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        throw SceneError(sceneMessage(s.file, w.line, key + ".clamp", "the part has no surface '" + surface + "' (it has: " + list + ")"));
      }
      body.clampNodes(wall::nodesOnSurface(body.mesh(), part, static_cast<int>(found - names.begin()), 1e-6 * o.size));
    }
    built.solids->addBody(std::move(body), particles);
  } catch (const wall::MeshError& e) {
    throw SceneError(sceneMessage(s.file, w.line, key, e.what()));
  } catch (const std::invalid_argument& e) {
    throw SceneError(sceneMessage(s.file, w.line, key, e.what()));
  }
}

}  // namespace

BuiltScene buildScene(const SceneDescription& s) {
  BuiltScene built;
  const Real dx = s.dx;
  const FluidSpec& liquid = s.fluids.front();
  auto fail = [&](int line, const std::string& key, const std::string& message) {
    throw SceneError(sceneMessage(s.file, line, key, message));
  };

  // Walls as meshes first: fluid bodies are checked against them.
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const WallSpec& w = s.walls[k];
    wall::Placement place;
    place.scale = w.scale;
    place.rotation = Eigen::AngleAxisd(w.rotationDegrees * std::numbers::pi / 180, w.rotationAxis.normalized()).toRotationMatrix();
    place.translation = w.translate;
    try {
      const wall::TriangleSoup soup = w.stl.empty() ? wall::boxSoup(w.boxLower, w.boxUpper) : wall::readStl(w.stl);
      built.meshes.push_back(std::make_unique<wall::WallMesh>(soup, place, w.stl.empty() ? w.name : w.stl.string()));
    } catch (const std::exception& e) {
      fail(w.line, wallKey(k) + (w.stl.empty() ? ".box" : ".stl"), e.what());
    }
    const auto& mesh = *built.meshes.back();
    if (!mesh.isClosed() && !(w.thickness > 0))
      fail(w.line, wallKey(k) + ".thickness", "the part is open (not watertight): give the sheet's wall thickness");
    for (const auto& [surface, angle] : w.surfaceContactAngleDegrees) {
      (void)angle;
      const auto& names = mesh.surfaceNames();
      if (std::find(names.begin(), names.end(), surface) == names.end())
        fail(w.line, wallKey(k) + ".surfaces." + surface, "the part has no surface of that name (it has: " +
                                                             [&] { std::string l; for (const auto& n : names) l += (l.empty() ? "" : ", ") + n; return l; }() + ")");
    }
  }

  // A scene that cannot fit in this machine's memory and swap even without its neighbour lists is
  // refused before a particle is placed (placing 10⁹ of them would take minutes, then fail).
  {
    std::vector<const wall::WallMesh*> meshes;
    for (const auto& m : built.meshes) meshes.push_back(m.get());
    const int layers = static_cast<int>(std::ceil(2 * s.smoothingLengthRatio));
    const auto least = estimateMemoryFromShapes(s, dx, layers, meshes);
    const double available = availableMemory(/*withSwap=*/true);
    if (available > 0 && least.bytes > available)
      fail(s.resolutionLine, "resolution",
           fmt::format("about {:.3g} fluid and {:.3g} wall particles need at least {:.3g} GB, and this machine has {:.3g} GB of memory "
                       "and swap free: a coarser dx (there are 1/dx³ fluid and 1/dx² wall particles), or a smaller domain",
                       least.fluidRows, least.wallParticles, least.bytes / 1e9, available / 1e9));
  }

  // The wall whose solid holds p, or that lies within dx/2 of p; −1 if none.
  auto wallAt = [&](const Vec3& p) {
    for (std::size_t k = 0; k < s.walls.size(); ++k) {
      const auto& mesh = *built.meshes[k];
      const bool solid = mesh.isClosed() ? mesh.inside(p) != s.walls[k].fluidInside : false;
      // A lattice point dx/2 from a wall face is where the first fluid layer belongs: allow for round-off.
      if (solid || mesh.nearest(p).distance < 0.5 * dx * (1 - 1e-9)) return static_cast<int>(k);
    }
    return -1;
  };
  // The open sheet whose solid (its thickness behind the faces, against their normals) holds p; −1
  // if none. A sheet whose normals point away from the drop puts its wall particles there.
  auto openSheetAt = [&](const Vec3& p) {
    for (std::size_t k = 0; k < s.walls.size(); ++k) {
      const auto& mesh = *built.meshes[k];
      if (mesh.isClosed()) continue;
      const auto near = mesh.nearest(p);
      if (near.distance < s.walls[k].thickness && (p - near.point).dot(near.normal) < -0.5 * dx) return static_cast<int>(k);
    }
    return -1;
  };
  auto behindSymmetryPlane = [&](const Vec3& p) {
    return std::any_of(s.symmetry.begin(), s.symmetry.end(), [&](const SymmetrySpec& q) { return q.fluidSide * (p[q.axis] - q.position) <= 0; });
  };

  // Fluid particles on the global lattice; overlapping bodies share their common points.
  std::set<std::array<long, 3>> taken;
  struct Seed {
    Vec3 x, u;
    int body;
  };
  std::vector<Seed> seeds;
  std::map<std::array<long, 3>, std::size_t> takenBy;  // which body a shared lattice point went to
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    std::size_t count = 0, inWall = 0, inSheet = 0, lattice = 0, behindPlanes = 0;
    std::map<std::size_t, std::size_t> sharedWith;  // earlier body -> points this one shares with it
    std::string wallName;
    FilmSupport film;
    if (s.bodies[b].shape == BodySpec::Shape::Film) {
      const auto it = std::find_if(s.walls.begin(), s.walls.end(), [&](const WallSpec& w) { return w.name == s.bodies[b].wall; });
      if (it == s.walls.end()) fail(s.bodies[b].line, "bodies[" + std::to_string(b) + "].wall", "no wall named '" + s.bodies[b].wall + "' in 'walls'");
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
      if (behindSymmetryPlane(p)) {
        ++behindPlanes;
        continue;
      }
      if (!taken.insert(idx).second) {
        ++sharedWith[takenBy[idx]];
        continue;
      }
      takenBy[idx] = b;
      if (const int k = wallAt(p); k >= 0) {
        ++inWall;
        wallName = s.walls[k].name;
      } else if (const int sheet = openSheetAt(p); sheet >= 0) {
        ++inSheet;
        wallName = s.walls[sheet].name;
      }
      seeds.push_back({p, s.bodies[b].velocity, static_cast<int>(b)});
      ++count;
    }
    const std::string key = "bodies[" + std::to_string(b) + "]";
    if (inWall > 0)
      fail(s.bodies[b].line, key, std::to_string(inWall) + " of its " + std::to_string(count) +
                                      " particles lie inside wall '" + wallName + "' or within dx/2 of its surface; move it clear");
    if (inSheet > 0)
      fail(s.bodies[b].line, key, std::to_string(inSheet) + " of its " + std::to_string(count) +
                                      " particles lie behind the open sheet '" + wallName + "', within its thickness, where its "
                                      "wall particles go (against the faces' normals): the sheet's normals point away from this "
                                      "body; flip the triangles' orientation in the STL, or move the body to the side they point to");
    if (count == 0 && lattice > 0 && behindPlanes == lattice)
      fail(s.bodies[b].line, key, "lies entirely behind the symmetry planes (on their mirrored side): move it to the fluid side");
    // Two liquid bodies that overlap would double the liquid there; a film under a drop may share its
    // top layer with the drop.
    for (const auto& [other, shared] : sharedWith) {
      const bool withFilm = s.bodies[b].shape == BodySpec::Shape::Film || s.bodies[other].shape == BodySpec::Shape::Film;
      if (!withFilm || count == 0)
        fail(s.bodies[b].line, key, fmt::format("overlaps bodies[{}] (line {}) in {} of its {} lattice points; move them apart", other,
                                                s.bodies[other].line, shared, lattice));
    }
    if (count == 0) fail(s.bodies[b].line, key, "holds no particle at dx = " + std::to_string(dx) + " m (too small for the resolution)");
    built.fluidParticlesPerBody.push_back(count);
  }

  // Dimensionless numbers of the first droplet.
  SceneNumbers& num = built.numbers;
  sph::GlobalId bodyFirstId = 0;
  for (std::size_t k = 0; k < s.bodies.size(); bodyFirstId += static_cast<sph::GlobalId>(built.fluidParticlesPerBody[k]), ++k) {
    const auto& b = s.bodies[k];
    if (b.shape != BodySpec::Shape::Sphere) continue;
    num.haveDroplet = true;
    num.firstId = bodyFirstId;  // the seeds are numbered body by body (below)
    num.particles = built.fluidParticlesPerBody[k];
    num.centre = b.centre;
    if (b.velocity.norm() > 0) num.axis = b.velocity.normalized();
    else if (s.gravity.norm() > 0) num.axis = s.gravity.normalized();
    num.diameter = b.diameter;
    num.speed = b.velocity.norm();
    num.particlesPerRadius = 0.5 * b.diameter / dx;
    const Real rho = liquid.density, mu = liquid.viscosity, sigma = liquid.surfaceTension, D = b.diameter, U = num.speed;
    if (sigma > 0) {
      num.weber = rho * U * U * D / sigma;
      num.ohnesorge = mu / std::sqrt(rho * sigma * D);
      num.bond = rho * s.gravity.norm() * D * D / sigma;
      num.capillary = mu * U / sigma;
    }
    num.reynolds = mu > 0 ? rho * U * D / mu : 0;
    break;
  }
  if (num.haveDroplet && num.particlesPerRadius < 10)
    built.warnings.push_back(fmt::format("the droplet has {:.1f} particles per radius; surface tension and contact angles "
                                         "need about 10 or more", num.particlesPerRadius));

  // Domain: given, or the bodies and walls grown by 10 dx; particles leaving it are removed (a splash).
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
      fail(s.bodies[b].line, "bodies[" + std::to_string(b) + "]",
           fmt::format("{} of its {} particles lie outside the domain [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m, where they "
                       "would be removed at the first step; move it inside or widen 'domain'",
                       outside[b], built.fluidParticlesPerBody[b], domain.lower.x(), domain.upper.x(), domain.lower.y(),
                       domain.upper.y(), domain.lower.z(), domain.upper.z()));
  }

  // The gas fills the domain's lattice outside the liquid and the walls. The domain's faces become
  // mirror planes (free-slip walls), except where the scene has a symmetry plane facing the same way:
  // a gas must be held in, or it would stream out of the box (it has no cohesion).
  // Such a face is moved inwards to the next lattice face (a multiple of dx, midway between the
  // lattice's points at (i + ½) dx): off the lattice, the gas particles next to it would meet their
  // mirror images closer than dx, read a density far above their own and start at tens of m/s (a
  // face 0.4 dx off gave 50 m/s gas in the first five steps of a 0.85 m/s impact, measured). Inwards,
  // so that a wall that reaches the face still does.
  std::vector<Vec3> gasSeeds;
  if (s.gas) {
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
      fail(s.gasLine, "gas", fmt::format("the domain holds {:.3g} lattice points at dx = {} m; give a smaller 'domain' for the gas", points, dx));
    for (long i = first[0]; i <= last[0]; ++i)
      for (long j = first[1]; j <= last[1]; ++j)
        for (long k = first[2]; k <= last[2]; ++k) {
          const Vec3 p = dx * Vec3(i + 0.5, j + 0.5, k + 0.5);
          // Mirror planes need the particle strictly on their fluid side.
          if (!((p.array() > domain.lower.array()).all() && (p.array() < domain.upper.array()).all())) continue;
          if (behindSymmetryPlane(p) || taken.count({i, j, k}) || wallAt(p) >= 0) continue;
          gasSeeds.push_back(p);
        }
    built.gasParticles = gasSeeds.size();
  }

  // The speeds the scene can produce, from which the model set-up chooses the sound speed.
  sph::ModelInputs model;
  for (const auto& b : s.bodies) model.speeds.push_back({b.velocity.norm(), "the bodies' initial speed"});
  for (const auto& w : s.walls)
    if (w.motion.kind == MotionSpec::Kind::Free) model.speeds.push_back({w.motion.vector.norm(), "the free walls' initial speed"});
  model.speeds.push_back({std::sqrt(2 * s.gravity.norm() * (domain.upper - domain.lower).dot(s.gravity.normalized().cwiseAbs())),
                          "the free-fall speed over the domain's height"});
  if (num.haveDroplet) model.dropletRadius = 0.5 * num.diameter;
  // Surfaces: one global id per (wall, STL surface), each with its contact angle.
  std::vector<Real> angles;
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const auto& mesh = *built.meshes[k];
    for (std::size_t m = 0; m < mesh.surfaceNames().size(); ++m) {
      const std::string& surface = mesh.surfaceNames()[m];
      built.surfaceNames.push_back(s.walls[k].name + "/" + surface);
      built.surfaceAreas.push_back(mesh.area(static_cast<int>(m)));
      const auto it = s.walls[k].surfaceContactAngleDegrees.find(surface);
      std::optional<Real> angle = it != s.walls[k].surfaceContactAngleDegrees.end() ? std::optional<Real>(it->second)
                                                                                       : s.walls[k].contactAngleDegrees;
      if (!angle && liquid.surfaceTension > 0)
        fail(s.walls[k].line, wallKey(k) + ".contact_angle",
             "surface '" + surface + "' needs a contact angle (the liquid has surface tension)");
      angles.push_back((angle ? *angle : 90.0) * std::numbers::pi / 180);
    }
  }
  model.dimension = 3;
  model.spacing = dx;
  model.smoothingLengthRatio = s.smoothingLengthRatio;
  model.pairwiseCutoffRatio = s.pairwiseCutoffRatio;
  model.surfaceTensionModel = s.surfaceTensionModel;
  model.liquid = {liquid.name, liquid.density, liquid.viscosity, liquid.surfaceTension, liquid.artificialViscosity, liquid.soundSpeed};
  if (s.gas) model.gas = sph::GasInputs{s.gas->name, s.gas->density, s.gas->viscosity};
  model.contactAngles = angles;
  model.gravity = s.gravity;
  model.timeStepFactor = s.timeStepFactor;
  model.wallNoSlip = s.wallNoSlip;
  sph::ModelSetup setup;
  try {
    setup = sph::setUpModel(model);
  } catch (const std::invalid_argument& e) {
    fail(s.surfaceTensionModelLine, "models.surface_tension", e.what());
  }
  const sph::SolverSettings& settings = setup.settings;
  built.soundSpeedReason = setup.soundSpeedReason;
  const Real fastest = setup.fastestSpeed;
  for (const auto& w : setup.warnings) built.warnings.push_back(w.about == "sound_speed" ? "fluids[0]." + w.message : w.message);
  if (liquid.surfaceTension > 0) {
    // A resting drop's shape is held by the particle packing's yield, whose hold grows with R/H_pf
    // (at H_pf = R/2 the 30° cap at R/dx = 16 reaches 30.7°).
    if (num.haveDroplet && !angles.empty() && num.particlesPerRadius > kYieldFreeRadiusOverCutoff * s.pairwiseCutoffRatio)
      built.warnings.push_back(fmt::format(
          "the droplet's radius is {:.1f} pairwise cutoffs (resolution.pairwise_cutoff_ratio = {}): a drop that comes to "
          "rest on a wall stops short of its contact angle beyond about {}; for static wetting, pairwise_cutoff_ratio = "
          "{:.1f} (half the particles per radius) lets it reach it, at {:.1f} x the pairwise cost (impacts are validated "
          "at 4)",
          num.particlesPerRadius / s.pairwiseCutoffRatio, s.pairwiseCutoffRatio, kYieldFreeRadiusOverCutoff,
          0.5 * num.particlesPerRadius, std::pow(0.5 * num.particlesPerRadius / s.pairwiseCutoffRatio, 3)));
  }

  built.solver = std::make_unique<sph::Solver>(settings, sph::MaterialTable(setup.materials), domain);
  const Real mass = sph::latticeParticleMass(liquid.density, dx, 3);
  sph::GlobalId id = 0;
  for (const auto& seed : seeds) built.solver->fluid().add(seed.x, seed.u, mass, 0, id++);
  if (s.gas) {
    const Real gasMass = sph::latticeParticleMass(setup.materials[1].referenceDensity, dx, 3);
    for (const auto& x : gasSeeds) built.solver->fluid().add(x, Vec3::Zero(), gasMass, 1, id++);
  }

  const int layers = static_cast<int>(std::ceil(std::max(built.solver->kernel().supportRadius(), settings.pairwise.cutoff()) / dx));
  // Free bodies: their mass from the closed part, and one system that moves them all.
  std::vector<wall::MassProperties> freeMass(s.walls.size());
  Real heaviest = 0;
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    if (s.walls[k].motion.kind != MotionSpec::Kind::Free) continue;
    if (!s.symmetry.empty())
      fail(s.walls[k].line, wallKey(k) + ".motion",
           "a free body cannot run with symmetry planes (its mirror images are not modelled); run the whole scene");
    if (!built.meshes[k]->isClosed())
      fail(s.walls[k].line, wallKey(k) + ".motion", "a free body needs a closed part (it has a volume, hence a mass)");
    freeMass[k] = wall::massPropertiesOf(*built.meshes[k], s.walls[k].motion.density);
    heaviest = std::max(heaviest, freeMass[k].mass);
  }
  if (heaviest > 0) {
    wall::ContactLaw law;
    law.radius = 0.5 * dx;
    law.restitution = s.contact.restitution;
    law.friction = s.contact.friction;
    // Default stiffness: the heaviest body's weight, or its momentum at the scene's fastest speed
    // arriving on one particle contact, compresses it by about 1 % of dx.
    law.normalStiffness = s.contact.stiffness ? *s.contact.stiffness
                                              : heaviest * (s.gravity.norm() + fastest * fastest / dx) / (0.01 * dx);
    built.bodies = std::make_unique<wall::RigidBodySystem>(law, s.gravity);
    for (std::size_t k = 0; k < s.walls.size(); ++k)
      if (s.walls[k].motion.kind == MotionSpec::Kind::None)
        built.bodies->addSurface(std::make_shared<wall::MeshSurface>(*built.meshes[k], s.walls[k].fluidInside));
  }
  // Deformable bodies: finite elements on a Mesh_3 mesh of each closed part.
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    if (s.walls[k].motion.kind != MotionSpec::Kind::Deformable) continue;
    if (!s.symmetry.empty())
      fail(s.walls[k].line, wallKey(k) + ".motion",
           "a deformable body cannot run with symmetry planes (its mirror image is not modelled); run the whole scene");
    if (!built.meshes[k]->isClosed())
      fail(s.walls[k].line, wallKey(k) + ".motion", "a deformable body needs a closed part (it is meshed into tetrahedra)");
    if (!built.solids) built.solids = std::make_unique<wall::DeformableBodySystem>(s.gravity);
  }
  int surfaceOffset = 0;
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const WallSpec& w = s.walls[k];
    auto particles = std::make_unique<wall::ParticleWall>(w.name);
    wall::MeshWallOptions o;
    o.spacing = dx;
    o.layers = w.layers.value_or(layers);
    o.fluidSide = w.fluidInside ? wall::MeshWallOptions::FluidSide::Inside : wall::MeshWallOptions::FluidSide::Outside;
    o.openThickness = w.thickness;
    // A free or deformable body needs all of its particles wherever it goes.
    if (w.motion.kind != MotionSpec::Kind::Free && w.motion.kind != MotionSpec::Kind::Deformable) o.regionOfInterest = Eigen::AlignedBox3d(domain.lower, domain.upper);
    o.surfaceOffset = surfaceOffset;
    wall::MeshWallCount count;
    try {
      count = wall::addMeshWall(*particles, *built.meshes[k], o);
    } catch (const std::invalid_argument& e) {  // e.g. a part far too large for dx
      fail(w.line, wallKey(k), e.what());
    }
    if (count.particles == 0) {
      const auto& b = built.meshes[k]->bounds();
      fail(w.line, wallKey(k),
           fmt::format("the part has no particle inside the domain: it spans [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m, the "
                       "domain [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m{}",
                       b.min().x(), b.max().x(), b.min().y(), b.max().y(), b.min().z(), b.max().z(), domain.lower.x(),
                       domain.upper.x(), domain.lower.y(), domain.upper.y(), domain.lower.z(), domain.upper.z(),
                       b.sizes().maxCoeff() > 100 * (domain.upper - domain.lower).maxCoeff()
                           ? " (an STL in millimetres needs 'scale: 1.0e-3')"
                           : ""));
    }
    surfaceOffset += static_cast<int>(built.meshes[k]->surfaceNames().size());
    switch (w.motion.kind) {
      case MotionSpec::Kind::None: break;
      case MotionSpec::Kind::ConstantVelocity: particles->setMotion(std::make_shared<wall::ConstantVelocity>(w.motion.vector)); break;
      case MotionSpec::Kind::Harmonic: particles->setMotion(std::make_shared<wall::HarmonicTranslation>(w.motion.vector, w.motion.rate)); break;
      case MotionSpec::Kind::Rotation:
        particles->setMotion(std::make_shared<wall::SteadyRotation>(w.motion.centre, w.motion.vector, w.motion.rate));
        break;
      case MotionSpec::Kind::Free: {
        wall::Joint joint;
        joint.point = w.motion.jointPoint;
        joint.axis = w.motion.jointAxis;
        joint.kind = w.motion.joint == MotionSpec::Joint::Hinge        ? wall::Joint::Kind::Hinge
                     : w.motion.joint == MotionSpec::Joint::FixedPoint ? wall::Joint::Kind::FixedPoint
                                                                       : wall::Joint::Kind::Free;
        try {
          const std::size_t b = built.bodies->addBody(freeMass[k], *particles, joint);
          built.bodies->body(b).setVelocity(w.motion.vector, w.motion.angularVelocity);
        } catch (const std::invalid_argument& e) {
          fail(w.line, wallKey(k) + ".motion", e.what());
        }
        break;
      }
      case MotionSpec::Kind::Deformable: addDeformableBody(built, s, k, *particles); break;
    }
    built.solver->addWall(*particles);
    built.walls.push_back(std::move(particles));
  }
  // After the bodies' walls: in each phase of a step the system acts once they all have.
  if (built.bodies) {
    built.bodies->placeWalls();
    built.solver->addWall(*built.bodies);
  }
  if (built.solids) built.solver->addWall(*built.solids);
  double wallParticles = 0;
  for (const auto& w : built.walls) wallParticles += static_cast<double>(w->size());
  built.memory = estimateMemory(*built.solver, wallParticles);
  // The lists index their entries with 32-bit integers.
  if (std::max({built.memory.listEntries, built.memory.fluidWallEntries}) >= static_cast<double>(std::numeric_limits<sph::Index>::max()))
    fail(s.resolutionLine, "resolution",
         fmt::format("the neighbour lists would hold {:.3g} entries, more than the {:.3g} they can index: a coarser dx, or smaller "
                     "smoothing_length_ratio or pairwise_cutoff_ratio (the entries per particle grow as their cube)",
                     std::max(built.memory.listEntries, built.memory.fluidWallEntries),
                     static_cast<double>(std::numeric_limits<sph::Index>::max())));
  return built;
}

}  // namespace pfsph_scene
