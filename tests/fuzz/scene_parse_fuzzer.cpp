// libFuzzer harness: the scene reader (pfsph_scene::loadSceneText: YAML to a checked SceneDescription,
// no build, no run) on arbitrary text. Outcomes other than a description or a SceneError are findings.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)pfsph_scene::loadSceneText(std::string(reinterpret_cast<const char*>(data), size), "/nonexistent/fuzz.yaml");
  } catch (const pfsph_scene::SceneError&) {
  }
  return 0;
}
