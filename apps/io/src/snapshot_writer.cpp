#include "pfsph_io/snapshot_writer.hpp"

#include <hdf5.h>

#include "durable_file.hpp"
#include "hdf5_helpers.hpp"
#include "memory_file.hpp"

#include <cstdio>
#include <span>
#include <sstream>
#include <stdexcept>

namespace pfsph_io {

namespace fs = std::filesystem;
using namespace detail;

namespace {

std::string dataItem(const std::string& file, const std::string& path, long long rows, int cols, const char* type,
                     int precision) {
  std::ostringstream s;
  s << "<DataItem Dimensions=\"" << rows;
  if (cols > 1) s << " " << cols;
  s << "\" NumberType=\"" << type << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << file << ":" << path
    << "</DataItem>";
  return s.str();
}

std::span<const std::byte> bytesOf(const std::string& text) { return std::as_bytes(std::span(text.data(), text.size())); }

}  // namespace

SnapshotWriter::SnapshotWriter(const fs::path& dir, const std::string& stem) {
  h5Path_ = hdf5PathFor(dir, stem);
  xmfPath_ = xdmfPathFor(dir, stem);
  stepDir_ = stepDirectoryFor(dir, stem);
  std::error_code ec;
  fs::create_directories(stepDir_, ec);
  if (ec) throw std::runtime_error("cannot create output directory " + stepDir_.string() + ": " + ec.message());
  // A rerun replaces the run of the same name: its snapshots would otherwise outlive its index.
  for (const auto& entry : fs::directory_iterator(stepDir_, ec))
    if (entry.path().extension() == ".h5" && entry.path().filename().string().starts_with("step_")) fs::remove(entry.path(), ec);
  writeIndex();
}

SnapshotWriter::~SnapshotWriter() = default;

void SnapshotWriter::write(const sph::Solver& solver) {
  char name[32];
  std::snprintf(name, sizeof name, "step_%08lld", solver.stepCount());
  StepRecord record{name, solver.time(), solver.fluid().size(), {}, {}};
  // Surfaces are checked before anything is written, so a bad one leaves no half-written step.
  const auto surfaces = surfaceSource_ ? surfaceSource_() : std::vector<SurfaceSnapshot>{};
  for (const auto& sf : surfaces) {
    if (sf.surface.size() != sf.triangles.size())
      throw std::invalid_argument("surface " + sf.name + ": one surface id per triangle is needed");
    for (const auto& [field, values] : sf.faceFields)
      if (values.size() != sf.triangles.size())
        throw std::invalid_argument("surface " + sf.name + ": field " + field + " needs one value per triangle");
  }
  // Built in memory, then put on disk whole: a failing write leaves every earlier snapshot, the
  // index and the XDMF as they were.
  std::vector<std::byte> image;
  {
    MemoryFile step;
    writeAttribute(step, "time", solver.time());
    writeAttribute(step, "step", solver.stepCount());
    const auto& f = solver.fluid();
    {
      Handle g(H5Gcreate2(step, "fluid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create group fluid");
      const hsize_t n = static_cast<hsize_t>(f.size());
      writeVectors(g, "position", f.position);
      writeVectors(g, "velocity", f.velocity);
      writeDataset(g, "density", f.density.data(), n, 1);
      writeDataset(g, "pressure", f.pressure.data(), n, 1);
      writeDataset(g, "phase", f.phase.data(), n, 1);
      std::vector<long long> ids(f.id.begin(), f.id.end());
      writeDataset(g, "id", ids.data(), n, 1);
    }
    for (std::size_t k = 0; k < solver.walls().size(); ++k) {
      const auto& w = solver.walls()[k];
      const std::string wname = "wall_" + std::to_string(k);
      Handle g(H5Gcreate2(step, wname.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create group " + wname);
      const hsize_t m = w.view.size();
      writeVectors(g, "position", w.view.position);
      writeVectors(g, "normal", w.view.normal);
      // The wall pressure as the liquid (phase 0) sees it: the load engineers read. Each phase has its
      // own (sph/wall_neighbourhood.hpp); the gas's adds nothing a user plots.
      std::vector<double> pressure = w.pressureSeenBy(0);
      pressure.resize(m, 0.0);
      writeDataset(g, "pressure", pressure.data(), m, 1);
      std::vector<sph::Vec3> force(w.force.begin(), w.force.end());
      force.resize(m, sph::Vec3::Zero());
      writeVectors(g, "force", force);
      std::vector<int> surface(w.view.surface.begin(), w.view.surface.end());
      writeDataset(g, "surface", surface.data(), m, 1);
      record.wallCounts.push_back(static_cast<long long>(m));
    }
    for (std::size_t k = 0; k < surfaces.size(); ++k) {
      const auto& sf = surfaces[k];
      const std::string gname = "surface_" + std::to_string(k);
      Handle g(H5Gcreate2(step, gname.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create group " + gname);
      const hsize_t t = sf.triangles.size();
      writeVectors(g, "vertices", sf.vertices);
      writeDataset(g, "triangles", t ? sf.triangles.front().data() : nullptr, t, 3);
      writeDataset(g, "surface", sf.surface.data(), t, 1);
      StepRecord::Surface rec{sf.name, static_cast<long long>(sf.vertices.size()), static_cast<long long>(t), {}};
      for (const auto& [field, values] : sf.faceFields) {
        writeDataset(g, field, values.data(), t, 1);
        rec.fields.push_back(field);
      }
      record.surfaces.push_back(std::move(rec));
    }
    image = step.close();
  }
  const fs::path file = stepDir_ / (record.group + ".h5");
  try {
    const auto rows = static_cast<unsigned long long>(record.fluidCount);
    replaceVerified(file, image, [&](const fs::path& written) { checkHdf5Rows(written, "fluid/position", rows); });
    steps_.push_back(record);
    try {
      writeIndex();
      writeXdmf();
    } catch (...) {
      steps_.pop_back();  // the record must not list what the index on disk may not
      throw;
    }
  } catch (const std::exception& e) {
    std::ostringstream message;
    message << "snapshot at t = " << solver.time() << " s not written (" << e.what() << "); the " << steps_.size()
            << " before it are intact";
    throw std::runtime_error(message.str());
  }
}

void SnapshotWriter::writeIndex() const {
  std::vector<std::byte> image;
  {
    MemoryFile index;
    const std::string dir = stepDir_.filename().string();
    for (const auto& s : steps_)
      check(H5Lcreate_external((dir + "/" + s.group + ".h5").c_str(), "/", index, s.group.c_str(), H5P_DEFAULT, H5P_DEFAULT),
            "link " + s.group + " into " + h5Path_.string());
    image = index.close();
  }
  replaceVerified(h5Path_, image, [](const fs::path& written) {
    Handle opened(H5Fopen(written.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "reopen " + written.string());
  });
}

void SnapshotWriter::writeXdmf() const {
  // Each data item names its snapshot's own file (relative to the document, as XDMF readers resolve
  // it), not the index, so a reader needs no HDF5 external-link support.
  const std::string dir = stepDir_.filename().string();
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n <Domain>\n";
  auto collection = [&](const std::string& gridName, auto&& countOf, const std::string& sub, bool isFluid) {
    x << "  <Grid Name=\"" << gridName << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& s : steps_) {
      const long long n = countOf(s);
      if (n < 0) continue;
      const std::string base = "/" + sub;
      const std::string h5 = dir + "/" + s.group + ".h5";
      x << "   <Grid Name=\"" << s.group << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << s.time << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
        << "    <Geometry GeometryType=\"XYZ\">" << dataItem(h5, base + "/position", n, 3, "Float", 8) << "</Geometry>\n";
      auto attribute = [&](const char* name, const char* kind, int cols, const char* type, int precision) {
        x << "    <Attribute Name=\"" << name << "\" AttributeType=\"" << kind << "\" Center=\"Node\">"
          << dataItem(h5, base + "/" + name, n, cols, type, precision) << "</Attribute>\n";
      };
      if (isFluid) {
        attribute("velocity", "Vector", 3, "Float", 8);
        attribute("density", "Scalar", 1, "Float", 8);
        attribute("pressure", "Scalar", 1, "Float", 8);
        attribute("phase", "Scalar", 1, "Int", 4);
        attribute("id", "Scalar", 1, "Int", 8);
      } else {
        attribute("normal", "Vector", 3, "Float", 8);
        attribute("pressure", "Scalar", 1, "Float", 8);
        attribute("force", "Vector", 3, "Float", 8);
        attribute("surface", "Scalar", 1, "Int", 4);
      }
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n";
  };
  collection("fluid", [](const StepRecord& s) { return s.fluidCount; }, "fluid", true);
  const std::size_t walls = steps_.empty() ? 0 : steps_.back().wallCounts.size();
  for (std::size_t k = 0; k < walls; ++k)
    collection(
        "wall_" + std::to_string(k),
        [k](const StepRecord& s) { return k < s.wallCounts.size() ? s.wallCounts[k] : -1LL; },
        "wall_" + std::to_string(k), false);
  // STL faces: triangles with one value per face (Center="Cell").
  const std::size_t surfaces = steps_.empty() ? 0 : steps_.back().surfaces.size();
  for (std::size_t k = 0; k < surfaces; ++k) {
    const std::string sub = "surface_" + std::to_string(k);
    x << "  <Grid Name=\"" << steps_.back().surfaces[k].name << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& s : steps_) {
      if (k >= s.surfaces.size()) continue;
      const auto& sf = s.surfaces[k];
      const std::string base = "/" + sub;
      const std::string h5 = dir + "/" + s.group + ".h5";
      x << "   <Grid Name=\"" << s.group << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << s.time << "\"/>\n"
        << "    <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << sf.triangles << "\">"
        << dataItem(h5, base + "/triangles", sf.triangles, 3, "Int", 8) << "</Topology>\n"
        << "    <Geometry GeometryType=\"XYZ\">" << dataItem(h5, base + "/vertices", sf.vertices, 3, "Float", 8) << "</Geometry>\n"
        << "    <Attribute Name=\"surface\" AttributeType=\"Scalar\" Center=\"Cell\">"
        << dataItem(h5, base + "/surface", sf.triangles, 1, "Int", 4) << "</Attribute>\n";
      for (const auto& field : sf.fields)
        x << "    <Attribute Name=\"" << field << "\" AttributeType=\"Scalar\" Center=\"Cell\">"
          << dataItem(h5, base + "/" + field, sf.triangles, 1, "Float", 8) << "</Attribute>\n";
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n";
  }
  x << " </Domain>\n</Xdmf>\n";
  const std::string document = std::move(x).str();
  replaceVerified(xmfPath_, bytesOf(document));
}

FluidSnapshot readFluidSnapshot(const fs::path& h5, int snapshotIndex) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Handle file(H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + h5.string());
  // Step groups are named step_<8 digits>, so their names sort in time order.
  hsize_t count = 0;
  check(H5Gget_num_objs(file, &count), "list " + h5.string());
  std::vector<std::string> names;
  for (hsize_t i = 0; i < count; ++i) {
    char buf[64];
    H5Gget_objname_by_idx(file, i, buf, sizeof buf);
    names.emplace_back(buf);
  }
  std::sort(names.begin(), names.end());
  if (snapshotIndex < 0 || snapshotIndex >= static_cast<int>(names.size()))
    throw std::out_of_range(h5.string() + " has " + std::to_string(names.size()) + " snapshots, not index " +
                            std::to_string(snapshotIndex));
  Handle step(H5Gopen2(file, names[snapshotIndex].c_str(), H5P_DEFAULT), H5Gclose, "open " + names[snapshotIndex]);
  FluidSnapshot snap;
  {
    Handle attr(H5Aopen(step, "time", H5P_DEFAULT), H5Aclose, "open attribute time");
    check(H5Aread(attr, H5T_NATIVE_DOUBLE, &snap.time), "read time");
  }
  Handle g(H5Gopen2(step, "fluid", H5P_DEFAULT), H5Gclose, "open fluid group");
  hsize_t rows = 0;
  snap.position = toVectors(readDataset<double>(g, "position", rows));
  snap.velocity = toVectors(readDataset<double>(g, "velocity", rows));
  snap.density = readDataset<double>(g, "density", rows);
  snap.pressure = readDataset<double>(g, "pressure", rows);
  snap.phase = readDataset<int>(g, "phase", rows);
  snap.id = readDataset<long long>(g, "id", rows);
  return snap;
}

}  // namespace pfsph_io
