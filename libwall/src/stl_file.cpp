// STL files (wall/stl_file.hpp): soups, box soups, reading a file (parsing is in stl_parse.cpp) and
// writing binary and ASCII STL.
#include "wall/stl_file.hpp"

#include <cmath>
#include <fstream>
#include <numbers>

#include <Eigen/Geometry>  // cross

namespace wall {

namespace {

std::string where(const std::filesystem::path& file) { return "STL file '" + file.string() + "'"; }

sph::Vec3 facetNormal(const sph::Vec3& a, const sph::Vec3& b, const sph::Vec3& c) {
  const sph::Vec3 n = (b - a).cross(c - a);
  const double len = n.norm();
  return len > 0 ? sph::Vec3(n / len) : sph::Vec3::Zero();
}

}  // namespace

void TriangleSoup::add(const sph::Vec3& a, const sph::Vec3& b, const sph::Vec3& c, int s) {
  const std::size_t first = vertices.size();
  vertices.push_back(a);
  vertices.push_back(b);
  vertices.push_back(c);
  triangles.push_back({first, first + 1, first + 2});
  surface.push_back(s);
}

TriangleSoup boxSoup(const sph::Vec3& lo, const sph::Vec3& hi, const std::string& name) {
  TriangleSoup soup;
  soup.surfaceNames = {name};
  auto corner = [&](int i) { return sph::Vec3(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()); };
  // Faces as corner quads, counter-clockwise seen from outside; +z first.
  const int quads[6][4] = {{4, 5, 7, 6}, {0, 2, 3, 1}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    soup.add(corner(q[0]), corner(q[1]), corner(q[2]), 0);
    soup.add(corner(q[0]), corner(q[2]), corner(q[3]), 0);
  }
  return soup;
}

TriangleSoup cylinderSoup(const sph::Vec3& start, const sph::Vec3& end, sph::Real radius, int segments,
                          const std::string& name) {
  const sph::Vec3 axis = end - start;
  if (!(axis.norm() > 0) || !(radius > 0) || segments < 3)
    throw std::invalid_argument("cylinderSoup '" + name + "': needs a non-zero axis, a positive radius and at least 3 segments");
  const sph::Vec3 a = axis.normalized();
  const sph::Vec3 u = a.unitOrthogonal(), v = a.cross(u);  // (u, v, a) right-handed
  TriangleSoup soup;
  soup.surfaceNames = {name};
  auto rim = [&](const sph::Vec3& centre, int k) {
    const double angle = 2 * std::numbers::pi * (k % segments) / segments;  // the seam closes exactly
    return sph::Vec3(centre + radius * (std::cos(angle) * u + std::sin(angle) * v));
  };
  for (int k = 0; k < segments; ++k) {
    // Side quad, counter-clockwise seen from outside (angle grows from u towards v about a).
    soup.add(rim(start, k), rim(start, k + 1), rim(end, k + 1), 0);
    soup.add(rim(start, k), rim(end, k + 1), rim(end, k), 0);
    soup.add(end, rim(end, k), rim(end, k + 1), 0);        // end cap faces +a
    soup.add(start, rim(start, k + 1), rim(start, k), 0);  // start cap faces −a
  }
  return soup;
}

TriangleSoup readStl(const std::filesystem::path& file) {
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  if (!std::filesystem::exists(status)) throw StlError(where(file) + ": not found");
  // A directory, a FIFO or a device would read as empty or never end.
  if (!std::filesystem::is_regular_file(status)) throw StlError(where(file) + ": not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw StlError(where(file) + ": cannot be opened");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw StlError(where(file) + ": read failed");
  return parseStl(bytes, file);
}

void writeBinaryStl(const std::filesystem::path& file, const TriangleSoup& soup) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw StlError(where(file) + ": cannot be written");
  char header[80] = {};
  std::snprintf(header, sizeof header, "pfsph binary STL, %zu triangles", soup.size());
  out.write(header, 80);
  const auto count = static_cast<std::uint32_t>(soup.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : soup.triangles) {
    const sph::Vec3 &a = soup.vertices[t[0]], &b = soup.vertices[t[1]], &c = soup.vertices[t[2]];
    const sph::Vec3 n = facetNormal(a, b, c);
    float v[12];
    for (int k = 0; k < 3; ++k) {
      v[k] = static_cast<float>(n[k]);
      v[3 + k] = static_cast<float>(a[k]);
      v[6 + k] = static_cast<float>(b[k]);
      v[9 + k] = static_cast<float>(c[k]);
    }
    out.write(reinterpret_cast<const char*>(v), sizeof v);
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  }
  if (!out) throw StlError(where(file) + ": write failed");
}

void writeAsciiStl(const std::filesystem::path& file, const TriangleSoup& soup) {
  std::ofstream out(file);
  if (!out) throw StlError(where(file) + ": cannot be written");
  out.precision(17);
  for (std::size_t s = 0; s < soup.surfaceNames.size(); ++s) {
    out << "solid " << soup.surfaceNames[s] << "\n";
    for (std::size_t t = 0; t < soup.size(); ++t) {
      if (soup.surface[t] != static_cast<int>(s)) continue;
      const auto& tri = soup.triangles[t];
      const sph::Vec3 n = facetNormal(soup.vertices[tri[0]], soup.vertices[tri[1]], soup.vertices[tri[2]]);
      out << "  facet normal " << n[0] << " " << n[1] << " " << n[2] << "\n    outer loop\n";
      for (const auto k : tri) {
        const sph::Vec3& v = soup.vertices[k];
        out << "      vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
      }
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid " << soup.surfaceNames[s] << "\n";
  }
  if (!out) throw StlError(where(file) + ": write failed");
}

}  // namespace wall
