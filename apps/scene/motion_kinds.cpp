// Wall motion kinds (motion_kinds.hpp).
#include "motion_kinds.hpp"

#include <algorithm>
#include <array>

namespace pfsph_scene {

namespace {

void readConstantVelocity(const Reader& r, const YAML::Node& n, const std::string& where, MotionSpec& m) {
  r.allowOnly(n, where, {"type", "velocity"});
  m.vector = r.vector3(r.required(n, "velocity", where), where + ".velocity");
}

void readHarmonic(const Reader& r, const YAML::Node& n, const std::string& where, MotionSpec& m) {
  r.allowOnly(n, where, {"type", "amplitude", "frequency"});
  m.vector = r.vector3(r.required(n, "amplitude", where), where + ".amplitude");
  m.rate = r.positive(r.required(n, "frequency", where), where + ".frequency");
}

void readRotation(const Reader& r, const YAML::Node& n, const std::string& where, MotionSpec& m) {
  r.allowOnly(n, where, {"type", "centre", "axis", "angular_speed"});
  m.centre = r.vector3(r.required(n, "centre", where), where + ".centre");
  m.vector = r.vector3(r.required(n, "axis", where), where + ".axis");
  if (!(m.vector.norm() > 0)) r.fail(n["axis"], where + ".axis", "must not be the zero vector");
  m.rate = r.number(r.required(n, "angular_speed", where), where + ".angular_speed");
}

void readFree(const Reader& r, const YAML::Node& n, const std::string& where, MotionSpec& m) {
  r.allowOnly(n, where, {"type", "density", "velocity", "angular_velocity", "joint"});
  m.density = r.positive(r.required(n, "density", where), where + ".density");
  if (const auto v = n["velocity"]) m.vector = r.vector3(v, where + ".velocity");
  if (const auto v = n["angular_velocity"]) m.angularVelocity = r.vector3(v, where + ".angular_velocity");
  const auto j = n["joint"];
  if (!j) return;
  const std::string at = where + ".joint";
  r.requireMap(j, at);
  const std::string kind = r.text(r.required(j, "type", at), at + ".type");
  if (kind == "hinge") {
    r.allowOnly(j, at, {"type", "point", "axis"});
    m.joint = MotionSpec::Joint::Hinge;
    m.jointAxis = r.vector3(r.required(j, "axis", at), at + ".axis");
    if (!(m.jointAxis.norm() > 0)) r.fail(j["axis"], at + ".axis", "must not be the zero vector");
  } else if (kind == "fixed_point") {
    r.allowOnly(j, at, {"type", "point"});
    m.joint = MotionSpec::Joint::FixedPoint;
  } else {
    r.fail(j["type"], at + ".type", "unknown joint '" + kind + "' (expected hinge or fixed_point)");
  }
  m.jointPoint = r.vector3(r.required(j, "point", at), at + ".point");
}

void readDeformable(const Reader& r, const YAML::Node& n, const std::string& where, MotionSpec& m) {
  r.allowOnly(n, where, {"type", "density", "young_modulus", "poisson_ratio", "damping", "element_size", "clamp"});
  m.density = r.positive(r.required(n, "density", where), where + ".density");
  m.youngModulus = r.positive(r.required(n, "young_modulus", where), where + ".young_modulus");
  if (const auto v = n["poisson_ratio"]) {
    m.poissonRatio = r.number(v, where + ".poisson_ratio");
    if (!(m.poissonRatio > -1 && m.poissonRatio < 0.5)) r.fail(v, where + ".poisson_ratio", "must lie in (-1, 0.5)");
  }
  if (const auto v = n["damping"]) {
    m.damping = r.number(v, where + ".damping");
    if (!(m.damping >= 0)) r.fail(v, where + ".damping", "must not be negative");
  }
  if (const auto v = n["element_size"]) m.elementSize = r.positive(v, where + ".element_size");
  if (const auto v = n["clamp"]) {
    if (!v.IsSequence()) r.fail(v, where + ".clamp", "must be a list of surface names");
    for (std::size_t k = 0; k < v.size(); ++k) m.clampSurfaces.push_back(r.text(v[k], where + ".clamp[" + std::to_string(k) + "]"));
  }
}

const std::array<MotionKind, 5> kMotionKinds{{
    {"constant_velocity", MotionSpec::Kind::ConstantVelocity, nullptr, nullptr, readConstantVelocity,
     [](const MotionSpec& m) -> std::shared_ptr<const wall::WallMotion> { return std::make_shared<wall::ConstantVelocity>(m.vector); }},
    {"harmonic", MotionSpec::Kind::Harmonic, nullptr, nullptr, readHarmonic,
     [](const MotionSpec& m) -> std::shared_ptr<const wall::WallMotion> { return std::make_shared<wall::HarmonicTranslation>(m.vector, m.rate); }},
    {"rotation", MotionSpec::Kind::Rotation, nullptr, nullptr, readRotation,
     [](const MotionSpec& m) -> std::shared_ptr<const wall::WallMotion> {
       return std::make_shared<wall::SteadyRotation>(m.centre, m.vector, m.rate);
     }},
    {"free", MotionSpec::Kind::Free, "a free body", "it has a volume, hence a mass", readFree, nullptr},
    {"deformable", MotionSpec::Kind::Deformable, "a deformable body", "it is meshed into tetrahedra", readDeformable, nullptr},
}};

}  // namespace

std::span<const MotionKind> motionKinds() { return kMotionKinds; }

const MotionKind* motionKindOf(MotionSpec::Kind kind) {
  const auto it = std::find_if(kMotionKinds.begin(), kMotionKinds.end(), [&](const MotionKind& k) { return k.kind == kind; });
  return it == kMotionKinds.end() ? nullptr : &*it;
}

MotionSpec readMotion(const Reader& r, const YAML::Node& n, const std::string& where) {
  r.requireMap(n, where);
  MotionSpec m;
  const std::string type = r.text(r.required(n, "type", where), where + ".type");
  const auto it = std::find_if(kMotionKinds.begin(), kMotionKinds.end(), [&](const MotionKind& k) { return type == k.type; });
  if (it == kMotionKinds.end()) {
    std::string expected;
    for (std::size_t k = 0; k < kMotionKinds.size(); ++k)
      expected += std::string(k == 0 ? "" : k + 1 == kMotionKinds.size() ? " or " : ", ") + kMotionKinds[k].type;
    r.fail(n["type"], where + ".type", "unknown motion '" + type + "' (expected " + expected + ")");
  }
  m.kind = it->kind;
  it->read(r, n, where, m);
  return m;
}

}  // namespace pfsph_scene
