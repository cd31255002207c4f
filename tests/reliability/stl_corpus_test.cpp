// Bad STL files: each is refused with an StlError (parsing) or a MeshError (repair) that
// names the file and the fault, without a crash and without allocating by an unbacked count.
#include <gtest/gtest.h>

#include <filesystem>

#include "corpus.hpp"
#include "wall/stl_file.hpp"
#include "wall/wall_mesh.hpp"

using corpus::errorOf;
using corpus::expectMentions;
using wall::MeshError;
using wall::StlError;

namespace {

std::string readError(const std::string& name) {
  return errorOf<StlError>([&] { wall::readStl(corpus::file(name)); });
}
std::string meshError(const std::string& name) {
  return errorOf<MeshError>([&] { wall::WallMesh::fromFile(corpus::file(name)); });
}
std::string named(const std::string& name) { return "STL file '" + corpus::file(name).string() + "'"; }
// Reading the corpus STL `name` is refused with "STL file 'PATH'" followed by `rest`.
void expectReadRefused(const std::string& name, const std::string& rest) { expectMentions(readError(name), {named(name) + rest}); }

TEST(StlCorpus, BinaryTruncated) {
  expectMentions(readError("stl_binary_truncated.stl"),
                 {named("stl_binary_truncated.stl"), "header says 4 triangles, i.e. 284 bytes, but the file has only 264", "truncated"});
}

TEST(StlCorpus, BinaryWithTrailingGarbage) {
  expectMentions(readError("stl_binary_trailing_garbage.stl"),
                 {named("stl_binary_trailing_garbage.stl"), "the file has 7 bytes more (trailing data"});
}

TEST(StlCorpus, BinaryTriangleCountThatLies) {
  expectMentions(readError("stl_binary_count_lies.stl"),
                 {named("stl_binary_count_lies.stl"), "header says 3 triangles, but the file's 284 bytes hold 4", "count is wrong"});
}

TEST(StlCorpus, TwoGigaTriangleCountAllocatesNothingByIt) {
  corpus::resetLargestAllocation();
  const std::string message = readError("stl_binary_count_2g.stl");
  expectMentions(message, {named("stl_binary_count_2g.stl"), "header says 2147483648 triangles", "hold 4"});
  // 2^31 triangles would be 100 GB of records; the parser sized nothing by the count.
  EXPECT_LT(corpus::largestAllocation(), std::size_t(1) << 16);
}

TEST(StlCorpus, BinaryWhoseHeaderStartsWithSolidIsNotMistakenForAscii) {
  expectMentions(readError("stl_binary_solid_header_truncated.stl"),
                 {named("stl_binary_solid_header_truncated.stl"), "binary header says 4 triangles", "truncated"});
}

TEST(StlCorpus, BinaryNanVertex) {
  expectMentions(readError("stl_binary_nan_vertex.stl"),
                 {named("stl_binary_nan_vertex.stl"), "triangle 1 (byte 134) vertex 0 is not finite"});
}

TEST(StlCorpus, AsciiInfiniteVertex) {
  expectMentions(readError("stl_ascii_inf_vertex.stl"), {named("stl_ascii_inf_vertex.stl") + ", line 13", "vertex coordinate 'inf' is not finite"});
}

TEST(StlCorpus, AsciiEmptySolid) {
  expectMentions(readError("stl_ascii_empty_solid.stl"), {named("stl_ascii_empty_solid.stl"), "contains no triangles"});
}

TEST(StlCorpus, AsciiEmptySolidAmongOthers) {
  expectMentions(readError("stl_ascii_empty_solid_among_others.stl"),
                 {named("stl_ascii_empty_solid_among_others.stl") + ", line 31", "solid 'forgotten' has no facets"});
}

TEST(StlCorpus, AsciiGarbageIsQuotedPrintably) {
  expectMentions(readError("stl_ascii_garbage.stl"), {named("stl_ascii_garbage.stl") + ", line 7", "unexpected 'G#@!\\x01'"});
}

TEST(StlCorpus, AsciiTruncatedMidFacet) {
  expectMentions(readError("stl_ascii_truncated_mid_facet.stl"),
                 {named("stl_ascii_truncated_mid_facet.stl"), "ends inside the facet that starts on line"});
}

TEST(StlCorpus, NonManifoldPart) {
  expectMentions(meshError("stl_non_manifold.stl"), {"wall part '" + corpus::file("stl_non_manifold.stl").string() + "'", "non-manifold"});
}

TEST(StlCorpus, SelfIntersectingPart) {
  expectMentions(meshError("stl_self_intersecting.stl"),
                 {"wall part '" + corpus::file("stl_self_intersecting.stl").string() + "'", "self-intersecting"});
}

TEST(StlCorpus, ZeroAreaTrianglesOnly) {
  expectMentions(meshError("stl_zero_area_only.stl"),
                 {"wall part '" + corpus::file("stl_zero_area_only.stl").string() + "'", "no triangle left after dropping degenerate ones"});
}

TEST(StlCorpus, FuzzFoundVertexFarOutAbortedInsideCgal) {
  // Found by the wall_mesh fuzzer: a vertex at 2.5e307 m let CGAL's closest-point construction
  // overflow to inf, and GMP's exact fallback raised SIGFPE. Now refused before CGAL sees it.
  expectMentions(meshError("fuzz_wall_mesh_far_vertex.stl"),
                 {"wall part '" + corpus::file("fuzz_wall_mesh_far_vertex.stl").string() + "'", "vertex 8 lies 2.51e+307 m from the origin",
                  "beyond 1e+06 m"});
}

TEST(StlCorpus, DirectoryIsNotAnStlFile) {
  // Reading a directory (or a FIFO, a device) as a file would give nothing or never end.
  expectMentions(errorOf<StlError>([] { wall::readStl(corpus::file("")); }), {"not a regular file"});
}

TEST(StlCorpus, HugePlacementScaleIsCaughtBeforeCgal) {
  wall::Placement huge;
  huge.scale = 1e308;
  const auto soup = wall::boxSoup(sph::Vec3::Zero(), sph::Vec3::Constant(10));
  expectMentions(errorOf<MeshError>([&] { wall::WallMesh(soup, huge, "huge_box"); }),
                 {"wall part 'huge_box'", "is not finite after the placement"});
}

TEST(StlCorpus, AsciiFacetWithFourVertices) {
  expectReadRefused("stl_ascii_four_vertices.stl", ", line 7: a facet with more than three vertices");
}

TEST(StlCorpus, AsciiFacetWithTwoVertices) {
  expectReadRefused("stl_ascii_two_vertices.stl", ", line 7: the facet that starts on line 2 has 2 vertices, not 3");
}

TEST(StlCorpus, AsciiMissingEndfacet) {
  expectReadRefused("stl_ascii_missing_endfacet.stl", ", line 8: 'facet' inside the facet that starts on line 2");
}

TEST(StlCorpus, AsciiMissingEndsolid) {
  expectReadRefused("stl_ascii_missing_endsolid.stl", ": ends inside solid 'part' (missing 'endsolid')");
}

TEST(StlCorpus, AsciiSolidInsideSolid) {
  expectReadRefused("stl_ascii_solid_inside_solid.stl", ", line 30: 'solid' inside solid 'part' (missing 'endsolid')");
}

TEST(StlCorpus, AsciiVertexWithTwoNumbers) {
  expectReadRefused("stl_ascii_vertex_two_numbers.stl", ", line 13: a vertex needs three numbers");
}

TEST(StlCorpus, AsciiVertexWithFourNumbers) {
  expectReadRefused("stl_ascii_vertex_extra_number.stl", ", line 13: unexpected '1' after the vertex's three numbers");
}

TEST(StlCorpus, AsciiVertexBeyondDoubleRange) {
  expectReadRefused("stl_ascii_vertex_overflow.stl", ", line 13: vertex coordinate '1e400' is out of range");
}

TEST(StlCorpus, AsciiVertexWithDecimalComma) {
  expectReadRefused("stl_ascii_vertex_decimal_comma.stl", ", line 13: vertex coordinate '1,5' is not a number");
}

TEST(StlCorpus, EmptyFile) { expectReadRefused("stl_empty.stl", ": is empty"); }

TEST(StlCorpus, BinaryShorterThanItsHeader) {
  expectReadRefused("stl_binary_shorter_than_header.stl", ": 40 bytes, shorter than a binary STL header (84) and not ASCII STL");
}

TEST(StlCorpus, BinaryWithZeroTriangles) {
  expectReadRefused("stl_binary_zero_triangles.stl", ": contains no triangles");
}

}  // namespace

namespace {

TEST(StlCorpus, TextWithoutSolidLineIsNamedAsText) {
  expectReadRefused("stl_ascii_without_solid_line.stl", ": text, but not ASCII STL: it must begin with 'solid NAME' (it begins with 'facet normal");
}

// Read as the tetrahedron they hold, with the solid's name as written.
TEST(StlCorpus, UpperCaseKeywordsAreRead) {
  const auto soup = wall::readStl(corpus::file("stl_ascii_upper_case.stl"));
  EXPECT_EQ(soup.size(), 4u);
  EXPECT_EQ(soup.surfaceNames, std::vector<std::string>{"PART"});
}

TEST(StlCorpus, ByteOrderMarkIsSkipped) {
  const auto soup = wall::readStl(corpus::file("stl_ascii_byte_order_mark.stl"));
  EXPECT_EQ(soup.size(), 4u);
  EXPECT_EQ(soup.surfaceNames, std::vector<std::string>{"part"});
}

}  // namespace
