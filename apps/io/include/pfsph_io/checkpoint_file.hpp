#pragma once
//! Checkpoint files: a sph::SolverCheckpoint plus provenance in HDF5, framed by a header with a format
//! version and a checksum (pfsph_io/checkpoint_frame.hpp) that is verified before HDF5 parses a byte.
//! HDF5 layout: /fluid/{position, velocity, acceleration (N×3), density, density_rate, mass, phase,
//! id, position_at_list_build (N×3, or no rows when the lists were due anyway)}; attributes time,
//! steps, last_reorder_step, removed, evaluated, wall_reflections and the text attribute provenance;
//! /walls with attribute count and a group wall_K of 1-D datasets for each wall K that keeps a
//! restart state (sph::WallState: a system of free bodies). Files without /walls still read.
//!
//! Never losing work: a checkpoint is built in memory with its frame, written to `F.writing`, synced,
//! read back against the checksum of the whole file, opened by HDF5, and only then renamed over `F`
//! (durable_file.hpp), so a crash or a full disk mid-write leaves the previous one intact. Before the
//! rename, an intact old `F` becomes `F.prev`, the fallback when `F` turns out corrupted
//! (readNewestGoodCheckpoint).
#include <filesystem>
#include <string>

#include "pfsph_io/checkpoint_frame.hpp"
#include "sph/solver.hpp"

namespace pfsph_io {

//! Throws std::runtime_error naming the file (unwritable directory, full disk).
void writeCheckpoint(const std::filesystem::path& file, const sph::SolverCheckpoint& state, const std::string& provenance);

//! Throws CheckpointError naming the file and the fault: missing, truncated, checksum mismatch,
//! unknown format version, or contents that are not a consistent pfsph checkpoint.
sph::SolverCheckpoint readCheckpoint(const std::filesystem::path& file, std::string* provenance = nullptr);

//! `F.prev`: where writeCheckpoint keeps the checkpoint it replaced.
std::filesystem::path previousCheckpointPath(const std::filesystem::path& file);

struct RestartCheckpoint {
  sph::SolverCheckpoint state;
  std::string provenance;
  std::filesystem::path file;  //!< the file actually read: `F` or `F.prev`
  std::string refused;         //!< why `F` was refused when `F.prev` was used, else empty
};

//! `F` if it reads, else `F.prev`; throws CheckpointError naming both faults if neither does.
RestartCheckpoint readNewestGoodCheckpoint(const std::filesystem::path& file);

}  // namespace pfsph_io
