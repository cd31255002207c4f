#include "pfsph_io/checkpoint_file.hpp"

#include <hdf5.h>

#include <system_error>

#include "hdf5_helpers.hpp"

namespace pfsph_io {

using namespace detail;
namespace fs = std::filesystem;

namespace {
void writeText(hid_t object, const std::string& name, const std::string& text) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "copy string type");
  check(H5Tset_size(type, text.empty() ? 1 : text.size()), "size string type");
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "create attribute space");
  Handle attr(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, "create attribute " + name);
  check(H5Awrite(attr, type, text.empty() ? " " : text.c_str()), "write attribute " + name);
}

std::string readText(hid_t object, const std::string& name) {
  Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose, "open attribute " + name);
  Handle type(H5Aget_type(attr), H5Tclose, "get attribute type");
  std::string text(H5Tget_size(type), '\0');
  check(H5Aread(attr, type, text.data()), "read attribute " + name);
  return text;
}
}  // namespace

void writeCheckpoint(const fs::path& file, const sph::SolverCheckpoint& c, const std::string& provenance) {
  const fs::path temporary = file.string() + ".writing";
  try {
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
    {
      Handle h5(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create " + temporary.string());
      Handle fluid(H5Gcreate2(h5, "fluid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create group fluid");
      const auto n = static_cast<hsize_t>(c.position.size());
      writeVectors(fluid, "position", c.position);
      writeVectors(fluid, "velocity", c.velocity);
      writeVectors(fluid, "acceleration", c.acceleration);
      writeDataset(fluid, "density", c.density.data(), n, 1);
      writeDataset(fluid, "density_rate", c.densityRate.data(), n, 1);
      writeDataset(fluid, "mass", c.mass.data(), n, 1);
      writeDataset(fluid, "phase", c.phase.data(), n, 1);
      std::vector<long long> ids(c.id.begin(), c.id.end());
      writeDataset(fluid, "id", ids.data(), n, 1);
      writeAttribute(h5, "time", c.time);
      writeAttribute(h5, "steps", c.steps);
      writeAttribute(h5, "last_reorder_step", c.lastReorderStep);
      writeAttribute(h5, "removed", c.removed);
      writeText(h5, "provenance", provenance);
      check(H5Fflush(h5, H5F_SCOPE_GLOBAL), "flush " + temporary.string());
    }
    fs::rename(temporary, file);  // atomic on one file system: the old checkpoint stays until here
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error("checkpoint '" + file.string() + "' not written (" + e.what() +
                             "); the previous checkpoint, if any, is intact");
  }
}

sph::SolverCheckpoint readCheckpoint(const fs::path& file, std::string* provenance) {
  if (!fs::exists(file)) throw std::runtime_error("checkpoint '" + file.string() + "' not found");
  try {
    Handle h5(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + file.string());
    Handle fluid(H5Gopen2(h5, "fluid", H5P_DEFAULT), H5Gclose, "open group fluid (not a pfsph checkpoint?)");
    sph::SolverCheckpoint c;
    hsize_t rows = 0;
    c.position = toVectors(readDataset<double>(fluid, "position", rows));
    c.velocity = toVectors(readDataset<double>(fluid, "velocity", rows));
    c.acceleration = toVectors(readDataset<double>(fluid, "acceleration", rows));
    c.density = readDataset<double>(fluid, "density", rows);
    c.densityRate = readDataset<double>(fluid, "density_rate", rows);
    c.mass = readDataset<double>(fluid, "mass", rows);
    c.phase = readDataset<int>(fluid, "phase", rows);
    const auto ids = readDataset<long long>(fluid, "id", rows);
    c.id.assign(ids.begin(), ids.end());
    c.time = readAttribute<double>(h5, "time");
    c.steps = readAttribute<long long>(h5, "steps");
    c.lastReorderStep = readAttribute<long long>(h5, "last_reorder_step");
    c.removed = readAttribute<long long>(h5, "removed");
    if (provenance) *provenance = readText(h5, "provenance");
    return c;
  } catch (const std::exception& e) {
    throw std::runtime_error("checkpoint '" + file.string() + "' cannot be read: " + e.what());
  }
}

}  // namespace pfsph_io
