#pragma once
//! STL files as triangle soups: binary and ASCII (one or several `solid` blocks), read and written.
//!
//! Each ASCII `solid` block is one surface (its name is the surface name); a binary file is one
//! surface named after the file. The soup is what the file says, vertex for vertex: merging
//! duplicates, dropping degenerate faces and orienting happen in wall/wall_mesh.hpp. Malformed files
//! raise StlError naming the file, the line (ASCII) or byte offset (binary), and the fault.
#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sph/types.hpp"

namespace wall {

class StlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TriangleSoup {
  std::vector<sph::Vec3> vertices;                   //!< three per triangle as read (not merged)
  std::vector<std::array<std::size_t, 3>> triangles;  //!< indices into vertices
  std::vector<int> surface;                          //!< surface index of each triangle
  std::vector<std::string> surfaceNames;             //!< one per surface

  std::size_t size() const { return triangles.size(); }
  //! Appends a triangle to surface `s` (which must exist in surfaceNames).
  void add(const sph::Vec3& a, const sph::Vec3& b, const sph::Vec3& c, int s);
};

//! The closed box [lower, upper] as 12 outward triangles of one surface `name`; the first two are the
//! top (+z) face. Box walls in scenes and tests are built from it, through the same path as an STL.
TriangleSoup boxSoup(const sph::Vec3& lower, const sph::Vec3& upper, const std::string& name = "box");

//! The closed circular cylinder of `radius` whose axis runs from `start` to `end`, as a regular
//! prism of `segments` sides (vertices on the circle) with fan-triangulated end caps, outward, one
//! surface `name`. A tube of a heat-exchanger bundle, built in code.
TriangleSoup cylinderSoup(const sph::Vec3& start, const sph::Vec3& end, sph::Real radius, int segments,
                          const std::string& name = "cylinder");

//! Reads a binary or ASCII STL. Binary is recognised by its size (84 + 50 × count bytes), so a
//! binary header that happens to start with "solid" is still read as binary.
TriangleSoup readStl(const std::filesystem::path& file);

//! Parses STL bytes already in memory (readStl's parser; also the fuzzing entry point). `name`
//! stands for the file in messages and names a binary file's one surface (by its stem). Memory is
//! bounded by the input: a triangle count is believed only once the byte count matches it.
TriangleSoup parseStl(std::string_view bytes, const std::filesystem::path& name);

//! Writes binary STL (surfaces are not kept: binary STL has one solid).
void writeBinaryStl(const std::filesystem::path& file, const TriangleSoup& soup);
//! Writes ASCII STL with one `solid` block per surface, in surface order.
void writeAsciiStl(const std::filesystem::path& file, const TriangleSoup& soup);

}  // namespace wall
