#pragma once
//! Snapshot output: one HDF5 file per run with a group per snapshot, and an XDMF index that ParaView
//! opens as a time series (fluid and walls as separate temporal collections).
//!
//! Layout of <dir>/<stem>.h5:
//!   /step_NNNNNNNN/fluid/{position (N×3), velocity (N×3), density, pressure, phase, id}
//!   /step_NNNNNNNN/wall_<k>/{position, normal, pressure, force (M×3), surface}
//! with attributes time and step on each step group. <stem>.xmf is rewritten (to a temporary file,
//! then renamed) after every snapshot, so it is always complete while the run goes on.
#include <filesystem>
#include <string>
#include <vector>

#include "sph/solver.hpp"

namespace pfsph_io {

class SnapshotWriter {
 public:
  //! Creates <dir>/<stem>.h5 (truncating it); throws std::runtime_error naming the path on failure.
  SnapshotWriter(const std::filesystem::path& dir, const std::string& stem);
  ~SnapshotWriter();
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;

  //! Writes the solver's current state (call solver.updateOutputFields() first).
  void write(const sph::Solver& solver);

  const std::filesystem::path& hdf5Path() const { return h5Path_; }
  const std::filesystem::path& xdmfPath() const { return xmfPath_; }
  int snapshotCount() const { return static_cast<int>(steps_.size()); }

 private:
  struct StepRecord {
    std::string group;
    double time;
    long long fluidCount;
    std::vector<long long> wallCounts;
  };
  void writeXdmf() const;

  std::filesystem::path h5Path_, xmfPath_;
  long long file_ = -1;  // hid_t, kept out of the header so HDF5 stays private to this library
  std::vector<StepRecord> steps_;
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
