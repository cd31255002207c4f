// The checkpoint frame (pfsph_io/checkpoint_frame.hpp): plain byte checks, no HDF5.
#include "pfsph_io/checkpoint_frame.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace pfsph_io {

namespace {

constexpr char kMagic[8] = {'P', 'F', 'S', 'P', 'H', 'C', 'K', 'P'};
constexpr unsigned char kHdf5Signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
constexpr std::size_t kVersionAt = 8, kHeaderSizeAt = 12, kLengthAt = 16, kPayloadSumAt = 24, kHeaderSumAt = 32,
                      kFieldsEnd = 40;

// Fixed little-endian fields, whatever the host's byte order.
void put(CheckpointHeaderBytes& h, std::size_t at, std::uint64_t value, int bytes) {
  for (int k = 0; k < bytes; ++k) h[at + k] = static_cast<std::byte>((value >> (8 * k)) & 0xff);
}
std::uint64_t get(std::span<const std::byte> h, std::size_t at, int bytes) {
  std::uint64_t value = 0;
  for (int k = 0; k < bytes; ++k) value |= std::to_integer<std::uint64_t>(h[at + k]) << (8 * k);
  return value;
}

std::uint64_t headerChecksum(std::span<const std::byte> header) {
  CheckpointHeaderBytes copy;
  std::copy_n(header.begin(), kCheckpointHeaderSize, copy.begin());
  put(copy, kHeaderSumAt, 0, 8);
  return fnv1a64(copy);
}

[[noreturn]] void refuse(const std::string& name, const std::string& fault) {
  throw CheckpointError("checkpoint '" + name + "': " + fault);
}

std::string hex(std::uint64_t v) {
  char text[19];
  std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(v));
  return text;
}

}  // namespace

std::uint64_t fnv1a64(std::span<const std::byte> bytes, std::uint64_t state) {
  for (const std::byte b : bytes) {
    state ^= std::to_integer<std::uint64_t>(b);
    state *= 1099511628211ull;
  }
  return state;
}

CheckpointHeaderBytes makeCheckpointHeader(std::uint64_t payloadLength, std::uint64_t payloadChecksum) {
  CheckpointHeaderBytes h{};
  std::memcpy(h.data(), kMagic, sizeof kMagic);
  put(h, kVersionAt, kCheckpointFormatVersion, 4);
  put(h, kHeaderSizeAt, kCheckpointHeaderSize, 4);
  put(h, kLengthAt, payloadLength, 8);
  put(h, kPayloadSumAt, payloadChecksum, 8);
  put(h, kHeaderSumAt, headerChecksum(h), 8);
  return h;
}

CheckpointHeader checkCheckpointHeader(std::span<const std::byte> header, std::uint64_t fileSize, const std::string& name) {
  const std::size_t available = std::min<std::size_t>(header.size(), fileSize);
  if (available >= sizeof kHdf5Signature && std::memcmp(header.data(), kHdf5Signature, sizeof kHdf5Signature) == 0)
    refuse(name, "an HDF5 file without the pfsph checkpoint header (written by pfsph before checkpoint format 1, or by "
                 "another program); refused, since its integrity cannot be checked");
  if (available < sizeof kMagic || std::memcmp(header.data(), kMagic, sizeof kMagic) != 0)
    refuse(name, available < sizeof kMagic ? "truncated: " + std::to_string(fileSize) + " bytes, no room for the header"
                                           : "not a pfsph checkpoint (the file does not start with 'PFSPHCKP')");
  if (available < kCheckpointHeaderSize)
    refuse(name, "truncated: " + std::to_string(fileSize) + " bytes, shorter than the " +
                     std::to_string(kCheckpointHeaderSize) + "-byte header");
  CheckpointHeader h;
  h.version = static_cast<std::uint32_t>(get(header, kVersionAt, 4));
  if (h.version != kCheckpointFormatVersion)
    refuse(name, "unknown checkpoint format version " + std::to_string(h.version) + " (this pfsph reads version " +
                     std::to_string(kCheckpointFormatVersion) + ")");
  const std::uint64_t stored = get(header, kHeaderSumAt, 8), computed = headerChecksum(header);
  if (stored != computed)
    refuse(name, "header corrupted: header checksum " + hex(computed) + " does not match the stored " + hex(stored));
  if (get(header, kHeaderSizeAt, 4) != kCheckpointHeaderSize)
    refuse(name, "header corrupted: header size " + std::to_string(get(header, kHeaderSizeAt, 4)) + ", expected " +
                     std::to_string(kCheckpointHeaderSize));
  if (std::any_of(header.begin() + kFieldsEnd, header.begin() + kCheckpointHeaderSize, [](std::byte b) { return b != std::byte{0}; }))
    refuse(name, "header corrupted: its reserved bytes are not zero");
  h.payloadLength = get(header, kLengthAt, 8);
  h.payloadChecksum = get(header, kPayloadSumAt, 8);
  const std::uint64_t actual = fileSize - kCheckpointHeaderSize;
  if (actual < h.payloadLength)
    refuse(name, "truncated: the header announces " + std::to_string(h.payloadLength) + " payload bytes, the file holds " +
                     std::to_string(actual));
  if (actual > h.payloadLength)
    refuse(name, std::to_string(actual - h.payloadLength) + " bytes after the announced end of the payload (" +
                     std::to_string(h.payloadLength) + " bytes); the file was appended to or overwritten");
  return h;
}

void checkCheckpointPayload(const CheckpointHeader& header, std::uint64_t payloadChecksum, const std::string& name) {
  if (payloadChecksum != header.payloadChecksum)
    refuse(name, "checksum mismatch: the payload's FNV-1a-64 is " + hex(payloadChecksum) + ", the header says " +
                     hex(header.payloadChecksum) + " (the file is corrupted)");
}

CheckpointHeader verifyCheckpointImage(std::span<const std::byte> image, const std::string& name) {
  const CheckpointHeader h = checkCheckpointHeader(image, image.size(), name);
  checkCheckpointPayload(h, fnv1a64(image.subspan(kCheckpointHeaderSize)), name);
  return h;
}

}  // namespace pfsph_io
