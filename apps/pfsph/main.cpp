// pfsph: the command-line program over libsph and libwall.
//   pfsph run SCENE.yaml [options]   runs a scene file (docs/scenes.md), writes HDF5/XDMF snapshots
//   pfsph run [options]              runs the built-in default scene (a 3D dam break)
//   pfsph info SCENE.yaml            counts, memory, time step, dimensionless numbers, warnings
//   pfsph plot NAME_series.csv       time-series figure;  pfsph render NAME.h5: particle pictures
//   pfsph bench [--scene NAME ...]   fixed benchmark scenes, timed, no output (docs/performance.md)
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cmath>
#include <cstdlib>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <exception>
#include <filesystem>
#include <string>
#include <iostream>

#include "bench.hpp"
#include "dam_break_scene.hpp"
#include "scene_builder.hpp"
#include "scene_file.hpp"
#include "run_series.hpp"
#include "scene_info.hpp"
#include "scene_limits.hpp"
#include "pfsph_io/checkpoint_file.hpp"
#include "face_output.hpp"
#include "pfsph_io/run_files.hpp"
#include "pfsph_io/snapshot_writer.hpp"
#include "python_figure.hpp"
#include "omp_wait_policy.hpp"
#include "run_loop.hpp"

namespace {
// CLI11's PositiveNumber prints the whole double range in its message; this says what is wrong.
const CLI::Validator positive(
    [](std::string& text) {
      try {
        const double value = std::stod(text);
        if (value > 0 && std::isfinite(value)) return std::string();
      } catch (const std::exception&) {
      }
      return "must be a finite number greater than zero, got '" + text + "'";
    },
    "> 0");
const CLI::Validator nonNegative(
    [](std::string& text) {
      try {
        const double value = std::stod(text);
        if (value >= 0 && std::isfinite(value)) return std::string();
      } catch (const std::exception&) {
      }
      return "must be a finite number not below zero, got '" + text + "'";
    },
    ">= 0");
std::string commandLineOf(int argc, char** argv) {
  std::string line;
  for (int k = 0; k < argc; ++k) line.append(k ? " " : "").append(argv[k]);
  return line;
}

// A checkpoint's provenance names the scene file and its hash; checkCheckpointFitsScene reads the hash back.
constexpr const char* kHashMark = "(FNV-1a ";
std::string provenanceOf(const pfsph_scene::SceneDescription& scene, const std::string& commandLine) {
  return fmt::format("pfsph scene {} {}{}); command {}", scene.file.string(), kHashMark, pfsph_scene::fileHash(scene.file), commandLine);
}

// A checkpoint continues only the scene it was written for: the same scene file (its hash is in the
// provenance) and the same particles, so that a checkpoint of another scene is refused naming what
// differs rather than run with the wrong walls or drops.
void checkCheckpointFitsScene(const pfsph_io::RestartCheckpoint& start, const pfsph_scene::SceneDescription& scene,
                              long long sceneParticles) {
  const long long held = static_cast<long long>(start.state.position.size()), removed = start.state.removed;
  if (held + removed != sceneParticles)
    throw pfsph_io::CheckpointError(fmt::format("{} holds {} fluid particles ({} more left the domain), the scene {} starts with {}: "
                                                "it was written for another scene",
                                                start.file.string(), held, removed, scene.file.string(), sceneParticles));
  const std::string hash = pfsph_scene::fileHash(scene.file);
  const auto at = start.provenance.find(kHashMark);
  const std::string written =
      at == std::string::npos ? "" : start.provenance.substr(at + std::char_traits<char>::length(kHashMark), hash.size());
  if (written != hash)
    throw pfsph_io::CheckpointError(fmt::format("{} was written for a scene file of hash {}, and {} hashes {} (changed since?): "
                                                "restart with the scene file it was written for; --end-time, --snapshot-interval "
                                                "and -o change the run without changing the scene",
                                                start.file.string(), written.empty() ? "unknown" : written, scene.file.string(), hash));
}

}  // namespace

int main(int argc, char** argv) {
  pfsph_app::useAShortBarrierSpinUnlessChosen(argv);
#if defined(__GLIBC__)
  // Arrays of 1 MB and more (particle fields, neighbour lists) are mapped and unmapped whole. By
  // default glibc raises its mmap threshold each time it frees such an array, so the lists regrown at
  // later rebuilds land on the heap and leave it fragmented: dam break dx 0.02, 100 steps, peak
  // resident 417 -> 392 B per particle (docs/performance.md). The steps themselves allocate nothing.
  if (!std::getenv("MALLOC_MMAP_THRESHOLD_")) mallopt(M_MMAP_THRESHOLD, 1 << 20);  // glibc's own variable wins
#endif
  CLI::App app{"pfsph: pairwise-force SPH for droplets on reactor walls"};
  app.require_subcommand(1);
  auto* run = app.add_subcommand("run", "run a scene file, or the default scene (3D dam break in a tank)");
  pfsph_app::DamBreakParameters scene;
  pfsph_app::RunOptions options;
  std::string output = "out/dam_break", sceneFile;
  run->add_option("scene", sceneFile, "scene file (YAML, docs/scenes.md); without it the default dam break runs");
  std::string checkpointFile, restartFile;
  run->add_option("--checkpoint", checkpointFile, "checkpoint file (default: OUTPUT/NAME_checkpoint.h5)");
  run->add_option("--checkpoint-interval", options.checkpointInterval, "simulated time between checkpoints [s] (default: end time / 10)")
      ->check(positive);
  run->add_option("--checkpoint-minutes", options.checkpointWallSeconds, "wall-clock minutes between checkpoints")
      ->default_val(10)
      ->check(positive);
  auto* restartOption = run->add_option("--restart", restartFile, "continue from this checkpoint (the same scene file)");
  bool restartFallback = false;
  run->add_flag("--restart-fallback", restartFallback,
                "if the --restart checkpoint is refused (corrupted, truncated), continue from the previous one (FILE.prev)")
      ->needs(restartOption);
  auto* info = app.add_subcommand("info", "describe a scene file without running it");
  std::string infoFile;
  info->add_option("scene", infoFile, "scene file (YAML)")->required();
  run->add_option("--dx", scene.dx, "particle spacing [m]")->capture_default_str()->check(positive);
  run->add_option("--end-time", options.endTime, "simulated end time [s]")->capture_default_str()->check(positive);
  run->add_option("--snapshot-interval", options.snapshotInterval, "simulated time between snapshots [s]")
      ->capture_default_str()
      ->check(positive);
  run->add_option("--series-interval", options.seriesInterval,
                  "simulated time between time-series rows [s] (default: output.series_interval, else the snapshot interval)")
      ->check(positive);
  run->add_option("--artificial-viscosity", scene.artificialViscosity, "Monaghan alpha")
      ->capture_default_str()
      ->check(nonNegative);
  run->add_option("-o,--output", output, "output directory")->capture_default_str();
  run->add_flag("-q,--quiet", options.quiet, "no progress lines");
  bool noSizeLimits = false;
  run->add_flag("--no-size-limits", noSizeLimits,
                "run even past 1e8 steps, with more snapshot data than the output file system has room for, or needing more memory than is available");
  auto* plot = app.add_subcommand("plot", "draw a run's time series (NAME_series.csv) to PNG (matplotlib)");
  std::string plotCsv, plotPng;
  plot->add_option("series", plotCsv, "the run's NAME_series.csv")->required();
  plot->add_option("png", plotPng, "output picture (default: the CSV's name with .png)");
  auto* render = app.add_subcommand("render", "draw a run's particles (NAME.h5 snapshots) to PNG pictures (matplotlib)");
  std::string renderH5, renderPrefix;
  int renderEvery = 0;
  render->add_option("snapshots", renderH5, "the run's NAME.h5")->required();
  render->add_option("prefix", renderPrefix, "pictures are PREFIX_NNNN.png and PREFIX_sequence.png (default: DIR/pictures/NAME)");
  render->add_option("--every", renderEvery, "draw every N-th snapshot (default: four frames over the run)")->check(CLI::PositiveNumber);
  std::string renderField = "speed";
  render->add_option("--field", renderField, "colour the liquid by this field")->check(CLI::IsMember({"speed", "pressure", "density"}));
  auto* bench = app.add_subcommand("bench", "run the benchmark scenes for a fixed number of steps, no output (docs/performance.md)");
  pfsph_app::BenchOptions benchOptions;
  std::string sceneList;
  for (const auto& n : pfsph_app::benchSceneNames()) sceneList += " " + n;
  bench->add_option("--scene", benchOptions.scenes, "scene name or name prefix (repeatable; default: all):" + sceneList);
  bench->add_option("--steps", benchOptions.steps, "timed steps per run (default: the scene's own)")->check(CLI::PositiveNumber);
  bench->add_option("--warmup", benchOptions.warmupSteps, "untimed steps before timing")->capture_default_str()->check(CLI::NonNegativeNumber);
  bench->add_option("--threads", benchOptions.threads, "OpenMP threads (default: OMP_NUM_THREADS)")->check(CLI::PositiveNumber);
  bool noPasses = false;
  bench->add_flag("--no-passes", noPasses, "print only the summary line of each run");
  CLI11_PARSE(app, argc, argv);

  if (bench->parsed()) {
    benchOptions.passes = !noPasses;
    try {
      return pfsph_app::runBench(benchOptions);
    } catch (const std::exception& e) {
      std::cerr << "pfsph: error: " << e.what() << "\n";
      return 1;
    }
  }

  if (plot->parsed()) {
    if (const auto problem = pfsph_app::figureInputProblem(plotCsv, pfsph_app::FigureInput::Series); !problem.empty()) {
      std::cerr << "pfsph plot: error: " << problem << "\n";
      return 1;
    }
    if (plotPng.empty()) plotPng = std::filesystem::path(plotCsv).replace_extension(".png").string();
    return pfsph_app::runFigureScript("plot_series.py", {plotCsv, plotPng});
  }
  if (render->parsed()) {
    if (const auto problem = pfsph_app::figureInputProblem(renderH5, pfsph_app::FigureInput::Snapshots); !problem.empty()) {
      std::cerr << "pfsph render: error: " << problem << "\n";
      return 1;
    }
    // Default: OUTPUT_DIR/pictures/NAME next to the run's NAME.h5.
    const std::filesystem::path h5(renderH5);
    if (renderPrefix.empty()) renderPrefix = (h5.parent_path() / "pictures" / h5.stem()).string();
    std::vector<std::string> arguments{renderH5, renderPrefix, std::to_string(renderEvery), renderField};
    return pfsph_app::runFigureScript("render_snapshot.py", arguments);
  }

  if (info->parsed() || !sceneFile.empty()) {
    try {
      const auto description = pfsph_scene::loadScene(info->parsed() ? infoFile : sceneFile);
      if (run->count("--end-time") == 0) options.endTime = description.endTime;
      if (run->count("--snapshot-interval") == 0) options.snapshotInterval = description.outputInterval;
      if (run->count("--series-interval") == 0) options.seriesInterval = description.seriesInterval;
      // A value from the command line passes the checks a scene's own passes, named by its option,
      // before the scene is built.
      pfsph_scene::RunLength length{options.endTime, options.snapshotInterval, options.seriesInterval, "", "", ""};
      const std::string scenePath = description.file.string();
      length.endTimeFrom = run->count("--end-time") ? "--end-time" : scenePath + ": end_time";
      length.snapshotIntervalFrom = run->count("--snapshot-interval") ? "--snapshot-interval" : scenePath + ": output.interval";
      length.seriesIntervalFrom = run->count("--series-interval") ? "--series-interval" : scenePath + ": output.series_interval";
      if (!info->parsed()) pfsph_scene::checkRunLength(length);
      auto built = pfsph_scene::buildScene(description);
      const pfsph_app::FaceOutput faceOutput(built, description.dx);  // maps wall particles to faces at t = 0
      if (info->parsed()) {
        fmt::print("{}", pfsph_scene::describeScene(description, built));
        return 0;
      }
      for (const auto& w : built.warnings) fmt::print("pfsph: warning: {}\n", w);
      const std::string directory = run->count("--output") ? output : description.outputDirectory.string();
      options.checkpointWallSeconds *= 60;
      if (run->count("--checkpoint-interval") == 0) options.checkpointInterval = options.endTime / 10;
      // A restart writes its snapshots, series and checkpoints under a new name: nothing of the first
      // run is overwritten, the checkpoint it continues from included.
      std::string stem = description.name;
      if (!restartFile.empty()) {
        pfsph_io::RestartCheckpoint start;
        if (restartFallback) {
          start = pfsph_io::readNewestGoodCheckpoint(restartFile);
          if (!start.refused.empty()) fmt::print("pfsph: warning: {}; falling back to the previous checkpoint\n", start.refused);
        } else {
          start.file = restartFile;
          try {
            start.state = pfsph_io::readCheckpoint(restartFile, &start.provenance);
          } catch (const pfsph_io::CheckpointError& e) {
            const auto previous = pfsph_io::previousCheckpointPath(restartFile);
            if (!std::filesystem::exists(previous)) throw;
            throw pfsph_io::CheckpointError(std::string(e.what()) + " (the previous checkpoint " + previous.string() +
                                            " exists: add --restart-fallback to continue from it)");
          }
        }
        checkCheckpointFitsScene(start, description, built.solver->fluid().ownedCount());
        built.solver->restore(start.state);
        options.snapshotAtStart = false;
        stem += fmt::format("_from_step_{}", built.solver->stepCount());
        fmt::print("pfsph: restarting from {} at t = {} s, step {} ({})\n", start.file.string(), built.solver->time(),
                   built.solver->stepCount(), start.provenance);
      }
      options.checkpointFile = checkpointFile.empty() ? std::filesystem::path(directory) / (stem + "_checkpoint.h5")
                                                      : std::filesystem::path(checkpointFile);
      auto& solver = *built.solver;
      std::size_t wallParticles = 0;
      for (const auto& w : built.walls) wallParticles += w->size();
      const auto choice = solver.chooseTimeStep();
      const auto estimate = pfsph_scene::estimateRun(solver.time(), length, choice.dt, static_cast<double>(solver.fluid().size()),
                                                     static_cast<double>(wallParticles));
      fmt::print("pfsph: scene '{}', {} fluid and {} wall particles, dx = {:.4g} m, dt ~ {:.3e} s ({} limit), to t = {} s: "
                 "about {:.3g} steps, {:.0f} snapshots ({:.3g} MB), memory ~{:.0f} MB\n",
                 description.name, solver.fluid().size(), wallParticles, description.dx, choice.dt,
                 sph::toString(choice.limitedBy), options.endTime, estimate.steps, estimate.snapshots, estimate.snapshotBytes / 1e6,
                 built.memory.bytes / 1e6);
      if (!noSizeLimits) {
        const double available = pfsph_scene::availableMemory(/*withSwap=*/false);
        if (available > 0 && built.memory.bytes > available)
          throw std::runtime_error(fmt::format("the run needs about {:.3g} GB of memory ({:.3g} neighbour-list entries) and this machine "
                                               "has {:.3g} GB available: a coarser dx, or smaller smoothing or cutoff ratios; add "
                                               "--no-size-limits to run it anyway",
                                               built.memory.bytes / 1e9, built.memory.listEntries, available / 1e9));
        if (estimate.steps > pfsph_scene::kMaxSteps)
          throw std::runtime_error(fmt::format("about {:.3g} steps of {:.3e} s to t = {} s, more than {:.0e} (end time in the wrong "
                                               "units, or dx too fine?); add --no-size-limits to run it anyway",
                                               estimate.steps, choice.dt, options.endTime, pfsph_scene::kMaxSteps));
        // The file system the directory will be made on: its nearest existing ancestor's.
        std::filesystem::path existing = std::filesystem::absolute(directory);
        std::error_code spaceError;
        while (!std::filesystem::exists(existing, spaceError) && existing.has_parent_path() && existing != existing.parent_path())
          existing = existing.parent_path();
        const auto space = std::filesystem::space(existing, spaceError);
        if (!spaceError && estimate.snapshotBytes > static_cast<double>(space.available))
          throw std::runtime_error(fmt::format("the snapshots would take about {:.3g} GB and {} has {:.3g} GB free (a longer "
                                               "--snapshot-interval writes fewer); add --no-size-limits to run it anyway",
                                               estimate.snapshotBytes / 1e9, directory, static_cast<double>(space.available) / 1e9));
      }
      const std::string commandLine = commandLineOf(argc, argv);
      // Nothing is written before the outputs are known to spare the inputs and each other.
      std::vector<pfsph_io::RunFile> inputs{{"scene file", description.file}};
      for (const auto& w : description.walls)
        if (!w.stl.empty()) inputs.push_back({"STL part of wall '" + w.name + "'", w.stl});
      if (!restartFile.empty()) {
        inputs.push_back({"checkpoint restarted from", restartFile});
        inputs.push_back({"checkpoint restarted from", pfsph_io::previousCheckpointPath(restartFile)});
      }
      pfsph_io::checkRunFiles(inputs, {{"snapshot file", pfsph_io::SnapshotWriter::hdf5PathFor(directory, stem)},
                                       {"snapshot index", pfsph_io::SnapshotWriter::xdmfPathFor(directory, stem)},
                                       {"snapshot folder", pfsph_io::SnapshotWriter::stepDirectoryFor(directory, stem)},
                                       {"time series", pfsph_scene::RunSeries::pathFor(directory, stem)},
                                       {"checkpoint", options.checkpointFile},
                                       {"previous checkpoint", pfsph_io::previousCheckpointPath(options.checkpointFile)}});
      const pfsph_io::OutputDirectoryLock lock(directory, commandLine);
      pfsph_io::SnapshotWriter writer(directory, stem);
      writer.setSurfaceSource([&] { return faceOutput.snapshot(*built.solver); });
      pfsph_scene::RunSeries series(directory, description, built, commandLine, stem);
      options.provenance = provenanceOf(description, commandLine);
      pfsph_app::stopOnSignals();
      options.sampleSeries = [&](double dt, long long steps) { series.sample(dt, steps); };
      const auto summary = pfsph_app::runToEnd(solver, writer, options);
      fmt::print("pfsph: {} steps in {:.1f} s ({:.3g} fluid particle-steps/s), {} snapshots, {} checkpoints, {} particles left the domain, "
                 "{} put back out of a wall\n",
                 summary.steps, summary.wallSeconds, summary.particleStepsPerSecond, summary.snapshots, summary.checkpoints,
                 solver.removedParticles(), solver.wallReflections());
      if (summary.interrupted) {
        fmt::print("pfsph: stopped by a signal at t = {} s; continue with: pfsph run {} --restart {}\n", solver.time(), sceneFile,
                   options.checkpointFile.string());
        return 130;
      }
      fmt::print("pfsph: output in {} (open {} in ParaView; time series {})\n", std::filesystem::absolute(directory).string(),
                 std::filesystem::absolute(writer.xdmfPath()).string(), std::filesystem::absolute(series.path()).string());
    } catch (const std::exception& e) {
      std::cerr << "pfsph: error: " << e.what() << "\n";
      return 1;
    }
    return 0;
  }

  try {
    auto built = pfsph_app::makeDamBreak(scene);
    auto& solver = *built.solver;
    const pfsph_io::OutputDirectoryLock lock(output, commandLineOf(argc, argv));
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
