#pragma once
//! The wall motion kinds a scene file can name (`walls[k].motion.type`), in one table: how each is
//! read and what it gives its wall. A new prescribed motion is one entry here (and its keys in
//! docs/scenes.md); the builder and the reader take everything else from the table.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <span>
#include <string>

#include "scene_description.hpp"
#include "scene_reader.hpp"
#include "wall/wall_motion.hpp"

namespace pfsph_scene {

struct MotionKind {
  const char* type;       //!< the scene file's `type`
  MotionSpec::Kind kind;
  //! "a free body", "a deformable body" for a body the fluid moves (a closed part, no symmetry
  //! planes, all of its particles kept wherever it goes); null for a prescribed motion.
  const char* body;
  //! Why such a body needs a closed part (for the message when it is open); null for a prescribed motion.
  const char* whyClosed;
  //! Reads the kind's keys (`type` already read) into `m`, refusing any other key.
  void (*read)(const Reader& r, const YAML::Node& n, const std::string& where, MotionSpec& m);
  //! The law of a prescribed motion; null for a body (its system moves it).
  std::shared_ptr<const wall::WallMotion> (*law)(const MotionSpec& m);
};

//! Every kind a scene can name, `None` excluded.
std::span<const MotionKind> motionKinds();

//! The entry of `kind`; null for MotionSpec::Kind::None (a fixed wall).
const MotionKind* motionKindOf(MotionSpec::Kind kind);

//! Reads `walls[k].motion` (`where` names it in messages).
MotionSpec readMotion(const Reader& r, const YAML::Node& n, const std::string& where);

}  // namespace pfsph_scene
