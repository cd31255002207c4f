// pfsph: the command-line program over libsph and libwall.
//   pfsph run [options]   runs the default scene (a 3D dam break) and writes HDF5/XDMF snapshots.
// Scene files come with issue #5; until then the default scene's size and resolution are options.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <exception>
#include <filesystem>
#include <string>
#include <iostream>

#include "dam_break_scene.hpp"
#include "pfsph_io/snapshot_writer.hpp"
#include "run_loop.hpp"

namespace {
// CLI11's PositiveNumber prints the whole double range in its message; this says what is wrong.
const CLI::Validator positive(
    [](std::string& text) {
      try {
        if (std::stod(text) > 0) return std::string();
      } catch (const std::exception&) {
      }
      return "must be a number greater than zero, got '" + text + "'";
    },
    "> 0");
const CLI::Validator nonNegative(
    [](std::string& text) {
      try {
        if (std::stod(text) >= 0) return std::string();
      } catch (const std::exception&) {
      }
      return "must be a number not below zero, got '" + text + "'";
    },
    ">= 0");
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pfsph: pairwise-force SPH for droplets on reactor walls"};
  app.require_subcommand(1);
  auto* run = app.add_subcommand("run", "run the default scene (3D dam break in a tank)");
  pfsph_app::DamBreakParameters scene;
  pfsph_app::RunOptions options;
  std::string output = "out/dam_break";
  run->add_option("--dx", scene.dx, "particle spacing [m]")->capture_default_str()->check(positive);
  run->add_option("--end-time", options.endTime, "simulated end time [s]")->capture_default_str()->check(positive);
  run->add_option("--snapshot-interval", options.snapshotInterval, "simulated time between snapshots [s]")
      ->capture_default_str()
      ->check(positive);
  run->add_option("--artificial-viscosity", scene.artificialViscosity, "Monaghan alpha")
      ->capture_default_str()
      ->check(nonNegative);
  run->add_option("-o,--output", output, "output directory")->capture_default_str();
  run->add_flag("-q,--quiet", options.quiet, "no progress lines");
  CLI11_PARSE(app, argc, argv);

  try {
    auto built = pfsph_app::makeDamBreak(scene);
    auto& solver = *built.solver;
    pfsph_io::SnapshotWriter writer(output, "dam_break");
    const auto choice = solver.chooseTimeStep();
    fmt::print("pfsph: dam break, {} fluid and {} wall particles, dx = {:.4g} m, h = {:.4g} m, dt ~ {:.3e} s ({} limit), to t = {} s\n",
               solver.fluid().size(), built.tank->size(), scene.dx, solver.kernel().smoothingLength(), choice.dt,
               sph::toString(choice.limitedBy), options.endTime);
    const auto summary = pfsph_app::runToEnd(solver, writer, options);
    fmt::print("pfsph: {} steps in {:.1f} s ({:.3g} fluid particle-steps/s), {} snapshots\n", summary.steps,
               summary.wallSeconds, summary.particleStepsPerSecond, summary.snapshots);
    fmt::print("pfsph: output in {} (open {} in ParaView)\n", std::filesystem::absolute(output).string(),
               std::filesystem::absolute(writer.xdmfPath()).string());
  } catch (const std::exception& e) {
    std::cerr << "pfsph: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
