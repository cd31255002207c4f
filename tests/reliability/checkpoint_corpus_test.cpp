// Bad checkpoints, made by the test from a good one since their bytes depend on HDF5:
// each is refused with a CheckpointError naming the file and the fault, before HDF5 reads a byte.
#include <gtest/gtest.h>

#include <filesystem>

#include "checkpoint_samples.hpp"
#include "corpus.hpp"
#include "pfsph_io/checkpoint_file.hpp"

using corpus::errorOf;
using corpus::expectMentions;
using pfsph_io::CheckpointError;
namespace fs = std::filesystem;

namespace {

fs::path freshCheckpoint(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "pfsph_reliability_corpus";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  fs::remove(pfsph_io::previousCheckpointPath(file));
  pfsph_io::writeCheckpoint(file, test_support::sampleCheckpoint(50), "corpus");
  return file;
}

std::string readError(const fs::path& file) {
  return errorOf<CheckpointError>([&] { pfsph_io::readCheckpoint(file); });
}

TEST(CheckpointCorpus, Truncated) {
  const fs::path file = freshCheckpoint("truncated.h5");
  test_support::truncateTo(file, fs::file_size(file) / 2);
  expectMentions(readError(file), {"checkpoint '" + file.string() + "'", "truncated"});
}

TEST(CheckpointCorpus, BitFlipped) {
  const fs::path file = freshCheckpoint("bit_flipped.h5");
  test_support::flipBit(file, fs::file_size(file) - 1, 5);
  expectMentions(readError(file), {"checkpoint '" + file.string() + "'", "checksum mismatch"});
}

TEST(CheckpointCorpus, NotACheckpoint) {
  const fs::path file = corpus::file("stl_ascii_empty_solid.stl");
  expectMentions(readError(file), {"checkpoint '" + file.string() + "'", "not a pfsph checkpoint"});
}

}  // namespace
