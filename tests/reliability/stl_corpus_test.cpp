// Bad STL files (issue #10): each is refused with an StlError (parsing) or a MeshError (repair) that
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

}  // namespace
