// The fuzzing seeds (tests/fuzz/seeds) as regression tests without libFuzzer: each is a valid input
// that its parser must accept, so a change that breaks a harness's starting point shows here first.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "pfsph_io/checkpoint_frame.hpp"
#include "scene_file.hpp"
#include "wall/stl_file.hpp"
#include "wall/wall_mesh.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> seeds(const std::string& harness) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(PFSPH_FUZZ_SEED_DIR) / harness)) files.push_back(entry.path());
  EXPECT_FALSE(files.empty()) << harness;
  return files;
}

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FuzzSeeds, StlSeedsParse) {
  for (const auto& file : seeds("stl_parse")) EXPECT_GT(wall::parseStl(contents(file), file).size(), 0u) << file;
}

TEST(FuzzSeeds, WallMeshSeedsRepairToClosedMeshes) {
  for (const auto& file : seeds("wall_mesh")) EXPECT_TRUE(wall::WallMesh::fromFile(file).isClosed()) << file;
}

TEST(FuzzSeeds, SceneSeedsRead) {
  for (const auto& file : seeds("scene_parse")) EXPECT_FALSE(pfsph_scene::loadSceneText(contents(file), file).bodies.empty()) << file;
}

TEST(FuzzSeeds, CheckpointFrameSeedsVerify) {
  for (const auto& file : seeds("checkpoint_frame")) {
    const std::string bytes = contents(file);
    EXPECT_NO_THROW(pfsph_io::verifyCheckpointImage(std::as_bytes(std::span(bytes)), file.string())) << file;
  }
}

}  // namespace
