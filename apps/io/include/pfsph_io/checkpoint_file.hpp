#pragma once
//! Checkpoint files (HDF5): a sph::SolverCheckpoint plus provenance, written to a temporary file
//! and renamed over the old one, so a crash or a full disk mid-write leaves the previous checkpoint
//! intact. Layout: /fluid/{position, velocity, acceleration (N×3), density, density_rate, mass, phase,
//! id}; attributes time, steps, last_reorder_step, removed and the text attribute provenance.
#include <filesystem>
#include <string>

#include "sph/solver.hpp"

namespace pfsph_io {

//! Throws std::runtime_error naming the file (unwritable directory, full disk).
void writeCheckpoint(const std::filesystem::path& file, const sph::SolverCheckpoint& state, const std::string& provenance);
//! Throws std::runtime_error naming the file if it is missing or not a pfsph checkpoint.
sph::SolverCheckpoint readCheckpoint(const std::filesystem::path& file, std::string* provenance = nullptr);

}  // namespace pfsph_io
