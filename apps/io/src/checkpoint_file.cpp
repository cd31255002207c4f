#include "pfsph_io/checkpoint_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <system_error>
#include <vector>

#include "durable_file.hpp"
#include "hdf5_helpers.hpp"
#include "memory_file.hpp"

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
  if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) > 0)
    throw std::runtime_error("attribute " + name + " is not a fixed-length text");
  std::string text(H5Tget_size(type), '\0');
  check(H5Aread(attr, type, text.data()), "read attribute " + name);
  return text;
}

// /walls: attribute count (walls in the run) and a group wall_K of 1-D datasets for each wall K that
// keeps a restart state (sph::WallState); walls without state have no group.
void writeWallStates(hid_t h5, const std::vector<sph::WallState>& walls) {
  Handle group(H5Gcreate2(h5, "walls", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create group walls");
  writeAttribute(group, "count", static_cast<long long>(walls.size()));
  for (std::size_t k = 0; k < walls.size(); ++k) {
    if (walls[k].empty()) continue;
    const std::string name = "wall_" + std::to_string(k);
    Handle wall(H5Gcreate2(group, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create group " + name);
    for (const auto& [array, values] : walls[k].arrays) writeDataset(wall, array, values.data(), values.size(), 1);
  }
}

// A checkpoint without /walls (written before walls kept state) gives none; restore then accepts it
// only for walls that keep none.
std::vector<sph::WallState> readWallStates(hid_t h5) {
  std::vector<sph::WallState> walls;
  if (H5Lexists(h5, "walls", H5P_DEFAULT) <= 0) return walls;
  Handle group(H5Gopen2(h5, "walls", H5P_DEFAULT), H5Gclose, "open group walls");
  const auto count = readAttribute<long long>(group, "count");
  constexpr long long kMostWalls = 1 << 20;  // a crafted count must not make the reader allocate
  if (count < 0 || count > kMostWalls) throw std::runtime_error("group walls claims " + std::to_string(count) + " walls");
  walls.resize(static_cast<std::size_t>(count));
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const std::string name = "wall_" + std::to_string(k);
    if (H5Lexists(group, name.c_str(), H5P_DEFAULT) <= 0) continue;
    Handle wall(H5Gopen2(group, name.c_str(), H5P_DEFAULT), H5Gclose, "open group walls/" + name);
    H5G_info_t info{};
    check(H5Gget_info(wall, &info), "list walls/" + name);
    for (hsize_t i = 0; i < info.nlinks; ++i) {
      const ssize_t length = H5Lget_name_by_idx(wall, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
      if (length <= 0) throw std::runtime_error("cannot name entry " + std::to_string(i) + " of walls/" + name);
      std::string array(static_cast<std::size_t>(length), '\0');
      H5Lget_name_by_idx(wall, ".", H5_INDEX_NAME, H5_ITER_INC, i, array.data(), array.size() + 1, H5P_DEFAULT);
      hsize_t rows = 0;
      auto values = readDataset<double>(wall, array, rows);
      if (values.size() != rows) throw std::runtime_error("dataset walls/" + name + "/" + array + " is not 1-D");
      walls[k].arrays.emplace(array, std::move(values));
    }
  }
  return walls;
}

bool startsWithHdf5Signature(std::span<const std::byte> bytes) {
  constexpr unsigned char signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  return bytes.size() >= 8 && std::memcmp(bytes.data(), signature, 8) == 0;
}

// The whole file, refused early if it is no regular file or too short to hold a header.
std::vector<std::byte> readWholeFile(const fs::path& file) {
  std::error_code error;
  const auto status = fs::status(file, error);
  if (!fs::exists(status)) throw CheckpointError("checkpoint '" + file.string() + "' not found");
  if (!fs::is_regular_file(status)) throw CheckpointError("checkpoint '" + file.string() + "': not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError("checkpoint '" + file.string() + "': cannot be opened");
  const auto size = fs::file_size(file, error);
  if (error) throw CheckpointError("checkpoint '" + file.string() + "': cannot get its size (" + error.message() + ")");
  std::vector<std::byte> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size))
    throw CheckpointError("checkpoint '" + file.string() + "': read " + std::to_string(in.gcount()) + " of " +
                          std::to_string(size) + " bytes (the file changed while it was read?)");
  return bytes;
}

// Checks the frame while streaming, without holding the file in memory.
bool frameIsIntact(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::error_code error;
  const auto size = fs::file_size(file, error);
  if (!in || error) return false;
  try {
    CheckpointHeaderBytes header{};
    in.read(reinterpret_cast<char*>(header.data()), header.size());
    const auto h = checkCheckpointHeader(std::span(header).first(static_cast<std::size_t>(in.gcount())), size, file.string());
    std::vector<std::byte> chunk(1 << 20);
    std::uint64_t sum = kFnvOffsetBasis;
    while (in.read(reinterpret_cast<char*>(chunk.data()), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0)
      sum = fnv1a64(std::span(chunk).first(static_cast<std::size_t>(in.gcount())), sum);
    checkCheckpointPayload(h, sum, file.string());
    return true;
  } catch (const CheckpointError&) {
    return false;
  }
}

// F → F.prev, if F is intact (a corrupted F must not push out a good F.prev). F stays in place until
// the new checkpoint is renamed over it: the previous one is linked (or copied) to F.prev, not moved.
void keepAsPrevious(const fs::path& file) {
  if (!fs::exists(file) || !frameIsIntact(file)) return;
  const fs::path previous = previousCheckpointPath(file), linking = previous.string() + ".linking";
  fs::remove(linking);
  try {
    std::error_code noLink;
    fs::create_hard_link(file, linking, noLink);
    if (noLink) fs::copy_file(file, linking, fs::copy_options::overwrite_existing);
    renameDurably(linking, previous);
  } catch (...) {
    std::error_code ignored;
    fs::remove(linking, ignored);
    throw;
  }
}

}  // namespace

fs::path previousCheckpointPath(const fs::path& file) { return file.string() + ".prev"; }

void writeCheckpoint(const fs::path& file, const sph::SolverCheckpoint& c, const std::string& provenance) {
  const fs::path temporary = file.string() + ".writing";
  try {
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
    std::vector<std::byte> image;
    {
      Handle create(H5Pcreate(H5P_FILE_CREATE), H5Pclose, "create file creation list");
      check(H5Pset_userblock(create, kCheckpointHeaderSize), "reserve the header");
      MemoryFile h5(create);
      {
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
        writeVectors(fluid, "position_at_list_build", c.positionsAtBuild);
      }
      writeAttribute(h5, "time", c.time);
      writeAttribute(h5, "steps", c.steps);
      writeAttribute(h5, "last_reorder_step", c.lastReorderStep);
      writeAttribute(h5, "removed", c.removed);
      writeAttribute(h5, "evaluated", static_cast<int>(c.evaluated));
      writeAttribute(h5, "wall_reflections", c.wallReflections);
      writeText(h5, "provenance", provenance);
      writeWallStates(h5, c.walls);
      image = h5.close();
    }
    // The core driver's image leaves the user block out (HDF5 1.10); one that held it would start
    // with the block's zeros instead of the HDF5 signature.
    const bool holdsUserBlock = !startsWithHdf5Signature(image);
    const auto payload = std::span<const std::byte>(image).subspan(holdsUserBlock ? std::min(image.size(), kCheckpointHeaderSize) : 0);
    if (!startsWithHdf5Signature(payload)) throw std::runtime_error("HDF5 made no user block");
    const auto header = makeCheckpointHeader(payload.size(), fnv1a64(payload));
    // On disk exactly the bytes of the image (writeVerified's checksum), which HDF5 then reads.
    const auto rows = static_cast<unsigned long long>(c.position.size());
    writeVerified(temporary, {std::span<const std::byte>(header), payload}, [&](const fs::path& written) {
      if (!frameIsIntact(written)) throw std::runtime_error("its frame does not verify");
      checkHdf5Rows(written, "fluid/position", rows);
    });
    keepAsPrevious(file);
    renameDurably(temporary, file);  // atomic on one file system: the old checkpoint stays until here
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error("checkpoint '" + file.string() + "' not written (" + e.what() +
                             "); the previous checkpoint, if any, is intact");
  }
}

sph::SolverCheckpoint readCheckpoint(const fs::path& file, std::string* provenance) {
  std::vector<std::byte> image = readWholeFile(file);
  verifyCheckpointImage(image, file.string());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  try {
    Handle h5(openImage(image), H5Fclose, "open the verified image");
    std::vector<std::byte>().swap(image);  // HDF5 holds its own copy
    Handle fluid(H5Gopen2(h5, "fluid", H5P_DEFAULT), H5Gclose, "open group fluid (not a pfsph checkpoint?)");
    sph::SolverCheckpoint c;
    const hsize_t n = datasetRows(fluid, "position");
    c.position = toVectors(readDataset<double>(fluid, "position", n, 3));
    c.velocity = toVectors(readDataset<double>(fluid, "velocity", n, 3));
    c.acceleration = toVectors(readDataset<double>(fluid, "acceleration", n, 3));
    c.density = readDataset<double>(fluid, "density", n, 1);
    c.densityRate = readDataset<double>(fluid, "density_rate", n, 1);
    c.mass = readDataset<double>(fluid, "mass", n, 1);
    c.phase = readDataset<int>(fluid, "phase", n, 1);
    const auto ids = readDataset<long long>(fluid, "id", n, 1);
    c.id.assign(ids.begin(), ids.end());
    // Files written before these were kept restart with lists rebuilt and the counters at zero.
    if (H5Lexists(fluid, "position_at_list_build", H5P_DEFAULT) > 0) {
      const hsize_t rows = datasetRows(fluid, "position_at_list_build");
      if (rows != 0 && rows != n)
        throw std::runtime_error("position_at_list_build has " + std::to_string(rows) + " rows for " + std::to_string(n) + " particles");
      c.positionsAtBuild = toVectors(readDataset<double>(fluid, "position_at_list_build", rows, 3));
    }
    if (H5Aexists(h5, "evaluated") > 0) c.evaluated = readAttribute<int>(h5, "evaluated") != 0;
    if (H5Aexists(h5, "wall_reflections") > 0) c.wallReflections = readAttribute<long long>(h5, "wall_reflections");
    c.time = readAttribute<double>(h5, "time");
    c.steps = readAttribute<long long>(h5, "steps");
    c.lastReorderStep = readAttribute<long long>(h5, "last_reorder_step");
    c.removed = readAttribute<long long>(h5, "removed");
    c.walls = readWallStates(h5);
    if (provenance) *provenance = readText(h5, "provenance");
    return c;
  } catch (const std::exception& e) {
    throw CheckpointError("checkpoint '" + file.string() + "' cannot be read: " + e.what());
  }
}

RestartCheckpoint readNewestGoodCheckpoint(const fs::path& file) {
  RestartCheckpoint r;
  try {
    r.state = readCheckpoint(file, &r.provenance);
    r.file = file;
    return r;
  } catch (const CheckpointError& newest) {
    r.refused = newest.what();
  }
  const fs::path previous = previousCheckpointPath(file);
  try {
    r.state = readCheckpoint(previous, &r.provenance);
    r.file = previous;
    return r;
  } catch (const CheckpointError& older) {
    throw CheckpointError("no good checkpoint to restart from: " + r.refused + "; and the fallback " + older.what());
  }
}

}  // namespace pfsph_io
