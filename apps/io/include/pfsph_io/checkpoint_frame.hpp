#pragma once
//! The integrity frame of a checkpoint file, checked before HDF5 sees a byte (HDF5 is not hardened
//! against crafted files). A checkpoint is an HDF5 file with a 512-byte user block, so h5dump still
//! reads it; the user block holds this header (little-endian):
//!
//!   offset  size  field
//!        0     8  magic "PFSPHCKP"
//!        8     4  format version (kCheckpointFormatVersion)
//!       12     4  header size (512)
//!       16     8  payload length: the bytes after the header (the HDF5 file proper)
//!       24     8  FNV-1a-64 of the payload
//!       32     8  FNV-1a-64 of the 512 header bytes with this field read as zero
//!       40   472  zero
//!
//! No HDF5 here: the checks are plain byte arithmetic, so they can be fuzzed on their own.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace pfsph_io {

//! A checkpoint refused by its frame or its contents; the message names the file and the fault.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::size_t kCheckpointHeaderSize = 512;  // an HDF5 user block: a power of two ≥ 512
inline constexpr std::uint32_t kCheckpointFormatVersion = 1;
inline constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;

//! FNV-1a-64, continued from `state` (chunked input gives the same value as one call). Any change of
//! a single byte changes the result, since each step is a bijection of the state.
std::uint64_t fnv1a64(std::span<const std::byte> bytes, std::uint64_t state = kFnvOffsetBasis);

using CheckpointHeaderBytes = std::array<std::byte, kCheckpointHeaderSize>;

//! The header for a payload of `payloadLength` bytes whose FNV-1a-64 is `payloadChecksum`.
CheckpointHeaderBytes makeCheckpointHeader(std::uint64_t payloadLength, std::uint64_t payloadChecksum);

struct CheckpointHeader {
  std::uint32_t version = 0;
  std::uint64_t payloadLength = 0;
  std::uint64_t payloadChecksum = 0;
};

//! Checks the first bytes of a checkpoint file of `fileSize` bytes: magic, version, header checksum,
//! and payload length against the file size. `header` may be shorter than a header (a truncated file).
//! Throws CheckpointError "checkpoint 'NAME': FAULT".
CheckpointHeader checkCheckpointHeader(std::span<const std::byte> header, std::uint64_t fileSize, const std::string& name);

//! Compares the payload checksum a reader computed with the header's.
void checkCheckpointPayload(const CheckpointHeader& header, std::uint64_t payloadChecksum, const std::string& name);

//! Both checks on a whole file image in memory; returns the header.
CheckpointHeader verifyCheckpointImage(std::span<const std::byte> image, const std::string& name);

}  // namespace pfsph_io
