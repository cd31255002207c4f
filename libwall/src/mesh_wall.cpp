// Wall particles of an STL part (wall/mesh_wall.hpp).
#include "wall/mesh_wall.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace wall {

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
  // Lattice indices i with origin + (i + ½) dx inside the box.
  Eigen::Vector3i first, last;
  for (int k = 0; k < 3; ++k) {
    first[k] = static_cast<int>(std::ceil((box.min()[k] - o.latticeOrigin[k]) / dx - 0.5));
    last[k] = static_cast<int>(std::floor((box.max()[k] - o.latticeOrigin[k]) / dx - 0.5));
  }
  struct Candidate {
    Vec3 position, normal;
    int surface;
  };
  // Blocks of 8³ lattice points: a block whose centre is farther from the surface than the wall depth
  // plus its half-diagonal holds no wall particle, and is skipped with one distance query.
  constexpr int kBlock = 8;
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
          out.push_back({q, normal, near.surface});
        }
  }
  const Real volume = dx * dx * dx;
  for (const auto& block : perBlock)
    for (const auto& c : block) {
      wall.add(c.position, c.normal, volume, o.surfaceOffset + c.surface);
      ++count.particles;
      ++count.perSurface[static_cast<std::size_t>(c.surface)];
    }
  return count;
}

}  // namespace wall
