// Wall particles of an STL part (wall/mesh_wall.hpp).
#include "wall/mesh_wall.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "sph/cell_grid.hpp"
#include "sph/neighbour_list.hpp"

namespace wall {

namespace {
// Blocks of 8³ lattice points: a block whose centre is farther from the surface than the wall depth
// plus its half-diagonal holds no wall particle, and is skipped with one distance query.
constexpr int kBlock = 8;
constexpr double kMaxBlocks = 1 << 28;  // one distance query each: minutes, not days

std::string roughly(double n) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", n);
  return text;
}
}  // namespace

MeshWallCount addMeshWall(ParticleWall& wall, const WallMesh& mesh, const MeshWallOptions& o) {
  const std::string where = "wall part '" + mesh.name() + "': ";
  if (!(o.spacing > 0)) throw std::invalid_argument(where + "the particle spacing must be positive");
  if (o.layers < 1) throw std::invalid_argument(where + "at least one wall layer is needed");
  const bool closed = mesh.isClosed();
  if (!closed && !(o.openThickness > 0))
    throw std::invalid_argument(where + "the part is open (not watertight): give the wall thickness of the sheet");
  const Real dx = o.spacing;
  const Real depth = closed ? o.layers * dx : std::min<Real>(o.layers * dx, o.openThickness);

  Eigen::AlignedBox3d box = mesh.bounds();
  box.min().array() -= depth;
  box.max().array() += depth;
  if (o.regionOfInterest) box = box.intersection(*o.regionOfInterest);
  MeshWallCount count;
  count.perSurface.assign(mesh.surfaceNames().size(), 0);
  if (box.isEmpty()) return count;
  // Lattice indices i with origin + (i + ½) dx inside the box. Counted in floating point first: a part
  // (or region) far larger than dx would overflow the indices, or take days block by block.
  double blockTotal = 1;
  for (int k = 0; k < 3; ++k) {
    const double points = std::floor((box.max()[k] - o.latticeOrigin[k]) / dx - 0.5) - std::ceil((box.min()[k] - o.latticeOrigin[k]) / dx - 0.5) + 1;
    const double offset = std::max(std::abs(box.min()[k] - o.latticeOrigin[k]), std::abs(box.max()[k] - o.latticeOrigin[k])) / dx;
    if (!(offset < 1e9)) throw std::invalid_argument(where + "lies beyond 1e9 dx of the lattice origin at dx = " + std::to_string(dx) + " m");
    blockTotal *= std::max(1.0, std::ceil(points / kBlock));
  }
  if (blockTotal > kMaxBlocks)
    throw std::invalid_argument(where + "at dx = " + std::to_string(dx) + " m its box holds " + roughly(blockTotal) +
                                " blocks of 8^3 lattice points to search, more than " + roughly(kMaxBlocks) +
                                " (dx too small for the part: give a smaller region of interest or a coarser dx)");
  Eigen::Vector3i first, last;
  for (int k = 0; k < 3; ++k) {
    first[k] = static_cast<int>(std::ceil((box.min()[k] - o.latticeOrigin[k]) / dx - 0.5));
    last[k] = static_cast<int>(std::floor((box.max()[k] - o.latticeOrigin[k]) / dx - 0.5));
  }
  struct Candidate {
    Vec3 position, normal;
    int surface;
    int layer;
    Real depth;
  };
  Eigen::Vector3i blocks;
  for (int k = 0; k < 3; ++k) blocks[k] = std::max(0, (last[k] - first[k] + kBlock) / kBlock);
  const int blockCount = blocks[0] * blocks[1] * blocks[2];
  const Real halfDiagonal = 0.5 * std::sqrt(3.0) * kBlock * dx;
  std::vector<std::vector<Candidate>> perBlock(static_cast<std::size_t>(blockCount));

#pragma omp parallel for schedule(dynamic)
  for (int b = 0; b < blockCount; ++b) {
    const Eigen::Vector3i block(b % blocks[0], (b / blocks[0]) % blocks[1], b / (blocks[0] * blocks[1]));
    const Eigen::Vector3i lo = first + kBlock * block;
    const Eigen::Vector3i hi = (lo.array() + kBlock - 1).min(last.array());
    const Vec3 centre = o.latticeOrigin + dx * (0.5 * (lo + hi).cast<Real>() + Vec3::Constant(0.5));
    if (mesh.nearest(centre).distance > depth + halfDiagonal) continue;
    auto& out = perBlock[static_cast<std::size_t>(b)];
    for (int kz = lo[2]; kz <= hi[2]; ++kz)
      for (int ky = lo[1]; ky <= hi[1]; ++ky)
        for (int kx = lo[0]; kx <= hi[0]; ++kx) {
          const Vec3 q = o.latticeOrigin + dx * Vec3(kx + 0.5, ky + 0.5, kz + 0.5);
          const auto near = mesh.nearest(q);
          if (near.distance >= depth) continue;
          bool solid;
          if (closed) {
            solid = mesh.inside(q) == (o.fluidSide == MeshWallOptions::FluidSide::Outside);
          } else {
            // Behind the sheet, with the nearest point inside a face: beyond the rim q − p is not along
            // the face normal, and the sheet does not wrap round its edge.
            const Real across = (q - near.point).dot(near.normal);
            solid = across < -(1 - 1e-9) * near.distance;
          }
          if (!solid) continue;
          // Towards the nearest surface point; on the surface itself the face decides.
          const bool onSurface = near.distance < 1e-9 * dx;
          Vec3 normal = onSurface ? Vec3(near.normal) : Vec3((near.point - q) / near.distance);
          if (onSurface && closed && o.fluidSide == MeshWallOptions::FluidSide::Inside) normal = -normal;
          // Layers parallel to the surface: the lattice point moves along its normal to the middle of
          // its layer, (k + ½) dx deep. On a lattice-aligned plane it is there already; on a curved or
          // oblique surface the first layer would otherwise lie anywhere from 0 to dx deep, and fluid
          // pushed along the wall finds the gaps (the leak test).
          const Real layerDepth = (std::floor(near.distance / dx) + 0.5) * dx;
          const Vec3 place = o.conformLayers ? Vec3(near.point - layerDepth * normal) : q;
          out.push_back({place, normal, near.surface, static_cast<int>(std::floor(near.distance / dx)),
                         o.conformLayers ? layerDepth : Real(near.distance)});
        }
  }
  std::vector<Candidate> all;
  for (const auto& block : perBlock) all.insert(all.end(), block.begin(), block.end());
  // Moving points onto layers can bring two of one layer close together where the surface is oblique
  // to the lattice (down to 0.2 dx). Such a pair becomes one particle carrying both volumes, so the
  // wall keeps its volume and its particles stay at least dx/2 apart within a layer.
  std::vector<Real> volume(all.size(), dx * dx * dx);
  std::vector<char> merged(all.size(), 0);
  if (o.conformLayers && !all.empty()) {
    std::vector<Vec3> places(all.size());
    for (std::size_t c = 0; c < all.size(); ++c) places[c] = all[c].position;
    sph::CellGrid grid;
    sph::NeighbourList close;
    grid.build(places, 0.5 * dx, sph::Domain{}, 3);
    close.build(grid, places, places, /*excludeSelf=*/true);
    for (std::size_t c = 0; c < all.size(); ++c) {
      if (merged[c]) continue;
      for (const sph::Index j : close.of(static_cast<sph::Index>(c))) {
        const auto other = static_cast<std::size_t>(j);
        if (other < c || merged[other] || all[other].layer != all[c].layer) continue;
        merged[other] = 1;
        volume[c] += volume[other];
      }
    }
  }
  for (std::size_t c = 0; c < all.size(); ++c) {
    if (merged[c]) continue;
    wall.add(all[c].position, all[c].normal, volume[c], o.surfaceOffset + all[c].surface, all[c].depth);
    ++count.particles;
    count.volume += volume[c];
    ++count.perSurface[static_cast<std::size_t>(all[c].surface)];
  }
  return count;
}

}  // namespace wall
