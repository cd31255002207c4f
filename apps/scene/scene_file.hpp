#pragma once
//! Reading a scene file (YAML; every key in docs/scenes.md). Every fault (a YAML syntax error, an
//! unknown key, a wrong type, a missing file, an impossible value) raises SceneError before any work
//! starts, naming the file, the line and the key.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "scene_description.hpp"

namespace pfsph_scene {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

SceneDescription loadScene(const std::filesystem::path& file);

//! The same from text in memory (also the fuzzing entry point): `file` names the scene in messages,
//! and relative STL paths are looked up next to it. Reads no file but checks that STL files exist.
SceneDescription loadSceneText(const std::string& text, const std::filesystem::path& file);

//! "FILE:LINE: KEY: MESSAGE" (line 1-based; 0 leaves it out).
std::string sceneMessage(const std::filesystem::path& file, int line, const std::string& key, const std::string& message);

}  // namespace pfsph_scene
