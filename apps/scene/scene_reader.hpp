#pragma once
//! Reads typed values from a scene file's YAML nodes; every fault is a SceneError naming the file,
//! the line and the key.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <string>

#include "scene_description.hpp"
#include "scene_file.hpp"

namespace pfsph_scene {

class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& message) const {
    const int line = at.IsDefined() ? at.Mark().line + 1 : 0;
    throw SceneError(sceneMessage(file_, line, key, message));
  }

  void requireMap(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) fail(n, key, "must be a mapping of keys to values");
  }

  void allowOnly(const YAML::Node& map, const std::string& where, std::initializer_list<const char*> keys) const {
    requireMap(map, where);
    for (const auto& kv : map) {
      const std::string k = key(kv.first, where);
      if (std::none_of(keys.begin(), keys.end(), [&](const char* a) { return k == a; })) {
        std::string list;
        for (const char* a : keys) list += std::string(list.empty() ? "" : ", ") + a;
        fail(kv.first, join(where, k), "unknown key (expected one of: " + list + ")");
      }
    }
  }

  //! A mapping key as text; YAML allows a list or a mapping as a key, a scene file does not.
  std::string key(const YAML::Node& k, const std::string& where) const {
    if (!k.IsScalar()) fail(k, where, "a key must be a plain name, not a list or a mapping");
    return k.Scalar();
  }

  static std::string join(const std::string& where, const std::string& key) { return where.empty() ? key : where + "." + key; }

  Real number(const YAML::Node& n, const std::string& key) const {
    if (n.IsNull()) fail(n, key, "has no value (a number is needed)");
    if (!n.IsScalar()) fail(n, key, "must be a number");
    failIfOutOfRange(n, key);
    try {
      const Real v = n.as<double>();
      if (!std::isfinite(v)) fail(n, key, "must be a finite number");
      return v;
    } catch (const YAML::BadConversion&) {
      fail(n, key, "must be a number, got '" + n.Scalar() + "'");
    }
  }
  //! A number written beyond what a double holds (1e400, 1e-400) is named as such: yaml-cpp either
  //! refuses it as no number or reads it as zero.
  void failIfOutOfRange(const YAML::Node& n, const std::string& key) const {
    const std::string& text = n.Scalar();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || errno != ERANGE) return;
    if (std::abs(v) > 1) fail(n, key, "lies beyond the range of a double-precision number (about 1.8e308), got " + text);
    if (v == 0 || std::abs(v) < std::numeric_limits<double>::min())
      fail(n, key, "is too small for a double-precision number (it underflows below 2.2e-308), got " + text);
  }
  Real positive(const YAML::Node& n, const std::string& key) const {
    const Real v = number(n, key);
    if (!(v > 0)) fail(n, key, "must be greater than zero, got " + n.Scalar());
    return v;
  }
  Real nonNegative(const YAML::Node& n, const std::string& key) const {
    const Real v = number(n, key);
    if (v < 0) fail(n, key, "must not be negative, got " + n.Scalar());
    return v;
  }
  Real angle(const YAML::Node& n, const std::string& key) const {
    const Real v = number(n, key);
    if (v < 0 || v > 180) fail(n, key, "a contact angle lies between 0 and 180 degrees, got " + n.Scalar());
    return v;
  }
  Vec3 vector3(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, key, "must be a list of three numbers [x, y, z]");
    return Vec3(number(n[0], key + "[0]"), number(n[1], key + "[1]"), number(n[2], key + "[2]"));
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be a text value");
    return n.Scalar();
  }
  const YAML::Node required(const YAML::Node& map, const char* key, const std::string& where) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, join(where, key), "is required");
    return n;
  }

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

}  // namespace pfsph_scene
