// Checkpoint integrity: the frame (format version, checksums) is checked before HDF5 reads
// the file, each fault is refused with a message naming the file and the fault, and a restart can fall
// back to the previous good checkpoint.
#include <gtest/gtest.h>

#include <filesystem>

#include "checkpoint_samples.hpp"
#include "pfsph_io/checkpoint_file.hpp"

using namespace test_support;
namespace fs = std::filesystem;
using pfsph_io::CheckpointError;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "pfsph_checkpoint_integrity_test";
  fs::create_directories(dir);
  fs::remove(dir / name);
  fs::remove(pfsph_io::previousCheckpointPath(dir / name));
  return dir / name;
}

// The CheckpointError message of reading `file` ("" if it reads).
std::string refusal(const fs::path& file) {
  try {
    pfsph_io::readCheckpoint(file);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

void expectRefused(const fs::path& file, const std::string& fault) {
  const std::string message = refusal(file);
  EXPECT_NE(message.find("checkpoint '" + file.string() + "'"), std::string::npos) << message;
  EXPECT_NE(message.find(fault), std::string::npos) << message;
}

TEST(CheckpointFrame, HeaderLayoutAndChecksums) {
  EXPECT_EQ(pfsph_io::fnv1a64({}), 14695981039346656037ull);
  const std::string a = "a";
  EXPECT_EQ(pfsph_io::fnv1a64(std::as_bytes(std::span(a))), 0xaf63dc4c8601ec8cull);  // the published FNV-1a-64 of "a"
  const auto header = pfsph_io::makeCheckpointHeader(1000, 0x1234);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(header.data()), 8), "PFSPHCKP");
  const auto h = pfsph_io::checkCheckpointHeader(header, 1512, "h");
  EXPECT_EQ(h.version, pfsph_io::kCheckpointFormatVersion);
  EXPECT_EQ(h.payloadLength, 1000u);
  EXPECT_EQ(h.payloadChecksum, 0x1234u);
}

TEST(CheckpointIntegrity, IsAnHdf5FileWithAUserBlockAndReadsBack) {
  const fs::path file = scratch("good.h5");
  pfsph_io::writeCheckpoint(file, sampleCheckpoint(), "good");
  const auto bytes = fileBytes(file);
  // HDF5's superblock follows the 512-byte header, so HDF5 tools still open the file.
  EXPECT_EQ(std::string(bytes.data() + 513, 3), "HDF");
  std::string provenance;
  const auto c = pfsph_io::readCheckpoint(file, &provenance);
  EXPECT_EQ(provenance, "good");
  EXPECT_EQ(c.id, sampleCheckpoint().id);
  EXPECT_EQ(c.position, sampleCheckpoint().position);
}

TEST(CheckpointIntegrity, TruncatedFileIsRefused) {
  const fs::path file = scratch("truncated.h5");
  pfsph_io::writeCheckpoint(file, sampleCheckpoint(), "");
  truncateTo(file, fs::file_size(file) - 100);
  expectRefused(file, "truncated: the header announces");
  truncateTo(file, 100);
  expectRefused(file, "truncated: 100 bytes, shorter than the 512-byte header");
  truncateTo(file, 0);
  expectRefused(file, "truncated: 0 bytes");
}

TEST(CheckpointIntegrity, FlippedBitInThePayloadIsRefused) {
  const fs::path file = scratch("payload_bit.h5");
  pfsph_io::writeCheckpoint(file, sampleCheckpoint(), "");
  flipBit(file, fs::file_size(file) / 2, 3);
  expectRefused(file, "checksum mismatch");
}

TEST(CheckpointIntegrity, FlippedBitInTheHeaderIsRefused) {
  const fs::path file = scratch("header_bit.h5");
  pfsph_io::writeCheckpoint(file, sampleCheckpoint(), "");
  flipBit(file, 20, 1);  // inside the payload length
  expectRefused(file, "header corrupted");
  pfsph_io::writeCheckpoint(file, sampleCheckpoint(), "");
  flipBit(file, 300, 7);  // reserved bytes
  expectRefused(file, "header corrupted");
  pfsph_io::writeCheckpoint(file, sampleCheckpoint(), "");
  flipBit(file, 2, 0);  // magic
  expectRefused(file, "not a pfsph checkpoint");
}

TEST(CheckpointIntegrity, UnknownFormatVersionIsRefused) {
  const fs::path file = scratch("version.h5");
  pfsph_io::writeCheckpoint(file, sampleCheckpoint(), "");
  // The version is read before the header checksum: a later format may lay out its header differently.
  auto bytes = fileBytes(file);
  bytes[8] = 2;
  writeBytes(file, bytes);
  expectRefused(file, "unknown checkpoint format version 2 (this pfsph reads version 1)");
}

TEST(CheckpointIntegrity, PlainHdf5FileIsRefusedAsUnverifiable) {
  const fs::path file = scratch("legacy.h5");
  pfsph_io::writeCheckpoint(file, sampleCheckpoint(), "");
  auto bytes = fileBytes(file);
  bytes.erase(bytes.begin(), bytes.begin() + 512);  // what pfsph wrote before format 1
  writeBytes(file, bytes);
  expectRefused(file, "an HDF5 file without the pfsph checkpoint header");
}

TEST(CheckpointIntegrity, WritingKeepsThePreviousGoodCheckpoint) {
  const fs::path file = scratch("rotate.h5");
  const fs::path previous = pfsph_io::previousCheckpointPath(file);
  EXPECT_EQ(previous.string(), file.string() + ".prev");
  pfsph_io::writeCheckpoint(file, sampleCheckpoint(5, 0.1), "first");
  EXPECT_FALSE(fs::exists(previous));
  pfsph_io::writeCheckpoint(file, sampleCheckpoint(5, 0.2), "second");
  EXPECT_EQ(pfsph_io::readCheckpoint(previous).time, 0.1);
  EXPECT_EQ(pfsph_io::readCheckpoint(file).time, 0.2);
  // A corrupted newest checkpoint is not kept as the previous one: F.prev stays the good 0.1.
  flipBit(file, fs::file_size(file) - 10);
  pfsph_io::writeCheckpoint(file, sampleCheckpoint(5, 0.3), "third");
  EXPECT_EQ(pfsph_io::readCheckpoint(previous).time, 0.1);
  EXPECT_EQ(pfsph_io::readCheckpoint(file).time, 0.3);
  EXPECT_FALSE(fs::exists(previous.string() + ".linking"));
}

TEST(CheckpointIntegrity, FallbackPicksThePreviousCheckpoint) {
  const fs::path file = scratch("fallback.h5");
  pfsph_io::writeCheckpoint(file, sampleCheckpoint(5, 0.1), "older");
  pfsph_io::writeCheckpoint(file, sampleCheckpoint(5, 0.2), "newer");
  auto intact = pfsph_io::readNewestGoodCheckpoint(file);
  EXPECT_EQ(intact.file, file);
  EXPECT_TRUE(intact.refused.empty());
  EXPECT_EQ(intact.state.time, 0.2);

  flipBit(file, 1000);
  const auto fallback = pfsph_io::readNewestGoodCheckpoint(file);
  EXPECT_EQ(fallback.file, pfsph_io::previousCheckpointPath(file));
  EXPECT_EQ(fallback.provenance, "older");
  EXPECT_EQ(fallback.state.time, 0.1);
  EXPECT_NE(fallback.refused.find("checkpoint '" + file.string() + "': checksum mismatch"), std::string::npos)
      << fallback.refused;

  // Neither reads: the error names both files and both faults.
  truncateTo(pfsph_io::previousCheckpointPath(file), 600);
  try {
    pfsph_io::readNewestGoodCheckpoint(file);
    ADD_FAILURE() << "no error when both checkpoints are bad";
  } catch (const CheckpointError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("checksum mismatch"), std::string::npos) << m;
    EXPECT_NE(m.find(".prev': truncated"), std::string::npos) << m;
  }
}

}  // namespace
