// libFuzzer harness: the STL parser (wall::parseStl) on arbitrary bytes. The only acceptable outcomes
// are a soup or an StlError; anything else (another exception, a crash, a leak, undefined behaviour,
// an allocation beyond -malloc_limit_mb) is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "wall/stl_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const wall::TriangleSoup soup = wall::parseStl(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.stl");
    // What the parser promises its users: three vertices per triangle, a valid surface per triangle.
    if (soup.vertices.size() != 3 * soup.size() || soup.surface.size() != soup.size()) std::abort();
    for (const int s : soup.surface)
      if (s < 0 || static_cast<std::size_t>(s) >= soup.surfaceNames.size()) std::abort();
    for (const auto& v : soup.vertices)
      if (!v.allFinite()) std::abort();
  } catch (const wall::StlError&) {
  }
  return 0;
}
