#include "scene_info.hpp"

#include <fmt/core.h>

#include <cmath>
#include <numbers>

namespace pfsph_scene {

std::string describeScene(const SceneDescription& s, BuiltScene& b) {
  auto& solver = *b.solver;
  std::string out = fmt::format("scene '{}' ({})\n", s.name, s.file.string());
  const auto& m = solver.materials()[0];
  out += fmt::format("  liquid '{}': rho = {} kg/m3, mu = {} Pa s, sigma = {} N/m{}\n", m.name, m.referenceDensity,
                     m.dynamicViscosity, s.fluids[0].surfaceTension,
                     s.fluids[0].source.empty() ? "" : " (" + s.fluids[0].source + ")");
  if (s.gas) {
    const auto& g = solver.materials()[1];
    out += fmt::format("  gas '{}': rho = {} kg/m3 (ratio {:.0f}), mu = {} Pa s{}; fills the domain, whose faces hold it as "
                       "free-slip mirror planes; no pairwise force; c0 = {:.3g} m/s (the liquid's Tait stiffness, gamma = {})\n",
                       g.name, g.referenceDensity, m.referenceDensity / g.referenceDensity, g.dynamicViscosity,
                       s.gas->source.empty() ? "" : " (" + s.gas->source + ")", g.soundSpeed, g.taitExponent);
  }
  out += fmt::format("  sound speed c0 = {:.3g} m/s ({}); density by {}\n", m.soundSpeed, b.soundSpeedReason,
                     solver.settings().densityUpdate == sph::DensityUpdate::Continuity ? "the continuity equation"
                                                                                        : "summation (seed eq. 4)");
  out += fmt::format("  resolution dx = {:.4g} m, h = {:.4g} m", s.dx, solver.kernel().smoothingLength());
  if (solver.settings().pairwise.enabled()) out += fmt::format(", pairwise-force cutoff H = {:.4g} m", solver.settings().pairwise.cutoff());
  out += "\n";
  if (solver.settings().pairwise.enabled())
    out += fmt::format("  surface tension: {}, {}\n", s.surfaceTensionModel,
                       sph::builtInSurfaceTensionModels().model(s.surfaceTensionModel).summary());
  out += fmt::format("  fluid particles: {}", solver.fluid().ownedCount());
  for (std::size_t k = 0; k < b.fluidParticlesPerBody.size(); ++k) out += fmt::format("{}body {} {}", k ? ", " : " (", k, b.fluidParticlesPerBody[k]);
  out += b.fluidParticlesPerBody.empty() ? "" : ")";
  out += b.gasParticles > 0 ? fmt::format(", of which gas {}\n", b.gasParticles) : "\n";
  for (const auto& w : b.walls) {
    out += fmt::format("  wall '{}': {} particles\n", w->name(), w->size());
  }
  if (b.bodies)
    for (std::size_t k = 0; k < b.bodies->bodyCount(); ++k) {
      const auto& body = b.bodies->body(k);
      const Vec3 c = body.mass().centre;
      out += fmt::format("    free body '{}': mass {:.4g} kg, centre of mass ({:.4g}, {:.4g}, {:.4g}) m, {} contact particles\n",
                         b.bodies->wall(k).name(), body.mass().mass, c.x(), c.y(), c.z(), b.bodies->contactParticleCount(k));
    }
  if (b.solids)
    for (std::size_t k = 0; k < b.solids->bodyCount(); ++k) {
      const auto& solid = b.solids->body(k);
      out += fmt::format("    deformable body '{}': {} quadratic tetrahedra, {} nodes ({} clamped), solid step {:.3e} s\n",
                         b.solids->wall(k).name(), solid.mesh().elements.size(), solid.nodeCount(), solid.clampedCount(),
                         solid.stableTimeStep());
    }
  for (std::size_t k = 0; k < b.surfaceNames.size(); ++k)
    out += fmt::format("    surface {} '{}': area {:.4g} m2\n", k, b.surfaceNames[k], b.surfaceAreas[k]);
  out += fmt::format("  memory estimate: {:.0f} MB ({:.0f} fluid rows, {:.0f} of them mirror images, {:.0f} wall particles, {:.3g} "
                     "neighbour-list entries, {:.3g} fluid-wall entries, {:.3g} of them near)\n",
                     b.memory.bytes / 1e6, b.memory.fluidRows, b.memory.mirrorRows, b.memory.wallParticles, b.memory.listEntries,
                     b.memory.fluidWallEntries, b.memory.fluidWallNearEntries);
  solver.evaluate();
  const auto choice = solver.chooseTimeStep();
  out += fmt::format("  time step ~ {:.3e} s, set by the {} limit; {} s of simulated time ~ {:.0f} steps\n", choice.dt,
                     sph::toString(choice.limitedBy), s.endTime, s.endTime / choice.dt);
  const auto& n = b.numbers;
  if (n.haveDroplet) {
    out += fmt::format("  droplet D = {:.4g} m at U = {:.4g} m/s, {:.1f} particles per radius\n", n.diameter, n.speed, n.particlesPerRadius);
    out += fmt::format("    We = {:.3g}, Re = {:.3g}, Oh = {:.3g}, Bo = {:.3g}, Ca = {:.3g}\n", n.weber, n.reynolds, n.ohnesorge,
                       n.bond, n.capillary);
  }
  for (const auto& w : b.warnings) out += "  warning: " + w + "\n";
  out += "  not modelled: weak compressibility (c0 far below water's real sound speed, so water-hammer peaks rho c U\n"
         "    are not reproduced); a static contact angle without hysteresis; no heat transfer, phase change or roughness\n";
  if (s.fluids[0].surfaceTension > 0)
    out += "  note: PF-SPH contact angles depend on the resolution and the pairwise cutoff: on a flat wall, by a sphere\n"
           "    fit, at R0/dx = 8, H_pf = 4 dx: 30 deg -> 31.5, 60 -> 55.8, 90 -> 79.9, 120 -> 112.5, 150 -> 148.3;\n"
           "    at R0/dx = 16, H_pf = 4 dx: 60 -> 63.2, 90 -> 87.8, 120 -> 122.3, 150 -> 151.6 (held by the packing);\n"
           "    at R0/dx = 16, H_pf = 8 dx: 30 -> 30.7, 60 -> 56.2, 90 -> 85.7, 120 -> 118.4, 150 -> 150.5 (145.1 by\n"
           "    the equimolar sphere, base 15 % wide) (docs/ARCHITECTURE.md, 'A wide cutoff with the default kernel')\n";
  return out;
}

}  // namespace pfsph_scene
