#pragma once
//! Advances a solver to an end time, writing snapshots at a fixed cadence and a progress line.
#include <filesystem>
#include <functional>
#include <string>

#include "pfsph_io/snapshot_writer.hpp"
#include "sph/solver.hpp"

namespace pfsph_app {

struct RunOptions {
  double endTime = 0.4;
  double snapshotInterval = 0.05;
  //! Simulated time between calls of `sampleSeries`; 0: at the snapshots. A fine series (a contact
  //! radius against time) then costs no snapshot files.
  double seriesInterval = 0;
  bool quiet = false;
  //! Called at each series time with the last Δt and the steps so far (a CSV time series row).
  std::function<void(double lastTimeStep, long long steps)> sampleSeries;
  //! Checkpoints (empty path: none): every `checkpointInterval` of simulated time and every
  //! `checkpointWallSeconds` of wall-clock time (0: not by that clock), and on SIGINT or SIGTERM,
  //! after which the run stops. The file is replaced atomically (pfsph_io/checkpoint_file.hpp).
  std::filesystem::path checkpointFile;
  double checkpointInterval = 0;
  double checkpointWallSeconds = 0;
  std::string provenance;
  //! A snapshot of the state the run starts from. A restart leaves it out: its start is the state
  //! of a checkpoint the first run wrote (after its snapshot, if one fell there), and sampling it
  //! again (the series' surface energy builds neighbour lists) would make the continuation differ
  //! from the uninterrupted run in the last bits.
  bool snapshotAtStart = true;
};

struct RunSummary {
  long long steps = 0;
  int snapshots = 0;
  double wallSeconds = 0;
  double particleStepsPerSecond = 0;  //!< fluid particle-steps per wall-clock second
  int checkpoints = 0;
  bool interrupted = false;  //!< stopped by SIGINT/SIGTERM (after writing a checkpoint)
};

//! Installs the SIGINT/SIGTERM handler that makes runToEnd checkpoint and stop. A signal is a process
//! matter, so its flag is the one piece of global state, private to the run loop.
void stopOnSignals();

RunSummary runToEnd(sph::Solver& solver, pfsph_io::SnapshotWriter& writer, const RunOptions& options);

}  // namespace pfsph_app
