#pragma once
//! Advances a solver to an end time, writing snapshots at a fixed cadence and a progress line.
#include <functional>
#include <string>

#include "pfsph_io/snapshot_writer.hpp"
#include "sph/solver.hpp"

namespace pfsph_app {

struct RunOptions {
  double endTime = 0.4;
  double snapshotInterval = 0.05;
  bool quiet = false;
  //! Called after each snapshot with the last Δt and the steps so far (e.g. a CSV time series row).
  std::function<void(double lastTimeStep, long long steps)> afterSnapshot;
};

struct RunSummary {
  long long steps = 0;
  int snapshots = 0;
  double wallSeconds = 0;
  double particleStepsPerSecond = 0;  //!< fluid particle-steps per wall-clock second
};

RunSummary runToEnd(sph::Solver& solver, pfsph_io::SnapshotWriter& writer, const RunOptions& options);

}  // namespace pfsph_app
