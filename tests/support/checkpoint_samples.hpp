#pragma once
// Small checkpoints and byte surgery on files, for the integrity tests of checkpoint files.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "sph/solver.hpp"

namespace test_support {

// A few particles with distinct values in every field.
inline sph::SolverCheckpoint sampleCheckpoint(int particles = 5, double time = 0.125) {
  sph::SolverCheckpoint c;
  c.time = time;
  c.steps = 42;
  c.lastReorderStep = 25;
  c.removed = 1;
  for (int i = 0; i < particles; ++i) {
    c.position.emplace_back(0.01 * i, 0.02, 0.03);
    c.velocity.emplace_back(0.1, -0.1 * i, 0);
    c.acceleration.emplace_back(0, 0, -9.81);
    c.density.push_back(1000 + i);
    c.densityRate.push_back(0.5 * i);
    c.mass.push_back(1e-3);
    c.phase.push_back(0);
    c.id.push_back(100 + i);
  }
  return c;
}

inline std::vector<char> fileBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeBytes(const std::filesystem::path& file, const std::vector<char>& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Flips one bit of the byte at `offset`.
inline void flipBit(const std::filesystem::path& file, std::size_t offset, int bit = 0) {
  auto bytes = fileBytes(file);
  bytes.at(offset) = static_cast<char>(bytes.at(offset) ^ (1 << bit));
  writeBytes(file, bytes);
}

inline void truncateTo(const std::filesystem::path& file, std::size_t size) {
  auto bytes = fileBytes(file);
  bytes.resize(size);
  writeBytes(file, bytes);
}

}  // namespace test_support
