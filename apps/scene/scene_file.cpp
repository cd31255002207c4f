// Scene-file reader (scene_file.hpp). yaml-cpp parses; this file checks every key and value and
// turns the tree into a SceneDescription.
#include "scene_file.hpp"

#include <fmt/core.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <map>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "scene_limits.hpp"
#include "scene_reader.hpp"
#include "motion_kinds.hpp"

namespace pfsph_scene {

std::string sceneMessage(const std::filesystem::path& file, int line, const std::string& key, const std::string& message) {
  std::string s = file.string();
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  if (!key.empty()) s += key + ": ";
  return s + message;
}

namespace {

// Fluid presets: σ from IAPWS R1-76; ρ, μ steam-table values, to be checked against IAPWS-IF97.
struct Preset {
  const char* name;
  Real density, viscosity, surfaceTension;
  const char* source;
};
constexpr Preset kPresets[] = {
    {"water_20C", 998.2, 1.002e-3, 0.07274, "water at 20 C, 1 atm (IAPWS R1-76 for sigma)"},
    {"water_25C", 997.0, 0.890e-3, 0.07197, "water at 25 C, 1 atm (IAPWS R1-76 for sigma)"},
    {"saturated_water_7MPa", 739.7, 9.1e-5, 0.01763, "saturated water at 7 MPa, 285.8 C, BWR (steam tables, IAPWS-IF97)"},
    {"saturated_water_15.5MPa", 595.0, 6.6e-5, 0.00467,
     "saturated water at 15.5 MPa, 344.8 C, PWR system pressure (steam tables, IAPWS-IF97)"},
};

// Gas presets: air from standard tables; the steam values are steam-table values not yet checked against IAPWS-IF97.
constexpr Preset kGasPresets[] = {
    {"air_20C", 1.204, 1.81e-5, 0, "air at 20 C, 1 atm"},
    {"air_25C", 1.184, 1.85e-5, 0, "air at 25 C, 1 atm"},
    {"saturated_steam_7MPa", 36.5, 1.9e-5, 0, "saturated steam at 7 MPa, 285.8 C, BWR (steam tables, IAPWS-IF97)"},
    {"saturated_steam_15.5MPa", 102.0, 2.3e-5, 0, "saturated steam at 15.5 MPa, 344.8 C, PWR (steam tables, IAPWS-IF97)"},
};

// One preset from a table, or a message listing the known ones.
template <std::size_t N>
const Preset& findPreset(const Reader& r, const YAML::Node& p, const std::string& key, const Preset (&table)[N]) {
  const std::string name = r.text(p, key);
  const auto* it = std::find_if(std::begin(table), std::end(table), [&](const Preset& q) { return name == q.name; });
  if (it == std::end(table)) {
    std::string list;
    for (const auto& q : table) list += std::string(list.empty() ? "" : ", ") + q.name;
    r.fail(p, key, "unknown preset '" + name + "' (known: " + list + ")");
  }
  return *it;
}

FluidSpec readFluid(const Reader& r, const YAML::Node& n, const std::string& where) {
  r.allowOnly(n, where, {"name", "preset", "density", "viscosity", "surface_tension", "sound_speed", "artificial_viscosity"});
  FluidSpec f;
  f.name = r.text(r.required(n, "name", where), where + ".name");
  if (const auto p = n["preset"]) {
    const Preset* it = &findPreset(r, p, where + ".preset", kPresets);
    f.density = it->density;
    f.viscosity = it->viscosity;
    f.surfaceTension = it->surfaceTension;
    f.source = it->source;
  }
  if (const auto v = n["density"]) f.density = r.positive(v, where + ".density");
  if (const auto v = n["viscosity"]) f.viscosity = r.nonNegative(v, where + ".viscosity");
  if (const auto v = n["surface_tension"]) f.surfaceTension = r.nonNegative(v, where + ".surface_tension");
  if (const auto v = n["sound_speed"]) f.soundSpeed = r.positive(v, where + ".sound_speed");
  if (const auto v = n["artificial_viscosity"]) f.artificialViscosity = r.nonNegative(v, where + ".artificial_viscosity");
  if (!(f.density > 0)) r.fail(n, where, "needs a density (or a preset)");
  return f;
}

// The gas around the liquid: name, preset, density, viscosity (no surface tension: the gas carries no
// pairwise force by the project's convention, docs/ARCHITECTURE.md "Surface tension").
FluidSpec readGas(const Reader& r, const YAML::Node& n) {
  r.allowOnly(n, "gas", {"name", "preset", "density", "viscosity"});
  FluidSpec g;
  g.name = n["name"] ? r.text(n["name"], "gas.name") : "gas";
  if (const auto p = n["preset"]) {
    const Preset& q = findPreset(r, p, "gas.preset", kGasPresets);
    g.name = n["name"] ? g.name : q.name;
    g.density = q.density;
    g.viscosity = q.viscosity;
    g.source = q.source;
  }
  if (const auto v = n["density"]) g.density = r.positive(v, "gas.density");
  if (const auto v = n["viscosity"]) g.viscosity = r.nonNegative(v, "gas.viscosity");
  if (!(g.density > 0)) r.fail(n, "gas", "needs a density (or a preset)");
  return g;
}

int fluidIndex(const Reader& r, const SceneDescription& s, const YAML::Node& n, const std::string& key) {
  const std::string name = r.text(n, key);
  for (std::size_t k = 0; k < s.fluids.size(); ++k)
    if (s.fluids[k].name == name) return static_cast<int>(k);
  r.fail(n, key, "no fluid named '" + name + "' in 'fluids'");
}

BodySpec readBody(const Reader& r, const SceneDescription& s, const YAML::Node& n, const std::string& where) {
  BodySpec b;
  b.line = n.Mark().line + 1;
  r.requireMap(n, where);
  const std::string shape = r.text(r.required(n, "shape", where), where + ".shape");
  if (shape == "sphere") {
    r.allowOnly(n, where, {"shape", "fluid", "diameter", "centre", "velocity"});
    b.shape = BodySpec::Shape::Sphere;
    b.diameter = r.positive(r.required(n, "diameter", where), where + ".diameter");
    b.centre = r.vector3(r.required(n, "centre", where), where + ".centre");
  } else if (shape == "box") {
    r.allowOnly(n, where, {"shape", "fluid", "lower", "upper", "velocity"});
    b.shape = BodySpec::Shape::Box;
    b.lower = r.vector3(r.required(n, "lower", where), where + ".lower");
    b.upper = r.vector3(r.required(n, "upper", where), where + ".upper");
    if (!((b.upper - b.lower).array() > 0).all()) r.fail(n["upper"], where + ".upper", "must exceed 'lower' on every axis");
  } else if (shape == "film") {
    r.allowOnly(n, where, {"shape", "fluid", "wall", "thickness", "lower", "upper", "velocity"});
    b.shape = BodySpec::Shape::Film;
    b.wall = r.text(r.required(n, "wall", where), where + ".wall");
    b.thickness = r.positive(r.required(n, "thickness", where), where + ".thickness");
    if (n["lower"] || n["upper"]) {
      b.hasRegion = true;
      b.lower = r.vector3(r.required(n, "lower", where), where + ".lower");
      b.upper = r.vector3(r.required(n, "upper", where), where + ".upper");
      if (!((b.upper - b.lower).array() > 0).all()) r.fail(n["upper"], where + ".upper", "must exceed 'lower' on every axis");
    }
  } else {
    r.fail(n["shape"], where + ".shape", "unknown shape '" + shape + "' (expected sphere, box or film)");
  }
  b.fluid = fluidIndex(r, s, r.required(n, "fluid", where), where + ".fluid");
  if (const auto v = n["velocity"]) b.velocity = r.vector3(v, where + ".velocity");
  return b;
}

WallSpec readWall(const Reader& r, const YAML::Node& n, const std::string& where) {
  r.allowOnly(n, where, {"name", "stl", "box", "scale", "translate", "rotate", "fluid_side", "thickness", "contact_angle",
                         "surfaces", "motion", "layers"});
  WallSpec w;
  w.line = n.Mark().line + 1;
  w.name = r.text(r.required(n, "name", where), where + ".name");
  const auto stl = n["stl"], box = n["box"];
  if (bool(stl) == bool(box)) r.fail(n, where, "give exactly one of 'stl' (a file) or 'box' (a primitive)");
  if (stl) {
    const std::filesystem::path given = r.text(stl, where + ".stl");
    // Relative paths are looked up next to the scene file first, then from the working directory.
    const std::filesystem::path nextToScene = r.file().parent_path() / given;
    // The error_code form: a name too long for the file system is "not found", not an exception.
    std::error_code ignored;
    w.stl = given.is_absolute() ? given : (std::filesystem::exists(nextToScene, ignored) ? nextToScene : given);
    if (!std::filesystem::exists(w.stl, ignored))
      r.fail(stl, where + ".stl", "file '" + given.string() + "' not found (looked next to the scene file and in the working directory)");
  } else {
    r.allowOnly(box, where + ".box", {"lower", "upper"});
    w.boxLower = r.vector3(r.required(box, "lower", where + ".box"), where + ".box.lower");
    w.boxUpper = r.vector3(r.required(box, "upper", where + ".box"), where + ".box.upper");
    if (!((w.boxUpper - w.boxLower).array() > 0).all()) r.fail(box["upper"], where + ".box.upper", "must exceed 'lower' on every axis");
  }
  if (const auto v = n["scale"]) w.scale = r.positive(v, where + ".scale");
  if (const auto v = n["translate"]) w.translate = r.vector3(v, where + ".translate");
  if (const auto v = n["rotate"]) {
    r.allowOnly(v, where + ".rotate", {"axis", "degrees"});
    w.rotationAxis = r.vector3(r.required(v, "axis", where + ".rotate"), where + ".rotate.axis");
    if (!(w.rotationAxis.norm() > 0)) r.fail(v["axis"], where + ".rotate.axis", "must not be the zero vector");
    w.rotationDegrees = r.number(r.required(v, "degrees", where + ".rotate"), where + ".rotate.degrees");
  }
  if (const auto v = n["fluid_side"]) {
    const std::string side = r.text(v, where + ".fluid_side");
    if (side != "outside" && side != "inside") r.fail(v, where + ".fluid_side", "must be 'outside' (an obstacle) or 'inside' (a vessel)");
    w.fluidInside = side == "inside";
  }
  if (const auto v = n["thickness"]) w.thickness = r.positive(v, where + ".thickness");
  if (const auto v = n["layers"]) {
    const Real layers = r.number(v, where + ".layers");
    if (layers != std::floor(layers) || layers < 1 || layers > 16) r.fail(v, where + ".layers", "must be a whole number from 1 to 16, got " + v.Scalar());
    w.layers = static_cast<int>(layers);
  }
  if (const auto v = n["contact_angle"]) w.contactAngleDegrees = r.angle(v, where + ".contact_angle");
  if (const auto v = n["surfaces"]) {
    r.requireMap(v, where + ".surfaces");
    for (const auto& kv : v) {
      const std::string surface = r.key(kv.first, where + ".surfaces"), key = where + ".surfaces." + surface;
      r.allowOnly(kv.second, key, {"contact_angle"});
      w.surfaceContactAngleDegrees[surface] = r.angle(r.required(kv.second, "contact_angle", key), key + ".contact_angle");
    }
  }
  if (const auto v = n["motion"]) w.motion = readMotion(r, v, where + ".motion");
  return w;
}

}  // namespace

namespace {

// YAML lets a mapping repeat a key and yaml-cpp then answers with the first value, so a repeated key
// would silently drop the second: refused everywhere in the file, naming both lines. Aliases make
// the tree a graph that can expand exponentially (nested lists of aliases): past a million values
// the file is refused, as no scene has that many.
void rejectRepeatedKeys(const Reader& r, const YAML::Node& n, const std::string& where, long& budget) {
  if (--budget < 0) r.fail(n, where, "the file expands to more than a million values (aliases of aliases?)");
  if (n.IsMap()) {
    std::map<std::string, int> lines;
    for (const auto& kv : n) {
      const std::string k = r.key(kv.first, where);
      const int line = kv.first.Mark().line + 1;
      if (const auto [at, fresh] = lines.emplace(k, line); !fresh)
        r.fail(kv.first, Reader::join(where, k), "repeated key (first given at line " + std::to_string(at->second) + ")");
      rejectRepeatedKeys(r, kv.second, Reader::join(where, k), budget);
    }
  } else if (n.IsSequence()) {
    for (std::size_t k = 0; k < n.size(); ++k) rejectRepeatedKeys(r, n[k], where + "[" + std::to_string(k) + "]", budget);
  }
}

// The scene's name names its output files (NAME.h5, NAME_series.csv, ...) inside output.directory: one
// file name of portable characters, so that it can neither leave the directory ('/', '..') nor hide
// its files (a leading '.') nor break the XDMF index (characters XML or a file system treats apart).
bool isPortableCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
}
bool isPortableName(const std::string& name) {
  return !name.empty() && name.size() <= 200 && name.front() != '.' && std::all_of(name.begin(), name.end(), isPortableCharacter);
}

// The name as a message can show it: bytes outside printable ASCII as \xHH.
std::string printable(const std::string& text) {
  std::string out;
  for (const unsigned char c : text) {
    if (c >= 0x20 && c < 0x7f) out += static_cast<char>(c);
    else out += fmt::format("\\x{:02x}", c);
  }
  return out;
}

// The default name, from the scene file's own name, with every other character made '_'.
std::string portableNameOf(std::string stem) {
  for (char& c : stem)
    if (!isPortableCharacter(c)) c = '_';
  if (stem.empty() || stem.front() == '.') stem.insert(stem.begin(), 's');
  return stem.substr(0, 200);
}

SceneDescription readScene(const YAML::Node& root, const std::filesystem::path& file) {
  const Reader r(file);
  long budget = 1000000;
  rejectRepeatedKeys(r, root, "", budget);
  if (root.IsNull()) throw SceneError(sceneMessage(file, 0, "", "the file is empty (a scene file is a mapping of keys, docs/scenes.md)"));
  if (!root.IsMap()) throw SceneError(sceneMessage(file, 0, "", "a scene file is a mapping of keys (docs/scenes.md)"));
  r.allowOnly(root, "", {"name", "fluids", "gas", "bodies", "walls", "symmetry", "contact", "resolution", "models", "gravity",
                         "end_time", "output", "domain", "wall_slip"});
  SceneDescription s;
  s.file = file;
  s.name = root["name"] ? r.text(root["name"], "name") : portableNameOf(file.stem().string());
  if (!isPortableName(s.name))
    r.fail(root["name"], "name",
           "must be one file name of letters, digits, '_', '-' and '.', not starting with '.' (it names the output files), got '" +
               printable(s.name) + "'");

  const auto fluids = r.required(root, "fluids", "");
  if (!fluids.IsSequence() || fluids.size() == 0) r.fail(fluids, "fluids", "must be a non-empty list");
  if (fluids.size() > 1) r.fail(fluids, "fluids", "scene files take one liquid for now (the surrounding gas goes under 'gas')");
  for (std::size_t k = 0; k < fluids.size(); ++k) s.fluids.push_back(readFluid(r, fluids[k], "fluids[" + std::to_string(k) + "]"));
  if (const auto g = root["gas"]) {
    s.gas = readGas(r, g);
    s.gasLine = g.Mark().line + 1;
    if (s.gas->density >= s.fluids.front().density)
      r.fail(g, "gas", "the gas must be lighter than the liquid (" + std::to_string(s.gas->density) + " >= " +
                           std::to_string(s.fluids.front().density) + " kg/m3)");
  }

  const auto bodies = r.required(root, "bodies", "");
  if (!bodies.IsSequence() || bodies.size() == 0) r.fail(bodies, "bodies", "must be a non-empty list of fluid bodies");
  for (std::size_t k = 0; k < bodies.size(); ++k) s.bodies.push_back(readBody(r, s, bodies[k], "bodies[" + std::to_string(k) + "]"));

  if (const auto walls = root["walls"]) {
    if (!walls.IsSequence()) r.fail(walls, "walls", "must be a list");
    std::set<std::string> names;
    for (std::size_t k = 0; k < walls.size(); ++k) {
      s.walls.push_back(readWall(r, walls[k], "walls[" + std::to_string(k) + "]"));
      if (!names.insert(s.walls.back().name).second) r.fail(walls[k]["name"], "walls[" + std::to_string(k) + "].name", "a wall of that name exists already");
    }
  }
  if (const auto sym = root["symmetry"]) {
    if (!sym.IsSequence()) r.fail(sym, "symmetry", "must be a list of planes");
    for (std::size_t k = 0; k < sym.size(); ++k) {
      const std::string where = "symmetry[" + std::to_string(k) + "]";
      r.allowOnly(sym[k], where, {"axis", "at", "fluid_side"});
      SymmetrySpec p;
      const std::string axis = r.text(r.required(sym[k], "axis", where), where + ".axis");
      if (axis != "x" && axis != "y" && axis != "z") r.fail(sym[k]["axis"], where + ".axis", "must be x, y or z");
      p.axis = axis[0] - 'x';
      p.position = r.number(r.required(sym[k], "at", where), where + ".at");
      const std::string side = r.text(r.required(sym[k], "fluid_side", where), where + ".fluid_side");
      if (side != "+" && side != "-") r.fail(sym[k]["fluid_side"], where + ".fluid_side", "must be '+' or '-' (the side the fluid is on)");
      p.fluidSide = side == "+" ? +1 : -1;
      s.symmetry.push_back(p);
    }
  }

  if (const auto c = root["contact"]) {
    r.allowOnly(c, "contact", {"stiffness", "restitution", "friction"});
    if (const auto v = c["stiffness"]) s.contact.stiffness = r.positive(v, "contact.stiffness");
    if (const auto v = c["restitution"]) {
      s.contact.restitution = r.positive(v, "contact.restitution");
      if (s.contact.restitution > 1) r.fail(v, "contact.restitution", "must lie in (0, 1]");
    }
    if (const auto v = c["friction"]) s.contact.friction = r.number(v, "contact.friction");
    if (s.contact.friction < 0) r.fail(c["friction"], "contact.friction", "must not be negative");
  }

  const auto res = r.required(root, "resolution", "");
  s.resolutionLine = res.Mark().line + 1;
  r.allowOnly(res, "resolution", {"dx", "particles_per_radius", "smoothing_length_ratio", "pairwise_cutoff_ratio", "time_step_factor"});
  if (bool(res["dx"]) == bool(res["particles_per_radius"])) r.fail(res, "resolution", "give exactly one of 'dx' or 'particles_per_radius'");
  if (res["dx"]) {
    s.dx = r.positive(res["dx"], "resolution.dx");
  } else {
    const Real perRadius = r.positive(res["particles_per_radius"], "resolution.particles_per_radius");
    const auto sphere = std::find_if(s.bodies.begin(), s.bodies.end(), [](const BodySpec& b) { return b.shape == BodySpec::Shape::Sphere; });
    if (sphere == s.bodies.end()) r.fail(res["particles_per_radius"], "resolution.particles_per_radius", "needs a sphere body to measure the radius by");
    s.dx = 0.5 * sphere->diameter / perRadius;
  }
  if (const auto v = res["smoothing_length_ratio"]) s.smoothingLengthRatio = r.positive(v, "resolution.smoothing_length_ratio");
  if (const auto v = res["pairwise_cutoff_ratio"]) s.pairwiseCutoffRatio = r.positive(v, "resolution.pairwise_cutoff_ratio");
  if (const auto v = res["time_step_factor"]) {
    s.timeStepFactor = r.positive(v, "resolution.time_step_factor");
    // Beyond 4 the acoustic limit's Courant number passes 1: no explicit scheme survives that.
    if (s.timeStepFactor > 4) r.fail(v, "resolution.time_step_factor", "must be at most 4 (the acoustic limit's Courant number would pass 1)");
  }

  if (const auto models = root["models"]) {
    r.allowOnly(models, "models", {"surface_tension"});
    if (const auto v = models["surface_tension"]) {
      s.surfaceTensionModel = r.text(v, "models.surface_tension");
      s.surfaceTensionModelLine = v.Mark().line + 1;
      try {
        sph::builtInSurfaceTensionModels().model(s.surfaceTensionModel);  // the registry names the known ones
      } catch (const std::invalid_argument& e) {
        r.fail(v, "models.surface_tension", e.what());
      }
    }
  }

  if (const auto v = root["gravity"]) s.gravity = r.vector3(v, "gravity");
  if (const auto v = root["wall_slip"]) {
    const std::string slip = r.text(v, "wall_slip");
    if (slip != "no_slip" && slip != "free_slip") r.fail(v, "wall_slip", "must be 'no_slip' or 'free_slip', got '" + slip + "'");
    s.wallNoSlip = slip == "no_slip";
  }
  s.endTime = r.positive(r.required(root, "end_time", ""), "end_time");
  const auto out = r.required(root, "output", "");
  r.allowOnly(out, "output", {"directory", "interval", "series_interval"});
  s.outputLine = out["interval"] ? out["interval"].Mark().line + 1 : out.Mark().line + 1;
  s.outputDirectory = r.text(r.required(out, "directory", "output"), "output.directory");
  s.outputInterval = r.positive(r.required(out, "interval", "output"), "output.interval");
  if (const auto v = out["series_interval"]) {
    s.seriesInterval = r.positive(v, "output.series_interval");
    s.seriesLine = v.Mark().line + 1;
  }
  if (const auto d = root["domain"]) {
    r.allowOnly(d, "domain", {"lower", "upper"});
    s.domainLine = d.Mark().line + 1;
    s.domainLower = r.vector3(r.required(d, "lower", "domain"), "domain.lower");
    s.domainUpper = r.vector3(r.required(d, "upper", "domain"), "domain.upper");
    if (!((*s.domainUpper - *s.domainLower).array() > 0).all()) r.fail(d["upper"], "domain.upper", "must exceed 'lower' on every axis");
  }
  checkSceneLimits(s);
  return s;
}

// Counts the documents of a YAML text without building them. YAML::LoadAll is not used: on some
// malformed texts (",&", ",*") yaml-cpp 0.7 returns the same document forever without consuming
// input, so a document that starts where the previous one did ends the count.
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;  // where each document starts; its first node where it has one
  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    awaitingNode_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override { node(mark); }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override { node(mark); }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override { node(mark); }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (awaitingNode_ && !mark.is_null()) starts.back() = mark;
    awaitingNode_ = false;
  }
  bool awaitingNode_ = false;
};

// The 1-based line where a second document starts, or 0 when the text holds at most one.
int secondDocumentLine(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts documents;
  while (documents.starts.size() < 2) {
    const std::size_t before = documents.starts.size();
    if (!parser.HandleNextDocument(documents)) return 0;
    if (documents.starts.size() == before) return 0;
    if (documents.starts.size() == 2 && documents.starts[1].pos <= documents.starts[0].pos) return 0;
  }
  return documents.starts[1].line + 1;
}

}  // namespace

SceneDescription loadSceneText(const std::string& text, const std::filesystem::path& file) {
  // yaml-cpp reads a NUL as the end of an escape; the file is then no text at all.
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw SceneError(sceneMessage(file, 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n')),
                                  "", "a NUL byte: this is not a text file"));
  try {
    // A second document (after '---' or '...') would be read as nothing: refused, like a repeated key.
    const YAML::Node root = YAML::Load(text);
    if (const int line = secondDocumentLine(text); line > 0)
      throw SceneError(sceneMessage(file, line, "", "a second YAML document starts here (after '---' or '...'); a scene file holds one"));
    return readScene(root, file);
  } catch (const YAML::DeepRecursion& e) {
    throw SceneError(sceneMessage(file, e.mark.line + 1, "", "lists or mappings nested " + std::to_string(e.depth()) +
                                                                 " deep, more than a scene file can hold"));
  } catch (const YAML::ParserException& e) {
    throw SceneError(sceneMessage(file, e.mark.line + 1, "", "YAML syntax error: " + e.msg));
  } catch (const YAML::Exception& e) {
    // A node used in a way the checks above did not foresee: still a message, never an escape.
    throw SceneError(sceneMessage(file, e.mark.is_null() ? 0 : e.mark.line + 1, "", "cannot be read: " + e.msg));
  }
}

SceneDescription loadScene(const std::filesystem::path& file) {
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  if (!std::filesystem::exists(status)) throw SceneError(sceneMessage(file, 0, "", "scene file not found"));
  if (!std::filesystem::is_regular_file(status)) throw SceneError(sceneMessage(file, 0, "", "not a regular file"));
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw SceneError(sceneMessage(file, 0, "", "cannot be read"));
  return loadSceneText(text.str(), file);
}

}  // namespace pfsph_scene
