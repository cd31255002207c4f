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
  const int slabs = std::max(0, last[2] - first[2] + 1);
  std::vector<std::vector<Candidate>> perSlab(static_cast<std::size_t>(slabs));

#pragma omp parallel for schedule(dynamic)
  for (int s = 0; s < slabs; ++s) {
    const int kz = first[2] + s;
    for (int ky = first[1]; ky <= last[1]; ++ky)
      for (int kx = first[0]; kx <= last[0]; ++kx) {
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
        const Vec3 toSurface = near.point - q;
        const bool onSurface = near.distance < 1e-9 * dx;
        Vec3 normal = onSurface ? Vec3(near.normal) : Vec3(toSurface / near.distance);
        if (onSurface && closed && o.fluidSide == MeshWallOptions::FluidSide::Inside) normal = -normal;
        perSlab[static_cast<std::size_t>(s)].push_back({q, normal, near.surface});
      }
  }
  const Real volume = dx * dx * dx;
  for (const auto& slab : perSlab)
    for (const auto& c : slab) {
      wall.add(c.position, c.normal, volume, o.surfaceOffset + c.surface);
      ++count.particles;
      ++count.perSurface[static_cast<std::size_t>(c.surface)];
    }
  return count;
}

}  // namespace wall
