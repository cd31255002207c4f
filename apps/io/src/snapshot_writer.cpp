#include "pfsph_io/snapshot_writer.hpp"

#include <hdf5.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pfsph_io {

namespace fs = std::filesystem;

namespace {

// RAII for HDF5 identifiers.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw std::runtime_error("HDF5: cannot " + what);
  }
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}

template <class T>
hid_t nativeType();
template <>
hid_t nativeType<double>() { return H5T_NATIVE_DOUBLE; }
template <>
hid_t nativeType<int>() { return H5T_NATIVE_INT; }
template <>
hid_t nativeType<long long>() { return H5T_NATIVE_LLONG; }

template <class T>
void writeDataset(hid_t group, const std::string& name, const T* data, hsize_t rows, hsize_t cols) {
  hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose, "create dataspace " + name);
  Handle set(H5Dcreate2(group, name.c_str(), nativeType<T>(), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
             "create dataset " + name);
  if (rows > 0) check(H5Dwrite(set, nativeType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write dataset " + name);
}

void writeVectors(hid_t group, const std::string& name, std::span<const sph::Vec3> v) {
  writeDataset(group, name, v.empty() ? nullptr : v.front().data(), v.size(), 3);
}

template <class T>
void writeAttribute(hid_t object, const std::string& name, T value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "create attribute space");
  Handle attr(H5Acreate2(object, name.c_str(), nativeType<T>(), space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              "create attribute " + name);
  check(H5Awrite(attr, nativeType<T>(), &value), "write attribute " + name);
}

template <class T>
std::vector<T> readDataset(hid_t group, const std::string& name, hsize_t& rows) {
  Handle set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + name);
  Handle space(H5Dget_space(set), H5Sclose, "get dataspace " + name);
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  rows = dims[0];
  const hsize_t cols = H5Sget_simple_extent_ndims(space) == 2 ? dims[1] : 1;
  std::vector<T> out(static_cast<std::size_t>(rows * cols));
  if (!out.empty()) check(H5Dread(set, nativeType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read " + name);
  return out;
}

std::vector<sph::Vec3> toVectors(const std::vector<double>& flat) {
  std::vector<sph::Vec3> v(flat.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = sph::Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  return v;
}

std::string dataItem(const std::string& file, const std::string& path, long long rows, int cols, const char* type,
                     int precision) {
  std::ostringstream s;
  s << "<DataItem Dimensions=\"" << rows;
  if (cols > 1) s << " " << cols;
  s << "\" NumberType=\"" << type << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << file << ":" << path
    << "</DataItem>";
  return s.str();
}

}  // namespace

SnapshotWriter::SnapshotWriter(const fs::path& dir, const std::string& stem) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output directory " + dir.string() + ": " + ec.message());
  h5Path_ = dir / (stem + ".h5");
  xmfPath_ = dir / (stem + ".xmf");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by exceptions, not printed
  file_ = H5Fcreate(h5Path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot create " + h5Path_.string() + " (is the directory writable?)");
}

SnapshotWriter::~SnapshotWriter() {
  if (file_ >= 0) H5Fclose(file_);
}

void SnapshotWriter::write(const sph::Solver& solver) {
  char name[32];
  std::snprintf(name, sizeof name, "step_%08lld", solver.stepCount());
  StepRecord record{name, solver.time(), solver.fluid().size(), {}};
  {
    Handle step(H5Gcreate2(file_, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                std::string("create group ") + name + " in " + h5Path_.string());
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
      std::vector<double> pressure(w.pressure.begin(), w.pressure.end());
      pressure.resize(m, 0.0);
      writeDataset(g, "pressure", pressure.data(), m, 1);
      std::vector<sph::Vec3> force(w.force.begin(), w.force.end());
      force.resize(m, sph::Vec3::Zero());
      writeVectors(g, "force", force);
      std::vector<int> surface(w.view.surface.begin(), w.view.surface.end());
      writeDataset(g, "surface", surface.data(), m, 1);
      record.wallCounts.push_back(static_cast<long long>(m));
    }
  }
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush " + h5Path_.string());
  steps_.push_back(record);
  writeXdmf();
}

void SnapshotWriter::writeXdmf() const {
  const std::string h5 = h5Path_.filename().string();
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n <Domain>\n";
  auto collection = [&](const std::string& gridName, auto&& countOf, const std::string& sub, bool isFluid) {
    x << "  <Grid Name=\"" << gridName << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& s : steps_) {
      const long long n = countOf(s);
      if (n < 0) continue;
      const std::string base = "/" + s.group + "/" + sub;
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
  x << " </Domain>\n</Xdmf>\n";

  const fs::path tmp = xmfPath_.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << x.str();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, xmfPath_);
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
