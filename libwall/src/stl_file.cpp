// STL reading and writing (wall/stl_file.hpp). Plain parsing: CGAL's soup reader cannot tell which
// `solid` block a triangle came from, and the surface id is what carries a wettability.
#include "wall/stl_file.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <Eigen/Geometry>  // cross

namespace wall {

namespace {

std::string where(const std::filesystem::path& file) { return "STL file '" + file.string() + "'"; }

sph::Vec3 facetNormal(const sph::Vec3& a, const sph::Vec3& b, const sph::Vec3& c) {
  const sph::Vec3 n = (b - a).cross(c - a);
  const double len = n.norm();
  return len > 0 ? sph::Vec3(n / len) : sph::Vec3::Zero();
}

TriangleSoup readBinary(const std::filesystem::path& file, const std::string& bytes) {
  TriangleSoup soup;
  soup.surfaceNames.push_back(file.stem().string());
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* record = bytes.data() + 84 + 50 * static_cast<std::size_t>(t);
    float v[12];
    std::memcpy(v, record, sizeof v);
    sph::Vec3 p[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = sph::Vec3(v[3 + 3 * k], v[4 + 3 * k], v[5 + 3 * k]);
      if (!p[k].allFinite())
        throw StlError(where(file) + ": triangle " + std::to_string(t) + " (byte " + std::to_string(84 + 50 * t) +
                       ") has a non-finite vertex");
    }
    soup.add(p[0], p[1], p[2], 0);
  }
  return soup;
}

TriangleSoup readAscii(const std::filesystem::path& file, const std::string& text) {
  TriangleSoup soup;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0, solid = -1, vertexCount = 0, facetLine = 0;
  sph::Vec3 p[3];
  auto fail = [&](const std::string& what) {
    throw StlError(where(file) + ", line " + std::to_string(lineNo) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++lineNo;
    std::istringstream words(line);
    std::string key;
    if (!(words >> key)) continue;
    if (key == "solid") {
      if (solid >= 0) fail("'solid' inside solid '" + soup.surfaceNames[solid] + "' (missing 'endsolid')");
      std::string name;
      std::getline(words >> std::ws, name);
      while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
      soup.surfaceNames.push_back(name.empty() ? file.stem().string() + "_" + std::to_string(soup.surfaceNames.size())
                                               : name);
      solid = static_cast<int>(soup.surfaceNames.size()) - 1;
    } else if (key == "endsolid") {
      if (solid < 0) fail("'endsolid' without 'solid'");
      if (facetLine) fail("'endsolid' inside the facet that starts on line " + std::to_string(facetLine));
      solid = -1;
    } else if (key == "facet") {
      if (solid < 0) fail("'facet' outside any solid");
      if (facetLine) fail("'facet' inside the facet that starts on line " + std::to_string(facetLine));
      facetLine = lineNo;
      vertexCount = 0;
    } else if (key == "outer" || key == "endloop") {
      if (!facetLine) fail("'" + key + "' outside a facet");
    } else if (key == "vertex") {
      if (!facetLine) fail("'vertex' outside a facet");
      if (vertexCount == 3) fail("a facet with more than three vertices");
      double x, y, z;
      if (!(words >> x >> y >> z)) fail("a vertex needs three numbers");
      p[vertexCount] = sph::Vec3(x, y, z);
      if (!p[vertexCount].allFinite()) fail("non-finite vertex coordinate");
      ++vertexCount;
    } else if (key == "endfacet") {
      if (!facetLine) fail("'endfacet' without 'facet'");
      if (vertexCount != 3) fail("the facet that starts on line " + std::to_string(facetLine) + " has " +
                                 std::to_string(vertexCount) + " vertices, not 3");
      soup.add(p[0], p[1], p[2], solid);
      facetLine = 0;
    } else {
      fail("unexpected '" + key + "'");
    }
  }
  if (facetLine) throw StlError(where(file) + ": ends inside the facet that starts on line " + std::to_string(facetLine));
  if (solid >= 0) throw StlError(where(file) + ": ends inside solid '" + soup.surfaceNames[solid] + "' (missing 'endsolid')");
  return soup;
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

TriangleSoup readStl(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw StlError(where(file) + ": cannot be opened");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) throw StlError(where(file) + ": is empty");
  TriangleSoup soup;
  std::uint32_t count = 0;
  if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, 4);
  const bool binarySize = bytes.size() >= 84 && bytes.size() == 84 + 50 * static_cast<std::size_t>(count);
  const std::size_t firstWord = bytes.find_first_not_of(" \t\r\n");
  const bool asciiStart = firstWord != std::string::npos && bytes.compare(firstWord, 5, "solid") == 0;
  if (binarySize) {
    soup = readBinary(file, bytes);
  } else if (asciiStart) {
    soup = readAscii(file, bytes);
  } else if (bytes.size() < 84) {
    throw StlError(where(file) + ": " + std::to_string(bytes.size()) +
                   " bytes, shorter than a binary STL header (84) and not ASCII STL");
  } else {
    throw StlError(where(file) + ": binary header says " + std::to_string(count) + " triangles, i.e. " +
                   std::to_string(84 + 50 * static_cast<std::size_t>(count)) + " bytes, but the file has " +
                   std::to_string(bytes.size()) + " (truncated or not an STL file)");
  }
  if (soup.size() == 0) throw StlError(where(file) + ": contains no triangles");
  return soup;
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
