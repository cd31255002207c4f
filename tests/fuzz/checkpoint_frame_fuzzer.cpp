// libFuzzer harness: the checkpoint frame (pfsph_io/checkpoint_frame.hpp), the layer that stands
// between a file and HDF5. Arbitrary bytes must verify or raise CheckpointError. Two properties too:
// the input framed with its own header verifies, and with any one byte changed it does not.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "pfsph_io/checkpoint_frame.hpp"

using namespace pfsph_io;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto bytes = std::as_bytes(std::span(data, size));
  try {
    (void)verifyCheckpointImage(bytes, "fuzz.h5");
  } catch (const CheckpointError&) {
  }

  // The input as a payload, framed: it must verify.
  const auto header = makeCheckpointHeader(size, fnv1a64(bytes));
  std::vector<std::byte> framed(header.begin(), header.end());
  framed.insert(framed.end(), bytes.begin(), bytes.end());
  try {
    if (verifyCheckpointImage(framed, "framed.h5").payloadLength != size) std::abort();
  } catch (const CheckpointError&) {
    std::abort();
  }
  // One byte changed (position and change taken from the input): it must be refused.
  if (size >= 2) {
    const std::size_t at = (static_cast<std::size_t>(data[0]) << 8 | data[1]) % framed.size();
    framed[at] ^= std::byte{static_cast<unsigned char>(data[size - 1] | 1)};
    try {
      (void)verifyCheckpointImage(framed, "changed.h5");
      std::abort();
    } catch (const CheckpointError&) {
    }
  }
  return 0;
}
