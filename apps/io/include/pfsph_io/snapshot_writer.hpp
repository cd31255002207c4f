#pragma once
//! Snapshot output: one HDF5 file per snapshot, an HDF5 index that links them into one file for
//! readers, and an XDMF index that ParaView opens as a time series (fluid and walls as separate
//! temporal collections).
//!
//! <dir>/<stem>_snapshots/step_NNNNNNNN.h5 holds one snapshot, attributes time and step on its root:
//!   /fluid/{position (N×3), velocity (N×3), density, pressure, phase, id}
//!   /wall_<k>/{position, normal, pressure, force (M×3), surface}
//!   /surface_<k>/{vertices (V×3), triangles (T×3), surface, and one value per triangle for each face
//!                field, e.g. pressure and normal_stress}
//! (surface_<k>: an STL part's own faces with loads mapped onto them, when the caller gives them).
//! <dir>/<stem>.h5 holds an HDF5 external link /step_NNNNNNNN to the root of each, so h5py and
//! h5dump read the run as one file with a group per snapshot (keep the folder beside it).
//!
//! Never losing a result: each file is built in memory, written, synced, read back against a
//! checksum of the whole file and only then renamed into place; the index and the XDMF are replaced
//! the same way after every snapshot. A failing write (a full disk) throws and leaves every earlier
//! snapshot and both indexes intact.
#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sph/solver.hpp"

namespace pfsph_io {

//! One triangulated surface at the snapshot's time with values per triangle (ParaView: cell data).
struct SurfaceSnapshot {
  std::string name;
  std::vector<sph::Vec3> vertices;
  std::vector<std::array<long long, 3>> triangles;
  std::vector<int> surface;  //!< surface id per triangle
  std::vector<std::pair<std::string, std::vector<double>>> faceFields;
};

class SnapshotWriter {
 public:
  //! Writes an empty index <dir>/<stem>.h5 and clears the snapshots of an earlier run of that stem;
  //! throws std::runtime_error naming the path on failure.
  SnapshotWriter(const std::filesystem::path& dir, const std::string& stem);
  ~SnapshotWriter();
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;

  //! Writes the solver's current state (call solver.updateOutputFields() first), with the surfaces
  //! that setSurfaceSource provides.
  void write(const sph::Solver& solver);
  //! Called at every snapshot for the surfaces to write with it (STL faces with their loads).
  void setSurfaceSource(std::function<std::vector<SurfaceSnapshot>()> source) { surfaceSource_ = std::move(source); }

  const std::filesystem::path& xdmfPath() const { return xmfPath_; }
  //! <dir>/<stem>.h5 and <dir>/<stem>.xmf, the files a writer for that directory and stem writes.
  static std::filesystem::path hdf5PathFor(const std::filesystem::path& dir, const std::string& stem) { return dir / (stem + ".h5"); }
  static std::filesystem::path xdmfPathFor(const std::filesystem::path& dir, const std::string& stem) { return dir / (stem + ".xmf"); }
  //! <dir>/<stem>_snapshots: the folder of the snapshot files.
  static std::filesystem::path stepDirectoryFor(const std::filesystem::path& dir, const std::string& stem) {
    return dir / (stem + "_snapshots");
  }
  int snapshotCount() const { return static_cast<int>(steps_.size()); }

 private:
  struct StepRecord {
    std::string group;
    double time;
    long long fluidCount;
    std::vector<long long> wallCounts;
    struct Surface {
      std::string name;
      long long vertices, triangles;
      std::vector<std::string> fields;
    };
    std::vector<Surface> surfaces;
  };
  void writeIndex() const;
  void writeXdmf() const;

  std::filesystem::path h5Path_, xmfPath_, stepDir_;
  std::vector<StepRecord> steps_;
  std::function<std::vector<SurfaceSnapshot>()> surfaceSource_;
};

//! Reads one snapshot's fluid arrays back (tests, post-processing).
struct FluidSnapshot {
  double time = 0;
  std::vector<sph::Vec3> position, velocity;
  std::vector<double> density, pressure;
  std::vector<int> phase;
  std::vector<long long> id;
};
FluidSnapshot readFluidSnapshot(const std::filesystem::path& h5, int snapshotIndex);

}  // namespace pfsph_io
