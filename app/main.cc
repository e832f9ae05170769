// The footfall program: one subcommand per task. Every command reports bad input
// as "footfall: error: FILE:LINE:COLUMN: ..." on stderr and exits 2; a bug of
// ours exits 1 with its message; success exits 0.
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/bench_command.h"
#include "app/regress_command.h"
#include "app/render_command.h"
#include "app/run_command.h"
#include "app/scenario_command.h"
#include "app/score_command.h"
#include "app/sweep_command.h"
#include "app/track_command.h"
#include "base/input_error.h"
#include "base/malloc_tuning.h"

int main(int argc, char** argv) {
  footfall::KeepFreedMemory();
  CLI::App app{
      "footfall: a simulation-and-evaluation testbed for tracking people with laser scanners\n"
      "and cameras. SUMO crowds walk through a static scene; sensors observe them; trackers\n"
      "follow them; the scorer compares tracks with exact ground truth.\n"};
  app.set_version_flag("--version", "footfall 0.1.0");
  app.require_subcommand(1);
  footfall::AddRunCommand(app);
  footfall::AddScenarioCommand(app);
  footfall::AddScoreCommand(app);
  footfall::AddBenchCommand(app);
  footfall::AddRenderCommand(app);
  footfall::AddTrackCommand(app);
  footfall::AddSweepCommand(app);
  footfall::AddRegressCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const footfall::InputError& e) {
    std::cerr << "footfall: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "footfall: internal error (please report): " << e.what() << "\n";
    return 1;
  }
  return 0;
}
